//! Expressions: operator precedence by a Pratt parser over pest's pairs, postfix calls,
//! indices and members, primaries, and the limits on depth and length.

use super::super::ast::*;
use super::{is_keyword, Builder, Rule, MAX_EXPR_TERMS, MAX_NESTING};
use crate::diag::Diagnostic;
use crate::source::Span;
use pest::iterators::Pair;
use pest::pratt_parser::{Assoc, Op, PrattParser};
use std::sync::OnceLock;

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

impl Builder<'_> {
    pub(super) fn call_args(&self, p: Pair<Rule>) -> Vec<Arg> {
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

    pub(super) fn expr(&self, p: Pair<Rule>) -> Expr {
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

    pub(super) fn too_deep(&self, span: Span) -> Expr {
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

fn parse_number(text: &str) -> f64 {
    // The grammar only admits digits, one dot, an exponent and underscores, all of which
    // `f64::from_str` accepts once the underscores are gone; overflow gives infinity,
    // which the resolver reports as out of range.
    text.replace('_', "").parse().unwrap_or(f64::INFINITY)
}
