//! The layout of a statement's lines: text and the lists that may break, built left to
//! right by [`DocBuf`]; [`Doc::layout`] decides which lists break.

use super::{INDENT, MAX_WIDTH};
use unicode_width::UnicodeWidthStr;

/// The layout of a statement's line(s): text, and the lists that may be broken.
#[derive(Debug)]
pub(super) enum Doc {
    Text(String),
    Concat(Vec<Doc>),
    List(List),
}

/// `open item, item close` on one line, or broken: `open`, each item on a line of its own
/// one level deeper and followed by a comma, the `end` comments, then `close` at the
/// indentation of the opening line. Never empty: an empty list is just text.
#[derive(Debug)]
pub(super) struct List {
    pub(super) open: &'static str,
    pub(super) items: Vec<ListItem>,
    /// Comments after the last item, each on a line of its own.
    pub(super) end: Vec<String>,
    pub(super) close: &'static str,
    /// It holds a comment, so it must break (and so must every list around it).
    pub(super) forced: bool,
}

#[derive(Debug)]
pub(super) struct ListItem {
    /// Comments on lines of their own before the item.
    pub(super) leading: Vec<String>,
    pub(super) doc: Doc,
    /// Comments after the item's comma, each with a space before it.
    pub(super) trailing: String,
    /// `trailing` ends in a line comment: nothing more can follow on the line.
    pub(super) closed: bool,
}

impl ListItem {
    pub(super) fn trail(&mut self, comment: &str) {
        self.trailing.push(' ');
        self.trailing.push_str(comment);
        self.closed = comment.starts_with("//");
    }
}

/// Builds a [`Doc`] left to right.
#[derive(Default)]
pub(super) struct DocBuf {
    pub(super) parts: Vec<Doc>,
    /// Everything is to stay on one line: lists become text and take no comments.
    pub(super) flat: bool,
    /// Comments met before the first list in this part of the line; they go above it.
    pub(super) leading: Vec<String>,
    /// Where in the source the last list ends, once it has taken its comments.
    pub(super) after_list: Option<usize>,
}

impl DocBuf {
    pub(super) fn flat() -> DocBuf {
        DocBuf { flat: true, ..DocBuf::default() }
    }

    pub(super) fn push_str(&mut self, s: &str) {
        match self.parts.last_mut() {
            Some(Doc::Text(t)) => t.push_str(s),
            _ => self.parts.push(Doc::Text(s.to_string())),
        }
    }

    pub(super) fn push(&mut self, c: char) {
        self.push_str(c.encode_utf8(&mut [0; 4]));
    }

    pub(super) fn doc(&mut self, d: Doc) {
        match d {
            Doc::Text(t) => self.push_str(&t),
            Doc::Concat(parts) => parts.into_iter().for_each(|p| self.doc(p)),
            list => self.parts.push(list),
        }
    }

    /// The last list, which (see the module documentation) is the one that can break.
    pub(super) fn last_list(&mut self) -> Option<&mut List> {
        self.parts.iter_mut().rev().find_map(|p| match p {
            Doc::List(l) => Some(l),
            _ => None,
        })
    }

    pub(super) fn finish(mut self) -> Doc {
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
    pub(super) fn text(s: impl Into<String>) -> Doc {
        Doc::Text(s.into())
    }

    pub(super) fn cat(parts: impl IntoIterator<Item = Doc>) -> Doc {
        let mut b = DocBuf::default();
        parts.into_iter().for_each(|p| b.doc(p));
        b.finish()
    }

    /// Does it hold a list that must break?
    pub(super) fn forced(&self) -> bool {
        match self {
            Doc::Text(_) => false,
            Doc::Concat(parts) => parts.iter().any(Doc::forced),
            Doc::List(l) => l.forced,
        }
    }

    /// Everything on one line (comments in lists left out).
    pub(super) fn flat(&self) -> String {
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
    pub(super) fn layout(&self, start: usize) -> Vec<String> {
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
