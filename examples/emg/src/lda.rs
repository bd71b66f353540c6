//! The baseline: linear discriminant analysis on the log-RMS of each channel over a
//! window (the classic sEMG feature; the seed 000 issue's reference). Class means and a
//! pooled covariance, lightly regularised; a window goes to the class with the largest
//! discriminant `xᵀS⁻¹μ_k − μ_kᵀS⁻¹μ_k/2` (equal priors).

use crate::{Sample, CHANNELS};
use faer::linalg::solvers::Solve;
use faer::Mat;

/// Log-RMS features of a window of samples.
pub fn features(window: &[Sample]) -> [f64; CHANNELS] {
    let mut f = [0.0; CHANNELS];
    for (c, v) in f.iter_mut().enumerate() {
        let ms = window.iter().map(|s| f64::from(s[c]).powi(2)).sum::<f64>() / window.len().max(1) as f64;
        *v = (ms.sqrt() + 1e-3).ln();
    }
    f
}

pub struct Lda {
    classes: Vec<usize>,
    /// `S⁻¹μ_k` per class and the constant `μ_kᵀS⁻¹μ_k/2`.
    weights: Vec<[f64; CHANNELS]>,
    offsets: Vec<f64>,
}

impl Lda {
    /// Fit to feature rows and their classes; `None` without two classes.
    pub fn fit(x: &[[f64; CHANNELS]], y: &[usize]) -> Option<Lda> {
        let mut classes: Vec<usize> = y.to_vec();
        classes.sort_unstable();
        classes.dedup();
        if classes.len() < 2 || x.len() <= classes.len() {
            return None;
        }
        let means: Vec<[f64; CHANNELS]> = classes
            .iter()
            .map(|&k| {
                let rows: Vec<_> = x.iter().zip(y).filter(|(_, &c)| c == k).map(|(r, _)| r).collect();
                let mut m = [0.0; CHANNELS];
                rows.iter().for_each(|r| m.iter_mut().zip(r.iter()).for_each(|(a, b)| *a += b / rows.len() as f64));
                m
            })
            .collect();
        let mut s = Mat::<f64>::zeros(CHANNELS, CHANNELS);
        for (r, &c) in x.iter().zip(y) {
            let m = &means[classes.iter().position(|&k| k == c)?];
            for i in 0..CHANNELS {
                for j in 0..CHANNELS {
                    s[(i, j)] += (r[i] - m[i]) * (r[j] - m[j]) / (x.len() - classes.len()) as f64;
                }
            }
        }
        let trace: f64 = (0..CHANNELS).map(|i| s[(i, i)]).sum();
        (0..CHANNELS).for_each(|i| s[(i, i)] += 1e-6 * trace / CHANNELS as f64 + 1e-12);
        let mu = Mat::from_fn(CHANNELS, classes.len(), |i, k| means[k][i]);
        let w = s.partial_piv_lu().solve(&mu);
        let weights: Vec<[f64; CHANNELS]> = (0..classes.len()).map(|k| std::array::from_fn(|i| w[(i, k)])).collect();
        let offsets =
            (0..classes.len()).map(|k| (0..CHANNELS).map(|i| means[k][i] * w[(i, k)]).sum::<f64>() / 2.0).collect();
        Some(Lda { classes, weights, offsets })
    }

    pub fn predict(&self, f: &[f64; CHANNELS]) -> usize {
        let score = |k: usize| (0..CHANNELS).map(|i| f[i] * self.weights[k][i]).sum::<f64>() - self.offsets[k];
        let best = (0..self.classes.len()).max_by(|&a, &b| score(a).total_cmp(&score(b))).unwrap_or(0);
        self.classes[best]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn separable_classes_are_told_apart() {
        let mut x = Vec::new();
        let mut y = Vec::new();
        for i in 0..40 {
            let jitter = (i as f64 * 0.37).sin() * 0.1;
            let mut a = [0.0; CHANNELS];
            a[0] = 1.0 + jitter;
            a[1] = jitter;
            let mut b = [0.0; CHANNELS];
            b[1] = 1.0 - jitter;
            b[0] = -jitter;
            x.extend([a, b]);
            y.extend([3, 5]);
        }
        let lda = Lda::fit(&x, &y).unwrap();
        assert_eq!(lda.predict(&x[0]), 3);
        assert_eq!(lda.predict(&x[1]), 5);
        assert!(Lda::fit(&x[..1], &y[..1]).is_none());
    }
}
