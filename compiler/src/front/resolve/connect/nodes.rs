//! Nodes: a function of time and input, a filter chain, or a passthrough, each lowered
//! to one scalar expression per output.

use super::super::props::PropReader;
use super::super::scope::ScopeRef;
use super::super::value::{FnVal, Value};
use super::super::{Resolver, MAX_DIMS, R};
use crate::diag::Diagnostic;
use crate::front::syntax::ast::{self, Expr};
use crate::ir::{self, Filter, Function, NodeKind, ScalarExpr};
use crate::source::Span;
use crate::units::Dim;
use std::rc::Rc;

impl<'a> Resolver<'a> {
    pub(super) fn node(&mut self, id: ir::NodeId, props: Option<&'a ast::Props>, scope: &ScopeRef<'a>) -> R<()> {
        let span = self.model.nodes[id].span;
        let mut p = PropReader::new(self, props, "node");
        let size_in = match p.expr("size_in") {
            Some(e) => self.eval_count(e, scope, "size_in", 0, MAX_DIMS)?,
            None => 0,
        };
        let function = p.expr("function");
        let filter = p.expr("filter");
        let rate = p.expr("rate");
        p.finish(self, &["size_in", "function", "filter", "rate"]);
        if let (Some(r), None) = (rate, filter) {
            return self.fail(
                Diagnostic::error("E0502", "`rate` is the sample rate of a filter chain")
                    .at(r.span, "this node has no `filter`"),
            );
        }
        let (kind, size_out) = match (function, filter) {
            (Some(f), None) => {
                let v = self.eval(f, scope)?;
                let func = self.lower_node_fn(v, size_in, f.span)?;
                let n = func.size_out();
                (NodeKind::Function { function: func }, n)
            }
            (None, Some(e)) => {
                if size_in == 0 {
                    return self.fail(
                        Diagnostic::error("E0502", "a filter node needs `size_in`")
                            .at(e.span, "how many channels?")
                            .help("e.g. `size_in = 8`"),
                    );
                }
                let stride = match rate {
                    Some(r) => self.filter_stride(r, scope)?,
                    None => 1,
                };
                let chain = self.filters(e, scope, stride)?;
                (NodeKind::Filters { chain, stride }, size_in)
            }
            (Some(f), Some(_)) => {
                return self.fail(
                    Diagnostic::error("E0502", "a node has either `function` or `filter`").at(f.span, "both given"),
                )
            }
            (None, None) if size_in > 0 => (NodeKind::Passthrough, size_in),
            (None, None) => {
                return self.fail(
                    Diagnostic::error("E0502", "a node needs `function`, `filter` or `size_in`")
                        .at(span, "does nothing")
                        .help("e.g. `node cue { function = t => if t < 10 ms then 1 else 0 }`"),
                )
            }
        };
        let node = &mut self.model.nodes[id];
        node.size_in = size_in;
        node.size_out = size_out;
        node.kind = kind;
        Ok(())
    }

    /// Steps per sample of a filter node sampling at `rate`: a whole number, so that a
    /// 200 Hz recording is filtered at 200 Hz in a 1 ms model (every 5th step).
    fn filter_stride(&mut self, r: &'a Expr, scope: &ScopeRef<'a>) -> R<usize> {
        let rate = self.eval_positive(r, scope, Dim::FREQ, "rate", false)?;
        let steps = 1.0 / (rate * self.model.dt);
        let whole = steps.round();
        if whole < 1.0 || (steps - whole).abs() > 1e-6 * whole || whole > 1e6 {
            let step_rate = 1.0 / self.model.dt;
            return self.fail(
                Diagnostic::error("E0404", format!("a filter node's `rate` must divide the model's {step_rate} Hz"))
                    .at(r.span, format!("= {rate} Hz: one sample every {steps:.3} steps"))
                    .help("the node takes one sample every whole number of steps (200 Hz at dt = 1 ms: every 5)"),
            );
        }
        Ok(whole as usize)
    }

    fn filters(&mut self, e: &'a Expr, scope: &ScopeRef<'a>, stride: usize) -> R<Vec<Filter>> {
        let v = self.eval(e, scope)?;
        let items: Vec<Value<'a>> = match &v {
            Value::List(l) => l.iter().cloned().collect(),
            _ => vec![v.clone()],
        };
        let mut out = Vec::new();
        for item in items {
            let c = self.ctor_of(
                &item,
                &["notch", "highpass", "lowpass", "rms", "moving_average", "integrate"],
                "filter",
                e.span,
            )?;
            let scope = c.scope.clone();
            let f = match c.name {
                "notch" => {
                    let a = self.ctor_args(&c, &["freq", "q"])?;
                    let fr = self.require_arg(&c, a[0], "freq")?;
                    let freq = self.eval_positive(fr, &scope, Dim::FREQ, "freq", false)?;
                    let q = match a[1] {
                        Some(q) => self.eval_positive(q, &scope, Dim::NONE, "q", false)?,
                        None => 30.0,
                    };
                    Filter::Notch { freq, q }
                }
                "highpass" | "lowpass" => {
                    let a = self.ctor_args(&c, &["cutoff", "order"])?;
                    let fc = self.require_arg(&c, a[0], "cutoff")?;
                    let cutoff = self.eval_positive(fc, &scope, Dim::FREQ, "cutoff", false)?;
                    let order = match a[1] {
                        Some(o) => self.eval_count(o, &scope, "order", 1, 8)?,
                        None => 2,
                    };
                    if c.name == "highpass" {
                        Filter::Highpass { cutoff, order }
                    } else {
                        Filter::Lowpass { cutoff, order }
                    }
                }
                "rms" | "moving_average" => {
                    let a = self.ctor_args(&c, &["window"])?;
                    let w = self.require_arg(&c, a[0], "window")?;
                    let window = self.eval_positive(w, &scope, Dim::TIME, "window", false)?;
                    if c.name == "rms" {
                        Filter::Rms { window }
                    } else {
                        Filter::MovingAverage { window }
                    }
                }
                _ => {
                    self.ctor_args(&c, &[])?;
                    Filter::Integrate
                }
            };
            // A cut-off at or above Nyquist cannot be realised at this sample rate.
            let nyquist = 0.5 / (self.model.dt * stride as f64);
            if let Filter::Notch { freq: f, .. }
            | Filter::Highpass { cutoff: f, .. }
            | Filter::Lowpass { cutoff: f, .. } = f
            {
                if f >= nyquist {
                    return self.fail(
                        Diagnostic::error(
                            "E0404",
                            format!("filter frequency {f} Hz is at or above the Nyquist frequency {nyquist} Hz"),
                        )
                        .at(c.span, "cannot be realised at this sample rate"),
                    );
                }
            }
            out.push(f);
        }
        Ok(out)
    }

    /// Lower a node's function: `t => …`, `x => …` (when it has inputs), `(t, x) => …`,
    /// a `fn` name, or a constant.
    fn lower_node_fn(&mut self, f: Value<'a>, size_in: usize, span: Span) -> R<Function> {
        let t = Value::Sym(Rc::new(ScalarExpr::Time), Dim::TIME);
        let x = input_symbol(size_in);
        let out = match &f {
            Value::Fn(FnVal::Lambda { params, .. }) | Value::Fn(FnVal::User { params, .. }) => {
                let args = match (params.len(), size_in) {
                    (0, _) => vec![],
                    (1, 0) => vec![(t, span)],
                    (1, _) => vec![(x, span)],
                    (2, _) => vec![(t, span), (x, span)],
                    (n, _) => {
                        return self.fail(
                            Diagnostic::error(
                                "E0408",
                                format!("a node function takes `t`, `x` or `(t, x)`, not {n} parameters"),
                            )
                            .at(span, "here"),
                        )
                    }
                };
                self.apply(f.clone(), args, span, span)?
            }
            Value::Fn(_) => self.apply(f.clone(), vec![(if size_in == 0 { t } else { x }, span)], span, span)?,
            other => other.clone(),
        };
        // `x => …` in a node without `size_in` reads time: say so when that gives a time.
        let time_param = match &f {
            Value::Fn(FnVal::Lambda { params, .. }) | Value::Fn(FnVal::User { params, .. })
                if params.len() == 1 && size_in == 0 && params[0].name != "t" =>
            {
                Some(params[0].name.clone())
            }
            _ => None,
        };
        let items: Vec<Value<'a>> = match &out {
            Value::List(l) => l.iter().cloned().collect(),
            other => vec![other.clone()],
        };
        let gives_time = items.iter().any(|v| matches!(v, Value::Sym(_, d) | Value::Num(_, d) if *d != Dim::NONE));
        if let (Some(p), true) = (time_param, gives_time) {
            return self.fail(
                Diagnostic::error(
                    "E0401",
                    format!("this node has no `size_in`, so `{p} => …` is a function of time and gives a time"),
                )
                .at(span, format!("`{p}` is the time t here"))
                .help("for a function of the node's input, give its size (`size_in = 1`); for one of time, write `t => …` and divide by a unit (`t / 1 s`)"),
            );
        }
        let outputs = self.outputs(&out, span)?;
        Ok(Function { size_in, outputs })
    }

    /// A lowered value as one plain scalar expression per output component.
    pub(super) fn outputs(&mut self, v: &Value<'a>, span: Span) -> R<Vec<ScalarExpr>> {
        let items: Vec<Value<'a>> = match v {
            Value::List(l) => l.iter().cloned().collect(),
            other => vec![other.clone()],
        };
        if items.is_empty() {
            return self.fail(
                Diagnostic::error("E0402", "a function must produce at least one value").at(span, "empty vector"),
            );
        }
        let mut out = Vec::with_capacity(items.len());
        for i in &items {
            if let Value::List(_) = i {
                return self.fail(
                    Diagnostic::error("E0402", "a function must produce a vector of numbers, not a matrix")
                        .at(span, "nested vector"),
                );
            }
            let (e, d) = self.scalar(i, span)?;
            if d != Dim::NONE {
                return self.fail(
                    Diagnostic::error(
                        "E0401",
                        format!("values sent through the network are plain numbers; this function gives {}", d.name()),
                    )
                    .at(span, "has a unit")
                    .help("divide by the unit, e.g. `t / 1 s`"),
                );
            }
            out.push(e);
        }
        self.check_function_size(&out, span)?;
        Ok(out)
    }
}

/// The input vector of a function of size `n`, as symbols (a scalar when `n == 1`).
pub(super) fn input_symbol<'a>(n: usize) -> Value<'a> {
    let s = |i: usize| Value::Sym(Rc::new(ScalarExpr::Input { index: i }), Dim::NONE);
    if n == 1 {
        s(0)
    } else {
        Value::List(Rc::new((0..n).map(s).collect()))
    }
}
