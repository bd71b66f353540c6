//! Operators: elementwise on vectors with scalars broadcast, units checked; folded when
//! both sides are constants, built into a tree when one is a symbol.

use super::super::value::Value;
use super::super::{Resolver, R};
use crate::diag::Diagnostic;
use crate::front::syntax::ast::{BinOp, UnOp};
use crate::ir::expr::{binary, ScalarOp};
use crate::ir::ScalarExpr;
use crate::source::Span;
use crate::units::Dim;
use std::rc::Rc;

impl<'a> Resolver<'a> {
    pub(super) fn unary(&mut self, op: UnOp, v: Value<'a>, span: Span) -> R<Value<'a>> {
        match (op, v) {
            (UnOp::Neg, Value::Num(x, d)) => Ok(Value::Num(-x, d)),
            (UnOp::Neg, Value::Param(id, x)) => Ok(Value::Num(-x, Dim(self.model.params[id].unit))),
            (UnOp::Neg, Value::Sym(s, d)) => self.tree(ScalarExpr::Neg { arg: Box::new((*s).clone()) }, d, span),
            (UnOp::Not, Value::Bool(b)) => Ok(Value::Bool(!b)),
            (UnOp::Not, Value::Sym(s, _)) => {
                self.tree(ScalarExpr::Not { arg: Box::new((*s).clone()) }, Dim::NONE, span)
            }
            (op, Value::List(items)) => {
                let mut out = Vec::with_capacity(items.len());
                for i in items.iter() {
                    out.push(self.unary(op, i.clone(), span)?);
                }
                Ok(Value::List(Rc::new(out)))
            }
            (UnOp::Neg, other) => self.type_error("a number", &other, span),
            (UnOp::Not, other) => self.type_error("a boolean", &other, span),
        }
    }

    /// A value that depends on the input, charged by its size: building it cloned its operands.
    pub(super) fn tree(&mut self, e: ScalarExpr, d: Dim, span: Span) -> R<Value<'a>> {
        self.charge_tree(&e, span)?;
        Ok(Value::Sym(Rc::new(e), d))
    }

    /// A scalar operand as an expression tree and its unit; `None` if not numeric.
    fn as_scalar(&self, v: &Value<'a>) -> Option<(ScalarExpr, Dim)> {
        match v {
            Value::Num(x, d) => Some((ScalarExpr::constant(*x), *d)),
            Value::Bool(b) => Some((ScalarExpr::constant(f64::from(*b)), Dim::NONE)),
            Value::Sym(s, d) => Some(((**s).clone(), *d)),
            Value::Param(id, _) => Some((ScalarExpr::Param { id: *id }, Dim(self.model.params[*id].unit))),
            _ => None,
        }
    }

    pub fn scalar(&mut self, v: &Value<'a>, span: Span) -> R<(ScalarExpr, Dim)> {
        match self.as_scalar(v) {
            Some(s) => Ok(s),
            None => self.type_error("a number", v, span),
        }
    }

    pub(super) fn select(&mut self, c: ScalarExpr, a: Value<'a>, b: Value<'a>, span: Span) -> R<Value<'a>> {
        match (&a, &b) {
            (Value::List(x), Value::List(y)) if x.len() == y.len() => {
                let mut out = Vec::with_capacity(x.len());
                for (p, q) in x.iter().zip(y.iter()) {
                    out.push(self.select(c.clone(), p.clone(), q.clone(), span)?);
                }
                Ok(Value::List(Rc::new(out)))
            }
            _ => {
                let (ea, da) = self.scalar(&a, span)?;
                let (eb, db) = self.scalar(&b, span)?;
                if da != db {
                    return self.unit_mismatch("both branches of `if`", da, db, span);
                }
                self.tree(
                    ScalarExpr::Select { cond: Box::new(c), then: Box::new(ea), otherwise: Box::new(eb) },
                    da,
                    span,
                )
            }
        }
    }

    pub(super) fn unit_mismatch<T>(&mut self, what: &str, a: Dim, b: Dim, span: Span) -> R<T> {
        self.fail(
            Diagnostic::error("E0401", format!("unit mismatch: {what} must have the same unit"))
                .at(span, format!("{} and {}", a.name(), b.name()))
                .help("write times with s/ms/us and frequencies with Hz/kHz on both sides"),
        )
    }

    pub fn binary(&mut self, op: BinOp, a: Value<'a>, b: Value<'a>, sa: Span, sb: Span, span: Span) -> R<Value<'a>> {
        // Vectors work elementwise, with scalars broadcast.
        match (&a, &b) {
            (Value::List(x), Value::List(y)) => {
                if x.len() != y.len() {
                    return self.fail(
                        Diagnostic::error("E0402", format!("vector sizes differ: {} and {}", x.len(), y.len()))
                            .at(span, format!("`{}` needs vectors of equal size", op.text())),
                    );
                }
                let mut out = Vec::with_capacity(x.len());
                for (p, q) in x.iter().zip(y.iter()) {
                    out.push(self.binary(op, p.clone(), q.clone(), sa, sb, span)?);
                }
                return Ok(Value::List(Rc::new(out)));
            }
            (Value::List(x), _) => {
                let mut out = Vec::with_capacity(x.len());
                for p in x.iter() {
                    out.push(self.binary(op, p.clone(), b.clone(), sa, sb, span)?);
                }
                return Ok(Value::List(Rc::new(out)));
            }
            (_, Value::List(y)) => {
                let mut out = Vec::with_capacity(y.len());
                for q in y.iter() {
                    out.push(self.binary(op, a.clone(), q.clone(), sa, sb, span)?);
                }
                return Ok(Value::List(Rc::new(out)));
            }
            _ => {}
        }
        match (op, &a, &b) {
            (BinOp::Eq | BinOp::Ne, Value::Str(x), Value::Str(y)) => {
                return Ok(Value::Bool((x == y) == (op == BinOp::Eq)));
            }
            (BinOp::Add, Value::Str(x), Value::Str(y)) => return Ok(Value::Str(format!("{x}{y}").into())),
            (BinOp::Eq | BinOp::Ne, Value::Bool(x), Value::Bool(y)) => {
                return Ok(Value::Bool((x == y) == (op == BinOp::Eq)));
            }
            (BinOp::And | BinOp::Or, Value::Bool(x), Value::Bool(y)) => {
                return Ok(Value::Bool(if op == BinOp::And { *x && *y } else { *x || *y }));
            }
            (BinOp::Eq | BinOp::Ne, Value::Row { .. }, Value::Row { .. }) => {
                let same = a.row_tval().map(|r| r.span.range()) == b.row_tval().map(|r| r.span.range());
                return Ok(Value::Bool(same == (op == BinOp::Eq)));
            }
            _ => {}
        }
        let Some((ea, da)) = self.as_scalar(&a) else { return self.type_error("a number", &a, sa) };
        let Some((eb, db)) = self.as_scalar(&b) else { return self.type_error("a number", &b, sb) };
        let logical = matches!(op, BinOp::And | BinOp::Or);
        if logical && (!matches!(a, Value::Bool(_) | Value::Sym(..)) || !matches!(b, Value::Bool(_) | Value::Sym(..))) {
            let bad = if matches!(a, Value::Bool(_) | Value::Sym(..)) { (&b, sb) } else { (&a, sa) };
            return self.type_error("a boolean", &bad.0.clone(), bad.1);
        }
        let dim = match op {
            BinOp::Add
            | BinOp::Sub
            | BinOp::Rem
            | BinOp::Lt
            | BinOp::Le
            | BinOp::Gt
            | BinOp::Ge
            | BinOp::Eq
            | BinOp::Ne => {
                if da != db {
                    return self.unit_mismatch(&format!("the operands of `{}`", op.text()), da, db, span);
                }
                if matches!(op, BinOp::Add | BinOp::Sub | BinOp::Rem) {
                    da
                } else {
                    Dim::NONE
                }
            }
            BinOp::Mul => Dim(da.0 + db.0),
            BinOp::Div => Dim(da.0 - db.0),
            BinOp::Pow => {
                if db != Dim::NONE {
                    return self
                        .fail(Diagnostic::error("E0401", "an exponent must be a plain number").at(sb, db.name()));
                }
                match (da, eb.as_const()) {
                    (Dim::NONE, _) => Dim::NONE,
                    (d, Some(n)) if n.fract() == 0.0 && n.abs() <= 8.0 => Dim(d.0 * n as i8),
                    (d, _) => {
                        return self.fail(
                            Diagnostic::error("E0401", format!("cannot raise {} to a non-integer power", d.name()))
                                .at(sa, "has a unit"),
                        )
                    }
                }
            }
            BinOp::And | BinOp::Or => Dim::NONE,
        };
        let kind = scalar_op(op);
        let comparison = matches!(
            op,
            BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge | BinOp::Eq | BinOp::Ne | BinOp::And | BinOp::Or
        );
        if let (Some(x), Some(y)) = (ea.as_const(), eb.as_const()) {
            let r = binary(kind, x, y);
            if comparison {
                return Ok(Value::Bool(r != 0.0));
            }
            if !r.is_finite() {
                let what = if op == BinOp::Div && y == 0.0 { "division by zero" } else { "result out of range" };
                return self
                    .fail(Diagnostic::error("E0404", format!("{what} in a constant expression")).at(span, "here"));
            }
            return Ok(Value::Num(r, dim));
        }
        self.tree(ScalarExpr::Binary { kind, lhs: Box::new(ea), rhs: Box::new(eb) }, dim, span)
    }
}

fn scalar_op(op: BinOp) -> ScalarOp {
    match op {
        BinOp::Or => ScalarOp::Or,
        BinOp::And => ScalarOp::And,
        BinOp::Eq => ScalarOp::Eq,
        BinOp::Ne => ScalarOp::Ne,
        BinOp::Lt => ScalarOp::Lt,
        BinOp::Le => ScalarOp::Le,
        BinOp::Gt => ScalarOp::Gt,
        BinOp::Ge => ScalarOp::Ge,
        BinOp::Add => ScalarOp::Add,
        BinOp::Sub => ScalarOp::Sub,
        BinOp::Mul => ScalarOp::Mul,
        BinOp::Div => ScalarOp::Div,
        BinOp::Rem => ScalarOp::Rem,
        BinOp::Pow => ScalarOp::Pow,
    }
}
