//! Pass 1: expand the program and declare its objects.

use super::props::PropReader;
use super::scope::{Binding, ConstState, Entity, Entry, NsEntry, Scope, ScopeRef};
use super::value::{FnVal, Value};
use super::{member_path, Resolver, R};
use super::{MAX_DIMS, MAX_ITERATIONS, MAX_NEURONS, MAX_OBJECTS, MAX_TEMPLATE_DEPTH, MAX_TOTAL_NEURONS};
use crate::diag::{suggest, Diagnostic};
use crate::front::syntax::ast::{self, Item, ItemKind};
use crate::front::tables::TKind;
use crate::ir::{self, Dist, Ensemble, Node, NodeKind, Param, Points, Population, SubnetId};
use crate::source::Span;
use crate::units::Dim;
use std::cell::RefCell;
use std::rc::Rc;

/// Work for pass 2, with the scope it was declared in.
pub enum Pending<'a> {
    Node { id: ir::NodeId, props: Option<&'a ast::Props>, scope: ScopeRef<'a> },
    Conn { item: &'a Item, scope: ScopeRef<'a> },
    Synapses { item: &'a Item, scope: ScopeRef<'a> },
    Probe { item: &'a Item, scope: ScopeRef<'a> },
    Train { item: &'a Item, scope: ScopeRef<'a> },
}

/// Where a block of items stands, which decides what it may contain.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Place {
    /// Top level of the file given to snnc.
    Root,
    /// Top level of a file named by `use`.
    Library,
    /// Inside a group, loop, `if`, or at the top of the root inside those.
    Nested { in_template: bool },
    /// Top level of a template body.
    Template,
}

impl Place {
    fn top(self) -> bool {
        matches!(self, Place::Root | Place::Library)
    }
    fn in_template(self) -> bool {
        matches!(self, Place::Template | Place::Nested { in_template: true })
    }
    fn nested(self) -> Place {
        Place::Nested { in_template: self.in_template() }
    }
}

impl<'a> Resolver<'a> {
    pub(super) fn declare_program(&mut self, root: SubnetId) {
        // File scopes: each file sees its own top-level definitions and those of the files
        // it uses directly.
        for i in 0..self.prog.files.len() {
            self.file_scopes.push(self.record_scope(Scope::root(root, i)));
        }
        for i in 0..self.prog.files.len() {
            let scope = self.file_scopes[i].clone();
            let items = &self.prog.files[i].ast.items;
            self.hoist(items, &scope, if i == 0 { Place::Root } else { Place::Library });
        }
        for i in 0..self.prog.files.len() {
            let uses = self.prog.files[i].uses.clone();
            for u in uses {
                self.import(u, i);
            }
        }
        for i in 1..self.prog.files.len() {
            let scope = self.file_scopes[i].clone();
            self.check_library(&self.prog.files[i].ast.items, &scope);
        }
        let scope = self.file_scopes[0].clone();
        self.expand(&self.prog.files[0].ast.items, &scope, root, Place::Root);
        for i in 1..self.prog.files.len() {
            let scope = self.file_scopes[i].clone();
            self.force_consts(&scope);
        }
    }

    /// Evaluate the constants of a scope nobody has used yet, so that their errors are
    /// reported too (constants are otherwise computed on first use).
    fn force_consts(&mut self, scope: &ScopeRef<'a>) {
        let pending: Vec<(String, Span)> = scope
            .vars
            .borrow()
            .iter()
            .filter(|(_, b)| matches!(&***b, Binding::Const { state, .. } if matches!(*state.borrow(), ConstState::Pending)))
            .map(|(k, b)| (k.clone(), match &**b { Binding::Const { span, .. } | Binding::Value(_, span) => *span }))
            .collect();
        let mut pending = pending;
        pending.sort_by_key(|(_, s)| s.start);
        for (name, span) in pending {
            let _ = self.lookup_value(&name, span, scope);
        }
    }

    /// Make the definitions of file `from` visible in file `into` (unless shadowed there).
    fn import(&mut self, from: usize, into: usize) {
        let src = self.file_scopes[from].clone();
        let dst = self.file_scopes[into].clone();
        let defined: Vec<(String, Rc<Binding<'a>>)> =
            src.vars.borrow().iter().map(|(k, v)| (k.clone(), v.clone())).collect();
        let mut vars = dst.vars.borrow_mut();
        for (k, b) in defined {
            vars.entry(k).or_insert(b);
        }
    }

    /// Only definitions may stand in a library file.
    fn check_library(&mut self, items: &'a [Item], _scope: &ScopeRef<'a>) {
        for item in items {
            let ok = matches!(
                item.kind,
                ItemKind::Use { .. }
                    | ItemKind::Table { .. }
                    | ItemKind::Const { .. }
                    | ItemKind::Fn { .. }
                    | ItemKind::Template { .. }
            );
            if !ok {
                self.diags.push(
                    Diagnostic::error("E0602", format!("{} in a library file", describe(item)))
                        .at(head_span(item), "not allowed in a file named by `use`")
                        .help("a used file may only define `template`s, `fn`s, `const`s and `table`s"),
                );
            }
        }
    }

    /// Register the definitions of a block (constants, functions, templates, tables) before
    /// anything in it runs, so they may be used before the line that defines them.
    fn hoist(&mut self, items: &'a [Item], scope: &ScopeRef<'a>, place: Place) {
        for item in items {
            let (name, binding): (&ast::Ident, Binding<'a>) = match &item.kind {
                ItemKind::Const { name, value } => {
                    (name, Binding::Const { expr: value, state: RefCell::new(ConstState::Pending), span: name.span })
                }
                ItemKind::Fn { name, params, body } => {
                    let f = FnVal::User { params, body, scope: scope.clone(), name: &name.name };
                    (name, Binding::Value(Value::Fn(f), name.span))
                }
                ItemKind::Template { name, .. } if place.top() => {
                    (name, Binding::Value(Value::Template(item, scope.clone()), name.span))
                }
                ItemKind::Table { name, path } if place.top() => {
                    let Some(t) = self.prog.tables.get(&(path.span.file, path.span.start)) else { continue };
                    (name, Binding::Value(Value::Toml(t.clone()), name.span))
                }
                _ => continue,
            };
            if let Some(prev) = scope.span_of(&name.name) {
                self.diags.push(
                    Diagnostic::error("E0302", format!("`{}` is defined twice", name.name))
                        .at(name.span, "defined again here")
                        .also(prev, "first defined here"),
                );
                continue;
            }
            if matches!(name.name.as_str(), "pi" | "e") {
                self.diags.push(
                    Diagnostic::error("E0302", format!("`{}` is a built-in name", name.name))
                        .at(name.span, "cannot be redefined")
                        .help("choose another name"),
                );
                continue;
            }
            scope.vars.borrow_mut().insert(name.name.clone(), Rc::new(binding));
        }
    }

    /// Expand a block into objects in namespace `ns`.
    pub(super) fn expand(&mut self, items: &'a [Item], scope: &ScopeRef<'a>, ns: SubnetId, place: Place) {
        if !place.top() {
            self.hoist(items, scope, place);
        }
        for item in items {
            if self.diags.error_count() >= crate::diag::MAX_ERRORS {
                return;
            }
            let _ = self.expand_item(item, scope, ns, place);
        }
        self.force_consts(scope);
    }

    fn misplaced<T>(&mut self, item: &'a Item, why: &str) -> R<T> {
        self.fail(
            Diagnostic::error("E0602", format!("{} {why}", describe(item))).at(head_span(item), "not allowed here"),
        )
    }

    fn expand_item(&mut self, item: &'a Item, scope: &ScopeRef<'a>, ns: SubnetId, place: Place) -> R<()> {
        match &item.kind {
            ItemKind::Model { props, .. } => {
                if place != Place::Root {
                    return self.misplaced(item, "can only stand at the top of the model file");
                }
                self.model_header(item, props.as_ref(), scope)
            }
            ItemKind::Use { .. } | ItemKind::Table { .. } | ItemKind::Template { .. } if !place.top() => {
                self.misplaced(item, "must stand at the top level of a file")
            }
            ItemKind::Use { .. }
            | ItemKind::Table { .. }
            | ItemKind::Template { .. }
            | ItemKind::Const { .. }
            | ItemKind::Fn { .. } => Ok(()),
            ItemKind::Dataset { name, path, props } => {
                if place != Place::Root {
                    return self.misplaced(item, "must stand at the top level of the model file");
                }
                self.dataset(name, path, props.as_ref(), scope)
            }
            ItemKind::Param { name, value, props } => self.param(name, value, props.as_ref(), scope, ns),
            ItemKind::Group { name, body } => {
                let (base, keys, _) = self.decl_name(name, scope, ns)?;
                let local = member_path("", &base, &keys);
                let sub = self.new_subnet(ns, &local, None, true, name.span);
                self.register(ns, &base, keys, Entity::Subnet(sub), name.span)?;
                let inner = self.child_scope(scope, sub);
                self.expand(&body.items, &inner, sub, place.nested());
                Ok(())
            }
            ItemKind::Ensemble { name, props } => self.ensemble(name, props.as_ref(), scope, ns),
            ItemKind::Population { name, props } => self.population(name, props.as_ref(), scope, ns),
            ItemKind::Node { name, props } => {
                let (base, keys, path) = self.decl_name(name, scope, ns)?;
                self.count_object(name.span)?;
                let id = self.model.nodes.push(Node {
                    path,
                    subnet: ns,
                    size_in: 0,
                    size_out: 0,
                    kind: NodeKind::Passthrough,
                    span: name.span,
                });
                self.register(ns, &base, keys, Entity::Node(id), name.span)?;
                self.pending.push(Pending::Node { id, props: props.as_ref(), scope: scope.clone() });
                Ok(())
            }
            ItemKind::Input { name, size, props } | ItemKind::Output { name, size, props } => {
                let is_input = matches!(item.kind, ItemKind::Input { .. });
                self.port(is_input, name, size.as_ref(), props.as_ref(), scope, ns, place)
            }
            ItemKind::Net { name, template, args } => self.instantiate(name, template, args, scope, ns),
            ItemKind::Synapses { .. } => {
                self.pending.push(Pending::Synapses { item, scope: scope.clone() });
                Ok(())
            }
            ItemKind::Conn { .. } => {
                self.pending.push(Pending::Conn { item, scope: scope.clone() });
                Ok(())
            }
            ItemKind::Probe { .. } => {
                self.pending.push(Pending::Probe { item, scope: scope.clone() });
                Ok(())
            }
            ItemKind::Train { .. } => {
                if place != Place::Root {
                    return self.misplaced(item, "must stand at the top level of the model file");
                }
                self.pending.push(Pending::Train { item, scope: scope.clone() });
                Ok(())
            }
            ItemKind::For { var, iter, filter, body } => {
                self.for_loop(var, iter, filter.as_ref(), body, scope, ns, place)
            }
            ItemKind::If { cond, then, otherwise } => {
                let mut c = self.eval_bool(cond, scope)?;
                let mut then = then;
                let mut otherwise = otherwise;
                loop {
                    if c {
                        self.expand(&then.items, &self.child_scope(scope, ns), ns, place.nested());
                        return Ok(());
                    }
                    match otherwise {
                        None => return Ok(()),
                        Some(ast::Else::Block(b)) => {
                            self.expand(&b.items, &self.child_scope(scope, ns), ns, place.nested());
                            return Ok(());
                        }
                        Some(ast::Else::If(next)) => {
                            let ItemKind::If { cond, then: t, otherwise: o } = &next.kind else {
                                unreachable!("else-if holds an if")
                            };
                            c = self.eval_bool(cond, scope)?;
                            then = t;
                            otherwise = o;
                        }
                    }
                }
            }
        }
    }

    fn model_header(&mut self, item: &'a Item, props: Option<&'a ast::Props>, scope: &ScopeRef<'a>) -> R<()> {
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

    fn dataset(
        &mut self,
        name: &'a ast::Ident,
        path: &'a ast::StrLit,
        props: Option<&'a ast::Props>,
        scope: &ScopeRef<'a>,
    ) -> R<()> {
        let dir = self.sources.get(path.span.file).path.parent().map(|p| p.to_path_buf()).unwrap_or_default();
        let full = dir.join(&path.value);
        let columns = self.prog.datasets.get(&(path.span.file, path.span.start)).cloned().unwrap_or_default();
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

    fn param(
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

    /// Evaluate a declared name: its base, its index keys, and its full path.
    pub(super) fn decl_name(
        &mut self,
        name: &'a ast::Name,
        scope: &ScopeRef<'a>,
        ns: SubnetId,
    ) -> R<(String, Vec<String>, String)> {
        let mut keys = Vec::with_capacity(name.index.len());
        for e in &name.index {
            let v = self.eval(e, scope)?;
            keys.push(self.key_of(&v, e.span)?);
        }
        let path = member_path(&self.ns[ns.index()].prefix, &name.ident.name, &keys);
        Ok((name.ident.name.clone(), keys, path))
    }

    pub(super) fn register(&mut self, ns: SubnetId, base: &str, keys: Vec<String>, ent: Entity, span: Span) -> R<()> {
        if is_reserved(base) {
            return self.fail(
                Diagnostic::error("E0302", format!("`{base}` is a built-in name")).at(span, "choose another name"),
            );
        }
        let entries = &mut self.ns[ns.index()].entries;
        match (entries.get_mut(base), keys.is_empty()) {
            (None, true) => {
                entries.insert(base.to_string(), NsEntry { entry: Entry::Single(ent), span });
                Ok(())
            }
            (None, false) => {
                let mut m = indexmap::IndexMap::new();
                m.insert(keys.join(","), ent);
                entries.insert(base.to_string(), NsEntry { entry: Entry::Family(m), span });
                Ok(())
            }
            (Some(NsEntry { entry: Entry::Family(m), span: first }), false) => {
                let key = keys.join(",");
                if m.contains_key(&key) {
                    let first = *first;
                    return self.fail(
                        Diagnostic::error("E0302", format!("`{base}[{key}]` is declared twice"))
                            .at(span, "declared again here")
                            .also(first, "first declared here"),
                    );
                }
                m.insert(key, ent);
                Ok(())
            }
            (Some(e), _) => {
                let first = e.span;
                let mut d = Diagnostic::error("E0302", format!("`{base}` is declared twice"))
                    .at(span, "declared again here")
                    .also(first, "first declared here");
                if keys.is_empty() {
                    d = d.help(format!("if this is inside a loop, index the name with the loop variable: `{base}[…]`"));
                }
                self.fail(d)
            }
        }
    }

    fn count_object(&mut self, span: Span) -> R<()> {
        self.objects += 1;
        if self.objects > MAX_OBJECTS {
            return self.fail(
                Diagnostic::error("E0404", format!("the model expands to more than {MAX_OBJECTS} objects"))
                    .at(span, "limit reached here")
                    .help("check the loop bounds and table sizes"),
            );
        }
        Ok(())
    }

    fn count_neurons(&mut self, n: usize, span: Span) -> R<()> {
        let total = self.model.total_neurons() + n;
        if total > MAX_TOTAL_NEURONS {
            return self.fail(
                Diagnostic::error("E0404", format!("the model has more than {MAX_TOTAL_NEURONS} neurons"))
                    .at(span, "limit reached here"),
            );
        }
        Ok(())
    }

    fn ensemble(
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
    pub(super) fn points(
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

    fn population(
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
    fn port(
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
                                return self
                                    .fail(Diagnostic::error("E0404", "the table array is empty").at(e.span, "size 0"));
                            }
                            (rows.len(), Some(labels), Some((t.span.file, t.span.start)))
                        }
                        _ => return self.type_error("a size or a table array", &v, e.span),
                    },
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

    fn instantiate(
        &mut self,
        name: &'a ast::Name,
        template: &'a ast::Ident,
        args: &'a [ast::Arg],
        scope: &ScopeRef<'a>,
        ns: SubnetId,
    ) -> R<()> {
        let (item, home) = match scope.lookup(&template.name).map(|(b, _)| b) {
            Some(b) => match &*b {
                Binding::Value(Value::Template(item, home), _) => (*item, home.clone()),
                _ => {
                    return self.fail(
                        Diagnostic::error("E0303", format!("`{}` is not a template", template.name))
                            .at(template.span, "not a template"),
                    )
                }
            },
            None => {
                let names: Vec<String> = scope
                    .names()
                    .into_iter()
                    .filter(|n| matches!(scope.lookup(n).map(|(b, _)| b), Some(b) if matches!(&*b, Binding::Value(Value::Template(..), _))))
                    .collect();
                let mut d = Diagnostic::error("E0301", format!("unknown template `{}`", template.name))
                    .at(template.span, "not defined");
                if let Some(s) = suggest(&template.name, names.iter().map(String::as_str)) {
                    d = d.help(format!("did you mean `{s}`?"));
                } else {
                    d = d.help("templates come from `use \"lib/….snn\"` or a `template` in this file");
                }
                return self.fail(d);
            }
        };
        let ItemKind::Template { params, body, .. } = &item.kind else {
            unreachable!("template binding holds a template")
        };
        if self.template_depth >= MAX_TEMPLATE_DEPTH {
            return self.fail(
                Diagnostic::error("E0306", format!("templates nest more than {MAX_TEMPLATE_DEPTH} deep"))
                    .at(template.span, "instantiated here")
                    .help("a template that instantiates itself never ends"),
            );
        }
        let (base, keys, _) = self.decl_name(name, scope, ns)?;
        let local = member_path("", &base, &keys);
        let sub = self.new_subnet(ns, &local, Some(template.name.clone()), false, name.span);
        self.register(ns, &base, keys, Entity::Subnet(sub), name.span)?;
        // Arguments are evaluated where the instance is written; defaults inside the template.
        let inner = self.child_scope(&home, sub);
        let mut given: Vec<Option<(Value<'a>, Span)>> = vec![None; params.len()];
        let mut positional = 0;
        for a in args {
            let slot = match &a.name {
                Some(n) => match params.iter().position(|p| p.name.name == n.name) {
                    Some(i) => i,
                    None => {
                        let names: Vec<&str> = params.iter().map(|p| p.name.name.as_str()).collect();
                        let mut d = Diagnostic::error(
                            "E0407",
                            format!("template `{}` has no parameter `{}`", template.name, n.name),
                        )
                        .at(n.span, "unknown parameter");
                        d = match suggest(&n.name, names.iter().copied()) {
                            Some(s) => d.help(format!("did you mean `{s}`?")),
                            None => d.note(format!("parameters: {}", names.join(", "))),
                        };
                        return self.fail(d);
                    }
                },
                None => {
                    positional += 1;
                    if positional > params.len() {
                        return self.fail(
                            Diagnostic::error(
                                "E0408",
                                format!("template `{}` takes {} parameter(s)", template.name, params.len()),
                            )
                            .at(a.value.span, "extra argument"),
                        );
                    }
                    positional - 1
                }
            };
            if given[slot].is_some() {
                let pname = &params[slot].name.name;
                let at = a.name.as_ref().map_or(a.value.span, |n| n.span);
                return self.fail(
                    Diagnostic::error("E0407", format!("template parameter `{pname}` is given twice"))
                        .at(at, "given again here"),
                );
            }
            given[slot] = Some((self.eval(&a.value, scope)?, a.value.span));
        }
        for (p, g) in params.iter().zip(given) {
            let (v, s) = match (g, &p.default) {
                (Some(g), _) => g,
                (None, Some(d)) => (self.eval(d, &inner)?, d.span),
                (None, None) => {
                    return self.fail(
                        Diagnostic::error(
                            "E0408",
                            format!("template `{}` needs parameter `{}`", template.name, p.name.name),
                        )
                        .at(name.span, "missing argument")
                        .also(p.name.span, "declared here without a default"),
                    )
                }
            };
            inner.vars.borrow_mut().insert(p.name.name.clone(), Rc::new(Binding::Value(v, s)));
        }
        self.template_depth += 1;
        self.expand(&body.items, &inner, sub, Place::Template);
        self.template_depth -= 1;
        Ok(())
    }

    #[allow(clippy::too_many_arguments)]
    fn for_loop(
        &mut self,
        var: &'a ast::Ident,
        iter: &'a ast::Iterable,
        filter: Option<&'a ast::Expr>,
        body: &'a ast::Block,
        scope: &ScopeRef<'a>,
        ns: SubnetId,
        place: Place,
    ) -> R<()> {
        let values: Vec<Value<'a>> = match iter {
            ast::Iterable::Range(a, b) => {
                let lo = self.eval(a, scope)?;
                let hi = self.eval(b, scope)?;
                let lo = self.as_count(&lo, "range start", 0, i32::MAX as usize, a.span)?;
                let hi = self.as_count(&hi, "range end", 0, i32::MAX as usize, b.span)?;
                if hi.saturating_sub(lo) > MAX_ITERATIONS {
                    return self.fail(
                        Diagnostic::error(
                            "E0404",
                            format!("the range has {} steps; at most {MAX_ITERATIONS} are allowed", hi - lo),
                        )
                        .at(b.span, "too many"),
                    );
                }
                (lo..hi).map(|i| Value::Num(i as f64, Dim::NONE)).collect()
            }
            ast::Iterable::Expr(e) => match self.eval(e, scope)? {
                Value::List(items) => items.iter().cloned().collect(),
                Value::Toml(t) => match &t.kind {
                    TKind::Array(rows) => (0..rows.len())
                        .map(|i| {
                            if matches!(rows[i].kind, TKind::Table(_)) {
                                Value::Row { array: t.clone(), index: i }
                            } else {
                                self.from_toml(&rows[i])
                            }
                        })
                        .collect(),
                    TKind::Table(_) => {
                        return self.fail(
                            Diagnostic::error("E0403", "cannot loop over a TOML table")
                                .at(e.span, "a table, not an array")
                                .help("loop over an array of tables (`[[rows]]` in the TOML file), or over a range"),
                        )
                    }
                    _ => return self.type_error("a table array, a vector or a range", &Value::Toml(t.clone()), e.span),
                },
                other => return self.type_error("a table array, a vector or a range", &other, e.span),
            },
        };
        for v in values {
            self.iterations += 1;
            if self.iterations > MAX_ITERATIONS {
                if std::mem::replace(&mut self.iteration_limit_reported, true) {
                    return Err(super::Reported);
                }
                return self.fail(
                    Diagnostic::error("E0404", format!("the loops run more than {MAX_ITERATIONS} iterations in all"))
                        .at(var.span, "limit reached in this loop")
                        .help("check the loop bounds and table sizes"),
                );
            }
            let inner = self.child_scope(scope, ns);
            inner.vars.borrow_mut().insert(var.name.clone(), Rc::new(Binding::Value(v, var.span)));
            if let Some(f) = filter {
                if !self.eval_bool(f, &inner)? {
                    continue;
                }
            }
            self.expand(&body.items, &inner, ns, place.nested());
            if self.diags.error_count() >= crate::diag::MAX_ERRORS {
                break;
            }
        }
        Ok(())
    }
}

/// Object names that would clash with endpoint members.
pub fn is_reserved(name: &str) -> bool {
    matches!(name, "neurons" | "spikes" | "voltage")
}

fn describe(item: &Item) -> &'static str {
    match item.kind {
        ItemKind::Model { .. } => "the model header",
        ItemKind::Use { .. } => "`use`",
        ItemKind::Table { .. } => "a `table` declaration",
        ItemKind::Dataset { .. } => "a `dataset` declaration",
        ItemKind::Const { .. } => "a `const`",
        ItemKind::Param { .. } => "a `param`",
        ItemKind::Fn { .. } => "a `fn`",
        ItemKind::Template { .. } => "a `template`",
        ItemKind::Group { .. } => "a `group`",
        ItemKind::Ensemble { .. } => "an ensemble",
        ItemKind::Node { .. } => "a node",
        ItemKind::Population { .. } => "a population",
        ItemKind::Synapses { .. } => "a synapse rule",
        ItemKind::Input { .. } => "an input",
        ItemKind::Output { .. } => "an output",
        ItemKind::Net { .. } => "a template instance",
        ItemKind::Probe { .. } => "a probe",
        ItemKind::Train { .. } => "a training step",
        ItemKind::Conn { .. } => "a connection",
        ItemKind::For { .. } => "a `for` loop",
        ItemKind::If { .. } => "an `if`",
    }
}

/// The first line of an item, for labels that should not cover a whole block.
fn head_span(item: &Item) -> Span {
    let s = item.span;
    Span { end: s.end.min(s.start + 40), ..s }
}
