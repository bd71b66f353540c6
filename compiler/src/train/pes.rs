//! PES over a recorded dataset: replay it into the model's inputs (columns matched by
//! name) with learning on, epoch after epoch, and keep the learned weights.

use crate::build::BuiltModel;
use crate::diag::Diagnostic;
use crate::io::read_inputs;
use crate::ir::{ConnectionId, Dataset, Graph, Model};
use crate::sim::Simulator;
use crate::source::SourceMap;

#[allow(clippy::too_many_arguments)]
pub fn run(
    model: &Model,
    graph: &Graph,
    built: &mut BuiltModel,
    sources: &mut SourceMap,
    ds: &Dataset,
    learn: &[ConnectionId],
    epochs: usize,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<(), Diagnostic> {
    let mut table = read_inputs(model, &ds.path, sources)?;
    if let (None, Some(rate)) = (&table.times, ds.rate) {
        table.times = Some((0..table.rows).map(|i| i as f64 / rate).collect());
    }
    let steps = table.steps(model.dt);
    for epoch in 0..epochs {
        let mut sim = Simulator::<f64>::new(model, graph, built);
        for &c in learn {
            sim.set_learning(c, true);
        }
        for k in 1..=steps as u64 {
            sim.feed(&table, k);
            sim.step();
        }
        for &c in learn {
            built.connections[c.index()].weights.data = sim.weights(c);
        }
        progress(epoch + 1, epochs);
    }
    Ok(())
}
