//! PES over a recorded dataset: replay it into the model's inputs (columns matched by
//! name) with learning on, epoch after epoch, and keep the learned weights.
//!
//! Replayed from start to end, PES tracks the latest labels: on a recording of one class
//! after another it learns a running average of them, not a mapping from input to class.
//! With `window`, each epoch replays the dataset cut into windows in a new random order
//! (stochastic gradient descent's shuffling), so every stretch of the error signal mixes
//! all classes; with `decay < 1` the rate shrinks each epoch and the weights settle.

use super::dataset::Dataset;
use super::Report;
use crate::build::BuiltModel;
use crate::diag::Diagnostic;
use crate::ir::{ConnectionId, Graph, Model};
use crate::sim::Simulator;
use crate::source::SourceMap;
use rand::seq::SliceRandom;

pub struct Pes<'a> {
    pub name: &'a str,
    pub dataset: &'a crate::ir::Dataset,
    pub learn: &'a [ConnectionId],
    pub epochs: usize,
    pub window: Option<f64>,
    pub decay: f64,
}

impl Pes<'_> {
    pub fn run(
        &self,
        model: &Model,
        graph: &Graph,
        built: &mut BuiltModel,
        sources: &mut SourceMap,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<Report, Diagnostic> {
        let data = Dataset::read(model, self.dataset, sources)?;
        let steps = data.steps(model.dt);
        if steps.saturating_mul(self.epochs) > 10 * super::dataset::MAX_STEPS {
            return Err(Diagnostic::error(
                "E0504",
                format!(
                    "{} epochs × {steps} steps is more than the {} steps a training step may take",
                    self.epochs,
                    10 * super::dataset::MAX_STEPS
                ),
            )
            .at(self.dataset.span, "this dataset")
            .help("fewer epochs, or a shorter dataset"));
        }
        let order = Order::new(steps, self.window.map(|w| ((w / model.dt).round() as usize).max(1)));
        let mut report = Report::new(self.name);
        for epoch in 0..self.epochs {
            let mut sim = Simulator::<f64>::new(model, graph, built);
            for &c in self.learn {
                sim.set_learning(c, true);
                if self.decay < 1.0 {
                    let rate = model.connections[c].learning.as_ref().map_or(0.0, |l| l.rate);
                    sim.set_learning_rate(c, rate * self.decay.powi(epoch as i32));
                }
            }
            let mut rng = crate::rng::stream(model.seed, &format!("train/{}/epoch{epoch}", self.name));
            let (mut sum, mut count) = (0.0, 0usize);
            for k in order.epoch(&mut rng) {
                sim.feed(&data.table, k);
                sim.step();
                for &c in self.learn {
                    let e = sim.learning_error(c);
                    sum += e.iter().map(|x| x * x).sum::<f64>();
                    count += e.len();
                }
            }
            for &c in self.learn {
                built.connections[c.index()].weights.data = sim.weights(c);
            }
            let rms = (sum / count.max(1) as f64).sqrt();
            report.lines.push(format!("epoch {}: error rms {rms:.4}", epoch + 1));
            report.errors.push(rms);
            progress(epoch + 1, self.epochs);
        }
        Ok(report)
    }
}

/// The steps of the dataset one epoch replays, in order.
struct Order {
    steps: usize,
    window: Option<usize>,
}

impl Order {
    fn new(steps: usize, window: Option<usize>) -> Order {
        Order { steps, window }
    }

    /// Step numbers (1-based, as `feed` takes them): all in order, or whole windows in
    /// a random order.
    fn epoch(&self, rng: &mut impl rand::Rng) -> Vec<u64> {
        let all = 1..=self.steps as u64;
        let Some(w) = self.window else { return all.collect() };
        let mut starts: Vec<usize> = (0..self.steps).step_by(w).collect();
        starts.shuffle(rng);
        starts.into_iter().flat_map(|s| (s + 1..=(s + w).min(self.steps)).map(|k| k as u64)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::Order;

    #[test]
    fn windows_cover_every_step_once_in_a_new_order() {
        let o = Order::new(10, Some(3));
        let mut rng = crate::rng::stream(1, "x");
        let e = o.epoch(&mut rng);
        let mut sorted = e.clone();
        sorted.sort();
        assert_eq!(sorted, (1..=10).collect::<Vec<u64>>());
        // Windows stay whole: each run of consecutive steps starts at 1, 4, 7 or 10.
        for w in e.windows(2).filter(|p| p[1] != p[0] + 1) {
            assert!([1, 4, 7, 10].contains(&w[1]), "{e:?}");
        }
        assert_eq!(Order::new(4, None).epoch(&mut rng), [1, 2, 3, 4]);
    }
}
