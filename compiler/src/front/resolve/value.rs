//! Values the resolver computes with. Constant values fold at compile time; `Sym` values
//! are pieces of a function being lowered to [`ScalarExpr`] (they mention `x` or `t`).

use super::scope::ScopeRef;
use crate::front::syntax::ast;
use crate::front::tables::TVal;
use crate::ir::{ParamId, ScalarExpr, SubnetId};
use crate::source::Span;
use crate::units::Dim;
use std::rc::Rc;

#[derive(Clone)]
pub enum Value<'a> {
    Num(f64, Dim),
    Bool(bool),
    Str(Rc<str>),
    List(Rc<Vec<Value<'a>>>),
    /// A scalar that depends on the function's input or on time.
    Sym(Rc<ScalarExpr>, Dim),
    /// A TOML table or array (arrays of numbers become `List`s when read).
    Toml(Rc<TVal>),
    /// Row `index` of a TOML array of tables.
    Row {
        array: Rc<TVal>,
        index: usize,
    },
    Fn(FnVal<'a>),
    /// A constructor call such as `uniform(200 Hz, 400 Hz)` or `pes(rate = 1e-4)`; its
    /// arguments are evaluated by whoever interprets it, since some name objects.
    Ctor(Rc<Ctor<'a>>),
    /// A bare word with a meaning in some property: `sphere`, `ball`, `none`, …
    Symbol(Rc<str>),
    Param(ParamId, f64),
    ParamFamily(SubnetId, Rc<str>),
    /// A neuron's coordinates in a synapse rule: `.i`, `.x`, `.y`.
    Record(Rc<Vec<(&'static str, Value<'a>)>>),
    Template(&'a ast::Item, ScopeRef<'a>),
    Dataset(usize),
}

#[derive(Clone)]
pub enum FnVal<'a> {
    User {
        params: &'a [ast::Ident],
        body: &'a ast::Expr,
        scope: ScopeRef<'a>,
        name: &'a str,
    },
    Lambda {
        params: &'a [ast::Ident],
        body: &'a ast::Expr,
        scope: ScopeRef<'a>,
    },
    Builtin(crate::ir::Builtin),
    /// Built-ins that work on vectors: sum, norm, dot, len, piecewise.
    Special(&'static str),
}

pub struct CtorArg<'a> {
    pub name: Option<&'a ast::Ident>,
    pub expr: &'a ast::Expr,
}

pub struct Ctor<'a> {
    pub name: &'static str,
    pub args: Vec<CtorArg<'a>>,
    pub scope: ScopeRef<'a>,
    pub span: Span,
}

/// Words with a meaning as property values.
pub const SYMBOLS: &[&str] = &[
    "sphere",
    "ball",
    "none",
    "all_to_all",
    "one_to_one",
    "lif",
    "lif_rate",
    "relu",
    "normalise_activity",
    "select_go_neuron",
    "fit_primitives",
    "pes",
    "decoders",
    "rates",
    "filtered",
    "scale",
    "nmf",
    "autoencoder",
    "regression",
    "mse",
];

/// Constructors: called like functions, interpreted by the property that receives them.
pub const CTORS: &[&str] = &[
    "uniform",
    "gaussian",
    "shell",
    "choice",
    "lif",
    "lif_rate",
    "relu",
    "lowpass",
    "alpha",
    "pes",
    "lstsq_l2",
    "notch",
    "highpass",
    "rms",
    "moving_average",
    "integrate",
    "fixed_fanout",
    "fixed_fanin",
    "fixed_probability",
    "soft_dtw",
];

pub const SPECIALS: &[&str] = &["sum", "norm", "dot", "len", "piecewise", "zeros"];

impl<'a> Value<'a> {
    pub fn kind_name(&self) -> String {
        match self {
            Value::Num(_, d) => d.name(),
            Value::Bool(_) => "a boolean".into(),
            Value::Str(_) => "a string".into(),
            Value::List(l) => format!("a vector of {}", l.len()),
            Value::Sym(..) => "a value that depends on the input".into(),
            Value::Toml(t) => format!("{} from a table", t.type_name()),
            Value::Row { .. } => "a table row".into(),
            Value::Fn(_) => "a function".into(),
            Value::Ctor(c) => format!("`{}(…)`", c.name),
            Value::Symbol(s) => format!("`{s}`"),
            Value::Param(..) => "a parameter".into(),
            Value::ParamFamily(..) => "a family of parameters".into(),
            Value::Record(_) => "a neuron record".into(),
            Value::Template(..) => "a template".into(),
            Value::Dataset(_) => "a dataset".into(),
        }
    }

    pub fn row_tval(&self) -> Option<&Rc<TVal>> {
        match self {
            Value::Row { array, index } => match &array.kind {
                crate::front::tables::TKind::Array(rows) => rows.get(*index),
                _ => None,
            },
            _ => None,
        }
    }
}
