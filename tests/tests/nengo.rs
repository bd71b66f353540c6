//! Cross-check against Nengo 4.1 (the NEF reference). For each network in `tests/nengo/`,
//! snnc builds and simulates it; `tests/nengo/crosscheck.py` rebuilds it in Nengo with the
//! same parameters and compares (see that script's header). Needs `python3` with
//! `nengo==4.1.0`; `.ci/run` installs it. Without Nengo the tests are skipped locally (a
//! `SKIPPED` line in the output) and fail in CI (`CI` set).

use snnc::ir::ObjRef;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

const STEPS: u64 = 1000;

use snnc_tests::workspace;

/// Why the cross-check cannot run here, if it cannot: python3 with nengo 4.1.0 is missing.
fn nengo_missing() -> Option<String> {
    let hint = "python3 -m pip install nengo==4.1.0 numpy==2.4.6";
    match Command::new("python3")
        .args(["-c", "import nengo; assert nengo.__version__ == '4.1.0'"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
    {
        Err(e) => Some(format!("python3 not found ({e}); it needs nengo 4.1.0: {hint}")),
        Ok(s) if !s.success() => Some(format!("python3 has no nengo 4.1.0: {hint}")),
        Ok(_) => None,
    }
}

/// Build and simulate one network with snnc; write the case file for the script.
fn case(path: &Path, out: &Path) -> PathBuf {
    let l = snnc::Compiler::new().load(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let (model, built) = (&l.model, &l.built);
    let mut sim = snnc::sim::Simulator::<f64>::new(model, &l.graph, built);
    let mut spikes: Vec<Vec<f64>> = vec![Vec::new(); model.ensembles.len()];
    for _ in 0..STEPS {
        sim.step();
        for (i, s) in spikes.iter_mut().enumerate() {
            s.extend(sim.spikes(ObjRef::Ensemble(snnc::ir::Id::new(i))));
        }
    }
    let probes: Vec<Vec<f64>> = (0..model.probes.len()).map(|i| sim.probe_data(i).to_vec()).collect();
    let json = serde_json::json!({
        "model": model, "built": built, "steps": STEPS,
        "ours": { "probes": probes, "spikes": spikes },
    });
    let file = out.join(format!("{}.json", path.file_stem().unwrap().to_string_lossy()));
    std::fs::write(&file, serde_json::to_vec(&json).unwrap()).unwrap();
    file
}

#[test]
fn nengo_reproduces_snnc_builds_and_spikes() {
    if let Some(reason) = nengo_missing() {
        snnc_tests::skip("nengo_reproduces_snnc_builds_and_spikes", &reason);
        return;
    }
    let dir = workspace().join("tests/nengo");
    // SNNC_NENGO_KEEP=DIR keeps the case files for running crosscheck.py by hand.
    let keep = std::env::var_os("SNNC_NENGO_KEEP").map(PathBuf::from);
    let tmp = keep.is_none().then(|| snnc_tests::temp_dir("nengo"));
    let out = keep.unwrap_or_else(|| tmp.as_ref().unwrap().path().to_path_buf());
    std::fs::create_dir_all(&out).unwrap();
    let mut nets: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "snn"))
        .collect();
    nets.sort();
    assert!(nets.len() >= 9, "the cross-check covers at least 9 networks");
    let cases: Vec<PathBuf> = nets.iter().map(|n| case(n, &out)).collect();
    let result = Command::new("python3").arg(dir.join("crosscheck.py")).args(&cases).output().expect("python3 runs");
    drop(tmp);
    assert!(result.status.success(), "crosscheck.py failed:\n{}", String::from_utf8_lossy(&result.stderr));
    let report: serde_json::Value = serde_json::from_slice(&result.stdout).expect("JSON from crosscheck.py");
    let mut failures = Vec::new();
    for r in report.as_array().unwrap() {
        let name = r["name"].as_str().unwrap();
        let dec = r["decoder_rel_diff"].as_f64().unwrap();
        let mism = r["spike_mismatches"].as_u64().unwrap();
        let probe = r["probe_rel_diff"].as_f64().unwrap();
        eprintln!(
            "{name:>14}: decoders rel diff {dec:.1e}, spike mismatches {mism}/{}, probe diff {probe:.1e}",
            r["spike_entries"]
        );
        if dec > 1e-9 || mism > 0 || probe > 1e-12 {
            failures.push(name.to_string());
        }
    }
    assert!(failures.is_empty(), "differences beyond tolerance in: {failures:?}");
}

/// RMSE of decoding f(u) = sin(uπ − π/2)/2 + 1/2 on a grid, from rates, for snnc's own
/// sampling (mean over seeds).
fn snnc_rmse(n: usize, seeds: u64, grid: &[f64]) -> f64 {
    let mut total = 0.0;
    for seed in 0..seeds {
        let src = format!(
            "model m {{ seed = {seed} }}\nfn f(u) = sin(u*pi - pi/2)/2 + 1/2\nensemble a {{ neurons = {n} }}\nnode b {{ size_in = 1 }}\na -> b : x => f(x)"
        );
        let m = snnc::front::check_text(Path::new("stats.snn"), &src).model.expect("valid");
        let b = snnc::build::build(&m, &mut Default::default()).expect("builds");
        let e = &m.ensembles[snnc::ir::Id::new(0)];
        let points = snnc::build::Matrix { rows: grid.len(), cols: 1, data: grid.to_vec() };
        let acts = snnc::build::activities(e, &b.ensembles[0], &points);
        let dec = &b.connections[0].weights;
        let mut se = 0.0;
        for (p, &u) in grid.iter().enumerate() {
            let y: f64 = (0..n).map(|i| acts.at(p, i) * dec.at(0, i)).sum();
            let f = (u * std::f64::consts::PI - std::f64::consts::FRAC_PI_2).sin() / 2.0 + 0.5;
            se += (y - f).powi(2);
        }
        total += (se / grid.len() as f64).sqrt();
    }
    total / seeds as f64
}

/// Frequency of snnc's 2-D oscillator (the same network Nengo builds in crosscheck.py).
fn snnc_oscillator(seeds: u64, hz: f64, tau: f64, seconds: f64) -> f64 {
    let mut total = 0.0;
    for seed in 0..seeds {
        let src = format!(
            "model m {{ seed = {seed} }}\nconst w = 2*pi * {hz} Hz\nconst tau = {tau} s\nnode kick {{ function = t => if t < 100 ms then [1, 0] else [0, 0] }}\nensemble osc {{ neurons = 200, dims = 2 }}\nkick -> osc\nosc -> osc : x => [x[0] - w*tau*x[1], x[1] + w*tau*x[0]] {{ synapse = tau }}\nprobe xy = osc {{ synapse = 10 ms }}"
        );
        let c = snnc::front::check_text(Path::new("osc.snn"), &src);
        let (m, g) = (c.model.expect("valid"), c.graph.expect("valid"));
        let b = snnc::build::build(&m, &mut Default::default()).expect("builds");
        let mut sim = snnc::sim::Simulator::<f64>::new(&m, &g, &b);
        let steps = (seconds / m.dt).round() as usize;
        for _ in 0..steps {
            sim.step();
        }
        // Slope of the unwrapped phase of (x, y) after the first second, as crosscheck.py.
        let data = sim.probe_data(0);
        let first = (1.0 / m.dt).round() as usize;
        let mut phase = data[2 * first + 1].atan2(data[2 * first]);
        let start = phase;
        for k in first + 1..steps {
            let p = data[2 * k + 1].atan2(data[2 * k]);
            let mut d = p - phase.rem_euclid(2.0 * std::f64::consts::PI);
            d = (d + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI;
            phase += d;
        }
        let span = (steps - 1 - first) as f64 * m.dt;
        total += (phase - start) / (2.0 * std::f64::consts::PI * span);
    }
    total / seeds as f64
}

#[test]
fn statistics_with_own_sampling_match_nengo() {
    if let Some(reason) = nengo_missing() {
        snnc_tests::skip("statistics_with_own_sampling_match_nengo", &reason);
        return;
    }
    let ns = [50usize, 100, 200, 400, 800];
    let seeds = 8u64;
    let grid: Vec<f64> = (0..1001).map(|i| -1.0 + 2.0 * i as f64 / 1000.0).collect();
    let (hz, tau, seconds, osc_seeds) = (1.0, 0.1, 6.0, 3u64);
    let spec = serde_json::json!({
        "ns": ns, "seeds": seeds, "grid": grid.len(),
        "oscillator": { "hz": hz, "tau": tau, "seconds": seconds, "seeds": osc_seeds },
    });
    let dir = workspace().join("tests/nengo");
    let out =
        Command::new("python3").arg(dir.join("crosscheck.py")).arg("--stats").arg(spec.to_string()).output().unwrap();
    assert!(out.status.success(), "crosscheck.py --stats failed:\n{}", String::from_utf8_lossy(&out.stderr));
    let theirs: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let mut bad = Vec::new();
    for n in ns {
        let ours = snnc_rmse(n, seeds, &grid);
        let nengo = theirs["rmse"][n.to_string()].as_f64().unwrap();
        let rel = (ours - nengo).abs() / nengo;
        eprintln!(
            "decode RMSE n = {n:>3}: snnc {ours:.5}, Nengo {nengo:.5} ({:+.1} %)",
            100.0 * (ours - nengo) / nengo
        );
        if rel > 0.10 {
            bad.push(format!("rmse n={n}"));
        }
    }
    let ours = snnc_oscillator(osc_seeds, hz, tau, seconds);
    let nengo = theirs["oscillator_hz"].as_f64().unwrap();
    let rel = (ours - nengo).abs() / nengo;
    eprintln!(
        "oscillator: snnc {ours:.4} Hz, Nengo {nengo:.4} Hz, target {hz} Hz ({:+.2} % vs Nengo)",
        100.0 * (ours - nengo) / nengo
    );
    if rel > 0.01 {
        bad.push("oscillator frequency".into());
    }
    assert!(bad.is_empty(), "outside tolerance: {bad:?}");
}
