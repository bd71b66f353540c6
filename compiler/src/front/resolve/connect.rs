//! Pass 2: node functions, connections, synapse rules, probes and training steps.

use super::declare::Pending;
use super::props::PropReader;
use super::scope::{Entity, Entry, ScopeRef};
use super::value::{FnVal, Value};
use super::{Resolver, MAX_RULE_PAIRS, MAX_SYNAPSES, R};
use crate::diag::{suggest, Diagnostic};
use crate::front::syntax::ast::{self, Expr, ExprKind, Item, ItemKind};
use crate::ir::{
    self, Connection, Endpoint, Filter, Function, NodeKind, ObjRef, Pes, Port, Probe, ProbeWhat, ScalarExpr, Solver,
    SubnetId, Synapse, Synapse1, SynapseGroup, Target, Training, TrainingKind, Transform,
};
use crate::source::Span;
use crate::units::Dim;
use rand::seq::index::sample;
use rand::Rng;
use std::rc::Rc;

/// What an endpoint path resolved to.
#[derive(Clone)]
pub struct Resolved {
    pub ent: Entity,
    pub port: EpPort,
    pub select: Option<Vec<usize>>,
    pub span: Span,
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum EpPort {
    Value,
    Neurons,
    Spikes,
    Voltage,
}

/// A path segment, from an endpoint or from an expression naming an object.
enum Seg<'a> {
    Index(&'a Expr),
    Range(&'a Expr, &'a Expr),
    Member(&'a str, Span),
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Role {
    Pre,
    Post,
    Probe,
}

const CONN_PROPS: &[&str] = &["function", "transform", "synapse", "delay", "solver", "eval_points", "learn"];

impl<'a> Resolver<'a> {
    pub(super) fn connect_all(&mut self) {
        let pending = std::mem::take(&mut self.pending);
        // Node functions first: connections need the nodes' sizes.
        for p in &pending {
            if let Pending::Node { id, props, scope } = p {
                if self.node(*id, *props, scope).is_err() {
                    self.poisoned.insert(*id);
                }
            }
        }
        for p in &pending {
            if self.diags.error_count() >= crate::diag::MAX_ERRORS {
                return;
            }
            let _ = match p {
                Pending::Conn { item, scope } => self.connection(item, scope),
                Pending::Synapses { item, scope } => self.synapses(item, scope),
                Pending::Probe { item, scope } => self.probe(item, scope),
                _ => Ok(()),
            };
        }
        for p in &pending {
            if let Pending::Train { item, scope } = p {
                let _ = self.training(item, scope);
            }
        }
    }

    // ---- nodes ------------------------------------------------------------------

    fn node(&mut self, id: ir::NodeId, props: Option<&'a ast::Props>, scope: &ScopeRef<'a>) -> R<()> {
        let span = self.model.nodes[id].span;
        let mut p = PropReader::new(self, props, "node");
        let size_in = match p.expr("size_in") {
            Some(e) => self.eval_count(e, scope, "size_in", 0, super::MAX_DIMS)?,
            None => 0,
        };
        let function = p.expr("function");
        let filter = p.expr("filter");
        p.finish(self, &["size_in", "function", "filter"]);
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
                let chain = self.filters(e, scope)?;
                (NodeKind::Filters { chain }, size_in)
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

    fn filters(&mut self, e: &'a Expr, scope: &ScopeRef<'a>) -> R<Vec<Filter>> {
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
            // A cut-off at or above Nyquist cannot be realised at this step.
            let nyquist = 0.5 / self.model.dt;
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
                        .at(c.span, "cannot be realised at this dt"),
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
        let outputs = self.outputs(&out, span)?;
        Ok(Function { size_in, outputs })
    }

    /// A lowered value as one plain scalar expression per output component.
    fn outputs(&mut self, v: &Value<'a>, span: Span) -> R<Vec<ScalarExpr>> {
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
        Ok(out)
    }

    // ---- endpoints ----------------------------------------------------------------

    fn resolve_endpoint(&mut self, ep: &'a ast::Endpoint, scope: &ScopeRef<'a>) -> R<Resolved> {
        let segs: Vec<Seg<'a>> = ep
            .segments
            .iter()
            .map(|s| match s {
                ast::Segment::Index(e) => Seg::Index(e),
                ast::Segment::Range(a, b) => Seg::Range(a, b),
                ast::Segment::Member(m) => Seg::Member(&m.name, m.span),
            })
            .collect();
        self.walk(&ep.root.name, ep.root.span, segs, ep.span, scope)
    }

    /// An expression that names an object (`e[j]`, `cls`, `osc.u`), as in `error = e[j]`.
    fn resolve_expr_object(&mut self, e: &'a Expr, scope: &ScopeRef<'a>) -> R<Resolved> {
        let mut segs = Vec::new();
        let mut cur = e;
        loop {
            match &cur.kind {
                ExprKind::Ident(name) => {
                    segs.reverse();
                    return self.walk(name, cur.span, segs, e.span, scope);
                }
                ExprKind::Index(base, i) => {
                    segs.push(Seg::Index(i));
                    cur = base;
                }
                ExprKind::Member(base, m) => {
                    segs.push(Seg::Member(&m.name, m.span));
                    cur = base;
                }
                ExprKind::Paren(inner) => cur = inner,
                _ => {
                    return self.fail(
                        Diagnostic::error("E0303", "expected the name of an object")
                            .at(e.span, "not a name")
                            .help("e.g. `error = err[j]`"),
                    )
                }
            }
        }
    }

    fn lookup_object(&mut self, ns: SubnetId, name: &str, span: Span) -> R<(SubnetId, &'static str)> {
        let mut cur = Some(ns);
        while let Some(n) = cur {
            if self.ns[n.index()].entries.contains_key(name) {
                return Ok((n, ""));
            }
            cur = self.ns[n.index()].lexical_parent;
        }
        let mut candidates: Vec<String> = Vec::new();
        let mut cur = Some(ns);
        while let Some(n) = cur {
            candidates.extend(self.ns[n.index()].entries.keys().cloned());
            cur = self.ns[n.index()].lexical_parent;
        }
        let mut d =
            Diagnostic::error("E0301", format!("unknown object `{name}`")).at(span, "not declared in this scope");
        if let Some(s) = suggest(name, candidates.iter().map(String::as_str)) {
            d = d.help(format!("did you mean `{s}`?"));
        }
        self.fail(d)
    }

    fn walk(
        &mut self,
        root: &str,
        root_span: Span,
        segs: Vec<Seg<'a>>,
        span: Span,
        scope: &ScopeRef<'a>,
    ) -> R<Resolved> {
        enum Cur {
            /// A family and the index keys given so far (`e[k, q]` is reached as `e[k][q]`).
            Family(SubnetId, String, Vec<String>),
            Ent(Entity),
        }
        let (owner, _) = self.lookup_object(scope.ns, root, root_span)?;
        let mut cur = match &self.ns[owner.index()].entries[root].entry {
            Entry::Single(e) => Cur::Ent(*e),
            Entry::Family(_) => Cur::Family(owner, root.to_string(), Vec::new()),
        };
        let mut port = EpPort::Value;
        let mut select: Option<Vec<usize>> = None;
        let mut text = root.to_string();
        for seg in segs {
            match (&cur, seg) {
                (Cur::Family(ns, base, given), Seg::Index(e)) => {
                    // `finger[thumb]`: a bare name that is not a variable is a member key.
                    let key = match &e.kind {
                        ExprKind::Ident(k) if scope.lookup(k).is_none() => k.clone(),
                        _ => {
                            let v = self.eval(e, scope)?;
                            self.key_of(&v, e.span)?
                        }
                    };
                    let Entry::Family(m) = &self.ns[ns.index()].entries[base.as_str()].entry else { unreachable!() };
                    let arity = m.keys().next().map_or(1, |k| k.split(',').count());
                    let mut keys = given.clone();
                    keys.push(key);
                    let key = keys.join(",");
                    if keys.len() < arity {
                        text = format!("{text}[{}]", keys.last().unwrap());
                        cur = Cur::Family(*ns, base.clone(), keys);
                        continue;
                    }
                    match m.get(&key) {
                        Some(ent) => {
                            text = format!("{text}[{}]", keys.last().unwrap());
                            cur = Cur::Ent(*ent);
                        }
                        None => {
                            let keys: Vec<String> = m.keys().cloned().collect();
                            let mut d = Diagnostic::error("E0304", format!("`{base}` has no member `{base}[{key}]`"))
                                .at(e.span, "no such member");
                            // Near numbers are no better guesses than far ones.
                            let numeric = key.parse::<f64>().is_ok();
                            d = match suggest(&key, keys.iter().map(String::as_str)).filter(|_| !numeric) {
                                Some(s) => d.help(format!("did you mean `{base}[{s}]`?")),
                                None => d.note(format!("members: {}", truncate_list(&keys))),
                            };
                            return self.fail(d);
                        }
                    }
                }
                (Cur::Family(_, base, _), _) => {
                    let base = base.clone();
                    return self.fail(
                        Diagnostic::error("E0304", format!("`{base}` is a family; pick a member first"))
                            .at(root_span.to(span), "needs an index")
                            .help(format!("e.g. `{base}[…]`")),
                    );
                }
                (Cur::Ent(Entity::Subnet(sub)), Seg::Member(m, mspan)) => {
                    let sub = *sub;
                    match self.ns[sub.index()].entries.get(m).map(|e| match &e.entry {
                        Entry::Single(x) => Cur::Ent(*x),
                        Entry::Family(_) => Cur::Family(sub, m.to_string(), Vec::new()),
                    }) {
                        Some(c) => {
                            text = format!("{text}.{m}");
                            cur = c;
                        }
                        None => {
                            let keys: Vec<String> = self.ns[sub.index()].entries.keys().cloned().collect();
                            let mut d = Diagnostic::error("E0304", format!("`{text}` has no member `{m}`"))
                                .at(mspan, "no such member");
                            d = match suggest(m, keys.iter().map(String::as_str)) {
                                Some(s) => d.help(format!("did you mean `{s}`?")),
                                None => d.note(format!("it has: {}", truncate_list(&keys))),
                            };
                            return self.fail(d);
                        }
                    }
                }
                (Cur::Ent(e @ (Entity::Ensemble(_) | Entity::Population(_))), Seg::Member(m, mspan))
                    if port == EpPort::Value && select.is_none() =>
                {
                    port = match m {
                        "neurons" => EpPort::Neurons,
                        "spikes" => EpPort::Spikes,
                        "voltage" => EpPort::Voltage,
                        _ => {
                            let kind = e.kind_name();
                            return self.fail(
                                Diagnostic::error("E0304", format!("{kind} has no member `{m}`"))
                                    .at(mspan, "unknown member")
                                    .note("ensembles and populations have `.neurons`, `.spikes` and `.voltage`"),
                            );
                        }
                    };
                }
                (Cur::Ent(ent), Seg::Index(e))
                    if !matches!(ent, Entity::Subnet(_) | Entity::Conn(_) | Entity::Synapses(_) | Entity::Param(_)) =>
                {
                    let ent = *ent;
                    let size = self.select_base_size(ent, port, &select);
                    let v = self.eval(e, scope)?;
                    if let Value::Row { array, .. } = &v {
                        let want = match ent {
                            Entity::Node(id) => self.sized_by.get(&id).copied(),
                            _ => None,
                        };
                        if want != Some((array.span.file, array.span.start)) || select.is_some() {
                            return self.fail(
                                Diagnostic::error("E0402", "a table row can only index a vector sized by that table")
                                    .at(e.span, "row of another table")
                                    .help("declare the vector as `input name[table.rows]`, or index it with a number"),
                            );
                        }
                    }
                    let k = self.const_index(&v, size, e.span)?;
                    select = Some(compose(&select, vec![k]));
                    text = format!("{text}[{}]", self.text(e.span));
                }
                (Cur::Ent(ent), Seg::Range(a, b))
                    if !matches!(ent, Entity::Subnet(_) | Entity::Conn(_) | Entity::Synapses(_) | Entity::Param(_)) =>
                {
                    let size = self.select_base_size(*ent, port, &select);
                    let lo = self.eval_count(a, scope, "range start", 0, size)?;
                    let hi = self.eval_count(b, scope, "range end", 0, size)?;
                    if lo >= hi {
                        return self.fail(
                            Diagnostic::error("E0405", format!("empty range {lo}..{hi}"))
                                .at(a.span.to(b.span), "selects nothing"),
                        );
                    }
                    select = Some(compose(&select, (lo..hi).collect()));
                    text = format!("{text}[{lo}..{hi}]");
                }
                (Cur::Ent(Entity::Node(id)), Seg::Member(m @ ("neurons" | "spikes" | "voltage"), mspan)) => {
                    let path = self.model.nodes[*id].path.clone();
                    return self.fail(
                        Diagnostic::error("E0304", format!("node `{path}` has no neurons"))
                            .at(mspan, format!("`.{m}` needs an ensemble or a population")),
                    );
                }
                (Cur::Ent(ent), seg) => {
                    let kind = ent.kind_name();
                    let at = match seg {
                        Seg::Index(e) => e.span,
                        Seg::Range(a, b) => a.span.to(b.span),
                        Seg::Member(_, s) => s,
                    };
                    return self.fail(
                        Diagnostic::error("E0304", format!("`{text}` is {kind}; this cannot follow it"))
                            .at(at, "not valid here"),
                    );
                }
            }
        }
        match cur {
            Cur::Ent(ent) => Ok(Resolved { ent, port, select, span }),
            Cur::Family(_, base, _) => self.fail(
                Diagnostic::error("E0304", format!("`{base}` is a family of objects; name one member"))
                    .at(span, "needs an index")
                    .help(format!("e.g. `{base}[…]`")),
            ),
        }
    }

    fn select_base_size(&self, ent: Entity, port: EpPort, select: &Option<Vec<usize>>) -> usize {
        if let Some(s) = select {
            return s.len();
        }
        let obj = match ent {
            Entity::Ensemble(id) => ObjRef::Ensemble(id),
            Entity::Node(id) => ObjRef::Node(id),
            Entity::Population(id) => ObjRef::Population(id),
            _ => return 0,
        };
        match port {
            EpPort::Value => match obj {
                ObjRef::Node(id) => self.model.nodes[id].size_out.max(self.model.nodes[id].size_in),
                ObjRef::Population(id) => self.model.populations[id].size,
                _ => self.model.value_size(obj),
            },
            _ => self.model.neuron_count(obj),
        }
    }

    /// An endpoint as an IR endpoint for the given role, with its size.
    fn ir_endpoint(&mut self, r: &Resolved, role: Role) -> R<(Endpoint, ProbeWhat)> {
        let obj = match r.ent {
            Entity::Ensemble(id) => ObjRef::Ensemble(id),
            Entity::Node(id) => ObjRef::Node(id),
            Entity::Population(id) => ObjRef::Population(id),
            Entity::Subnet(sub) => {
                let ports: Vec<String> = self.ns[sub.index()]
                    .entries
                    .iter()
                    .filter(|(_, e)| matches!(e.entry, Entry::Single(Entity::Node(_))))
                    .map(|(k, _)| k.clone())
                    .collect();
                let path = self.model.subnets[sub].path.clone();
                return self.fail(
                    Diagnostic::error("E0304", format!("`{path}` is a sub-network; connect to one of its members"))
                        .at(r.span, "a sub-network")
                        .note(format!("its nodes and ports: {}", truncate_list(&ports))),
                );
            }
            other => {
                let kind = other.kind_name();
                return self.fail(
                    Diagnostic::error("E0303", format!("expected an ensemble, node or population, found {kind}"))
                        .at(r.span, "here"),
                );
            }
        };
        let is_pop = matches!(obj, ObjRef::Population(_));
        let (port, what) = match (r.port, role) {
            (EpPort::Value, _) if is_pop => (Port::Neurons, ProbeWhat::Spikes),
            (EpPort::Value, _) => (Port::Value, ProbeWhat::Value),
            (EpPort::Neurons, Role::Probe) => (Port::Neurons, ProbeWhat::Activities),
            (EpPort::Neurons, _) => (Port::Neurons, ProbeWhat::Activities),
            (EpPort::Spikes, Role::Probe) => (Port::Neurons, ProbeWhat::Spikes),
            (EpPort::Voltage, Role::Probe) => (Port::Neurons, ProbeWhat::Voltage),
            (EpPort::Spikes | EpPort::Voltage, _) => {
                return self.fail(
                    Diagnostic::error("E0304", "`.spikes` and `.voltage` are for probes")
                        .at(r.span, "not a connection endpoint")
                        .help("connect from `.neurons` to send spikes"),
                )
            }
        };
        let full = match (port, role, obj) {
            (Port::Value, Role::Post, _) => self.model.input_size(obj),
            (Port::Value, _, ObjRef::Node(id)) => self.model.nodes[id].size_out,
            (Port::Value, _, _) => self.model.value_size(obj),
            (Port::Neurons, _, _) => self.model.neuron_count(obj),
        };
        if let ObjRef::Node(id) = obj {
            // Its own error was reported; its connections would only repeat it.
            if self.poisoned.contains(&id) {
                return Err(super::Reported);
            }
            let node = &self.model.nodes[id];
            let path = node.path.clone();
            match (&node.kind, role) {
                (NodeKind::Input { .. }, Role::Post) => {
                    return self.fail(
                        Diagnostic::error(
                            "E0303",
                            format!("`{path}` is a model input; it is set by the caller, not connected into"),
                        )
                        .at(r.span, "cannot receive a connection"),
                    )
                }
                (NodeKind::Output { .. }, Role::Pre) => {
                    return self.fail(
                        Diagnostic::error("E0303", format!("`{path}` is a model output; it cannot feed other objects"))
                            .at(r.span, "outputs only receive")
                            .help("connect from the object that drives the output instead"),
                    )
                }
                _ => {}
            }
            if port == Port::Neurons {
                return self
                    .fail(Diagnostic::error("E0304", format!("node `{path}` has no neurons")).at(r.span, "a node"));
            }
            if full == 0 {
                let side = if role == Role::Post { "takes no input" } else { "has no output" };
                return self.fail(
                    Diagnostic::error("E0402", format!("node `{path}` {side}"))
                        .at(r.span, "size 0")
                        .help("give it `size_in`"),
                );
            }
        }
        let size = r.select.as_ref().map_or(full, Vec::len);
        if let Some(sel) = &r.select {
            if let Some(&bad) = sel.iter().find(|&&i| i >= full) {
                return self.fail(
                    Diagnostic::error("E0405", format!("index {bad} is out of range for size {full}"))
                        .at(r.span, "out of range"),
                );
            }
        }
        Ok((Endpoint { obj, port, select: r.select.clone(), size }, what))
    }

    // ---- connections ----------------------------------------------------------------

    fn connection(&mut self, item: &'a Item, scope: &ScopeRef<'a>) -> R<()> {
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
            Some(e) => self.delay_steps(e, scope)?,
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

    /// Every dataset column must be `t` or a model input channel: `name` (size 1),
    /// `name[i]`, or `name[row]` for inputs sized by a table.
    fn check_columns(&mut self, dataset: usize) -> R<()> {
        let mut channels: Vec<String> = vec!["t".to_string()];
        for (_, n) in self.model.inputs() {
            let labels = match &n.kind {
                NodeKind::Input { labels, .. } => labels.clone(),
                _ => None,
            };
            if n.size_out == 1 {
                channels.push(n.path.clone());
            }
            for i in 0..n.size_out {
                channels.push(format!("{}[{i}]", n.path));
                if let Some(l) = &labels {
                    channels.push(format!("{}[{}]", n.path, l[i]));
                }
            }
        }
        let columns = self.model.datasets[dataset].columns.clone();
        let mut bad = false;
        for (name, span) in &columns {
            if !channels.iter().any(|c| c == name) {
                let mut d = Diagnostic::error("E0214", format!("dataset column `{name}` is not a model input"))
                    .at(*span, "no input with this name");
                if let Some(s) = suggest(name, channels.iter().map(String::as_str)) {
                    d = d.help(format!("did you mean `{s}`?"));
                }
                self.diags.push(d);
                bad = true;
            }
        }
        if bad {
            Err(super::Reported)
        } else {
            Ok(())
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

    fn delay_steps(&mut self, e: &'a Expr, scope: &ScopeRef<'a>) -> R<usize> {
        let d = self.eval_positive(e, scope, Dim::TIME, "delay", true)?;
        let steps = d / self.model.dt;
        let whole = steps.round();
        if (steps - whole).abs() > 1e-6 * whole.max(1.0) || whole > 1e6 {
            return self.fail(
                Diagnostic::error(
                    "E0404",
                    format!("delay {d} s is not a whole number of steps (dt = {} s)", self.model.dt),
                )
                .at(e.span, format!("{steps} steps")),
            );
        }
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

    // ---- explicit synapses ------------------------------------------------------------

    fn synapses(&mut self, item: &'a Item, scope: &ScopeRef<'a>) -> R<()> {
        let ItemKind::Synapses { name, pre, post, props } = &item.kind else { unreachable!() };
        let ns = scope.ns;
        let (base, keys, path) = self.decl_name(name, scope, ns)?;
        let pre_r = self.resolve_endpoint(pre, scope)?;
        let post_r = self.resolve_endpoint(post, scope)?;
        let (pre_ep, _) = self.ir_endpoint(&pre_r, Role::Pre)?;
        let (post_ep, _) = self.ir_endpoint(&post_r, Role::Post)?;
        for (ep, r) in [(&pre_ep, &pre_r), (&post_ep, &post_r)] {
            if ep.port != Port::Neurons || ep.select.is_some() {
                return self.fail(
                    Diagnostic::error("E0303", "synapse rules connect neurons: use a population or `ensemble.neurons`")
                        .at(r.span, "not a set of neurons"),
                );
            }
        }
        let mut p = PropReader::new(self, props.as_ref(), "synapse rule");
        let where_e = p.expr("where");
        let rule_e = p.expr("rule");
        let weight_e = p.expr("weight");
        let synapse = match p.expr("synapse") {
            Some(e) => self.synapse(e, scope)?,
            None => Synapse::Lowpass { tau: 0.005 },
        };
        let delay = match p.expr("delay") {
            Some(e) => self.delay_steps(e, scope)?,
            None => 0,
        };
        let seed = match self.seed_prop(&mut p, scope)? {
            Some(s) => s,
            None => crate::rng::object_seed(self.model.seed, &path),
        };
        p.finish(self, &["where", "rule", "weight", "synapse", "delay", "seed"]);
        let (n_pre, n_post) = (pre_ep.size, post_ep.size);
        let pre_shape = self.shape_of(pre_ep.obj);
        let post_shape = self.shape_of(post_ep.obj);
        let pairs: Vec<(u32, u32)> = match (where_e, rule_e) {
            (Some(_), Some(r)) => {
                return self.fail(Diagnostic::error("E0502", "give either `where` or `rule`").at(r.span, "both given"));
            }
            (Some(w), None) => {
                // The limit is for the whole model, so many rules cannot add up to hours.
                let pairs = n_pre.saturating_mul(n_post);
                self.rule_pairs = self.rule_pairs.saturating_add(pairs);
                if self.rule_pairs > MAX_RULE_PAIRS {
                    return self.fail(
                        Diagnostic::error(
                            "E0404",
                            format!(
                                "`where` rules would examine {} pairs in all; the limit is {MAX_RULE_PAIRS}",
                                self.rule_pairs
                            ),
                        )
                        .at(w.span, "too many pairs")
                        .help("use a random `rule` such as `fixed_fanout(n)`"),
                    );
                }
                let v = self.eval(w, scope)?;
                let cond = self.lower_pair_fn(v, w.span)?;
                let mut out = Vec::new();
                let mut x = [0.0; 6];
                for i in 0..n_pre {
                    neuron_coords(&pre_shape, i, &mut x[..3]);
                    for j in 0..n_post {
                        neuron_coords(&post_shape, j, &mut x[3..]);
                        if cond.eval(0.0, &x, &[]) != 0.0 {
                            out.push((i as u32, j as u32));
                            if out.len() > MAX_SYNAPSES {
                                return self.too_many_synapses(w.span);
                            }
                        }
                    }
                }
                out
            }
            (None, Some(r)) => self.random_rule(r, scope, n_pre, n_post, seed)?,
            (None, None) => {
                return self.fail(
                    Diagnostic::error("E0502", "a synapse rule needs `where` or `rule`")
                        .at(name.span, "which pairs connect?")
                        .help("e.g. `rule = all_to_all` or `where = (i, j) => i.x == j.x`"),
                )
            }
        };
        if self.synapse_count + pairs.len() > MAX_SYNAPSES {
            return self.too_many_synapses(name.span);
        }
        self.synapse_count += pairs.len();
        let weight = match weight_e {
            Some(w) => {
                let v = self.eval(w, scope)?;
                match v {
                    Value::Num(x, Dim::NONE) => Err(x),
                    v => Ok(self.lower_pair_fn(v, w.span)?),
                }
            }
            None => Err(1.0),
        };
        let mut synapses = Vec::with_capacity(pairs.len());
        let mut x = [0.0; 6];
        for (i, j) in pairs {
            let w = match &weight {
                Err(c) => *c,
                Ok(f) => {
                    neuron_coords(&pre_shape, i as usize, &mut x[..3]);
                    neuron_coords(&post_shape, j as usize, &mut x[3..]);
                    f.eval(0.0, &x, &[])
                }
            };
            if !w.is_finite() {
                return self.fail(
                    Diagnostic::error("E0404", format!("synapse weight from {i} to {j} is not finite"))
                        .at(name.span, "weight"),
                );
            }
            synapses.push(Synapse1 { pre: i, post: j, weight: w, delay_steps: delay as u32 });
        }
        let id = self.model.synapse_groups.push(SynapseGroup {
            path,
            subnet: ns,
            pre: pre_ep.obj,
            post: post_ep.obj,
            synapse,
            synapses,
            span: name.span,
        });
        self.register(ns, &base, keys, Entity::Synapses(id), name.span)
    }

    fn too_many_synapses<T>(&mut self, span: Span) -> R<T> {
        self.fail(
            Diagnostic::error("E0404", format!("the model has more than {MAX_SYNAPSES} rule-generated synapses"))
                .at(span, "limit reached"),
        )
    }

    fn shape_of(&self, obj: ObjRef) -> Vec<usize> {
        match obj {
            ObjRef::Population(id) => self.model.populations[id].shape.clone(),
            other => vec![self.model.neuron_count(other)],
        }
    }

    /// Lower `(i, j) => …` over neuron records to a scalar expression reading
    /// `[i.i, i.x, i.y, j.i, j.x, j.y]`.
    fn lower_pair_fn(&mut self, f: Value<'a>, span: Span) -> R<ScalarExpr> {
        let rec = |base: usize| -> Value<'a> {
            let s = |k: usize| Value::Sym(Rc::new(ScalarExpr::Input { index: base + k }), Dim::NONE);
            Value::Record(Rc::new(vec![("i", s(0)), ("x", s(1)), ("y", s(2))]))
        };
        let out = match &f {
            Value::Fn(FnVal::Lambda { params, .. }) | Value::Fn(FnVal::User { params, .. }) if params.len() == 2 => {
                self.apply(f.clone(), vec![(rec(0), span), (rec(3), span)], span, span)?
            }
            Value::Fn(_) => {
                return self.fail(
                    Diagnostic::error("E0408", "a synapse rule function takes two neurons: `(i, j) => …`")
                        .at(span, "here"),
                )
            }
            Value::Bool(b) => Value::Num(f64::from(*b), Dim::NONE),
            other => other.clone(),
        };
        let (e, _) = self.scalar(&out, span)?;
        Ok(e)
    }

    fn random_rule(
        &mut self,
        e: &'a Expr,
        scope: &ScopeRef<'a>,
        n_pre: usize,
        n_post: usize,
        seed: u64,
    ) -> R<Vec<(u32, u32)>> {
        let v = self.eval(e, scope)?;
        let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(seed);
        let total = n_pre as u128 * n_post as u128;
        match &v {
            Value::Symbol(s) if &**s == "all_to_all" => {
                if total > MAX_SYNAPSES as u128 {
                    return self.too_many_synapses(e.span);
                }
                Ok((0..n_pre as u32).flat_map(|i| (0..n_post as u32).map(move |j| (i, j))).collect())
            }
            Value::Symbol(s) if &**s == "one_to_one" => {
                if n_pre != n_post {
                    return self.fail(
                        Diagnostic::error(
                            "E0402",
                            format!("`one_to_one` needs equal sizes, found {n_pre} and {n_post}"),
                        )
                        .at(e.span, "sizes differ"),
                    );
                }
                Ok((0..n_pre as u32).map(|i| (i, i)).collect())
            }
            _ => {
                let c = self.ctor_of(&v, &["fixed_fanout", "fixed_fanin", "fixed_probability"], "rule", e.span)?;
                let a = self.ctor_args(&c, &[if c.name == "fixed_probability" { "p" } else { "n" }])?;
                let arg = self.require_arg(&c, a[0], "n")?;
                let s = c.scope.clone();
                match c.name {
                    "fixed_probability" => {
                        let p = self.eval_quantity(arg, &s, Dim::NONE, "p")?;
                        if !(0.0..=1.0).contains(&p) {
                            return self.fail(
                                Diagnostic::error("E0404", "a probability is between 0 and 1")
                                    .at(arg.span, format!("= {p}")),
                            );
                        }
                        if (total as f64) * p > MAX_SYNAPSES as f64 * 1.1 || total > MAX_RULE_PAIRS as u128 {
                            return self.too_many_synapses(e.span);
                        }
                        let mut out = Vec::new();
                        for i in 0..n_pre as u32 {
                            for j in 0..n_post as u32 {
                                if rng.random::<f64>() < p {
                                    out.push((i, j));
                                }
                            }
                        }
                        Ok(out)
                    }
                    name => {
                        let fan_out = name == "fixed_fanout";
                        let limit = if fan_out { n_post } else { n_pre };
                        let k = self.eval_count(arg, &s, "n", 0, limit)?;
                        if (if fan_out { n_pre } else { n_post }) as u128 * k as u128 > MAX_SYNAPSES as u128 {
                            return self.too_many_synapses(e.span);
                        }
                        let mut out = Vec::new();
                        for a in 0..(if fan_out { n_pre } else { n_post }) {
                            let mut chosen: Vec<usize> = sample(&mut rng, limit, k).into_vec();
                            chosen.sort_unstable();
                            for b in chosen {
                                out.push(if fan_out { (a as u32, b as u32) } else { (b as u32, a as u32) });
                            }
                        }
                        out.sort_unstable();
                        Ok(out)
                    }
                }
            }
        }
    }

    // ---- probes and training -------------------------------------------------------------

    fn probe(&mut self, item: &'a Item, scope: &ScopeRef<'a>) -> R<()> {
        let ItemKind::Probe { name, target, props } = &item.kind else { unreachable!() };
        let r = self.resolve_endpoint(target, scope)?;
        let (ep, what) = self.ir_endpoint(&r, Role::Probe)?;
        let prefix = self.ns[scope.ns.index()].prefix.clone();
        let probe_name = match name {
            Some(n) => self.decl_name(n, scope, scope.ns)?.2,
            None => format!("{prefix}{}", self.text(target.span)),
        };
        if let Some(prev) = self.model.probes.iter().find(|p| p.name == probe_name) {
            let prev = prev.span;
            return self.fail(
                Diagnostic::error("E0302", format!("two probes are named `{probe_name}`"))
                    .at(item.span, "again here")
                    .also(prev, "first here"),
            );
        }
        let mut p = PropReader::new(self, props.as_ref(), "probe");
        let synapse = match p.expr("synapse") {
            Some(e) => self.synapse(e, scope)?,
            None => Synapse::None,
        };
        p.finish(self, &["synapse"]);
        if what == ProbeWhat::Spikes || what == ProbeWhat::Voltage {
            let spiking = match ep.obj {
                ObjRef::Ensemble(id) => self.model.ensembles[id].neuron.is_spiking(),
                ObjRef::Population(id) => self.model.populations[id].neuron.is_spiking(),
                ObjRef::Node(_) => false,
            };
            if !spiking {
                return self.fail(
                    Diagnostic::error("E0503", "only spiking (lif) neurons have spikes and voltages")
                        .at(r.span, "rate neurons"),
                );
            }
        }
        self.model.probes.push(Probe {
            name: probe_name,
            obj: ep.obj,
            what,
            select: ep.select,
            size: ep.size,
            synapse,
            span: item.span,
        });
        Ok(())
    }

    fn training(&mut self, item: &'a Item, scope: &ScopeRef<'a>) -> R<()> {
        let ItemKind::Train { name, props } = &item.kind else { unreachable!() };
        let mut p = PropReader::new(self, Some(props), "training step");
        let kind_e = p.expr("kind");
        let kind = match kind_e {
            Some(e) => match self.eval(e, scope)? {
                Value::Symbol(s) if &*s == "pes" || &*s == "normalise_activity" => s,
                other => return self.type_error("`pes` or `normalise_activity`", &other, e.span),
            },
            None => "pes".into(),
        };
        let kind = if &*kind == "pes" {
            let data_e = p.expr("data");
            let learn_e = p.expr("learn");
            let epochs = match p.expr("epochs") {
                Some(e) => self.eval_count(e, scope, "epochs", 1, 10_000)?,
                None => 1,
            };
            p.finish(self, &["kind", "data", "learn", "epochs"]);
            let Some(data_e) = data_e else {
                return self.fail(
                    Diagnostic::error("E0502", "a PES training step needs `data`").at(name.span, "which recording?"),
                );
            };
            let dataset = match self.eval(data_e, scope)? {
                Value::Dataset(i) => i,
                other => return self.type_error("a dataset", &other, data_e.span),
            };
            let Some(learn_e) = learn_e else {
                return self.fail(
                    Diagnostic::error("E0502", "a PES training step needs `learn = [connections]`")
                        .at(name.span, "what to train?"),
                );
            };
            let items: Vec<&'a Expr> = match &learn_e.kind {
                ExprKind::Vector(v) => v.iter().collect(),
                _ => vec![learn_e],
            };
            let mut learn = Vec::new();
            for e in items {
                let r = self.resolve_expr_object(e, scope)?;
                let Entity::Conn(id) = r.ent else {
                    let kind = r.ent.kind_name();
                    return self.fail(
                        Diagnostic::error("E0303", format!("expected a connection, found {kind}"))
                            .at(e.span, "not a connection")
                            .help("name the connection: `conn cls = a -> b : … { learn = pes(…) }`"),
                    );
                };
                let conn = &mut self.model.connections[id];
                match &mut conn.learning {
                    Some(pes) => pes.online = false,
                    None => {
                        let path = conn.path.clone();
                        return self.fail(
                            Diagnostic::error("E0503", format!("connection `{path}` has no learning rule to train"))
                                .at(e.span, "not learned")
                                .help("give it `learn = pes(rate = …, error = …)`"),
                        );
                    }
                }
                learn.push(id);
            }
            self.check_columns(dataset)?;
            TrainingKind::Pes { dataset, learn, epochs }
        } else {
            let mut need = |r: &mut Self, k: &str| -> R<&'a Expr> {
                match p.expr(k) {
                    Some(e) => Ok(e),
                    None => r.fail(
                        Diagnostic::error("E0502", format!("`normalise_activity` needs `{k}`"))
                            .at(name.span, format!("`{k}` missing")),
                    ),
                }
            };
            let syn_e = need(self, "adjust")?;
            let cue_e = need(self, "cue")?;
            let target_e = need(self, "target")?;
            let window_e = need(self, "window")?;
            let step_e = need(self, "step")?;
            let iter_e = need(self, "iterations")?;
            p.finish(self, &["kind", "adjust", "cue", "target", "window", "step", "iterations"]);
            let syn = self.resolve_expr_object(syn_e, scope)?;
            let Entity::Synapses(synapses) = syn.ent else {
                return self.type_error("a synapse rule", &Value::Symbol(syn.ent.kind_name().into()), syn_e.span);
            };
            if self.model.synapse_groups[synapses].synapses.iter().any(|s| s.weight > 0.0) {
                return self.fail(
                    Diagnostic::error(
                        "E0503",
                        "`normalise_activity` tunes inhibition: the adjusted weights must be ≤ 0",
                    )
                    .at(syn_e.span, "has excitatory weights")
                    .also(self.model.synapse_groups[synapses].span, "declared here"),
                );
            }
            let cue = self.resolve_expr_object(cue_e, scope)?;
            let Entity::Node(cue) = cue.ent else {
                return self.type_error("a node (the go-cue)", &Value::Symbol(cue.ent.kind_name().into()), cue_e.span);
            };
            TrainingKind::NormaliseActivity {
                synapses,
                cue,
                target: self.eval_positive(target_e, scope, Dim::NONE, "target", false)?,
                window: self.eval_positive(window_e, scope, Dim::TIME, "window", false)?,
                step: self.eval_positive(step_e, scope, Dim::NONE, "step", false)?,
                iterations: self.eval_count(iter_e, scope, "iterations", 1, 1_000_000)?,
            }
        };
        if let Some(prev) = self.model.trainings.iter().find(|t| t.name == name.name) {
            let prev = prev.span;
            return self.fail(
                Diagnostic::error("E0302", format!("two training steps are named `{}`", name.name))
                    .at(name.span, "again")
                    .also(prev, "first"),
            );
        }
        self.model.trainings.push(Training { name: name.name.clone(), kind, span: name.span });
        Ok(())
    }
}

/// The input vector of a function of size `n`, as symbols (a scalar when `n == 1`).
fn input_symbol<'a>(n: usize) -> Value<'a> {
    let s = |i: usize| Value::Sym(Rc::new(ScalarExpr::Input { index: i }), Dim::NONE);
    if n == 1 {
        s(0)
    } else {
        Value::List(Rc::new((0..n).map(s).collect()))
    }
}

/// `[i, x, y]` of neuron `i` in a grid of `shape` (row-major; x is the column).
fn neuron_coords(shape: &[usize], i: usize, out: &mut [f64]) {
    out[0] = i as f64;
    match shape {
        [_, cols] => {
            out[1] = (i % cols) as f64;
            out[2] = (i / cols) as f64;
        }
        [_, rows, cols] => {
            out[1] = (i % cols) as f64;
            out[2] = ((i / cols) % rows) as f64;
        }
        _ => {
            out[1] = i as f64;
            out[2] = 0.0;
        }
    }
}

fn compose(prev: &Option<Vec<usize>>, next: Vec<usize>) -> Vec<usize> {
    match prev {
        Some(p) => next.into_iter().map(|i| p[i]).collect(),
        None => next,
    }
}

fn truncate_list(items: &[String]) -> String {
    if items.len() <= 12 {
        items.join(", ")
    } else {
        format!("{}, … ({} in all)", items[..12].join(", "), items.len())
    }
}
