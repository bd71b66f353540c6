//! Activity normalisation of seed 002's motor-cortex grid (Sec. 2.1): a go-cue of 10 ms
//! into one neuron, chosen at random each time, and the activity run on in windows; after
//! each window the grid's spike count is compared with the target, and the inhibitory
//! weights out of every neuron active in that window are made stronger (too many spikes)
//! or weaker (too few, never past zero) by a small step, all at once at the window's end
//! (the paper's "set weights" after each `nest.sim(100 ms)`). A new go-cue follows when
//! the activity ends or after `episode`. The groups in `without` (the inhibitory
//! population, added after normalisation) are off throughout.

use super::Report;
use crate::build::BuiltModel;
use crate::diag::Diagnostic;
use crate::ir::{ConnectionId, Graph, Model, NodeId, ObjRef, SynapseGroupId, Target};
use crate::sim::Simulator;
use crate::source::Span;
use rand::Rng;

/// Go-neurons whose activity the report shows before and after in full.
const SHOWN: usize = 3;
/// Go-neurons the report checks after training (seed 002's target: every window of
/// every one within the tolerance until the activity ends).
const CHECKED: usize = 10;
/// Windows of activity the report follows per go-neuron.
const SHOWN_WINDOWS: usize = 20;

pub struct Normalise<'a> {
    pub name: &'a str,
    pub synapses: SynapseGroupId,
    pub cue: ConnectionId,
    pub without: &'a [SynapseGroupId],
    pub target: f64,
    pub tolerance: f64,
    pub window: f64,
    pub episode: f64,
    pub step: f64,
    pub iterations: usize,
    /// Windows in a row within the tolerance that end the training.
    pub settle: usize,
    pub span: Span,
}

/// A simulation cued at one neuron: the go-cue's connection, its node, the population.
pub(super) struct Cue {
    pub conn: ConnectionId,
    pub node: NodeId,
    pub pop: ObjRef,
    pub n: usize,
}

impl Cue {
    pub fn new(model: &Model, conn: ConnectionId) -> Cue {
        let c = &model.connections[conn];
        let ObjRef::Node(node) = c.pre.obj else { unreachable!("a go-cue comes from a node (resolve checks)") };
        let Target::Object(post) = &c.post else { unreachable!("a go-cue drives neurons (resolve checks)") };
        Cue { conn, node, pop: post.obj, n: model.neuron_count(post.obj) }
    }

    /// A fresh simulation with the go-cue into `neuron` only and the groups `off` silent.
    pub fn simulation<'m>(
        &self,
        model: &'m Model,
        graph: &'m Graph,
        built: &BuiltModel,
        neuron: usize,
        off: &[SynapseGroupId],
    ) -> Simulator<'m, f64> {
        let mut sim = Simulator::<f64>::new(model, graph, built).without_probes();
        sim.set_weights(self.conn, &one_hot(self.n, neuron));
        for &g in off {
            sim.set_synapse_weights(g, &vec![0.0; model.synapse_groups[g].synapses.len()]);
        }
        sim
    }

    /// Step until the cue's node first outputs something (the go-cue's onset); the
    /// number of steps, or an error when it stays silent for `most` steps.
    pub fn run_to_onset(&self, sim: &mut Simulator<f64>, most: usize, span: Span) -> Result<u64, Diagnostic> {
        for _ in 0..most {
            sim.step();
            if sim.node_output(self.node).iter().any(|&v| v != 0.0) {
                return Ok(sim.steps());
            }
        }
        Err(Diagnostic::error("E0505", "the go-cue never starts")
            .at(span, format!("its node stays 0 for {most} steps"))
            .help("the cue node outputs the go-cue's current while it lasts: `t => if t >= go_at && t < go_at + 10 ms then 20 else 0`"))
    }

    /// Spikes of the population over `steps` steps, and which neurons spiked.
    pub fn count(&self, sim: &mut Simulator<f64>, steps: usize, active: &mut [bool]) -> usize {
        let mut count = 0;
        for _ in 0..steps {
            sim.step();
            sim.for_each_spike(self.pop, |i| {
                count += 1;
                active[i] = true;
            });
        }
        count
    }
}

/// The go-cue's transform column pointing at one neuron.
pub(super) fn one_hot(n: usize, i: usize) -> Vec<f64> {
    let mut v = vec![0.0; n];
    v[i] = 1.0;
    v
}

impl Normalise<'_> {
    pub fn run(
        &self,
        model: &Model,
        graph: &Graph,
        built: &mut BuiltModel,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<Report, Diagnostic> {
        let cue = Cue::new(model, self.cue);
        let window = ((self.window / model.dt).round() as usize).max(1);
        let per_episode = ((self.episode / self.window).floor() as usize).max(1);
        let onset_within = (10.0 / model.dt) as usize;
        let mut rng = crate::rng::stream(model.seed, &format!("train/{}/cues", self.name));
        let shown: Vec<usize> = {
            let mut r = crate::rng::stream(model.seed, &format!("train/{}/shown", self.name));
            (0..SHOWN).map(|_| r.random_range(0..cue.n)).collect()
        };
        let mut report = Report::new(self.name);
        let before: Vec<Vec<usize>> =
            shown.iter().map(|&i| self.trace(model, graph, built, &cue, i, window)).collect::<Result<_, _>>()?;

        let g = &model.synapse_groups[self.synapses];
        let mut weights = built.synapse_groups[self.synapses.index()].weights.clone();
        let (mut windows, mut cues, mut in_row) = (0usize, 0usize, 0usize);
        let mut last = Vec::new();
        'training: while windows < self.iterations {
            let go = rng.random_range(0..cue.n);
            // Each go-cue starts from the weights the last one left.
            let mut sim = cue.simulation(model, graph, built, go, self.without);
            sim.set_synapse_weights(self.synapses, &weights);
            cue.run_to_onset(&mut sim, onset_within, self.span)?;
            cues += 1;
            for _ in 0..per_episode {
                let mut active = vec![false; cue.n];
                let count = cue.count(&mut sim, window, &mut active);
                let c = count as f64;
                // Too active: stronger inhibition out of the active neurons; too quiet:
                // weaker (never past zero, so it stays inhibition).
                if c != self.target {
                    let stronger = c > self.target;
                    for (s, w) in g.synapses.iter().zip(weights.iter_mut()) {
                        if active[s.pre as usize] {
                            *w = if stronger { *w - self.step } else { (*w + self.step).min(0.0) };
                        }
                    }
                    sim.set_synapse_weights(self.synapses, &weights);
                }
                windows += 1;
                last.push(count);
                in_row = if (c - self.target).abs() <= self.tolerance * self.target { in_row + 1 } else { 0 };
                progress(windows, self.iterations);
                if in_row >= self.settle || windows >= self.iterations {
                    break 'training;
                }
                if count == 0 {
                    break;
                }
            }
        }
        built.synapse_groups[self.synapses.index()].weights = weights;

        let converged = in_row >= self.settle;
        report.lines.push(format!(
            "{windows} windows of {} ms over {cues} go-cues: {}",
            self.window * 1e3,
            if converged {
                format!("{} windows in a row within {} ± {:.0} %", self.settle, self.target, self.tolerance * 100.0)
            } else {
                "stopped at the iteration limit, not settled".to_string()
            }
        ));
        let tail = &last[last.len().saturating_sub(self.settle)..];
        report.lines.push(format!("last windows: {:?} spikes", &last[last.len().saturating_sub(SHOWN_WINDOWS)..]));
        for (&i, b) in shown.iter().zip(&before) {
            let after = self.trace(model, graph, built, &cue, i, window)?;
            report.lines.push(format!("go-cue at neuron {i}: spikes per window before {b:?}, after {after:?}"));
        }
        // Fresh go-neurons: is every window within the tolerance until the activity ends
        // (the window it ends in excepted)?
        let mut r = crate::rng::stream(model.seed, &format!("train/{}/checked", self.name));
        let (mut good, mut died) = (0, 0);
        let mut worst = 0.0f64;
        for _ in 0..CHECKED {
            let t = self.trace(model, graph, built, &cue, r.random_range(0..cue.n), window)?;
            let full = match t.last() {
                Some(0) => &t[..t.len().saturating_sub(2)],
                _ => &t[..],
            };
            if full.is_empty() {
                died += 1;
                continue;
            }
            let off = full.iter().map(|&c| (c as f64 - self.target).abs() / self.target).fold(0.0, f64::max);
            worst = worst.max(off);
            good += usize::from(off <= self.tolerance);
        }
        report.lines.push(format!(
            "{CHECKED} fresh go-cues ({} off): {good} within {} ± {:.0} % in every window until the activity ends, \
             {died} died within their first window; worst window {:.0} % off",
            if self.without.is_empty() { "nothing".to_string() } else { self.without_names(model) },
            self.target,
            self.tolerance * 100.0,
            worst * 100.0
        ));
        report.errors = tail.iter().map(|&c| (c as f64 - self.target).abs() / self.target).collect();
        Ok(report)
    }

    /// The rules switched off while training, by path.
    fn without_names(&self, model: &Model) -> String {
        self.without.iter().map(|&g| model.synapse_groups[g].path.as_str()).collect::<Vec<_>>().join(", ")
    }

    /// Spikes per window after a go-cue at `neuron` (groups `without` off), until a
    /// window without any or [`SHOWN_WINDOWS`].
    fn trace(
        &self,
        model: &Model,
        graph: &Graph,
        built: &BuiltModel,
        cue: &Cue,
        neuron: usize,
        window: usize,
    ) -> Result<Vec<usize>, Diagnostic> {
        let mut sim = cue.simulation(model, graph, built, neuron, self.without);
        cue.run_to_onset(&mut sim, (10.0 / model.dt) as usize, self.span)?;
        let mut counts = Vec::new();
        let mut active = vec![false; cue.n];
        while counts.len() < SHOWN_WINDOWS {
            let c = cue.count(&mut sim, window, &mut active);
            counts.push(c);
            if c == 0 {
                break;
            }
        }
        Ok(counts)
    }
}
