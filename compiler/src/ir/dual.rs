//! Forward-mode differentiation of a scalar expression: its value and its derivative
//! along a direction of the input, in one pass (dual numbers). The training kinds that
//! fit networks of nodes back-propagate through node functions with it.

use super::expr::{binary, Builtin, ScalarExpr, ScalarOp};

/// `(f(x), ∇f(x) · dx)`. Comparisons, rounding and `sign` have derivative 0; `abs`,
/// `min` and `max` take the derivative of the branch they select, `clamp` its argument's
/// (straight through, so that a fit of a clamped output never stalls); a selected
/// branch of `if` is differentiated, the condition is not.
pub fn eval(e: &ScalarExpr, x: &[f64], dx: &[f64], params: &[f64]) -> (f64, f64) {
    use ScalarExpr::*;
    match e {
        Const { value } => (*value, 0.0),
        Input { index } => (x[*index], dx[*index]),
        Time => (0.0, 0.0),
        Param { id } => (params[id.index()], 0.0),
        Neg { arg } => {
            let (v, d) = eval(arg, x, dx, params);
            (-v, -d)
        }
        Not { arg } => (f64::from(eval(arg, x, dx, params).0 == 0.0), 0.0),
        Binary { kind, lhs, rhs } => {
            let (a, da) = eval(lhs, x, dx, params);
            let (b, db) = eval(rhs, x, dx, params);
            let v = binary(*kind, a, b);
            let d = match kind {
                ScalarOp::Add => da + db,
                ScalarOp::Sub => da - db,
                ScalarOp::Mul => da * b + a * db,
                ScalarOp::Div => (da * b - a * db) / (b * b),
                ScalarOp::Pow => {
                    // d(a^b) = b a^(b−1) da + a^b ln(a) db; the second term only where b varies.
                    let base = if da == 0.0 { 0.0 } else { b * libm::pow(a, b - 1.0) * da };
                    let expo = if db == 0.0 { 0.0 } else { v * libm::log(a) * db };
                    base + expo
                }
                ScalarOp::Rem => da,
                _ => 0.0,
            };
            (v, d)
        }
        Call { builtin, args } => {
            let vals: Vec<(f64, f64)> = args.iter().map(|a| eval(a, x, dx, params)).collect();
            let v: Vec<f64> = vals.iter().map(|p| p.0).collect();
            let y = builtin.apply(&v);
            let (a, da) = vals[0];
            use Builtin::*;
            let d = match builtin {
                Sin => libm::cos(a) * da,
                Cos => -libm::sin(a) * da,
                Tan => da / libm::cos(a).powi(2),
                Asin => da / (1.0 - a * a).sqrt(),
                Acos => -da / (1.0 - a * a).sqrt(),
                Atan => da / (1.0 + a * a),
                Atan2 => {
                    let (b, db) = vals[1];
                    (b * da - a * db) / (a * a + b * b)
                }
                Sinh => libm::cosh(a) * da,
                Cosh => libm::sinh(a) * da,
                Tanh => (1.0 - y * y) * da,
                Exp => y * da,
                Ln => da / a,
                Log10 => da / (a * std::f64::consts::LN_10),
                Sqrt => da / (2.0 * y),
                Abs => a.signum() * da,
                // The derivative of the argument that is the extreme (the first on ties).
                Min | Max => vals.iter().find(|p| p.0 == y).map_or(0.0, |p| p.1),
                // Straight through: a fitted output held at a bound by `clamp` still moves
                // towards a target inside the range (where it already sits on the target,
                // its error, and so its gradient, is 0 anyway).
                Clamp => da,
                Floor | Ceil | Round | Sign => 0.0,
            };
            (y, d)
        }
        Select { cond, then, otherwise } => {
            if eval(cond, x, dx, params).0 != 0.0 {
                eval(then, x, dx, params)
            } else {
                eval(otherwise, x, dx, params)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn input(i: usize) -> Box<ScalarExpr> {
        Box::new(ScalarExpr::Input { index: i })
    }

    #[test]
    fn derivatives_match_finite_differences() {
        // logsig(x0 · x1) + tanh(x0) / x1 + clamp(x1, 0, 1)
        let logsig = ScalarExpr::Binary {
            kind: ScalarOp::Div,
            lhs: Box::new(ScalarExpr::constant(1.0)),
            rhs: Box::new(ScalarExpr::Binary {
                kind: ScalarOp::Add,
                lhs: Box::new(ScalarExpr::constant(1.0)),
                rhs: Box::new(ScalarExpr::Call {
                    builtin: Builtin::Exp,
                    args: vec![ScalarExpr::Neg {
                        arg: Box::new(ScalarExpr::Binary { kind: ScalarOp::Mul, lhs: input(0), rhs: input(1) }),
                    }],
                }),
            }),
        };
        let rest = ScalarExpr::Binary {
            kind: ScalarOp::Add,
            lhs: Box::new(ScalarExpr::Binary {
                kind: ScalarOp::Div,
                lhs: Box::new(ScalarExpr::Call { builtin: Builtin::Tanh, args: vec![*input(0)] }),
                rhs: input(1),
            }),
            rhs: Box::new(ScalarExpr::Call {
                builtin: Builtin::Clamp,
                args: vec![*input(1), ScalarExpr::constant(0.0), ScalarExpr::constant(1.0)],
            }),
        };
        let e = ScalarExpr::Binary { kind: ScalarOp::Add, lhs: Box::new(logsig), rhs: Box::new(rest) };
        let x = [0.4, 0.7];
        for k in 0..2 {
            let mut dx = [0.0; 2];
            dx[k] = 1.0;
            let (v, d) = eval(&e, &x, &dx, &[]);
            assert_eq!(v, e.eval(0.0, &x, &[]));
            let h = 1e-6;
            let (mut p, mut q) = (x, x);
            p[k] += h;
            q[k] -= h;
            let fd = (e.eval(0.0, &p, &[]) - e.eval(0.0, &q, &[])) / (2.0 * h);
            assert!((fd - d).abs() < 1e-7, "d/dx{k}: {d} vs {fd}");
        }
    }
}
