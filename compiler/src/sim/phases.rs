//! The phases of one step that touch each object: gather its inputs, compute it, send
//! its outputs on; then learning and probe recording.

use super::{Real, Simulator};
use crate::ir::{self, NodeKind, ObjRef, Port, ProbeWhat, Target};

impl<F: Real> Simulator<'_, F> {
    /// Sum what the object's incoming connections and synapse groups deliver into its
    /// input (ensembles: decoded input, then currents; populations: currents; nodes:
    /// input), in declaration order. Fields are borrowed one by one so nothing is copied.
    pub(super) fn gather(&mut self, obj: ObjRef) {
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

    pub(super) fn compute(&mut self, obj: ObjRef, t: f64, dt: F) {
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
                    // One sample every `stride` steps, the first at step 1; held between.
                    NodeKind::Filters { stride, .. } if (self.steps - 1).is_multiple_of(*stride as u64) => {
                        let dt = F::from_f64(self.model.dt * *stride as f64);
                        for (k, chain) in st.chains.iter_mut().enumerate() {
                            let mut v = st.input[k];
                            for f in chain.iter_mut() {
                                v = f.step(v, dt);
                            }
                            st.output[k] = v;
                        }
                    }
                    NodeKind::Filters { .. } => {}
                }
            }
        }
    }

    /// Compute `weighted = W · pre` for the object's outgoing connections and send its
    /// spikes into its synapse groups. The pre quantity is an ensemble's spikes as they
    /// are (decoded connections), or the selected output — passed through a function for
    /// connections from nodes — built in the connection's scratch.
    pub(super) fn emit(&mut self, obj: ObjRef) {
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

    pub(super) fn learn(&mut self) {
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

    pub(super) fn record(&mut self) {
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
