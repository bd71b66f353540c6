//! Scalar expression trees as Rust: the same operations, in the same order, with the
//! same libm functions as `ScalarExpr::eval`, so generated node functions give the same
//! bits as the simulator. Evaluated in f64 whatever the network's precision, as there.

use super::pool::float_lit;
use crate::ir::expr::{Builtin, ScalarExpr, ScalarOp};
use proc_macro2::TokenStream;
use quote::{format_ident, quote};

/// How the expression's free variables are spelled in the generated code.
pub struct Vars<'a> {
    /// The input vector (`[f64; n]`).
    pub input: TokenStream,
    /// The time (an f64 expression).
    pub time: TokenStream,
    /// Field names of the parameters, by parameter index.
    pub params: &'a [proc_macro2::Ident],
}

pub fn emit(e: &ScalarExpr, v: &Vars) -> TokenStream {
    use ScalarExpr::*;
    match e {
        Const { value } => float_lit(*value, "f64"),
        Input { index } => {
            let x = &v.input;
            let i = proc_macro2::Literal::usize_unsuffixed(*index);
            quote!(#x[#i])
        }
        Time => v.time.clone(),
        Param { id } => {
            let p = &v.params[id.index()];
            quote!(self.params.#p)
        }
        Neg { arg } => {
            let a = emit(arg, v);
            quote!((-#a))
        }
        Not { arg } => {
            let a = emit(arg, v);
            quote!(f64::from(#a == 0.0))
        }
        Binary { kind, lhs, rhs } => {
            let (a, b) = (emit(lhs, v), emit(rhs, v));
            match kind {
                ScalarOp::Add => quote!((#a + #b)),
                ScalarOp::Sub => quote!((#a - #b)),
                ScalarOp::Mul => quote!((#a * #b)),
                ScalarOp::Div => quote!((#a / #b)),
                ScalarOp::Rem => quote!((#a % #b)),
                ScalarOp::Pow => quote!(::snnc_runtime::libm::pow(#a, #b)),
                ScalarOp::Lt => quote!(f64::from(#a < #b)),
                ScalarOp::Le => quote!(f64::from(#a <= #b)),
                ScalarOp::Gt => quote!(f64::from(#a > #b)),
                ScalarOp::Ge => quote!(f64::from(#a >= #b)),
                ScalarOp::Eq => quote!(f64::from(#a == #b)),
                ScalarOp::Ne => quote!(f64::from(#a != #b)),
                ScalarOp::And => quote!(f64::from(#a != 0.0 && #b != 0.0)),
                ScalarOp::Or => quote!(f64::from(#a != 0.0 || #b != 0.0)),
            }
        }
        Call { builtin, args } => {
            let a: Vec<TokenStream> = args.iter().map(|x| emit_value(x, v)).collect();
            call(*builtin, &a)
        }
        Select { cond, then, otherwise } => {
            let (c, a, b) = (emit(cond, v), emit_value(then, v), emit_value(otherwise, v));
            quote!((if #c != 0.0 { #a } else { #b }))
        }
    }
}

/// [`emit`] for a place that needs no parentheses around the whole expression (a
/// function argument, a block's value): the same tree, without the outermost pair.
pub fn emit_value(e: &ScalarExpr, v: &Vars) -> TokenStream {
    let tokens = emit(e, v);
    let mut it = tokens.clone().into_iter();
    match (it.next(), it.next()) {
        (Some(proc_macro2::TokenTree::Group(g)), None) if g.delimiter() == proc_macro2::Delimiter::Parenthesis => {
            g.stream()
        }
        _ => tokens,
    }
}

fn call(b: Builtin, a: &[TokenStream]) -> TokenStream {
    use Builtin::*;
    let libm1 = |name: &str| {
        let f = format_ident!("{}", name);
        let x = &a[0];
        quote!(::snnc_runtime::libm::#f(#x))
    };
    match b {
        Sin => libm1("sin"),
        Cos => libm1("cos"),
        Tan => libm1("tan"),
        Asin => libm1("asin"),
        Acos => libm1("acos"),
        Atan => libm1("atan"),
        Sinh => libm1("sinh"),
        Cosh => libm1("cosh"),
        Tanh => libm1("tanh"),
        Exp => libm1("exp"),
        Ln => libm1("log"),
        Log10 => libm1("log10"),
        Sqrt => libm1("sqrt"),
        Floor => libm1("floor"),
        Ceil => libm1("ceil"),
        Round => libm1("round"),
        Atan2 => {
            let (y, x) = (&a[0], &a[1]);
            quote!(::snnc_runtime::libm::atan2(#y, #x))
        }
        Abs => {
            let x = &a[0];
            quote!(f64::abs(#x))
        }
        // As the evaluator: a fold from ±∞ with f64::min / f64::max.
        Min => a.iter().fold(quote!(f64::INFINITY), |acc, x| quote!(f64::min(#acc, #x))),
        Max => a.iter().fold(quote!(f64::NEG_INFINITY), |acc, x| quote!(f64::max(#acc, #x))),
        Clamp => {
            let (x, lo, hi) = (&a[0], &a[1], &a[2]);
            quote!(f64::min(f64::max(#x, #lo), #hi))
        }
        Sign => {
            let x = &a[0];
            quote!({
                let s: f64 = #x;
                if s > 0.0 {
                    1.0
                } else if s < 0.0 {
                    -1.0
                } else {
                    0.0
                }
            })
        }
    }
}
