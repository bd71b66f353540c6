//! Motor primitives of seed 002 (Sec. 2.2, 3.1) trained to demonstrated motions. Each
//! learned rule drives one joint of one primitive through two motor neurons (neuron 0
//! moves it by +`step` per spike, neuron 1 by −`step`); its demonstration is a dataset
//! column, the joint's trajectory over the motion (for a correction, its difference from
//! the base motion).
//!
//! The fit is a regression, not a spike-based rule: the grid's activity after the go-cue
//! is deterministic and the motor neurons do not feed back into it, so the activity the
//! motor neurons see can be recorded once and the weights solved in closed form. The
//! demonstration is stretched to the activity's duration; its velocity divided by the
//! step gives each neuron's target rate, the inverse of the LIF rate curve the current
//! that rate needs, and a ridge regression (Nengo's LstsqL2) of those currents on the
//! grid's spikes filtered by the rule's synapse the weights. Spiking near threshold makes
//! the count a steep function of the weights' scale, so each neuron's scale is then
//! calibrated by a bracketed secant search until it fires the demonstration's number of
//! spikes: the final pose, which is what pointing is judged by, is then exact to half a
//! step. While training, every other input into the motor neurons is off: the primitives
//! are trained uninhibited, one correction as much as another.

use super::dataset::Dataset;
use super::normalise::Cue;
use super::Report;
use crate::build::{self, BuiltModel, Matrix};
use crate::diag::Diagnostic;
use crate::ir::{self, ConnectionId, Graph, Model, NeuronType, NodeId, ObjRef, SynapseGroupId, Target};
use crate::sim::{Simulator, SynapseFilter};
use crate::source::{SourceMap, Span};

/// Activity sample spacing for the regression (s).
const SAMPLE: f64 = 0.005;
/// Most activity values the regression holds.
const MAX_VALUES: usize = 50_000_000;

pub struct Primitives<'a> {
    pub name: &'a str,
    pub cue: ConnectionId,
    pub dataset: &'a ir::Dataset,
    pub learn: &'a [SynapseGroupId],
    pub targets: NodeId,
    pub step: f64,
    pub reg: f64,
    pub calibrate: usize,
    pub limit: f64,
    pub silence: f64,
    pub disinhibit: Option<NodeId>,
    pub span: Span,
}

/// One run after the go-cue: how long the cued population stayed active and when each
/// motor neuron fired (steps from the cue's onset).
struct Run {
    active_steps: u64,
    /// Per learned rule, per post neuron (0 up, 1 down).
    spikes: Vec<[Vec<u64>; 2]>,
    /// The cued population's spikes filtered by each of the rules' distinct synapses
    /// ([`Primitives::synapse_of`]), every `every` steps (row-major, `samples × n`), when
    /// asked for.
    features: Vec<Vec<f64>>,
}

/// A demonstrated trajectory and what it asks of the two neurons.
struct Demo {
    times: Vec<f64>,
    values: Vec<f64>,
    /// Spikes each neuron must fire over the motion (up, down).
    counts: [u64; 2],
}

impl Demo {
    fn duration(&self) -> f64 {
        self.times[self.times.len() - 1] - self.times[0]
    }

    /// The change from the start at demonstration time `tau` (linear between rows).
    fn at(&self, tau: f64) -> f64 {
        let t = self.times[0] + tau;
        let k = self.times.partition_point(|&x| x <= t);
        let v = match k {
            0 => self.values[0],
            k if k >= self.times.len() => self.values[self.values.len() - 1],
            k => {
                let (t0, t1) = (self.times[k - 1], self.times[k]);
                let a = if t1 > t0 { (t - t0) / (t1 - t0) } else { 1.0 };
                self.values[k - 1] + a * (self.values[k] - self.values[k - 1])
            }
        };
        v - self.values[0]
    }
}

/// Current a LIF neuron needs to fire at `rate` (the inverse of Nengo's rate curve, with
/// the threshold at 1); 1 for no firing.
fn lif_current(rate: f64, tau_rc: f64, tau_ref: f64) -> f64 {
    if rate <= 0.0 {
        return 1.0;
    }
    let rate = rate.min(0.9 / tau_ref);
    let a = (1.0 / rate - tau_ref) / tau_rc;
    1.0 / (-(-a).exp_m1())
}

/// A bracketed secant search for the value of a knob (a weight scale, a current) at
/// which a neuron fires its target count: the count is a non-decreasing step function of
/// the knob. Unbracketed, the knob moves by `grow`.
#[derive(Debug, Clone)]
struct Search {
    now: f64,
    below: Option<(f64, f64)>,
    above: Option<(f64, f64)>,
    best: (f64, f64),
    done: bool,
    grow: fn(f64, bool) -> f64,
}

impl Search {
    fn new(start: f64, grow: fn(f64, bool) -> f64) -> Search {
        Search { now: start, below: None, above: None, best: (start, f64::INFINITY), done: false, grow }
    }

    /// A weight scale, grown or shrunk by half.
    fn scale() -> Search {
        Search::new(1.0, |x, up| if up { x * 1.5 } else { x / 1.5 })
    }

    /// The knob that gives the best count seen (the start when nothing was observed).
    fn best(&self) -> f64 {
        self.best.0
    }

    /// Take the count's miss at the current value and choose the next; a miss within
    /// half a spike is a hit (a target may lie between two counts).
    fn observe(&mut self, miss: f64) {
        if miss.abs() < self.best.1.abs() {
            self.best = (self.now, miss);
        }
        if miss.abs() <= 0.5 {
            self.done = true;
            return;
        }
        if miss < 0.0 {
            self.below = Some((self.now, miss));
        } else {
            self.above = Some((self.now, miss));
        }
        self.now = match (self.below, self.above) {
            (Some((lo, flo)), Some((hi, fhi))) => {
                if (hi - lo).abs() <= 1e-9 * hi.abs().max(1.0) {
                    // The count jumps over the target here: keep the closer side.
                    self.done = true;
                    return;
                }
                let s = lo + (hi - lo) * (-flo) / (fhi - flo);
                let margin = 0.05 * (hi - lo).abs();
                if (s - lo).abs() < margin || (hi - s).abs() < margin {
                    0.5 * (lo + hi)
                } else {
                    s
                }
            }
            (Some(_), None) => (self.grow)(self.now, true),
            (None, Some(_)) => (self.grow)(self.now, false),
            (None, None) => unreachable!("one side was just set"),
        };
    }
}

/// One search per motor neuron; those that fire nothing are done at once.
fn searches(demos: &[Demo], make: impl Fn() -> Search) -> Vec<[Search; 2]> {
    demos
        .iter()
        .map(|d| {
            let mut s = [make(), make()];
            for (s, &n) in s.iter_mut().zip(&d.counts) {
                s.done = n == 0;
            }
            s
        })
        .collect()
}

/// Each unfinished search takes its neuron's miss: the spikes fired in `run` against
/// `share` of the demonstration's count.
fn observe(search: &mut [[Search; 2]], run: &Run, demos: &[Demo], share: f64) {
    for ((s, fired), d) in search.iter_mut().zip(&run.spikes).zip(demos) {
        for ((s, fired), &n) in s.iter_mut().zip(fired).zip(&d.counts) {
            if !s.done {
                s.observe(fired.len() as f64 - share * n as f64);
            }
        }
    }
}

/// A run of the trained network with extra currents into the motor neurons.
type Runner<'r> = dyn Fn(&[[f64; 2]]) -> Result<Run, Diagnostic> + 'r;

impl Primitives<'_> {
    pub fn run(
        &self,
        model: &Model,
        graph: &Graph,
        built: &mut BuiltModel,
        sources: &mut SourceMap,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<Report, Diagnostic> {
        let demos = self.demonstrations(model, sources)?;
        let cue = Cue::new(model, self.cue);
        let go = self.go_neuron(built, &cue)?;
        let total = 3 * self.calibrate + 6;
        let every = ((SAMPLE / model.dt).round() as u64).max(1);

        // The activity the motor neurons see, recorded once.
        let zero: Vec<Vec<f64>> =
            self.learn.iter().map(|&g| vec![0.0; model.synapse_groups[g].synapses.len()]).collect();
        let reference = self.simulate(model, graph, built, &cue, go, &zero, None, Some(every))?;
        progress(1, total);
        let active = reference.active_steps as f64 * model.dt;
        if reference.active_steps < 2 * every {
            return Err(Diagnostic::error("E0505", "the go-cue's activity dies at once")
                .at(self.span, format!("it lasts {active} s"))
                .help("the motor primitives are read from the activity the go-cue starts"));
        }

        // Regression of the currents the demonstration's rates need.
        let samples = (reference.active_steps / every) as usize;
        let synapse_of = self.synapse_of(model).0;
        let mut base: Vec<Vec<f64>> = Vec::with_capacity(self.learn.len());
        for (r, &g) in self.learn.iter().enumerate() {
            let demo = &demos[r];
            let stretch = demo.duration() / active;
            let h = every as f64 * model.dt;
            let ObjRef::Population(post) = model.synapse_groups[g].post else { unreachable!("resolve checks") };
            let pop = &model.populations[post];
            let NeuronType::Lif { tau_rc, tau_ref, .. } = pop.neuron else { unreachable!("resolve checks") };
            let rule = &model.synapse_groups[g];
            let mut w = vec![0.0; rule.synapses.len()];
            for (j, &count) in demo.counts.iter().enumerate() {
                if count == 0 {
                    continue;
                }
                let sign = if j == 0 { 1.0 } else { -1.0 };
                let currents: Vec<f64> = (0..samples)
                    .map(|k| {
                        let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
                        let v = (demo.at(t1 * stretch) - demo.at(t0 * stretch)) / h;
                        lif_current((sign * v).max(0.0) / self.step, tau_rc, tau_ref) - pop.bias[j]
                    })
                    .collect();
                let pres: Vec<usize> =
                    rule.synapses.iter().filter(|s| s.post as usize == j).map(|s| s.pre as usize).collect();
                let weights = self.solve(&reference.features[synapse_of[r]], samples, cue.n, &pres, &currents)?;
                let mut k = 0;
                for (s, wi) in rule.synapses.iter().zip(w.iter_mut()) {
                    if s.post as usize == j {
                        *wi = weights[k];
                        k += 1;
                    }
                }
            }
            base.push(w);
        }

        // Spike-count calibration, every neuron at once.
        let mut scales = searches(&demos, Search::scale);
        let scaled = |scales: &[[Search; 2]], pick: fn(&Search) -> f64| -> Vec<Vec<f64>> {
            self.learn
                .iter()
                .enumerate()
                .map(|(r, &g)| {
                    let rule = &model.synapse_groups[g];
                    rule.synapses.iter().zip(&base[r]).map(|(s, w)| w * pick(&scales[r][s.post as usize])).collect()
                })
                .collect()
        };
        let mut rounds = 0;
        while rounds < self.calibrate && scales.iter().flatten().any(|s| !s.done) {
            let run = self.simulate(model, graph, built, &cue, go, &scaled(&scales, |s| s.now), None, None)?;
            observe(&mut scales, &run, &demos, 1.0);
            rounds += 1;
            progress(1 + rounds, total);
        }
        let weights = scaled(&scales, Search::best);
        let last = self.simulate(model, graph, built, &cue, go, &weights, None, None)?;
        let mut report = self.report(model, &demos, &last, active, rounds);
        if self.disinhibit.is_some() {
            let drive = self.mean_drive(model, &reference.features, samples, cue.n, &weights);
            let run = |extra: &[[f64; 2]]| self.simulate(model, graph, built, &cue, go, &weights, Some(extra), None);
            let offsets = self.calibrate_offsets(&demos, &drive, &run, &mut |k| progress(1 + rounds + k, total))?;
            let full: Vec<[f64; 2]> = drive
                .iter()
                .zip(&offsets)
                .zip(&demos)
                .map(|((d, o), demo)| [0, 1].map(|j| if demo.counts[j] == 0 { 0.0 } else { (d[j] - o[j]).max(0.0) }))
                .collect();
            let full = self.silence(&full, &run)?;
            let checked = self.check_inhibition(&demos, &full, &run)?;
            self.set_inhibition(model, built, &full, &mut report);
            report.lines.extend(checked);
        }
        for (&g, w) in self.learn.iter().zip(weights) {
            built.synapse_groups[g.index()].weights = w;
        }
        progress(total, total);
        Ok(report)
    }

    /// Each motor neuron's current averaged over the motion (bias included), from the
    /// recorded activity and the trained weights.
    fn mean_drive(
        &self,
        model: &Model,
        features: &[Vec<f64>],
        samples: usize,
        n: usize,
        weights: &[Vec<f64>],
    ) -> Vec<[f64; 2]> {
        let synapse_of = self.synapse_of(model).0;
        self.learn
            .iter()
            .enumerate()
            .map(|(r, &g)| {
                let mut mean = vec![0.0; n];
                for row in features[synapse_of[r]].chunks(n).take(samples) {
                    mean.iter_mut().zip(row).for_each(|(m, x)| *m += x / samples as f64);
                }
                let rule = &model.synapse_groups[g];
                let ObjRef::Population(post) = rule.post else { unreachable!("resolve checks") };
                let mut j = [model.populations[post].bias[0], model.populations[post].bias[1]];
                for (s, w) in rule.synapses.iter().zip(&weights[r]) {
                    j[s.post as usize] += w * mean[s.pre as usize];
                }
                j
            })
            .collect()
    }

    /// The current at which each motor neuron's rate extrapolates to zero, calibrated:
    /// well above threshold a LIF neuron fires at about (J − J₀)/τ_rc with J₀ ≈ ½, so
    /// taking a share u of J̄ − J₀ off its mean current J̄ leaves (1 − u) of its spikes.
    /// J₀ is searched per neuron until half inhibition leaves half the spikes.
    fn calibrate_offsets(
        &self,
        demos: &[Demo],
        drive: &[[f64; 2]],
        run: &Runner,
        progress: &mut dyn FnMut(usize),
    ) -> Result<Vec<[f64; 2]>, Diagnostic> {
        let mut search = searches(demos, || Search::new(0.5, |x, up| if up { x + 0.5 } else { x - 0.5 }));
        let inhibit = |search: &[[Search; 2]]| -> Vec<[f64; 2]> {
            search.iter().zip(drive).map(|(s, d)| [0, 1].map(|j| -0.5 * (d[j] - s[j].now).max(0.0))).collect()
        };
        let mut rounds = 0;
        while rounds < self.calibrate && search.iter().flatten().any(|s| !s.done) {
            let r = run(&inhibit(&search))?;
            observe(&mut search, &r, demos, 0.5);
            rounds += 1;
            progress(rounds);
        }
        Ok(search.iter().map(|s| [s[0].best(), s[1].best()]).collect())
    }

    /// Writes the inhibition J̄ − J₀ per neuron (`full`) into the transforms of the
    /// connections from the `disinhibit` input (whose output 1 is full inhibition).
    fn set_inhibition(&self, model: &Model, built: &mut BuiltModel, full: &[[f64; 2]], report: &mut Report) {
        let Some(src) = self.disinhibit else { return };
        let mut set = 0;
        for (c, conn) in model.connections.iter() {
            let Target::Object(p) = &conn.post else { continue };
            let Some(r) = self.learn.iter().position(|&g| model.synapse_groups[g].post == p.obj) else { continue };
            if conn.pre.obj != ObjRef::Node(src) {
                continue;
            }
            let w = &mut built.connections[c.index()].weights.data;
            for j in 0..2 {
                w[j] = -full[r][j];
            }
            set += 1;
        }
        report.lines.push(format!(
            "disinhibition: {set} connections from `{}`, full inhibition J̄ − J₀ per neuron (J₀ calibrated at half)",
            model.nodes[src].path
        ));
    }

    /// Full inhibition must silence a neuron (a correction the target does not need may
    /// not move its joint), but a drive shaped in time keeps firing at its peaks when
    /// only J̄ − J₀ is taken off: such neurons' inhibition grows (by a quarter until
    /// silent, then bisected) to the least that silences them, at the cost of
    /// proportionality at partial shares.
    fn silence(&self, full: &[[f64; 2]], run: &Runner) -> Result<Vec<[f64; 2]>, Diagnostic> {
        let mut full = full.to_vec();
        // Per neuron: the largest inhibition seen firing and the smallest seen silent.
        let mut bracket: Vec<[(f64, Option<f64>); 2]> = vec![[(0.0, None); 2]; full.len()];
        for _ in 0..self.calibrate {
            let extra: Vec<[f64; 2]> = full.iter().map(|f| [-f[0], -f[1]]).collect();
            let r = run(&extra)?;
            let mut open = false;
            for ((f, b), spikes) in full.iter_mut().zip(bracket.iter_mut()).zip(&r.spikes) {
                for ((f, b), fired) in f.iter_mut().zip(b.iter_mut()).zip(spikes) {
                    if *f == 0.0 {
                        continue;
                    }
                    if fired.is_empty() {
                        b.1 = Some(*f);
                    } else {
                        b.0 = *f;
                    }
                    let next = match b.1 {
                        None => *f * 1.25,
                        Some(hi) if b.0 > 0.0 && hi - b.0 > 0.01 * hi => 0.5 * (b.0 + hi),
                        Some(hi) => hi,
                    };
                    open |= next != *f;
                    *f = next;
                }
            }
            if !open {
                break;
            }
        }
        // Out of rounds mid-bisection: the least inhibition seen silent, not the probe.
        for (f, b) in full.iter_mut().zip(&bracket) {
            for (f, b) in f.iter_mut().zip(b) {
                if let Some(hi) = b.1 {
                    *f = hi;
                }
            }
        }
        Ok(full)
    }

    /// How far the spikes under partial inhibition are from proportional: at each share,
    /// the neuron that misses (1 − u) of its count by the most.
    fn check_inhibition(&self, demos: &[Demo], full: &[[f64; 2]], run: &Runner) -> Result<Vec<String>, Diagnostic> {
        let mut lines = Vec::new();
        for u in [0.25, 0.5, 0.75, 1.0] {
            let extra: Vec<[f64; 2]> = full.iter().map(|f| [-u * f[0], -u * f[1]]).collect();
            let r = run(&extra)?;
            let mut worst = 0.0f64;
            for (k, d) in demos.iter().enumerate() {
                for j in 0..2 {
                    worst = worst.max((r.spikes[k][j].len() as f64 - (1.0 - u) * d.counts[j] as f64).abs());
                }
            }
            lines.push(format!("  inhibited by {u}: worst neuron {worst:.1} spikes off (1 − u) of its count"));
        }
        Ok(lines)
    }

    /// The demonstrations, one per learned rule, and the spikes each asks for.
    fn demonstrations(&self, model: &Model, sources: &mut SourceMap) -> Result<Vec<Demo>, Diagnostic> {
        let ds = Dataset::read(model, self.dataset, sources)?;
        let cols = ds.target_columns(model, self.targets, self.dataset)?;
        let t = &ds.table;
        let times = t.times.clone().unwrap_or_else(|| (0..t.rows).map(|i| i as f64 * model.dt).collect());
        if t.rows < 2 || times[t.rows - 1] <= times[0] {
            return Err(Diagnostic::error("E0214", format!("dataset `{}` is no motion", self.dataset.name))
                .at(self.dataset.span, "it needs at least two rows over a positive time"));
        }
        let width = t.columns.len();
        Ok(cols
            .iter()
            .map(|&c| {
                let values: Vec<f64> = (0..t.rows).map(|r| t.values[r * width + c]).collect();
                let (mut up, mut down) = (0.0, 0.0);
                for d in values.windows(2).map(|w| w[1] - w[0]) {
                    if d > 0.0 {
                        up += d;
                    } else {
                        down -= d;
                    }
                }
                let count = |x: f64| (x / self.step).round() as u64;
                Demo { times: times.clone(), values, counts: [count(up), count(down)] }
            })
            .collect())
    }

    /// For each learned rule, which of the rules' distinct synapses it filters the
    /// activity by; and a rule with each distinct synapse. Rules that share a synapse
    /// share one recording.
    fn synapse_of(&self, model: &Model) -> (Vec<usize>, Vec<SynapseGroupId>) {
        let mut distinct: Vec<SynapseGroupId> = Vec::new();
        let of = self
            .learn
            .iter()
            .map(|&g| {
                let syn = model.synapse_groups[g].synapse;
                match distinct.iter().position(|&d| model.synapse_groups[d].synapse == syn) {
                    Some(i) => i,
                    None => {
                        distinct.push(g);
                        distinct.len() - 1
                    }
                }
            })
            .collect();
        (of, distinct)
    }

    /// The neuron the go-cue points at (the go-neuron a `select_go_neuron` step chose).
    fn go_neuron(&self, built: &BuiltModel, cue: &Cue) -> Result<usize, Diagnostic> {
        let w = &built.connections[self.cue.index()].weights.data;
        let on: Vec<usize> = (0..cue.n).filter(|&i| w[i] != 0.0).collect();
        match on[..] {
            [i] => Ok(i),
            _ => Err(Diagnostic::error("E0505", "the go-cue does not point at one go-neuron")
                .at(self.span, format!("its transform has {} non-zero entries", on.len()))
                .help("choose it first: a `select_go_neuron` step before this one")),
        }
    }

    /// Run the go-cue with the learned rules' weights `weights`, every other input into
    /// their motor neurons off; record the cued population's filtered spikes every
    /// `features` steps when asked.
    #[allow(clippy::too_many_arguments)]
    fn simulate(
        &self,
        model: &Model,
        graph: &Graph,
        built: &BuiltModel,
        cue: &Cue,
        go: usize,
        weights: &[Vec<f64>],
        extra: Option<&[[f64; 2]]>,
        features: Option<u64>,
    ) -> Result<Run, Diagnostic> {
        let mut sim: Simulator<f64> = cue.simulation(model, graph, built, go, &[]);
        let posts: Vec<ObjRef> = self.learn.iter().map(|&g| model.synapse_groups[g].post).collect();
        for (c, conn) in model.connections.iter() {
            if matches!(&conn.post, Target::Object(p) if posts.contains(&p.obj)) {
                sim.set_weights(c, &vec![0.0; built.connections[c.index()].weights.data.len()]);
            }
        }
        for (g, rule) in model.synapse_groups.iter() {
            if posts.contains(&rule.post) && !self.learn.contains(&g) {
                sim.set_synapse_weights(g, &vec![0.0; rule.synapses.len()]);
            }
        }
        for (&g, w) in self.learn.iter().zip(weights) {
            sim.set_synapse_weights(g, w);
        }
        for (r, add) in extra.into_iter().flatten().enumerate() {
            let ObjRef::Population(p) = posts[r] else { unreachable!("resolve checks") };
            let bias = &model.populations[p].bias;
            sim.set_population_bias(p, &[bias[0] + add[0], bias[1] + add[1]]);
        }
        let onset = cue.run_to_onset(&mut sim, (10.0 / model.dt) as usize, self.span)?;
        let (limit, silence) = ((self.limit / model.dt).round() as u64, (self.silence / model.dt).round() as u64);
        let mut filters: Vec<SynapseFilter> = match features {
            Some(every) => {
                let distinct = self.synapse_of(model).1;
                let values = (limit / every) as usize * cue.n * distinct.len();
                if values > MAX_VALUES {
                    return Err(Diagnostic::error(
                        "E0504",
                        format!(
                            "the activity of {} neurons over {} s through {} synapses is too much to hold",
                            cue.n,
                            self.limit,
                            distinct.len()
                        ),
                    )
                    .at(self.span, format!("{values} values, at most {MAX_VALUES}"))
                    .help("a shorter `limit`, or one synapse for every learned rule"));
                }
                distinct.iter().map(|&g| SynapseFilter::new(&built.synapse_groups[g.index()].synapse, cue.n)).collect()
            }
            None => Vec::new(),
        };
        let mut recorded: Vec<Vec<f64>> = vec![Vec::new(); filters.len()];
        let mut spikes: Vec<[Vec<u64>; 2]> = self.learn.iter().map(|_| [Vec::new(), Vec::new()]).collect();
        let mut last = 0;
        loop {
            let k = sim.steps() - onset;
            if k >= limit || k - last > silence {
                break;
            }
            let mut any = false;
            sim.for_each_spike(cue.pop, |_| any = true);
            if any {
                last = k;
            }
            for (r, post) in posts.iter().enumerate() {
                sim.for_each_spike(*post, |j| spikes[r][j.min(1)].push(k));
            }
            if let Some(every) = features {
                let grid = sim.spikes(cue.pop);
                for (f, out) in filters.iter_mut().zip(recorded.iter_mut()) {
                    let y = f.update(&grid);
                    if k % every == every - 1 {
                        out.extend_from_slice(y);
                    }
                }
            }
            sim.step();
        }
        Ok(Run { active_steps: last, spikes, features: recorded })
    }

    /// Ridge weights from the pre neurons `pres` that make their filtered activity follow
    /// `currents`.
    fn solve(
        &self,
        features: &[f64],
        samples: usize,
        n: usize,
        pres: &[usize],
        currents: &[f64],
    ) -> Result<Vec<f64>, Diagnostic> {
        let a = faer::Mat::<f64>::from_fn(samples, pres.len(), |k, i| features[k * n + pres[i]]);
        let targets = Matrix { rows: samples, cols: 1, data: currents.to_vec() };
        let (d, _) = build::solve_decoders(a, &targets, self.reg).map_err(|e| {
            Diagnostic::error("E0505", format!("the primitives' regression failed: {e}"))
                .at(self.span, "this step")
                .help("a larger `reg`")
        })?;
        Ok(d.data)
    }

    fn report(&self, model: &Model, demos: &[Demo], run: &Run, active: f64, rounds: usize) -> Report {
        let mut report = Report::new(self.name);
        let stretch = demos.first().map_or(1.0, |d| d.duration()) / active;
        report.lines.push(format!(
            "activity {active:.2} s after the go-cue: demonstrations of {:.2} s stretched ×{:.3}; {rounds} calibration runs",
            demos.first().map_or(0.0, Demo::duration),
            1.0 / stretch
        ));
        report.lines.push(format!(
            "per rule: demonstrated change (rad), spikes wanted +up/−down, fired, final miss (rad), rms over the motion (rad), step {}",
            self.step
        ));
        for (r, (&g, demo)) in self.learn.iter().zip(demos).enumerate() {
            let want = demo.at(demo.duration());
            let s = &run.spikes[r];
            let got = self.step * (s[0].len() as f64 - s[1].len() as f64);
            // The joint's trajectory against the stretched demonstration, every 10 ms.
            let every = ((0.01 / model.dt).round() as u64).max(1);
            let (mut sq, mut n, mut i) = (0.0, 0usize, [0usize; 2]);
            for k in (0..=run.active_steps).step_by(every as usize) {
                for j in 0..2 {
                    while i[j] < s[j].len() && s[j][i[j]] <= k {
                        i[j] += 1;
                    }
                }
                let pos = self.step * (i[0] as f64 - i[1] as f64);
                sq += (pos - demo.at(k as f64 * model.dt * stretch)).powi(2);
                n += 1;
            }
            let rms = (sq / n.max(1) as f64).sqrt();
            report.lines.push(format!(
                "  {}: {want:+.4}, +{}/−{}, +{}/−{}, {:+.4}, {rms:.4}",
                model.synapse_groups[g].path,
                demo.counts[0],
                demo.counts[1],
                s[0].len(),
                s[1].len(),
                got - want
            ));
            report.errors.push(rms);
        }
        report
    }
}
