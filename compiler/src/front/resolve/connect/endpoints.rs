//! Endpoints: paths such as `finger[thumb].neurons` or `emg[0..4]`, and expressions that
//! name an object, resolved to an object, a port and a selection, and checked for their role.

use super::super::scope::{Entity, Entry, ScopeRef};
use super::super::value::Value;
use super::super::{Reported, Resolver, R};
use crate::diag::{suggest, Diagnostic};
use crate::front::syntax::ast::{self, Expr, ExprKind};
use crate::ir::{Endpoint, NodeKind, ObjRef, Port, ProbeWhat, SubnetId};
use crate::source::Span;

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
pub(super) enum Role {
    Pre,
    Post,
    Probe,
}

impl<'a> Resolver<'a> {
    pub(super) fn resolve_endpoint(&mut self, ep: &'a ast::Endpoint, scope: &ScopeRef<'a>) -> R<Resolved> {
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
    pub(super) fn resolve_expr_object(&mut self, e: &'a Expr, scope: &ScopeRef<'a>) -> R<Resolved> {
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
            if self.failed_decls.contains(&(n, name.to_string())) {
                return Err(Reported);
            }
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
                            if let Some(h) = sized_by_mistake(base, &keys) {
                                d = d.help(h);
                            }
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
                        None if self.failed_decls.contains(&(sub, m.to_string())) => return Err(Reported),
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
            Cur::Family(ns, base, _) => {
                let keys: Vec<String> = match &self.ns[ns.index()].entries[base.as_str()].entry {
                    Entry::Family(m) => m.keys().cloned().collect(),
                    Entry::Single(_) => Vec::new(),
                };
                let help = sized_by_mistake(&base, &keys).unwrap_or_else(|| format!("e.g. `{base}[…]`"));
                self.fail(
                    Diagnostic::error("E0304", format!("`{base}` is a family of objects; name one member"))
                        .at(span, "needs an index")
                        .help(help),
                )
            }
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
    pub(super) fn ir_endpoint(&mut self, r: &Resolved, role: Role) -> R<(Endpoint, ProbeWhat)> {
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
                return Err(Reported);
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

/// A family whose only member is `b[n]` (n ≥ 2) was most likely meant as n objects:
/// `ensemble b[3]` outside a loop declares one ensemble, named `b[3]`.
fn sized_by_mistake(base: &str, keys: &[String]) -> Option<String> {
    let [only] = keys else { return None };
    let n: usize = only.parse().ok().filter(|&n| n >= 2)?;
    Some(format!(
        "`{base}[{n}]` is one object, not {n}: outside a loop the brackets name a member; \
         for {n} of them write `for i in 0..{n} {{ … {base}[i] … }}`"
    ))
}
