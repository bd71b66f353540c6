//! Regularised least squares for decoders, as Nengo 4.1's `LstsqL2` with its `Cholesky`
//! solver: σ = reg·max(A), λ = m·σ²; primal `(AᵀA + λI) X = AᵀY` when there are at least
//! as many points as neurons, dual `X = Aᵀ (AAᵀ + λI)⁻¹ Y` otherwise. The factorisation
//! is kept so that every function decoded from the same activities reuses it.

use super::Matrix;
use faer::linalg::matmul::triangular::{
    self, BlockStructure::Rectangular as Full, BlockStructure::TriangularLower as Lower,
};
use faer::linalg::solvers::{Llt, Solve};
use faer::{Accum, Mat, Par, Side};

pub struct Factored {
    /// Activities, `m × n`.
    a: Mat<f64>,
    llt: Llt<f64>,
    dual: bool,
}

impl Factored {
    /// From row-major activities (the tests' form).
    #[cfg(test)]
    pub fn new(a: Matrix, reg: f64) -> Result<Factored, String> {
        let n = a.cols;
        Factored::from_columns(Mat::from_fn(a.rows, n, |i, j| a.data[i * n + j]), reg)
    }

    /// [`Factored::new`] of activities already in faer's layout.
    pub fn from_columns(a: Mat<f64>, reg: f64) -> Result<Factored, String> {
        let (m, n) = (a.nrows(), a.ncols());
        let mut max = 0.0f64;
        for j in 0..n {
            for &x in a.col(j).iter() {
                max = max.max(x);
            }
        }
        if max <= 0.0 {
            return Err("no neuron is active at any evaluation point".into());
        }
        // Squares of activities this large overflow the Gram matrix (f64 holds up to 1.8e308).
        if !(max * max * m as f64).is_finite() {
            return Err(format!(
                "the neurons' activities reach {max:.3e}, so their squares summed over {m} points overflow; \
                 check the gains and biases (a rate of a few hundred Hz is usual)"
            ));
        }
        let sigma = reg * max;
        let lambda = m as f64 * sigma * sigma;
        let dual = m < n;
        // Only the lower triangle: the factorisation reads no more.
        let k = if dual { m } else { n };
        let mut g = Mat::<f64>::zeros(k, k);
        if dual {
            triangular::matmul(g.as_mut(), Lower, Accum::Replace, &a, Full, a.transpose(), Full, 1.0, Par::Seq);
        } else {
            triangular::matmul(g.as_mut(), Lower, Accum::Replace, a.transpose(), Full, &a, Full, 1.0, Par::Seq);
        }
        for i in 0..g.nrows() {
            g[(i, i)] += lambda;
        }
        let llt = g
            .llt(Side::Lower)
            .map_err(|_| "the regularised Gram matrix is not positive definite (reg = 0?)".to_string())?;
        Ok(Factored { a, llt, dual })
    }

    /// Decoders (`d × n`, one row per target dimension) and the RMSE per dimension.
    pub fn solve(&self, targets: &Matrix) -> (Matrix, Vec<f64>) {
        let (m, n) = (self.a.nrows(), self.a.ncols());
        let d = targets.cols;
        let y = Mat::from_fn(m, d, |i, j| targets.data[i * d + j]);
        let x: Mat<f64> = if self.dual {
            let z = self.llt.solve(&y);
            self.a.transpose() * &z
        } else {
            let aty = self.a.transpose() * &y;
            self.llt.solve(&aty)
        };
        let fit = &self.a * &x;
        let rmse = (0..d)
            .map(|j| ((0..m).map(|i| (y[(i, j)] - fit[(i, j)]).powi(2)).sum::<f64>() / m as f64).sqrt())
            .collect();
        let dec = Matrix {
            rows: d,
            cols: n,
            data: (0..d).flat_map(|j| (0..n).map(move |i| (j, i))).map(|(j, i)| x[(i, j)]).collect(),
        };
        (dec, rmse)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn primal_and_dual_agree_with_the_normal_equations() {
        // A tiny system solved by hand: A = [[1, 0], [0, 2], [1, 1]], Y = [1, 2, 2].
        let a = Matrix { rows: 3, cols: 2, data: vec![1.0, 0.0, 0.0, 2.0, 1.0, 1.0] };
        let y = Matrix { rows: 3, cols: 1, data: vec![1.0, 2.0, 2.0] };
        let f = Factored::new(a.clone(), 0.0).unwrap();
        let (x, rmse) = f.solve(&y);
        // AᵀA = [[2, 1], [1, 5]], AᵀY = [3, 6] → x = [1, 1], exact fit.
        assert!((x.data[0] - 1.0).abs() < 1e-12 && (x.data[1] - 1.0).abs() < 1e-12);
        assert!(rmse[0] < 1e-12);
        // Dual form on the transposed-shape problem gives the minimum-norm solution.
        let wide = Matrix { rows: 1, cols: 2, data: vec![1.0, 1.0] };
        let (x, _) = Factored::new(wide, 0.0).map(|f| f.solve(&Matrix { rows: 1, cols: 1, data: vec![2.0] })).unwrap();
        assert!((x.data[0] - 1.0).abs() < 1e-12 && (x.data[1] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn activities_whose_squares_overflow_are_named_not_a_failed_factorisation() {
        let a = Matrix { rows: 2, cols: 1, data: vec![1e200, 2e200] };
        let e = Factored::new(a, 0.1).err().expect("refused");
        assert!(e.contains("activities reach 2.000e200") && e.contains("overflow"), "{e}");
    }
}
