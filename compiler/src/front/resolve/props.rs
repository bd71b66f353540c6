//! Reading `{ key = value }` property lists: each key at most once, unknown keys reported
//! with the valid ones, and typed accessors with unit and range checks.

use super::scope::ScopeRef;
use super::value::{Ctor, Value};
use super::{Resolver, R};
use crate::diag::{suggest, Diagnostic};
use crate::front::syntax::ast::{Expr, Prop, Props};
use crate::ir::{Dist, NeuronType, Synapse};
use crate::source::Span;
use crate::units::Dim;
use std::rc::Rc;

pub struct PropReader<'a> {
    props: Vec<(&'a Prop, bool)>,
    /// What the properties belong to, for messages ("ensemble", "connection", …).
    pub what: &'static str,
}

impl<'a> PropReader<'a> {
    pub fn new(r: &mut Resolver<'a>, props: Option<&'a Props>, what: &'static str) -> PropReader<'a> {
        let mut out: Vec<(&'a Prop, bool)> = Vec::new();
        for p in props.map(|p| p.props.as_slice()).unwrap_or(&[]) {
            if let Some((first, _)) = out.iter().find(|(q, _)| q.key.name == p.key.name) {
                r.diags.push(
                    Diagnostic::error("E0502", format!("property `{}` is set twice", p.key.name))
                        .at(p.key.span, "set again here")
                        .also(first.key.span, "first set here"),
                );
                continue;
            }
            out.push((p, false));
        }
        PropReader { props: out, what }
    }

    pub fn get(&mut self, key: &str) -> Option<&'a Prop> {
        self.props.iter_mut().find(|(p, _)| p.key.name == key).map(|(p, used)| {
            *used = true;
            *p
        })
    }

    pub fn expr(&mut self, key: &str) -> Option<&'a Expr> {
        self.get(key).map(|p| &p.value)
    }

    /// Report every property nobody asked for.
    pub fn finish(self, r: &mut Resolver<'a>, allowed: &[&str]) {
        for (p, used) in self.props {
            if used {
                continue;
            }
            let mut d = Diagnostic::error(
                "E0501",
                format!("unknown property `{}` for {} {}", p.key.name, article(self.what), self.what),
            )
            .at(p.key.span, "not a property here");
            d = match suggest(&p.key.name, allowed.iter().copied()) {
                Some(s) => d.help(format!("did you mean `{s}`?")),
                None => d.note(format!("valid properties: {}", allowed.join(", "))),
            };
            r.diags.push(d);
        }
    }
}

fn article(w: &str) -> &'static str {
    if w.starts_with(['a', 'e', 'i', 'o', 'u']) {
        "an"
    } else {
        "a"
    }
}

impl<'a> Resolver<'a> {
    /// A whole number in `min..=max`.
    pub fn as_count(&mut self, v: &Value<'a>, what: &str, min: usize, max: usize, span: Span) -> R<usize> {
        match v {
            Value::Num(x, Dim::NONE) if x.fract() == 0.0 && *x >= min as f64 && *x <= max as f64 => Ok(*x as usize),
            Value::Num(x, Dim::NONE) => {
                let label = if x.fract() != 0.0 { "not a whole number" } else { "out of range" };
                self.fail(
                    Diagnostic::error(
                        "E0404",
                        format!("`{what}` must be a whole number from {min} to {max}, found {x}"),
                    )
                    .at(span, label),
                )
            }
            Value::Toml(t) if matches!(t.kind, crate::front::tables::TKind::Array(_)) => {
                let n = match &t.kind {
                    crate::front::tables::TKind::Array(a) => a.len(),
                    _ => 0,
                };
                if n < min || n > max {
                    return self.fail(
                        Diagnostic::error(
                            "E0404",
                            format!("`{what}` must be from {min} to {max}, the table has {n} rows"),
                        )
                        .at(span, "here"),
                    );
                }
                Ok(n)
            }
            other => self.type_error("a whole number", other, span),
        }
    }

    pub fn eval_count(&mut self, e: &'a Expr, scope: &ScopeRef<'a>, what: &str, min: usize, max: usize) -> R<usize> {
        let v = self.eval(e, scope)?;
        self.as_count(&v, what, min, max, e.span)
    }

    /// A number with the given unit.
    pub fn as_quantity(&mut self, v: &Value<'a>, dim: Dim, what: &str, span: Span) -> R<f64> {
        match v {
            Value::Num(x, d) if *d == dim => Ok(*x),
            Value::Param(id, x) if Dim(self.model.params[*id].unit) == dim => Ok(*x),
            Value::Num(x, d) => {
                let mut diag =
                    Diagnostic::error("E0401", format!("`{what}` must be {}, found {}", dim.name(), d.name()))
                        .at(span, format!("this is {}", d.name()));
                if *d == Dim::NONE && dim != Dim::NONE {
                    diag = diag.help(format!("add a unit, {} (this is {x} without one)", dim.example()));
                }
                self.fail(diag)
            }
            other => self.type_error(&dim.name(), other, span),
        }
    }

    pub fn eval_quantity(&mut self, e: &'a Expr, scope: &ScopeRef<'a>, dim: Dim, what: &str) -> R<f64> {
        let v = self.eval(e, scope)?;
        self.as_quantity(&v, dim, what, e.span)
    }

    pub fn eval_positive(
        &mut self,
        e: &'a Expr,
        scope: &ScopeRef<'a>,
        dim: Dim,
        what: &str,
        allow_zero: bool,
    ) -> R<f64> {
        let x = self.eval_quantity(e, scope, dim, what)?;
        if x < 0.0 || (!allow_zero && x == 0.0) {
            let bound = if allow_zero { "zero or more" } else { "more than zero" };
            return self
                .fail(Diagnostic::error("E0404", format!("`{what}` must be {bound}")).at(e.span, format!("= {x}")));
        }
        Ok(x)
    }

    pub fn eval_bool(&mut self, e: &'a Expr, scope: &ScopeRef<'a>) -> R<bool> {
        match self.eval(e, scope)? {
            Value::Bool(b) => Ok(b),
            other => self.type_error("true or false", &other, e.span),
        }
    }

    /// A vector of plain numbers of length `len` (or any length for `None`).
    pub fn as_numbers(&mut self, v: &Value<'a>, len: Option<usize>, what: &str, span: Span) -> R<Vec<f64>> {
        self.as_quantities(v, len, Dim::NONE, what, span)
    }

    pub fn as_quantities(
        &mut self,
        v: &Value<'a>,
        len: Option<usize>,
        dim: Dim,
        what: &str,
        span: Span,
    ) -> R<Vec<f64>> {
        let Value::List(items) = v else { return self.type_error("a vector", v, span) };
        if let Some(n) = len {
            if items.len() != n {
                return self.fail(
                    Diagnostic::error("E0402", format!("`{what}` needs {n} values, found {}", items.len()))
                        .at(span, "wrong size"),
                );
            }
        }
        items.iter().map(|i| self.as_quantity(i, dim, what, span)).collect()
    }

    /// A matrix as rows of plain numbers; each row of length `cols` if given.
    pub fn as_matrix(
        &mut self,
        v: &Value<'a>,
        cols: Option<usize>,
        what: &str,
        span: Span,
    ) -> R<(usize, usize, Vec<f64>)> {
        let Value::List(rows) = v else { return self.type_error("a matrix (a vector of rows)", v, span) };
        let mut out = Vec::new();
        let mut width = cols;
        for row in rows.iter() {
            let vals = self.as_numbers(row, width, what, span)?;
            width = Some(vals.len());
            out.extend(vals);
        }
        Ok((rows.len(), width.unwrap_or(0), out))
    }

    pub fn ctor_of(&mut self, v: &Value<'a>, allowed: &[&str], what: &str, span: Span) -> R<Rc<Ctor<'a>>> {
        match v {
            Value::Ctor(c) if allowed.contains(&c.name) => Ok(c.clone()),
            Value::Ctor(c) => self.fail(
                Diagnostic::error("E0503", format!("`{}(…)` is not valid for `{what}`", c.name))
                    .at(c.span, "not allowed here")
                    .note(format!("expected one of: {}", allowed.join(", "))),
            ),
            other => self.type_error(&format!("one of {}", allowed.join(", ")), other, span),
        }
    }

    /// Arguments of a constructor by position and name, each at most once.
    pub fn ctor_args(&mut self, c: &Ctor<'a>, names: &[&str]) -> R<Vec<Option<&'a Expr>>> {
        let mut out: Vec<Option<&'a Expr>> = vec![None; names.len()];
        let mut positional = 0;
        let mut named_seen = false;
        for a in &c.args {
            let slot = match a.name {
                Some(n) => {
                    named_seen = true;
                    match names.iter().position(|k| *k == n.name) {
                        Some(i) => i,
                        None => {
                            let mut d =
                                Diagnostic::error("E0407", format!("`{}` has no argument `{}`", c.name, n.name))
                                    .at(n.span, "unknown argument");
                            d = match suggest(&n.name, names.iter().copied()) {
                                Some(s) => d.help(format!("did you mean `{s}`?")),
                                None => d.note(format!("arguments: {}", names.join(", "))),
                            };
                            return self.fail(d);
                        }
                    }
                }
                None => {
                    if named_seen {
                        return self.fail(
                            Diagnostic::error("E0407", "positional argument after a named one")
                                .at(a.expr.span, "give it a name"),
                        );
                    }
                    positional += 1;
                    if positional > names.len() {
                        return self.fail(
                            Diagnostic::error(
                                "E0408",
                                format!("`{}` takes at most {} argument(s)", c.name, names.len()),
                            )
                            .at(a.expr.span, "extra argument"),
                        );
                    }
                    positional - 1
                }
            };
            if out[slot].is_some() {
                return self.fail(
                    Diagnostic::error("E0407", format!("argument `{}` of `{}` given twice", names[slot], c.name))
                        .at(a.expr.span, "again here"),
                );
            }
            out[slot] = Some(a.expr);
        }
        Ok(out)
    }

    pub fn require_arg(&mut self, c: &Ctor<'a>, arg: Option<&'a Expr>, name: &str) -> R<&'a Expr> {
        match arg {
            Some(e) => Ok(e),
            None => self.fail(
                Diagnostic::error("E0408", format!("`{}` needs `{name}`", c.name))
                    .at(c.span, format!("`{name}` missing")),
            ),
        }
    }

    /// An optional `seed = k` (a whole number below 2³²).
    pub fn seed_prop(&mut self, p: &mut PropReader<'a>, scope: &ScopeRef<'a>) -> R<Option<u64>> {
        match p.expr("seed") {
            Some(e) => Ok(Some(self.eval_count(e, scope, "seed", 0, u32::MAX as usize)? as u64)),
            None => Ok(None),
        }
    }

    /// An optional `neuron = …`, Nengo's LIF by default.
    pub fn neuron_prop(&mut self, p: &mut PropReader<'a>, scope: &ScopeRef<'a>) -> R<NeuronType> {
        match p.expr("neuron") {
            Some(e) => self.neuron_type(e, scope),
            None => Ok(NeuronType::NENGO_LIF),
        }
    }

    /// `synapse = 10 ms | lowpass(10 ms) | alpha(5 ms) | none`.
    pub fn synapse(&mut self, e: &'a Expr, scope: &ScopeRef<'a>) -> R<Synapse> {
        let v = self.eval(e, scope)?;
        let (kind, tau_expr) = match &v {
            Value::Symbol(s) if &**s == "none" => return Ok(Synapse::None),
            Value::Num(..) => {
                let tau = self.as_quantity(&v, Dim::TIME, "synapse", e.span)?;
                return self.lowpass(tau, e.span);
            }
            _ => {
                let c = self.ctor_of(&v, &["lowpass", "alpha"], "synapse", e.span)?;
                let args = self.ctor_args(&c, &["tau"])?;
                let tau = self.require_arg(&c, args[0], "tau")?;
                (c.name, tau)
            }
        };
        let tau = self.eval_positive(tau_expr, scope, Dim::TIME, "tau", true)?;
        if kind == "alpha" {
            Ok(if tau == 0.0 { Synapse::None } else { Synapse::Alpha { tau } })
        } else {
            self.lowpass(tau, e.span)
        }
    }

    fn lowpass(&mut self, tau: f64, span: Span) -> R<Synapse> {
        if tau < 0.0 {
            return self.fail(
                Diagnostic::error("E0404", "a synapse time constant cannot be negative").at(span, format!("= {tau} s")),
            );
        }
        Ok(if tau == 0.0 { Synapse::None } else { Synapse::Lowpass { tau } })
    }

    /// `neuron = lif(tau_rc = 20 ms, tau_ref = 2 ms) | lif_rate(…) | relu(…)` or a bare name.
    pub fn neuron_type(&mut self, e: &'a Expr, scope: &ScopeRef<'a>) -> R<NeuronType> {
        let v = self.eval(e, scope)?;
        let names = ["lif", "lif_rate", "relu"];
        let c = match &v {
            Value::Symbol(s) if names.contains(&&**s) => {
                return Ok(match &**s {
                    "lif" => NeuronType::NENGO_LIF,
                    "lif_rate" => NeuronType::LifRate { tau_rc: 0.02, tau_ref: 0.002, amplitude: 1.0 },
                    _ => NeuronType::Relu { amplitude: 1.0 },
                })
            }
            _ => self.ctor_of(&v, &names, "neuron", e.span)?,
        };
        let num = |r: &mut Self, a: Option<&'a Expr>, dim: Dim, what: &str, default: f64, zero_ok: bool| -> R<f64> {
            match a {
                Some(x) => r.eval_positive(x, scope, dim, what, zero_ok),
                None => Ok(default),
            }
        };
        match c.name {
            "lif" => {
                let a = self.ctor_args(&c, &["tau_rc", "tau_ref", "min_voltage", "amplitude"])?;
                let tau_rc = num(self, a[0], Dim::TIME, "tau_rc", 0.02, false)?;
                let tau_ref = num(self, a[1], Dim::TIME, "tau_ref", 0.002, true)?;
                let min_voltage = match a[2] {
                    Some(x) => {
                        let v = self.eval_quantity(x, scope, Dim::NONE, "min_voltage")?;
                        // Nengo's LIF takes min_voltage ≤ 0 (its parameter's bound); NaN too
                        // is no floor.
                        if v > 0.0 || v.is_nan() {
                            return self.fail(
                                Diagnostic::error("E0404", "`min_voltage` must be zero or less (a floor below the reset voltage 0, as in Nengo)")
                                    .at(x.span, format!("= {v}")),
                            );
                        }
                        v
                    }
                    None => 0.0,
                };
                let amplitude = num(self, a[3], Dim::NONE, "amplitude", 1.0, false)?;
                Ok(NeuronType::Lif { tau_rc, tau_ref, min_voltage, amplitude })
            }
            "lif_rate" => {
                let a = self.ctor_args(&c, &["tau_rc", "tau_ref", "amplitude"])?;
                let tau_rc = num(self, a[0], Dim::TIME, "tau_rc", 0.02, false)?;
                let tau_ref = num(self, a[1], Dim::TIME, "tau_ref", 0.002, true)?;
                let amplitude = num(self, a[2], Dim::NONE, "amplitude", 1.0, false)?;
                Ok(NeuronType::LifRate { tau_rc, tau_ref, amplitude })
            }
            _ => {
                let a = self.ctor_args(&c, &["amplitude"])?;
                let amplitude = num(self, a[0], Dim::NONE, "amplitude", 1.0, false)?;
                Ok(NeuronType::Relu { amplitude })
            }
        }
    }

    /// A distribution of scalars with unit `dim`, or `n` given values, or one value.
    pub fn dist(&mut self, e: &'a Expr, scope: &ScopeRef<'a>, dim: Dim, what: &str, n: usize) -> R<Dist> {
        let v = self.eval(e, scope)?;
        match &v {
            Value::Num(..) => Ok(Dist::Constant { value: self.as_quantity(&v, dim, what, e.span)? }),
            Value::List(_) => Ok(Dist::Values { values: self.as_quantities(&v, Some(n), dim, what, e.span)? }),
            _ => {
                let c = self.ctor_of(&v, &["uniform", "gaussian", "choice"], what, e.span)?;
                match c.name {
                    "uniform" => {
                        let a = self.ctor_args(&c, &["low", "high"])?;
                        let lo = self.require_arg(&c, a[0], "low")?;
                        let hi = self.require_arg(&c, a[1], "high")?;
                        let low = self.eval_quantity(lo, scope, dim, what)?;
                        let high = self.eval_quantity(hi, scope, dim, what)?;
                        if low > high {
                            return self.fail(
                                Diagnostic::error("E0404", format!("`uniform` needs low ≤ high, found {low} > {high}"))
                                    .at(c.span, "empty range"),
                            );
                        }
                        Ok(Dist::Uniform { low, high })
                    }
                    "gaussian" => {
                        let a = self.ctor_args(&c, &["mean", "std"])?;
                        let m = self.require_arg(&c, a[0], "mean")?;
                        let s = self.require_arg(&c, a[1], "std")?;
                        let mean = self.eval_quantity(m, scope, dim, what)?;
                        let std = self.eval_positive(s, scope, dim, "std", true)?;
                        Ok(Dist::Gaussian { mean, std })
                    }
                    _ => {
                        let a = self.ctor_args(&c, &["options"])?;
                        let o = self.require_arg(&c, a[0], "options")?;
                        let ov = self.eval(o, scope)?;
                        let options = self.as_quantities(&ov, None, dim, what, o.span)?;
                        if options.is_empty() {
                            return self.fail(
                                Diagnostic::error("E0404", "`choice` needs at least one option").at(o.span, "empty"),
                            );
                        }
                        Ok(Dist::Choice { options })
                    }
                }
            }
        }
    }
}
