//! Seed 002 in closed loop: `models/pointing.snn`'s generated crate (normalised grid,
//! selected go-neuron, primitives fitted to the demonstrations by the train stage)
//! driving the simulated arm (`arm-sim`) at seed 002's targets, and a golden trace that
//! the generated crate and the reference simulator both reproduce bit for bit. The
//! thresholds are the targets; `pointing_demo --report` prints the same runs.
//! And the trained grid rebuilt in NEST (seed 002's simulator) as an independent check;
//! it needs `python3` with nest-simulator (`.ci/run` installs it), and is skipped
//! locally without it (a `SKIPPED` line), a failure in CI.

use arm_sim::motion::{self, Set};
use arm_sim::Arm;
use serde_json::{json, Value};
use snnc::ir::{ObjRef, Synapse};
use snnc::sim::Simulator;
use snnc::Loaded;
use snnc_tests::{golden, workspace};
use std::sync::OnceLock;

type Net = pointing::Network;

/// The shipped model, trained once for the tests that need the simulator's side.
fn loaded() -> &'static Loaded {
    static LOADED: OnceLock<Loaded> = OnceLock::new();
    LOADED.get_or_init(|| snnc::Compiler::new().load(&workspace().join("models/pointing.snn")).unwrap())
}

/// Long enough for the motion (about 10.8 s from the go-cue) and a still last second.
const SECONDS: f64 = 13.0;

fn point(arm: &Arm, target: [f64; 2]) -> motion::Outcome {
    let mut net = Net::boxed();
    net.inputs.target = target;
    let steps = (SECONDS / pointing::DT).round() as usize;
    motion::run(arm, steps, pointing::DT, |_| net.step().command.to_vec()).outcome(arm, target, pointing::DT)
}

#[test]
fn inside_the_circle_the_arm_points_within_millimetres_and_then_stands_still() {
    let arm = Arm::shipped().unwrap();
    assert_eq!(arm.names(), pointing::Outputs::COMMAND_ROWS, "the network commands the arm's joints");
    let mut errors = Vec::new();
    for (set, targets) in motion::experiments() {
        for t in targets {
            let o = point(&arm, t);
            let mm = o.error.expect("points at the board") * 1e3;
            assert!((8.0..=12.0).contains(&o.time), "{t:?}: the motion takes {} s", o.time);
            assert!(o.still < 1e-3, "{t:?}: the command moves {} rad over the last second", o.still);
            if set.inside() {
                errors.push(mm);
            }
            if set == Set::Learned {
                // The demonstrations themselves: half a spike step per joint at most.
                assert!(mm < 6.0, "{t:?}: {mm} mm");
            }
        }
    }
    errors.sort_by(f64::total_cmp);
    let (median, max) = (errors[errors.len() / 2], errors[errors.len() - 1]);
    assert_eq!(errors.len(), 22);
    assert!(median <= 15.0 && max <= 30.0, "median {median:.1} mm, max {max:.1} mm: {errors:?}");
}

#[test]
fn partial_disinhibition_moves_the_arm_part_of_the_way() {
    // Halfway to the right correction lands between the base and the correction point:
    // the primitive's spikes scale with its disinhibition.
    let arm = Arm::shipped().unwrap();
    let (base, right, half) = (point(&arm, [0.0, 0.0]), point(&arm, [1.0, 0.0]), point(&arm, [0.5, 0.0]));
    assert!(base.error.unwrap() < 6e-3 && right.error.unwrap() < 6e-3);
    // 12.5 cm from either end; within 2 cm of the midpoint.
    assert!(half.error.unwrap() < 0.02, "{:?}", half.error);
}

/// Every 10th step: the commands, and the grid's spikes over those 10 steps.
fn blocks(csv: &str) -> golden::Trace {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let commands: Vec<usize> = (0..header.len()).filter(|&i| header[i].starts_with("commands")).collect();
    let grid: Vec<usize> = (0..header.len()).filter(|&i| header[i].starts_with("grid_spikes")).collect();
    assert_eq!((commands.len(), grid.len()), (3, 400), "probe columns");
    let mut rows = Vec::new();
    let mut spikes = 0.0;
    for (k, l) in lines.enumerate() {
        let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
        spikes += grid.iter().filter(|&&i| v[i] != 0.0).count() as f64;
        if k % 10 == 9 {
            let mut row = vec![v[0]];
            row.extend(commands.iter().map(|&i| v[i]));
            row.push(spikes);
            rows.push(row);
            spikes = 0.0;
        }
    }
    let mut names = vec!["t".to_string()];
    names.extend(commands.iter().map(|&i| header[i].to_string()));
    names.push("grid_spikes_in_10_steps".into());
    golden::Trace { header: names.join(","), rows }
}

#[test]
fn golden_trace_of_the_shipped_model() {
    // The shipped model (trained by its three steps) pointing at (0.5, 0.5), two
    // corrections partly disinhibited: the generated crate and the reference simulator
    // must reproduce the stored trace (every 10th step: the joint commands and the grid's
    // spike count) bit for bit. Re-bless after an intended change of model, tables or
    // demonstrations:
    //     SNNC_BLESS=1 cargo test -p snnc-tests --test pointing golden
    let input = "t,target[0],target[1]\n0,0.5,0.5\n";
    let steps = 12_000;
    let table = snnc_runtime::replay::Inputs::parse::<Net>(input).unwrap();
    let generated = snnc_runtime::replay::run(&mut *Net::boxed(), Some(&table), steps);
    let simulated = svh_sim::reference::replay(loaded(), input, steps).unwrap();
    let path = workspace().join("tests/golden/pointing_half_half.csv");
    let want = golden::stored(&path, &blocks(&generated));
    golden::assert_same("generated", &blocks(&generated), &want);
    golden::assert_same("simulator", &blocks(&simulated), &want);
    // Not trivial: the grid runs for about 11 s and the shoulder pitch moves by most of
    // the base motion's 0.79 rad.
    let active = want.rows.iter().filter(|r| r[4] > 0.0).count();
    assert!((900..1200).contains(&active), "{active} active blocks of 10 ms");
    assert!(want.rows.last().unwrap()[1] < -0.6, "{:?}", want.rows.last());
}

/// The grid's objects in the shipped model, by path.
struct Grid<'l> {
    l: &'l Loaded,
    grid: ObjRef,
    inh: ObjRef,
    cue: snnc::ir::ConnectionId,
    cue_node: snnc::ir::NodeId,
    from_inh: snnc::ir::SynapseGroupId,
}

impl<'l> Grid<'l> {
    fn new(l: &'l Loaded) -> Grid<'l> {
        let m = &l.model;
        let pop = |p: &str| ObjRef::Population(m.populations.iter().find(|(_, x)| x.path == p).unwrap().0);
        let cue = m.connections.iter().find(|(_, c)| c.path == "motion_generation.go").unwrap().0;
        let ObjRef::Node(cue_node) = m.connections[cue].pre.obj else { panic!("the go-cue comes from a node") };
        let from_inh = m.synapse_groups.iter().find(|(_, g)| g.path == "motion_generation.from_inh").unwrap().0;
        Grid { l, grid: pop("motion_generation.grid"), inh: pop("motion_generation.inh"), cue, cue_node, from_inh }
    }

    /// A simulation cued at `neuron` (MG^I off unless `mgi`), stepped to the cue's onset.
    fn cued(&self, neuron: usize, mgi: bool) -> Simulator<'l, f64> {
        let l = self.l;
        let mut sim = Simulator::<f64>::new(&l.model, &l.graph, &l.built).without_probes();
        let mut w = vec![0.0; 400];
        w[neuron] = 1.0;
        sim.set_weights(self.cue, &w);
        if !mgi {
            sim.set_synapse_weights(self.from_inh, &vec![0.0; l.model.synapse_groups[self.from_inh].synapses.len()]);
        }
        while sim.node_output(self.cue_node).iter().all(|&v| v == 0.0) {
            sim.step();
        }
        sim
    }

    fn spikes(&self, sim: &mut Simulator<f64>) -> usize {
        sim.step();
        let mut n = 0;
        sim.for_each_spike(self.grid, |_| n += 1);
        n
    }

    /// Seconds from the cue's onset to the last spike before 100 ms without any (at most
    /// 15 s), and whether it ended.
    fn propagation(&self, neuron: usize) -> (f64, bool) {
        let mut sim = self.cued(neuron, true);
        let (mut k, mut last) = (0u64, 0u64);
        while k < 15_000 {
            k += 1;
            if self.spikes(&mut sim) > 0 {
                last = k;
            } else if k - last >= 100 {
                return ((last - 1) as f64 * 1e-3, true);
            }
        }
        (15.0, false)
    }

    /// The grid's spikes in each of `n` windows of 100 ms after the cue (MG^I off).
    fn windows(&self, neuron: usize, n: usize) -> Vec<usize> {
        let mut sim = self.cued(neuron, false);
        (0..n).map(|_| (0..100).map(|_| self.spikes(&mut sim)).sum()).collect()
    }

    /// The grid as tests/references/nest_grid.py builds it.
    fn export(&self, propagation: &[usize], windows: &[usize], n_windows: usize) -> Value {
        let m = &self.l.model;
        let name = |o: ObjRef| if o == self.grid { "grid" } else { "inh" };
        let tau = |g: &snnc::ir::SynapseGroup| match g.synapse {
            Synapse::Lowpass { tau } => tau,
            ref other => panic!("{}: {other:?} has no NEST equivalent here", g.path),
        };
        let mut synapses = Vec::new();
        // Each population's excitatory and inhibitory time constants (NEST's are per
        // neuron): every rule into it must agree.
        let mut taus: std::collections::HashMap<(&str, bool), f64> = Default::default();
        for (id, g) in m.synapse_groups.iter() {
            if ![self.grid, self.inh].contains(&g.pre) || ![self.grid, self.inh].contains(&g.post) {
                continue;
            }
            let w = &self.l.built.synapse_groups[id.index()].weights;
            let excitatory = w.iter().all(|&x| x >= 0.0);
            assert!(excitatory || w.iter().all(|&x| x <= 0.0), "{}: one sign per rule", g.path);
            let t = *taus.entry((name(g.post), excitatory)).or_insert(tau(g));
            assert_eq!(t, tau(g), "{}: its population's other rules have another time constant", g.path);
            synapses.push(json!({
                "name": g.path, "pre": name(g.pre), "post": name(g.post), "tau_ms": tau(g) * 1e3,
                "mgi": g.pre == self.inh || g.post == self.inh,
                "pre_index": g.synapses.iter().map(|s| s.pre).collect::<Vec<_>>(),
                "post_index": g.synapses.iter().map(|s| s.post).collect::<Vec<_>>(),
                "weight": w,
                "delay_steps": g.synapses.iter().map(|s| s.delay_steps + 1).collect::<Vec<_>>(),
            }));
        }
        let pop = |o: ObjRef| {
            let ObjRef::Population(p) = o else { unreachable!() };
            let p = &m.populations[p];
            let snnc::ir::NeuronType::Lif { tau_rc, tau_ref, .. } = p.neuron else { panic!("{}: not LIF", p.path) };
            let n = name(o);
            json!({"size": p.size, "tau_rc_ms": tau_rc * 1e3, "tau_ref_ms": tau_ref * 1e3,
                "tau_syn_ex_ms": taus.get(&(n, true)).map_or(1.0, |t| t * 1e3),
                "tau_syn_in_ms": taus.get(&(n, false)).map_or(1.0, |t| t * 1e3)})
        };
        // The go-cue's current, onset and length, read off its node.
        let mut sim = Simulator::<f64>::new(m, &self.l.graph, &self.l.built).without_probes();
        let (mut on, mut len, mut current) = (None, 0, 0.0);
        for k in 1..=2000 {
            sim.step();
            let v = sim.node_output(self.cue_node)[0];
            if v != 0.0 {
                on.get_or_insert(k);
                len += 1;
                current = v;
            }
        }
        json!({
            "dt_ms": m.dt * 1e3, "resolution_ms": 0.1, "grid": "grid",
            "populations": {"grid": pop(self.grid), "inh": pop(self.inh)},
            "synapses": synapses,
            "cue": {"onset_ms": on.unwrap() as f64 * m.dt * 1e3, "length_ms": len as f64 * m.dt * 1e3, "current": current},
            "limit_ms": 15_000.0, "silence_ms": 100.0, "window_ms": 100.0, "windows": n_windows,
            "propagation_neurons": propagation, "window_neurons": windows,
        })
    }
}

fn nest_missing() -> Option<String> {
    let hint = "python3 -m pip install -r tests/references/requirements.txt";
    match std::process::Command::new("python3")
        .args(["-c", "import nest"])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
    {
        Err(e) => Some(format!("python3 not found ({e}): {hint}")),
        Ok(s) if !s.success() => Some(format!("python3 lacks NEST (nest-simulator): {hint}")),
        Ok(_) => None,
    }
}

#[test]
fn the_trained_grid_in_nest_propagates_as_long_and_as_strongly() {
    // Seed 002 ran on NEST: the trained grid rebuilt there (tests/references/nest_grid.py,
    // iaf_psc_exp) must give go-cues activity of about the durations snnc's simulator
    // gives, and windows of about the same spike counts.
    if let Some(reason) = nest_missing() {
        snnc_tests::skip("the_trained_grid_in_nest_propagates_as_long_and_as_strongly", &reason);
        return;
    }
    let grid = Grid::new(loaded());
    let cued: Vec<usize> = (0..400).step_by(10).collect();
    let shown = [28, 123, 257];
    let n_windows = 20;
    let dir = snnc_tests::temp_dir("pointing-nest");
    let export = dir.path().join("grid.json");
    std::fs::write(&export, grid.export(&cued, &shown, n_windows).to_string()).unwrap();
    let out = std::process::Command::new("python3")
        .arg(workspace().join("tests/references/nest_grid.py"))
        .arg(&export)
        .output()
        .unwrap();
    assert!(out.status.success(), "nest_grid.py failed:\n{}", String::from_utf8_lossy(&out.stderr));
    // NEST prints its banner on stdout first: the result is the last line.
    let stdout = String::from_utf8_lossy(&out.stdout);
    let nest: Value = serde_json::from_str(stdout.lines().last().unwrap_or("")).unwrap();

    let ours: Vec<(f64, bool)> = cued.iter().map(|&n| grid.propagation(n)).collect();
    let theirs: Vec<(f64, bool)> = nest["propagation"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| (r[1].as_f64().unwrap(), r[2].as_bool().unwrap()))
        .collect();
    let stats = |d: &[(f64, bool)]| {
        let mut ended: Vec<f64> = d.iter().filter(|x| x.1).map(|x| x.0).collect();
        ended.sort_by(f64::total_cmp);
        let q = |f: f64| ended.get(((ended.len() as f64 - 1.0) * f).round() as usize).copied().unwrap_or(f64::NAN);
        (ended.len(), q(0.25), q(0.5), q(0.75))
    };
    let (a, b) = (stats(&ours), stats(&theirs));
    eprintln!("propagation over {} go-cues: ended, quartiles (s): snnc {a:?}, NEST {b:?}", cued.len());
    for (n, (x, y)) in cued.iter().zip(ours.iter().zip(&theirs)) {
        let mark = |e: bool| if e { " " } else { "+" };
        eprintln!("  neuron {n:3}: snnc {:5.2} s{}  NEST {:5.2} s{}", x.0, mark(x.1), y.0, mark(y.1));
    }
    // Both keep one wave per ring in every window (MG^I off), of about the same size.
    for (k, &n) in shown.iter().enumerate() {
        let theirs: Vec<f64> = nest["windows"][k][1].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
        let ours: Vec<f64> = grid.windows(n, n_windows).into_iter().map(|c| c as f64).collect();
        eprintln!("  windows after a cue at {n}: snnc {ours:?}\n                           NEST {theirs:?}");
        let mean = |v: &[f64]| v[1..].iter().sum::<f64>() / (v.len() - 1) as f64;
        assert!(theirs.iter().all(|&c| c > 0.0), "cue at {n}: the wave dies in NEST: {theirs:?}");
        let ratio = mean(&theirs) / mean(&ours);
        assert!((0.7..1.3).contains(&ratio), "cue at {n}: NEST/snnc spikes per window {ratio:.2}");
    }
    // With MG^I on, the activity ends in both, after times of the same order.
    assert_eq!(a.0, cued.len(), "snnc: every go-cue's activity ends");
    assert!(b.0 * 4 >= cued.len() * 3, "NEST: {} of {} end", b.0, cued.len());
    let ratio = b.2 / a.2;
    assert!((0.5..2.0).contains(&ratio), "median propagation NEST/snnc {ratio:.2}");
}
