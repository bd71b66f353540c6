//! Statements: blocks and `if` chains, statement headers, and property lists on one line
//! or one per line.

use super::doc::{Doc, DocBuf};
use super::expr::string_text;
use super::{format_expr, Printer, INDENT, MAX_INLINE_PROPS, MAX_WIDTH};
use crate::front::syntax::ast::*;
use unicode_width::UnicodeWidthStr;

impl Printer<'_> {
    /// The statements of a file or block; `end` is where the block closes.
    pub(super) fn items(&mut self, items: &[Item], end: usize) {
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
}

/// A property on one line.
fn prop_text(p: &Prop) -> String {
    format!("{} = {}", p.key.name, format_expr(&p.value))
}
