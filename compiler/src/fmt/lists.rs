//! Breakable lists (arguments, vector elements, template parameters) and where the
//! comments inside them go.

use super::doc::{Doc, DocBuf, List, ListItem};
use super::Printer;

impl Printer<'_> {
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
    pub(super) fn list_into<T>(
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
}
