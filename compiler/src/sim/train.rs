//! Offline training steps a model declares, run before code is emitted: their results
//! (learned decoders, tuned synapse weights) become part of the built model.

use super::io::{read_inputs, InputTable};
use super::Simulator;
use crate::diag::Diagnostic;
use crate::ir::{Model, TrainingKind};
use crate::nef::BuiltModel;
use crate::source::SourceMap;

/// Progress of a long training step: (step name, done, total).
pub type Progress<'p> = &'p mut dyn FnMut(&str, usize, usize);

pub fn run(
    model: &Model,
    built: &mut BuiltModel,
    sources: &mut SourceMap,
    progress: Progress,
) -> Result<(), Diagnostic> {
    for t in &model.trainings {
        match &t.kind {
            TrainingKind::Pes { dataset, learn, epochs } => {
                let ds = &model.datasets[*dataset];
                let mut table = read_inputs(model, &ds.path, sources)?;
                if let (None, Some(rate)) = (&table.times, ds.rate) {
                    table.times = Some((0..table.rows).map(|i| i as f64 / rate).collect());
                }
                let steps = steps_of(&table, model.dt);
                for epoch in 0..*epochs {
                    let mut sim = Simulator::<f64>::new(model, built);
                    for &c in learn {
                        sim.set_learning(c, true);
                    }
                    for k in 1..=steps as u64 {
                        feed(&mut sim, &table, k);
                        sim.step();
                    }
                    for &c in learn {
                        built.connections[c.index()].weights.data = sim.weights(c);
                    }
                    progress(&t.name, epoch + 1, *epochs);
                }
            }
            TrainingKind::NormaliseActivity { synapses, cue: _, target, window, step, iterations } => {
                let g = &model.synapse_groups[*synapses];
                let post = g.post;
                let steps = (window / model.dt).round() as usize;
                for it in 0..*iterations {
                    let mut sim = Simulator::<f64>::new(model, built);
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
                    // Too active: strengthen the inhibition leaving active neurons; too
                    // quiet: weaken it (never past zero, so it stays inhibitory).
                    let stronger = count as f64 > *target;
                    let weights = &mut built.synapse_weights[synapses.index()];
                    for (s, w) in g.synapses.iter().zip(weights.iter_mut()) {
                        if active[s.pre as usize] {
                            *w = if stronger { *w - step } else { (*w + step).min(0.0) };
                        }
                    }
                    progress(&t.name, it + 1, *iterations);
                }
            }
        }
    }
    Ok(())
}

/// Steps needed to play a table: one per row, or up to the step that starts at the last
/// row's time.
pub fn steps_of(table: &InputTable, dt: f64) -> usize {
    match &table.times {
        Some(ts) => ts.last().map_or(0, |&t| (t / dt).round() as usize + 1),
        None => table.rows,
    }
}

/// Set the inputs a table holds at step `k`.
pub fn feed<F: super::Real>(sim: &mut Simulator<'_, F>, table: &InputTable, k: u64) {
    let dt = sim.model.dt;
    if let Some(row) = table.row_at(k, dt) {
        let mut per_node: std::collections::BTreeMap<usize, Vec<f64>> = Default::default();
        for (&(node, ch), &v) in table.columns.iter().zip(row) {
            let size = sim.model.nodes[node].size_out;
            per_node.entry(node.index()).or_insert_with(|| vec![0.0; size])[ch] = v;
        }
        for (n, vals) in per_node {
            sim.set_input(crate::ir::Id::new(n), &vals);
        }
    }
}
