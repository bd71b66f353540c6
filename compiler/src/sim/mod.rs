//! The reference simulator: Nengo 4.1's step loop over a built model, written to be
//! obviously correct rather than fast. It is the oracle the generated code is tested
//! against, and in `f64` it reproduces Nengo's numbers.
//!
//! One step (`t = k·dt`, the first step is `t = dt`), in Nengo's order:
//! 1. PES: `weights += delta` of the previous step.
//! 2. Objects in dependency order (only connections without synapse and delay constrain
//!    the order): gather inputs, run neurons or node functions, then compute each
//!    outgoing connection's `weighted = W · pre`. An input reads, for a connection with
//!    a synapse, the synapse output of the *previous* step (Nengo's one-step delay), or
//!    with `delay = D` steps, the output of D steps before that; without a synapse,
//!    this step's `weighted`.
//! 3. Learning: `delta = outer(−κ·dt/n · error, â)`, reading the error as delivered this
//!    step and the pre activities â filtered *including* this step's spikes (Nengo runs
//!    the PES pre synapse in "set" mode).
//! 4. Updates: every synapse `x ← a·x + b·weighted` (zero-order hold: a = e^(−dt/τ),
//!    b = −expm1(−dt/τ)), delay lines, PES activity filters.
//! 5. Probes record (a probe with a synapse records its filter's previous output, as in
//!    Nengo).
//!
//! Connections into an ensemble's `.neurons` are scaled by the post neurons' gains, as in
//! Nengo. LIF neurons step exactly as Nengo's `LIF.step` (sub-step refractory period and
//! spike-time interpolation); initial voltages come from the build.

pub mod filters;

use crate::build::{BuiltModel, DiscreteSynapse};
use crate::io::InputTable;
use crate::ir::{self, Graph, Model, NeuronType, NodeKind, ObjRef, Port, ProbeWhat, Target};
use filters::FilterState;
/// The precisions (f64, Nengo-exact; f32): the runtime's trait, so the simulator and
/// generated code share one libm-backed definition.
pub use snnc_runtime::Real;

/// A discretised synapse in the simulator's precision.
#[derive(Debug, Clone, Copy)]
enum Filter<F: Real> {
    None,
    /// `x ← a·x + b·u`, output x.
    Lowpass {
        a: F,
        b: F,
    },
    /// `x ← A·x + B·u`, output x₂.
    Alpha {
        a: [[F; 2]; 2],
        b: [F; 2],
    },
}

impl<F: Real> Filter<F> {
    fn new(s: &DiscreteSynapse) -> Filter<F> {
        match *s {
            DiscreteSynapse::None => Filter::None,
            DiscreteSynapse::Lowpass { a, b } => Filter::Lowpass { a: F::from_f64(a), b: F::from_f64(b) },
            DiscreteSynapse::Alpha { a, b } => {
                Filter::Alpha { a: a.map(|row| row.map(F::from_f64)), b: b.map(F::from_f64) }
            }
        }
    }

    fn states(&self) -> usize {
        match self {
            Filter::None => 0,
            Filter::Lowpass { .. } => 1,
            Filter::Alpha { .. } => 2,
        }
    }

    /// Advance `x` (`states × len`) with input `u`; the output is the last state row.
    fn update(&self, x: &mut [F], u: &[F]) {
        let n = u.len();
        match *self {
            Filter::None => {}
            Filter::Lowpass { a, b } => {
                for i in 0..n {
                    x[i] = a * x[i] + b * u[i];
                }
            }
            Filter::Alpha { a, b } => {
                for i in 0..n {
                    let (x1, x2) = (x[i], x[n + i]);
                    x[i] = a[0][0] * x1 + a[0][1] * x2 + b[0] * u[i];
                    x[n + i] = a[1][0] * x1 + a[1][1] * x2 + b[1] * u[i];
                }
            }
        }
    }
}

/// State of one set of neurons (an ensemble's or a population's).
struct Neurons<F: Real> {
    kind: NeuronType,
    bias: Vec<F>,
    current: Vec<F>,
    voltage: Vec<F>,
    refractory: Vec<F>,
    out: Vec<F>,
}

impl<F: Real> Neurons<F> {
    fn new(kind: NeuronType, bias: &[f64], v0: &[f64]) -> Neurons<F> {
        let n = bias.len();
        Neurons {
            kind,
            bias: bias.iter().map(|&b| F::from_f64(b)).collect(),
            current: vec![F::ZERO; n],
            voltage: v0.iter().map(|&v| F::from_f64(v)).collect(),
            refractory: vec![F::ZERO; n],
            out: vec![F::ZERO; n],
        }
    }

    /// One step of the neuron model on `current`.
    fn step(&mut self, dt: F) {
        match self.kind {
            NeuronType::Lif { tau_rc, tau_ref, min_voltage, amplitude } => {
                let (tau_rc, tau_ref) = (F::from_f64(tau_rc), F::from_f64(tau_ref));
                let (vmin, spike) = (F::from_f64(min_voltage), F::from_f64(amplitude) / dt);
                for i in 0..self.current.len() {
                    let j = self.current[i];
                    let mut v = self.voltage[i];
                    let r = self.refractory[i] - dt;
                    let mut delta = dt - r;
                    if delta < F::ZERO {
                        delta = F::ZERO;
                    }
                    if delta > dt {
                        delta = dt;
                    }
                    v -= (j - v) * (-delta / tau_rc).expm1();
                    if v > F::ONE {
                        self.out[i] = spike;
                        let t_spike = dt + tau_rc * (-(v - F::ONE) / (j - F::ONE)).log1p();
                        self.voltage[i] = F::ZERO;
                        self.refractory[i] = tau_ref + t_spike;
                    } else {
                        self.out[i] = F::ZERO;
                        if v < vmin {
                            v = vmin;
                        }
                        self.voltage[i] = v;
                        self.refractory[i] = r;
                    }
                }
            }
            NeuronType::LifRate { tau_rc, tau_ref, amplitude } => {
                for i in 0..self.current.len() {
                    let j = self.current[i] - F::ONE;
                    self.out[i] = if j > F::ZERO {
                        F::from_f64(amplitude) / (F::from_f64(tau_ref) + F::from_f64(tau_rc) * (F::ONE / j).log1p())
                    } else {
                        F::ZERO
                    };
                }
            }
            NeuronType::Relu { amplitude } => {
                for i in 0..self.current.len() {
                    let j = self.current[i];
                    self.out[i] = if j > F::ZERO { F::from_f64(amplitude) * j } else { F::ZERO };
                }
            }
        }
    }
}

struct NodeState<F: Real> {
    input: Vec<F>,
    output: Vec<F>,
    /// One filter chain per channel (filter nodes).
    chains: Vec<Vec<FilterState<F>>>,
}

/// A delay line of `slots` vectors: reading gives what was written `slots` writes ago.
struct DelayLine<F: Real> {
    data: Vec<F>,
    len: usize,
    head: usize,
    slots: usize,
}

impl<F: Real> DelayLine<F> {
    fn new(slots: usize, len: usize) -> DelayLine<F> {
        DelayLine { data: vec![F::ZERO; slots * len], len, head: 0, slots }
    }
    fn read(&self) -> &[F] {
        &self.data[self.head * self.len..(self.head + 1) * self.len]
    }
    fn write(&mut self, v: &[F]) {
        self.data[self.head * self.len..(self.head + 1) * self.len].copy_from_slice(v);
        self.head = (self.head + 1) % self.slots;
    }
}

struct Pes<F: Real> {
    rate: f64,
    rate_param: Option<ir::ParamId>,
    enabled: bool,
    delta: Vec<F>,
    /// Pre activities filtered by the pre synapse (state of `filter`).
    acts: Vec<F>,
    filter: Filter<F>,
    error: Vec<F>,
}

struct ConnState<F: Real> {
    weights: Vec<F>,
    rows: usize,
    cols: usize,
    weighted: Vec<F>,
    filter: Filter<F>,
    state: Vec<F>,
    /// `None` without delay and synapse: post reads `weighted` in the same step.
    line: Option<DelayLine<F>>,
    pes: Option<Pes<F>>,
    /// Scratch for the pre quantity when it is not an ensemble's spikes as they are.
    pre: Vec<F>,
}

impl<F: Real> ConnState<F> {
    /// What the connection delivers to its post object this step.
    fn output(&self) -> &[F] {
        match &self.line {
            None => &self.weighted,
            Some(l) => l.read(),
        }
    }
}

impl<F: Real> GroupState<F> {
    /// The arrivals row of step `steps` (spikes sent `delay` steps before).
    fn arrivals_now(&self, steps: u64) -> &[F] {
        let now = steps as usize % (self.arrivals.len() / self.rows);
        &self.arrivals[now * self.rows..(now + 1) * self.rows]
    }

    /// What the group delivers this step: without a synapse, what arrives now; with one,
    /// the filter's previous output.
    fn output(&self, steps: u64) -> &[F] {
        match &self.line {
            None => self.arrivals_now(steps),
            Some(l) => l.read(),
        }
    }
}

struct GroupState<F: Real> {
    /// Outgoing synapses of each pre neuron: (post, weight, delay).
    fanout: Vec<Vec<(u32, F, u32)>>,
    /// Arrivals per future step (`max delay + 1` rows of post size).
    arrivals: Vec<F>,
    rows: usize,
    weighted: Vec<F>,
    filter: Filter<F>,
    state: Vec<F>,
    line: Option<DelayLine<F>>,
}

struct ProbeState<F: Real> {
    decoders: Option<Vec<F>>,
    filter: Filter<F>,
    state: Vec<F>,
    value: Vec<F>,
    data: Vec<f64>,
}

pub struct Simulator<'m, F: Real> {
    pub model: &'m Model,
    dt: F,
    steps: u64,
    params: Vec<f64>,
    ens: Vec<Neurons<F>>,
    pops: Vec<Neurons<F>>,
    nodes: Vec<NodeState<F>>,
    conns: Vec<ConnState<F>>,
    groups: Vec<GroupState<F>>,
    probes: Vec<ProbeState<F>>,
    /// Step order and adjacency, from validation.
    graph: &'m Graph,
    /// Decoded input of each ensemble (scratch, refilled every step).
    ens_input: Vec<Vec<F>>,
    /// Scaled encoders (n × d) and gains of each ensemble.
    enc: Vec<Vec<F>>,
    gain: Vec<Vec<F>>,
}

impl<'m, F: Real> Simulator<'m, F> {
    pub fn new(model: &'m Model, graph: &'m Graph, built: &BuiltModel) -> Simulator<'m, F> {
        let dt = model.dt;
        let ens: Vec<Neurons<F>> = model
            .ensembles
            .values()
            .zip(&built.ensembles)
            .map(|(e, b)| Neurons::new(e.neuron, &b.bias, &b.initial_voltage))
            .collect();
        let pops = model
            .populations
            .values()
            .zip(&built.populations)
            .map(|(p, b)| Neurons::new(p.neuron, &p.bias, &b.initial_voltage))
            .collect();
        let nodes = model
            .nodes
            .values()
            .zip(&built.nodes)
            .map(|(n, b)| NodeState {
                input: vec![F::ZERO; n.size_in],
                output: vec![F::ZERO; n.size_out],
                chains: match &n.kind {
                    NodeKind::Filters { .. } => {
                        (0..n.size_in).map(|_| b.filters.iter().map(FilterState::new).collect()).collect()
                    }
                    _ => Vec::new(),
                },
            })
            .collect();
        let conns = model
            .connections
            .values()
            .zip(&built.connections)
            .map(|(c, b)| {
                let rows = b.weights.rows;
                let filter = Filter::new(&b.synapse);
                let line = if ir::graph::is_instant(c) {
                    None
                } else if filter.states() == 0 {
                    Some(DelayLine::new(c.delay_steps, rows))
                } else {
                    Some(DelayLine::new(c.delay_steps + 1, rows))
                };
                let pes = c.learning.as_ref().map(|l| {
                    let n = b.weights.cols;
                    let f = Filter::new(b.pes_synapse.as_ref().expect("a learned connection's PES filter"));
                    Pes {
                        rate: l.rate,
                        rate_param: l.rate_param,
                        enabled: l.online,
                        delta: vec![F::ZERO; rows * n],
                        acts: vec![F::ZERO; n * f.states().max(1)],
                        filter: f,
                        error: vec![F::ZERO; rows],
                    }
                });
                ConnState {
                    weights: b.weights.data.iter().map(|&w| F::from_f64(w)).collect(),
                    rows,
                    cols: b.weights.cols,
                    weighted: vec![F::ZERO; rows],
                    state: vec![F::ZERO; rows * filter.states()],
                    filter,
                    line,
                    pes,
                    pre: Vec::new(),
                }
            })
            .collect();
        let groups = model
            .synapse_groups
            .values()
            .zip(&built.synapse_groups)
            .map(|(g, b)| {
                let n_pre = model.neuron_count(g.pre);
                let rows = model.neuron_count(g.post);
                let mut fanout = vec![Vec::new(); n_pre];
                let mut max_delay = 0;
                for (s, &w) in g.synapses.iter().zip(&b.weights) {
                    fanout[s.pre as usize].push((s.post, F::from_f64(w), s.delay_steps));
                    max_delay = max_delay.max(s.delay_steps as usize);
                }
                let filter = Filter::new(&b.synapse);
                let line = if filter.states() == 0 { None } else { Some(DelayLine::new(1, rows)) };
                GroupState {
                    fanout,
                    arrivals: vec![F::ZERO; (max_delay + 1) * rows],
                    rows,
                    weighted: vec![F::ZERO; rows],
                    state: vec![F::ZERO; rows * filter.states()],
                    filter,
                    line,
                }
            })
            .collect();
        let probes = model
            .probes
            .iter()
            .zip(&built.probes)
            .map(|(p, b)| {
                let filter = Filter::new(&b.synapse);
                ProbeState {
                    decoders: b.decoders.as_ref().map(|m| m.data.iter().map(|&w| F::from_f64(w)).collect()),
                    state: vec![F::ZERO; p.size * filter.states()],
                    filter,
                    value: vec![F::ZERO; p.size],
                    data: Vec::new(),
                }
            })
            .collect();
        Simulator {
            model,
            dt: F::from_f64(dt),
            steps: 0,
            params: model.params.values().map(|p| p.default).collect(),
            ens,
            pops,
            nodes,
            conns,
            groups,
            probes,
            graph,
            ens_input: model.ensembles.values().map(|e| vec![F::ZERO; e.dims]).collect(),
            enc: built
                .ensembles
                .iter()
                .map(|b| b.scaled_encoders.data.iter().map(|&x| F::from_f64(x)).collect())
                .collect(),
            gain: built.ensembles.iter().map(|b| b.gain.iter().map(|&x| F::from_f64(x)).collect()).collect(),
        }
    }

    pub fn time(&self) -> f64 {
        self.steps as f64 * self.model.dt
    }

    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Set a model input's channels for the coming steps.
    pub fn set_input(&mut self, node: ir::NodeId, values: &[f64]) {
        for (o, v) in self.nodes[node.index()].output.iter_mut().zip(values) {
            *o = F::from_f64(*v);
        }
    }

    /// Set the inputs a table holds at step `k` (1-based), as `replay` does.
    pub fn feed(&mut self, table: &InputTable, k: u64) {
        let Some(row) = table.row_at(k, self.model.dt) else { return };
        let mut per_node: std::collections::BTreeMap<usize, Vec<f64>> = Default::default();
        for (&(node, ch), &v) in table.columns.iter().zip(row) {
            let size = self.model.nodes[node].size_out;
            per_node.entry(node.index()).or_insert_with(|| vec![0.0; size])[ch] = v;
        }
        for (n, vals) in per_node {
            self.set_input(ir::Id::new(n), &vals);
        }
    }

    /// Set a parameter, limited to its declared range (NaN is ignored), as generated
    /// crates do.
    pub fn set_param(&mut self, p: ir::ParamId, value: f64) {
        if value.is_nan() {
            return;
        }
        let decl = &self.model.params[p];
        let v = value.max(decl.min.unwrap_or(f64::NEG_INFINITY)).min(decl.max.unwrap_or(f64::INFINITY));
        self.params[p.index()] = v;
    }

    /// Turn PES learning of a connection on or off (offline training turns it on).
    pub fn set_learning(&mut self, c: ir::ConnectionId, on: bool) {
        if let Some(p) = &mut self.conns[c.index()].pes {
            p.enabled = on;
        }
    }

    /// Current weights of a connection (`rows × cols`, row-major).
    pub fn weights(&self, c: ir::ConnectionId) -> Vec<f64> {
        self.conns[c.index()].weights.iter().map(|w| w.to_f64()).collect()
    }

    /// Recorded probe data, `steps × size`, row-major.
    pub fn probe_data(&self, i: usize) -> &[f64] {
        &self.probes[i].data
    }

    pub fn spikes(&self, obj: ObjRef) -> Vec<f64> {
        let n = match obj {
            ObjRef::Ensemble(id) => &self.ens[id.index()],
            ObjRef::Population(id) => &self.pops[id.index()],
            ObjRef::Node(_) => return Vec::new(),
        };
        n.out.iter().map(|x| x.to_f64()).collect()
    }

    pub fn step(&mut self) {
        self.steps += 1;
        let t = self.time();
        let dt = self.dt;
        // 1. PES deltas of the previous step.
        for c in &mut self.conns {
            if let Some(p) = &c.pes {
                for (w, d) in c.weights.iter_mut().zip(&p.delta) {
                    *w += *d;
                }
            }
        }
        // 2. Objects in dependency order.
        let graph = self.graph;
        for &obj in &graph.order {
            self.gather(obj);
            self.compute(obj, t, dt);
            self.emit(obj);
        }
        // 3. Learning.
        self.learn();
        // 4. Synapse and delay updates.
        for c in &mut self.conns {
            if let Some(line) = &mut c.line {
                if c.filter.states() == 0 {
                    line.write(&c.weighted);
                } else {
                    c.filter.update(&mut c.state, &c.weighted);
                    let out = &c.state[c.state.len() - c.rows..];
                    line.write(out);
                }
            }
        }
        // Arrivals of this step are used up only now, after every object has read them.
        for g in &mut self.groups {
            let now = self.steps as usize % (g.arrivals.len() / g.rows);
            let row = &mut g.arrivals[now * g.rows..(now + 1) * g.rows];
            g.weighted.copy_from_slice(row);
            row.iter_mut().for_each(|x| *x = F::ZERO);
            if let Some(line) = &mut g.line {
                g.filter.update(&mut g.state, &g.weighted);
                line.write(&g.state[g.state.len() - g.rows..]);
            }
        }
        // 5. Probes.
        self.record();
    }

    /// Sum what the object's incoming connections and synapse groups deliver into its
    /// input (ensembles: decoded input, then currents; populations: currents; nodes:
    /// input), in declaration order. Fields are borrowed one by one so nothing is copied.
    fn gather(&mut self, obj: ObjRef) {
        let graph = self.graph;
        let conns = graph.incoming(obj);
        let groups = graph.incoming_groups(obj);
        let model = self.model;
        let post_of = |c: ir::ConnectionId| match &model.connections[c].post {
            Target::Object(e) => Some(e),
            Target::Learning { .. } => None,
        };
        match obj {
            ObjRef::Ensemble(id) => {
                let i = id.index();
                let d = model.ensembles[id].dims;
                let input = &mut self.ens_input[i];
                input.iter_mut().for_each(|x| *x = F::ZERO);
                for &c in conns {
                    if let Some(post) = post_of(c).filter(|p| p.port == Port::Value) {
                        add_selected(input, &post.select, self.conns[c.index()].output());
                    }
                }
                let enc = &self.enc[i];
                let ens = &mut self.ens[i];
                for (k, cur) in ens.current.iter_mut().enumerate() {
                    let mut dot = F::ZERO;
                    for j in 0..d {
                        dot += enc[k * d + j] * input[j];
                    }
                    *cur = ens.bias[k] + dot;
                }
                // Explicit synapse weights are currents: not scaled by gain.
                for &g in groups {
                    for (c, x) in ens.current.iter_mut().zip(self.groups[g.index()].output(self.steps)) {
                        *c += *x;
                    }
                }
                let gain = &self.gain[i];
                for &c in conns {
                    let Some(post) = post_of(c).filter(|p| p.port == Port::Neurons) else { continue };
                    let v = self.conns[c.index()].output();
                    match &post.select {
                        None => ens.current.iter_mut().zip(gain).zip(v).for_each(|((j, g), x)| *j += *g * *x),
                        Some(sel) => sel.iter().zip(v).for_each(|(&k, x)| ens.current[k] += gain[k] * *x),
                    }
                }
            }
            ObjRef::Population(id) => {
                let pop = &mut self.pops[id.index()];
                pop.current.copy_from_slice(&pop.bias);
                for &c in conns {
                    if let Some(post) = post_of(c) {
                        add_selected(&mut pop.current, &post.select, self.conns[c.index()].output());
                    }
                }
                for &g in groups {
                    for (c, x) in pop.current.iter_mut().zip(self.groups[g.index()].output(self.steps)) {
                        *c += *x;
                    }
                }
            }
            ObjRef::Node(id) => {
                if matches!(model.nodes[id].kind, NodeKind::Input { .. }) {
                    return;
                }
                let input = &mut self.nodes[id.index()].input;
                input.iter_mut().for_each(|x| *x = F::ZERO);
                for &c in conns {
                    if let Some(post) = post_of(c) {
                        add_selected(input, &post.select, self.conns[c.index()].output());
                    }
                }
            }
        }
    }

    fn compute(&mut self, obj: ObjRef, t: f64, dt: F) {
        match obj {
            ObjRef::Ensemble(id) => self.ens[id.index()].step(dt),
            ObjRef::Population(id) => self.pops[id.index()].step(dt),
            ObjRef::Node(id) => {
                let node = &self.model.nodes[id];
                let st = &mut self.nodes[id.index()];
                match &node.kind {
                    NodeKind::Input { .. } => {}
                    NodeKind::Output { .. } | NodeKind::Passthrough => st.output.copy_from_slice(&st.input),
                    NodeKind::Function { function } => {
                        let x: Vec<f64> = st.input.iter().map(|v| v.to_f64()).collect();
                        for (o, e) in st.output.iter_mut().zip(&function.outputs) {
                            *o = F::from_f64(e.eval(t, &x, &self.params));
                        }
                    }
                    NodeKind::Filters { .. } => {
                        for (k, chain) in st.chains.iter_mut().enumerate() {
                            let mut v = st.input[k];
                            for f in chain.iter_mut() {
                                v = f.step(v, dt);
                            }
                            st.output[k] = v;
                        }
                    }
                }
            }
        }
    }

    /// Compute `weighted = W · pre` for the object's outgoing connections and send its
    /// spikes into its synapse groups. The pre quantity is an ensemble's spikes as they
    /// are (decoded connections), or the selected output — passed through a function for
    /// connections from nodes — built in the connection's scratch.
    fn emit(&mut self, obj: ObjRef) {
        let graph = self.graph;
        let full: &[F] = match obj {
            ObjRef::Ensemble(id) => &self.ens[id.index()].out,
            ObjRef::Population(id) => &self.pops[id.index()].out,
            ObjRef::Node(id) => &self.nodes[id.index()].output,
        };
        for &c in graph.outgoing(obj) {
            let conn = &self.model.connections[c];
            let s = &mut self.conns[c.index()];
            let decoded = matches!(obj, ObjRef::Ensemble(_)) && conn.pre.port == Port::Value;
            if !decoded {
                s.pre.clear();
                match &conn.pre.select {
                    None => s.pre.extend_from_slice(full),
                    Some(sel) => s.pre.extend(sel.iter().map(|&i| full[i])),
                }
                // A function of a node's output, computed directly (nothing to decode).
                if let Some(f) = &conn.function {
                    let xf: Vec<f64> = s.pre.iter().map(|v| v.to_f64()).collect();
                    s.pre.clear();
                    s.pre.extend(f.outputs.iter().map(|e| F::from_f64(e.eval(0.0, &xf, &self.params))));
                }
            }
            let x: &[F] = if decoded { full } else { &s.pre };
            let gain = conn.gain_param.map(|p| F::from_f64(self.params[p.index()]));
            for r in 0..s.rows {
                let row = &s.weights[r * s.cols..(r + 1) * s.cols];
                let mut acc = F::ZERO;
                for (w, v) in row.iter().zip(x) {
                    acc += *w * *v;
                }
                s.weighted[r] = match gain {
                    Some(g) => g * acc,
                    None => acc,
                };
            }
        }
        for &g in graph.outgoing_groups(obj) {
            let st = &mut self.groups[g.index()];
            let slots = st.arrivals.len() / st.rows;
            let now = (self.steps as usize) % slots;
            for (i, s) in full.iter().enumerate() {
                if *s == F::ZERO {
                    continue;
                }
                for &(post, w, d) in &st.fanout[i] {
                    let slot = (now + d as usize) % slots;
                    st.arrivals[slot * st.rows + post as usize] += w * *s;
                }
            }
        }
    }

    fn learn(&mut self) {
        for c in 0..self.conns.len() {
            let Some(mut p) = self.conns[c].pes.take() else { continue };
            // The error as delivered this step, summed over the error connections.
            p.error.iter_mut().for_each(|e| *e = F::ZERO);
            for &e in self.graph.errors(ir::Id::new(c)) {
                for (a, b) in p.error.iter_mut().zip(self.conns[e.index()].output()) {
                    *a += *b;
                }
            }
            let ObjRef::Ensemble(pre) = self.model.connections[ir::Id::new(c)].pre.obj else {
                self.conns[c].pes = Some(p);
                continue;
            };
            let spikes = &self.ens[pre.index()].out;
            let s = &mut self.conns[c];
            let cols = s.cols;
            let rate = p.rate_param.map_or(p.rate, |id| self.params[id.index()]);
            // â includes this step's spikes: Nengo builds the pre synapse of PES in "set"
            // mode, so it runs before SimPES reads it (unlike connection synapses).
            if p.filter.states() > 0 {
                p.filter.update(&mut p.acts, spikes);
            }
            let acts: &[F] = if p.filter.states() == 0 { spikes } else { &p.acts[p.acts.len() - cols..] };
            if p.enabled {
                let alpha = F::from_f64(-rate * self.model.dt / cols as f64);
                for r in 0..s.rows {
                    let ae = alpha * p.error[r];
                    for (d, a) in p.delta[r * cols..(r + 1) * cols].iter_mut().zip(acts) {
                        *d = ae * *a;
                    }
                }
            } else {
                p.delta.iter_mut().for_each(|d| *d = F::ZERO);
            }
            s.pes = Some(p);
        }
    }

    fn record(&mut self) {
        for (i, p) in self.model.probes.iter().enumerate() {
            let raw: Vec<F> = match (p.obj, p.what) {
                (ObjRef::Ensemble(id), ProbeWhat::Value) => {
                    let d = self.probes[i].decoders.as_ref().expect("decoded probe has decoders");
                    let s = &self.ens[id.index()].out;
                    let n = s.len();
                    (0..p.size)
                        .map(|r| {
                            let mut acc = F::ZERO;
                            for k in 0..n {
                                acc += d[r * n + k] * s[k];
                            }
                            acc
                        })
                        .collect()
                }
                (obj, what) => {
                    let full: Vec<F> = match (obj, what) {
                        (ObjRef::Node(id), _) => self.nodes[id.index()].output.clone(),
                        (ObjRef::Ensemble(id), ProbeWhat::Voltage) => self.ens[id.index()].voltage.clone(),
                        (ObjRef::Population(id), ProbeWhat::Voltage) => self.pops[id.index()].voltage.clone(),
                        (ObjRef::Ensemble(id), _) => self.ens[id.index()].out.clone(),
                        (ObjRef::Population(id), _) => self.pops[id.index()].out.clone(),
                    };
                    match &p.select {
                        None => full,
                        Some(sel) => sel.iter().map(|&k| full[k]).collect(),
                    }
                }
            };
            let st = &mut self.probes[i];
            if st.filter.states() == 0 {
                st.value = raw;
            } else {
                // Nengo copies the filter's previous output, then updates the filter.
                let n = p.size;
                st.value.copy_from_slice(&st.state[st.state.len() - n..]);
                st.filter.update(&mut st.state, &raw);
            }
            st.data.extend(st.value.iter().map(|v| v.to_f64()));
        }
    }
}

fn add_selected<F: Real>(into: &mut [F], select: &Option<Vec<usize>>, v: &[F]) {
    match select {
        None => into.iter_mut().zip(v).for_each(|(a, b)| *a += *b),
        Some(sel) => sel.iter().zip(v).for_each(|(&k, b)| into[k] += *b),
    }
}

#[cfg(test)]
mod tests;
