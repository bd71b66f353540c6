//! Cross-check against Nengo 4.1 (the NEF reference). For each network in `tests/nengo/`,
//! snnc builds and simulates it; `tests/nengo/crosscheck.py` rebuilds it in Nengo with the
//! same parameters and compares (see that script's header). Needs `python3` with
//! `nengo==4.1.0`; `.ci/run` installs it. Without Nengo the test is skipped locally and
//! fails in CI (`CI` set).

use snnc::ir::ObjRef;
use std::path::{Path, PathBuf};
use std::process::Command;

const STEPS: u64 = 1000;

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
}

fn nengo_available() -> bool {
    let ok = Command::new("python3")
        .args(["-c", "import nengo; assert nengo.__version__ == '4.1.0'"])
        .status()
        .is_ok_and(|s| s.success());
    if !ok && std::env::var_os("CI").is_some() {
        panic!("CI needs python3 with nengo==4.1.0 (pip install nengo==4.1.0)");
    }
    ok
}

/// Build and simulate one network with snnc; write the case file for the script.
fn case(path: &Path, out: &Path) -> PathBuf {
    let checked = snnc::load::check_file(path);
    let model = checked.model.unwrap_or_else(|| panic!("{} does not check", path.display()));
    let built = snnc::nef::build(&model).unwrap_or_else(|e| panic!("{}", e[0].message));
    let mut sim = snnc::sim::Simulator::<f64>::new(&model, &built);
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
    if !nengo_available() {
        eprintln!("skipped: python3 with nengo 4.1.0 not found");
        return;
    }
    let dir = workspace().join("tests/nengo");
    // SNNC_NENGO_KEEP=DIR keeps the case files for running crosscheck.py by hand.
    let keep = std::env::var_os("SNNC_NENGO_KEEP").map(PathBuf::from);
    let out = keep.clone().unwrap_or_else(|| std::env::temp_dir().join(format!("snnc-nengo-{}", std::process::id())));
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
    if keep.is_none() {
        let _ = std::fs::remove_dir_all(&out);
    }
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
