//! The plan of a generated network: every decision the emitters follow, made once before
//! any code is written and not changed after. Which objects and connections are live and
//! how they are named; which connections into neurons carry one row (broadcast); where
//! each connection's weighted sum lives and what its post reads (a field, a slice of a
//! merged lowpass group, a delay line); which outgoing weights of a neuron object are
//! fused into one column per neuron; and which LIF ensembles get their input currents
//! computed inside the kernel.

use super::super::live::{self, Live};
use super::super::pool::Emit;
use super::place::Place;
use super::{ident_from, unique_idents, Layout};
use crate::build::{BuiltModel, DiscreteSynapse, Matrix};
use crate::ir::{self, Graph, Model, NeuronType, NodeKind, ObjRef, Port, ProbeWhat, Target};
use proc_macro2::{Ident, TokenStream};
use quote::{format_ident, quote};
use std::collections::HashMap;

/// Lowpass synapses with equal coefficients share one state vector and one loop.
pub(super) struct LowpassGroup<F> {
    pub a: F,
    pub b: F,
    /// Rows of all its members.
    pub size: usize,
}

/// A consumer of a neuron object's fused columns: its rows there.
pub(super) struct Fused {
    pub offset: usize,
    pub rows: usize,
}

/// The fused outgoing columns of one neuron object.
pub(super) struct FusedColumns<F> {
    pub obj: ObjRef,
    /// Column-major: `rows` values per neuron, spike height folded in for spiking objects.
    pub values: Vec<F>,
    pub rows: usize,
}

pub(super) struct Plan<'a, F: Emit> {
    pub m: &'a Model,
    pub b: &'a BuiltModel,
    pub layout: &'a Layout,
    pub graph: &'a Graph,
    pub live: Live,
    pub dt: F,
    /// Field names of the parameters in `Params`.
    pub params: Vec<Ident>,
    obj_names: HashMap<ObjRef, String>,
    /// Live connections and synapse groups by object, in declaration order.
    incoming: HashMap<ObjRef, Vec<usize>>,
    outgoing: HashMap<ObjRef, Vec<usize>>,
    incoming_groups: HashMap<ObjRef, Vec<usize>>,
    outgoing_groups: HashMap<ObjRef, Vec<usize>>,
    /// Per connection: the live connections delivering its PES error.
    pub errors: Vec<Vec<usize>>,
    /// Per connection: whether it carries one row read by every post neuron.
    pub broadcast: Vec<bool>,
    /// Per live connection: where `weighted` is written, where its synapse's output is
    /// (a delay line is written from there), and what its post reads.
    pub weighted: Vec<Option<Place>>,
    pub synapse_out: Vec<Option<Place>>,
    pub reads: Vec<Option<Place>>,
    pub lowpass: Vec<LowpassGroup<F>>,
    /// Per connection taken from its pre's fused columns: offset and rows.
    pub fused: HashMap<usize, Fused>,
    /// Decoded probes taken from fused columns.
    pub fused_probes: HashMap<usize, Fused>,
    pub fused_columns: Vec<FusedColumns<F>>,
    /// LIF ensembles whose input currents are their encoded input plus broadcast inputs
    /// into their neurons (the one value each, in the order the reference adds them):
    /// the kernel computes them in place (no `j` array).
    pub encoded_inline: HashMap<ObjRef, Vec<TokenStream>>,
}

const NONE: &[usize] = &[];

impl<'a, F: Emit> Plan<'a, F> {
    pub fn new(m: &'a Model, graph: &'a Graph, b: &'a BuiltModel, layout: &'a Layout) -> Plan<'a, F> {
        let mut p = Plan {
            m,
            b,
            layout,
            graph,
            live: live::analyse(m),
            dt: F::from_f64(m.dt),
            params: unique_idents(m.params.values().map(|p| p.path.as_str())),
            obj_names: HashMap::new(),
            incoming: HashMap::new(),
            outgoing: HashMap::new(),
            incoming_groups: HashMap::new(),
            outgoing_groups: HashMap::new(),
            errors: Vec::new(),
            broadcast: vec![false; m.connections.len()],
            weighted: vec![None; m.connections.len()],
            synapse_out: vec![None; m.connections.len()],
            reads: vec![None; m.connections.len()],
            lowpass: Vec::new(),
            fused: HashMap::new(),
            fused_probes: HashMap::new(),
            fused_columns: Vec::new(),
            encoded_inline: HashMap::new(),
        };
        p.names_and_adjacency();
        p.plan_broadcast();
        p.plan_connections();
        p.plan_fused();
        p.plan_encoded_inline();
        p
    }

    fn names_and_adjacency(&mut self) {
        let m = self.m;
        // Behind a prefix (`e3_`) a name is never a keyword: no `_` for one (`self_`),
        // which before a suffix (`_in`) would make a non-snake-case `n1_self__in`.
        let ident_from = |path: &str| ident_from(path).trim_end_matches('_').to_string();
        for (id, e) in m.ensembles.iter() {
            self.obj_names.insert(ObjRef::Ensemble(id), format!("e{}_{}", id.index(), ident_from(&e.path)));
        }
        for (id, p) in m.populations.iter() {
            self.obj_names.insert(ObjRef::Population(id), format!("p{}_{}", id.index(), ident_from(&p.path)));
        }
        for (id, n) in m.nodes.iter() {
            self.obj_names.insert(ObjRef::Node(id), format!("n{}_{}", id.index(), ident_from(&n.path)));
        }
        let (graph, live) = (self.graph, &self.live);
        let conns = |ids: &[ir::ConnectionId]| -> Vec<usize> {
            ids.iter().map(|c| c.index()).filter(|&c| live.connections[c]).collect()
        };
        let groups = |ids: &[ir::SynapseGroupId]| -> Vec<usize> {
            ids.iter().map(|g| g.index()).filter(|&g| live.groups[g]).collect()
        };
        for slot in 0..graph.objects() {
            let obj = graph.object(slot);
            let lists = [
                (&mut self.outgoing, conns(graph.outgoing(obj))),
                (&mut self.incoming, conns(graph.incoming(obj))),
                (&mut self.outgoing_groups, groups(graph.outgoing_groups(obj))),
                (&mut self.incoming_groups, groups(graph.incoming_groups(obj))),
            ];
            for (map, list) in lists {
                if !list.is_empty() {
                    map.insert(obj, list);
                }
            }
        }
        self.errors = m.connections.iter().map(|(id, _)| conns(graph.errors(id))).collect();
    }

    /// Live connections into `obj`.
    pub fn incoming(&self, obj: ObjRef) -> &[usize] {
        self.incoming.get(&obj).map_or(NONE, Vec::as_slice)
    }

    pub fn outgoing(&self, obj: ObjRef) -> &[usize] {
        self.outgoing.get(&obj).map_or(NONE, Vec::as_slice)
    }

    pub fn incoming_groups(&self, obj: ObjRef) -> &[usize] {
        self.incoming_groups.get(&obj).map_or(NONE, Vec::as_slice)
    }

    pub fn outgoing_groups(&self, obj: ObjRef) -> &[usize] {
        self.outgoing_groups.get(&obj).map_or(NONE, Vec::as_slice)
    }

    pub fn name(&self, obj: ObjRef, suffix: &str) -> Ident {
        format_ident!("{}_{}", self.obj_names[&obj], suffix)
    }

    pub fn static_name(&self, obj: ObjRef, suffix: &str) -> Ident {
        format_ident!("{}_{}", self.obj_names[&obj].to_uppercase(), suffix)
    }

    /// The prefix of connection `c`'s state fields.
    pub fn conn_base(&self, c: usize) -> String {
        format!("c{}_{}", c, ident_from(&self.m.connections[ir::Id::new(c)].path))
    }

    /// The full output of an object as a place.
    pub fn full(&self, obj: ObjRef) -> Place {
        let m = self.m;
        match obj {
            ObjRef::Ensemble(_) | ObjRef::Population(_) => Place::field(&self.name(obj, "out"), m.neuron_count(obj)),
            ObjRef::Node(id) => {
                let n = &m.nodes[id];
                match &n.kind {
                    NodeKind::Input { .. } => {
                        let f = format_ident!("{}", io_field(m, id));
                        Place::new(quote!(self.inputs.#f), 0, n.size_out)
                    }
                    NodeKind::Output { .. } => {
                        let f = format_ident!("{}", io_field(m, id));
                        Place::new(quote!(self.outputs.#f), 0, n.size_out)
                    }
                    _ => Place::field(&self.name(obj, "out"), n.size_out),
                }
            }
        }
    }

    /// Where each live connection's weighted sum is written and what its post reads.
    fn plan_connections(&mut self) {
        let m = self.m;
        for (i, (_, c)) in m.connections.iter().enumerate() {
            if !self.live.connections[i] {
                continue;
            }
            let rows = self.rows(i);
            let base = self.conn_base(i);
            let (weighted, out) = match self.b.connections[i].synapse {
                DiscreteSynapse::None => {
                    let w = format_ident!("{}_w", base);
                    (Place::field(&w, rows), Place::field(&w, rows))
                }
                DiscreteSynapse::Lowpass { a, b } => {
                    let (a, b) = (F::from_f64(a), F::from_f64(b));
                    let k = match self
                        .lowpass
                        .iter()
                        .position(|g| g.a.to_f64() == a.to_f64() && g.b.to_f64() == b.to_f64())
                    {
                        Some(k) => k,
                        None => {
                            self.lowpass.push(LowpassGroup { a, b, size: 0 });
                            self.lowpass.len() - 1
                        }
                    };
                    let off = self.lowpass[k].size;
                    self.lowpass[k].size += rows;
                    let (u, x) = (format_ident!("lp{}_u", k), format_ident!("lp{}_x", k));
                    (Place::new(quote!(self.#u), off, rows), Place::new(quote!(self.#x), off, rows))
                }
                DiscreteSynapse::Alpha { .. } => {
                    let (u, x2) = (format_ident!("{}_u", base), format_ident!("{}_x2", base));
                    (Place::field(&u, rows), Place::field(&x2, rows))
                }
            };
            self.synapse_out[i] = Some(out.clone());
            let reads = if c.delay_steps == 0 {
                out
            } else {
                let line = format_ident!("{}_line", base);
                Place::new(quote!(self.#line.read()), 0, rows)
            };
            let logical = self.b.connections[i].weights.rows;
            self.weighted[i] = Some(weighted);
            self.reads[i] = Some(if self.broadcast[i] { reads.broadcast(logical) } else { reads });
        }
    }

    /// Connections into neurons (no selection, not learned) whose weight rows are all
    /// bit-identical carry one row: every post neuron's row would hold the same sum and
    /// the same synapse state, so one is kept and read by all (exact).
    fn plan_broadcast(&mut self) {
        let m = self.m;
        for (i, (_, c)) in m.connections.iter().enumerate() {
            let w = &self.b.connections[i].weights;
            let into_neurons = match &c.post {
                Target::Object(e) => {
                    e.select.is_none()
                        && match e.obj {
                            ObjRef::Ensemble(_) => e.port == Port::Neurons,
                            ObjRef::Population(_) => true,
                            ObjRef::Node(_) => false,
                        }
                }
                Target::Learning { .. } => false,
            };
            if self.live.connections[i] && into_neurons && w.rows > 1 && !live::learns(m, i) && identical_rows(w) {
                self.broadcast[i] = true;
            }
        }
    }

    /// Whether anything reads the output array of neuron object `obj`: a connection not
    /// taken from its fused columns (neuron selections, functions of neurons, learned
    /// connections and their PES rule), a synapse group, or a probe other than a fused
    /// decoded value or the voltage.
    pub fn reads_outputs(&self, obj: ObjRef) -> bool {
        let m = self.m;
        let conns = self.outgoing(obj).iter().any(|c| !self.fused.contains_key(c));
        let groups = !self.outgoing_groups(obj).is_empty();
        let probes = m
            .probes
            .iter()
            .enumerate()
            .any(|(i, p)| p.obj == obj && p.what != ProbeWhat::Voltage && !self.fused_probes.contains_key(&i));
        conns || groups || probes
    }

    /// Rows connection `c` carries: one if it is broadcast.
    pub fn rows(&self, c: usize) -> usize {
        if self.broadcast[c] {
            1
        } else {
            self.b.connections[c].weights.rows
        }
    }

    /// Whether connection `c` reads its pre's outputs as they are (so it can be fused).
    fn fusable(&self, c: usize) -> bool {
        let conn = &self.m.connections[ir::Id::new(c)];
        let decoded = matches!(conn.pre.obj, ObjRef::Ensemble(_)) && conn.pre.port == Port::Value;
        let neurons = matches!(conn.pre.obj, ObjRef::Ensemble(_) | ObjRef::Population(_))
            && conn.pre.port == Port::Neurons
            && conn.pre.select.is_none()
            && conn.function.is_none();
        (decoded || neurons) && !live::learns(self.m, c)
    }

    pub fn neuron_type(&self, obj: ObjRef) -> NeuronType {
        match obj {
            ObjRef::Ensemble(id) => self.m.ensembles[id].neuron,
            ObjRef::Population(id) => self.m.populations[id].neuron,
            ObjRef::Node(_) => unreachable!("nodes have no neurons"),
        }
    }

    /// The spike height of a spiking object, computed as the simulator does.
    pub fn spike_height(&self, obj: ObjRef) -> Option<F> {
        match self.neuron_type(obj) {
            NeuronType::Lif { amplitude, .. } => Some(F::from_f64(amplitude) / self.dt),
            _ => None,
        }
    }

    /// All outgoing weights of each live neuron object that read its outputs as they
    /// are (and its decoded probes), one column per neuron.
    fn plan_fused(&mut self) {
        let m = self.m;
        let objs: Vec<ObjRef> = m
            .ensembles
            .iter()
            .map(|(id, _)| ObjRef::Ensemble(id))
            .chain(m.populations.iter().map(|(id, _)| ObjRef::Population(id)))
            .filter(|o| self.live.objects.contains(o))
            .collect();
        for obj in objs {
            let n = m.neuron_count(obj);
            let height = self.spike_height(obj);
            let mut columns: Vec<Vec<F>> = vec![Vec::new(); n];
            let mut rows_total = 0;
            let push = |w: &Matrix, cols: &mut Vec<Vec<F>>| {
                for (j, col) in cols.iter_mut().enumerate() {
                    for r in 0..w.rows {
                        let x = F::from_f64(w.at(r, j));
                        col.push(match height {
                            Some(h) => x * h,
                            None => x,
                        });
                    }
                }
            };
            for &c in self.outgoing(obj).to_vec().iter() {
                if self.fusable(c) {
                    let w = &self.b.connections[c].weights;
                    let first;
                    let w = if self.broadcast[c] {
                        first = Matrix { rows: 1, cols: w.cols, data: w.row(0).to_vec() };
                        &first
                    } else {
                        w
                    };
                    self.fused.insert(c, Fused { offset: rows_total, rows: w.rows });
                    push(w, &mut columns);
                    rows_total += w.rows;
                }
            }
            for (i, p) in m.probes.iter().enumerate() {
                if p.obj == obj && p.what == ProbeWhat::Value {
                    if let Some(d) = &self.b.probes[i].decoders {
                        self.fused_probes.insert(i, Fused { offset: rows_total, rows: d.rows });
                        push(d, &mut columns);
                        rows_total += d.rows;
                    }
                }
            }
            if rows_total > 0 {
                let values = columns.into_iter().flatten().collect();
                self.fused_columns.push(FusedColumns { obj, values, rows: rows_total });
            }
        }
    }

    /// Whether object `obj` has fused columns.
    pub fn has_fused(&self, obj: ObjRef) -> bool {
        let m = self.m;
        !matches!(obj, ObjRef::Node(_)) && self.fused.keys().any(|c| m.connections[ir::Id::new(*c)].pre.obj == obj)
            || self.fused_probes.keys().any(|p| m.probes[*p].obj == obj)
    }

    /// The connection's post endpoint (`None` for a PES error).
    pub fn conn_post(&self, c: usize) -> Option<&'a ir::Endpoint> {
        match &self.m.connections[ir::Id::new(c)].post {
            Target::Object(e) => Some(e),
            Target::Learning { .. } => None,
        }
    }

    /// Live connections into the neurons of `obj`.
    pub fn neuron_inputs(&self, obj: ObjRef) -> Vec<usize> {
        self.incoming(obj)
            .iter()
            .copied()
            .filter(|&c| self.conn_post(c).is_some_and(|p| p.port == Port::Neurons))
            .collect()
    }

    /// LIF ensembles without synapse groups into them whose inputs into neurons are all
    /// broadcast over the whole ensemble compute their currents in the kernel.
    fn plan_encoded_inline(&mut self) {
        let m = self.m;
        for (id, e) in m.ensembles.iter() {
            let obj = ObjRef::Ensemble(id);
            if !self.live.objects.contains(&obj) {
                continue;
            }
            let shared: Option<Vec<TokenStream>> = self
                .neuron_inputs(obj)
                .iter()
                .map(|&c| {
                    let src = self.reads[c].as_ref().expect("live connection");
                    let whole = self.conn_post(c).is_some_and(|p| p.select.is_none());
                    (whole && src.broadcast).then(|| src.at_lit(0))
                })
                .collect();
            if let (true, Some(shared), NeuronType::Lif { .. }) =
                (self.incoming_groups(obj).is_empty(), shared, e.neuron)
            {
                self.encoded_inline.insert(obj, shared);
            }
        }
    }

    /// What synapse group `g` delivers: its arrivals now, or its synapse's output.
    pub fn group_read(&self, g: usize) -> Place {
        let m = self.m;
        let gr = &m.synapse_groups[ir::Id::new(g)];
        let rows = m.neuron_count(gr.post);
        match self.b.synapse_groups[g].synapse {
            DiscreteSynapse::None => {
                let a = format_ident!("g{}_arr", g);
                Place::new(quote!(self.#a.now(self.steps)), 0, rows)
            }
            DiscreteSynapse::Lowpass { .. } => Place::field(&format_ident!("g{}_x", g), rows),
            DiscreteSynapse::Alpha { .. } => Place::field(&format_ident!("g{}_x2", g), rows),
        }
    }

    /// What the report counts of the plan: merged lowpass groups, broadcast rows, fused
    /// columns.
    pub fn count(&self, report: &mut super::Report) {
        report.lowpass_groups = self.lowpass.len();
        report.lowpass_filters = (0..self.m.connections.len())
            .filter(|&c| {
                self.live.connections[c] && matches!(self.b.connections[c].synapse, DiscreteSynapse::Lowpass { .. })
            })
            .count();
        for (c, _) in self.broadcast.iter().enumerate().filter(|(_, b)| **b) {
            report.broadcast_connections += 1;
            report.broadcast_rows_saved += self.b.connections[c].weights.rows - 1;
        }
        report.fused_columns = self.fused_columns.iter().map(|f| f.rows).sum();
    }
}

/// Whether every row of `w` is bit-identical to the first.
fn identical_rows(w: &Matrix) -> bool {
    (1..w.rows).all(|r| (0..w.cols).all(|j| w.at(r, j).to_bits() == w.at(0, j).to_bits()))
}

/// The field name of an input or output in `Inputs` / `Outputs`.
pub(super) fn io_field(m: &Model, id: ir::NodeId) -> String {
    ident_from(&m.nodes[id].path)
}
