//! Minimising a smooth loss over a parameter vector with argmin's L-BFGS (Moré–Thuente
//! line search), for the training kinds that fit networks.

use argmin::core::{CostFunction, Error, Executor, Gradient, State};
use argmin::solver::linesearch::MoreThuenteLineSearch;
use argmin::solver::quasinewton::LBFGS;
use std::cell::RefCell;

/// A loss and its gradient, computed together.
pub trait Loss {
    fn eval(&self, p: &[f64]) -> (f64, Vec<f64>);
}

/// A point, the loss there and its gradient.
type Evaluated = (Vec<f64>, f64, Vec<f64>);

/// argmin asks for the cost and the gradient at the same point separately: both come
/// from one evaluation, kept for the second call.
struct Problem<'l, L: Loss> {
    loss: &'l L,
    last: RefCell<Option<Evaluated>>,
}

impl<L: Loss> Problem<'_, L> {
    fn at(&self, p: &[f64]) -> (f64, Vec<f64>) {
        if let Some((q, v, g)) = &*self.last.borrow() {
            if q == p {
                return (*v, g.clone());
            }
        }
        let (v, g) = self.loss.eval(p);
        *self.last.borrow_mut() = Some((p.to_vec(), v, g.clone()));
        (v, g)
    }
}

impl<L: Loss> CostFunction for Problem<'_, L> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, p: &Vec<f64>) -> Result<f64, Error> {
        Ok(self.at(p).0)
    }
}

impl<L: Loss> Gradient for Problem<'_, L> {
    type Param = Vec<f64>;
    type Gradient = Vec<f64>;
    fn gradient(&self, p: &Vec<f64>) -> Result<Vec<f64>, Error> {
        Ok(self.at(p).1)
    }
}

/// The best parameters found from `start` within `iterations` L-BFGS iterations, and
/// their loss. A line search that fails (a flat or non-finite region) ends the run with
/// the best point so far, not an error.
pub fn minimise(loss: &impl Loss, start: Vec<f64>, iterations: usize) -> (Vec<f64>, f64) {
    let (v0, _) = loss.eval(&start);
    let problem = Problem { loss, last: RefCell::new(None) };
    let solver = LBFGS::new(MoreThuenteLineSearch::new(), 10)
        .with_tolerance_grad(1e-10)
        .and_then(|s| s.with_tolerance_cost(1e-12));
    let Ok(solver) = solver else { return (start, v0) };
    let run = Executor::new(problem, solver).configure(|s| s.param(start.clone()).max_iters(iterations as u64)).run();
    match run {
        Ok(r) => {
            let state = r.state();
            match (state.get_best_param(), state.get_best_cost()) {
                (Some(p), c) if c.is_finite() && c <= v0 => (p.clone(), c),
                _ => (start, v0),
            }
        }
        Err(_) => (start, v0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Rosenbrock;
    impl Loss for Rosenbrock {
        fn eval(&self, p: &[f64]) -> (f64, Vec<f64>) {
            let (x, y) = (p[0], p[1]);
            let v = (1.0 - x).powi(2) + 100.0 * (y - x * x).powi(2);
            (v, vec![-2.0 * (1.0 - x) - 400.0 * x * (y - x * x), 200.0 * (y - x * x)])
        }
    }

    #[test]
    fn finds_the_rosenbrock_minimum() {
        let (p, v) = minimise(&Rosenbrock, vec![-1.2, 1.0], 500);
        assert!(v < 1e-10, "{v}");
        assert!((p[0] - 1.0).abs() < 1e-4 && (p[1] - 1.0).abs() < 1e-4, "{p:?}");
    }
}
