//! Soft-DTW (Cuturi and Blondel 2017) between two sequences of scalars, its gradient with
//! respect to the first, and the soft-DTW divergence of Blondel et al. 2021 (seed 003,
//! eq. 7): D(a, b) = S(a, b) − ½ S(a, a) − ½ S(b, b), which is 0 for equal sequences and
//! non-negative. The cost of a pair is the squared difference (eq. 8), and min^γ is the
//! soft minimum −γ log Σ exp(−x/γ) (eq. 9).
//!
//! The forward recursion fills R (n+1 × m+1, R[0][0] = 0, borders +∞); the backward one
//! (Cuturi and Blondel's Algorithm 2) the expected alignment E, from which the gradient
//! is ∂S/∂a_i = Σ_j E_ij · 2 (a_i − b_j).

/// Soft minimum of three values at temperature `gamma`, stable for large arguments.
fn softmin3(a: f64, b: f64, c: f64, gamma: f64) -> f64 {
    let m = a.min(b).min(c);
    if m == f64::INFINITY {
        return f64::INFINITY;
    }
    let s = (-(a - m) / gamma).exp() + (-(b - m) / gamma).exp() + (-(c - m) / gamma).exp();
    m - gamma * s.ln()
}

/// The forward table R, row-major (n+1) × (m+1).
fn forward(a: &[f64], b: &[f64], gamma: f64) -> Vec<f64> {
    let (n, m) = (a.len(), b.len());
    let w = m + 1;
    let mut r = vec![f64::INFINITY; (n + 1) * w];
    r[0] = 0.0;
    for i in 1..=n {
        for j in 1..=m {
            let d = (a[i - 1] - b[j - 1]).powi(2);
            r[i * w + j] = d + softmin3(r[(i - 1) * w + j - 1], r[(i - 1) * w + j], r[i * w + j - 1], gamma);
        }
    }
    r
}

/// S(a, b): soft-DTW value.
pub fn value(a: &[f64], b: &[f64], gamma: f64) -> f64 {
    if a.is_empty() || b.is_empty() {
        return 0.0;
    }
    forward(a, b, gamma)[(a.len() + 1) * (b.len() + 1) - 1]
}

/// S(a, b) and its gradient with respect to `a`.
pub fn value_and_grad(a: &[f64], b: &[f64], gamma: f64) -> (f64, Vec<f64>) {
    let (n, m) = (a.len(), b.len());
    if n == 0 || m == 0 {
        return (0.0, vec![0.0; n]);
    }
    let mut r = forward(a, b, gamma);
    let w = m + 2;
    let s = r[(n + 1) * (m + 1) - 1];
    // R and the costs padded to (n+2) × (m+2): R[n+1][m+1] = R[n][m], other borders −∞.
    let mut rr = vec![f64::NEG_INFINITY; (n + 2) * w];
    for i in 1..=n {
        for j in 1..=m {
            rr[i * w + j] = r[i * (m + 1) + j];
        }
    }
    rr[(n + 1) * w + m + 1] = s;
    r.clear();
    let d = |i: usize, j: usize| if i <= n && j <= m && i > 0 && j > 0 { (a[i - 1] - b[j - 1]).powi(2) } else { 0.0 };
    let mut e = vec![0.0; (n + 2) * w];
    e[(n + 1) * w + m + 1] = 1.0;
    let weight = |next: f64, here: f64, cost: f64| {
        let x = ((next - here - cost) / gamma).exp();
        if x.is_finite() {
            x
        } else {
            0.0
        }
    };
    for j in (1..=m).rev() {
        for i in (1..=n).rev() {
            let here = rr[i * w + j];
            let a_ = weight(rr[(i + 1) * w + j], here, d(i + 1, j));
            let b_ = weight(rr[i * w + j + 1], here, d(i, j + 1));
            let c_ = weight(rr[(i + 1) * w + j + 1], here, d(i + 1, j + 1));
            e[i * w + j] = e[(i + 1) * w + j] * a_ + e[i * w + j + 1] * b_ + e[(i + 1) * w + j + 1] * c_;
        }
    }
    let grad = (1..=n).map(|i| (1..=m).map(|j| e[i * w + j] * 2.0 * (a[i - 1] - b[j - 1])).sum()).collect();
    (s, grad)
}

/// The divergence D(a, b) = S(a, b) − ½ S(a, a) − ½ S(b, b) and its gradient in `a`
/// (S(a, a) depends on `a` through both arguments: twice the one-sided gradient).
pub fn divergence_and_grad(a: &[f64], b: &[f64], gamma: f64) -> (f64, Vec<f64>) {
    let (sab, gab) = value_and_grad(a, b, gamma);
    let (saa, gaa) = value_and_grad(a, a, gamma);
    let sbb = value(b, b, gamma);
    let grad = gab.iter().zip(&gaa).map(|(x, y)| x - y).collect();
    (sab - 0.5 * saa - 0.5 * sbb, grad)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hard DTW by its textbook recursion.
    fn dtw(a: &[f64], b: &[f64]) -> f64 {
        let (n, m) = (a.len(), b.len());
        let mut r = vec![vec![f64::INFINITY; m + 1]; n + 1];
        r[0][0] = 0.0;
        for i in 1..=n {
            for j in 1..=m {
                r[i][j] = (a[i - 1] - b[j - 1]).powi(2) + r[i - 1][j - 1].min(r[i - 1][j]).min(r[i][j - 1]);
            }
        }
        r[n][m]
    }

    #[test]
    fn tends_to_dtw_as_gamma_falls() {
        let a = [0.0, 0.2, 0.9, 1.0, 0.4];
        let b = [0.1, 0.8, 1.0, 0.3];
        let hard = dtw(&a, &b);
        assert!((value(&a, &b, 1e-4) - hard).abs() < 1e-3, "{} vs {hard}", value(&a, &b, 1e-4));
        // Soft-min is below min: soft-DTW never exceeds DTW.
        assert!(value(&a, &b, 0.1) < hard);
    }

    #[test]
    fn gradient_matches_finite_differences() {
        let a = [0.0, 0.3, 0.7, 1.0, 0.6, 0.1];
        let b = [0.1, 0.2, 0.9, 0.8, 0.0];
        for f in [value_and_grad, divergence_and_grad] {
            let (_, g) = f(&a, &b, 0.1);
            for i in 0..a.len() {
                let h = 1e-6;
                let (mut p, mut q) = (a, a);
                p[i] += h;
                q[i] -= h;
                let fd = (f(&p, &b, 0.1).0 - f(&q, &b, 0.1).0) / (2.0 * h);
                assert!((fd - g[i]).abs() < 1e-6, "i = {i}: {fd} vs {}", g[i]);
            }
        }
    }

    #[test]
    fn divergence_is_zero_on_equal_sequences_and_ignores_a_time_shift_more_than_mse() {
        let a: Vec<f64> = (0..60).map(|k| ((k as f64) / 10.0).sin()).collect();
        assert!(divergence_and_grad(&a, &a, 0.1).0.abs() < 1e-9);
        // The same profile three samples late: soft-DTW aligns it, squared error does not.
        let late: Vec<f64> = (0..60).map(|k| ((k as f64 - 3.0) / 10.0).sin()).collect();
        let d = divergence_and_grad(&late, &a, 0.1).0;
        let sse: f64 = a.iter().zip(&late).map(|(x, y)| (x - y).powi(2)).sum();
        assert!(d >= 0.0 && d < 0.2 * sse, "divergence {d}, squared error {sse}");
    }
}
