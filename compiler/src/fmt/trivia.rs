//! Comments and blank lines, which the tree does not hold: the cursor over the comments,
//! the gaps that tell where the user left a blank line, and the comments of a statement.

use super::doc::{Doc, DocBuf};
use super::Printer;
use crate::front::syntax::comments::Comment;
use crate::source::Span;

impl<'a> Printer<'a> {
    pub(super) fn peek(&self) -> Option<&'a Comment> {
        self.comments.get(self.next)
    }

    /// Take the next comment if it starts before `pos`.
    pub(super) fn take_before(&mut self, pos: usize) -> Option<&'a Comment> {
        let c = self.peek().filter(|c| (c.span.start as usize) < pos)?;
        self.next += 1;
        Some(c)
    }

    /// Is there an unprinted comment strictly inside `(open, close)`?
    pub(super) fn comment_within(&self, open: usize, close: usize) -> bool {
        self.comments[self.next..].iter().map(|c| c.span.start as usize).take_while(|&s| s < close).any(|s| s > open)
    }

    /// Where the code of `span` ends. The parser's spans of rules that end in an optional or
    /// repeated part (`props?`, an expression's operator loop) run on over the whitespace and
    /// comments pest skipped while looking for that part, so strip those again.
    pub(super) fn end_of(&self, span: Span) -> usize {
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
    pub(super) fn blank_line_before(&mut self, pos: usize) {
        if !self.fresh && self.src.get(self.last_end..pos).is_some_and(has_blank_line) {
            self.out.push('\n');
        }
    }

    /// Comments before `pos` on lines of their own, with the blank lines around them.
    pub(super) fn own_line_comments(&mut self, pos: usize) {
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
    pub(super) fn trailing_comments(&mut self, bound: usize) {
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

    /// Finish a statement header (or a property) built into `out`, which ends at `end` in
    /// the source. The comments met in it outside its lists, and those after them up to
    /// `end`, are printed above it; but if a list holds comments, those after it join its
    /// end, so that they stay after the ones in it.
    pub(super) fn finish_head(&mut self, mut out: DocBuf, end: usize) -> Doc {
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
    pub(super) fn next_code(&self, mut pos: usize) -> usize {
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
    pub(super) fn adjacent(&self, from: usize, to: usize) -> bool {
        self.src.get(from..to).is_some_and(|gap| gap.chars().all(|ch| matches!(ch, ' ' | '\t' | ',')))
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
