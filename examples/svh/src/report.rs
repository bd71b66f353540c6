//! Measurements on closed-loop runs: the figures of seed 001's Sec. III.

/// Mean over the last `w` samples (fewer at the start).
pub fn moving_mean(xs: &[f64], w: usize) -> Vec<f64> {
    let w = w.max(1);
    let mut sum = 0.0;
    let mut out = Vec::with_capacity(xs.len());
    for (i, &x) in xs.iter().enumerate() {
        sum += x;
        if i >= w {
            sum -= xs[i - w];
        }
        out.push(sum / (i + 1).min(w) as f64);
    }
    out
}

/// First index at or after `from` where `xs` exceeds `level`.
pub fn first_above(xs: &[f64], from: usize, level: f64) -> Option<usize> {
    xs.iter().skip(from).position(|&x| x > level).map(|i| i + from)
}

/// The first index in `from..to` after which |xs| stays within `band` until `to`, for at
/// least `at_least` samples: an error that ripples across the band and happens to be inside
/// over the last few samples has not settled.
pub fn settles(xs: &[f64], from: usize, to: usize, band: f64, at_least: usize) -> Option<usize> {
    let to = to.min(xs.len());
    if from >= to {
        return None;
    }
    let start = match (from..to).rev().find(|&i| xs[i].abs() > band) {
        None => from,
        Some(i) => i + 1,
    };
    (to - start >= at_least.max(1)).then_some(start)
}

/// Largest |xs[i]| for i in `from..to`.
pub fn max_abs(xs: &[f64], from: usize, to: usize) -> f64 {
    xs[from.min(xs.len())..to.min(xs.len())].iter().fold(0.0, |m, x| m.max(x.abs()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn moving_mean_and_settling() {
        assert_eq!(moving_mean(&[2.0, 4.0, 6.0, 8.0], 2), vec![2.0, 3.0, 5.0, 7.0]);
        let e = [1.0, 0.5, 0.01, 0.2, 0.01, 0.0];
        assert_eq!(settles(&e, 0, 6, 0.05, 1), Some(4));
        assert_eq!(settles(&e, 0, 6, 0.05, 2), Some(4));
        assert_eq!(settles(&e, 0, 6, 0.05, 3), None, "inside for only the last two samples");
        assert_eq!(settles(&e, 0, 4, 0.05, 1), None);
        assert_eq!(settles(&e[2..3], 0, 1, 0.05, 1), Some(0));
        assert_eq!(first_above(&e, 1, 0.1), Some(1));
        assert_eq!(max_abs(&e, 2, 6), 0.2);
    }
}
