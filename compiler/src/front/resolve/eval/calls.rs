//! Calls: constructors recognised by name, user functions and lambdas inlined, built-in
//! functions folded or lowered, and the special functions (`len`, `sum`, `norm`, `dot`, `piecewise`, `zeros`).

use super::super::scope::{Binding, ScopeRef};
use super::super::value::{Ctor, CtorArg, FnVal, Value, CTORS, SPECIALS};
use super::super::{Resolver, MAX_DIMS, R};
use crate::diag::{suggest, Diagnostic};
use crate::front::syntax::ast::{BinOp, Expr, ExprKind};
use crate::front::tables::TKind;
use crate::ir::{Builtin, ScalarExpr};
use crate::source::Span;
use crate::units::Dim;
use std::rc::Rc;

/// User functions may call each other this deep; more is taken as unbounded recursion.
pub const MAX_CALL_DEPTH: usize = 64;

impl<'a> Resolver<'a> {
    pub(super) fn call(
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
        // Not recorded for clearing at the end, unlike declaration scopes: its bindings are
        // older than it, so a cycle of `Rc`s through it passes through a const's state in a
        // recorded scope. (Recording every call kept each inlined call's scope alive.)
        let scope = super::super::scope::Scope::child(home, home.ns);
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
        self.tree(ScalarExpr::Call { builtin: b, args: exprs }, out_dim, span)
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
            // `zeros(n)` a vector, `zeros(rows, cols)` a matrix: the starting transform of
            // a connection a `train` step fits.
            "zeros" => {
                if !(1..=2).contains(&args.len()) {
                    return self.fail(
                        Diagnostic::error("E0408", "`zeros` takes a length, or rows and columns")
                            .at(span, format!("{} argument(s) given", args.len())),
                    );
                }
                let mut sizes = Vec::new();
                for (v, s) in &args {
                    match v {
                        Value::Num(n, d)
                            if *d == Dim::NONE && n.fract() == 0.0 && (1.0..=MAX_DIMS as f64).contains(n) =>
                        {
                            sizes.push(*n as usize)
                        }
                        other => {
                            return self.fail(
                                Diagnostic::error(
                                    "E0401",
                                    format!("a size of `zeros` is a whole number from 1 to {MAX_DIMS}"),
                                )
                                .at(*s, format!("this is {}", other.kind_name())),
                            )
                        }
                    }
                }
                if sizes.iter().product::<usize>() > MAX_DIMS * 256 {
                    return self.fail(
                        Diagnostic::error("E0401", format!("`zeros` holds at most {} values", MAX_DIMS * 256))
                            .at(span, format!("{} asked for", sizes.iter().product::<usize>())),
                    );
                }
                let row = |n: usize| Value::List(Rc::new(vec![Value::Num(0.0, Dim::NONE); n]));
                Ok(match sizes[..] {
                    [n] => row(n),
                    [r, c] => Value::List(Rc::new(vec![row(c); r])),
                    _ => unreachable!("one or two sizes"),
                })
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

pub const BUILTIN_NAMES: &[&str] = &[
    "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "exp", "ln", "log10", "sqrt", "abs",
    "min", "max", "clamp", "floor", "ceil", "round", "sign",
];

fn builtin_name(b: Builtin) -> &'static str {
    BUILTIN_NAMES.iter().copied().find(|n| Builtin::lookup(n) == Some(b)).unwrap_or("?")
}
