//! Training: the offline steps a model declares (`train` items), run after the build and
//! before the back ends. Each kind reads the built model, may drive the reference
//! simulator, and writes its results (learned decoders, tuned synapse weights) back into
//! the [`BuiltModel`], which the simulator and the code generator then read like any other
//! built number.

mod dataset;
mod decoders;
mod fit;
mod go_neuron;
mod network;
pub mod nmf;
mod normalise;
pub mod optimise;
mod pes;
mod primitives;
mod samples;
pub mod softdtw;

use crate::build::BuiltModel;
use crate::diag::{self, Diagnostics};
use crate::ir::{Graph, Model, TrainingKind};
use crate::source::SourceMap;

/// Progress of a long training step: (step name, done, total).
pub type Progress<'p> = &'p mut dyn FnMut(&str, usize, usize);

/// What a training step reports: a line per epoch or per fitted connection, and the
/// error each gives (PES: the rms of the error signal over an epoch; decoders: the fit's
/// worst rms error over the samples).
#[derive(Debug, Clone, PartialEq)]
pub struct Report {
    pub step: String,
    pub lines: Vec<String>,
    pub errors: Vec<f64>,
}

impl Report {
    fn new(step: &str) -> Report {
        Report { step: step.to_string(), lines: Vec::new(), errors: Vec::new() }
    }
}

/// Run every training step of the model, in declaration order. Datasets are read into
/// `sources`, so errors (pushed into `diags`) can point into them.
pub fn run(
    model: &Model,
    graph: &Graph,
    built: &mut BuiltModel,
    sources: &mut SourceMap,
    progress: Progress,
    diags: &mut Diagnostics,
) -> diag::Result<Vec<Report>> {
    let mut reports = Vec::new();
    for t in &model.trainings {
        let mut report = |done: usize, total: usize| progress(&t.name, done, total);
        let r = match &t.kind {
            TrainingKind::Pes { dataset, learn, epochs, window, decay } => {
                let p = pes::Pes {
                    name: &t.name,
                    dataset: &model.datasets[*dataset],
                    learn,
                    epochs: *epochs,
                    window: *window,
                    decay: *decay,
                };
                p.run(model, graph, built, sources, &mut report).map_err(|d| diags.error(d))?
            }
            TrainingKind::Decoders { dataset, learn, inputs, targets, activities, reg, every } => {
                let d = decoders::Decoders {
                    name: &t.name,
                    dataset: &model.datasets[*dataset],
                    learn,
                    inputs,
                    targets: *targets,
                    activities: *activities,
                    reg: *reg,
                    every: *every,
                };
                d.run(model, graph, built, sources, &mut report).map_err(|d| diags.error(d))?
            }
            TrainingKind::Fit { dataset, learn, inputs, every, method } => {
                let f = fit::Fit {
                    name: &t.name,
                    dataset: &model.datasets[*dataset],
                    learn,
                    inputs,
                    every: *every,
                    method,
                    span: t.span,
                };
                f.run(model, graph, built, sources, &mut report).map_err(|d| diags.error(d))?
            }
            TrainingKind::NormaliseActivity {
                synapses,
                cue,
                without,
                target,
                tolerance,
                window,
                episode,
                step,
                iterations,
                settle,
            } => {
                let n = normalise::Normalise {
                    name: &t.name,
                    synapses: *synapses,
                    cue: *cue,
                    without,
                    target: *target,
                    tolerance: *tolerance,
                    window: *window,
                    episode: *episode,
                    step: *step,
                    iterations: *iterations,
                    settle: *settle,
                    span: t.span,
                };
                n.run(model, graph, built, &mut report).map_err(|d| diags.error(d))?
            }
            TrainingKind::SelectGoNeuron { cue, duration, limit, silence } => {
                let s = go_neuron::SelectGo {
                    name: &t.name,
                    cue: *cue,
                    duration: *duration,
                    limit: *limit,
                    silence: *silence,
                    span: t.span,
                };
                s.run(model, graph, built, &mut report).map_err(|d| diags.error(d))?
            }
            TrainingKind::MotorPrimitives {
                cue,
                dataset,
                learn,
                targets,
                step,
                reg,
                calibrate,
                limit,
                silence,
                disinhibit,
            } => {
                let p = primitives::Primitives {
                    name: &t.name,
                    cue: *cue,
                    dataset: &model.datasets[*dataset],
                    learn,
                    targets: *targets,
                    step: *step,
                    reg: *reg,
                    calibrate: *calibrate,
                    limit: *limit,
                    silence: *silence,
                    disinhibit: *disinhibit,
                    span: t.span,
                };
                p.run(model, graph, built, sources, &mut report).map_err(|d| diags.error(d))?
            }
        };
        reports.push(r);
    }
    Ok(reports)
}

#[cfg(test)]
mod tests;
