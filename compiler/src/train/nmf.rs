//! Non-negative matrix factorisation X ≈ W H (seed 003, eqs. 1–2: Eᵀ = Uᵀ S_Mᵀ, so W
//! holds the drives and H the synergies), by the Frobenius multiplicative updates of Lee
//! and Seung from an NNDSVDa start (Boutsidis and Gallopoulos 2008, zeros filled with
//! the mean of X). This is scikit-learn's `NMF(init="nndsvda", solver="mu")`, down to
//! its stopping rule (every 10 iterations, stop when the error fell by less than `tol`
//! of the starting error), so the two can be compared on the same data.

use faer::Mat;

/// scikit-learn's guard in the update denominators (float32's machine epsilon).
const EPS: f64 = f32::EPSILON as f64;

pub struct Factors {
    /// The synergies, `k × n`, row-major (the drives are not kept).
    pub h: Vec<f64>,
    pub iterations: usize,
    /// ‖X − W H‖_F.
    pub error: f64,
}

/// Frobenius norm of X − W H.
fn residual(x: &[f64], w: &[f64], h: &[f64], m: usize, n: usize, k: usize) -> f64 {
    let mut s = 0.0;
    for i in 0..m {
        for j in 0..n {
            let v: f64 = (0..k).map(|c| w[i * k + c] * h[c * n + j]).sum();
            s += (x[i * n + j] - v).powi(2);
        }
    }
    s.sqrt()
}

/// NNDSVDa: the leading singular pairs split into their positive and negative parts.
fn nndsvda(x: &[f64], m: usize, n: usize, k: usize) -> Result<(Vec<f64>, Vec<f64>), String> {
    let a = Mat::from_fn(m, n, |i, j| x[i * n + j]);
    let svd = a.thin_svd().map_err(|_| "the singular value decomposition did not converge".to_string())?;
    let (u, s, v) = (svd.U(), svd.S(), svd.V());
    let mut w = vec![0.0; m * k];
    let mut h = vec![0.0; k * n];
    let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    for c in 0..k.min(n).min(m) {
        let sc = s[c];
        let x: Vec<f64> = (0..m).map(|i| u[(i, c)]).collect();
        let y: Vec<f64> = (0..n).map(|j| v[(j, c)]).collect();
        let (uu, vv, sigma) = if c == 0 {
            (x.iter().map(|v| v.abs()).collect::<Vec<_>>(), y.iter().map(|v| v.abs()).collect::<Vec<_>>(), 1.0)
        } else {
            let pos = |v: &[f64]| v.iter().map(|x| x.max(0.0)).collect::<Vec<_>>();
            let neg = |v: &[f64]| v.iter().map(|x| (-x).max(0.0)).collect::<Vec<_>>();
            let (xp, yp, xn, yn) = (pos(&x), pos(&y), neg(&x), neg(&y));
            let (mp, mn) = (norm(&xp) * norm(&yp), norm(&xn) * norm(&yn));
            let unit = |v: Vec<f64>| {
                let l = norm(&v);
                v.into_iter().map(|x| if l > 0.0 { x / l } else { 0.0 }).collect::<Vec<_>>()
            };
            if mp > mn {
                (unit(xp), unit(yp), mp)
            } else {
                (unit(xn), unit(yn), mn)
            }
        };
        let l = (sc * sigma).sqrt();
        for i in 0..m {
            w[i * k + c] = l * uu[i];
        }
        for j in 0..n {
            h[c * n + j] = l * vv[j];
        }
    }
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    for v in w.iter_mut().chain(h.iter_mut()) {
        if *v < 1e-6 {
            *v = mean;
        }
    }
    Ok((w, h))
}

/// Factor the non-negative `m × n` matrix `x` (row-major) into `k` components.
pub fn factor(x: &[f64], m: usize, n: usize, k: usize, max_iter: usize, tol: f64) -> Result<Factors, String> {
    if x.iter().any(|v| *v < 0.0 || !v.is_finite()) {
        return Err("NMF needs non-negative, finite data".into());
    }
    if x.iter().all(|v| *v == 0.0) {
        return Err("the data are all zero".into());
    }
    let (mut w, mut h) = nndsvda(x, m, n, k)?;
    let start = residual(x, &w, &h, m, n, k);
    let mut previous = start;
    let mut iterations = max_iter;
    for it in 1..=max_iter {
        // W ← W ⊙ X Hᵀ / (W H Hᵀ)
        let hht: Vec<f64> =
            (0..k * k).map(|ab| (0..n).map(|j| h[(ab / k) * n + j] * h[(ab % k) * n + j]).sum()).collect();
        for i in 0..m {
            let num: Vec<f64> = (0..k).map(|c| (0..n).map(|j| x[i * n + j] * h[c * n + j]).sum()).collect();
            let den: Vec<f64> = (0..k).map(|c| (0..k).map(|d| w[i * k + d] * hht[d * k + c]).sum::<f64>()).collect();
            for c in 0..k {
                w[i * k + c] *= num[c] / den[c].max(EPS);
            }
        }
        // H ← H ⊙ Wᵀ X / (Wᵀ W H)
        let wtw: Vec<f64> = (0..k * k).map(|ab| (0..m).map(|i| w[i * k + ab / k] * w[i * k + ab % k]).sum()).collect();
        for c in 0..k {
            for j in 0..n {
                let num: f64 = (0..m).map(|i| w[i * k + c] * x[i * n + j]).sum();
                let den: f64 = (0..k).map(|d| wtw[c * k + d] * h[d * n + j]).sum();
                h[c * n + j] *= num / den.max(EPS);
            }
        }
        if tol > 0.0 && it % 10 == 0 {
            let e = residual(x, &w, &h, m, n, k);
            if (previous - e) / start < tol {
                iterations = it;
                break;
            }
            previous = e;
        }
    }
    let error = residual(x, &w, &h, m, n, k);
    Ok(Factors { h, iterations, error })
}

/// The Moore–Penrose pseudo-inverse of a full-column-rank `r × c` matrix (row-major):
/// (AᵀA)⁻¹Aᵀ, `c × r`.
pub fn pinv(a: &[f64], r: usize, c: usize) -> Result<Vec<f64>, String> {
    let m = Mat::from_fn(r, c, |i, j| a[i * c + j]);
    let svd = m.thin_svd().map_err(|_| "the singular value decomposition did not converge".to_string())?;
    let (u, s, v) = (svd.U(), svd.S(), svd.V());
    let largest = (0..c.min(r)).map(|i| s[i]).fold(0.0, f64::max);
    let mut out = vec![0.0; c * r];
    for q in 0..c.min(r) {
        if s[q] <= largest * 1e-12 {
            return Err("the synergies are linearly dependent".into());
        }
        for i in 0..c {
            for j in 0..r {
                out[i * r + j] += v[(i, q)] * u[(j, q)] / s[q];
            }
        }
    }
    Ok(out)
}

/// Variance accounted for, against the data's own energy as the synergy literature
/// defines it: 1 − ‖X − W H‖² / ‖X‖².
pub fn vaf(x: &[f64], error: f64) -> f64 {
    let energy: f64 = x.iter().map(|v| v * v).sum();
    1.0 - error * error / energy
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A known rank-2 non-negative product.
    fn product() -> (Vec<f64>, usize, usize) {
        let (m, n) = (60, 8);
        let s = [[0.9, 0.8, 0.7, 0.4, 0.1, 0.1, 0.2, 0.3], [0.1, 0.2, 0.1, 0.3, 0.8, 0.9, 0.9, 0.5]];
        let x = (0..m)
            .flat_map(|i| {
                let (ue, uf) = ((i as f64 * 0.3).sin().abs(), (i as f64 * 0.17).cos().abs());
                (0..n).map(move |j| ue * s[0][j] + uf * s[1][j])
            })
            .collect();
        (x, m, n)
    }

    #[test]
    fn recovers_a_non_negative_rank_two_product() {
        let (x, m, n) = product();
        let f = factor(&x, m, n, 2, 5000, 1e-10).unwrap();
        assert!(f.h.iter().all(|v| *v >= 0.0));
        assert!(vaf(&x, f.error) > 0.999, "VAF {}", vaf(&x, f.error));
    }

    #[test]
    fn pinv_inverts_from_the_left() {
        let a = [0.9, 0.1, 0.8, 0.2, 0.1, 0.9, 0.3, 0.5];
        let p = pinv(&a, 4, 2).unwrap();
        for i in 0..2 {
            for j in 0..2 {
                let v: f64 = (0..4).map(|r| p[i * 4 + r] * a[r * 2 + j]).sum();
                assert!((v - f64::from(i == j)).abs() < 1e-12);
            }
        }
        assert!(pinv(&[1.0, 2.0, 2.0, 4.0], 2, 2).is_err());
    }

    #[test]
    fn refuses_negative_data() {
        assert!(factor(&[1.0, -1.0], 1, 2, 1, 10, 1e-4).is_err());
    }
}
