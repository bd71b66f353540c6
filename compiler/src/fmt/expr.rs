//! Expressions: operators with the parentheses their precedence needs, and the parts of
//! an expression that may break (only its last).

use super::doc::DocBuf;
use super::Printer;
use crate::front::syntax::ast::*;

impl Printer<'_> {
    /// `(args)`; the opening parenthesis is the first code from `open_from` on.
    pub(super) fn args_into(&mut self, out: &mut DocBuf, args: &[Arg], open_from: usize) {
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
    pub(super) fn flat_into(&mut self, out: &mut DocBuf, e: &Expr, tail: bool) {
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
    pub(super) fn expr_into(&mut self, out: &mut DocBuf, e: &Expr, tail: bool) {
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

pub(super) fn string_text(s: &str) -> String {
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
    use crate::fmt::format_expr;
    use crate::front::syntax::ast::*;
    use crate::front::syntax::parse_expr;
    use crate::source::{FileId, Span};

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
}
