//! Training steps on small networks whose answer is known.

use crate::build::BuiltModel;
use crate::ir::{Graph, Model};
use crate::testing::built;
use std::path::PathBuf;

/// A model and its dataset in a fresh directory, checked and built.
struct Case {
    dir: PathBuf,
    model: Model,
    graph: Graph,
    built: BuiltModel,
    sources: crate::source::SourceMap,
}

impl Case {
    fn new(name: &str, model: &str, csv: &str) -> Case {
        let dir = std::env::temp_dir().join(format!("snnc-train-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("rec.csv"), csv).unwrap();
        std::fs::write(dir.join("m.snn"), model).unwrap();
        let c = crate::front::check_file(&dir.join("m.snn"));
        assert!(!c.diagnostics.has_errors(), "{}", crate::diag::render_all(&c.diagnostics, &c.sources));
        let (model, graph) = (c.model.unwrap(), c.graph.unwrap());
        let built = crate::build::build(&model, &mut Default::default()).unwrap();
        Case { dir, model, graph, built, sources: c.sources }
    }

    fn train(&mut self) -> Vec<super::Report> {
        let mut diags = crate::diag::Diagnostics::default();
        let r = super::run(&self.model, &self.graph, &mut self.built, &mut self.sources, &mut |_, _, _| {}, &mut diags);
        assert!(!diags.has_errors(), "{}", crate::diag::render_all(&diags, &self.sources));
        r.unwrap()
    }

    fn conn(&self, path: &str) -> usize {
        self.model.connections.iter().position(|(_, c)| c.path == path).unwrap()
    }

    /// What connection `path` (from ensemble 0, size 1) decodes at the 1-d points `x`
    /// (rate activities).
    fn decode(&self, path: &str, x: &[f64]) -> Vec<f64> {
        let e = &self.model.ensembles[crate::ir::Id::new(0)];
        let pts = crate::build::Matrix { rows: x.len(), cols: 1, data: x.to_vec() };
        let a = crate::build::activities(e, &self.built.ensembles[0], &pts);
        let w = &self.built.connections[self.conn(path)].weights;
        (0..x.len()).map(|p| (0..e.n_neurons).map(|i| a.at(p, i) * w.at(0, i)).sum()).collect()
    }
}

impl Drop for Case {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// A recording at 1 kHz: `t,u,y` rows from a function of time.
fn recording(seconds: f64, f: impl Fn(f64) -> (f64, f64)) -> String {
    let mut csv = String::from("t,u,y\n");
    for k in 0..(seconds * 1000.0) as usize {
        let t = k as f64 * 1e-3;
        let (u, y) = f(t);
        csv.push_str(&format!("{t},{u},{y}\n"));
    }
    csv
}

/// PES learns `y` from `u` through an error ensemble (post − y); `training` completes the
/// `train` step.
fn pes_model(training: &str) -> String {
    format!(
        r#"
        model m {{ seed = 3 }}
        dataset rec = "rec.csv"
        input u
        input y
        ensemble pre {{ neurons = 100 }}
        ensemble post {{ neurons = 100 }}
        ensemble err {{ neurons = 100 }}
        u -> pre
        conn learned = pre -> post : x => 0 {{ learn = pes(rate = 1e-3, error = err) }}
        post -> err
        y -> err {{ transform = -1 }}
        train fit {{ data = rec, learn = [learned], {training} }}
        "#
    )
}

fn rms(a: &[f64], b: &[f64]) -> f64 {
    (a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / a.len() as f64).sqrt()
}

#[test]
fn decoders_fitted_to_a_dataset_compute_its_mapping() {
    // The dataset holds y = u² for u sweeping [-1, 1]: the fit must find the square,
    // from examples only (the connection's own function is 0), in both activity modes.
    let csv = recording(4.0, |t| {
        let u = (2.0 * std::f64::consts::PI * t / 2.0).sin();
        (u, u * u)
    });
    for activities in ["rates", "filtered"] {
        let mut c = Case::new(
            activities,
            &format!(
                r#"
                dataset rec = "rec.csv"
                input u
                input y
                ensemble pre {{ neurons = 200 }}
                node post {{ size_in = 1, function = x => x }}
                u -> pre
                conn fit = pre -> post : x => 0
                train square {{ kind = decoders, data = rec, learn = [fit], targets = y, activities = {activities}, every = 2 ms }}
                "#
            ),
            &csv,
        );
        let reports = c.train();
        assert_eq!(reports[0].lines.len(), 1, "{:?}", reports[0]);
        assert!(reports[0].lines[0].contains("2000 samples"), "{:?}", reports[0]);
        let x: Vec<f64> = (0..41).map(|i| -0.9 + 0.045 * i as f64).collect();
        let want: Vec<f64> = x.iter().map(|u| u * u).collect();
        let err = rms(&c.decode("fit", &x), &want);
        // Rates fit at exactly these kinds of points; filtered spikes carry noise and lag.
        let bound = if activities == "rates" { 0.03 } else { 0.1 };
        assert!(err < bound, "{activities}: decoded u² with rms error {err}");
        assert!(reports[0].errors[0] < bound, "{activities}: fit error {:?}", reports[0].errors);
    }
}

#[test]
fn a_dataset_that_starts_late_is_sampled_from_its_first_row() {
    // Its `t` starts at 1 s: the steps before have no row and give no sample (before,
    // this panicked); one that never starts within the replay is an error, not a panic.
    let model = r#"
        dataset rec = "rec.csv"
        input u
        input y
        ensemble pre { neurons = 50 }
        node post { size_in = 1, function = x => x }
        u -> pre
        conn fit = pre -> post : x => 0
        train t { kind = decoders, data = rec, learn = [fit], targets = y }
        "#;
    let mut csv = String::from("t,u,y\n");
    (0..1000).for_each(|k| csv.push_str(&format!("{},{},{}\n", 1.0 + k as f64 * 1e-3, (k as f64 / 100.0).sin(), 0.5)));
    let mut c = Case::new("late", model, &csv);
    let r = c.train();
    assert!(r[0].lines[0].contains("1000 samples"), "{:?}", r[0].lines);
}

#[test]
fn decoders_fold_in_the_transform_and_only_the_declared_inputs_are_driven() {
    // Two inputs drive `pre`, but only `u` is declared: `v`'s column (a constant 0.8
    // that would shift every point) must stay out. Transform 2 doubles the weights.
    let csv = {
        let mut s = String::from("t,u,v,y\n");
        for k in 0..3000 {
            let t = k as f64 * 1e-3;
            let u = (2.0 * std::f64::consts::PI * t / 1.5).sin();
            s.push_str(&format!("{t},{u},0.8,{}\n", 0.5 * u));
        }
        s
    };
    let mut c = Case::new(
        "inputs",
        r#"
        dataset rec = "rec.csv"
        input u
        input v
        input y
        ensemble pre { neurons = 200 }
        node post { size_in = 1, function = x => x }
        u -> pre
        v -> pre
        conn fit = pre -> post : x => 0 { transform = 2 }
        train half { kind = decoders, data = rec, learn = [fit], inputs = [u], targets = y }
        "#,
        &csv,
    );
    c.train();
    let x: Vec<f64> = (0..21).map(|i| -0.8 + 0.08 * i as f64).collect();
    let want: Vec<f64> = x.iter().map(|u| 2.0 * 0.5 * u).collect();
    let err = rms(&c.decode("fit", &x), &want);
    assert!(err < 0.03, "decoded 2 · u/2 with rms error {err}");
    let d = c.built.connections[c.conn("fit")].decoders.as_ref().unwrap();
    let w = &c.built.connections[c.conn("fit")].weights;
    assert!(d.data.iter().zip(&w.data).all(|(d, w)| (2.0 * d - w).abs() < 1e-12), "weights = 2 · decoders");
}

#[test]
fn shuffled_pes_learns_a_mapping_from_blocks_of_one_label() {
    // Blocks of one label, as a recording of one class after another: u = +0.3 → y = 1
    // for 2 s, then u = −0.3 → y = 0. Windows in a random order each epoch, with a
    // decaying rate, must learn both; the error reported per epoch falls.
    let csv = recording(4.0, |t| if t < 2.0 { (0.3, 1.0) } else { (-0.3, 0.0) });
    let mut c = Case::new("pes-shuffled", &pes_model("epochs = 4, window = 100 ms, decay = 0.7"), &csv);
    let reports = c.train();
    let v = c.decode("learned", &[0.3, -0.3]);
    assert!((v[0] - 1.0).abs() < 0.2 && v[1].abs() < 0.2, "shuffled PES decodes {v:?} for targets [1, 0]");
    let e = &reports[0].errors;
    assert_eq!(e.len(), 4);
    assert!(e[3] < e[0], "training error per epoch {e:?}");
    assert!(reports[0].lines[0].starts_with("epoch 1: error rms"), "{:?}", reports[0].lines);
    // Deterministic: the same model and seed train the same weights.
    let mut again = Case::new("pes-shuffled-again", &std::fs::read_to_string(c.dir.join("m.snn")).unwrap(), &csv);
    again.train();
    assert_eq!(again.built.connections[again.conn("learned")].weights, c.built.connections[c.conn("learned")].weights);
}

#[test]
fn offline_pes_training_bakes_learned_weights() {
    // Learn a channel from a recording: input u and target y = u in the dataset; the
    // error ensemble gets post − y. One pass per epoch, start to end.
    let csv = recording(2.0, |t| {
        let u = (2.0 * std::f64::consts::PI * t / 0.5).sin();
        (u, u)
    });
    let mut c = Case::new("pes", &pes_model("epochs = 2"), &csv);
    let li = c.conn("learned");
    assert!(c.built.connections[li].weights.data.iter().all(|w| *w == 0.0), "x => 0 starts from zero weights");
    let mut epochs = Vec::new();
    let mut diags = crate::diag::Diagnostics::default();
    super::run(&c.model, &c.graph, &mut c.built, &mut c.sources, &mut |_, done, _| epochs.push(done), &mut diags)
        .unwrap();
    assert_eq!(epochs, [1, 2]);
    // The baked connection now decodes u from pre: check at the evaluation points.
    let pts: Vec<f64> = c.built.ensembles[0].eval_points.data.clone();
    let err = rms(&c.decode("learned", &pts), &pts);
    assert!(err < 0.3, "trained channel rms error {err}");
    // Frozen after training: no online learning in the built model.
    assert!(!c.model.connections[crate::ir::Id::new(li)].learning.as_ref().unwrap().online);
}

/// A ring of 40 neurons where each spike fires the next two (seed 002's grid in one
/// dimension), with weak local inhibition: a go-cue's wave grows to hundreds of spikes
/// per 100 ms; normalised, it is one wave of about the target.
const RING: &str = r#"
    model ring { dt = 1 ms, seed = 1 }
    fn fwd(i, j) = j.i - i.i == 1 || j.i - i.i == 2 || i.i - j.i == 38 || i.i - j.i == 39
    fn near(i, j) = abs(j.i - i.i) >= 1 && abs(j.i - i.i) <= 2
    node cue { function = t => if t >= 10 ms && t < 20 ms then 20 else 0 }
    population ring { size = 40 }
    conn go = cue -> ring.neurons { transform = zeros(40, 1), synapse = none }
    synapses exc: ring -> ring { where = fwd, weight = 0.03, delay = 1 ms, synapse = 2 ms }
    synapses inh: ring -> ring { where = near, weight = -0.0005, synapse = 5 ms }
    train norm {
        kind = normalise_activity, adjust = inh, cue = go, target = 40, window = 100 ms,
        episode = 1 s, step = 0.0005, iterations = 400, settle = 20
    }
"#;

/// Spikes of population 0 per 100 ms window after a go-cue at `neuron`.
fn windows_after_cue(m: &Model, g: &Graph, b: &BuiltModel, neuron: usize, windows: usize) -> Vec<usize> {
    let mut b = b.clone();
    b.connections[0].weights.data = super::normalise::one_hot(40, neuron);
    let mut sim = crate::sim::Simulator::<f64>::new(m, g, &b);
    let pop = crate::ir::ObjRef::Population(crate::ir::Id::new(0));
    (0..windows)
        .map(|_| {
            let mut n = 0;
            for _ in 0..100 {
                sim.step();
                sim.for_each_spike(pop, |_| n += 1);
            }
            n
        })
        .collect()
}

#[test]
fn activity_normalisation_brings_a_runaway_wave_to_the_target() {
    let (m, g, mut b) = built(RING);
    let before = windows_after_cue(&m, &g, &b, 7, 10);
    assert!(before[3..].iter().all(|&c| c > 150), "a runaway wave before: {before:?}");
    let mut sources = crate::source::SourceMap::new();
    let r = super::run(&m, &g, &mut b, &mut sources, &mut |_, _, _| {}, &mut Default::default()).unwrap();
    assert!(r[0].lines[0].contains("20 windows in a row within 40 ± 25 %"), "{:?}", r[0].lines);
    assert!(b.synapse_groups[1].weights.iter().all(|w| *w <= 0.0), "inhibition stays inhibitory");
    assert!(b.synapse_groups[1].weights.iter().sum::<f64>() < -0.0005 * 160.0, "and got stronger");
    // A go-cue at any neuron now runs on as one wave of about 40 spikes per window.
    for neuron in [0, 7, 23, 39] {
        let after = windows_after_cue(&m, &g, &b, neuron, 10);
        assert!(after[1..].iter().all(|&c| (30..=50).contains(&c)), "cue at {neuron}: {after:?}");
    }
}

#[test]
fn the_go_neuron_is_the_one_whose_activity_lasts_closest_to_the_motion_time() {
    // A chain: each spike fires the next neuron 10 ms later, so a go-cue at neuron k runs
    // for (29 − k) hops.
    let (m, g, mut b) = built(
        r#"
        node cue { function = t => if t >= 10 ms && t < 20 ms then 20 else 0 }
        population chain { size = 30 }
        conn go = cue -> chain.neurons { transform = zeros(30, 1), synapse = none }
        synapses next: chain -> chain { where = (i, j) => j.i - i.i == 1, weight = 0.05, delay = 9 ms, synapse = 2 ms }
        train go { kind = select_go_neuron, cue = go, duration = 100 ms, limit = 1 s, silence = 50 ms }
        "#,
    );
    let mut sources = crate::source::SourceMap::new();
    let r = super::run(&m, &g, &mut b, &mut sources, &mut |_, _, _| {}, &mut Default::default()).unwrap();
    let table: Vec<f64> = r[0].lines[3].split_whitespace().map(|x| x.parse().unwrap()).collect();
    assert_eq!(table.len(), 30, "{:?}", r[0].lines);
    assert!(table.windows(2).all(|w| w[0] > w[1]), "shorter from further down the chain: {table:?}");
    let hop = (table[0] - table[29]) / 29.0;
    assert!((0.009..0.012).contains(&hop), "{hop} s per hop");
    let pick = b.connections[0].weights.data.iter().position(|&w| w == 1.0).unwrap();
    assert_eq!(b.connections[0].weights.data.iter().sum::<f64>(), 1.0, "the cue drives one neuron");
    let best = (0..30).min_by(|&a, &c| (table[a] - 0.1).abs().total_cmp(&(table[c] - 0.1).abs())).unwrap();
    assert_eq!(pick, best, "{:?}", r[0].lines);
    assert!(r[0].lines[0].starts_with(&format!("go-neuron: neuron {pick}, ")), "{:?}", r[0].lines);
}

#[test]
fn a_go_cue_whose_activity_never_ends_is_an_error() {
    let (m, g, mut b) = built(
        &RING
            .replace(
                "train norm {",
                "train go { kind = select_go_neuron, cue = go, duration = 50 ms, limit = 200 ms }\ntrain norm_unused {",
            )
            .replace("iterations = 400", "iterations = 1"),
    );
    let mut diags = crate::diag::Diagnostics::default();
    let mut sources = crate::source::SourceMap::new();
    assert!(super::run(&m, &g, &mut b, &mut sources, &mut |_, _, _| {}, &mut diags).is_err());
    assert_eq!(diags.list.iter().map(|d| d.code).collect::<Vec<_>>(), ["E0505"], "the ring runs for ever");
}

/// Two inputs, a target that is a known function of them.
fn two_inputs(seconds: f64, f: impl Fn(f64, f64) -> f64) -> String {
    let mut csv = String::from("t,u[0],u[1],y\n");
    let n = (seconds * 100.0) as usize;
    for k in 0..n {
        let t = k as f64 / 100.0;
        let (a, b) = ((t * 1.3).sin().abs(), (t * 0.7).cos().abs());
        csv += &format!("{t},{a},{b},{}\n", f(a, b));
    }
    csv
}

#[test]
fn scale_divides_each_channel_by_its_largest_value() {
    let model = r#"model m { dt = 1 ms }
dataset rec = "rec.csv"
input u[2]
input y
node e { size_in = 2 }
conn norm = u -> e { synapse = none }
train s { kind = scale, data = rec, learn = [norm] }
probe e = e
"#;
    let csv = "t,u[0],u[1],y\n0,1,2,0\n0.01,4,0.5,0\n0.02,2,1,0\n";
    let mut c = Case::new("scale", model, csv);
    c.train();
    let w = &c.built.connections[c.conn("norm")].weights;
    assert_eq!((w.rows, w.cols), (2, 2));
    assert_eq!(w.data, vec![0.25, 0.0, 0.0, 0.5]);
}

#[test]
fn regression_fits_an_affine_readout_and_a_tanh_layer() {
    // y = clamp(0.6 u0 − 0.3 u1 + 0.2, 0, 1): an affine readout fits it exactly.
    let model = r#"model m { dt = 1 ms, seed = 2 }
dataset rec = "rec.csv"
input u[2]
input y
node one { function = t => 1 }
node out { size_in = 1, function = x => clamp(x, 0, 1) }
conn w = u -> out { transform = zeros(1, 2), synapse = none }
conn b = one -> out { transform = 0, synapse = none }
node hidden { size_in = 4, function = x => tanh(x) }
conn w1 = u -> hidden { transform = zeros(4, 2), synapse = none }
conn b1 = one -> hidden { transform = zeros(4, 1), synapse = none }
node mlp_out { size_in = 1 }
conn w2 = hidden -> mlp_out { transform = zeros(1, 4), synapse = none }
conn b2 = one -> mlp_out { transform = 0, synapse = none }
train affine { kind = regression, data = rec, learn = [w, b], inputs = [u], targets = y, predict = out, every = 10 ms }
train mlp {
    kind = regression, data = rec, learn = [w1, b1, w2, b2], inputs = [u], targets = y, predict = mlp_out
    loss = soft_dtw(gamma = 0.1), every = 10 ms, iterations = 100
}
probe out = out
"#;
    let mut c = Case::new("regression", model, &two_inputs(6.0, |a, b| (0.6 * a - 0.3 * b + 0.2).clamp(0.0, 1.0)));
    let reports = c.train();
    let w = &c.built.connections[c.conn("w")].weights.data;
    let b = &c.built.connections[c.conn("b")].weights.data;
    assert!((w[0] - 0.6).abs() < 1e-3 && (w[1] + 0.3).abs() < 1e-3 && (b[0] - 0.2).abs() < 1e-3, "{w:?} {b:?}");
    // The tanh network follows the same target closely, fitted by soft-DTW after a
    // mean-squared start.
    assert!(reports[1].errors[0] < 0.03, "{:?}", reports[1].lines);
}

#[test]
fn nmf_and_autoencoder_find_the_two_sources_of_a_mixture() {
    // u = mixture of two non-negative drives: NMF reconstructs it (VAF ≈ 1), and the
    // drives' pseudo-inverse applied to u gives back a rank-2 code.
    let model = r#"model m { dt = 1 ms, seed = 4 }
dataset rec = "rec.csv"
input u[4]
node one { function = t => 1 }
node drives { size_in = 2 }
conn syn = u -> drives { transform = zeros(2, 4), synapse = none }
node code { size_in = 2, function = x => 1 / (1 + exp(-x)) }
conn enc = u -> code { transform = zeros(2, 4), synapse = none }
conn enc_b = one -> code { transform = zeros(2, 1), synapse = none }
train nmf { kind = nmf, data = rec, learn = [syn], every = 10 ms }
train ae { kind = autoencoder, data = rec, learn = [enc, enc_b], every = 10 ms, restarts = 3 }
probe d = drives
probe c = code
"#;
    let mut csv = String::from("t,u[0],u[1],u[2],u[3]\n");
    for k in 0..600 {
        let t = k as f64 / 100.0;
        let (p, q) = ((t * 1.1).sin().abs(), (t * 0.45).cos().abs());
        let u = [0.9 * p + 0.1 * q, 0.7 * p + 0.2 * q, 0.1 * p + 0.8 * q, 0.2 * p + 0.9 * q];
        csv += &format!("{t},{},{},{},{}\n", u[0], u[1], u[2], u[3]);
    }
    let mut c = Case::new("nmf", model, &csv);
    let reports = c.train();
    assert!(
        reports[0].lines[0].contains("VAF 0.99") || reports[0].lines[0].contains("VAF 1.0"),
        "{:?}",
        reports[0].lines
    );
    assert!(reports[1].errors[0] < 0.02, "autoencoder: {:?}", reports[1].lines);
}

/// A chain of 40 neurons, each firing the next 10 ms later (activity that lasts 390 ms
/// from neuron 0), and two motor pairs trained to demonstrations: `a` a minimum-jerk
/// rise of 0.2 (20 steps up), `b` a ramp down by 0.1 (10 steps down), inhibited by the
/// input `target` (1 − x: fully at x = 0).
fn primitives_case(training: &str) -> Case {
    let mut csv = String::from("t,demo[0],demo[1]\n");
    for k in 0..=40 {
        let s = k as f64 / 40.0;
        let mj = s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
        csv.push_str(&format!("{},{},{}\n", k as f64 * 0.01, 0.2 * mj, -0.1 * s));
    }
    let model = format!(
        r#"
        model chain {{ dt = 1 ms, seed = 1 }}
        dataset demos = "rec.csv"
        input demo[2] {{ description = "training only" }}
        input target
        node cue {{ function = t => if t >= 10 ms && t < 20 ms then 20 else 0 }}
        population chain {{ size = 40 }}
        conn go = cue -> chain.neurons {{ transform = zeros(40, 1), synapse = none }}
        synapses next: chain -> chain {{ where = (i, j) => j.i - i.i == 1, weight = 0.05, delay = 9 ms, synapse = 2 ms }}
        group motors {{
            population a {{ size = 2, neuron = lif(tau_rc = 1 s, tau_ref = 2 ms) }}
            population b {{ size = 2, neuron = lif(tau_rc = 1 s, tau_ref = 2 ms) }}
            synapses drive_a: chain -> a {{ rule = all_to_all, weight = 0, synapse = 20 ms }}
            synapses drive_b: chain -> b {{ rule = all_to_all, weight = 0, synapse = 20 ms }}
        }}
        conn inhibit = target -> motors.b.neurons : x => 1 - x {{ transform = -1 }}
        train go_neuron {{ kind = select_go_neuron, cue = go, duration = 390 ms, limit = 1 s, silence = 50 ms }}
        {training}
        "#
    );
    Case::new("primitives", &model, &csv)
}

#[test]
fn primitives_fire_their_demonstrations_spikes_and_follow_its_course() {
    let mut case = primitives_case(
        "train prim { kind = fit_primitives, cue = go, data = demos, learn = motors, targets = demo, step = 0.01, disinhibit = target }",
    );
    let r = case.train();
    let lines = &r[1].lines;
    assert!(lines[2].contains("+20/−0, +20/−0, "), "{lines:?}");
    assert!(lines[3].contains("+0/−10, +0/−10, "), "{lines:?}");
    // The chain is a basis of distinct times: the rise follows its minimum-jerk course
    // (0.2 rad in all), not just its end.
    assert!(r[1].errors[0] < 0.02 && r[1].errors[1] < 0.02, "rms {:?}", r[1].errors);
    // Full inhibition silences every neuron, even `a`'s peaked drive (its inhibition
    // grows past J̄ − J₀ for that); half of it leaves about half of each one's spikes.
    let worst = |share: &str| -> f64 {
        let l = lines.iter().find(|l| l.contains(&format!("inhibited by {share}:"))).unwrap();
        l.split("worst neuron ").nth(1).unwrap().split(' ').next().unwrap().parse().unwrap()
    };
    assert_eq!(worst("1"), 0.0, "{lines:?}");
    assert!(worst("0.5") <= 2.0, "{lines:?}");
    let w = &case.built.connections[case.conn("inhibit")].weights.data;
    assert!(w[0] == 0.0 && w[1] < -0.5, "only the firing neuron is inhibited: {w:?}");

    // Closed loop in the simulator: free (target 1), `b` fires its 10; inhibited, none.
    for (x, want) in [(1.0, 10), (0.0, 0)] {
        let mut sim = crate::sim::Simulator::<f64>::new(&case.model, &case.graph, &case.built);
        let target = case.model.inputs().find(|(_, n)| n.path == "target").unwrap().0;
        sim.set_input(target, &[x]);
        let b = case.model.populations.iter().find(|(_, p)| p.path == "motors.b").unwrap().0;
        let mut n = 0;
        for _ in 0..600 {
            sim.step();
            sim.for_each_spike(crate::ir::ObjRef::Population(b), |_| n += 1);
        }
        assert_eq!(n, want, "target {x}");
    }
}

#[test]
fn primitives_need_one_demonstration_per_rule_and_a_go_neuron() {
    let dir = std::env::temp_dir().join(format!("snnc-train-primitives-errors-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("rec.csv"), "t,demo[0],demo[1]\n0,0,0\n1,1,1\n").unwrap();
    let model = |size: usize| {
        format!(
            r#"
            model m {{ dt = 1 ms }}
            dataset demos = "rec.csv"
            input demo[{size}]
            node cue {{ function = t => if t < 10 ms then 20 else 0 }}
            population grid {{ size = 4 }}
            conn go = cue -> grid.neurons {{ transform = zeros(4, 1), synapse = none }}
            population a {{ size = 2 }}
            synapses d: grid -> a {{ rule = all_to_all, weight = 0 }}
            train p {{ kind = fit_primitives, cue = go, data = demos, learn = [d], targets = demo, step = 0.01 }}
            "#
        )
    };
    let codes = |c: &crate::front::Checked| c.diagnostics.list.iter().map(|d| d.code).collect::<Vec<_>>();
    std::fs::write(dir.join("m.snn"), model(2)).unwrap();
    let c = crate::front::check_file(&dir.join("m.snn"));
    assert_eq!(codes(&c), ["E0201"], "two demonstrations for one rule");

    // One demonstration, but no go-neuron chosen: the cue's transform is all zeros.
    std::fs::write(dir.join("rec.csv"), "t,demo\n0,0\n1,1\n").unwrap();
    std::fs::write(dir.join("m.snn"), model(1).replace("input demo[1]", "input demo")).unwrap();
    let c = crate::front::check_file(&dir.join("m.snn"));
    assert!(!c.diagnostics.has_errors(), "{:?}", codes(&c));
    let (model, graph, mut sources) = (c.model.unwrap(), c.graph.unwrap(), c.sources);
    let mut built = crate::build::build(&model, &mut Default::default()).unwrap();
    let mut diags = crate::diag::Diagnostics::default();
    assert!(super::run(&model, &graph, &mut built, &mut sources, &mut |_, _, _| {}, &mut diags).is_err());
    assert_eq!(diags.list.iter().map(|d| d.code).collect::<Vec<_>>(), ["E0505"]);
    let _ = std::fs::remove_dir_all(&dir);
}
