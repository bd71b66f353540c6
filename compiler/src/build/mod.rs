//! The build: every number of a model — each random choice, each solved weight, each
//! discretised synapse and filter — in a [`BuiltModel`], as Nengo's builder writes its
//! built parameters. Later stages (training, the simulator, the code generator) read
//! numbers only from here; training writes its results back here.
//!
//! For each ensemble (Nengo 4.1's `build_ensemble`): encoders (spread on the sphere,
//! normalised), max rates and intercepts → gain and bias, evaluation points (Nengo's count
//! rule, scaled by the radius), initial voltages U(0, 1). For each connection decoded from
//! an ensemble: activities at the evaluation points, targets `f(points)`, decoders by
//! regularised least squares exactly as Nengo's `LstsqL2` (σ = reg·max A, λ = m·σ²,
//! Cholesky on the primal or, when there are fewer points than neurons, the dual form),
//! then the transform folded in: weights = transform · decoders.
//!
//! Connections from one ensemble with the same evaluation points and regularisation share
//! one Cholesky factorisation (Nengo refactors per connection): a controller decodes many
//! functions from the same ensembles, so this is most of the build time saved.
//!
//! Randomness: each object has streams derived from the model seed and its path (an
//! explicit `seed` replaces the model seed for that object); each purpose (encoders,
//! rates, intercepts, points, voltages) has its own stream, so changing the number of
//! evaluation points does not change the encoders.
//!
//! Synapses (of connections, synapse groups, probes and PES activity filters) are
//! discretised at the model's step ([`synapse`]); filter nodes get their designs
//! ([`filters`]).

pub mod dists;
pub mod filters;
pub mod neurons;
pub mod report;
mod solve;
pub mod synapse;

pub use synapse::DiscreteSynapse;

use crate::diag::{self, Diagnostic, Diagnostics};
use crate::ir::{self, Dist, Model, NeuronType, NodeKind, ObjRef, Points, Port, Solver, Transform};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::collections::HashMap;

/// Row-major dense matrix.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Matrix {
    pub rows: usize,
    pub cols: usize,
    pub data: Vec<f64>,
}

impl Matrix {
    pub fn zeros(rows: usize, cols: usize) -> Matrix {
        Matrix { rows, cols, data: vec![0.0; rows * cols] }
    }
    pub fn at(&self, r: usize, c: usize) -> f64 {
        self.data[r * self.cols + c]
    }
    pub fn row(&self, r: usize) -> &[f64] {
        &self.data[r * self.cols..(r + 1) * self.cols]
    }
}

#[derive(Debug, Clone, Serialize)]
pub struct BuiltEnsemble {
    /// Unit-length encoders, `n × d`.
    pub encoders: Matrix,
    /// `encoders · gain / radius`, what multiplies the decoded input.
    pub scaled_encoders: Matrix,
    pub gain: Vec<f64>,
    pub bias: Vec<f64>,
    pub max_rates: Vec<f64>,
    pub intercepts: Vec<f64>,
    /// Evaluation points, `m × d`, already scaled by the radius.
    pub eval_points: Matrix,
    pub initial_voltage: Vec<f64>,
}

#[derive(Debug, Clone, Serialize)]
pub struct BuiltPopulation {
    pub initial_voltage: Vec<f64>,
}

#[derive(Debug, Clone, Serialize)]
pub struct BuiltConnection {
    /// What multiplies the pre quantity: for decoded connections `rows × n_pre`
    /// (transform · decoders), otherwise the dense transform `rows × size_mid`.
    pub weights: Matrix,
    /// Decoders before the transform (`size_mid × n_pre`), for decoded connections.
    pub decoders: Option<Matrix>,
    /// Solver RMSE per decoded dimension at the evaluation points.
    pub rmse: Option<Vec<f64>>,
    pub synapse: DiscreteSynapse,
    /// The PES rule's filter of the pre activities, for learned connections.
    pub pes_synapse: Option<DiscreteSynapse>,
}

#[derive(Debug, Clone, Serialize)]
pub struct BuiltNode {
    /// Designs of a filter node's chain, in order (empty for other nodes).
    pub filters: Vec<filters::Design>,
}

#[derive(Debug, Clone, Serialize)]
pub struct BuiltProbe {
    /// Decoders (`size × n`) of a probe on an ensemble's value, as Nengo solves them for
    /// a probe (identity at the ensemble's points, default regularisation).
    pub decoders: Option<Matrix>,
    pub synapse: DiscreteSynapse,
}

#[derive(Debug, Clone, Serialize)]
pub struct BuiltSynapseGroup {
    /// Weight of each synapse, in the IR's order; training may change them.
    pub weights: Vec<f64>,
    pub synapse: DiscreteSynapse,
}

#[derive(Debug, Clone, Serialize)]
pub struct BuiltModel {
    pub ensembles: Vec<BuiltEnsemble>,
    pub populations: Vec<BuiltPopulation>,
    pub nodes: Vec<BuiltNode>,
    pub connections: Vec<BuiltConnection>,
    pub probes: Vec<BuiltProbe>,
    pub synapse_groups: Vec<BuiltSynapseGroup>,
}

/// Streams of one object for one purpose.
fn stream(model: &Model, path: &str, seed: Option<u64>, purpose: &str) -> ChaCha8Rng {
    match seed {
        Some(s) => crate::rng::stream(s, purpose),
        None => crate::rng::stream(model.seed, &format!("{path}/{purpose}")),
    }
}

/// Nengo's default number of evaluation points.
pub fn default_eval_count(n_neurons: usize, dims: usize) -> usize {
    (500 * dims).clamp(750, 2500).max(2 * n_neurons)
}

fn points(p: &Points, n: usize, d: usize, rng: &mut ChaCha8Rng) -> Vec<f64> {
    match p {
        Points::Sphere => dists::scattered(n, d, true, rng),
        Points::Ball => dists::scattered(n, d, false, rng),
        Points::Shell { inner, outer, share } => dists::shell(n, d, *inner, *outer, *share, rng),
        Points::Each { dist } => dists::sample_dist(dist, n * d, rng),
        Points::Given { values, .. } => values.clone(),
    }
}

/// Most bytes the build of one ensemble may need (its points, their activities, the
/// solver's Gram matrix, encoders): a larger ensemble is refused up front, by a
/// diagnostic naming the figure, instead of failing an allocation.
const MAX_BUILD_BYTES: f64 = 8.0 * (1u64 << 30) as f64;

/// What building `e` with `m` evaluation points needs, refused above [`MAX_BUILD_BYTES`].
fn check_memory(e: &ir::Ensemble, m: usize) -> Result<(), Diagnostic> {
    let (n, d, m) = (e.n_neurons as f64, e.dims as f64, m as f64);
    let bytes = 8.0 * (m * d + m * n + n.min(m).powi(2) + 2.0 * n * d);
    if bytes <= MAX_BUILD_BYTES {
        return Ok(());
    }
    let gib = |b: f64| format!("{:.1} GiB", b / (1u64 << 30) as f64);
    Err(Diagnostic::error(
        "E0805",
        format!(
            "ensemble `{}`: {} neurons × {} evaluation points need {} to build (at most {})",
            e.path,
            e.n_neurons,
            m,
            gib(bytes),
            gib(MAX_BUILD_BYTES)
        ),
    )
    .at(e.span, "too large to build")
    .help("split it into smaller ensembles, or give fewer evaluation points (`eval_count`)"))
}

/// Arithmetic the scalar point sampling may do for one ensemble: about 6 s on this kind of
/// machine. Spreading n points over the sphere in d dimensions rotates them by a random
/// orthogonal matrix (Gram–Schmidt, 2d³) and multiplies (n·d²).
const MAX_SAMPLING_OPS: f64 = 2e10;
/// Arithmetic the decoder solve may do for one ensemble (the activities, m·n·d, and the
/// Gram matrix, m·n·min(n, m), in faer's blocked kernels): minutes at most.
const MAX_SOLVE_OPS: f64 = 5e12;

/// What building `e` with `m` evaluation points costs in time, refused above the limits.
fn check_work(e: &ir::Ensemble, m: usize) -> Result<(), Diagnostic> {
    let (n, d, mf) = (e.n_neurons as f64, e.dims as f64, m as f64);
    let sampling = |p: &Points, count: f64| match p {
        Points::Sphere | Points::Ball | Points::Shell { .. } if e.dims > 1 => 2.0 * d.powi(3) + count * d * d,
        _ => 0.0,
    };
    let ops = sampling(&e.encoders, n) + sampling(&e.eval_points, mf);
    if ops > MAX_SAMPLING_OPS {
        return Err(Diagnostic::error(
            "E0805",
            format!(
                "ensemble `{}`: spreading {} encoders and {m} evaluation points in {} dimensions takes {ops:.1e} operations (at most {MAX_SAMPLING_OPS:.0e})",
                e.path, e.n_neurons, e.dims
            ),
        )
        .at(e.span, "too many dimensions to sample")
        .help("use fewer dimensions (several ensembles of a few each), or give `encoders` and `eval_points` as matrices"));
    }
    let solve = mf * n * d + mf * n * n.min(mf);
    if solve > MAX_SOLVE_OPS {
        return Err(Diagnostic::error(
            "E0805",
            format!(
                "ensemble `{}`: {} neurons × {m} evaluation points take {solve:.1e} operations to solve for decoders (at most {MAX_SOLVE_OPS:.0e})",
                e.path, e.n_neurons
            ),
        )
        .at(e.span, "too large to build")
        .help("split it into smaller ensembles, or give fewer evaluation points (`eval_count`)"));
    }
    Ok(())
}

fn build_ensemble(model: &Model, e: &ir::Ensemble) -> Result<BuiltEnsemble, Diagnostic> {
    let (n, d) = (e.n_neurons, e.dims);
    let m = match &e.eval_points {
        Points::Given { rows, .. } => *rows,
        _ => e.eval_count.unwrap_or_else(|| default_eval_count(n, d)),
    };
    check_memory(e, m)?;
    check_work(e, m)?;
    let mut enc = points(&e.encoders, n, d, &mut stream(model, &e.path, e.seed, "encoders"));
    if e.normalize_encoders {
        for row in enc.chunks_mut(d) {
            let norm = row.iter().map(|x| x * x).sum::<f64>().sqrt();
            if norm == 0.0 {
                return Err(Diagnostic::error("E0801", format!("ensemble `{}` has a zero-length encoder", e.path))
                    .at(e.span, "cannot normalise")
                    .help("give every neuron a non-zero encoder, or set `normalize_encoders = false`"));
            }
            row.iter_mut().for_each(|x| *x /= norm);
        }
    }
    let (gain, bias, max_rates, intercepts) = match &e.gain_bias {
        Some((g, b)) => (g.clone(), b.clone(), vec![f64::NAN; n], vec![f64::NAN; n]),
        None => {
            let max_rates = sample_scalar(&e.max_rates, n, &mut stream(model, &e.path, e.seed, "max_rates"));
            let intercepts = sample_scalar(&e.intercepts, n, &mut stream(model, &e.path, e.seed, "intercepts"));
            let mut gain = Vec::with_capacity(n);
            let mut bias = Vec::with_capacity(n);
            for i in 0..n {
                let Some((g, b)) = neurons::gain_bias(&e.neuron, max_rates[i], intercepts[i]) else {
                    return Err(Diagnostic::error(
                        "E0802",
                        format!(
                            "ensemble `{}`: neuron {i} has no valid gain (max rate {:.1} Hz, intercept {:.3})",
                            e.path, max_rates[i], intercepts[i]
                        ),
                    )
                    .at(e.span, "tuning cannot be met")
                    .help("keep intercepts below 1 and max rates below 1/tau_ref"));
                };
                gain.push(g);
                bias.push(b);
            }
            (gain, bias, max_rates, intercepts)
        }
    };
    let mut scaled = enc.clone();
    for (i, row) in scaled.chunks_mut(d).enumerate() {
        let s = gain[i] / e.radius;
        row.iter_mut().for_each(|x| *x *= s);
    }
    let mut ep = points(&e.eval_points, m, d, &mut stream(model, &e.path, e.seed, "eval_points"));
    ep.iter_mut().for_each(|x| *x *= e.radius);
    let mut vrng = stream(model, &e.path, e.seed, "voltage");
    let initial_voltage = dists::sample_dist(&Dist::Uniform { low: 0.0, high: 1.0 }, n, &mut vrng);
    Ok(BuiltEnsemble {
        encoders: Matrix { rows: n, cols: d, data: enc },
        scaled_encoders: Matrix { rows: n, cols: d, data: scaled },
        gain,
        bias,
        max_rates,
        intercepts,
        eval_points: Matrix { rows: m, cols: d, data: ep },
        initial_voltage,
    })
}

fn sample_scalar(d: &Dist, n: usize, rng: &mut ChaCha8Rng) -> Vec<f64> {
    dists::sample_dist(d, n, rng)
}

/// Activities of an ensemble's neurons at points (`m × d`): `m × n`, row-major.
pub fn activities(e: &ir::Ensemble, b: &BuiltEnsemble, points: &Matrix) -> Matrix {
    let a = activity_columns(e, b, points);
    let mut m = Matrix::zeros(points.rows, e.n_neurons);
    for (p, row) in m.data.chunks_mut(e.n_neurons.max(1)).enumerate() {
        for (i, x) in row.iter_mut().enumerate() {
            *x = a[(p, i)];
        }
    }
    m
}

/// [`activities`] in the solver's layout (faer, column-major), filled in place: no
/// transposing copy of a row-major matrix (that copy and its page faults were a tenth of
/// building softgrasp). The same values: each is computed on its own.
pub fn activity_columns(e: &ir::Ensemble, b: &BuiltEnsemble, points: &Matrix) -> faer::Mat<f64> {
    let (m, d) = (points.rows, e.dims);
    // Nengo: x·(encoders/radius), then gain·x + bias. One column (neuron) at a time,
    // each pass over all points, from the points held dimension by dimension: the same
    // operations in the same order on every element as a dot product per element.
    let enc: Vec<f64> = b.encoders.data.iter().map(|v| v / e.radius).collect();
    let by_dim: Vec<f64> = (0..d).flat_map(|k| (0..m).map(move |p| points.data[p * d + k])).collect();
    let mut a = faer::Mat::<f64>::zeros(m, e.n_neurons);
    for i in 0..e.n_neurons {
        let col = a.col_mut(i).try_as_col_major_mut().expect("faer columns are contiguous").as_slice_mut();
        for (k, x) in by_dim.chunks_exact(m.max(1)).enumerate().take(d) {
            let w = enc[i * d + k];
            col.iter_mut().zip(x).for_each(|(c, x)| *c += x * w);
        }
        let (gain, bias) = (b.gain[i], b.bias[i]);
        col.iter_mut().for_each(|c| *c = gain * *c + bias);
        neurons::rates_in_place(&e.neuron, col);
    }
    a
}

/// Build the whole model. Errors (each at the offending object) go to `diags`.
pub fn build(model: &Model, diags: &mut Diagnostics) -> diag::Result<BuiltModel> {
    let mut errors = Vec::new();
    let mut ensembles = Vec::with_capacity(model.ensembles.len());
    for e in model.ensembles.values() {
        match build_ensemble(model, e) {
            Ok(b) => ensembles.push(b),
            Err(d) => errors.push(d),
        }
    }
    if !errors.is_empty() {
        return Err(report(errors, diags));
    }
    let populations = model
        .populations
        .values()
        .map(|p| {
            let mut r = stream(model, &p.path, p.seed, "voltage");
            BuiltPopulation {
                initial_voltage: dists::sample_dist(&Dist::Uniform { low: 0.0, high: 1.0 }, p.size, &mut r),
            }
        })
        .collect();
    // One task per shared factorisation (an ensemble's activities at its own points and
    // a regularisation): factorise, decode every connection and probe that uses it, drop
    // it. Tasks run on all cores, largest first; only one factorisation per thread is
    // alive at a time (a million neurons' at once would need tens of gigabytes), and
    // freed matrices are reused rather than faulted in afresh. Results do not depend on
    // the thread count: each task runs on one thread.
    let mut jobs = Vec::new();
    for (i, c) in model.connections.values().enumerate() {
        let key = match (c.pre.obj, c.pre.port, &c.eval_points, c.solver) {
            (ObjRef::Ensemble(e), Port::Value, None, Solver::LstsqL2 { reg }) => Some((e.index(), reg.to_bits())),
            _ => None,
        };
        jobs.push((key, Job::Conn(i, c)));
    }
    for (i, p) in model.probes.iter().enumerate() {
        if let (ObjRef::Ensemble(eid), ir::ProbeWhat::Value) = (p.obj, p.what) {
            let job = Decode {
                ens: eid,
                select: p.select.as_deref(),
                function: None,
                size_out: p.size,
                points: None,
                reg: 0.1,
                span: p.span,
                what: &p.name,
            };
            jobs.push((Some((eid.index(), job.reg.to_bits())), Job::Probe(i, job)));
        }
    }
    let mut tasks: Vec<(Option<Key>, Vec<Job>)> = Vec::new();
    let mut task_of: HashMap<Key, usize> = HashMap::new();
    for (key, job) in jobs {
        match key {
            Some(k) => {
                let t = *task_of.entry(k).or_insert_with(|| {
                    tasks.push((Some(k), Vec::new()));
                    tasks.len() - 1
                });
                tasks[t].1.push(job);
            }
            None => tasks.push((None, vec![job])),
        }
    }
    // About m·n², the Gram product's work: of the ensemble factorised (for points of a
    // connection's own, as if they were the ensemble's), 0 for the rest.
    let cost = |(key, jobs): &(Option<Key>, Vec<Job>)| {
        let e = key.map(|(e, _)| e).or_else(|| match jobs.first() {
            Some(Job::Conn(_, c)) if c.pre.port == Port::Value => match c.pre.obj {
                ObjRef::Ensemble(e) => Some(e.index()),
                _ => None,
            },
            _ => None,
        });
        e.map_or(0, |e| ensembles[e].eval_points.rows * ensembles[e].gain.len().pow(2))
    };
    tasks.sort_by_key(|t| std::cmp::Reverse(cost(t)));
    let done = par_map(tasks, |(key, jobs)| {
        let factored = key.map(|(e, reg)| {
            let a = activity_columns(&model.ensembles[ir::Id::new(e)], &ensembles[e], &ensembles[e].eval_points);
            solve::Factored::from_columns(a, f64::from_bits(reg))
        });
        let shared = factored.as_ref();
        jobs.into_iter()
            .map(|job| match job {
                Job::Conn(i, c) => Done::Conn(i, build_connection(model, &ensembles, c, shared)),
                Job::Probe(i, job) => Done::Probe(i, decode(model, &ensembles, job, shared).map(|(d, _)| d)),
            })
            .collect::<Vec<_>>()
    });
    let mut conn_out: Vec<Option<Result<BuiltConnection, Diagnostic>>> = vec![None; model.connections.len()];
    let mut probe_out: Vec<Option<Result<Matrix, Diagnostic>>> = vec![None; model.probes.len()];
    for d in done.into_iter().flatten() {
        match d {
            Done::Conn(i, r) => conn_out[i] = Some(r),
            Done::Probe(i, r) => probe_out[i] = Some(r),
        }
    }
    let probes: Vec<Option<Matrix>> = probe_out
        .into_iter()
        .map(|slot| match slot {
            Some(Err(d)) => {
                errors.push(d);
                None
            }
            slot => slot.and_then(Result::ok),
        })
        .collect();
    let mut connections = Vec::with_capacity(model.connections.len());
    for r in conn_out.into_iter().flatten() {
        match r {
            Ok(b) => connections.push(b),
            Err(d) => errors.push(d),
        }
    }
    if errors.is_empty() {
        let dt = model.dt;
        let probes = model
            .probes
            .iter()
            .zip(probes)
            .map(|(p, decoders)| BuiltProbe { decoders, synapse: DiscreteSynapse::new(p.synapse, dt) })
            .collect();
        let nodes = model
            .nodes
            .values()
            .map(|n| BuiltNode {
                filters: match &n.kind {
                    NodeKind::Filters { chain, stride } => {
                        chain.iter().map(|f| filters::design(f, dt * *stride as f64)).collect()
                    }
                    _ => Vec::new(),
                },
            })
            .collect();
        let synapse_groups = model
            .synapse_groups
            .values()
            .map(|g| BuiltSynapseGroup {
                weights: g.synapses.iter().map(|s| s.weight).collect(),
                synapse: DiscreteSynapse::new(g.synapse, dt),
            })
            .collect();
        Ok(BuiltModel { ensembles, populations, nodes, connections, probes, synapse_groups })
    } else {
        Err(report(errors, diags))
    }
}

fn report(errors: Vec<Diagnostic>, diags: &mut Diagnostics) -> diag::Reported {
    errors.into_iter().for_each(|d| diags.push(d));
    diag::Reported
}

fn dense_transform(t: &Transform, cols: usize) -> Matrix {
    match t {
        Transform::Scalar { value } => {
            let mut m = Matrix::zeros(cols, cols);
            (0..cols).for_each(|i| m.data[i * cols + i] = *value);
            m
        }
        Transform::Diagonal { values } => {
            let n = values.len();
            let mut m = Matrix::zeros(n, n);
            (0..n).for_each(|i| m.data[i * n + i] = values[i]);
            m
        }
        Transform::Dense { rows, cols, values } => Matrix { rows: *rows, cols: *cols, data: values.clone() },
    }
}

/// A shared factorisation's ensemble (index) and regularisation (bits).
type Key = (usize, u64);

/// The factorisation of an ensemble's activities at its own points that a decode shares
/// with others, or why there is none.
type Shared<'a> = Option<&'a Result<solve::Factored, String>>;

/// A connection or a probe to build, with its index in the model.
enum Job<'m> {
    Conn(usize, &'m ir::Connection),
    Probe(usize, Decode<'m>),
}

/// A built [`Job`]: a connection, or a probe's decoders.
enum Done {
    Conn(usize, Result<BuiltConnection, Diagnostic>),
    Probe(usize, Result<Matrix, Diagnostic>),
}

/// What to decode from an ensemble: the components `select` (all if `None`) through
/// `function`, at the ensemble's evaluation points or at `points`.
struct Decode<'m> {
    ens: ir::EnsembleId,
    select: Option<&'m [usize]>,
    function: Option<&'m ir::Function>,
    size_out: usize,
    points: Option<(&'m Points, &'m str)>,
    reg: f64,
    span: crate::source::Span,
    what: &'m str,
}

fn decode(model: &Model, ens: &[BuiltEnsemble], job: Decode, shared: Shared) -> Result<(Matrix, Vec<f64>), Diagnostic> {
    let eid = job.ens;
    let e = &model.ensembles[eid];
    let be = &ens[eid.index()];
    let own_points;
    let pts = match job.points {
        None => &be.eval_points,
        Some((p, path)) => {
            let m = match p {
                Points::Given { rows, .. } => *rows,
                _ => e.eval_count.unwrap_or_else(|| default_eval_count(e.n_neurons, e.dims)),
            };
            let mut data = points(p, m, e.dims, &mut stream(model, path, None, "eval_points"));
            data.iter_mut().for_each(|x| *x *= e.radius);
            own_points = Matrix { rows: m, cols: e.dims, data };
            &own_points
        }
    };
    // Targets: f(points[select]) or the selected components themselves.
    let all: Vec<usize> = (0..e.dims).collect();
    let sel = job.select.unwrap_or(&all);
    let mut targets = Matrix::zeros(pts.rows, job.size_out);
    let mut x = vec![0.0; sel.len()];
    let params = defaults(model);
    for p in 0..pts.rows {
        for (k, &s) in sel.iter().enumerate() {
            x[k] = pts.at(p, s);
        }
        let row = &mut targets.data[p * job.size_out..(p + 1) * job.size_out];
        match job.function {
            Some(f) => f.eval_into(0.0, &x, &params, row),
            None => row.copy_from_slice(&x),
        }
    }
    if targets.data.iter().any(|v| !v.is_finite()) {
        return Err(Diagnostic::error(
            "E0803",
            format!("the function of `{}` is not finite at some evaluation points", job.what),
        )
        .at(job.span, "function gives NaN or infinity")
        .help("guard divisions and square roots, e.g. with `max(x, 1e-6)`"));
    }
    let fail = |m: String| {
        Diagnostic::error("E0804", format!("cannot solve decoders for `{}`: {m}", job.what))
            .at(job.span, "decoded here")
    };
    match (job.points, shared) {
        (None, Some(Ok(f))) => Ok(f.solve(&targets)),
        (None, Some(Err(m))) => Err(fail(m.clone())),
        _ => Ok(solve::Factored::from_columns(activity_columns(e, be, pts), job.reg).map_err(fail)?.solve(&targets)),
    }
}

/// `f` of every item, on all cores (each item on one thread, taken in order as threads
/// come free), results in item order: the same results for any thread count.
pub(crate) fn par_map<T: Send, R: Send>(items: Vec<T>, f: impl Fn(T) -> R + Sync) -> Vec<R> {
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get()).min(items.len().max(1));
    let queue = std::sync::Mutex::new(items.into_iter().enumerate());
    let mut out: Vec<(usize, R)> = std::thread::scope(|s| {
        let workers: Vec<_> = (0..threads)
            .map(|_| {
                s.spawn(|| {
                    let mut mine = Vec::new();
                    loop {
                        let next = queue.lock().unwrap_or_else(|p| p.into_inner()).next();
                        let Some((i, item)) = next else { break mine };
                        mine.push((i, f(item)));
                    }
                })
            })
            .collect();
        workers.into_iter().flat_map(|w| w.join().expect("build thread")).collect()
    });
    out.sort_unstable_by_key(|&(i, _)| i);
    out.into_iter().map(|(_, r)| r).collect()
}

fn build_connection(
    model: &Model,
    ens: &[BuiltEnsemble],
    c: &ir::Connection,
    shared: Shared,
) -> Result<BuiltConnection, Diagnostic> {
    let synapse = DiscreteSynapse::new(c.synapse, model.dt);
    let pes_synapse = c.learning.as_ref().map(|l| DiscreteSynapse::new(l.pre_synapse, model.dt));
    let (ObjRef::Ensemble(eid), Port::Value) = (c.pre.obj, c.pre.port) else {
        let transform = dense_transform(&c.transform, c.size_mid);
        return Ok(BuiltConnection { weights: transform, decoders: None, rmse: None, synapse, pes_synapse });
    };
    let Solver::LstsqL2 { reg } = c.solver;
    let job = Decode {
        ens: eid,
        select: c.pre.select.as_deref(),
        function: c.function.as_ref(),
        size_out: c.size_mid,
        points: c.eval_points.as_ref().map(|p| (p, c.path.as_str())),
        reg,
        span: c.span,
        what: &c.path,
    };
    let (decoders, rmse) = decode(model, ens, job, shared)?;
    let weights = fold_transform(c, &decoders);
    Ok(BuiltConnection { weights, decoders: Some(decoders), rmse: Some(rmse), synapse, pes_synapse })
}

/// A decoded connection's weights from its decoders (`size_mid × n`):
/// transform · decoders, `rows × n`.
pub fn fold_transform(c: &ir::Connection, decoders: &Matrix) -> Matrix {
    let transform = dense_transform(&c.transform, c.size_mid);
    let n = decoders.cols;
    let mut weights = Matrix::zeros(transform.rows, n);
    for r in 0..transform.rows {
        for k in 0..c.size_mid {
            let t = transform.at(r, k);
            if t == 0.0 {
                continue;
            }
            let drow = decoders.row(k);
            let wrow = &mut weights.data[r * n..(r + 1) * n];
            for i in 0..n {
                wrow[i] += t * drow[i];
            }
        }
    }
    weights
}

/// Decoders (`d × n`) and their RMSE per dimension by Nengo's LstsqL2 from activities
/// (`m × n`, faer's layout) and targets (`m × d`), as for a function's decoders.
pub fn solve_decoders(activities: faer::Mat<f64>, targets: &Matrix, reg: f64) -> Result<(Matrix, Vec<f64>), String> {
    Ok(solve::Factored::from_columns(activities, reg)?.solve(targets))
}

/// Parameter defaults, for evaluating functions at build time.
fn defaults(model: &Model) -> Vec<f64> {
    model.params.values().map(|p| p.default).collect()
}

pub fn neuron_kind(n: &NeuronType) -> &'static str {
    match n {
        NeuronType::Lif { .. } => "lif",
        NeuronType::LifRate { .. } => "lif_rate",
        NeuronType::Relu { .. } => "relu",
    }
}

#[cfg(test)]
mod tests {
    use super::par_map;

    #[test]
    fn par_map_keeps_item_order_whatever_thread_finishes_first() {
        // Early items are the slow ones, so later ones finish first on another thread.
        let items: Vec<u64> = (0..200).collect();
        let out = par_map(items, |i| {
            if i < 4 {
                let busy = (0..2_000_000u64).fold(0u64, |a, k| std::hint::black_box(a.wrapping_add(k)));
                std::hint::black_box(busy);
            }
            i * i
        });
        assert_eq!(out, (0..200).map(|i| i * i).collect::<Vec<_>>());
        assert!(par_map(Vec::<u8>::new(), |x| x).is_empty());
    }
}
