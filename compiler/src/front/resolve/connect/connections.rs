//! Connections (`a -> b : f { … }`): the decoded function, transform, synapse, delay,
//! solver and PES learning, with the sizes on both sides checked.

use super::super::props::PropReader;
use super::super::scope::{Entity, ScopeRef};
use super::super::value::{FnVal, Value};
use super::super::{Resolver, MAX_DELAY_STEPS, R};
use super::endpoints::Role;
use super::nodes::input_symbol;
use crate::diag::Diagnostic;
use crate::front::syntax::ast::{Expr, Item, ItemKind};
use crate::ir::{self, Connection, Endpoint, Function, ObjRef, Pes, Port, Solver, Synapse, Target, Transform};
use crate::source::Span;
use crate::units::Dim;

const CONN_PROPS: &[&str] = &["function", "transform", "synapse", "delay", "solver", "eval_points", "learn"];

impl<'a> Resolver<'a> {
    pub(super) fn connection(&mut self, item: &'a Item, scope: &ScopeRef<'a>) -> R<()> {
        let ItemKind::Conn { name, pre, post, function, props } = &item.kind else { unreachable!() };
        let ns = scope.ns;
        let label = match name {
            Some(n) => Some(self.decl_name(n, scope, ns)?),
            None => None,
        };
        let pre_r = self.resolve_endpoint(pre, scope)?;
        let post_r = self.resolve_endpoint(post, scope)?;
        let (pre_ep, _) = self.ir_endpoint(&pre_r, Role::Pre)?;
        let (post_ep, _) = self.ir_endpoint(&post_r, Role::Post)?;
        let path = match &label {
            Some((_, _, path)) => path.clone(),
            None => self.unique_conn_path(format!("{} -> {}", self.ep_label(&pre_ep), self.ep_label(&post_ep))),
        };
        let mut p = PropReader::new(self, props.as_ref(), "connection");
        let fn_expr = match (function, p.expr("function")) {
            (Some(f), None) | (None, Some(f)) => Some(f),
            (Some(_), Some(f)) => {
                return self
                    .fail(Diagnostic::error("E0502", "the function is given twice").at(f.span, "also after `:`"));
            }
            (None, None) => None,
        };
        let function = match fn_expr {
            Some(f) => {
                if pre_ep.port != Port::Value {
                    return self.fail(
                        Diagnostic::error("E0303", "functions are computed from a value, not from `.neurons`")
                            .at(f.span, "cannot decode a function here")
                            .help("connect from the ensemble itself, or use a `transform` on neuron activities"),
                    );
                }
                let v = self.eval(f, scope)?;
                Some(self.lower_conn_fn(v, pre_ep.size, f.span)?)
            }
            None => None,
        };
        let size_mid = function.as_ref().map_or(pre_ep.size, Function::size_out);
        let (mut transform, gain_param) = match p.expr("transform") {
            Some(e) => self.transform(e, scope, size_mid)?,
            None => (Transform::Scalar { value: 1.0 }, None),
        };
        // A scalar from one value onto many neurons: every neuron gets it (the usual way
        // to inhibit a whole ensemble: `c -> e.neurons { transform = -3 }`).
        if let Transform::Scalar { value } = transform {
            if size_mid == 1 && post_ep.size > 1 && post_ep.port == Port::Neurons {
                transform = Transform::Dense { rows: post_ep.size, cols: 1, values: vec![value; post_ep.size] };
            }
        }
        let rows = transform.rows(size_mid);
        if rows != post_ep.size {
            let post_path = self.model.obj_path(post_ep.obj).to_string();
            return self.fail(
                Diagnostic::error(
                    "E0402",
                    format!(
                        "size mismatch: the connection gives {rows} value(s), `{post_path}` takes {}",
                        post_ep.size
                    ),
                )
                .at(item.span.to(post.span), format!("{rows} → {}", post_ep.size))
                .help(match (&function, p.expr("transform").is_some()) {
                    (Some(_), _) => "make the function return as many values as the target has dimensions",
                    (None, false) => "select components (`a[0]`) or add a `transform` matrix",
                    (None, true) => "the transform needs one row per target dimension",
                }),
            );
        }
        let synapse = match p.expr("synapse") {
            Some(e) => self.synapse(e, scope)?,
            None => Synapse::Lowpass { tau: 0.005 },
        };
        let delay_steps = match p.expr("delay") {
            Some(e) => self.delay_steps(e, scope, post_ep.size)?,
            None => 0,
        };
        let solver = match p.expr("solver") {
            Some(e) => {
                let v = self.eval(e, scope)?;
                let c = self.ctor_of(&v, &["lstsq_l2"], "solver", e.span)?;
                let a = self.ctor_args(&c, &["reg"])?;
                let reg = match a[0] {
                    Some(r) => self.eval_positive(r, &c.scope.clone(), Dim::NONE, "reg", true)?,
                    None => 0.1,
                };
                Solver::LstsqL2 { reg }
            }
            None => Solver::LstsqL2 { reg: 0.1 },
        };
        let decoded = matches!(pre_ep.obj, ObjRef::Ensemble(_)) && pre_ep.port == Port::Value;
        let eval_points = match p.expr("eval_points") {
            // Like Nengo: points live in the pre ensemble's space; the selection applies after.
            Some(e) if decoded => Some(self.points(e, scope, 0, self.model.value_size(pre_ep.obj), "eval_points")?),
            Some(e) => {
                return self.fail(
                    Diagnostic::error("E0503", "`eval_points` only apply to connections from an ensemble")
                        .at(e.span, "not decoded"),
                );
            }
            None => None,
        };
        let learn = p.expr("learn");
        p.finish(self, CONN_PROPS);
        let mut pes_error = None;
        let learning = match learn {
            Some(e) => {
                if !decoded {
                    return self.fail(
                        Diagnostic::error(
                            "E0503",
                            "PES learns decoders, so the connection must start at an ensemble's value",
                        )
                        .at(e.span, "nothing to learn here"),
                    );
                }
                let (pes, err) = self.pes(e, scope)?;
                pes_error = Some(err);
                Some(pes)
            }
            None => None,
        };
        let post_size = post_ep.size;
        let id = self.model.connections.push(Connection {
            path: path.clone(),
            subnet: ns,
            pre: pre_ep,
            post: Target::Object(post_ep),
            function,
            size_mid,
            transform,
            gain_param,
            synapse,
            delay_steps,
            solver,
            eval_points,
            learning,
            span: item.span,
        });
        if let Some((err_ep, err_synapse, err_span)) = pes_error {
            if err_ep.size != post_size {
                return self.fail(
                    Diagnostic::error(
                        "E0402",
                        format!("the PES error has {} value(s); the learned connection gives {post_size}", err_ep.size),
                    )
                    .at(err_span, "error signal"),
                );
            }
            self.model.connections.push(Connection {
                path: format!("{path} (error)"),
                subnet: ns,
                size_mid: err_ep.size,
                pre: err_ep,
                post: Target::Learning { connection: id, size: post_size },
                function: None,
                transform: Transform::Scalar { value: 1.0 },
                gain_param: None,
                synapse: err_synapse,
                delay_steps: 0,
                solver: Solver::LstsqL2 { reg: 0.1 },
                eval_points: None,
                learning: None,
                span: err_span,
            });
        }
        if let Some((base, keys, _)) = label {
            self.register(ns, &base, keys, Entity::Conn(id), item.span)?;
        }
        Ok(())
    }

    /// `finger[thumb].neurons`, `position[2]`, `emg[0..4]`: an endpoint as users write it.
    fn ep_label(&self, ep: &Endpoint) -> String {
        let mut s = self.model.obj_path(ep.obj).to_string();
        if ep.port == Port::Neurons && !matches!(ep.obj, ObjRef::Population(_)) {
            s.push_str(".neurons");
        }
        if let Some(sel) = &ep.select {
            let contiguous = sel.windows(2).all(|w| w[1] == w[0] + 1);
            match sel.as_slice() {
                [one] => s.push_str(&format!("[{one}]")),
                [first, .., last] if contiguous => s.push_str(&format!("[{first}..{}]", last + 1)),
                _ => s.push_str(&format!("[{}]", sel.iter().map(usize::to_string).collect::<Vec<_>>().join(","))),
            }
        }
        s
    }

    /// Connections between the same endpoints get `#2`, `#3`, … so every path is unique
    /// (paths seed the connection's random streams).
    fn unique_conn_path(&mut self, base: String) -> String {
        let n = self.conn_paths.entry(base.clone()).or_insert(0);
        *n += 1;
        if *n == 1 {
            base
        } else {
            format!("{base} #{n}")
        }
    }

    fn lower_conn_fn(&mut self, f: Value<'a>, size_in: usize, span: Span) -> R<Function> {
        let x = input_symbol(size_in);
        let out = match &f {
            Value::Fn(FnVal::Lambda { params, .. }) | Value::Fn(FnVal::User { params, .. }) if params.len() != 1 => {
                return self.fail(
                    Diagnostic::error(
                        "E0408",
                        format!("a connection function takes one parameter (the value), not {}", params.len()),
                    )
                    .at(span, "here")
                    .help("write `x => …`; functions of time belong in nodes"),
                )
            }
            Value::Fn(_) => self.apply(f.clone(), vec![(x, span)], span, span)?,
            // A constant function: every eval point maps to the same value.
            other => other.clone(),
        };
        let outputs = self.outputs(&out, span)?;
        if outputs.iter().any(|o| o.uses().0) {
            return self.fail(
                Diagnostic::error("E0503", "a decoded function cannot depend on time")
                    .at(span, "uses `t`")
                    .help("compute time-dependent signals in a node"),
            );
        }
        Ok(Function { size_in, outputs })
    }

    fn transform(&mut self, e: &'a Expr, scope: &ScopeRef<'a>, cols: usize) -> R<(Transform, Option<ir::ParamId>)> {
        let v = self.eval(e, scope)?;
        match &v {
            // The parameter scales the connection at run time; the weights carry 1.
            Value::Param(id, _) => {
                if self.model.params[*id].unit != 0 {
                    return self.type_error("a plain number", &v, e.span);
                }
                Ok((Transform::Scalar { value: 1.0 }, Some(*id)))
            }
            Value::Sym(s, _) if !s.uses().0 && !s.uses().1 => self.fail(
                Diagnostic::error("E0503", "a transform may be a parameter, not an expression of one")
                    .at(e.span, "computed from a parameter")
                    .help("declare the product as its own `param`, e.g. `param k2 = 2 * k`"),
            ),
            Value::Num(x, Dim::NONE) => Ok((Transform::Scalar { value: *x }, None)),
            Value::List(items) if items.iter().all(|i| !matches!(i, Value::List(_))) => {
                let values = self.as_numbers(&v, Some(cols), "transform", e.span)?;
                Ok((Transform::Diagonal { values }, None))
            }
            Value::List(_) => {
                let (rows, c, values) = self.as_matrix(&v, None, "transform", e.span)?;
                if c != cols {
                    return self.fail(
                        Diagnostic::error(
                            "E0402",
                            format!("the transform has {c} column(s); the value it multiplies has {cols}"),
                        )
                        .at(e.span, format!("{rows}×{c} matrix")),
                    );
                }
                Ok((Transform::Dense { rows, cols, values }, None))
            }
            other => self.type_error("a number, a vector or a matrix", other, e.span),
        }
    }

    /// A delay in whole steps, of a signal `rows` wide (what its ring buffer holds).
    pub(super) fn delay_steps(&mut self, e: &'a Expr, scope: &ScopeRef<'a>, rows: usize) -> R<usize> {
        let d = self.eval_positive(e, scope, Dim::TIME, "delay", true)?;
        let steps = d / self.model.dt;
        let whole = steps.round();
        if whole > MAX_DELAY_STEPS as f64 {
            return self.fail(
                Diagnostic::error(
                    "E0404",
                    format!(
                        "delay {d} s is too large: at most {MAX_DELAY_STEPS} steps ({} s at dt = {} s)",
                        MAX_DELAY_STEPS as f64 * self.model.dt,
                        self.model.dt
                    ),
                )
                .at(e.span, format!("{steps:.3e} steps")),
            );
        }
        if (steps - whole).abs() > 1e-6 * whole.max(1.0) {
            return self.fail(
                Diagnostic::error(
                    "E0404",
                    format!("delay {d} s is not a whole number of steps (dt = {} s)", self.model.dt),
                )
                .at(e.span, format!("{steps} steps")),
            );
        }
        self.charge_delay(whole as usize, rows, e.span)?;
        Ok(whole as usize)
    }

    /// `pes(rate = …, error = endpoint, pre_synapse = …, error_synapse = …)`.
    fn pes(&mut self, e: &'a Expr, scope: &ScopeRef<'a>) -> R<(Pes, (Endpoint, Synapse, Span))> {
        let v = self.eval(e, scope)?;
        let c = self.ctor_of(&v, &["pes"], "learn", e.span)?;
        let s = c.scope.clone();
        let a = self.ctor_args(&c, &["rate", "error", "pre_synapse", "error_synapse"])?;
        let (rate, rate_param) = match a[0] {
            Some(r) => match self.eval(r, &s)? {
                Value::Param(id, x) if self.model.params[id].unit == 0 && x >= 0.0 => (x, Some(id)),
                Value::Num(x, Dim::NONE) if x >= 0.0 => (x, None),
                other => return self.type_error("a learning rate (a plain number ≥ 0)", &other, r.span),
            },
            None => (1e-4, None),
        };
        let err_expr = self.require_arg(&c, a[1], "error")?;
        let err_r = self.resolve_expr_object(err_expr, &s)?;
        let (err_ep, _) = self.ir_endpoint(&err_r, Role::Pre)?;
        let pre_synapse = match a[2] {
            Some(x) => self.synapse(x, &s)?,
            None => Synapse::Lowpass { tau: 0.005 },
        };
        let err_synapse = match a[3] {
            Some(x) => self.synapse(x, &s)?,
            None => Synapse::Lowpass { tau: 0.005 },
        };
        Ok((Pes { rate, rate_param, pre_synapse, online: true }, (err_ep, err_synapse, err_expr.span)))
    }
}
