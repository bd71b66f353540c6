//! Synapse rules (`synapses`): the neuron pairs a `where` condition or a random rule
//! connects, and the weight of each.

use super::super::props::PropReader;
use super::super::scope::{Entity, ScopeRef};
use super::super::value::{FnVal, Value};
use super::super::{Resolver, MAX_RULE_PAIRS, MAX_SYNAPSES, R};
use super::endpoints::Role;
use crate::diag::Diagnostic;
use crate::front::syntax::ast::{Expr, Item, ItemKind};
use crate::ir::{ObjRef, Port, ScalarExpr, Synapse, Synapse1, SynapseGroup};
use crate::source::Span;
use crate::units::Dim;
use rand::seq::index::sample;
use rand::Rng;
use std::rc::Rc;

impl<'a> Resolver<'a> {
    pub(super) fn synapses(&mut self, item: &'a Item, scope: &ScopeRef<'a>) -> R<()> {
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
            Some(e) => self.delay_steps(e, scope, post_ep.size)?,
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
                self.charge_rule(pairs, &cond, w.span)?;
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
                    v => {
                        let f = self.lower_pair_fn(v, w.span)?;
                        self.charge_rule(pairs.len(), &f, w.span)?;
                        Ok(f)
                    }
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
