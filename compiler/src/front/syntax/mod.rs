//! Text → syntax tree: the pest grammar (`snn.pest`), the tree ([`ast`]), and the
//! comments the formatter must keep ([`comments`]).

pub mod ast;
pub mod comments;
mod parser;

pub use parser::{parse, parse_expr, MAX_NESTING};
