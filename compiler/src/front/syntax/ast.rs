//! The syntax tree of one `.snn` file. Every node keeps its [`Span`] so later stages can
//! point at the source; `PartialEq` ignores spans (see [`Span`]) so two trees compare equal
//! when they say the same thing, which is what the formatter's round-trip property needs.

use crate::source::Span;

#[derive(Debug, Clone, PartialEq)]
pub struct File {
    pub items: Vec<Item>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Ident {
    pub name: String,
    pub span: Span,
}

/// A declared name, optionally one member of an indexed family: `hand[a]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Name {
    pub ident: Ident,
    pub index: Vec<Expr>,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Prop {
    pub key: Ident,
    pub value: Expr,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Props {
    pub props: Vec<Prop>,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Item {
    pub kind: ItemKind,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum ItemKind {
    Model { name: Ident, props: Option<Props> },
    Use { path: StrLit },
    Table { name: Ident, path: StrLit },
    Dataset { name: Ident, path: StrLit, props: Option<Props> },
    Const { name: Ident, value: Expr },
    Param { name: Name, value: Expr, props: Option<Props> },
    Fn { name: Ident, params: Vec<Ident>, body: Expr },
    Template { name: Ident, params: Vec<TemplateParam>, body: Block },
    Group { name: Name, body: Block },
    Ensemble { name: Name, props: Option<Props> },
    Node { name: Name, props: Option<Props> },
    Population { name: Name, props: Option<Props> },
    Synapses { name: Name, pre: Endpoint, post: Endpoint, props: Option<Props> },
    Input { name: Ident, size: Option<Expr>, props: Option<Props> },
    Output { name: Ident, size: Option<Expr>, props: Option<Props> },
    Net { name: Name, template: Ident, args: Vec<Arg> },
    Probe { name: Option<Name>, target: Endpoint, props: Option<Props> },
    Train { name: Ident, props: Props },
    Conn { name: Option<Name>, pre: Endpoint, post: Endpoint, function: Option<Expr>, props: Option<Props> },
    For { var: Ident, iter: Iterable, filter: Option<Expr>, body: Block },
    If { cond: Expr, then: Block, otherwise: Option<Else> },
}

#[derive(Debug, Clone, PartialEq)]
pub struct Block {
    pub items: Vec<Item>,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Else {
    If(Box<Item>),
    Block(Block),
}

#[derive(Debug, Clone, PartialEq)]
pub struct TemplateParam {
    pub name: Ident,
    pub default: Option<Expr>,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Iterable {
    Range(Expr, Expr),
    Expr(Expr),
}

#[derive(Debug, Clone, PartialEq)]
pub struct StrLit {
    pub value: String,
    pub span: Span,
}

/// `osc[a].u`, `finger[p].neurons`, `position[j]`, `emg[0..4]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Endpoint {
    pub root: Ident,
    pub segments: Vec<Segment>,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Segment {
    Index(Expr),
    Range(Expr, Expr),
    Member(Ident),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Arg {
    pub name: Option<Ident>,
    pub value: Expr,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Span,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Unit {
    S,
    Ms,
    Us,
    Hz,
    KHz,
}

impl Unit {
    pub fn text(self) -> &'static str {
        match self {
            Unit::S => "s",
            Unit::Ms => "ms",
            Unit::Us => "us",
            Unit::Hz => "Hz",
            Unit::KHz => "kHz",
        }
    }

    /// Scale to SI and the power of seconds the unit carries (Hz = s⁻¹).
    pub fn si(self) -> (f64, i8) {
        match self {
            Unit::S => (1.0, 1),
            Unit::Ms => (1e-3, 1),
            Unit::Us => (1e-6, 1),
            Unit::Hz => (1.0, -1),
            Unit::KHz => (1e3, -1),
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BinOp {
    Or,
    And,
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
    Add,
    Sub,
    Mul,
    Div,
    Rem,
    Pow,
}

impl BinOp {
    pub fn text(self) -> &'static str {
        match self {
            BinOp::Or => "||",
            BinOp::And => "&&",
            BinOp::Eq => "==",
            BinOp::Ne => "!=",
            BinOp::Lt => "<",
            BinOp::Le => "<=",
            BinOp::Gt => ">",
            BinOp::Ge => ">=",
            BinOp::Add => "+",
            BinOp::Sub => "-",
            BinOp::Mul => "*",
            BinOp::Div => "/",
            BinOp::Rem => "%",
            BinOp::Pow => "^",
        }
    }

    /// Binding strength, higher binds tighter; the formatter and parser share it.
    pub fn precedence(self) -> u8 {
        match self {
            BinOp::Or => 1,
            BinOp::And => 2,
            BinOp::Eq | BinOp::Ne => 3,
            BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge => 4,
            BinOp::Add | BinOp::Sub => 5,
            BinOp::Mul | BinOp::Div | BinOp::Rem => 6,
            BinOp::Pow => 8,
        }
    }

    pub fn right_assoc(self) -> bool {
        matches!(self, BinOp::Pow)
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum UnOp {
    Neg,
    Not,
}

/// Precedence of unary operators: below `^` so that `-x^2` is `-(x^2)`.
pub const UNARY_PRECEDENCE: u8 = 7;

#[derive(Debug, Clone, PartialEq)]
pub enum ExprKind {
    /// A number as written; `text` is kept so the formatter reprints it unchanged.
    Number {
        value: f64,
        text: String,
    },
    Quantity {
        value: f64,
        text: String,
        unit: Unit,
    },
    Str(String),
    Bool(bool),
    Ident(String),
    Vector(Vec<Expr>),
    Unary(UnOp, Box<Expr>),
    Binary(BinOp, Box<Expr>, Box<Expr>),
    Call {
        callee: Box<Expr>,
        args: Vec<Arg>,
    },
    Index(Box<Expr>, Box<Expr>),
    Member(Box<Expr>, Ident),
    If {
        cond: Box<Expr>,
        then: Box<Expr>,
        otherwise: Box<Expr>,
    },
    Lambda {
        params: Vec<Ident>,
        body: Box<Expr>,
    },
    Paren(Box<Expr>),
}
