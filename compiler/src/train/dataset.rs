//! A training step's dataset, read in full: the input table it plays into the model.

use crate::diag::Diagnostic;
use crate::io::{read_inputs, InputTable};
use crate::ir::{self, Model, NodeId};
use crate::source::SourceMap;

pub struct Dataset {
    pub table: InputTable,
}

/// Most steps one replay of a dataset may take (28 hours at 1 ms): a `t` column that
/// jumps to 10⁹ s is refused, not replayed for years.
pub const MAX_STEPS: usize = 100_000_000;

impl Dataset {
    /// Read the CSV (errors point into it); a file without a `t` column is timed by the
    /// dataset's `rate`.
    pub fn read(model: &Model, ds: &ir::Dataset, sources: &mut SourceMap) -> Result<Dataset, Diagnostic> {
        let mut table = read_inputs(model, &ds.path, sources)?;
        if let (None, Some(rate)) = (&table.times, ds.rate) {
            table.times = Some((0..table.rows).map(|i| i as f64 / rate).collect());
        }
        let steps = table.steps(model.dt);
        if steps > MAX_STEPS {
            return Err(Diagnostic::error(
                "E0504",
                format!(
                    "dataset `{}` lasts {} s, {steps} steps: more than the {MAX_STEPS} steps a training replay may take",
                    ds.name,
                    steps as f64 * model.dt
                ),
            )
            .at(ds.span, "this dataset")
            .help("check the `t` column (seconds), or the dataset's `rate`"));
        }
        Ok(Dataset { table })
    }

    pub fn steps(&self, dt: f64) -> usize {
        self.table.steps(dt)
    }

    /// The column of each channel of `node`, if the dataset has them all.
    pub fn columns_of(&self, model: &Model, node: NodeId) -> Option<Vec<usize>> {
        (0..model.nodes[node].size_out).map(|k| self.table.columns.iter().position(|&c| c == (node, k))).collect()
    }

    /// The columns of the input `targets`, or E0214 at the dataset if one is missing.
    pub fn target_columns(&self, model: &Model, targets: NodeId, ds: &ir::Dataset) -> Result<Vec<usize>, Diagnostic> {
        self.columns_of(model, targets).ok_or_else(|| {
            Diagnostic::error("E0214", format!("dataset `{}` lacks a target column", ds.name))
                .at(ds.span, "this dataset")
        })
    }

    /// What a training step plays into the model: the declared `inputs` (all inputs when
    /// empty), never the `targets`.
    pub fn driven(&self, inputs: &[NodeId], targets: Option<NodeId>) -> InputTable {
        self.only(|n| Some(n) != targets && (inputs.is_empty() || inputs.contains(&n)))
    }

    /// The same table with only the columns of `keep` (the others' channels stay 0).
    pub fn only(&self, keep: impl Fn(NodeId) -> bool) -> InputTable {
        let t = &self.table;
        let cols: Vec<usize> = (0..t.columns.len()).filter(|&i| keep(t.columns[i].0)).collect();
        let values = (0..t.rows).flat_map(|r| cols.iter().map(move |&c| t.values[r * t.columns.len() + c])).collect();
        InputTable {
            columns: cols.iter().map(|&c| t.columns[c]).collect(),
            times: t.times.clone(),
            values,
            rows: t.rows,
        }
    }
}
