//! Decoders solved over a dataset's samples: the NEF's own way to learn a mapping from
//! examples (Nengo's `Connection(eval_points=X, function=Y)`). The dataset drives the
//! model; at every sample the pre ensemble's activities are recorded beside the
//! dataset's targets, and LstsqL2 (as for a function's decoders) solves targets ≈
//! activities · decoders.
//!
//! `rates` records the value the ensemble is driven with and takes the neurons' rate
//! activities there, so the driven values become evaluation points. `filtered` records
//! the spikes through the connection's synapse, what the post object really receives
//! (noise and synaptic lag included), so the decoders are fitted to it.

use super::dataset::Dataset;
use super::Report;
use crate::build::{self, BuiltModel, Matrix};
use crate::diag::Diagnostic;
use crate::ir::{ConnectionId, FitActivities, Graph, Model, NodeId, ObjRef};
use crate::sim::{Simulator, SynapseFilter};
use crate::source::SourceMap;

/// Most activity values the samples of one connection may hold (8 bytes each: 400 MB).
const MAX_VALUES: usize = 50_000_000;

pub struct Decoders<'a> {
    pub name: &'a str,
    pub dataset: &'a crate::ir::Dataset,
    pub learn: &'a [ConnectionId],
    pub inputs: &'a [NodeId],
    pub targets: NodeId,
    pub activities: FitActivities,
    pub reg: Option<f64>,
    pub every: usize,
}

/// What one connection collects: activities (`m × n`, row-major) or driven values
/// (`m × d`), and the filter of its spikes.
struct Samples {
    rows: Vec<f64>,
    filter: Option<SynapseFilter>,
}

impl Decoders<'_> {
    pub fn run(
        &self,
        model: &Model,
        graph: &Graph,
        built: &mut BuiltModel,
        sources: &mut SourceMap,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<Report, Diagnostic> {
        let data = Dataset::read(model, self.dataset, sources)?;
        let target_cols = data.target_columns(model, self.targets, self.dataset)?;
        let steps = data.steps(model.dt);
        // At most this many samples (fewer when the dataset's first row comes late).
        let most = steps / self.every;
        let pre = |c: ConnectionId| match model.connections[c].pre.obj {
            ObjRef::Ensemble(e) => e,
            _ => unreachable!("checked at resolve: decoded from an ensemble"),
        };
        for &c in self.learn {
            let e = &model.ensembles[pre(c)];
            let width = e.n_neurons;
            if most.saturating_mul(width) > MAX_VALUES {
                let every = (most * width / MAX_VALUES + 1) * self.every;
                return Err(Diagnostic::error(
                    "E0504",
                    format!("{most} samples × {width} neurons of `{}` is too much to hold", e.path),
                )
                .at(self.dataset.span, format!("{steps} steps"))
                .help(format!("sample less often: `every = {} ms` or more", every as f64 * model.dt * 1e3)));
            }
        }
        // Only the declared inputs are driven (all but the targets by default).
        let driven = data.driven(self.inputs, Some(self.targets));
        let mut sim = Simulator::<f64>::new(model, graph, built);
        let mut samples: Vec<Samples> = self
            .learn
            .iter()
            .map(|&c| Samples {
                rows: Vec::new(),
                filter: (self.activities == FitActivities::Filtered).then(|| {
                    SynapseFilter::new(&built.connections[c.index()].synapse, model.ensembles[pre(c)].n_neurons)
                }),
            })
            .collect();
        let mut targets = Vec::with_capacity(most * target_cols.len());
        for k in 1..=steps as u64 {
            sim.feed(&driven, k);
            sim.step();
            // A sample needs a target: none before the dataset's first row (a `t` that
            // starts late).
            let row = if k % self.every as u64 == 0 { data.table.row_at(k, model.dt) } else { None };
            let take = row.is_some();
            for (s, &c) in samples.iter_mut().zip(self.learn) {
                match &mut s.filter {
                    Some(f) => {
                        let acts = f.update(&sim.spikes(ObjRef::Ensemble(pre(c))));
                        if take {
                            s.rows.extend_from_slice(acts);
                        }
                    }
                    None if take => s.rows.extend(sim.ensemble_input(pre(c))),
                    None => {}
                }
            }
            if let Some(row) = row {
                targets.extend(target_cols.iter().map(|&i| row[i]));
            }
            if k % 1000 == 0 {
                progress(k as usize, steps);
            }
        }
        progress(steps, steps);
        let m = targets.len() / target_cols.len().max(1);
        if m == 0 {
            return Err(Diagnostic::error("E0504", format!("dataset `{}` holds no sample", self.dataset.name))
                .at(self.dataset.span, "no row falls within its steps"));
        }
        let targets = Matrix { rows: m, cols: target_cols.len(), data: targets };
        let mut report = Report::new(self.name);
        for (s, &c) in samples.into_iter().zip(self.learn) {
            let eid = pre(c);
            let (e, b) = (&model.ensembles[eid], &built.ensembles[eid.index()]);
            let a = match self.activities {
                FitActivities::Rates => build::activity_columns(e, b, &Matrix { rows: m, cols: e.dims, data: s.rows }),
                FitActivities::Filtered => faer::Mat::from_fn(m, e.n_neurons, |i, j| s.rows[i * e.n_neurons + j]),
            };
            let conn = &model.connections[c];
            let crate::ir::Solver::LstsqL2 { reg } = conn.solver;
            let (decoders, rmse) = build::solve_decoders(a, &targets, self.reg.unwrap_or(reg)).map_err(|why| {
                Diagnostic::error("E0804", format!("cannot solve decoders for `{}` over the dataset: {why}", conn.path))
                    .at(conn.span, "this connection")
            })?;
            let worst = rmse.iter().copied().fold(0.0, f64::max);
            report.lines.push(format!("{}: {m} samples, fit rms error {worst:.4} (worst dimension)", conn.path));
            report.errors.push(worst);
            let bc = &mut built.connections[c.index()];
            bc.weights = build::fold_transform(conn, &decoders);
            bc.decoders = Some(decoders);
            bc.rmse = Some(rmse);
        }
        Ok(report)
    }
}
