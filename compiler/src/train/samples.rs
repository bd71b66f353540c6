//! Recorded samples of a dataset replay: the outputs of some nodes, and the dataset's
//! target columns of the same rows, every `every` steps (only steps with a dataset row:
//! none before its first `t`).

use super::dataset::Dataset;
use crate::build::BuiltModel;
use crate::diag::Diagnostic;
use crate::ir::{Graph, Model, NodeId};
use crate::sim::Simulator;

/// Most values one step may record (8 bytes each: 400 MB).
const MAX_VALUES: usize = 50_000_000;

pub struct Samples {
    /// Per recorded node: `m × size`, row-major.
    pub values: Vec<Vec<f64>>,
    /// `m × targets`, row-major (empty without targets).
    pub targets: Vec<f64>,
    pub m: usize,
}

/// Play `data` into the model's `driven` inputs and record `nodes` and the target
/// columns (indices into the dataset's columns).
#[allow(clippy::too_many_arguments)]
pub fn record(
    model: &Model,
    graph: &Graph,
    built: &BuiltModel,
    data: &Dataset,
    driven: &crate::io::InputTable,
    nodes: &[NodeId],
    target_cols: &[usize],
    every: usize,
    ds: &crate::ir::Dataset,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Samples, Diagnostic> {
    let steps = data.steps(model.dt);
    let most = steps / every;
    let width: usize = nodes.iter().map(|&n| model.nodes[n].size_out).sum::<usize>() + target_cols.len();
    if most.saturating_mul(width) > MAX_VALUES {
        let fit = (most * width / MAX_VALUES + 1) * every;
        return Err(Diagnostic::error("E0504", format!("{most} samples × {width} values is too much to hold"))
            .at(ds.span, format!("{steps} steps"))
            .help(format!("sample less often: `every = {} ms` or more", fit as f64 * model.dt * 1e3)));
    }
    let mut sim = Simulator::<f64>::new(model, graph, built);
    let mut values: Vec<Vec<f64>> = vec![Vec::new(); nodes.len()];
    let mut targets = Vec::new();
    let mut m = 0;
    for k in 1..=steps as u64 {
        sim.feed(driven, k);
        sim.step();
        if k % every as u64 == 0 {
            if let Some(row) = data.table.row_at(k, model.dt) {
                targets.extend(target_cols.iter().map(|&i| row[i]));
                for (v, &n) in values.iter_mut().zip(nodes) {
                    v.extend(sim.node_output(n));
                }
                m += 1;
            }
        }
        if k % 1000 == 0 {
            progress(k as usize, steps);
        }
    }
    progress(steps, steps);
    if m == 0 {
        return Err(Diagnostic::error("E0504", format!("dataset `{}` holds no sample", ds.name))
            .at(ds.span, "no row falls within its steps"));
    }
    if let Some(bad) = values.iter().flatten().chain(&targets).find(|v| !v.is_finite()) {
        return Err(Diagnostic::error("E0504", format!("the replay of dataset `{}` gave {bad}", ds.name))
            .at(ds.span, "a recorded value is not finite"));
    }
    Ok(Samples { values, targets, m })
}
