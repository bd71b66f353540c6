//! pest parse tree → [`ast`](super::ast). Syntax errors become diagnostics with the
//! position pest stopped at and what it expected there.

use super::ast::*;
use crate::diag::Diagnostic;
use crate::source::{FileId, Span};
use pest::iterators::Pair;
use pest::pratt_parser::{Assoc, Op, PrattParser};
use pest::Parser as _;
use std::cell::RefCell;
use std::collections::HashMap;
use std::sync::OnceLock;

#[derive(pest_derive::Parser)]
#[grammar = "front/syntax/snn.pest"]
struct SnnParser;

/// Brackets nested deeper than this are refused before pest sees them: the parser is
/// recursive and would otherwise run out of stack on hostile input.
pub const MAX_NESTING: usize = 128;

/// Operators and operands in one expression. Trees are evaluated recursively, so their
/// depth must stay small; real models use a few dozen.
pub const MAX_EXPR_TERMS: usize = 1024;

/// Parse one file. `text` must already be valid UTF-8 (see [`crate::front::load`]).
pub fn parse(file: FileId, text: &str) -> Result<File, Diagnostic> {
    check_nesting(file, text)?;
    let mut pairs = SnnParser::parse(Rule::file, text).map_err(|e| syntax_error(file, e))?;
    let root = pairs.next().expect("file rule always yields one pair");
    let b = Builder::new(file, text);
    let items = root.into_inner().filter(|p| p.as_rule() != Rule::EOI).map(|p| b.item(p)).collect();
    match b.error.into_inner() {
        Some(d) => Err(d),
        None => Ok(File { items }),
    }
}

/// Parse a lone expression (used by tests and by `--set` style overrides).
pub fn parse_expr(file: FileId, text: &str) -> Result<Expr, Diagnostic> {
    check_nesting(file, text)?;
    let mut pairs = SnnParser::parse(Rule::expr, text).map_err(|e| syntax_error(file, e))?;
    let pair = pairs.next().expect("expr rule yields one pair");
    if pair.as_span().end() != text.trim_end().len() {
        let at = pair.as_span().end();
        return Err(Diagnostic::error("E0101", "unexpected text after the expression")
            .at(Span::new(file, at, text.len()), "not part of the expression"));
    }
    let b = Builder::new(file, text);
    let e = b.expr(pair);
    match b.error.into_inner() {
        Some(d) => Err(d),
        None => Ok(e),
    }
}

/// A scan before pest: unterminated strings and block comments, unbalanced or too deeply
/// nested brackets. Its messages name the opening bracket or quote, which pest's
/// "expected …" at the far end of the file cannot.
fn check_nesting(file: FileId, text: &str) -> Result<(), Diagnostic> {
    let bytes = text.as_bytes();
    let at = |i: usize| Span::new(file, i, i + 1);
    let mut open: Vec<(u8, usize)> = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'"' => {
                let start = i;
                i += 1;
                while i < bytes.len() && bytes[i] != b'"' && bytes[i] != b'\n' {
                    i += if bytes[i] == b'\\' { 2 } else { 1 };
                }
                if i >= bytes.len() || bytes[i] != b'"' {
                    return Err(Diagnostic::error("E0103", "unterminated string")
                        .at(at(start), "this string is not closed on its line")
                        .help("close it with `\"`; strings cannot span lines"));
                }
            }
            b'/' if bytes.get(i + 1) == Some(&b'/') => {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
            }
            b'/' if bytes.get(i + 1) == Some(&b'*') => {
                let start = i;
                i += 2;
                while i + 1 < bytes.len() && !(bytes[i] == b'*' && bytes[i + 1] == b'/') {
                    i += 1;
                }
                if i + 1 >= bytes.len() {
                    return Err(Diagnostic::error("E0103", "unterminated block comment")
                        .at(Span::new(file, start, start + 2), "this comment is never closed")
                        .help("close it with `*/`"));
                }
                i += 1;
            }
            c @ (b'(' | b'[' | b'{') => {
                open.push((c, i));
                if open.len() > MAX_NESTING {
                    return Err(Diagnostic::error("E0102", "brackets are nested too deeply")
                        .at(at(i), format!("more than {MAX_NESTING} levels deep here"))
                        .help("split the expression with `const` or `fn` definitions"));
                }
            }
            c @ (b')' | b']' | b'}') => {
                let want = match c {
                    b')' => b'(',
                    b']' => b'[',
                    _ => b'{',
                };
                match open.pop() {
                    Some((o, _)) if o == want => {}
                    Some((o, pos)) => {
                        return Err(Diagnostic::error(
                            "E0101",
                            format!("mismatched brackets: `{}` closes `{}`", c as char, o as char),
                        )
                        .at(at(i), format!("expected `{}`", closer(o) as char))
                        .also(at(pos), "opened here"))
                    }
                    None => {
                        return Err(Diagnostic::error("E0101", format!("unexpected `{}`", c as char))
                            .at(at(i), "no bracket is open here"))
                    }
                }
            }
            _ => {}
        }
        i += 1;
    }
    if let Some(&(o, pos)) = open.last() {
        return Err(Diagnostic::error("E0101", format!("unclosed `{}`", o as char))
            .at(at(pos), format!("opened here; expected `{}` before the end of the file", closer(o) as char)));
    }
    Ok(())
}

fn closer(open: u8) -> u8 {
    match open {
        b'(' => b')',
        b'[' => b']',
        _ => b'}',
    }
}

fn syntax_error(file: FileId, e: pest::error::Error<Rule>) -> Diagnostic {
    use pest::error::{ErrorVariant, InputLocation};
    let (start, end) = match e.location {
        InputLocation::Pos(p) => (p, p),
        InputLocation::Span((a, b)) => (a, b),
    };
    let (message, label) = match &e.variant {
        ErrorVariant::ParsingError { positives, .. } => {
            let mut want: Vec<&str> = positives.iter().filter_map(|r| describe(*r)).collect();
            want.sort_unstable();
            want.dedup();
            // After a complete expression an operator or a call could always follow; saying
            // so only hides what is really missing.
            if want.iter().any(|w| *w != "`(`" && *w != "an operator") {
                want.retain(|w| *w != "`(`" && *w != "an operator");
            }
            let found = found_at(e.line(), e.line_col.clone());
            let keyword = found.strip_prefix('`').and_then(|f| f.strip_suffix('`')).filter(|w| is_keyword_text(w));
            let msg = match keyword {
                Some(k) if want.contains(&"a name") => format!("`{k}` is a keyword and cannot be used as a name"),
                _ if want.is_empty() => format!("unexpected {found}"),
                _ => format!("expected {}, found {found}", join_or(&want)),
            };
            (msg, "unexpected here".to_string())
        }
        // pest's own guard against deep recursion (e.g. 100 000 chained `if … else if`).
        ErrorVariant::CustomError { message } if message.contains("stack limit") => {
            return Diagnostic::error("E0102", "the text is nested too deeply")
                .at(Span::new(file, start, start + 1), "too deep here")
                .help("split it with `const` or `fn` definitions");
        }
        ErrorVariant::CustomError { message } => (message.clone(), String::new()),
    };
    // Point at one character so the label lands where the parser stopped.
    let end = end.max(start + 1);
    let d = Diagnostic::error("E0101", message.clone()).at(Span::new(file, start, end), label);
    if ["`s`", "`ms`", "`us`", "`Hz`", "`kHz`"].iter().any(|u| message.ends_with(&format!("found {u}"))) {
        return d.help("a unit must follow its number on the same line: `5 ms`");
    }
    d
}

fn found_at(line: &str, lc: pest::error::LineColLocation) -> String {
    let col = match lc {
        pest::error::LineColLocation::Pos((_, c)) | pest::error::LineColLocation::Span((_, c), _) => c,
    };
    match line.chars().nth(col - 1) {
        None | Some('\n') | Some('\r') => "end of line".to_string(),
        Some(c) if c.is_alphanumeric() || c == '_' => {
            let word: String = line.chars().skip(col - 1).take_while(|c| c.is_alphanumeric() || *c == '_').collect();
            format!("`{word}`")
        }
        Some(c) => format!("`{c}`"),
    }
}

fn join_or(items: &[&str]) -> String {
    match items {
        [] => String::new(),
        [one] => one.to_string(),
        [init @ .., last] => format!("{} or {last}", init.join(", ")),
    }
}

/// What a rule means to a user, for "expected …" messages; `None` hides helper rules.
fn describe(rule: Rule) -> Option<&'static str> {
    Some(match rule {
        Rule::EOI => "end of file",
        Rule::ident | Rule::name => "a name",
        Rule::expr | Rule::arg | Rule::named_arg => "an expression",
        Rule::endpoint => "a connection endpoint",
        Rule::string | Rule::str_inner => "a string",
        Rule::number | Rule::quantity => "a number",
        Rule::unit => "a unit (s, ms, us, Hz, kHz)",
        Rule::props | Rule::block => "`{`",
        Rule::prop => "a property `name = value`",
        Rule::call_args => "`(`",
        Rule::size => "`[size]`",
        Rule::range => "a range `a..b`",
        Rule::tparam => "a template parameter",
        Rule::op_or
        | Rule::op_and
        | Rule::op_eq
        | Rule::op_ne
        | Rule::op_lt
        | Rule::op_le
        | Rule::op_gt
        | Rule::op_ge
        | Rule::op_add
        | Rule::op_sub
        | Rule::op_mul
        | Rule::op_div
        | Rule::op_rem
        | Rule::op_pow => "an operator",
        Rule::model_decl
        | Rule::use_decl
        | Rule::table_decl
        | Rule::dataset_decl
        | Rule::const_decl
        | Rule::param_decl
        | Rule::fn_decl
        | Rule::template_decl
        | Rule::group_decl
        | Rule::ensemble_decl
        | Rule::node_decl
        | Rule::population_decl
        | Rule::synapses_decl
        | Rule::input_decl
        | Rule::output_decl
        | Rule::net_decl
        | Rule::probe_decl
        | Rule::train_decl
        | Rule::conn_decl
        | Rule::for_stmt
        | Rule::if_stmt => "a declaration",
        Rule::kw_in => "`in`",
        Rule::arrow => "`->`",
        Rule::kw_then => "`then`",
        Rule::kw_else => "`else`",
        _ => return None,
    })
}

fn pratt() -> &'static PrattParser<Rule> {
    static P: OnceLock<PrattParser<Rule>> = OnceLock::new();
    P.get_or_init(|| {
        PrattParser::new()
            .op(Op::infix(Rule::op_or, Assoc::Left))
            .op(Op::infix(Rule::op_and, Assoc::Left))
            .op(Op::infix(Rule::op_eq, Assoc::Left) | Op::infix(Rule::op_ne, Assoc::Left))
            .op(Op::infix(Rule::op_lt, Assoc::Left)
                | Op::infix(Rule::op_le, Assoc::Left)
                | Op::infix(Rule::op_gt, Assoc::Left)
                | Op::infix(Rule::op_ge, Assoc::Left))
            .op(Op::infix(Rule::op_add, Assoc::Left) | Op::infix(Rule::op_sub, Assoc::Left))
            .op(Op::infix(Rule::op_mul, Assoc::Left)
                | Op::infix(Rule::op_div, Assoc::Left)
                | Op::infix(Rule::op_rem, Assoc::Left))
            .op(Op::prefix(Rule::op_neg) | Op::prefix(Rule::op_not))
            .op(Op::infix(Rule::op_pow, Assoc::Right))
            .op(Op::postfix(Rule::index) | Op::postfix(Rule::member) | Op::postfix(Rule::call_args))
    })
}

struct Builder<'t> {
    file: FileId,
    text: &'t str,
    /// Where each comment's text ends → where it starts, for trimming spans.
    comment_ends: HashMap<usize, usize>,
    /// The first structural error met while building (an over-long expression).
    error: RefCell<Option<Diagnostic>>,
    /// Current recursion depth through expressions and `else if` chains.
    depth: std::cell::Cell<usize>,
}

impl Builder<'_> {
    /// The pair's span without the whitespace and comments pest skipped after its last
    /// token (a rule ending in `x?` or `x*` includes them).
    fn span(&self, p: &Pair<Rule>) -> Span {
        let s = p.as_span();
        let bytes = self.text.as_bytes();
        let mut end = s.end();
        loop {
            while end > s.start() && bytes[end - 1].is_ascii_whitespace() {
                end -= 1;
            }
            match self.comment_ends.get(&end) {
                Some(&start) if start >= s.start() && start < end => end = start,
                _ => break,
            }
        }
        Span::new(self.file, s.start(), end)
    }

    fn ident(&self, p: Pair<Rule>) -> Ident {
        debug_assert_eq!(p.as_rule(), Rule::ident);
        Ident { name: p.as_str().to_string(), span: self.span(&p) }
    }

    fn string(&self, p: Pair<Rule>) -> StrLit {
        let span = self.span(&p);
        let inner = p.into_inner().next().map(|i| i.as_str()).unwrap_or("");
        StrLit { value: unescape(inner), span }
    }

    fn name(&self, p: Pair<Rule>) -> Name {
        let span = self.span(&p);
        let mut it = p.into_inner();
        let ident = self.ident(it.next().unwrap());
        Name { ident, index: it.map(|e| self.expr(e)).collect(), span }
    }

    fn props(&self, p: Pair<Rule>) -> Props {
        let span = self.span(&p);
        let props = p
            .into_inner()
            .map(|prop| {
                let span = self.span(&prop);
                let mut it = prop.into_inner();
                let key = self.ident(it.next().unwrap());
                let value = self.expr(it.next().unwrap());
                Prop { key, value, span }
            })
            .collect();
        Props { props, span }
    }

    fn block(&self, p: Pair<Rule>) -> Block {
        let span = self.span(&p);
        Block { items: p.into_inner().map(|i| self.item(i)).collect(), span }
    }

    fn endpoint(&self, p: Pair<Rule>) -> Endpoint {
        let span = self.span(&p);
        let mut it = p.into_inner();
        let root = self.ident(it.next().unwrap());
        let segments = it
            .map(|s| match s.as_rule() {
                Rule::ep_member => Segment::Member(self.ident(s.into_inner().next().unwrap())),
                Rule::ep_index => {
                    let inner = s.into_inner().next().unwrap();
                    match inner.as_rule() {
                        Rule::range => {
                            let mut r = inner.into_inner();
                            Segment::Range(self.expr(r.next().unwrap()), self.expr(r.next().unwrap()))
                        }
                        _ => Segment::Index(self.expr(inner)),
                    }
                }
                r => unreachable!("endpoint segment {r:?}"),
            })
            .collect();
        Endpoint { root, segments, span }
    }

    fn item(&self, p: Pair<Rule>) -> Item {
        let span = self.span(&p);
        let rule = p.as_rule();
        // Keyword pairs carry no information; drop them.
        let mut it = p.into_inner().filter(|c| !is_keyword(c.as_rule())).collect::<Vec<_>>().into_iter();
        let mut next = || it.next();
        let kind = match rule {
            Rule::model_decl => {
                let name = self.ident(next().unwrap());
                ItemKind::Model { name, props: next().map(|p| self.props(p)) }
            }
            Rule::use_decl => ItemKind::Use { path: self.string(next().unwrap()) },
            Rule::table_decl => {
                let name = self.ident(next().unwrap());
                ItemKind::Table { name, path: self.string(next().unwrap()) }
            }
            Rule::dataset_decl => {
                let name = self.ident(next().unwrap());
                let path = self.string(next().unwrap());
                ItemKind::Dataset { name, path, props: next().map(|p| self.props(p)) }
            }
            Rule::const_decl => {
                let name = self.ident(next().unwrap());
                ItemKind::Const { name, value: self.expr(next().unwrap()) }
            }
            Rule::param_decl => {
                let name = self.name(next().unwrap());
                let value = self.expr(next().unwrap());
                ItemKind::Param { name, value, props: next().map(|p| self.props(p)) }
            }
            Rule::fn_decl => {
                let name = self.ident(next().unwrap());
                let mut rest: Vec<Pair<Rule>> = std::iter::from_fn(&mut next).collect();
                let body = self.expr(rest.pop().unwrap());
                ItemKind::Fn { name, params: rest.into_iter().map(|p| self.ident(p)).collect(), body }
            }
            Rule::template_decl => {
                let name = self.ident(next().unwrap());
                let mut rest: Vec<Pair<Rule>> = std::iter::from_fn(&mut next).collect();
                let body = self.block(rest.pop().unwrap());
                let params = rest
                    .into_iter()
                    .map(|tp| {
                        let mut t = tp.into_inner();
                        let name = self.ident(t.next().unwrap());
                        TemplateParam { name, default: t.next().map(|e| self.expr(e)) }
                    })
                    .collect();
                ItemKind::Template { name, params, body }
            }
            Rule::group_decl => {
                let name = self.name(next().unwrap());
                ItemKind::Group { name, body: self.block(next().unwrap()) }
            }
            Rule::ensemble_decl => {
                let name = self.name(next().unwrap());
                ItemKind::Ensemble { name, props: next().map(|p| self.props(p)) }
            }
            Rule::node_decl => {
                let name = self.name(next().unwrap());
                ItemKind::Node { name, props: next().map(|p| self.props(p)) }
            }
            Rule::population_decl => {
                let name = self.name(next().unwrap());
                ItemKind::Population { name, props: next().map(|p| self.props(p)) }
            }
            Rule::synapses_decl => {
                let name = self.name(next().unwrap());
                let pre = self.endpoint(next().unwrap());
                let post = self.endpoint(next().unwrap());
                ItemKind::Synapses { name, pre, post, props: next().map(|p| self.props(p)) }
            }
            Rule::input_decl | Rule::output_decl => {
                let name = self.ident(next().unwrap());
                let mut size = None;
                let mut props = None;
                for p in std::iter::from_fn(&mut next) {
                    match p.as_rule() {
                        Rule::size => size = Some(self.expr(p.into_inner().next().unwrap())),
                        _ => props = Some(self.props(p)),
                    }
                }
                if rule == Rule::input_decl {
                    ItemKind::Input { name, size, props }
                } else {
                    ItemKind::Output { name, size, props }
                }
            }
            Rule::net_decl => {
                let name = self.name(next().unwrap());
                let template = self.ident(next().unwrap());
                ItemKind::Net { name, template, args: self.call_args(next().unwrap()) }
            }
            Rule::probe_decl => {
                let first = next().unwrap();
                let (name, target) = if first.as_rule() == Rule::name {
                    (Some(self.name(first)), self.endpoint(next().unwrap()))
                } else {
                    (None, self.endpoint(first))
                };
                ItemKind::Probe { name, target, props: next().map(|p| self.props(p)) }
            }
            Rule::train_decl => {
                let name = self.ident(next().unwrap());
                ItemKind::Train { name, props: self.props(next().unwrap()) }
            }
            Rule::conn_decl => {
                let first = next().unwrap();
                let (name, pre) = if first.as_rule() == Rule::name {
                    (Some(self.name(first)), self.endpoint(next().unwrap()))
                } else {
                    (None, self.endpoint(first))
                };
                let post = self.endpoint(next().unwrap());
                let mut function = None;
                let mut props = None;
                for p in std::iter::from_fn(&mut next) {
                    match p.as_rule() {
                        Rule::expr => function = Some(self.expr(p)),
                        _ => props = Some(self.props(p)),
                    }
                }
                ItemKind::Conn { name, pre, post, function, props }
            }
            Rule::for_stmt => {
                let var = self.ident(next().unwrap());
                let iter_pair = next().unwrap().into_inner().next().unwrap();
                let iter = match iter_pair.as_rule() {
                    Rule::range => {
                        let mut r = iter_pair.into_inner();
                        Iterable::Range(self.expr(r.next().unwrap()), self.expr(r.next().unwrap()))
                    }
                    _ => Iterable::Expr(self.expr(iter_pair)),
                };
                let mut rest: Vec<Pair<Rule>> = std::iter::from_fn(&mut next).collect();
                let body = self.block(rest.pop().unwrap());
                let filter = rest.pop().map(|e| self.expr(e));
                ItemKind::For { var, iter, filter, body }
            }
            Rule::if_stmt => {
                let cond = self.expr(next().unwrap());
                let then = self.block(next().unwrap());
                let otherwise = next().map(|e| match e.as_rule() {
                    Rule::if_stmt if self.depth.get() >= MAX_NESTING => {
                        self.too_deep(self.span(&e));
                        Else::Block(Block { items: Vec::new(), span })
                    }
                    Rule::if_stmt => {
                        self.depth.set(self.depth.get() + 1);
                        let item = self.item(e);
                        self.depth.set(self.depth.get() - 1);
                        Else::If(Box::new(item))
                    }
                    _ => Else::Block(self.block(e)),
                });
                ItemKind::If { cond, then, otherwise }
            }
            r => unreachable!("item rule {r:?}"),
        };
        Item { kind, span }
    }

    fn call_args(&self, p: Pair<Rule>) -> Vec<Arg> {
        p.into_inner()
            .map(|arg| {
                let inner = arg.into_inner().next().unwrap();
                match inner.as_rule() {
                    Rule::named_arg => {
                        let mut it = inner.into_inner();
                        let name = self.ident(it.next().unwrap());
                        Arg { name: Some(name), value: self.expr(it.next().unwrap()) }
                    }
                    _ => Arg { name: None, value: self.expr(inner) },
                }
            })
            .collect()
    }

    fn expr(&self, p: Pair<Rule>) -> Expr {
        debug_assert_eq!(p.as_rule(), Rule::expr);
        // Lambdas and `if … then … else` nest without brackets; bound the recursion.
        let span = self.span(&p);
        if self.depth.get() >= MAX_NESTING {
            return self.too_deep(span);
        }
        self.depth.set(self.depth.get() + 1);
        let e = self.expr_inner(p);
        self.depth.set(self.depth.get() - 1);
        e
    }

    fn too_deep(&self, span: Span) -> Expr {
        let d = Diagnostic::error("E0102", format!("expressions nest more than {MAX_NESTING} deep"))
            .at(Span { end: span.start + 1, ..span }, "too deep here")
            .help("split it with `const` or `fn` definitions");
        self.error.borrow_mut().get_or_insert(d);
        Expr { kind: ExprKind::Number { value: 0.0, text: "0".into() }, span }
    }

    fn expr_inner(&self, p: Pair<Rule>) -> Expr {
        let file = self.file;
        let terms = p.clone().into_inner().count();
        if terms > MAX_EXPR_TERMS {
            let span = self.span(&p);
            let d = Diagnostic::error(
                "E0102",
                format!("expression too long: more than {MAX_EXPR_TERMS} operators and operands"),
            )
            .at(Span { end: span.start + 1, ..span }, "this expression")
            .help("split it with `const` or `fn` definitions");
            self.error.borrow_mut().get_or_insert(d);
            return Expr { kind: ExprKind::Number { value: 0.0, text: "0".into() }, span };
        }
        pratt()
            .map_primary(|prim| self.primary(prim))
            .map_prefix(move |op, rhs| {
                let span = Span::new(file, op.as_span().start(), rhs.span.end as usize);
                let op = if op.as_rule() == Rule::op_neg { UnOp::Neg } else { UnOp::Not };
                Expr { kind: ExprKind::Unary(op, Box::new(rhs)), span }
            })
            .map_postfix(move |lhs, op| {
                let span = Span::new(file, lhs.span.start as usize, op.as_span().end());
                let kind = match op.as_rule() {
                    Rule::index => ExprKind::Index(Box::new(lhs), Box::new(self.expr(op.into_inner().next().unwrap()))),
                    Rule::member => ExprKind::Member(Box::new(lhs), self.ident(op.into_inner().next().unwrap())),
                    Rule::call_args => ExprKind::Call { callee: Box::new(lhs), args: self.call_args(op) },
                    r => unreachable!("postfix {r:?}"),
                };
                Expr { kind, span }
            })
            .map_infix(|lhs, op, rhs| {
                let span = lhs.span.to(rhs.span);
                let op = match op.as_rule() {
                    Rule::op_or => BinOp::Or,
                    Rule::op_and => BinOp::And,
                    Rule::op_eq => BinOp::Eq,
                    Rule::op_ne => BinOp::Ne,
                    Rule::op_lt => BinOp::Lt,
                    Rule::op_le => BinOp::Le,
                    Rule::op_gt => BinOp::Gt,
                    Rule::op_ge => BinOp::Ge,
                    Rule::op_add => BinOp::Add,
                    Rule::op_sub => BinOp::Sub,
                    Rule::op_mul => BinOp::Mul,
                    Rule::op_div => BinOp::Div,
                    Rule::op_rem => BinOp::Rem,
                    Rule::op_pow => BinOp::Pow,
                    r => unreachable!("infix {r:?}"),
                };
                Expr { kind: ExprKind::Binary(op, Box::new(lhs), Box::new(rhs)), span }
            })
            .parse(p.into_inner())
    }

    fn primary(&self, p: Pair<Rule>) -> Expr {
        let span = self.span(&p);
        let kind = match p.as_rule() {
            Rule::number => {
                let text = p.as_str().to_string();
                ExprKind::Number { value: parse_number(&text), text }
            }
            Rule::quantity => {
                let mut it = p.into_inner();
                let text = it.next().unwrap().as_str().to_string();
                let unit = match it.next().unwrap().as_str() {
                    "s" => Unit::S,
                    "ms" => Unit::Ms,
                    "us" => Unit::Us,
                    "Hz" => Unit::Hz,
                    _ => Unit::KHz,
                };
                ExprKind::Quantity { value: parse_number(&text), text, unit }
            }
            Rule::string => ExprKind::Str(self.string(p).value),
            Rule::boolean => ExprKind::Bool(p.as_str() == "true"),
            Rule::ident => ExprKind::Ident(p.as_str().to_string()),
            Rule::paren => ExprKind::Paren(Box::new(self.expr(p.into_inner().next().unwrap()))),
            Rule::vector => ExprKind::Vector(p.into_inner().map(|e| self.expr(e)).collect()),
            Rule::if_expr => {
                let mut it = p.into_inner().filter(|c| !is_keyword(c.as_rule()));
                let cond = self.expr(it.next().unwrap());
                let then = self.expr(it.next().unwrap());
                let otherwise = self.expr(it.next().unwrap());
                ExprKind::If { cond: Box::new(cond), then: Box::new(then), otherwise: Box::new(otherwise) }
            }
            Rule::lambda => {
                let mut it = p.into_inner();
                let params = it.next().unwrap().into_inner().map(|i| self.ident(i)).collect();
                ExprKind::Lambda { params, body: Box::new(self.expr(it.next().unwrap())) }
            }
            r => unreachable!("primary {r:?}"),
        };
        Expr { kind, span }
    }
}

impl<'t> Builder<'t> {
    fn new(file: FileId, text: &'t str) -> Builder<'t> {
        let comment_ends = super::comments::collect(file, text)
            .into_iter()
            .map(|c| (c.span.start as usize + c.text.len(), c.span.start as usize))
            .collect();
        Builder { file, text, comment_ends, error: RefCell::new(None), depth: Default::default() }
    }
}

/// The words the grammar reserves (see `keyword` in snn.pest).
fn is_keyword_text(w: &str) -> bool {
    SnnParser::parse(Rule::keyword, w).is_ok_and(|p| p.as_str() == w)
}

fn is_keyword(r: Rule) -> bool {
    matches!(
        r,
        Rule::kw_model
            | Rule::kw_use
            | Rule::kw_table
            | Rule::kw_dataset
            | Rule::kw_const
            | Rule::kw_param
            | Rule::kw_fn
            | Rule::kw_template
            | Rule::kw_group
            | Rule::kw_ensemble
            | Rule::kw_node
            | Rule::kw_population
            | Rule::kw_synapses
            | Rule::kw_input
            | Rule::kw_output
            | Rule::kw_net
            | Rule::kw_probe
            | Rule::kw_train
            | Rule::kw_conn
            | Rule::kw_for
            | Rule::kw_in
            | Rule::kw_if
            | Rule::kw_then
            | Rule::kw_else
            | Rule::arrow
    )
}

fn parse_number(text: &str) -> f64 {
    // The grammar only admits digits, one dot, an exponent and underscores, all of which
    // `f64::from_str` accepts once the underscores are gone; overflow gives infinity,
    // which the resolver reports as out of range.
    text.replace('_', "").parse().unwrap_or(f64::INFINITY)
}

fn unescape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    let mut chars = s.chars();
    while let Some(c) = chars.next() {
        if c == '\\' {
            match chars.next() {
                Some('n') => out.push('\n'),
                Some('t') => out.push('\t'),
                Some(other) => out.push(other),
                None => {}
            }
        } else {
            out.push(c);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(src: &str) -> File {
        parse(FileId(0), src).unwrap_or_else(|d| panic!("{}", d.message))
    }

    fn e(src: &str) -> Expr {
        parse_expr(FileId(0), src).unwrap_or_else(|d| panic!("{}", d.message))
    }

    fn show(e: &Expr) -> String {
        match &e.kind {
            ExprKind::Number { text, .. } => text.clone(),
            ExprKind::Quantity { text, unit, .. } => format!("{text}{}", unit.text()),
            ExprKind::Ident(n) => n.clone(),
            ExprKind::Binary(op, a, b) => format!("({} {} {})", show(a), op.text(), show(b)),
            ExprKind::Unary(UnOp::Neg, a) => format!("(-{})", show(a)),
            ExprKind::Unary(UnOp::Not, a) => format!("(!{})", show(a)),
            ExprKind::Call { callee, args } => {
                let a: Vec<String> = args
                    .iter()
                    .map(|a| match &a.name {
                        Some(n) => format!("{}={}", n.name, show(&a.value)),
                        None => show(&a.value),
                    })
                    .collect();
                format!("{}({})", show(callee), a.join(","))
            }
            ExprKind::Index(a, i) => format!("{}[{}]", show(a), show(i)),
            ExprKind::Member(a, m) => format!("{}.{}", show(a), m.name),
            ExprKind::Paren(a) => show(a),
            ExprKind::Lambda { params, body } => {
                let ps: Vec<&str> = params.iter().map(|p| p.name.as_str()).collect();
                format!("\\{}.{}", ps.join(","), show(body))
            }
            ExprKind::If { cond, then, otherwise } => format!("if({},{},{})", show(cond), show(then), show(otherwise)),
            ExprKind::Vector(v) => format!("[{}]", v.iter().map(show).collect::<Vec<_>>().join(",")),
            ExprKind::Str(s) => format!("{s:?}"),
            ExprKind::Bool(b) => b.to_string(),
        }
    }

    #[test]
    fn precedence_and_associativity() {
        assert_eq!(show(&e("1 + 2 * 3 ^ 2 ^ 2")), "(1 + (2 * (3 ^ (2 ^ 2))))");
        assert_eq!(show(&e("-x^2")), "(-(x ^ 2))");
        assert_eq!(show(&e("a - b - c")), "((a - b) - c)");
        assert_eq!(show(&e("a < b && !c || d == e")), "(((a < b) && (!c)) || (d == e))");
        assert_eq!(show(&e("sin(u*pi - pi/2)/2 + 1/2")), "((sin(((u * pi) - (pi / 2))) / 2) + (1 / 2))");
    }

    #[test]
    fn quantities_calls_members_lambdas() {
        assert_eq!(show(&e("uniform(200 Hz, high = 400Hz)")), "uniform(200Hz,high=400Hz)");
        assert_eq!(show(&e("grasp[a].min[p]")), "grasp[a].min[p]");
        assert_eq!(show(&e("x => [x[1], -x[0]]")), "\\x.[x[1],(-x[0])]");
        assert_eq!(show(&e("(t, x) => if t < 10 ms then x else 0")), "\\t,x.if((t < 10ms),x,0)");
        assert_eq!(show(&e("1e-4 * 2.5E3")), "(1e-4 * 2.5E3)");
    }

    #[test]
    fn statements_without_terminators() {
        let f = p(r#"
            model m { dt = 1 ms, seed = 7 }
            table robot = "tables/svh.toml"
            input position[robot.joints]
            output command[robot.joints] { ros_topic = "/cmd" }
            ensemble a { neurons = 100 dims = 1 }
            for j in robot.joints if j.primitive != "none" {
                position[j] -> a : x => x * 2 { synapse = 10 ms }
            }
            conn c[1] = a -> b.neurons { transform = -3 }
            net osc = oneshot(period = 2 s)
            probe a.spikes
            probe trace = a { synapse = 10 ms }
        "#);
        assert_eq!(f.items.len(), 10);
        match &f.items[5].kind {
            ItemKind::For { filter: Some(_), body, .. } => match &body.items[0].kind {
                ItemKind::Conn { function: Some(_), props: Some(_), .. } => {}
                k => panic!("{k:?}"),
            },
            k => panic!("{k:?}"),
        }
        match &f.items[6].kind {
            ItemKind::Conn { name: Some(n), post, .. } => {
                assert_eq!(n.ident.name, "c");
                assert!(matches!(post.segments[0], Segment::Member(ref m) if m.name == "neurons"));
            }
            k => panic!("{k:?}"),
        }
    }

    #[test]
    fn keywords_are_not_names() {
        assert!(parse(FileId(0), "ensemble for { }").is_err());
        assert!(parse(FileId(0), "ensemble format { }").is_ok());
    }

    #[test]
    fn syntax_error_says_what_was_expected() {
        let d = parse(FileId(0), "ensemble a { neurons = }").unwrap_err();
        assert_eq!(d.code, "E0101");
        assert!(d.message.starts_with("expected an expression"), "{}", d.message);
        assert_eq!(d.primary.unwrap().span.start, 23);
    }

    #[test]
    fn long_expressions_are_refused() {
        let src = format!("const x = {}1", "1 + ".repeat(100_000));
        assert_eq!(parse(FileId(0), &src).unwrap_err().code, "E0102");
        let src = format!("const x = {}1", "-".repeat(100_000));
        assert_eq!(parse(FileId(0), &src).unwrap_err().code, "E0102");
        let src = format!("const x = {}1", "1 + ".repeat(500));
        assert!(parse(FileId(0), &src).is_ok());
    }

    #[test]
    fn deep_nesting_is_refused_not_overflowed() {
        let src = format!("const x = {}1{}", "(".repeat(100_000), ")".repeat(100_000));
        let d = parse(FileId(0), &src).unwrap_err();
        assert_eq!(d.code, "E0102");
        // Brackets inside comments and strings do not count.
        let ok = format!("// {}\nconst s = \"{}\"", "(".repeat(1000), "[".repeat(1000));
        assert!(parse(FileId(0), &ok).is_ok());
    }
}
