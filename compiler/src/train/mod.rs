//! Training: the offline steps a model declares (`train` items), run after the build and
//! before the back ends. Each kind reads the built model, may drive the reference
//! simulator, and writes its results (learned decoders, tuned synapse weights) back into
//! the [`BuiltModel`], which the simulator and the code generator then read like any other
//! built number.

mod normalise;
mod pes;

use crate::build::BuiltModel;
use crate::diag::{self, Diagnostics};
use crate::ir::{Graph, Model, TrainingKind};
use crate::source::SourceMap;

/// Progress of a long training step: (step name, done, total).
pub type Progress<'p> = &'p mut dyn FnMut(&str, usize, usize);

/// Run every training step of the model, in declaration order. Datasets are read into
/// `sources`, so errors (pushed into `diags`) can point into them.
pub fn run(
    model: &Model,
    graph: &Graph,
    built: &mut BuiltModel,
    sources: &mut SourceMap,
    progress: Progress,
    diags: &mut Diagnostics,
) -> diag::Result<()> {
    for t in &model.trainings {
        let mut report = |done: usize, total: usize| progress(&t.name, done, total);
        match &t.kind {
            TrainingKind::Pes { dataset, learn, epochs } => {
                let ds = &model.datasets[*dataset];
                pes::run(model, graph, built, sources, ds, learn, *epochs, &mut report).map_err(|d| diags.error(d))?
            }
            TrainingKind::NormaliseActivity { synapses, cue: _, target, window, step, iterations } => {
                let n = normalise::Normalise {
                    synapses: *synapses,
                    target: *target,
                    window: *window,
                    step: *step,
                    iterations: *iterations,
                };
                n.run(model, graph, built, &mut report)
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests;
