//! Functions in the IR: decoded connection functions and node functions, lowered to one
//! scalar expression tree per output component. Vectors, user `fn`s, table lookups and
//! constants are gone by now, so the NEF builder can evaluate a function at thousands of
//! eval points and the code generator can print it as straight-line Rust.

use super::ParamId;
use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Builtin {
    Sin,
    Cos,
    Tan,
    Asin,
    Acos,
    Atan,
    Atan2,
    Sinh,
    Cosh,
    Tanh,
    Exp,
    Ln,
    Log10,
    Sqrt,
    Abs,
    Min,
    Max,
    Clamp,
    Floor,
    Ceil,
    Round,
    Sign,
}

impl Builtin {
    pub fn lookup(name: &str) -> Option<Builtin> {
        use Builtin::*;
        Some(match name {
            "sin" => Sin,
            "cos" => Cos,
            "tan" => Tan,
            "asin" => Asin,
            "acos" => Acos,
            "atan" => Atan,
            "atan2" => Atan2,
            "sinh" => Sinh,
            "cosh" => Cosh,
            "tanh" => Tanh,
            "exp" => Exp,
            "ln" => Ln,
            "log10" => Log10,
            "sqrt" => Sqrt,
            "abs" => Abs,
            "min" => Min,
            "max" => Max,
            "clamp" => Clamp,
            "floor" => Floor,
            "ceil" => Ceil,
            "round" => Round,
            "sign" => Sign,
            _ => return None,
        })
    }

    /// Number of arguments; `None` for `min`/`max`, which take two or more.
    pub fn arity(self) -> Option<usize> {
        match self {
            Builtin::Atan2 => Some(2),
            Builtin::Clamp => Some(3),
            Builtin::Min | Builtin::Max => None,
            _ => Some(1),
        }
    }

    /// The result has the unit of the arguments (abs, min, max, clamp, rounding).
    pub fn keeps_unit(self) -> bool {
        use Builtin::*;
        matches!(self, Abs | Min | Max | Clamp | Floor | Ceil | Round)
    }

    /// Whether the arguments must be plain numbers: all but the unit-keeping functions,
    /// `sign` and `atan2` (whose arguments only need one unit between them).
    pub fn needs_plain_args(self) -> bool {
        !(self.keeps_unit() || matches!(self, Builtin::Sign | Builtin::Atan2))
    }

    /// Deterministic on every platform: the libm crate, not the system's libm.
    pub fn apply(self, a: &[f64]) -> f64 {
        use Builtin::*;
        match self {
            Sin => libm::sin(a[0]),
            Cos => libm::cos(a[0]),
            Tan => libm::tan(a[0]),
            Asin => libm::asin(a[0]),
            Acos => libm::acos(a[0]),
            Atan => libm::atan(a[0]),
            Atan2 => libm::atan2(a[0], a[1]),
            Sinh => libm::sinh(a[0]),
            Cosh => libm::cosh(a[0]),
            Tanh => libm::tanh(a[0]),
            Exp => libm::exp(a[0]),
            Ln => libm::log(a[0]),
            Log10 => libm::log10(a[0]),
            Sqrt => libm::sqrt(a[0]),
            Abs => a[0].abs(),
            Min => a.iter().copied().fold(f64::INFINITY, f64::min),
            Max => a.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            Clamp => a[0].max(a[1]).min(a[2]),
            Floor => libm::floor(a[0]),
            Ceil => libm::ceil(a[0]),
            Round => libm::round(a[0]),
            Sign => {
                if a[0] > 0.0 {
                    1.0
                } else if a[0] < 0.0 {
                    -1.0
                } else {
                    0.0
                }
            }
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ScalarOp {
    Add,
    Sub,
    Mul,
    Div,
    Rem,
    Pow,
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
    Ne,
    And,
    Or,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "op", rename_all = "snake_case")]
pub enum ScalarExpr {
    Const {
        value: f64,
    },
    /// Component `index` of the function's input vector.
    Input {
        index: usize,
    },
    /// Simulation time in seconds.
    Time,
    Param {
        id: ParamId,
    },
    Neg {
        arg: Box<ScalarExpr>,
    },
    /// Logical not: 1 where the argument is 0, else 0.
    Not {
        arg: Box<ScalarExpr>,
    },
    Binary {
        kind: ScalarOp,
        lhs: Box<ScalarExpr>,
        rhs: Box<ScalarExpr>,
    },
    Call {
        builtin: Builtin,
        args: Vec<ScalarExpr>,
    },
    /// `if cond != 0 then a else b`.
    Select {
        cond: Box<ScalarExpr>,
        then: Box<ScalarExpr>,
        otherwise: Box<ScalarExpr>,
    },
}

impl ScalarExpr {
    pub fn constant(value: f64) -> ScalarExpr {
        ScalarExpr::Const { value }
    }

    pub fn as_const(&self) -> Option<f64> {
        match self {
            ScalarExpr::Const { value } => Some(*value),
            _ => None,
        }
    }

    pub fn eval(&self, t: f64, x: &[f64], params: &[f64]) -> f64 {
        use ScalarExpr::*;
        match self {
            Const { value } => *value,
            Input { index } => x[*index],
            Time => t,
            Param { id } => params[id.index()],
            Neg { arg } => -arg.eval(t, x, params),
            Not { arg } => f64::from(arg.eval(t, x, params) == 0.0),
            Binary { kind, lhs, rhs } => {
                let a = lhs.eval(t, x, params);
                // `&&` and `||` short-circuit like the Rust the code generator emits.
                match kind {
                    ScalarOp::And => return f64::from(a != 0.0 && rhs.eval(t, x, params) != 0.0),
                    ScalarOp::Or => return f64::from(a != 0.0 || rhs.eval(t, x, params) != 0.0),
                    _ => {}
                }
                binary(*kind, a, rhs.eval(t, x, params))
            }
            Call { builtin, args } => {
                let mut vals = [0.0f64; 8];
                let n = args.len().min(8);
                if args.len() <= 8 {
                    for (v, a) in vals.iter_mut().zip(args) {
                        *v = a.eval(t, x, params);
                    }
                    builtin.apply(&vals[..n])
                } else {
                    let v: Vec<f64> = args.iter().map(|a| a.eval(t, x, params)).collect();
                    builtin.apply(&v)
                }
            }
            Select { cond, then, otherwise } => {
                if cond.eval(t, x, params) != 0.0 {
                    then.eval(t, x, params)
                } else {
                    otherwise.eval(t, x, params)
                }
            }
        }
    }

    /// Does the expression read the time, or the input?
    pub fn uses(&self) -> (bool, bool) {
        let mut time = false;
        let mut input = false;
        self.visit(&mut |e| match e {
            ScalarExpr::Time => time = true,
            ScalarExpr::Input { .. } => input = true,
            _ => {}
        });
        (time, input)
    }

    /// Nodes in the tree: what evaluating it once costs.
    pub fn size(&self) -> usize {
        let mut n = 0;
        self.visit(&mut |_| n += 1);
        n
    }

    pub fn visit(&self, f: &mut impl FnMut(&ScalarExpr)) {
        f(self);
        match self {
            ScalarExpr::Neg { arg } | ScalarExpr::Not { arg } => arg.visit(f),
            ScalarExpr::Binary { lhs, rhs, .. } => {
                lhs.visit(f);
                rhs.visit(f);
            }
            ScalarExpr::Call { args, .. } => args.iter().for_each(|a| a.visit(f)),
            ScalarExpr::Select { cond, then, otherwise } => {
                cond.visit(f);
                then.visit(f);
                otherwise.visit(f);
            }
            _ => {}
        }
    }
}

pub fn binary(kind: ScalarOp, a: f64, b: f64) -> f64 {
    match kind {
        ScalarOp::Add => a + b,
        ScalarOp::Sub => a - b,
        ScalarOp::Mul => a * b,
        ScalarOp::Div => a / b,
        ScalarOp::Rem => a % b,
        ScalarOp::Pow => libm::pow(a, b),
        ScalarOp::Lt => f64::from(a < b),
        ScalarOp::Le => f64::from(a <= b),
        ScalarOp::Gt => f64::from(a > b),
        ScalarOp::Ge => f64::from(a >= b),
        ScalarOp::Eq => f64::from(a == b),
        ScalarOp::Ne => f64::from(a != b),
        ScalarOp::And => f64::from(a != 0.0 && b != 0.0),
        ScalarOp::Or => f64::from(a != 0.0 || b != 0.0),
    }
}

/// A vector function `f(t, x)`: one expression per output component.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Function {
    pub size_in: usize,
    pub outputs: Vec<ScalarExpr>,
}

impl Function {
    pub fn size_out(&self) -> usize {
        self.outputs.len()
    }

    pub fn eval_into(&self, t: f64, x: &[f64], params: &[f64], out: &mut [f64]) {
        for (o, e) in out.iter_mut().zip(&self.outputs) {
            *o = e.eval(t, x, params);
        }
    }

    pub fn uses_time(&self) -> bool {
        self.outputs.iter().any(|e| e.uses().0)
    }

    pub fn uses_input(&self) -> bool {
        self.outputs.iter().any(|e| e.uses().1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn evaluates_select_and_builtins() {
        let x0 = Box::new(ScalarExpr::Input { index: 0 });
        let e = ScalarExpr::Select {
            cond: Box::new(ScalarExpr::Binary {
                kind: ScalarOp::Lt,
                lhs: x0.clone(),
                rhs: Box::new(ScalarExpr::constant(0.0)),
            }),
            then: Box::new(ScalarExpr::constant(-1.0)),
            otherwise: Box::new(ScalarExpr::Call { builtin: Builtin::Sqrt, args: vec![*x0] }),
        };
        assert_eq!(e.eval(0.0, &[-3.0], &[]), -1.0);
        assert_eq!(e.eval(0.0, &[4.0], &[]), 2.0);
        assert_eq!(Builtin::Clamp.apply(&[5.0, 0.0, 1.0]), 1.0);
        assert_eq!(Builtin::Max.apply(&[1.0, 3.0, 2.0]), 3.0);
    }
}
