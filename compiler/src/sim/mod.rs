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
mod phases;
mod state;

use crate::build::BuiltModel;
use crate::io::InputTable;
use crate::ir::{self, Graph, Model, NodeKind, ObjRef};
use filters::FilterState;
/// The precisions (f64, Nengo-exact; f32): the runtime's trait, so the simulator and
/// generated code share one libm-backed definition.
pub use snnc_runtime::Real;
use state::{ConnState, DelayLine, Filter, GroupState, Neurons, NodeState, Pes, ProbeState};

/// A synapse filter over a vector (spike trains, say), as the simulator runs it: what a
/// post object receives through that synapse, before Nengo's one-step delay.
pub struct SynapseFilter {
    filter: Filter<f64>,
    state: Vec<f64>,
    len: usize,
}

impl SynapseFilter {
    pub fn new(synapse: &crate::build::DiscreteSynapse, len: usize) -> SynapseFilter {
        let filter = Filter::new(synapse);
        SynapseFilter { state: vec![0.0; len * filter.states().max(1)], filter, len }
    }

    /// Advance by one step with input `u`; the filtered value.
    pub fn update(&mut self, u: &[f64]) -> &[f64] {
        if self.filter.states() == 0 {
            self.state.copy_from_slice(u);
        } else {
            self.filter.update(&mut self.state, u);
        }
        &self.state[self.state.len() - self.len..]
    }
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
    /// Probes record (off in training runs that read the state directly).
    recording: bool,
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
            recording: true,
        }
    }

    /// The same simulation without probe recording: a long training run that reads the
    /// spikes itself holds no probe data.
    pub fn without_probes(mut self) -> Self {
        self.recording = false;
        self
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

    /// Set the PES learning rate of a connection (a training schedule's rate); a
    /// `param` bound to the rate is overridden too.
    pub fn set_learning_rate(&mut self, c: ir::ConnectionId, rate: f64) {
        if let Some(p) = &mut self.conns[c.index()].pes {
            p.rate = rate;
            p.rate_param = None;
        }
    }

    /// The error a PES connection read in the last step.
    pub fn learning_error(&self, c: ir::ConnectionId) -> Vec<f64> {
        self.conns[c.index()].pes.as_ref().map_or_else(Vec::new, |p| p.error.iter().map(|e| e.to_f64()).collect())
    }

    /// The decoded input an ensemble was driven with in the last step (what it
    /// represents), before the encoders.
    pub fn ensemble_input(&self, e: ir::EnsembleId) -> Vec<f64> {
        self.ens_input[e.index()].iter().map(|x| x.to_f64()).collect()
    }

    /// A node's output after the last step.
    pub fn node_output(&self, n: ir::NodeId) -> Vec<f64> {
        self.nodes[n.index()].output.iter().map(|x| x.to_f64()).collect()
    }

    /// Current weights of a connection (`rows × cols`, row-major).
    pub fn weights(&self, c: ir::ConnectionId) -> Vec<f64> {
        self.conns[c.index()].weights.iter().map(|w| w.to_f64()).collect()
    }

    /// The first ensemble or population neuron whose state is NaN or infinite, as the
    /// object's path and the neuron's index: an input far out of range drove it there,
    /// silently when nothing probes it.
    pub fn non_finite_neuron(&self) -> Option<(&'m str, usize)> {
        let ens = self.model.ensembles.values().map(|e| e.path.as_str()).zip(&self.ens);
        let pops = self.model.populations.values().map(|p| p.path.as_str()).zip(&self.pops);
        ens.chain(pops).find_map(|(path, n)| n.first_non_finite().map(|i| (path, i)))
    }

    /// Recorded probe data, `steps × size`, row-major.
    pub fn probe_data(&self, i: usize) -> &[f64] {
        &self.probes[i].data
    }

    /// Hand over the probe data recorded since the last call (per probe, `steps × size`,
    /// row-major) and start afresh: a long run streams it out in bounded memory.
    pub fn take_probe_data(&mut self) -> Vec<Vec<f64>> {
        self.probes.iter_mut().map(|p| std::mem::take(&mut p.data)).collect()
    }

    /// Replace a connection's weights (`rows × cols`, row-major), as training does
    /// between runs of one simulation.
    pub fn set_weights(&mut self, c: ir::ConnectionId, weights: &[f64]) {
        for (w, &v) in self.conns[c.index()].weights.iter_mut().zip(weights) {
            *w = F::from_f64(v);
        }
    }

    /// Replace a population's constant input currents, as a training step probes how its
    /// neurons respond to an extra current.
    pub fn set_population_bias(&mut self, p: ir::PopulationId, bias: &[f64]) {
        for (b, &v) in self.pops[p.index()].bias.iter_mut().zip(bias) {
            *b = F::from_f64(v);
        }
    }

    /// Replace the weights of a synapse rule (in the rule's synapse order), as activity
    /// normalisation does while the activity runs on.
    pub fn set_synapse_weights(&mut self, g: ir::SynapseGroupId, weights: &[f64]) {
        let state = &mut self.groups[g.index()];
        let mut next = vec![0usize; state.fanout.len()];
        for (s, &w) in self.model.synapse_groups[g].synapses.iter().zip(weights) {
            let k = &mut next[s.pre as usize];
            state.fanout[s.pre as usize][*k].1 = F::from_f64(w);
            *k += 1;
        }
    }

    /// Call `f` with the index of every neuron of `obj` that spiked in the last step
    /// (without the allocation of [`Simulator::spikes`]).
    pub fn for_each_spike(&self, obj: ObjRef, mut f: impl FnMut(usize)) {
        let n = match obj {
            ObjRef::Ensemble(id) => &self.ens[id.index()],
            ObjRef::Population(id) => &self.pops[id.index()],
            ObjRef::Node(_) => return,
        };
        for (i, x) in n.out.iter().enumerate() {
            if *x > F::ZERO {
                f(i);
            }
        }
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
        if self.recording {
            self.record();
        }
    }
}

#[cfg(test)]
mod tests;
