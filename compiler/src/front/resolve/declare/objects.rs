//! The objects declarations create: the model header, datasets, parameters, ensembles,
//! populations, and the inputs and outputs of the model or of a template.

use super::super::props::PropReader;
use super::super::scope::{Binding, Entity, ScopeRef};
use super::super::value::{Ctor, Value};
use super::super::{Resolver, R};
use super::super::{MAX_DIMS, MAX_NEURONS};
use super::Place;
use crate::diag::Diagnostic;
use crate::front::syntax::ast::{self, Item, ItemKind};
use crate::front::tables::{TKind, TVal};
use crate::ir::{self, Dist, Ensemble, Node, NodeKind, Param, Points, Population, SubnetId};
use crate::source::Span;
use crate::units::Dim;
use std::collections::HashMap;
use std::rc::Rc;

impl<'a> Resolver<'a> {
    pub(super) fn model_header(
        &mut self,
        item: &'a Item,
        props: Option<&'a ast::Props>,
        scope: &ScopeRef<'a>,
    ) -> R<()> {
        let ItemKind::Model { name, .. } = &item.kind else { unreachable!() };
        if let Some(prev) = self.header {
            return self.fail(
                Diagnostic::error("E0302", "the model header is given twice")
                    .at(name.span, "again here")
                    .also(prev, "first here"),
            );
        }
        self.header = Some(name.span);
        self.model.name = name.name.clone();
        let mut p = PropReader::new(self, props, "model");
        if let Some(e) = p.expr("dt") {
            let dt = self.eval_positive(e, scope, Dim::TIME, "dt", false)?;
            if !(1e-6..=1.0).contains(&dt) {
                return self.fail(
                    Diagnostic::error("E0404", "`dt` must be between 1 us and 1 s").at(e.span, format!("= {dt} s")),
                );
            }
            self.model.dt = dt;
        }
        if let Some(e) = p.expr("seed") {
            self.model.seed = self.eval_count(e, scope, "seed", 0, u32::MAX as usize)? as u64;
        }
        p.finish(self, &["dt", "seed"]);
        Ok(())
    }

    pub(super) fn dataset(
        &mut self,
        name: &'a ast::Ident,
        path: &'a ast::StrLit,
        props: Option<&'a ast::Props>,
        scope: &ScopeRef<'a>,
    ) -> R<()> {
        let dir = self.sources.get(path.span.file).path.parent().map(|p| p.to_path_buf()).unwrap_or_default();
        let (full, columns) = match self.prog.datasets.get(&(path.span.file, path.span.start)) {
            Some(h) => (h.path.clone(), h.columns.clone()),
            None => (dir.join(&path.value), Vec::new()),
        };
        let mut p = PropReader::new(self, props, "dataset");
        let rate = match p.expr("rate") {
            Some(e) => Some(self.eval_positive(e, scope, Dim::FREQ, "rate", false)?),
            None => None,
        };
        p.finish(self, &["rate"]);
        let index = self.model.datasets.len();
        self.model.datasets.push(ir::Dataset { name: name.name.clone(), path: full, rate, columns, span: name.span });
        if let Some(prev) = scope.span_of(&name.name) {
            return self.fail(
                Diagnostic::error("E0302", format!("`{}` is defined twice", name.name))
                    .at(name.span, "again here")
                    .also(prev, "first here"),
            );
        }
        scope.vars.borrow_mut().insert(name.name.clone(), Rc::new(Binding::Value(Value::Dataset(index), name.span)));
        Ok(())
    }

    pub(super) fn param(
        &mut self,
        name: &'a ast::Name,
        value: &'a ast::Expr,
        props: Option<&'a ast::Props>,
        scope: &ScopeRef<'a>,
        ns: SubnetId,
    ) -> R<()> {
        let (base, keys, path) = self.decl_name(name, scope, ns)?;
        let v = self.eval(value, scope)?;
        let (default, unit) = match v {
            Value::Num(x, d) => (x, d),
            Value::Param(id, x) => (x, Dim(self.model.params[id].unit)),
            other => return self.type_error("a number", &other, value.span),
        };
        let mut p = PropReader::new(self, props, "parameter");
        let mut bound = |r: &mut Self, k: &str| -> R<Option<f64>> {
            match p.expr(k) {
                Some(e) => {
                    let v = r.eval(e, scope)?;
                    r.as_quantity(&v, unit, k, e.span).map(Some)
                }
                None => Ok(None),
            }
        };
        let min = bound(self, "min")?;
        let max = bound(self, "max")?;
        p.finish(self, &["min", "max"]);
        if min.is_some_and(|m| default < m) || max.is_some_and(|m| default > m) {
            return self.fail(
                Diagnostic::error("E0404", format!("default {default} of `{path}` is outside its range"))
                    .at(value.span, "out of range"),
            );
        }
        let id = self.model.params.push(Param { path, default, unit: unit.0, min, max, span: name.span });
        self.register(ns, &base, keys, Entity::Param(id), name.span)
    }
    pub(super) fn ensemble(
        &mut self,
        name: &'a ast::Name,
        props: Option<&'a ast::Props>,
        scope: &ScopeRef<'a>,
        ns: SubnetId,
    ) -> R<()> {
        let (base, keys, path) = self.decl_name(name, scope, ns)?;
        self.count_object(name.span)?;
        let mut p = PropReader::new(self, props, "ensemble");
        let n = match p.expr("neurons") {
            Some(e) => self.eval_count(e, scope, "neurons", 1, MAX_NEURONS)?,
            None => {
                return self.fail(
                    Diagnostic::error("E0502", format!("ensemble `{path}` needs `neurons`"))
                        .at(name.span, "no neuron count")
                        .help("e.g. `ensemble a { neurons = 100 }`"),
                )
            }
        };
        self.count_neurons(n, name.span)?;
        let dims = match p.expr("dims") {
            Some(e) => self.eval_count(e, scope, "dims", 1, MAX_DIMS)?,
            None => 1,
        };
        let radius = match p.expr("radius") {
            Some(e) => self.eval_positive(e, scope, Dim::NONE, "radius", false)?,
            None => 1.0,
        };
        let neuron = self.neuron_prop(&mut p, scope)?;
        let max_rates = match p.expr("max_rates") {
            Some(e) => self.dist(e, scope, Dim::FREQ, "max_rates", n)?,
            None => Dist::Uniform { low: 200.0, high: 400.0 },
        };
        let intercepts = match p.expr("intercepts") {
            Some(e) => self.dist(e, scope, Dim::NONE, "intercepts", n)?,
            None => Dist::Uniform { low: -1.0, high: 0.9 },
        };
        let gain_bias = match (p.expr("gain"), p.expr("bias")) {
            (None, None) => None,
            (Some(g), Some(b)) => {
                let gv = self.eval(g, scope)?;
                let gain = self.as_numbers(&gv, Some(n), "gain", g.span)?;
                let bv = self.eval(b, scope)?;
                let bias = self.as_numbers(&bv, Some(n), "bias", b.span)?;
                Some((gain, bias))
            }
            (Some(e), None) | (None, Some(e)) => {
                return self.fail(
                    Diagnostic::error("E0502", "`gain` and `bias` go together").at(e.span, "the other one is missing"),
                )
            }
        };
        let encoders = match p.expr("encoders") {
            Some(e) => self.points(e, scope, n, dims, "encoders")?,
            None => Points::Sphere,
        };
        let eval_points = match p.expr("eval_points") {
            Some(e) => self.points(e, scope, 0, dims, "eval_points")?,
            None => Points::Ball,
        };
        let eval_count = match p.expr("eval_count") {
            Some(e) => Some(self.eval_count(e, scope, "eval_count", 1, 1_000_000)?),
            None => None,
        };
        let normalize_encoders = match p.expr("normalize_encoders") {
            Some(e) => self.eval_bool(e, scope)?,
            None => true,
        };
        let seed = self.seed_prop(&mut p, scope)?;
        p.finish(
            self,
            &[
                "neurons",
                "dims",
                "radius",
                "neuron",
                "max_rates",
                "intercepts",
                "gain",
                "bias",
                "encoders",
                "eval_points",
                "eval_count",
                "normalize_encoders",
                "seed",
            ],
        );
        let id = self.model.ensembles.push(Ensemble {
            path,
            subnet: ns,
            n_neurons: n,
            dims,
            radius,
            neuron,
            max_rates,
            intercepts,
            gain_bias,
            encoders,
            normalize_encoders,
            eval_points,
            eval_count,
            seed,
            span: name.span,
        });
        self.register(ns, &base, keys, Entity::Ensemble(id), name.span)
    }

    /// `sphere`, `ball`, a distribution per component, or an explicit matrix with `rows`
    /// rows (any number if 0) of `dims` columns.
    pub(in crate::front::resolve) fn points(
        &mut self,
        e: &'a ast::Expr,
        scope: &ScopeRef<'a>,
        rows: usize,
        dims: usize,
        what: &str,
    ) -> R<Points> {
        let v = self.eval(e, scope)?;
        match &v {
            Value::Symbol(s) if &**s == "sphere" => Ok(Points::Sphere),
            Value::Symbol(s) if &**s == "ball" => Ok(Points::Ball),
            Value::Ctor(c) if c.name == "shell" && what == "eval_points" => self.shell(c, scope),
            Value::Ctor(_) => Ok(Points::Each { dist: self.dist(e, scope, Dim::NONE, what, dims)? }),
            Value::List(items) => {
                // A vector is a one-column matrix when dims = 1.
                let m = if dims == 1 && items.iter().all(|i| matches!(i, Value::Num(..))) {
                    let vals = self.as_numbers(&v, None, what, e.span)?;
                    (vals.len(), 1, vals)
                } else {
                    self.as_matrix(&v, Some(dims), what, e.span)?
                };
                if rows != 0 && m.0 != rows {
                    return self.fail(
                        Diagnostic::error("E0402", format!("`{what}` needs {rows} rows, found {}", m.0))
                            .at(e.span, "one row per neuron"),
                    );
                }
                if m.0 == 0 {
                    return self.fail(Diagnostic::error("E0402", format!("`{what}` is empty")).at(e.span, "no points"));
                }
                Ok(Points::Given { rows: m.0, values: m.2 })
            }
            other => self.type_error("`sphere`, `ball`, a distribution or a matrix", other, e.span),
        }
    }

    /// `shell(inner, outer, share = 1)`: radii as fractions of the ensemble's radius, 0 ≤
    /// inner < outer ≤ 1; `share` of the points in the shell (0 < share ≤ 1), the rest in
    /// the ball.
    fn shell(&mut self, c: &Rc<Ctor<'a>>, scope: &ScopeRef<'a>) -> R<Points> {
        let a = self.ctor_args(c, &["inner", "outer", "share"])?;
        let i = self.require_arg(c, a[0], "inner")?;
        let o = self.require_arg(c, a[1], "outer")?;
        let inner = self.eval_quantity(i, scope, Dim::NONE, "inner")?;
        let outer = self.eval_quantity(o, scope, Dim::NONE, "outer")?;
        let share = match a[2] {
            Some(s) => self.eval_quantity(s, scope, Dim::NONE, "share")?,
            None => 1.0,
        };
        if !(0.0 <= inner && inner < outer && outer <= 1.0) {
            return self.fail(
                Diagnostic::error("E0404", format!("`shell` needs 0 ≤ inner < outer ≤ 1, found {inner} and {outer}"))
                    .at(c.span, "radii are fractions of the ensemble's radius"),
            );
        }
        if !(share > 0.0 && share <= 1.0) {
            return self.fail(
                Diagnostic::error("E0404", format!("`shell` needs 0 < share ≤ 1, found {share}"))
                    .at(c.span, "the share of the points in the shell"),
            );
        }
        Ok(Points::Shell { inner, outer, share })
    }

    pub(super) fn population(
        &mut self,
        name: &'a ast::Name,
        props: Option<&'a ast::Props>,
        scope: &ScopeRef<'a>,
        ns: SubnetId,
    ) -> R<()> {
        let (base, keys, path) = self.decl_name(name, scope, ns)?;
        self.count_object(name.span)?;
        let mut p = PropReader::new(self, props, "population");
        let shape = match (p.expr("size"), p.expr("shape")) {
            (Some(e), None) => vec![self.eval_count(e, scope, "size", 1, MAX_NEURONS)?],
            (None, Some(e)) => {
                let v = self.eval(e, scope)?;
                let dims = self.as_numbers(&v, None, "shape", e.span)?;
                if dims.is_empty() || dims.len() > 3 {
                    return self.fail(
                        Diagnostic::error("E0402", "`shape` has one to three dimensions").at(e.span, "wrong length"),
                    );
                }
                let mut shape = Vec::new();
                for d in dims {
                    shape.push(self.as_count(&Value::Num(d, Dim::NONE), "shape", 1, MAX_NEURONS, e.span)?);
                }
                shape
            }
            (Some(a), Some(_)) => {
                return self.fail(Diagnostic::error("E0502", "give either `size` or `shape`").at(a.span, "both given"));
            }
            (None, None) => {
                return self.fail(
                    Diagnostic::error("E0502", format!("population `{path}` needs `size` or `shape`"))
                        .at(name.span, "no size"),
                );
            }
        };
        let size = shape.iter().try_fold(1usize, |acc, &d| acc.checked_mul(d)).filter(|&s| s <= MAX_NEURONS);
        let Some(size) = size else {
            return self.fail(
                Diagnostic::error("E0404", format!("population `{path}` has more than {MAX_NEURONS} neurons"))
                    .at(name.span, "too large"),
            );
        };
        self.count_neurons(size, name.span)?;
        let neuron = self.neuron_prop(&mut p, scope)?;
        let bias = match p.expr("bias") {
            Some(e) => match self.eval(e, scope)? {
                Value::Num(b, Dim::NONE) => vec![b; size],
                v => self.as_numbers(&v, Some(size), "bias", e.span)?,
            },
            None => vec![0.0; size],
        };
        let seed = self.seed_prop(&mut p, scope)?;
        p.finish(self, &["size", "shape", "neuron", "bias", "seed"]);
        let id = self.model.populations.push(Population {
            path,
            subnet: ns,
            size,
            shape,
            neuron,
            bias,
            seed,
            span: name.span,
        });
        self.register(ns, &base, keys, Entity::Population(id), name.span)
    }

    #[allow(clippy::too_many_arguments)]
    pub(super) fn port(
        &mut self,
        is_input: bool,
        name: &'a ast::Ident,
        size: Option<&'a ast::Expr>,
        props: Option<&'a ast::Props>,
        scope: &ScopeRef<'a>,
        ns: SubnetId,
        place: Place,
    ) -> R<()> {
        let kind_word = if is_input { "input" } else { "output" };
        let in_template = place.in_template();
        if !in_template && place != Place::Root {
            return self.fail(
                Diagnostic::error(
                    "E0602",
                    format!("model {kind_word}s are declared at the top level of the model file"),
                )
                .at(name.span, "not allowed here"),
            );
        }
        let (n, labels, key) = match size {
            None => (1, None, None),
            Some(e) => {
                let v = self.eval(e, scope)?;
                match &v {
                    Value::Toml(t) => match &t.kind {
                        TKind::Array(rows) => {
                            let labels: Vec<String> = rows
                                .iter()
                                .enumerate()
                                .map(|(i, r)| r.row_name().map(str::to_string).unwrap_or_else(|| i.to_string()))
                                .collect();
                            if rows.is_empty() {
                                return self.fail(
                                    Diagnostic::error(
                                        "E0404",
                                        format!("the table array is empty: `{}` would have no channels", name.name),
                                    )
                                    .at(e.span, "size 0"),
                                );
                            }
                            if !in_template {
                                self.row_constants(&name.name, rows, &labels, e.span)?;
                            }
                            (rows.len(), Some(labels), Some((t.span.file, t.span.start)))
                        }
                        _ => return self.type_error("a size or a table array", &v, e.span),
                    },
                    // `joints = []` reads as an empty list (TOML cannot tell its kind).
                    Value::List(l) if l.is_empty() => {
                        return self.fail(
                            Diagnostic::error(
                                "E0404",
                                format!("the table array is empty: `{}` would have no channels", name.name),
                            )
                            .at(e.span, "size 0"),
                        )
                    }
                    _ => (self.as_count(&v, "size", 1, MAX_DIMS, e.span)?, None, None),
                }
            }
        };
        let path = format!("{}{}", self.ns[ns.index()].prefix, name.name);
        let mut p = PropReader::new(self, props, kind_word);
        let mut meta = Vec::new();
        for key in ["ros_topic", "ros_field", "ros_type", "description"] {
            if let Some(e) = p.expr(key) {
                match self.eval(e, scope)? {
                    Value::Str(s) => meta.push((key.to_string(), s.to_string())),
                    other => return self.type_error("a string", &other, e.span),
                }
            }
        }
        p.finish(self, &["ros_topic", "ros_field", "ros_type", "description"]);
        if in_template && !meta.is_empty() {
            return self.fail(
                Diagnostic::error("E0602", "ROS bindings belong on the model's own inputs and outputs")
                    .at(name.span, "a template port")
                    .help("bind the model input that feeds this port instead"),
            );
        }
        let kind = match (in_template, is_input) {
            (true, _) => NodeKind::Passthrough,
            (false, true) => NodeKind::Input { labels, meta },
            (false, false) => NodeKind::Output { labels, meta },
        };
        self.count_object(name.span)?;
        let (size_in, size_out) = match kind {
            NodeKind::Input { .. } => (0, n),
            _ => (n, n),
        };
        let id = self.model.nodes.push(Node { path, subnet: ns, size_in, size_out, kind, span: name.span });
        if let Some(k) = key {
            self.sized_by.insert(id, k);
        }
        self.register(ns, &name.name, Vec::new(), Entity::Node(id), name.span)
    }

    /// The generated crate names each channel row of a model input or output as a
    /// constant `<FIELD>_<ROW>` beside the list `<FIELD>_ROWS`: rows whose names give one
    /// identifier (`a-b` and `a_b`), or the identifier `rows`, would make a crate rustc
    /// rejects, so they are errors here, at the row.
    fn row_constants(&mut self, io: &str, rows: &[Rc<TVal>], labels: &[String], size: Span) -> R<()> {
        let field = crate::ir::names::rust_ident(io).to_uppercase();
        let mut seen: HashMap<String, usize> = HashMap::new();
        for (i, (row, label)) in rows.iter().zip(labels).enumerate() {
            let at = row.get("name").map_or(row.span, |n| n.span);
            let id = crate::ir::names::rust_ident(label).to_uppercase();
            let clash = if id == "ROWS" {
                Some(format!("row `{label}` would become `{field}_ROWS`, the name of the list of rows"))
            } else {
                seen.insert(id.clone(), i).map(|first| {
                    format!(
                        "rows `{}` and `{label}` both become the constant `{field}_{id}` of the generated crate",
                        labels[first]
                    )
                })
            };
            if let Some(message) = clash {
                return self.fail(
                    Diagnostic::error("E0302", message)
                        .at(at, "this row")
                        .also(size, format!("the rows name the channels of `{io}`"))
                        .help("give the rows names that differ in more than case and punctuation"),
                );
            }
        }
        Ok(())
    }
}
