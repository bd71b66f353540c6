//! Go-neuron selection of seed 002 (Sec. 2.1): a go-cue into every neuron of the grid in
//! turn, the time the activity propagates measured (until no spike for `silence`, or at
//! most `limit`), and the neuron whose time is closest to the desired motion time made
//! the go-neuron: the go-cue connection's transform points at it from then on.

use super::normalise::{one_hot, Cue};
use super::Report;
use crate::build::BuiltModel;
use crate::diag::Diagnostic;
use crate::ir::{ConnectionId, Graph, Model, ObjRef};
use crate::source::Span;

/// Go-cues per progress update.
const PROGRESS_EVERY: usize = 20;

pub struct SelectGo<'a> {
    pub name: &'a str,
    pub cue: ConnectionId,
    pub duration: f64,
    pub limit: f64,
    pub silence: f64,
    pub span: Span,
}

/// How long a go-cue's activity lasted: from the cue's onset to the last spike, and
/// whether it ended before the limit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Propagation {
    pub seconds: f64,
    pub ended: bool,
}

impl SelectGo<'_> {
    pub fn run(
        &self,
        model: &Model,
        graph: &Graph,
        built: &mut BuiltModel,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<Report, Diagnostic> {
        let cue = Cue::new(model, self.cue);
        // Every go-cue is its own simulation: they run on all cores, a batch at a time
        // for the progress bar (the order of the results is the neurons').
        let mut durations: Vec<Propagation> = Vec::with_capacity(cue.n);
        let all: Vec<usize> = (0..cue.n).collect();
        for batch in all.chunks(PROGRESS_EVERY) {
            let done = crate::build::par_map(batch.to_vec(), |i| self.propagation(model, graph, built, &cue, i));
            durations.extend(done.into_iter().collect::<Result<Vec<_>, _>>()?);
            progress(durations.len(), cue.n);
        }
        // Closest to the wanted time among the cues whose activity ended (a motion that
        // never stops is no motion); the lowest index on a tie.
        let pick = (0..cue.n)
            .filter(|&i| durations[i].ended)
            .min_by(|&a, &b| {
                let (da, db) =
                    ((durations[a].seconds - self.duration).abs(), (durations[b].seconds - self.duration).abs());
                da.total_cmp(&db).then(a.cmp(&b))
            })
            .ok_or_else(|| {
                Diagnostic::error("E0505", "no go-cue's activity ends")
                    .at(self.span, format!("every one still runs after {} s", self.limit))
                    .help("the activity must die out for a motion to end: stronger inhibition, or a longer `limit`")
            })?;
        built.connections[self.cue.index()].weights.data = one_hot(cue.n, pick);

        let mut report = Report::new(self.name);
        // A grid's rows, for the coordinates and the table; a plain list is one row.
        let grid_cols = match cue.pop {
            ObjRef::Population(p) if model.populations[p].shape.len() == 2 => Some(model.populations[p].shape[1]),
            _ => None,
        };
        let at = |i: usize| match grid_cols {
            Some(cols) => format!("neuron {i} (x {}, y {})", i % cols, i / cols),
            None => format!("neuron {i}"),
        };
        report.lines.push(format!(
            "go-neuron: {}, activity for {:.2} s (wanted {} s)",
            at(pick),
            durations[pick].seconds,
            self.duration
        ));
        let mut ended: Vec<f64> = durations.iter().filter(|d| d.ended).map(|d| d.seconds).collect();
        ended.sort_by(f64::total_cmp);
        let still = cue.n - ended.len();
        let q = |f: f64| ended.get(((ended.len() as f64 - 1.0) * f).round() as usize).copied().unwrap_or(f64::NAN);
        report.lines.push(format!(
            "{} of {} go-cues end: {:.2} s min, {:.2} s median, {:.2} s max; {still} still active at {} s",
            ended.len(),
            cue.n,
            q(0.0),
            q(0.5),
            q(1.0),
            self.limit
        ));
        let cols = grid_cols.unwrap_or(cue.n);
        report.lines.push("propagation time per go-neuron (s; `>` still active at the limit):".to_string());
        for row in durations.chunks(cols.max(1)) {
            let cells: Vec<String> = row
                .iter()
                .map(|d| if d.ended { format!("{:5.2}", d.seconds) } else { format!(">{:4.1}", self.limit) })
                .collect();
            report.lines.push(format!("  {}", cells.join(" ")));
        }
        report.errors = vec![(durations[pick].seconds - self.duration).abs()];
        Ok(report)
    }

    /// The activity after a go-cue at `neuron`.
    fn propagation(
        &self,
        model: &Model,
        graph: &Graph,
        built: &BuiltModel,
        cue: &Cue,
        neuron: usize,
    ) -> Result<Propagation, Diagnostic> {
        let mut sim = cue.simulation(model, graph, built, neuron, &[]);
        let onset = cue.run_to_onset(&mut sim, (10.0 / model.dt) as usize, self.span)?;
        let (limit, silence) = ((self.limit / model.dt).round() as u64, (self.silence / model.dt).round() as u64);
        let mut last = onset;
        let mut active = vec![false; cue.n];
        while sim.steps() - onset < limit {
            if cue.count(&mut sim, 1, &mut active) > 0 {
                last = sim.steps();
            } else if sim.steps() - last >= silence {
                return Ok(Propagation { seconds: (last - onset) as f64 * model.dt, ended: true });
            }
        }
        Ok(Propagation { seconds: self.limit, ended: false })
    }
}
