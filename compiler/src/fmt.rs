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

use crate::diag::Diagnostic;
use crate::front::syntax::ast::*;
use crate::front::syntax::comments::{self, Comment};
use crate::front::syntax::parse;
use crate::source::{FileId, Span};
use unicode_width::UnicodeWidthStr;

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

/// The layout of a statement's line(s): text, and the lists that may be broken.
#[derive(Debug)]
enum Doc {
    Text(String),
    Concat(Vec<Doc>),
    List(List),
}

/// `open item, item close` on one line, or broken: `open`, each item on a line of its own
/// one level deeper and followed by a comma, the `end` comments, then `close` at the
/// indentation of the opening line. Never empty: an empty list is just text.
#[derive(Debug)]
struct List {
    open: &'static str,
    items: Vec<ListItem>,
    /// Comments after the last item, each on a line of its own.
    end: Vec<String>,
    close: &'static str,
    /// It holds a comment, so it must break (and so must every list around it).
    forced: bool,
}

#[derive(Debug)]
struct ListItem {
    /// Comments on lines of their own before the item.
    leading: Vec<String>,
    doc: Doc,
    /// Comments after the item's comma, each with a space before it.
    trailing: String,
    /// `trailing` ends in a line comment: nothing more can follow on the line.
    closed: bool,
}

impl ListItem {
    fn trail(&mut self, comment: &str) {
        self.trailing.push(' ');
        self.trailing.push_str(comment);
        self.closed = comment.starts_with("//");
    }
}

/// Builds a [`Doc`] left to right.
#[derive(Default)]
struct DocBuf {
    parts: Vec<Doc>,
    /// Everything is to stay on one line: lists become text and take no comments.
    flat: bool,
    /// Comments met before the first list in this part of the line; they go above it.
    leading: Vec<String>,
    /// Where in the source the last list ends, once it has taken its comments.
    after_list: Option<usize>,
}

impl DocBuf {
    fn flat() -> DocBuf {
        DocBuf { flat: true, ..DocBuf::default() }
    }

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

    /// The last list, which (see the module documentation) is the one that can break.
    fn last_list(&mut self) -> Option<&mut List> {
        self.parts.iter_mut().rev().find_map(|p| match p {
            Doc::List(l) => Some(l),
            _ => None,
        })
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
    Str(&'d str),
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

    /// Does it hold a list that must break?
    fn forced(&self) -> bool {
        match self {
            Doc::Text(_) => false,
            Doc::Concat(parts) => parts.iter().any(Doc::forced),
            Doc::List(l) => l.forced,
        }
    }

    /// Everything on one line (comments in lists left out).
    fn flat(&self) -> String {
        fn go(d: &Doc, out: &mut String) {
            match d {
                Doc::Text(t) => out.push_str(t),
                Doc::Concat(parts) => parts.iter().for_each(|p| go(p, out)),
                Doc::List(l) => {
                    out.push_str(l.open);
                    for (i, item) in l.items.iter().enumerate() {
                        if i > 0 {
                            out.push_str(", ");
                        }
                        go(&item.doc, out);
                    }
                    out.push_str(l.close);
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
            Doc::List(l) => {
                let items: usize = l.items.iter().map(|i| i.doc.flat_width()).sum();
                l.open.width() + items + 2 * (l.items.len() - 1) + l.close.width()
            }
        }
    }

    /// The lines of the document when its first line starts at column `start` (after the
    /// indentation the caller prints); later lines start with their indentation relative to
    /// the first line's.
    ///
    /// Lists are decided left to right. One stays on its line if it fits there together
    /// with what follows it up to the next place the line may break (the comma after an
    /// item of a broken list, or the opening bracket of a later list) and holds no comment;
    /// otherwise it is broken, unless its opening bracket would end past the limit already.
    fn layout(&self, start: usize) -> Vec<String> {
        let mut lines = vec![String::new()];
        let mut col = start;
        // Indentation (in levels beyond the first line's) of the current line.
        let mut depth = 0;
        // Pieces still to print, the next one last; `true` for those inside a list that
        // stays on one line.
        let mut todo = vec![(Piece::Doc(self), false)];
        while let Some((piece, flat)) = todo.pop() {
            let text = match piece {
                Piece::Str(s) => s,
                Piece::Doc(Doc::Text(t)) => t,
                Piece::Newline(d) => {
                    depth = d;
                    lines.push(INDENT.repeat(depth));
                    col = start + depth * INDENT.len();
                    continue;
                }
                Piece::Doc(Doc::Concat(parts)) => {
                    todo.extend(parts.iter().rev().map(|p| (Piece::Doc(p), flat)));
                    continue;
                }
                Piece::Doc(Doc::List(l)) => {
                    let room = MAX_WIDTH.saturating_sub(col);
                    let one_line = flat || fits(room, piece, &todo);
                    if one_line || (!l.forced && l.open.width() > room) {
                        todo.push((Piece::Str(l.close), true));
                        for (i, item) in l.items.iter().enumerate().rev() {
                            todo.push((Piece::Doc(&item.doc), true));
                            if i > 0 {
                                todo.push((Piece::Str(", "), true));
                            }
                        }
                        todo.push((Piece::Str(l.open), true));
                    } else {
                        todo.push((Piece::Str(l.close), false));
                        todo.push((Piece::Newline(depth), false));
                        for comment in l.end.iter().rev() {
                            todo.push((Piece::Str(comment), false));
                            todo.push((Piece::Newline(depth + 1), false));
                        }
                        for item in l.items.iter().rev() {
                            todo.push((Piece::Str(&item.trailing), false));
                            todo.push((Piece::Str(","), false));
                            todo.push((Piece::Doc(&item.doc), false));
                            todo.push((Piece::Newline(depth + 1), false));
                            for comment in item.leading.iter().rev() {
                                todo.push((Piece::Str(comment), false));
                                todo.push((Piece::Newline(depth + 1), false));
                            }
                        }
                        todo.push((Piece::Str(l.open), false));
                    }
                    continue;
                }
            };
            lines.last_mut().expect("never empty").push_str(text);
            col += text.width();
        }
        lines
    }
}

/// Does `piece` fit in `room` columns on one line, together with what follows it in `todo`
/// up to the next place the line may break?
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

/// Take the width of `piece` off `room`. `Some(fits)` once the answer is known: at a place
/// where the line may break, or when there is no room left.
fn measure(piece: Piece, flat: bool, room: &mut isize) -> Option<bool> {
    let width = match piece {
        Piece::Str(s) => s.width(),
        Piece::Newline(_) => return Some(true),
        Piece::Doc(Doc::Text(t)) => t.width(),
        Piece::Doc(Doc::Concat(parts)) => return parts.iter().find_map(|p| measure(Piece::Doc(p), flat, room)),
        Piece::Doc(d @ Doc::List(l)) if flat => {
            if l.forced {
                return Some(false);
            }
            d.flat_width()
        }
        // A list not decided yet may break right after its opening bracket.
        Piece::Doc(Doc::List(l)) => {
            *room -= l.open.width() as isize;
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

    /// Finish a statement header (or a property) built into `out`, which ends at `end` in
    /// the source. The comments met in it outside its lists, and those after them up to
    /// `end`, are printed above it; but if a list holds comments, those after it join its
    /// end, so that they stay after the ones in it.
    fn finish_head(&mut self, mut out: DocBuf, end: usize) -> Doc {
        for c in std::mem::take(&mut out.leading) {
            self.line(&c);
        }
        if out.parts.iter().any(Doc::forced) {
            let mut rest = Vec::new();
            while let Some(c) = self.take_before(end) {
                rest.push(c.text.clone());
            }
            let last = out.last_list().expect("a list holds the comments");
            last.forced |= !rest.is_empty();
            last.end.extend(rest);
        } else {
            self.moved_comments(end);
        }
        out.finish()
    }

    /// The first position from `pos` on that is not blank, a comma or in a comment.
    fn next_code(&self, mut pos: usize) -> usize {
        let bytes = self.src.as_bytes();
        while pos < bytes.len() {
            let i = self.comments.partition_point(|c| (c.span.start as usize) < pos);
            match self.comments.get(i) {
                Some(c) if c.span.start as usize == pos => pos = c.span.end as usize,
                _ if matches!(bytes[pos], b' ' | b'\t' | b'\r' | b'\n' | b',') => pos += 1,
                _ => break,
            }
        }
        pos
    }

    /// Only blanks and commas between the two positions: the same source line.
    fn adjacent(&self, from: usize, to: usize) -> bool {
        self.src.get(from..to).is_some_and(|gap| gap.chars().all(|ch| matches!(ch, ' ' | '\t' | ',')))
    }

    /// A breakable list: `open`, the items printed by `each`, `close`. In the source, the
    /// opening bracket is the first code from `open_from` on, and `bounds` gives where an
    /// item starts and ends.
    ///
    /// A comment before an item (after the opening bracket or the previous item) goes after
    /// the previous item if it followed it on its line, and on a line of its own before the
    /// item otherwise; one in a part of the item that cannot break goes before the item too,
    /// unless the item has a list and it follows that list. Comments after the last item
    /// stay after it on its line or go on lines of their own before `close`.
    #[allow(clippy::too_many_arguments)]
    fn list_into<T>(
        &mut self,
        out: &mut DocBuf,
        open: &'static str,
        close: &'static str,
        items: &[T],
        open_from: usize,
        bounds: impl Fn(&Self, &T) -> (usize, usize),
        mut each: impl FnMut(&mut Self, &mut DocBuf, &T),
    ) {
        if out.flat || items.is_empty() {
            out.push_str(open);
            for (i, item) in items.iter().enumerate() {
                if i > 0 {
                    out.push_str(", ");
                }
                each(self, out, item);
            }
            out.push_str(close);
            return;
        }
        if self.peek().is_some() {
            let open_pos = self.next_code(open_from);
            while let Some(c) = self.take_before(open_pos) {
                // Only `if f(…) {} else if g(…) {` puts two lists on a line, and the block
                // between them takes the comments; but should an earlier list be followed by
                // comments, they join its end, to stay after those in it.
                match out.last_list() {
                    Some(earlier) => {
                        earlier.end.push(c.text.clone());
                        earlier.forced = true;
                    }
                    None => out.leading.push(c.text.clone()),
                }
            }
        }
        let mut built: Vec<ListItem> = Vec::with_capacity(items.len());
        // Where the previous item, or the last comment after it on its line, ends.
        let mut prev_end = None;
        // Comments in the previous item after its list, for lines of their own after it.
        let mut after = Vec::new();
        for item in items {
            let mut leading = std::mem::take(&mut after);
            let mut end = 0;
            if self.peek().is_some() {
                let start;
                (start, end) = bounds(self, item);
                self.comments_between(start, &mut prev_end, built.last_mut(), &mut leading);
            }
            let mut b = DocBuf { leading, ..DocBuf::default() };
            each(self, &mut b, item);
            let mut item = ListItem { leading: Vec::new(), doc: Doc::text(""), trailing: String::new(), closed: false };
            // Comments in the part of the item that cannot break go above it, those after
            // its list after it (on its line if they were on the line the list ends).
            let mut list_end = b.after_list;
            while let Some(c) = self.take_before(end) {
                match list_end {
                    None => b.leading.push(c.text.clone()),
                    Some(e) if after.is_empty() && !item.closed && self.adjacent(e, c.span.start as usize) => {
                        item.trail(&c.text);
                        list_end = Some(c.span.end as usize);
                    }
                    Some(_) => after.push(c.text.clone()),
                }
            }
            prev_end = Some(end);
            item.leading = std::mem::take(&mut b.leading);
            item.doc = b.finish();
            built.push(item);
        }
        let mut end = after;
        if self.peek().is_some() {
            let close_pos = self.next_code(prev_end.unwrap_or(0));
            self.comments_between(close_pos, &mut prev_end, built.last_mut(), &mut end);
            out.after_list = Some(close_pos + 1);
        }
        let forced =
            !end.is_empty() || built.iter().any(|i| !i.leading.is_empty() || !i.trailing.is_empty() || i.doc.forced());
        out.parts.push(Doc::List(List { open, items: built, end, close, forced }));
    }

    /// Sort the comments before `pos` in a list: those on the line of the previous item
    /// (which ends at `prev_end`) go after it, the others into `own_lines`.
    fn comments_between(
        &mut self,
        pos: usize,
        prev_end: &mut Option<usize>,
        mut prev: Option<&mut ListItem>,
        own_lines: &mut Vec<String>,
    ) {
        while let Some(c) = self.take_before(pos) {
            match (prev.as_deref_mut(), *prev_end) {
                (Some(item), Some(e))
                    if own_lines.is_empty() && !item.closed && self.adjacent(e, c.span.start as usize) =>
                {
                    item.trail(&c.text);
                    *prev_end = Some(c.span.end as usize);
                }
                _ => own_lines.push(c.text.clone()),
            }
        }
    }

    fn item(&mut self, item: &Item) {
        match &item.kind {
            ItemKind::Template { name, params, body } => {
                let mut head = DocBuf::default();
                head.push_str("template ");
                head.push_str(&name.name);
                let bounds = |p: &Self, t: &TemplateParam| {
                    let end = t.default.as_ref().map_or(t.name.span, |d| d.span);
                    (t.name.span.start as usize, p.end_of(end))
                };
                let open_from = self.end_of(name.span);
                self.list_into(&mut head, "(", ")", params, open_from, bounds, |p, out, t| {
                    out.push_str(&t.name.name);
                    if let Some(d) = &t.default {
                        out.push_str(" = ");
                        p.expr_into(out, d, true);
                    }
                });
                head.push(' ');
                self.compound(head, body);
            }
            ItemKind::Group { name, body } => {
                let mut head = DocBuf::default();
                head.push_str("group ");
                self.name_into(&mut head, name);
                head.push(' ');
                self.compound(head, body)
            }
            ItemKind::For { var, iter, filter, body } => {
                let mut head = DocBuf::default();
                head.push_str(&format!("for {} in ", var.name));
                match iter {
                    Iterable::Range(a, b) => {
                        self.flat_into(&mut head, a, true);
                        head.push_str("..");
                        self.flat_into(&mut head, b, true);
                    }
                    // Only the last part of the line can break.
                    Iterable::Expr(e) if filter.is_some() => self.flat_into(&mut head, e, true),
                    Iterable::Expr(e) => self.expr_into(&mut head, e, true),
                }
                if let Some(f) = filter {
                    head.push_str(" if ");
                    self.expr_into(&mut head, f, true);
                }
                head.push(' ');
                self.compound(head, body);
            }
            ItemKind::If { .. } => self.if_chain(item),
            _ => self.simple(item),
        }
    }

    /// A statement ending in one block.
    fn compound(&mut self, head: DocBuf, body: &Block) {
        let head = self.finish_head(head, body.span.start as usize);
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
            head.push_str("if ");
            self.expr_into(&mut head, cond, true);
            head.push(' ');
            // After the first `if`, the block before has taken the comments up to here.
            let head_doc = self.finish_head(head, then.span.start as usize);
            let bound = match otherwise {
                None => then.span.end as usize,
                Some(Else::Block(b)) => b.span.start as usize,
                Some(Else::If(next)) => match &next.kind {
                    ItemKind::If { then, .. } => then.span.start as usize,
                    _ => unreachable!("else-if holds an if statement"),
                },
            };
            let close = self.block(head_doc, then, bound);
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
        let mut head = DocBuf::default();
        let props = self.header(item, &mut head);
        let end = self.end_of(item.span);
        let Some(props) = props else {
            let head = self.finish_head(head, end);
            return self.emit(&head);
        };
        let (open, close) = (props.span.start as usize, props.span.end as usize);
        let head = self.finish_head(head, open);
        // A comment inside the braces needs lines of its own, so it forces the block layout.
        let commented = self.comment_within(open, close);
        if !commented && props.props.is_empty() {
            return self.emit(&Doc::cat([head, Doc::text(" {}")]));
        }
        if !commented && !head.forced() && props.props.len() <= MAX_INLINE_PROPS {
            let list: Vec<String> = props.props.iter().map(prop_text).collect();
            let inline = format!("{} {{ {} }}", head.flat(), list.join(", "));
            if self.depth * INDENT.len() + inline.width() <= MAX_WIDTH {
                return self.line(&inline);
            }
        }
        self.emit(&Doc::cat([head, Doc::text(" {")]));
        self.depth += 1;
        self.fresh = true;
        self.last_end = open + 1;
        for p in &props.props {
            let start = p.span.start as usize;
            self.own_line_comments(start);
            self.blank_line_before(start);
            let end = self.end_of(p.span);
            let mut out = DocBuf::default();
            out.push_str(&p.key.name);
            out.push_str(" = ");
            self.expr_into(&mut out, &p.value, true);
            let doc = self.finish_head(out, end);
            self.emit(&doc);
            self.last_end = end;
            self.trailing_comments(close);
        }
        self.own_line_comments(close);
        self.depth -= 1;
        self.line("}");
    }

    /// Build the header of a block-less statement (before its properties) into `out`, and
    /// return the properties.
    fn header<'i>(&mut self, item: &'i Item, out: &mut DocBuf) -> Option<&'i Props> {
        use ItemKind as K;
        match &item.kind {
            K::Model { name, props } => {
                out.push_str(&format!("model {}", name.name));
                props.as_ref()
            }
            K::Use { path } => {
                out.push_str(&format!("use {}", string_text(&path.value)));
                None
            }
            K::Table { name, path } => {
                out.push_str(&format!("table {} = {}", name.name, string_text(&path.value)));
                None
            }
            K::Dataset { name, path, props } => {
                out.push_str(&format!("dataset {} = {}", name.name, string_text(&path.value)));
                props.as_ref()
            }
            K::Const { name, value } => {
                out.push_str(&format!("const {} = ", name.name));
                self.expr_into(out, value, true);
                None
            }
            K::Param { name, value, props } => {
                out.push_str("param ");
                self.name_into(out, name);
                out.push_str(" = ");
                self.expr_into(out, value, true);
                props.as_ref()
            }
            K::Fn { name, params, body } => {
                // No trailing comma may follow the last parameter, so they stay on one line.
                let params: Vec<&str> = params.iter().map(|p| p.name.as_str()).collect();
                out.push_str(&format!("fn {}({}) = ", name.name, params.join(", ")));
                self.expr_into(out, body, true);
                None
            }
            K::Ensemble { name, props } | K::Node { name, props } | K::Population { name, props } => {
                out.push_str(match item.kind {
                    K::Ensemble { .. } => "ensemble ",
                    K::Node { .. } => "node ",
                    _ => "population ",
                });
                self.name_into(out, name);
                props.as_ref()
            }
            K::Synapses { name, pre, post, props } => {
                out.push_str("synapses ");
                self.name_into(out, name);
                out.push_str(": ");
                self.endpoint_into(out, pre);
                out.push_str(" -> ");
                self.endpoint_into(out, post);
                props.as_ref()
            }
            K::Input { name, size, props } | K::Output { name, size, props } => {
                let kw = if matches!(item.kind, K::Input { .. }) { "input" } else { "output" };
                out.push_str(&format!("{kw} {}", name.name));
                if let Some(size) = size {
                    out.push('[');
                    self.flat_into(out, size, true);
                    out.push(']');
                }
                props.as_ref()
            }
            K::Net { name, template, args } => {
                out.push_str("net ");
                self.name_into(out, name);
                out.push_str(" = ");
                out.push_str(&template.name);
                self.args_into(out, args, template.span.end as usize);
                None
            }
            K::Probe { name, target, props } => {
                out.push_str("probe ");
                if let Some(n) = name {
                    self.name_into(out, n);
                    out.push_str(" = ");
                }
                self.endpoint_into(out, target);
                props.as_ref()
            }
            K::Train { name, props } => {
                out.push_str(&format!("train {}", name.name));
                Some(props)
            }
            K::Conn { name, pre, post, function, props } => {
                if let Some(n) = name {
                    out.push_str("conn ");
                    self.name_into(out, n);
                    out.push_str(" = ");
                }
                self.endpoint_into(out, pre);
                out.push_str(" -> ");
                self.endpoint_into(out, post);
                if let Some(f) = function {
                    out.push_str(" : ");
                    self.expr_into(out, f, true);
                }
                props.as_ref()
            }
            K::Template { .. } | K::Group { .. } | K::For { .. } | K::If { .. } => {
                unreachable!("statements with blocks are printed by Printer::item")
            }
        }
    }

    /// Names and endpoints stay on one line.
    fn name_into(&mut self, out: &mut DocBuf, n: &Name) {
        out.push_str(&n.ident.name);
        if !n.index.is_empty() {
            out.push('[');
            for (i, e) in n.index.iter().enumerate() {
                if i > 0 {
                    out.push_str(", ");
                }
                self.flat_into(out, e, true);
            }
            out.push(']');
        }
    }

    fn endpoint_into(&mut self, out: &mut DocBuf, ep: &Endpoint) {
        out.push_str(&ep.root.name);
        for seg in &ep.segments {
            match seg {
                Segment::Index(e) => {
                    out.push('[');
                    self.flat_into(out, e, true);
                    out.push(']');
                }
                // `a..b`: nothing in an expression continues with `..`, so neither end needs
                // parentheses.
                Segment::Range(a, b) => {
                    out.push('[');
                    self.flat_into(out, a, true);
                    out.push_str("..");
                    self.flat_into(out, b, true);
                    out.push(']');
                }
                Segment::Member(m) => {
                    out.push('.');
                    out.push_str(&m.name);
                }
            }
        }
    }

    /// `(args)`; the opening parenthesis is the first code from `open_from` on.
    fn args_into(&mut self, out: &mut DocBuf, args: &[Arg], open_from: usize) {
        let bounds = |p: &Self, a: &Arg| {
            let start = a.name.as_ref().map_or(a.value.span.start, |n| n.span.start);
            (start as usize, p.end_of(a.value.span))
        };
        self.list_into(out, "(", ")", args, open_from, bounds, |p, out, a| {
            if let Some(n) = &a.name {
                out.push_str(&n.name);
                out.push_str(" = ");
            }
            p.expr_into(out, &a.value, true);
        });
    }

    /// Print `e` where it cannot break: followed by more of its expression.
    fn flat_into(&mut self, out: &mut DocBuf, e: &Expr, tail: bool) {
        if out.flat {
            return self.expr_into(out, e, tail);
        }
        let mut b = DocBuf::flat();
        self.expr_into(&mut b, e, tail);
        out.push_str(&b.finish().flat());
    }

    /// Print `e`. `tail` says nothing of the enclosing expression follows it: a lambda body or
    /// an `else` branch extends as far right as it can, so when something does follow, such
    /// an expression must be parenthesised to end where the tree says it ends.
    ///
    /// Only the last part of an expression can break (see the module documentation): the
    /// parts before it are printed with [`Printer::flat_into`].
    fn expr_into(&mut self, out: &mut DocBuf, e: &Expr, tail: bool) {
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
            ExprKind::Vector(items) => {
                let bounds = |p: &Self, e: &Expr| (e.span.start as usize, p.end_of(e.span));
                self.list_into(out, "[", "]", items, e.span.start as usize, bounds, |p, out, e| {
                    p.expr_into(out, e, true)
                });
            }
            ExprKind::Unary(op, x) => {
                out.push(match op {
                    UnOp::Neg => '-',
                    UnOp::Not => '!',
                });
                // Only `^` binds tighter than a prefix operator.
                let parens = matches!(&x.kind, ExprKind::Binary(b, ..) if b.precedence() < UNARY_PRECEDENCE);
                self.operand_into(out, x, parens, tail);
            }
            ExprKind::Binary(op, l, r) => {
                let prec = op.precedence();
                let left_parens = match &l.kind {
                    ExprKind::Binary(o, ..) => o.precedence() < prec || (o.precedence() == prec && op.right_assoc()),
                    // `(-x)^2`: `-x^2` is `-(x^2)`.
                    ExprKind::Unary(..) => UNARY_PRECEDENCE < prec,
                    _ => false,
                };
                let mut left = DocBuf::flat();
                self.operand_into(&mut left, l, left_parens, false);
                out.push_str(&left.finish().flat());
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
                self.operand_into(out, r, right_parens, tail);
            }
            ExprKind::Call { callee, args } => {
                self.postfix_base_into(out, callee);
                self.args_into(out, args, self.end_of(callee.span));
            }
            ExprKind::Index(base, index) => {
                self.postfix_base_into(out, base);
                out.push('[');
                self.flat_into(out, index, true);
                out.push(']');
            }
            ExprKind::Member(base, member) => {
                self.postfix_base_into(out, base);
                out.push('.');
                out.push_str(&member.name);
            }
            ExprKind::If { cond, then, otherwise } => {
                // `then` and `else` close the first two parts, so only the last is open-ended.
                out.push_str("if ");
                self.flat_into(out, cond, true);
                out.push_str(" then ");
                self.flat_into(out, then, true);
                out.push_str(" else ");
                self.expr_into(out, otherwise, tail);
            }
            ExprKind::Lambda { params, body } => {
                match params.as_slice() {
                    [one] => out.push_str(&one.name),
                    // No trailing comma may follow the last parameter either.
                    _ => {
                        let names: Vec<&str> = params.iter().map(|p| p.name.as_str()).collect();
                        out.push_str(&format!("({})", names.join(", ")));
                    }
                }
                out.push_str(" => ");
                self.expr_into(out, body, tail);
            }
            ExprKind::Paren(x) => {
                out.push('(');
                self.expr_into(out, x, true);
                out.push(')');
            }
        }
    }

    fn operand_into(&mut self, out: &mut DocBuf, e: &Expr, parens: bool, tail: bool) {
        let open_ended = matches!(e.kind, ExprKind::If { .. } | ExprKind::Lambda { .. });
        if parens || (open_ended && !tail) {
            out.push('(');
            self.expr_into(out, e, true);
            out.push(')');
        } else {
            self.expr_into(out, e, tail);
        }
    }

    /// The expression a call, index or member applies to: operators bind looser than
    /// postfix. It is followed by more of its expression, so it cannot break.
    fn postfix_base_into(&mut self, out: &mut DocBuf, e: &Expr) {
        let parens = matches!(e.kind, ExprKind::Unary(..) | ExprKind::Binary(..));
        let mut b = DocBuf::flat();
        self.operand_into(&mut b, e, parens, false);
        out.push_str(&b.finish().flat());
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

/// A property on one line.
fn prop_text(p: &Prop) -> String {
    format!("{} = {}", p.key.name, format_expr(&p.value))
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::front::syntax::parse_expr;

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
    fn calls_that_do_not_fit_take_one_argument_per_line() {
        let src = "group reflexes {\n    for c in gains.joints {\n        net control[c] = pi_controller(kp = c.p, \
                   ki = c.i, fast_factor = c.fast_factor, fast_offset = c.fast_offset, effort_radius = \
                   j.effort_limit, tau_fast = gains.tau_fast * 1 s, tau_slow = gains.tau_slow * 1 s, \
                   y_radius = gains.y_radius)\n    }\n}\n";
        let want = r#"group reflexes {
    for c in gains.joints {
        net control[c] = pi_controller(
            kp = c.p,
            ki = c.i,
            fast_factor = c.fast_factor,
            fast_offset = c.fast_offset,
            effort_radius = j.effort_limit,
            tau_fast = gains.tau_fast * 1 s,
            tau_slow = gains.tau_slow * 1 s,
            y_radius = gains.y_radius,
        )
    }
}
"#;
        assert_eq!(check(src), want);
        // Up to 100 columns stay on one line, one more breaks.
        let fits = format!("const aaaaaa = f({})", ["argument_0"; 7].join(", "));
        assert_eq!(fits.len(), 100);
        assert_eq!(check(&fits), fits.clone() + "\n");
        let over = fits.replace("f(", "ff(");
        assert_eq!(check(&over), format!("const aaaaaa = ff(\n{}\n)\n", ["    argument_0,"; 7].join("\n")));
        // Template parameters break the same way.
        let src = format!("template t({}) {{}}", ["parameter = 100 ms"; 6].join(", "));
        assert_eq!(check(&src), format!("template t(\n{}\n) {{}}\n", ["    parameter = 100 ms,"; 6].join("\n")));
    }

    #[test]
    fn vectors_that_do_not_fit_take_one_element_per_line_and_matrices_one_row() {
        let rows = [
            "[1, 0, 0]",
            "[0, 1, 0]",
            "[0, 0, 1]",
            "[1, 1, 0]",
            "[0, 1, 1]",
            "[1, 0, 1]",
            "[1, 1, 1]",
            "[0, 0, 0]",
            "[2, 0, 0]",
            "[0, 2, 0]",
            "[0, 0, 2]",
            "[2, 2, 0]",
            "[0, 2, 2]",
            "[2, 0, 2]",
            "[2, 2, 2]",
        ];
        let src = format!("a -> b {{ transform = [{}] }}", rows.join(", "));
        let want = r#"a -> b {
    transform = [
        [1, 0, 0],
        [0, 1, 0],
        [0, 0, 1],
        [1, 1, 0],
        [0, 1, 1],
        [1, 0, 1],
        [1, 1, 1],
        [0, 0, 0],
        [2, 0, 0],
        [0, 2, 0],
        [0, 0, 2],
        [2, 2, 0],
        [0, 2, 2],
        [2, 0, 2],
        [2, 2, 2],
    ]
}
"#;
        assert_eq!(check(&src), want);
        // A small matrix stays as it is.
        let small = "a -> b { transform = [[1, 0, 0], [0, 1, 0]], synapse = 5 ms }\n";
        assert_eq!(check(small), small);
        // A row that does not fit breaks too.
        let long_row = ["0.125"; 17].join(", ");
        let want = format!("const w = [\n    [\n{}\n    ],\n    [2],\n]\n", ["        0.125,"; 17].join("\n"));
        assert_eq!(check(&format!("const w = [[{long_row}], [2]]")), want);
    }

    #[test]
    fn lists_inside_broken_lists_break_only_if_they_do_not_fit_either() {
        let src = "const q = outer(alpha, inner(first_argument_number_one, second_argument_number_two, \
                   third_argument_three), [first_element_of_the_vector, second_element_of_the_vector, \
                   third_element_of_it, and_one_more_element])";
        let want = r#"const q = outer(
    alpha,
    inner(first_argument_number_one, second_argument_number_two, third_argument_three),
    [
        first_element_of_the_vector,
        second_element_of_the_vector,
        third_element_of_it,
        and_one_more_element,
    ],
)
"#;
        assert_eq!(check(src), want);
    }

    #[test]
    fn only_the_list_that_ends_an_expression_breaks() {
        // A lambda body: the vector breaks, the lambda stays on the opening line.
        let src = "node n { function = x => [strongest(x, 0), strongest(x, 1), strongest(x, 2), \
                   strongest(x, 3), strongest(x, 4)] }";
        let want = r#"node n {
    function = x => [
        strongest(x, 0),
        strongest(x, 1),
        strongest(x, 2),
        strongest(x, 3),
        strongest(x, 4),
    ]
}
"#;
        assert_eq!(check(src), want);
        let src =
            "const s = f(first_argument_number_one, second_argument_number_two) + g(third_argument, fourth, fifth)";
        let want = r#"const s = f(first_argument_number_one, second_argument_number_two) + g(
    third_argument,
    fourth,
    fifth,
)
"#;
        assert_eq!(check(src), want);
        // Lists followed by more of their expression, operators and `if … then … else`
        // stay on one line; so does a list that would open past the limit.
        for src in [
            "const m = lookup(first_argument_number_one, second_argument_number_two, third_argument_three).y",
            "const m = lookup(first_argument_number_one, second_argument_number_two, third_argument_three) * 2",
            "fn osc_rate(x, hold, rest, stop) = if osc_stopping(x) then -stop else if osc_idle(x) then -rest \
             else hold * (1 - osc_r2(x))",
            "const a = b + ccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccc + f(x, y)",
            "param gain[f(first_argument_number_one, second_argument_number_two, third_argument_number_three)] = 1",
        ] {
            assert_eq!(check(src), format!("{src}\n"));
        }
        assert_eq!(
            format_expr(&parse_expr(FileId(0), &format!("f({})", ["a"; 60].join(", "))).unwrap()).lines().count(),
            1
        );
    }

    #[test]
    fn comments_in_lists_stay_with_their_items() {
        let src = r#"template pi_controller(
    kp,                     // P part
    ki, fast_factor,
    // Neurons:
    n_error = 500, n_fast = 1000 /* thousand */
) // after the list
{
}
net n = tmpl(a, // first
  b)
const c = f(a + /* in a */ b, g(x, // in g
  y))
"#;
        let want = r#"template pi_controller(
    kp, // P part
    ki,
    fast_factor,
    // Neurons:
    n_error = 500,
    n_fast = 1000, /* thousand */
    // after the list
) {}
net n = tmpl(
    a, // first
    b,
)
const c = f(
    /* in a */
    a + b,
    g(
        x, // in g
        y,
    ),
)
"#;
        assert_eq!(check(src), want);
        // After an item's own list: on its line while that holds, then on lines of their own.
        let src = "const c = f(a, (e(x, y // inner\n) // after e\n// own line\n) /* after ) */, b)";
        let want = r#"const c = f(
    a,
    (e(
        x,
        y, // inner
    )), // after e
    // own line
    /* after ) */
    b,
)
"#;
        assert_eq!(check(src), want);
        // Comments where the header cannot break still go above the statement.
        assert_eq!(check("const c = f(x) + /* c */ g(y)"), "/* c */\nconst c = f(x) + g(y)\n");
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
