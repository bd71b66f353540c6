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
//! Lines are kept within [`MAX_WIDTH`] columns by breaking bracketed lists (see [`Doc`]): a
//! call's arguments, a vector's elements or a template's parameters that do not fit on
//! their line go one per line, one level deeper, with a trailing comma, and the closing
//! bracket on a line of its own; lists inside them break by the same rule. Nothing else is
//! broken (operators, lambdas, `if … then … else`), so a line can only be longer when no
//! list on it is left to break.
//!
//! Where a comment ends up:
//! - before a statement (own line, at the statement's indentation) if it precedes it;
//! - at the end of the line just printed if it follows a statement on the same source line;
//! - above the statement if it sits inside the statement's header (in an expression, between
//!   keywords), even when the expression is broken over several lines;
//! - in a multi-line property block, relative to the property, by the same rules;
//! - at the end of a block if nothing follows it there (comments between `}` and `else` join
//!   the block before them); after the last statement, at the end of the file.
//!
//! Printing never relies on the tree coming from the parser: parentheses are inserted where
//! precedence or an open-ended `=>`/`if … else` would otherwise change the meaning, so any
//! tree prints as text that parses back to it (up to those added [`ExprKind::Paren`]s; a
//! parsed tree never needs one, because its own parentheses are kept).

use crate::diag::Diagnostic;
use crate::source::{FileId, Span};
use crate::syntax::ast::*;
use crate::syntax::comments::{self, Comment};
use crate::syntax::parse;
use unicode_width::UnicodeWidthStr;

const INDENT: &str = "    ";
/// Lines are kept within this many columns (indentation included) where lists can be
/// broken; a statement whose properties fit in it…
const MAX_WIDTH: usize = 100;
/// …and has at most this many of them keeps them on its own line.
const MAX_INLINE_PROPS: usize = 3;

/// Parse `text` and print it in canonical layout, keeping every comment.
// The error is the parser's own `Diagnostic`, returned unboxed like `parse` does.
#[allow(clippy::result_large_err)]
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
    expr_doc(e).flat()
}

/// The layout of a statement's line(s): text, with the lists that may be broken.
#[derive(Debug)]
enum Doc {
    Text(String),
    Concat(Vec<Doc>),
    /// `open item, item close` on one line, or broken: `open`, each item on a line of its
    /// own one level deeper and followed by a comma, then `close` at the opening line's
    /// indentation. Never empty: an empty list is just text.
    List { open: &'static str, items: Vec<Doc>, close: &'static str },
}

/// Builds a [`Doc`] left to right.
#[derive(Default)]
struct DocBuf {
    parts: Vec<Doc>,
}

impl DocBuf {
    fn push_str(&mut self, s: &str) {
        match self.parts.last_mut() {
            Some(Doc::Text(t)) => t.push_str(s),
            _ => self.parts.push(Doc::Text(s.to_string())),
        }
    }

    fn push(&mut self, c: char) {
        self.push_str(c.encode_utf8(&mut [0; 4]));
    }

    fn doc(&mut self, d: Doc) {
        match d {
            Doc::Text(t) => self.push_str(&t),
            Doc::Concat(parts) => parts.into_iter().for_each(|p| self.doc(p)),
            list => self.parts.push(list),
        }
    }

    /// `open`, each of `items` printed by `each`, `close`.
    fn list<T>(&mut self, open: &'static str, items: &[T], close: &'static str, mut each: impl FnMut(&mut DocBuf, &T)) {
        if items.is_empty() {
            self.push_str(open);
            self.push_str(close);
            return;
        }
        let items = items
            .iter()
            .map(|item| {
                let mut b = DocBuf::default();
                each(&mut b, item);
                b.finish()
            })
            .collect();
        self.parts.push(Doc::List { open, items, close });
    }

    fn finish(mut self) -> Doc {
        match self.parts.len() {
            1 => self.parts.pop().expect("one part"),
            _ => Doc::Concat(self.parts),
        }
    }
}

/// A piece of a document waiting to be printed, see [`Doc::layout`].
#[derive(Clone, Copy)]
enum Piece<'d> {
    Doc(&'d Doc),
    Str(&'static str),
    /// A line break, then this many levels of indentation beyond the first line's.
    Newline(usize),
}

impl Doc {
    fn text(s: impl Into<String>) -> Doc {
        Doc::Text(s.into())
    }

    fn cat(parts: impl IntoIterator<Item = Doc>) -> Doc {
        let mut b = DocBuf::default();
        parts.into_iter().for_each(|p| b.doc(p));
        b.finish()
    }

    /// Everything on one line.
    fn flat(&self) -> String {
        fn go(d: &Doc, out: &mut String) {
            match d {
                Doc::Text(t) => out.push_str(t),
                Doc::Concat(parts) => parts.iter().for_each(|p| go(p, out)),
                Doc::List { open, items, close } => {
                    out.push_str(open);
                    for (i, item) in items.iter().enumerate() {
                        if i > 0 {
                            out.push_str(", ");
                        }
                        go(item, out);
                    }
                    out.push_str(close);
                }
            }
        }
        let mut out = String::new();
        go(self, &mut out);
        out
    }

    fn flat_width(&self) -> usize {
        match self {
            Doc::Text(t) => t.width(),
            Doc::Concat(parts) => parts.iter().map(Doc::flat_width).sum(),
            Doc::List { open, items, close } => {
                open.len() + close.len() + 2 * (items.len() - 1) + items.iter().map(Doc::flat_width).sum::<usize>()
            }
        }
    }

    /// The lines of the document when its first line starts at column `start` (after the
    /// indentation the caller prints); later lines start with their indentation relative to
    /// the first line's.
    ///
    /// Lists are decided left to right: one stays on its line if it fits there together
    /// with what follows it up to the next place a line may break (a comma after a broken
    /// list's item, or the opening bracket of a later list), and is broken otherwise.
    fn layout(&self, start: usize) -> Vec<String> {
        let mut lines = vec![String::new()];
        let mut col = start;
        // Indentation (in levels beyond the first line's) of the current line.
        let mut depth = 0;
        // Pieces still to print, the next one last; `true` for those inside a list that
        // stays on one line.
        let mut todo = vec![(Piece::Doc(self), false)];
        while let Some((piece, flat)) = todo.pop() {
            let line = lines.last_mut().expect("never empty");
            match piece {
                Piece::Str(s) => {
                    line.push_str(s);
                    col += s.width();
                }
                Piece::Newline(d) => {
                    depth = d;
                    lines.push(INDENT.repeat(depth));
                    col = start + depth * INDENT.len();
                }
                Piece::Doc(Doc::Text(t)) => {
                    line.push_str(t);
                    col += t.width();
                }
                Piece::Doc(Doc::Concat(parts)) => todo.extend(parts.iter().rev().map(|p| (Piece::Doc(p), flat))),
                Piece::Doc(Doc::List { open, items, close }) => {
                    if flat || fits(MAX_WIDTH.saturating_sub(col), piece, &todo) {
                        todo.push((Piece::Str(close), true));
                        for (i, item) in items.iter().enumerate().rev() {
                            todo.push((Piece::Doc(item), true));
                            if i > 0 {
                                todo.push((Piece::Str(", "), true));
                            }
                        }
                        todo.push((Piece::Str(open), true));
                    } else {
                        todo.push((Piece::Str(close), false));
                        todo.push((Piece::Newline(depth), false));
                        for item in items.iter().rev() {
                            todo.push((Piece::Str(","), false));
                            todo.push((Piece::Doc(item), false));
                            todo.push((Piece::Newline(depth + 1), false));
                        }
                        todo.push((Piece::Str(open), false));
                    }
                }
            }
        }
        lines
    }
}

/// Does `piece` fit in `room` columns on one line, together with what follows it in `todo`
/// up to the next place a line may break?
fn fits(room: usize, piece: Piece, todo: &[(Piece, bool)]) -> bool {
    let mut room = room as isize;
    if let Some(done) = measure(piece, true, &mut room) {
        return done;
    }
    for &(p, flat) in todo.iter().rev() {
        if let Some(done) = measure(p, flat, &mut room) {
            return done;
        }
    }
    true
}

/// Take the width of `piece` off `room`. `Some(fits)` once the answer is known: at a
/// place where the line may break, or when there is no room left.
fn measure(piece: Piece, flat: bool, room: &mut isize) -> Option<bool> {
    let width = match piece {
        Piece::Str(s) => s.width(),
        Piece::Newline(_) => return Some(true),
        Piece::Doc(Doc::Text(t)) => t.width(),
        Piece::Doc(Doc::Concat(parts)) => {
            return parts.iter().find_map(|p| measure(Piece::Doc(p), flat, room));
        }
        Piece::Doc(list @ Doc::List { .. }) if flat => list.flat_width(),
        // A list whose layout is not decided yet may break right after its opening bracket.
        Piece::Doc(Doc::List { open, .. }) => {
            *room -= open.width() as isize;
            return Some(*room >= 0);
        }
    };
    *room -= width as isize;
    (*room < 0).then_some(false)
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

    fn peek(&self) -> Option<&'a Comment> {
        self.comments.get(self.next)
    }

    /// Take the next comment if it starts before `pos`.
    fn take_before(&mut self, pos: usize) -> Option<&'a Comment> {
        let c = self.peek().filter(|c| (c.span.start as usize) < pos)?;
        self.next += 1;
        Some(c)
    }

    /// Is there an unprinted comment strictly inside `(open, close)`?
    fn comment_within(&self, open: usize, close: usize) -> bool {
        self.comments[self.next..].iter().map(|c| c.span.start as usize).take_while(|&s| s < close).any(|s| s > open)
    }

    /// Where the code of `span` ends. The parser's spans of rules that end in an optional or
    /// repeated part (`props?`, an expression's operator loop) run on over the whitespace and
    /// comments pest skipped while looking for that part, so strip those again.
    fn end_of(&self, span: Span) -> usize {
        let start = span.start as usize;
        let mut end = span.end as usize;
        loop {
            end = start + self.src.get(start..end).unwrap_or("").trim_end().len();
            // If `end` now falls in the last comment before it (a line comment's span also
            // covers the blanks after its text), the code stopped before that comment.
            let i = self.comments.partition_point(|c| (c.span.start as usize) < end);
            match i.checked_sub(1).map(|i| &self.comments[i]) {
                Some(c) if c.span.start as usize >= start && c.span.end as usize >= end => end = c.span.start as usize,
                _ => return end,
            }
        }
    }

    /// Keep (at most) one blank line if the source had one before `pos`.
    fn blank_line_before(&mut self, pos: usize) {
        if !self.fresh && self.src.get(self.last_end..pos).is_some_and(has_blank_line) {
            self.out.push('\n');
        }
    }

    /// Comments before `pos` on lines of their own, with the blank lines around them.
    fn own_line_comments(&mut self, pos: usize) {
        while let Some(c) = self.take_before(pos) {
            self.blank_line_before(c.span.start as usize);
            self.line(&c.text);
            self.last_end = c.span.end as usize;
        }
    }

    /// Comments inside a statement header, which is printed on one line: they go above it.
    fn moved_comments(&mut self, pos: usize) {
        while let Some(c) = self.take_before(pos) {
            self.line(&c.text);
        }
    }

    /// Comments right after `last_end` on the same source line, with nothing but blanks (or
    /// a property's comma) before them, stay at the end of the line just printed. `bound` is
    /// where the enclosing block ends.
    fn trailing_comments(&mut self, bound: usize) {
        while let Some(c) = self.peek() {
            let start = c.span.start as usize;
            let adjacent = |gap: &str| gap.chars().all(|ch| matches!(ch, ' ' | '\t' | ','));
            if start >= bound || !self.src.get(self.last_end..start).is_some_and(adjacent) {
                break;
            }
            self.out.pop(); // the line's '\n'
            self.out.push(' ');
            self.out.push_str(&c.text);
            self.out.push('\n');
            self.last_end = c.span.end as usize;
            self.next += 1;
        }
    }

    /// The statements of a file or block; `end` is where the block closes.
    fn items(&mut self, items: &[Item], end: usize) {
        for item in items {
            let start = item.span.start as usize;
            self.own_line_comments(start);
            self.blank_line_before(start);
            self.item(item);
            self.last_end = self.end_of(item.span);
            self.trailing_comments(end);
        }
        self.own_line_comments(end);
    }


    /// Print `doc` from the current indentation on, breaking its lists where needed.
    fn emit(&mut self, doc: &Doc) {
        for line in doc.layout(self.depth * INDENT.len()) {
            self.line(&line);
        }
    }

    fn item(&mut self, item: &Item) {
        match &item.kind {
            ItemKind::Template { name, params, body } => {
                let mut head = DocBuf::default();
                head.push_str("template ");
                head.push_str(&name.name);
                head.list("(", params, ")", |out, p| {
                    out.push_str(&p.name.name);
                    if let Some(d) = &p.default {
                        out.push_str(" = ");
                        expr_into(out, d, true);
                    }
                });
                head.push(' ');
                self.compound(head.finish(), body);
            }
            ItemKind::Group { name, body } => self.compound(Doc::text(format!("group {} ", name_text(name))), body),
            ItemKind::For { var, iter, filter, body } => {
                let mut head = DocBuf::default();
                head.push_str(&format!("for {} in ", var.name));
                match iter {
                    Iterable::Range(a, b) => range_into(&mut head, a, b),
                    Iterable::Expr(e) => expr_into(&mut head, e, true),
                }
                if let Some(f) = filter {
                    head.push_str(" if ");
                    expr_into(&mut head, f, true);
                }
                head.push(' ');
                self.compound(head.finish(), body);
            }
            ItemKind::If { .. } => self.if_chain(item),
            _ => self.simple(item),
        }
    }

    /// A statement ending in one block.
    fn compound(&mut self, head: Doc, body: &Block) {
        self.moved_comments(body.span.start as usize);
        let close = self.block(head, body, body.span.end as usize);
        self.emit(&close);
    }

    /// Print `head {`, the block's statements and comments before `bound`, and return what
    /// starts the closing line (`}`), for the caller to finish (`} else {`).
    /// A block with nothing in it stays on the opening line: `head {}`.
    fn block(&mut self, head: Doc, body: &Block, bound: usize) -> Doc {
        if body.items.is_empty() && self.peek().is_none_or(|c| c.span.start as usize >= bound) {
            return Doc::cat([head, Doc::text("{}")]);
        }
        self.emit(&Doc::cat([head, Doc::text("{")]));
        self.depth += 1;
        self.fresh = true;
        self.last_end = body.span.start as usize + 1;
        self.items(&body.items, bound);
        self.depth -= 1;
        Doc::text("}")
    }

    /// `if … { } else if … { } else { }`. Comments between a `}` and the next `{` are printed
    /// at the end of the block before them: there is no line of their own to put them on.
    fn if_chain(&mut self, item: &Item) {
        let mut head = DocBuf::default();
        let mut current = item;
        loop {
            let ItemKind::If { cond, then, otherwise } = &current.kind else {
                unreachable!("else-if holds an if statement")
            };
            if std::ptr::eq(current, item) {
                self.moved_comments(then.span.start as usize);
            }
            head.push_str("if ");
            expr_into(&mut head, cond, true);
            head.push(' ');
            let bound = match otherwise {
                None => then.span.end as usize,
                Some(Else::Block(b)) => b.span.start as usize,
                Some(Else::If(next)) => match &next.kind {
                    ItemKind::If { then, .. } => then.span.start as usize,
                    _ => unreachable!("else-if holds an if statement"),
                },
            };
            let close = self.block(head.finish(), then, bound);
            match otherwise {
                None => return self.emit(&close),
                Some(Else::Block(b)) => {
                    let close = self.block(Doc::cat([close, Doc::text(" else ")]), b, b.span.end as usize);
                    return self.emit(&close);
                }
                Some(Else::If(next)) => {
                    head = DocBuf::default();
                    head.doc(close);
                    head.push_str(" else ");
                    current = next;
                }
            }
        }
    }

    /// A statement without a block: a header, then perhaps properties.
    fn simple(&mut self, item: &Item) {
        let (head, props) = header(item);
        let end = self.end_of(item.span);
        let Some(props) = props else {
            self.moved_comments(end);
            return self.emit(&head);
        };
        let (open, close) = (props.span.start as usize, props.span.end as usize);
        // A comment inside the braces needs lines of its own, so it forces the block layout.
        let commented = self.comment_within(open, close);
        if !commented && props.props.is_empty() {
            self.moved_comments(end);
            return self.emit(&Doc::cat([head, Doc::text(" {}")]));
        }
        if !commented && props.props.len() <= MAX_INLINE_PROPS {
            let list: Vec<String> = props.props.iter().map(|p| prop_doc(p).flat()).collect();
            let inline = format!("{} {{ {} }}", head.flat(), list.join(", "));
            if self.depth * INDENT.len() + inline.width() <= MAX_WIDTH {
                self.moved_comments(end);
                return self.line(&inline);
            }
        }
        self.moved_comments(open);
        self.emit(&Doc::cat([head, Doc::text(" {")]));
        self.depth += 1;
        self.fresh = true;
        self.last_end = open + 1;
        for p in &props.props {
            let start = p.span.start as usize;
            self.own_line_comments(start);
            self.blank_line_before(start);
            let end = self.end_of(p.span);
            self.moved_comments(end);
            self.emit(&prop_doc(p));
            self.last_end = end;
            self.trailing_comments(close);
        }
        self.own_line_comments(close);
        self.depth -= 1;
        self.line("}");
    }
}

/// A line break, optional spaces, and another line break.
fn has_blank_line(gap: &str) -> bool {
    let mut after_newline = false;
    for c in gap.chars() {
        match c {
            '\n' if after_newline => return true,
            '\n' => after_newline = true,
            ' ' | '\t' | '\r' => {}
            _ => after_newline = false,
        }
    }
    false
}

/// The layout of a block-less statement before its properties, and the properties.
fn header(item: &Item) -> (Doc, Option<&Props>) {
    use ItemKind as K;
    let text = |s: String| Doc::Text(s);
    let decl = |kw: &str, name: &Name| text(format!("{kw} {}", name_text(name)));
    let with_expr = |head: String, e: &Expr| {
        let mut out = DocBuf::default();
        out.push_str(&head);
        expr_into(&mut out, e, true);
        out.finish()
    };
    match &item.kind {
        K::Model { name, props } => (text(format!("model {}", name.name)), props.as_ref()),
        K::Use { path } => (text(format!("use {}", string_text(&path.value))), None),
        K::Table { name, path } => (text(format!("table {} = {}", name.name, string_text(&path.value))), None),
        K::Dataset { name, path, props } => {
            (text(format!("dataset {} = {}", name.name, string_text(&path.value))), props.as_ref())
        }
        K::Const { name, value } => (with_expr(format!("const {} = ", name.name), value), None),
        K::Param { name, value, props } => (with_expr(format!("param {} = ", name_text(name)), value), props.as_ref()),
        K::Fn { name, params, body } => {
            // No trailing comma is allowed after the last parameter, so the list stays whole.
            let params: Vec<&str> = params.iter().map(|p| p.name.as_str()).collect();
            (with_expr(format!("fn {}({}) = ", name.name, params.join(", ")), body), None)
        }
        K::Ensemble { name, props } => (decl("ensemble", name), props.as_ref()),
        K::Node { name, props } => (decl("node", name), props.as_ref()),
        K::Population { name, props } => (decl("population", name), props.as_ref()),
        K::Synapses { name, pre, post, props } => {
            let head = format!("synapses {}: {} -> {}", name_text(name), endpoint_text(pre), endpoint_text(post));
            (text(head), props.as_ref())
        }
        K::Input { name, size, props } | K::Output { name, size, props } => {
            let kw = if matches!(item.kind, K::Input { .. }) { "input" } else { "output" };
            let mut head = DocBuf::default();
            head.push_str(&format!("{kw} {}", name.name));
            if let Some(size) = size {
                head.push('[');
                expr_into(&mut head, size, true);
                head.push(']');
            }
            (head.finish(), props.as_ref())
        }
        K::Net { name, template, args } => {
            let mut head = DocBuf::default();
            head.push_str(&format!("net {} = {}", name_text(name), template.name));
            args_into(&mut head, args);
            (head.finish(), None)
        }
        K::Probe { name, target, props } => {
            let head = match name {
                Some(n) => format!("probe {} = {}", name_text(n), endpoint_text(target)),
                None => format!("probe {}", endpoint_text(target)),
            };
            (text(head), props.as_ref())
        }
        K::Train { name, props } => (text(format!("train {}", name.name)), Some(props)),
        K::Conn { name, pre, post, function, props } => {
            let mut head = String::new();
            if let Some(n) = name {
                head = format!("conn {} = ", name_text(n));
            }
            head.push_str(&format!("{} -> {}", endpoint_text(pre), endpoint_text(post)));
            let head = match function {
                Some(f) => with_expr(head + " : ", f),
                None => text(head),
            };
            (head, props.as_ref())
        }
        K::Template { .. } | K::Group { .. } | K::For { .. } | K::If { .. } => {
            unreachable!("statements with blocks are printed by Printer::item")
        }
    }
}

fn prop_doc(p: &Prop) -> Doc {
    let mut out = DocBuf::default();
    out.push_str(&p.key.name);
    out.push_str(" = ");
    expr_into(&mut out, &p.value, true);
    out.finish()
}

/// Names and endpoints are always printed on one line.
fn name_text(n: &Name) -> String {
    let mut out = DocBuf::default();
    out.push_str(&n.ident.name);
    if !n.index.is_empty() {
        out.push('[');
        for (i, e) in n.index.iter().enumerate() {
            if i > 0 {
                out.push_str(", ");
            }
            expr_into(&mut out, e, true);
        }
        out.push(']');
    }
    out.finish().flat()
}

fn endpoint_text(ep: &Endpoint) -> String {
    let mut out = DocBuf::default();
    out.push_str(&ep.root.name);
    for seg in &ep.segments {
        match seg {
            Segment::Index(e) => {
                out.push('[');
                expr_into(&mut out, e, true);
                out.push(']');
            }
            Segment::Range(a, b) => {
                out.push('[');
                range_into(&mut out, a, b);
                out.push(']');
            }
            Segment::Member(m) => {
                out.push('.');
                out.push_str(&m.name);
            }
        }
    }
    out.finish().flat()
}

/// `a..b`: nothing in an expression continues with `..`, so neither end needs parentheses.
fn range_into(out: &mut DocBuf, a: &Expr, b: &Expr) {
    expr_into(out, a, true);
    out.push_str("..");
    expr_into(out, b, true);
}

fn string_text(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

fn args_into(out: &mut DocBuf, args: &[Arg]) {
    out.list("(", args, ")", |out, a| {
        if let Some(n) = &a.name {
            out.push_str(&n.name);
            out.push_str(" = ");
        }
        expr_into(out, &a.value, true);
    });
}

fn expr_doc(e: &Expr) -> Doc {
    let mut out = DocBuf::default();
    expr_into(&mut out, e, true);
    out.finish()
}

/// Print `e`. `tail` says nothing of the enclosing expression follows it: a lambda body or
/// an `else` branch extends as far right as it can, so when something does follow, such an
/// expression must be parenthesised to end where the tree says it ends.
fn expr_into(out: &mut DocBuf, e: &Expr, tail: bool) {
    match &e.kind {
        ExprKind::Number { text, .. } => out.push_str(text),
        ExprKind::Quantity { text, unit, .. } => {
            out.push_str(text);
            out.push(' ');
            out.push_str(unit.text());
        }
        ExprKind::Str(s) => out.push_str(&string_text(s)),
        ExprKind::Bool(b) => out.push_str(if *b { "true" } else { "false" }),
        ExprKind::Ident(name) => out.push_str(name),
        ExprKind::Vector(items) => out.list("[", items, "]", |out, e| expr_into(out, e, true)),
        ExprKind::Unary(op, x) => {
            out.push(match op {
                UnOp::Neg => '-',
                UnOp::Not => '!',
            });
            // Only `^` binds tighter than a prefix operator.
            let parens = matches!(&x.kind, ExprKind::Binary(b, ..) if b.precedence() < UNARY_PRECEDENCE);
            operand_into(out, x, parens, tail);
        }
        ExprKind::Binary(op, l, r) => {
            let prec = op.precedence();
            let left_parens = match &l.kind {
                ExprKind::Binary(o, ..) => o.precedence() < prec || (o.precedence() == prec && op.right_assoc()),
                // `(-x)^2`: `-x^2` is `-(x^2)`.
                ExprKind::Unary(..) => UNARY_PRECEDENCE < prec,
                _ => false,
            };
            operand_into(out, l, left_parens, false);
            if *op == BinOp::Pow {
                out.push('^');
            } else {
                out.push(' ');
                out.push_str(op.text());
                out.push(' ');
            }
            // A prefix operator on the right is fine as is: it takes only what binds tighter.
            let right_parens = matches!(&r.kind,
                ExprKind::Binary(o, ..) if o.precedence() < prec || (o.precedence() == prec && !op.right_assoc()));
            operand_into(out, r, right_parens, tail);
        }
        ExprKind::Call { callee, args } => {
            postfix_base_into(out, callee);
            args_into(out, args);
        }
        ExprKind::Index(base, index) => {
            postfix_base_into(out, base);
            out.push('[');
            expr_into(out, index, true);
            out.push(']');
        }
        ExprKind::Member(base, member) => {
            postfix_base_into(out, base);
            out.push('.');
            out.push_str(&member.name);
        }
        ExprKind::If { cond, then, otherwise } => {
            // `then` and `else` close the first two parts, so only the last is open-ended.
            out.push_str("if ");
            expr_into(out, cond, true);
            out.push_str(" then ");
            expr_into(out, then, true);
            out.push_str(" else ");
            expr_into(out, otherwise, tail);
        }
        ExprKind::Lambda { params, body } => {
            match params.as_slice() {
                [one] => out.push_str(&one.name),
                // No trailing comma is allowed here either: the parameters stay on one line.
                _ => {
                    let names: Vec<&str> = params.iter().map(|p| p.name.as_str()).collect();
                    out.push_str(&format!("({})", names.join(", ")));
                }
            }
            out.push_str(" => ");
            expr_into(out, body, tail);
        }
        ExprKind::Paren(x) => {
            out.push('(');
            expr_into(out, x, true);
            out.push(')');
        }
    }
}

fn operand_into(out: &mut DocBuf, e: &Expr, parens: bool, tail: bool) {
    let open_ended = matches!(e.kind, ExprKind::If { .. } | ExprKind::Lambda { .. });
    if parens || (open_ended && !tail) {
        out.push('(');
        expr_into(out, e, true);
        out.push(')');
    } else {
        expr_into(out, e, tail);
    }
}

/// The expression a call, index or member applies to: operators bind looser than postfix.
fn postfix_base_into(out: &mut DocBuf, e: &Expr) {
    let parens = matches!(e.kind, ExprKind::Unary(..) | ExprKind::Binary(..));
    operand_into(out, e, parens, false);
}


#[cfg(test)]
mod tests {
    use super::*;
    use crate::syntax::parse_expr;

    fn fmt(src: &str) -> String {
        format_source(FileId(0), src).unwrap_or_else(|d| panic!("{}", d.message))
    }

    /// Formats `src`, checks the output is a fixed point with the same meaning, returns it.
    fn check(src: &str) -> String {
        let out = fmt(src);
        assert_eq!(fmt(&out), out, "not idempotent; first output:\n{out}");
        let before = parse(FileId(0), src).unwrap();
        let after = parse(FileId(0), &out).unwrap_or_else(|d| panic!("{}\n{out}", d.message));
        assert_eq!(before, after, "meaning changed:\n{out}");
        let texts = |s: &str| comments::collect(FileId(0), s).into_iter().map(|c| c.text).collect::<Vec<_>>();
        assert_eq!(texts(src), texts(&out), "comments changed:\n{out}");
        out
    }

    fn ex(kind: ExprKind) -> Expr {
        Expr { kind, span: Span::default() }
    }
    fn id(n: &str) -> Expr {
        ex(ExprKind::Ident(n.into()))
    }
    fn bin(op: BinOp, a: Expr, b: Expr) -> Expr {
        ex(ExprKind::Binary(op, Box::new(a), Box::new(b)))
    }
    fn neg(a: Expr) -> Expr {
        ex(ExprKind::Unary(UnOp::Neg, Box::new(a)))
    }
    fn lambda(p: &str, body: Expr) -> Expr {
        ex(ExprKind::Lambda { params: vec![Ident { name: p.into(), span: Span::default() }], body: Box::new(body) })
    }

    /// Printed text of a synthetic tree, and a check that it parses back to that tree with
    /// the inserted parentheses removed.
    fn print_synthetic(e: &Expr) -> String {
        fn strip(e: &Expr) -> Expr {
            let b = |x: &Expr| Box::new(strip(x));
            let kind = match &e.kind {
                ExprKind::Paren(x) => return strip(x),
                ExprKind::Unary(op, x) => ExprKind::Unary(*op, b(x)),
                ExprKind::Binary(op, l, r) => ExprKind::Binary(*op, b(l), b(r)),
                ExprKind::Lambda { params, body } => ExprKind::Lambda { params: params.clone(), body: b(body) },
                ExprKind::If { cond, then, otherwise } => {
                    ExprKind::If { cond: b(cond), then: b(then), otherwise: b(otherwise) }
                }
                ExprKind::Call { callee, args } => ExprKind::Call {
                    callee: b(callee),
                    args: args.iter().map(|a| Arg { name: a.name.clone(), value: strip(&a.value) }).collect(),
                },
                ExprKind::Index(x, i) => ExprKind::Index(b(x), b(i)),
                ExprKind::Member(x, m) => ExprKind::Member(b(x), m.clone()),
                k => k.clone(),
            };
            ex(kind)
        }
        let text = format_expr(e);
        let back = parse_expr(FileId(0), &text).unwrap_or_else(|d| panic!("{text}: {}", d.message));
        assert_eq!(strip(&back), strip(e), "{text}");
        text
    }

    #[test]
    fn expressions_print_canonically() {
        let cases = [
            ("1+2*3^2^2", "1 + 2 * 3^2^2"),
            ("-x ^ 2", "-x^2"),
            ("(-x)^2", "(-x)^2"),
            ("a-(b-c)", "a - (b - c)"),
            ("!c&&a<=b||d!=e", "!c && a <= b || d != e"),
            ("uniform(200Hz,high=400  Hz)", "uniform(200 Hz, high = 400 Hz)"),
            ("(t,x)=>if t<10ms then x else 0", "(t, x) => if t < 10 ms then x else 0"),
            ("x=>[x[1],-x[0],]", "x => [x[1], -x[0]]"),
            ("() => 1e-4 * 10_000", "() => 1e-4 * 10_000"),
            ("grasp[a].min[p]", "grasp[a].min[p]"),
            ("f()(2).y", "f()(2).y"),
            (r#""a\"b\\c\nd	e""#, r#""a\"b\\c\nd\te""#),
            ("a - -b", "a - -b"),
            ("2^-x", "2^-x"),
        ];
        for (src, want) in cases {
            let e = parse_expr(FileId(0), src).unwrap();
            assert_eq!(format_expr(&e), want, "{src}");
            assert_eq!(parse_expr(FileId(0), want).unwrap(), e, "{want}");
        }
    }

    #[test]
    fn synthetic_trees_get_the_parentheses_they_need() {
        let (a, b, c) = (id("a"), id("b"), id("c"));
        let cases = [
            (bin(BinOp::Mul, bin(BinOp::Add, a.clone(), b.clone()), c.clone()), "(a + b) * c"),
            (bin(BinOp::Sub, a.clone(), bin(BinOp::Sub, b.clone(), c.clone())), "a - (b - c)"),
            (bin(BinOp::Pow, bin(BinOp::Pow, a.clone(), b.clone()), c.clone()), "(a^b)^c"),
            (bin(BinOp::Pow, a.clone(), bin(BinOp::Pow, b.clone(), c.clone())), "a^b^c"),
            (bin(BinOp::Pow, neg(a.clone()), b.clone()), "(-a)^b"),
            (neg(bin(BinOp::Mul, a.clone(), b.clone())), "-(a * b)"),
            (neg(bin(BinOp::Pow, a.clone(), b.clone())), "-a^b"),
            (bin(BinOp::Add, lambda("x", id("x")), c.clone()), "(x => x) + c"),
            (bin(BinOp::Add, c.clone(), lambda("x", id("x"))), "c + x => x"),
            (bin(BinOp::Add, neg(lambda("x", id("x"))), c.clone()), "-(x => x) + c"),
            (
                ex(ExprKind::Member(
                    Box::new(bin(BinOp::Add, a.clone(), b.clone())),
                    Ident { name: "y".into(), span: Span::default() },
                )),
                "(a + b).y",
            ),
            (
                ex(ExprKind::Call {
                    callee: Box::new(lambda("x", id("x"))),
                    args: vec![Arg { name: None, value: c.clone() }],
                }),
                "(x => x)(c)",
            ),
            (
                bin(
                    BinOp::Mul,
                    ex(ExprKind::If {
                        cond: Box::new(a.clone()),
                        then: Box::new(b.clone()),
                        otherwise: Box::new(c.clone()),
                    }),
                    a.clone(),
                ),
                "(if a then b else c) * a",
            ),
        ];
        for (e, want) in cases {
            assert_eq!(print_synthetic(&e), want);
        }
    }

    #[test]
    fn statements_and_layout() {
        let src = r#"
model   m { dt = 1ms, seed = 7 }
use "lib/osc.snn"
table robot="tables/svh.toml"
const T=2 s
fn f(u)=sin(u*pi-pi/2)/2+1/2
input  position[robot.joints]
output command[robot.joints] { ros_topic = "/right_hand/joint_trajectory", ros_field = "positions" }
ensemble finger[p] { neurons = 200 dims = 1 radius = 1 seed = 3 }
node product { size_in = 2, function = (t, x) => x[0] * x[1] }
ensemble e {}
synapses grid_exc:grid->grid{delay=1ms}
conn adapt[j] = err[j] -> ctrl[j] : x => 0 { learn = pes(rate = 1e-4, error = e[j]) }
contact[f]->finger[f].neurons{transform=-3}
emg[0..4] -> d
probe spikes = grid.spikes
train t { data = emg }
net osc[a] = oneshot(period = 2 s, 400)
"#;
        let want = r#"model m { dt = 1 ms, seed = 7 }
use "lib/osc.snn"
table robot = "tables/svh.toml"
const T = 2 s
fn f(u) = sin(u * pi - pi / 2) / 2 + 1 / 2
input position[robot.joints]
output command[robot.joints] { ros_topic = "/right_hand/joint_trajectory", ros_field = "positions" }
ensemble finger[p] {
    neurons = 200
    dims = 1
    radius = 1
    seed = 3
}
node product { size_in = 2, function = (t, x) => x[0] * x[1] }
ensemble e {}
synapses grid_exc: grid -> grid { delay = 1 ms }
conn adapt[j] = err[j] -> ctrl[j] : x => 0 { learn = pes(rate = 1e-4, error = e[j]) }
contact[f] -> finger[f].neurons { transform = -3 }
emg[0..4] -> d
probe spikes = grid.spikes
train t { data = emg }
net osc[a] = oneshot(period = 2 s, 400)
"#;
        assert_eq!(check(src), want);
    }

    #[test]
    fn blocks_nest_and_empty_ones_stay_closed() {
        let src =
            "for j in robot.joints if j.primitive != \"none\" { position[j] -> a : x => x * 2 { synapse = 10 ms } }\n\
                   for i in 0..5 { group g[i] { ensemble s[i] { neurons = 100 } } }\n\
                   if a { } else if b { probe x } else { }\n\
                   template osc(period, neurons = 400,) { input start output u }\n\
                   group empty {}";
        let want = r#"for j in robot.joints if j.primitive != "none" {
    position[j] -> a : x => x * 2 { synapse = 10 ms }
}
for i in 0..5 {
    group g[i] {
        ensemble s[i] { neurons = 100 }
    }
}
if a {} else if b {
    probe x
} else {}
template osc(period, neurons = 400) {
    input start
    output u
}
group empty {}
"#;
        assert_eq!(check(src), want);
    }

    #[test]
    fn blank_lines_are_kept_but_collapsed() {
        let src = "\n\nmodel m\n\n\n\nconst a = 1\nconst b = 2\n   \n  \nfor i in 0..2 {\n\n  probe a\n\n\n  probe b\n\n}\n\n";
        assert_eq!(
            check(src),
            "model m\n\nconst a = 1\nconst b = 2\n\nfor i in 0..2 {\n    probe a\n\n    probe b\n}\n"
        );
    }

    #[test]
    fn comments_keep_their_place() {
        let src = r#"// header

model m // trailing
/* before a */ const a = 1 /* after a */ /* again */
const b = 1 + // inside b
    2
ensemble finger[p] {
    neurons = 200   // count

    // about rates
    max_rates = uniform(200 Hz, 400 Hz)
    // end of props
}
for i in 0..2 { // opening
    probe a
    // closing
} // after for
if c {
    probe a
} // between
else {
}
node n { /* lone */ }
// last
"#;
        let want = r#"// header

model m // trailing
/* before a */
const a = 1 /* after a */ /* again */
// inside b
const b = 1 + 2
ensemble finger[p] {
    neurons = 200 // count

    // about rates
    max_rates = uniform(200 Hz, 400 Hz)
    // end of props
}
for i in 0..2 {
    // opening
    probe a
    // closing
} // after for
if c {
    probe a
    // between
} else {}
node n {
    /* lone */
}
// last
"#;
        assert_eq!(check(src), want);
    }

    #[test]
    fn odd_comment_spots_are_stable() {
        for src in [
            "if a {} /* x */ else if /* y */ b { probe p } /* z */ else /* w */ {}",
            "ensemble /* n */ a[/* i */ i] { neurons = /* v */ 1 }",
            "/* multi\n   line */ const a = [1, /* in vec */ 2] /* trailing\n multi */\nconst b = 2",
            "template t(a = 1 /* d */) { /* only */ }",
            "group g { probe a } // c\n// d\n\n\n// e\n",
            "// only a comment",
            "const a = 1 // blanks after   \nconst b = 2 // crlf\r\nconst c = 3",
            "const s = \"//not a comment\" // but this is",
        ] {
            check(src);
        }
        assert_eq!(
            fmt("const a = 1 // blanks after   \nconst b = 2 // crlf\r\nconst c = 3"),
            "const a = 1 // blanks after\nconst b = 2 // crlf\nconst c = 3\n"
        );
        assert_eq!(fmt(""), "");
        assert_eq!(fmt("// c"), "// c\n");
    }

    #[test]
    fn long_or_many_properties_go_one_per_line() {
        let long = format!("node n {{ function = t => {} }}", "t + ".repeat(30) + "t");
        assert!(check(&long).starts_with("node n {\n    function = t => t + t"));
        // Indentation counts towards the width.
        let body = format!("ensemble eee {{ neurons = {} }}", "1 + ".repeat(18) + "1");
        assert_eq!(body.len(), 100);
        assert_eq!(check(&body).lines().count(), 1);
        assert_eq!(check(&format!("group g {{ {body} }}")).lines().count(), 5);
    }

    #[test]
    fn syntax_errors_are_reported() {
        let d = format_source(FileId(0), "ensemble a { neurons = }").unwrap_err();
        assert_eq!(d.code, "E0101");
    }

    #[test]
    fn format_file_prints_trees_without_source() {
        let tree = parse(FileId(0), "model m\n\n// gone\nconst a = (1 + 2) * 3").unwrap();
        assert_eq!(format_file(&tree), "model m\nconst a = (1 + 2) * 3\n");
    }
}
