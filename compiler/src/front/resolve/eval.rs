//! Expression evaluation: constant folding with unit checks, table reads, and the
//! symbolic evaluation that lowers a lambda to one [`ScalarExpr`] per output.
//!
//! One evaluator serves both: inside a function being lowered, `x` and `t` are `Sym`
//! values and every operation on them builds a tree; everything else folds. So a decoded
//! function such as `x => lo + f(x) * (hi - lo)` with `lo`, `hi` read from a table
//! lowers to a tree with those two numbers in it.

use super::scope::{Binding, ConstState, Entity, Entry, ScopeRef};
use super::value::{Ctor, CtorArg, FnVal, Value, CTORS, SPECIALS, SYMBOLS};
use super::{Reported, Resolver, R};
use crate::diag::{suggest, Diagnostic};
use crate::front::syntax::ast::{BinOp, Expr, ExprKind, UnOp};
use crate::front::tables::{TKind, TVal};
use crate::ir::expr::{binary, ScalarOp};
use crate::ir::{Builtin, ScalarExpr};
use crate::source::Span;
use crate::units::Dim;
use std::rc::Rc;

/// User functions may call each other this deep; more is taken as unbounded recursion.
pub const MAX_CALL_DEPTH: usize = 64;

impl<'a> Resolver<'a> {
    pub fn eval(&mut self, e: &'a Expr, scope: &ScopeRef<'a>) -> R<Value<'a>> {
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
        if let Some((b, home)) = scope.lookup(name) {
            return match &*b {
                Binding::Value(v, _) => Ok(v.clone()),
                Binding::Const { expr, state, span: decl } => {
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
                            let r = self.eval(expr, &home);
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

    fn unary(&mut self, op: UnOp, v: Value<'a>, span: Span) -> R<Value<'a>> {
        match (op, v) {
            (UnOp::Neg, Value::Num(x, d)) => Ok(Value::Num(-x, d)),
            (UnOp::Neg, Value::Param(id, x)) => Ok(Value::Num(-x, Dim(self.model.params[id].unit))),
            (UnOp::Neg, Value::Sym(s, d)) => {
                Ok(Value::Sym(Rc::new(ScalarExpr::Neg { arg: Box::new((*s).clone()) }), d))
            }
            (UnOp::Not, Value::Bool(b)) => Ok(Value::Bool(!b)),
            (UnOp::Not, Value::Sym(s, _)) => {
                Ok(Value::Sym(Rc::new(ScalarExpr::Not { arg: Box::new((*s).clone()) }), Dim::NONE))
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

    fn select(&mut self, c: ScalarExpr, a: Value<'a>, b: Value<'a>, span: Span) -> R<Value<'a>> {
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
                Ok(Value::Sym(
                    Rc::new(ScalarExpr::Select { cond: Box::new(c), then: Box::new(ea), otherwise: Box::new(eb) }),
                    da,
                ))
            }
        }
    }

    fn unit_mismatch<T>(&mut self, what: &str, a: Dim, b: Dim, span: Span) -> R<T> {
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
        Ok(Value::Sym(Rc::new(ScalarExpr::Binary { kind, lhs: Box::new(ea), rhs: Box::new(eb) }), dim))
    }

    pub fn member(&mut self, base: Value<'a>, field: &str, fspan: Span, span: Span) -> R<Value<'a>> {
        match &base {
            Value::Toml(t) => match t.get(field) {
                Some(v) => Ok(self.toml_value(v, span)),
                None => self.missing_field(t, field, fspan, "table"),
            },
            Value::Row { .. } => {
                let row = base.row_tval().cloned().expect("row in range");
                match row.get(field) {
                    Some(v) => Ok(self.toml_value(v, span)),
                    None => self.missing_field(&row, field, fspan, "row"),
                }
            }
            Value::Record(fields) => match fields.iter().find(|(k, _)| *k == field) {
                Some((_, v)) => Ok(v.clone()),
                None => self.fail(
                    Diagnostic::error("E0212", format!("a neuron has no field `{field}`"))
                        .at(fspan, "unknown field")
                        .help("neurons in a synapse rule have `.i` (index), `.x` and `.y` (grid position)"),
                ),
            },
            other => {
                let what = other.kind_name();
                self.fail(
                    Diagnostic::error("E0403", format!("{what} has no fields"))
                        .at(fspan, format!("`.{field}` on {what}")),
                )
            }
        }
    }

    fn missing_field<T>(&mut self, t: &Rc<TVal>, field: &str, fspan: Span, what: &str) -> R<T> {
        let keys = t.keys();
        let noun = if what == "row" { "table row" } else { "table" };
        let mut d = Diagnostic::error("E0212", format!("the {noun} has no field `{field}`")).at(fspan, "read here");
        // The whole file is the root table: pointing at its first line says nothing.
        if t.span.start > 0 {
            d = d.also(t.span, format!("this {what} has no `{field}`"));
        }
        if let Some(s) = suggest(field, keys.iter().copied()) {
            d = d.help(format!("did you mean `{s}`?"));
        } else if !keys.is_empty() {
            d = d.note(format!("it has: {}", keys.join(", ")));
        }
        self.fail(d)
    }

    /// A table value read by the expression at `span`, remembering where it came from.
    fn toml_value(&mut self, v: &Rc<TVal>, span: Span) -> Value<'a> {
        if !matches!(v.kind, TKind::Table(_)) {
            self.toml_origin.insert((span.file, span.start, span.end), v.span);
        }
        self.from_toml(v)
    }

    /// TOML → value: numbers, strings, booleans directly; arrays of plain values as
    /// vectors; arrays of tables and tables stay references (rows are read lazily).
    pub fn from_toml(&self, v: &Rc<TVal>) -> Value<'a> {
        match &v.kind {
            TKind::Num(x) => Value::Num(*x, Dim::NONE),
            TKind::Str(s) => Value::Str(s.as_str().into()),
            TKind::Bool(b) => Value::Bool(*b),
            TKind::Datetime(s) => Value::Str(s.as_str().into()),
            TKind::Array(items) if items.iter().all(|i| !matches!(i.kind, TKind::Table(_))) => {
                Value::List(Rc::new(items.iter().map(|i| self.from_toml(i)).collect()))
            }
            TKind::Array(_) | TKind::Table(_) => Value::Toml(v.clone()),
        }
    }

    pub fn index(&mut self, base: Value<'a>, i: Value<'a>, ispan: Span, span: Span) -> R<Value<'a>> {
        match &base {
            Value::List(items) => {
                let n = items.len();
                let k = self.const_index(&i, n, ispan)?;
                Ok(items[k].clone())
            }
            // A 1-D value is a scalar: `x[0]` is `x`.
            Value::Num(..) | Value::Sym(..) | Value::Param(..) => {
                self.const_index(&i, 1, ispan)?;
                Ok(base.clone())
            }
            Value::Toml(t) => match &t.kind {
                TKind::Array(rows) => {
                    let k = self.const_index(&i, rows.len(), ispan)?;
                    if matches!(rows[k].kind, TKind::Table(_)) {
                        Ok(Value::Row { array: t.clone(), index: k })
                    } else {
                        Ok(self.from_toml(&rows[k]))
                    }
                }
                TKind::Table(_) => {
                    let key = self.key_of(&i, ispan)?;
                    match t.get(&key) {
                        Some(v) => Ok(self.from_toml(v)),
                        None => self.missing_field(t, &key, ispan, "table"),
                    }
                }
                _ => self.type_error("a vector or table", &base, span),
            },
            Value::ParamFamily(ns, name) => {
                let key = self.key_of(&i, ispan)?;
                let found = match &self.ns[ns.index()].entries.get(&**name).map(|e| &e.entry) {
                    Some(Entry::Family(m)) => m.get(&key).copied(),
                    _ => None,
                };
                match found {
                    Some(Entity::Param(id)) => Ok(Value::Param(id, self.model.params[id].default)),
                    _ => self.fail(
                        Diagnostic::error("E0301", format!("no parameter `{name}[{key}]`"))
                            .at(span, "not declared for this index"),
                    ),
                }
            }
            other => self.type_error("a vector or table", &other.clone(), span),
        }
    }

    pub fn const_index(&mut self, i: &Value<'a>, len: usize, span: Span) -> R<usize> {
        match i {
            Value::Num(x, Dim::NONE) if x.fract() == 0.0 && *x >= 0.0 && (*x as usize) < len => Ok(*x as usize),
            Value::Num(x, Dim::NONE) if x.fract() == 0.0 => self.fail(
                Diagnostic::error("E0405", format!("index {x} is out of range"))
                    .at(span, format!("valid indices are 0 to {}", len.saturating_sub(1))),
            ),
            Value::Sym(..) => self.fail(
                Diagnostic::error("E0406", "index must be known at compile time")
                    .at(span, "depends on the input or time"),
            ),
            Value::Row { index, .. } if *index < len => Ok(*index),
            other => self.type_error("a whole-number index", &other.clone(), span),
        }
    }

    /// The key a value names a family member or table field by.
    pub fn key_of(&mut self, v: &Value<'a>, span: Span) -> R<String> {
        match v {
            Value::Num(x, Dim::NONE) if x.fract() == 0.0 && x.abs() < 1e15 => Ok(format!("{}", *x as i64)),
            Value::Str(s) => Ok(s.to_string()),
            Value::Row { index, .. } => {
                let row = v.row_tval().expect("row in range");
                Ok(row.row_name().map(str::to_string).unwrap_or_else(|| index.to_string()))
            }
            other => self.type_error("a row, a string or a whole number", &other.clone(), span),
        }
    }

    fn call(
        &mut self,
        callee: &'a Expr,
        args: &'a [crate::front::syntax::ast::Arg],
        scope: &ScopeRef<'a>,
        span: Span,
    ) -> R<Value<'a>> {
        // Constructors are recognised by name before lookup, unless the name is shadowed.
        if let ExprKind::Ident(name) = &callee.kind {
            if scope.lookup(name).is_none() && Builtin::lookup(name).is_none() {
                if let Some(c) = CTORS.iter().find(|c| **c == name) {
                    let args = args.iter().map(|a| CtorArg { name: a.name.as_ref(), expr: &a.value }).collect();
                    return Ok(Value::Ctor(Rc::new(Ctor { name: c, args, scope: scope.clone(), span })));
                }
                if !SPECIALS.contains(&name.as_str()) && self.lookup_entity(scope.ns, name).is_none() {
                    let mut names: Vec<String> = scope.names();
                    names.extend(CTORS.iter().map(|s| s.to_string()));
                    names.extend(SPECIALS.iter().map(|s| s.to_string()));
                    let mut d =
                        Diagnostic::error("E0301", format!("unknown function `{name}`")).at(callee.span, "not defined");
                    if let Some(s) =
                        suggest(name, names.iter().map(String::as_str).chain(BUILTIN_NAMES.iter().copied()))
                    {
                        d = d.help(format!("did you mean `{s}`?"));
                    }
                    return self.fail(d);
                }
            }
        }
        let f = self.eval(callee, scope)?;
        if let Some(named) = args.iter().find_map(|a| a.name.as_ref()) {
            return self.fail(
                Diagnostic::error(
                    "E0407",
                    format!("`{}` is not a constructor and takes no named arguments", named.name),
                )
                .at(named.span, "named argument"),
            );
        }
        let mut vals = Vec::with_capacity(args.len());
        for a in args {
            vals.push((self.eval(&a.value, scope)?, a.value.span));
        }
        self.apply(f, vals, callee.span, span)
    }

    pub fn apply(&mut self, f: Value<'a>, args: Vec<(Value<'a>, Span)>, fspan: Span, span: Span) -> R<Value<'a>> {
        match f {
            Value::Fn(FnVal::User { params, body, scope, name }) => {
                self.bind_and_eval(params, body, &scope, args, span, Some(name))
            }
            Value::Fn(FnVal::Lambda { params, body, scope }) => {
                self.bind_and_eval(params, body, &scope, args, span, None)
            }
            Value::Fn(FnVal::Builtin(b)) => self.builtin(b, args, span),
            Value::Fn(FnVal::Special(s)) => self.special(s, args, span),
            other => self.type_error("a function", &other, fspan),
        }
    }

    fn bind_and_eval(
        &mut self,
        params: &'a [crate::front::syntax::ast::Ident],
        body: &'a Expr,
        home: &ScopeRef<'a>,
        args: Vec<(Value<'a>, Span)>,
        span: Span,
        name: Option<&str>,
    ) -> R<Value<'a>> {
        if params.len() != args.len() {
            let what = name.map(|n| format!("`{n}`")).unwrap_or_else(|| "this function".into());
            return self.fail(
                Diagnostic::error("E0408", format!("{what} takes {} argument(s), {} given", params.len(), args.len()))
                    .at(span, "called here"),
            );
        }
        if self.call_depth >= MAX_CALL_DEPTH {
            return self.fail(
                Diagnostic::error("E0306", "function calls nest too deeply (recursion is not supported)")
                    .at(span, format!("more than {MAX_CALL_DEPTH} calls deep"))
                    .help("functions are inlined at compile time, so they cannot call themselves"),
            );
        }
        let scope = self.child_scope(home, home.ns);
        for (p, (v, s)) in params.iter().zip(args) {
            scope.vars.borrow_mut().insert(p.name.clone(), Rc::new(Binding::Value(v, s)));
        }
        self.call_depth += 1;
        let r = self.eval(body, &scope);
        self.call_depth -= 1;
        r
    }

    fn builtin(&mut self, b: Builtin, args: Vec<(Value<'a>, Span)>, span: Span) -> R<Value<'a>> {
        // A single vector argument: min/max reduce it, the rest map over it.
        if args.len() == 1 {
            if let Value::List(items) = &args[0].0 {
                if matches!(b, Builtin::Min | Builtin::Max) {
                    let items: Vec<(Value<'a>, Span)> = items.iter().map(|v| (v.clone(), args[0].1)).collect();
                    if items.is_empty() {
                        return self.fail(Diagnostic::error("E0402", "min/max of an empty vector").at(span, "empty"));
                    }
                    return self.builtin(b, items, span);
                }
                let mut out = Vec::with_capacity(items.len());
                for v in items.iter() {
                    out.push(self.builtin(b, vec![(v.clone(), args[0].1)], span)?);
                }
                return Ok(Value::List(Rc::new(out)));
            }
        }
        let ok_arity = match b.arity() {
            Some(n) => args.len() == n,
            None => args.len() >= 2,
        };
        if !ok_arity {
            let want = b.arity().map(|n| n.to_string()).unwrap_or_else(|| "2 or more".into());
            return self.fail(
                Diagnostic::error(
                    "E0408",
                    format!("`{}` takes {want} argument(s), {} given", builtin_name(b), args.len()),
                )
                .at(span, "called here"),
            );
        }
        let mut exprs = Vec::with_capacity(args.len());
        let mut dim = None;
        for (v, s) in &args {
            let (e, d) = self.scalar(v, *s)?;
            if b.needs_plain_args() && d != Dim::NONE {
                return self.fail(
                    Diagnostic::error("E0401", format!("`{}` needs a plain number", builtin_name(b)))
                        .at(*s, format!("this is {}", d.name()))
                        .help("divide by a unit first, e.g. `sin(2*pi*t/T)`"),
                );
            }
            if let Some(prev) = dim {
                if prev != d {
                    return self.unit_mismatch(&format!("the arguments of `{}`", builtin_name(b)), prev, d, *s);
                }
            }
            dim = Some(d);
            exprs.push(e);
        }
        let out_dim = if b.keeps_unit() { dim.unwrap_or(Dim::NONE) } else { Dim::NONE };
        if exprs.iter().all(|e| e.as_const().is_some()) {
            let vals: Vec<f64> = exprs.iter().map(|e| e.as_const().unwrap()).collect();
            let r = b.apply(&vals);
            if !r.is_finite() {
                return self.fail(
                    Diagnostic::error("E0404", format!("`{}` is undefined for these arguments", builtin_name(b)))
                        .at(span, format!("= {r}")),
                );
            }
            return Ok(Value::Num(r, out_dim));
        }
        Ok(Value::Sym(Rc::new(ScalarExpr::Call { builtin: b, args: exprs }), out_dim))
    }

    fn special(&mut self, name: &str, args: Vec<(Value<'a>, Span)>, span: Span) -> R<Value<'a>> {
        let arity = |n: usize, this: &mut Self| -> R<()> {
            if args.len() != n {
                return this.fail(
                    Diagnostic::error("E0408", format!("`{name}` takes {n} argument(s), {} given", args.len()))
                        .at(span, "called here"),
                );
            }
            Ok(())
        };
        match name {
            "len" => {
                arity(1, self)?;
                let n = match &args[0].0 {
                    Value::List(l) => l.len(),
                    Value::Toml(t) => match &t.kind {
                        TKind::Array(a) => a.len(),
                        TKind::Table(m) => m.len(),
                        _ => 1,
                    },
                    Value::Str(s) => s.chars().count(),
                    other => return self.type_error("a vector or table", &other.clone(), args[0].1),
                };
                Ok(Value::Num(n as f64, Dim::NONE))
            }
            "sum" | "norm" => {
                arity(1, self)?;
                let items = self.vector_arg(&args[0])?;
                let mut acc: Option<Value<'a>> = None;
                for v in items.iter() {
                    let term = if name == "norm" {
                        self.binary(BinOp::Mul, v.clone(), v.clone(), args[0].1, args[0].1, span)?
                    } else {
                        v.clone()
                    };
                    acc = Some(match acc {
                        None => term,
                        Some(a) => self.binary(BinOp::Add, a, term, span, span, span)?,
                    });
                }
                let total = acc.unwrap_or(Value::Num(0.0, Dim::NONE));
                if name == "norm" {
                    self.builtin(Builtin::Sqrt, vec![(total, span)], span)
                } else {
                    Ok(total)
                }
            }
            "dot" => {
                arity(2, self)?;
                let a = self.vector_arg(&args[0])?;
                let b = self.vector_arg(&args[1])?;
                let prod = self.binary(BinOp::Mul, Value::List(a), Value::List(b), args[0].1, args[1].1, span)?;
                self.special("sum", vec![(prod, span)], span)
            }
            "piecewise" => {
                if args.len().is_multiple_of(2) {
                    return self.fail(
                        Diagnostic::error("E0408", "`piecewise` takes pairs `cond, value` and a final default")
                            .at(span, format!("{} argument(s) given", args.len())),
                    );
                }
                let mut iter = args.into_iter().rev();
                let (mut acc, _) = iter.next().expect("odd count ≥ 1");
                let rest: Vec<(Value<'a>, Span)> = iter.collect();
                for pair in rest.chunks(2) {
                    let (value, cond) = (&pair[0], &pair[1]);
                    acc = match &cond.0 {
                        Value::Bool(true) => value.0.clone(),
                        Value::Bool(false) => acc,
                        other => {
                            let c = self.scalar(&other.clone(), cond.1)?.0;
                            self.select(c, value.0.clone(), acc, span)?
                        }
                    };
                }
                Ok(acc)
            }
            _ => unreachable!("special `{name}`"),
        }
    }

    fn vector_arg(&mut self, a: &(Value<'a>, Span)) -> R<Rc<Vec<Value<'a>>>> {
        match &a.0 {
            Value::List(l) => Ok(l.clone()),
            v @ (Value::Num(..) | Value::Sym(..)) => Ok(Rc::new(vec![v.clone()])),
            other => self.type_error("a vector", &other.clone(), a.1),
        }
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

pub const BUILTIN_NAMES: &[&str] = &[
    "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "exp", "ln", "log10", "sqrt", "abs",
    "min", "max", "clamp", "floor", "ceil", "round", "sign",
];

fn builtin_name(b: Builtin) -> &'static str {
    BUILTIN_NAMES.iter().copied().find(|n| Builtin::lookup(n) == Some(b)).unwrap_or("?")
}
