//! `scale`, `nmf`, `autoencoder` and `regression`: transforms of connections between
//! nodes fitted from samples of a dataset replay (seed 003's MVC normalisation, muscle
//! synergies, 8-2-8 autoencoder and soft-DTW network). The dataset plays into the model
//! once; the nodes a method reads are recorded every `every` steps, and the fit runs on
//! the recorded samples.

use super::dataset::Dataset;
use super::network::Net;
use super::optimise::{self, Loss};
use super::samples::{self, Samples};
use super::{nmf, softdtw, Report};
use crate::build::{BuiltModel, Matrix};
use crate::diag::Diagnostic;
use crate::ir::{self, ConnectionId, FitLoss, FitMethod, Graph, Model, NodeId, ObjRef, Port, Target};
use crate::source::{SourceMap, Span};
use rand::Rng;
use rand_distr::StandardNormal;

/// Most samples a soft-DTW fit compares (its cost and memory grow with their square:
/// 3 000 samples are three tables of 72 MB and about 0.2 s per evaluation).
const MAX_SOFT_DTW: usize = 3_000;

/// Most sample pairs a soft-DTW fit may compare over all its iterations (about 100 s).
const MAX_PAIRS: f64 = 1e11;

/// Most sample evaluations a fit may make (samples × iterations × starts): a model that
/// asks for days of optimisation is refused, not run.
const MAX_EVALUATIONS: f64 = 2e9;

pub struct Fit<'a> {
    pub name: &'a str,
    pub dataset: &'a ir::Dataset,
    pub learn: &'a [ConnectionId],
    pub inputs: &'a [NodeId],
    pub every: usize,
    pub method: &'a FitMethod,
    pub span: Span,
}

fn pre_node(model: &Model, c: ConnectionId) -> NodeId {
    match model.connections[c].pre.obj {
        ObjRef::Node(n) => n,
        _ => unreachable!("checked at resolve: from a node"),
    }
}

/// The pre's samples of connection `c` as the connection takes them (its channel
/// selection), `m × size`.
fn taken(model: &Model, c: ConnectionId, rec: &[f64], m: usize) -> (Vec<f64>, usize) {
    let conn = &model.connections[c];
    let full = model.nodes[pre_node(model, c)].size_out;
    match &conn.pre.select {
        None => (rec.to_vec(), full),
        Some(sel) => ((0..m).flat_map(|i| sel.iter().map(move |&j| rec[i * full + j])).collect(), sel.len()),
    }
}

impl Fit<'_> {
    pub fn run(
        &self,
        model: &Model,
        graph: &Graph,
        built: &mut BuiltModel,
        sources: &mut SourceMap,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<Report, Diagnostic> {
        let data = Dataset::read(model, self.dataset, sources)?;
        let targets = match self.method {
            FitMethod::Regression { targets, .. } => Some(*targets),
            _ => None,
        };
        let driven = data.driven(self.inputs, targets);
        let target_cols = match targets {
            Some(t) => data.target_columns(model, t, self.dataset)?,
            None => Vec::new(),
        };
        let mut report = Report::new(self.name);
        let mut record = |nodes: &[NodeId], cols: &[usize]| {
            samples::record(model, graph, built, &data, &driven, nodes, cols, self.every, self.dataset, progress)
        };
        match *self.method {
            FitMethod::Scale => {
                let pres: Vec<NodeId> = self.learn.iter().map(|&c| pre_node(model, c)).collect();
                let s = record(&pres, &[])?;
                for (k, &c) in self.learn.iter().enumerate() {
                    let (x, n) = taken(model, c, &s.values[k], s.m);
                    let max: Vec<f64> =
                        (0..n).map(|j| (0..s.m).map(|i| x[i * n + j]).fold(f64::NEG_INFINITY, f64::max)).collect();
                    let conn = &model.connections[c];
                    if let Some(j) = max.iter().position(|v| *v <= 0.0) {
                        return Err(Diagnostic::error(
                            "E0804",
                            format!("cannot scale `{}`: channel {j} of its pre is never positive", conn.path),
                        )
                        .at(conn.span, "this connection"));
                    }
                    let w = &mut built.connections[c.index()].weights;
                    *w = Matrix::zeros(n, n);
                    for (j, m) in max.iter().enumerate() {
                        w.data[j * n + j] = 1.0 / m;
                    }
                    report.lines.push(format!("{}: {} samples, largest values {}", conn.path, s.m, list(&max)));
                }
            }
            FitMethod::Nmf { iterations, tol } => {
                let c = self.learn[0];
                let s = record(&[pre_node(model, c)], &[])?;
                let (x, n) = taken(model, c, &s.values[0], s.m);
                let conn = &model.connections[c];
                let k = conn.post_size();
                let fail = |why: String| {
                    Diagnostic::error("E0804", format!("cannot factor the samples of `{}`: {why}", conn.path))
                        .at(conn.span, "this connection")
                };
                self.bound(s.m, iterations)?;
                let f = nmf::factor(&x, s.m, n, k, iterations, tol).map_err(fail)?;
                // H (k × n) is S_Mᵀ; the transform is pinv(S_M) (k × n).
                let s_m: Vec<f64> = (0..n * k).map(|ij| f.h[(ij % k) * n + ij / k]).collect();
                let p = nmf::pinv(&s_m, n, k).map_err(fail)?;
                built.connections[c.index()].weights = Matrix { rows: k, cols: n, data: p };
                report.lines.push(format!(
                    "{}: {} samples × {n} channels, {k} synergies, {} iterations, reconstruction error {:.6}, VAF {:.4}",
                    conn.path,
                    s.m,
                    f.iterations,
                    f.error,
                    nmf::vaf(&x, f.error)
                ));
                for q in 0..k {
                    report.lines.push(format!("synergy {q}: {}", list(&f.h[q * n..(q + 1) * n])));
                }
                report.errors.push(f.error);
            }
            FitMethod::Autoencoder { iterations, restarts } => {
                let code = match &model.connections[self.learn[0]].post {
                    Target::Object(e) if e.port == Port::Value => match e.obj {
                        ObjRef::Node(n) => n,
                        _ => unreachable!("checked at resolve: into a node"),
                    },
                    _ => unreachable!("checked at resolve: into a node"),
                };
                let net = Net::new(model, built, self.learn, code, self.span)?;
                let s = record(&net.sources, &[])?;
                let input = pre_node(model, self.learn[0]);
                let at = net.sources.iter().position(|&n| n == input).expect("the first pre is a source");
                let (x, n) = taken(model, self.learn[0], &s.values[at], s.m);
                self.bound(s.m, iterations.saturating_mul(restarts))?;
                let ae = Autoencoder { net: &net, s: &s, x: &x, n, k: model.nodes[code].size_out };
                let mut rng = crate::rng::stream(model.seed, &format!("train/{}", self.name));
                let mut best: Option<(Vec<f64>, f64)> = None;
                for _ in 0..restarts {
                    let start = ae.random_start(&mut rng);
                    let (p, v) = optimise::minimise(&ae, start, iterations);
                    if best.as_ref().is_none_or(|b| v < b.1) {
                        best = Some((p, v));
                    }
                }
                let (p, v) = best.expect("at least one restart");
                net.store(&p, built);
                let rms = (2.0 * v / n as f64).sqrt();
                report.lines.push(format!(
                    "{}: {} samples, best of {restarts} starts, reconstruction rms error {rms:.5}",
                    model.nodes[code].path, s.m
                ));
                report.errors.push(rms);
            }
            FitMethod::Regression { output, loss, iterations, warm_start, reg, .. } => {
                let net = Net::new(model, built, self.learn, output, self.span)?;
                let s = record(&net.sources, &target_cols)?;
                let width = target_cols.len();
                if matches!(loss, FitLoss::SoftDtw { .. }) && s.m > MAX_SOFT_DTW {
                    return Err(Diagnostic::error(
                        "E0504",
                        format!("soft-DTW over {} samples is too slow (at most {MAX_SOFT_DTW})", s.m),
                    )
                    .at(self.span, "this step")
                    .help("sample less often (`every`)"));
                }
                let mut rng = crate::rng::stream(model.seed, &format!("train/{}", self.name));
                let passes = if warm_start && loss != FitLoss::Mse { 2 } else { 1 };
                self.bound(s.m, iterations * passes)?;
                // Soft-DTW compares every pair of samples at every evaluation.
                if matches!(loss, FitLoss::SoftDtw { .. }) && (s.m as f64).powi(2) * iterations as f64 > MAX_PAIRS {
                    return Err(Diagnostic::error(
                        "E0504",
                        format!("soft-DTW over {} samples × {iterations} iterations is too long", s.m),
                    )
                    .at(self.span, "this step")
                    .help(format!("samples² × iterations may be at most {MAX_PAIRS:e}: sample less often (`every`)")));
                }
                let mut p = start(&net, &mut rng);
                let fit = Regression { net: &net, s: &s, width, loss: FitLoss::Mse, reg };
                if warm_start || loss == FitLoss::Mse {
                    p = optimise::minimise(&fit, p, iterations).0;
                }
                if let FitLoss::SoftDtw { .. } = loss {
                    let fit = Regression { loss, ..fit };
                    let (q, d) = optimise::minimise(&fit, p, iterations);
                    p = q;
                    report.lines.push(format!("{}: soft-DTW divergence {d:.4}", model.nodes[output].path));
                }
                net.store(&p, built);
                let rms = fit.rms(&p);
                report.lines.push(format!(
                    "{}: {} samples, rms error against the targets {rms:.4}",
                    model.nodes[output].path, s.m
                ));
                report.errors.push(rms);
            }
        }
        Ok(report)
    }
}

impl Fit<'_> {
    /// Refuse a fit of `m` samples over `iterations` (all starts) above [`MAX_EVALUATIONS`]
    /// (L-BFGS evaluates the loss about once or twice an iteration).
    fn bound(&self, m: usize, iterations: usize) -> Result<(), Diagnostic> {
        let work = m as f64 * iterations as f64;
        if work <= MAX_EVALUATIONS {
            return Ok(());
        }
        Err(Diagnostic::error(
            "E0504",
            format!("{m} samples × {iterations} iterations is more than the {MAX_EVALUATIONS:e} a fit may take"),
        )
        .at(self.span, "this step")
        .help("sample less often (`every`), or lower `iterations` or `restarts`"))
    }
}

fn list(v: &[f64]) -> String {
    format!("[{}]", v.iter().map(|x| format!("{x:.4}")).collect::<Vec<_>>().join(", "))
}

/// The recorded sources of sample `i` (recorded in the order of [`Net::sources`]).
fn sources_at(s: &Samples, i: usize) -> Vec<&[f64]> {
    s.values
        .iter()
        .map(|v| {
            let w = v.len() / s.m;
            &v[i * w..(i + 1) * w]
        })
        .collect()
}

/// A starting point: the model's own transforms, except that an all-zero transform into
/// a hidden unit (a saddle: its units would stay identical) starts at random weights of
/// variance 1/fan-in, seeded by the model seed and the step name.
fn start(net: &Net, rng: &mut impl Rng) -> Vec<f64> {
    let mut p = net.initial();
    for (k, u) in net.units.iter().enumerate() {
        if k == net.output {
            continue;
        }
        let fan_in: usize = u.edges.iter().map(|e| e.cols).sum();
        for e in &u.edges {
            if let Some(o) = e.param {
                let w = &mut p[o..o + e.rows * e.cols];
                if w.iter().all(|v| *v == 0.0) {
                    for v in w.iter_mut() {
                        *v = rng.sample::<f64, _>(StandardNormal) / (fan_in as f64).sqrt();
                    }
                }
            }
        }
    }
    p
}

/// The encoder's parameters (the network's), then the decoder's `n × k` weights and `n`
/// biases. Loss: half the mean squared reconstruction error.
struct Autoencoder<'a> {
    net: &'a Net,
    s: &'a Samples,
    x: &'a [f64],
    n: usize,
    k: usize,
}

impl Autoencoder<'_> {
    fn random_start(&self, rng: &mut impl Rng) -> Vec<f64> {
        let fan: usize = self.net.units[self.net.output].edges.iter().map(|e| e.cols).sum();
        let mut p: Vec<f64> =
            (0..self.net.len).map(|_| rng.sample::<f64, _>(StandardNormal) / (fan as f64).sqrt()).collect();
        p.extend((0..self.n * self.k).map(|_| rng.sample::<f64, _>(StandardNormal) / (self.k as f64).sqrt()));
        p.extend(std::iter::repeat_n(0.0, self.n));
        p
    }
}

impl Loss for Autoencoder<'_> {
    fn eval(&self, p: &[f64]) -> (f64, Vec<f64>) {
        let (n, k, len) = (self.n, self.k, self.net.len);
        let (wo, bo) = (&p[len..len + n * k], &p[len + n * k..]);
        let mut grad = vec![0.0; p.len()];
        let mut loss = 0.0;
        for i in 0..self.s.m {
            let src = sources_at(self.s, i);
            let pass = self.net.forward(&p[..len], &src);
            let a = &pass.output[self.net.output];
            let x = &self.x[i * n..(i + 1) * n];
            let mut d_a = vec![0.0; k];
            for r in 0..n {
                let y: f64 = bo[r] + (0..k).map(|c| wo[r * k + c] * a[c]).sum::<f64>();
                let e = y - x[r];
                loss += 0.5 * e * e;
                grad[len + n * k + r] += e;
                for c in 0..k {
                    grad[len + r * k + c] += e * a[c];
                    d_a[c] += e * wo[r * k + c];
                }
            }
            self.net.backward(&p[..len], &src, &pass, &d_a, &mut grad[..len]);
        }
        let m = self.s.m as f64;
        grad.iter_mut().for_each(|g| *g /= m);
        (loss / m, grad)
    }
}

/// The network's output against the targets, by mean squared error or soft-DTW.
#[derive(Clone, Copy)]
struct Regression<'a> {
    net: &'a Net,
    s: &'a Samples,
    width: usize,
    loss: FitLoss,
    /// Weight decay: `reg · Σ p²` is added to the loss.
    reg: f64,
}

impl Regression<'_> {
    fn outputs(&self, p: &[f64]) -> Vec<(Vec<f64>, super::network::Pass)> {
        (0..self.s.m)
            .map(|i| {
                let pass = self.net.forward(p, &sources_at(self.s, i));
                (pass.output[self.net.output].clone(), pass)
            })
            .collect()
    }

    /// Root mean squared error of the output against the targets.
    fn rms(&self, p: &[f64]) -> f64 {
        let w = self.width;
        let sum: f64 = self
            .outputs(p)
            .iter()
            .enumerate()
            .map(|(i, (y, _))| {
                y.iter().zip(&self.s.targets[i * w..(i + 1) * w]).map(|(a, b)| (a - b).powi(2)).sum::<f64>()
            })
            .sum();
        (sum / (self.s.m * w) as f64).sqrt()
    }
}

impl Loss for Regression<'_> {
    fn eval(&self, p: &[f64]) -> (f64, Vec<f64>) {
        let (m, w) = (self.s.m, self.width);
        let outs = self.outputs(p);
        let mut grad = vec![0.0; p.len()];
        // dL/dy per sample and channel.
        let (loss, d) = match self.loss {
            FitLoss::Mse => {
                let mut loss = 0.0;
                let mut d = vec![0.0; m * w];
                for (i, (y, _)) in outs.iter().enumerate() {
                    for c in 0..w {
                        let e = y[c] - self.s.targets[i * w + c];
                        loss += e * e / (m * w) as f64;
                        d[i * w + c] = 2.0 * e / (m * w) as f64;
                    }
                }
                (loss, d)
            }
            FitLoss::SoftDtw { gamma } => {
                // One sequence per output channel; the divergence summed over channels and
                // divided by the samples, so that its scale does not grow with the data.
                let mut loss = 0.0;
                let mut d = vec![0.0; m * w];
                for c in 0..w {
                    let y: Vec<f64> = outs.iter().map(|(y, _)| y[c]).collect();
                    let t: Vec<f64> = (0..m).map(|i| self.s.targets[i * w + c]).collect();
                    let (v, g) = softdtw::divergence_and_grad(&y, &t, gamma);
                    loss += v / m as f64;
                    for (i, gi) in g.iter().enumerate() {
                        d[i * w + c] = gi / m as f64;
                    }
                }
                (loss, d)
            }
        };
        for (i, (_, pass)) in outs.iter().enumerate() {
            self.net.backward(p, &sources_at(self.s, i), pass, &d[i * w..(i + 1) * w], &mut grad);
        }
        let decay: f64 = p.iter().map(|v| v * v).sum::<f64>() * self.reg;
        for (g, v) in grad.iter_mut().zip(p) {
            *g += 2.0 * self.reg * v;
        }
        (loss + decay, grad)
    }
}
