//! `snnc fmt`: canonical layout of a `.snn` file.
//!
//! The file is parsed and printed again from the syntax tree, so the layout depends only on
//! what the file says. Two things the tree does not hold are recovered from the source text:
//! comments ([`comments::collect`]) and whether the user left a blank line between two
//! statements. Both are placed by byte position while the tree is walked in source order: a
//! cursor runs over the (sorted) comments and every printing step first emits the comments
//! that lie before the position it has reached, so each comment is printed exactly once and
//! in its original order.
//!
//! Lines are kept within [`MAX_WIDTH`] columns by breaking lists (see [`Doc::layout`]): the
//! arguments of a call, the elements of a vector or the parameters of a template that do not
//! fit on their line go one per line, one level deeper, each followed by a comma, and the
//! closing bracket gets a line of its own at the indentation of the line that opened it.
//! Items that still do not fit break their own lists the same way. Nothing else breaks
//! (operators, lambdas, `if … then … else`), and only a list that ends its part of the line
//! can: one that ends an argument, an element, a property value or a statement header,
//! possibly as the last operand of operators, a lambda body or an `else` branch
//! (`x => [ … ]`, `a + f( … )`). Lists followed by more of their expression (`f(x) + 1`,
//! `f(x).y`, `if f(x) then …`), indices, and names and endpoints (`hand[a]`) stay on one
//! line. So does a list whose opening bracket would already be past the limit: its first
//! line would be too long anyway, and a short list broken at the end of a long line
//! (`… else hold * (1 - osc_r2(x))`) reads worse than the long line.
//!
//! Where a comment ends up:
//! - before a statement (own line, at the statement's indentation) if it precedes it;
//! - at the end of the line just printed if it follows a statement on the same source line;
//! - in a broken list (a comment in a list forces it to break), on a line of its own before
//!   the item it precedes, or after an item's comma if it followed that item on its line
//!   (or the item's own list: `(g(…) /* c */)`); one in the part of an item that cannot
//!   break goes above the item;
//! - above the statement if it sits elsewhere in the statement's header (in a part of an
//!   expression that cannot break, between keywords); one between a list that holds comments
//!   and the end of the header goes at the end of that list, to stay after them;
//! - in a multi-line property block, relative to the property, by the same rules;
//! - at the end of a block if nothing follows it there (comments between `}` and `else` join
//!   the block before them); after the last statement, at the end of the file.
//!
//! Printing never relies on the tree coming from the parser: parentheses are inserted where
//! precedence or an open-ended `=>`/`if … else` would otherwise change the meaning, so any
//! tree prints as text that parses back to it (up to those added [`ExprKind::Paren`]s; a
//! parsed tree never needs one, because its own parentheses are kept).

mod doc;
mod expr;
mod items;
mod lists;
mod trivia;

use crate::diag::Diagnostic;
use crate::front::syntax::ast::*;
use crate::front::syntax::comments::{self, Comment};
use crate::front::syntax::parse;
use crate::source::FileId;
use doc::{Doc, DocBuf};

const INDENT: &str = "    ";
/// Lines stay within this many columns (indentation included) where lists can be broken;
/// a statement whose properties fit in it…
const MAX_WIDTH: usize = 100;
/// …and has at most this many of them keeps them on its own line.
const MAX_INLINE_PROPS: usize = 3;

/// Parse `text` and print it in canonical layout, keeping every comment.
pub fn format_source(file: FileId, text: &str) -> Result<String, Diagnostic> {
    let tree = parse(file, text)?;
    let comments = comments::collect(file, text);
    let mut p = Printer::new(text, &comments);
    p.items(&tree.items, text.len());
    Ok(p.out)
}

/// Print a tree that has no source text (so no comments and no blank lines to keep).
pub fn format_file(file: &File) -> String {
    let mut p = Printer::new("", &[]);
    p.items(&file.items, 0);
    p.out
}

/// Print one expression on one line.
pub fn format_expr(e: &Expr) -> String {
    let mut out = DocBuf::flat();
    Printer::new("", &[]).expr_into(&mut out, e, true);
    out.finish().flat()
}

/// Writes lines at the current indentation and re-inserts comments and blank lines.
struct Printer<'a> {
    src: &'a str,
    comments: &'a [Comment],
    /// Index of the first comment not printed yet.
    next: usize,
    out: String,
    depth: usize,
    /// Source offset just after the last statement or comment printed: the gap from here to
    /// the next one tells whether the user left a blank line.
    last_end: usize,
    /// Nothing printed yet in the current block: no blank line may open it.
    fresh: bool,
}

impl<'a> Printer<'a> {
    fn new(src: &'a str, comments: &'a [Comment]) -> Printer<'a> {
        Printer { src, comments, next: 0, out: String::new(), depth: 0, last_end: 0, fresh: true }
    }

    fn line(&mut self, text: &str) {
        for _ in 0..self.depth {
            self.out.push_str(INDENT);
        }
        self.out.push_str(text);
        self.out.push('\n');
        self.fresh = false;
    }

    /// Print `doc` from the current indentation on, breaking its lists where needed.
    fn emit(&mut self, doc: &Doc) {
        for line in doc.layout(self.depth * INDENT.len()) {
            self.line(&line);
        }
    }
}

#[cfg(test)]
mod tests;
