//! Activity normalisation (seed 002): run the network in windows and adjust the weights
//! of a synapse group until its post population fires the target number of spikes per
//! window.

use crate::build::BuiltModel;
use crate::ir::{Graph, Model, SynapseGroupId};
use crate::sim::Simulator;

pub struct Normalise {
    pub synapses: SynapseGroupId,
    /// Spikes of the post population per window.
    pub target: f64,
    /// Window length in seconds.
    pub window: f64,
    /// Weight change per iteration.
    pub step: f64,
    pub iterations: usize,
}

impl Normalise {
    pub fn run(&self, model: &Model, graph: &Graph, built: &mut BuiltModel, progress: &mut dyn FnMut(usize, usize)) {
        let g = &model.synapse_groups[self.synapses];
        let post = g.post;
        let steps = (self.window / model.dt).round() as usize;
        for it in 0..self.iterations {
            let mut sim = Simulator::<f64>::new(model, graph, built);
            let n_pre = model.neuron_count(g.pre);
            let mut active = vec![false; n_pre];
            let mut count = 0usize;
            for _ in 0..steps {
                sim.step();
                count += sim.spikes(post).iter().filter(|&&s| s > 0.0).count();
                for (a, s) in active.iter_mut().zip(sim.spikes(g.pre)) {
                    *a |= s > 0.0;
                }
            }
            // Too active: strengthen the inhibition leaving active neurons; too quiet:
            // weaken it (never past zero, so it stays inhibitory).
            let stronger = count as f64 > self.target;
            let weights = &mut built.synapse_groups[self.synapses.index()].weights;
            for (s, w) in g.synapses.iter().zip(weights.iter_mut()) {
                if active[s.pre as usize] {
                    *w = if stronger { *w - self.step } else { (*w + self.step).min(0.0) };
                }
            }
            progress(it + 1, self.iterations);
        }
    }
}
