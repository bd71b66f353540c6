//! pest parse tree → [`ast`](super::ast). Syntax errors become diagnostics with the
//! position pest stopped at and what it expected there.

mod errors;
mod expr;
mod items;

use super::ast::*;
use crate::diag::Diagnostic;
use crate::source::{FileId, Span};
use errors::{check_nesting, syntax_error};
use pest::iterators::Pair;
use pest::Parser as _;
use std::cell::RefCell;
use std::collections::HashMap;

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
