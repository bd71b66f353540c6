//! Expression evaluation: constant folding with unit checks, table reads, and the
//! symbolic evaluation that lowers a lambda to one [`ScalarExpr`](crate::ir::ScalarExpr)
//! per output.
//!
//! One evaluator serves both: inside a function being lowered, `x` and `t` are `Sym`
//! values and every operation on them builds a tree; everything else folds. So a decoded
//! function such as `x => lo + f(x) * (hi - lo)` with `lo`, `hi` read from a table
//! lowers to a tree with those two numbers in it.

mod access;
mod calls;
mod ops;

use super::scope::{Binding, ConstState, Entity, Entry, ScopeRef};
use super::value::{FnVal, Value, SPECIALS, SYMBOLS};
use super::{Reported, Resolver, R};
use crate::diag::{suggest, Diagnostic};
use crate::front::syntax::ast::{BinOp, Expr, ExprKind};
use crate::ir::Builtin;
use crate::source::Span;
use crate::units::Dim;
use std::rc::Rc;

impl<'a> Resolver<'a> {
    pub fn eval(&mut self, e: &'a Expr, scope: &ScopeRef<'a>) -> R<Value<'a>> {
        self.charge(1, e.span)?;
        match &e.kind {
            ExprKind::Number { value, .. } => self.finite(*value, Dim::NONE, e.span),
            ExprKind::Quantity { value, unit, .. } => {
                let (scale, p) = unit.si();
                self.finite(value * scale, Dim(p), e.span)
            }
            ExprKind::Str(s) => Ok(Value::Str(s.as_str().into())),
            ExprKind::Bool(b) => Ok(Value::Bool(*b)),
            ExprKind::Ident(name) => self.lookup_value(name, e.span, scope),
            ExprKind::Paren(inner) => self.eval(inner, scope),
            ExprKind::Vector(items) => {
                let mut out = Vec::with_capacity(items.len());
                for i in items {
                    out.push(self.eval(i, scope)?);
                }
                Ok(Value::List(Rc::new(out)))
            }
            ExprKind::Unary(op, arg) => {
                let v = self.eval(arg, scope)?;
                self.unary(*op, v, e.span)
            }
            ExprKind::Binary(op, lhs, rhs) => {
                let a = self.eval(lhs, scope)?;
                // `&&` and `||` on constants short-circuit, so `i > 0 && x[i - 1] > 0` works.
                match (op, &a) {
                    (BinOp::And, Value::Bool(false)) => return Ok(Value::Bool(false)),
                    (BinOp::Or, Value::Bool(true)) => return Ok(Value::Bool(true)),
                    _ => {}
                }
                let b = self.eval(rhs, scope)?;
                self.binary(*op, a, b, lhs.span, rhs.span, e.span)
            }
            ExprKind::If { cond, then, otherwise } => {
                let c = self.eval(cond, scope)?;
                match c {
                    Value::Bool(true) => self.eval(then, scope),
                    Value::Bool(false) => self.eval(otherwise, scope),
                    Value::Sym(..) | Value::Num(..) => {
                        let c = self.scalar(&c, cond.span)?.0;
                        let a = self.eval(then, scope)?;
                        let b = self.eval(otherwise, scope)?;
                        self.select(c, a, b, e.span)
                    }
                    other => self.type_error("a condition (true or false)", &other, cond.span),
                }
            }
            ExprKind::Lambda { params, body } => Ok(Value::Fn(FnVal::Lambda { params, body, scope: scope.clone() })),
            ExprKind::Member(base, field) => {
                let b = self.eval(base, scope)?;
                self.member(b, &field.name, field.span, e.span)
            }
            ExprKind::Index(base, index) => {
                let b = self.eval(base, scope)?;
                let i = self.eval(index, scope)?;
                self.index(b, i, index.span, e.span)
            }
            ExprKind::Call { callee, args } => self.call(callee, args, scope, e.span),
        }
    }

    fn finite(&mut self, v: f64, d: Dim, span: Span) -> R<Value<'a>> {
        if v.is_finite() {
            Ok(Value::Num(v, d))
        } else {
            self.fail(Diagnostic::error("E0404", "number out of range").at(span, "too large to represent"))
        }
    }

    pub fn fail<T>(&mut self, mut d: Diagnostic) -> R<T> {
        // An error about a value read from a table also points at the table line.
        if let Some(l) = &d.primary {
            if let Some(&origin) = self.toml_origin.get(&(l.span.file, l.span.start, l.span.end)) {
                d = d.also(origin, "the value comes from here");
            }
        }
        self.diags.push(d);
        Err(Reported)
    }

    pub fn type_error<T>(&mut self, wanted: &str, got: &Value<'a>, span: Span) -> R<T> {
        let got = got.kind_name();
        self.fail(
            Diagnostic::error("E0403", format!("expected {wanted}, found {got}")).at(span, format!("this is {got}")),
        )
    }

    pub(super) fn lookup_value(&mut self, name: &str, span: Span, scope: &ScopeRef<'a>) -> R<Value<'a>> {
        if let Some((b, _)) = scope.lookup(name) {
            return match &*b {
                Binding::Value(v, _) => Ok(v.clone()),
                Binding::Const { expr, state, span: decl, scope: home } => {
                    let current = std::mem::replace(&mut *state.borrow_mut(), ConstState::Evaluating);
                    match current {
                        ConstState::Done(v) => {
                            *state.borrow_mut() = ConstState::Done(v.clone());
                            Ok(v)
                        }
                        ConstState::Failed => {
                            *state.borrow_mut() = ConstState::Failed;
                            Err(Reported)
                        }
                        ConstState::Evaluating => {
                            *state.borrow_mut() = ConstState::Failed;
                            self.fail(
                                Diagnostic::error("E0305", format!("constant `{name}` is defined in terms of itself"))
                                    .at(span, "used here while it is being computed")
                                    .also(*decl, "defined here"),
                            )
                        }
                        ConstState::Pending => {
                            let r = self.eval(expr, home);
                            *state.borrow_mut() = match &r {
                                Ok(v) => ConstState::Done(v.clone()),
                                Err(_) => ConstState::Failed,
                            };
                            r
                        }
                    }
                }
            };
        }
        match name {
            "pi" => return Ok(Value::Num(std::f64::consts::PI, Dim::NONE)),
            "e" => return Ok(Value::Num(std::f64::consts::E, Dim::NONE)),
            _ => {}
        }
        if let Some(b) = Builtin::lookup(name) {
            return Ok(Value::Fn(FnVal::Builtin(b)));
        }
        if let Some(s) = SPECIALS.iter().find(|s| **s == name) {
            return Ok(Value::Fn(FnVal::Special(s)));
        }
        if let Some(ent) = self.lookup_entity(scope.ns, name) {
            return match ent {
                Some(Entry::Single(Entity::Param(id))) => Ok(Value::Param(*id, self.model.params[*id].default)),
                Some(Entry::Family(members)) if members.values().all(|m| matches!(m, Entity::Param(_))) => {
                    Ok(Value::ParamFamily(self.owner_ns(scope.ns, name), name.into()))
                }
                Some(Entry::Single(e)) => {
                    let kind = e.kind_name();
                    self.fail(
                        Diagnostic::error("E0303", format!("`{name}` is {kind}, not a value"))
                            .at(span, "cannot be used in an expression")
                            .help("objects are connected with `->`, not computed with"),
                    )
                }
                _ => self.fail(
                    Diagnostic::error("E0303", format!("`{name}` is a family of objects, not a value"))
                        .at(span, "cannot be used in an expression"),
                ),
            };
        }
        if let Some(s) = SYMBOLS.iter().find(|s| **s == name) {
            return Ok(Value::Symbol((*s).into()));
        }
        let mut names = scope.names();
        names.extend(["pi", "e"].map(String::from));
        let hint = suggest(name, names.iter().map(String::as_str)).map(|s| format!("did you mean `{s}`?"));
        let mut d = Diagnostic::error("E0301", format!("unknown name `{name}`")).at(span, "not defined here");
        if matches!(name, "s" | "ms" | "us" | "Hz" | "kHz") {
            d = d.help(format!("a unit follows a number on the same line: `1 {name}`"));
        } else if let Some(h) = hint {
            d = d.help(h);
        }
        self.fail(d)
    }

    /// Find `name` in the namespace chain, for parameters used in expressions.
    fn lookup_entity(&self, mut ns: crate::ir::SubnetId, name: &str) -> Option<Option<&Entry>> {
        loop {
            if let Some(e) = self.ns[ns.index()].entries.get(name) {
                return Some(Some(&e.entry));
            }
            ns = self.ns[ns.index()].lexical_parent?;
        }
    }

    fn owner_ns(&self, mut ns: crate::ir::SubnetId, name: &str) -> crate::ir::SubnetId {
        loop {
            if self.ns[ns.index()].entries.contains_key(name) {
                return ns;
            }
            match self.ns[ns.index()].lexical_parent {
                Some(p) => ns = p,
                None => return ns,
            }
        }
    }
}
