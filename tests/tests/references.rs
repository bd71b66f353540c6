//! Seed 003's numerics against independent references (`tests/references/check.py`):
//! the filter chain's designs against SciPy (`iirnotch`, `butter`, `lfilter`) to 1e-9
//! relative in f64, NMF against scikit-learn's `NMF(init="nndsvda", solver="mu")`
//! (reconstruction error within 1 %), soft-DTW's value and gradient against tslearn.
//! Needs `python3` with scipy, scikit-learn and tslearn (`.ci/run` installs them);
//! without them the test is skipped locally (a `SKIPPED` line) and fails in CI.

use serde_json::json;
use snnc::build::filters::design;
use snnc::ir::Filter;
use snnc::sim::filters::FilterState;
use std::io::Write;
use std::process::{Command, Stdio};

fn references_missing() -> Option<String> {
    let hint = "python3 -m pip install -r tests/references/requirements.txt";
    match Command::new("python3")
        .args(["-c", "import scipy, sklearn, tslearn"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
    {
        Err(e) => Some(format!("python3 not found ({e}): {hint}")),
        Ok(s) if !s.success() => Some(format!("python3 lacks scipy, scikit-learn or tslearn: {hint}")),
        Ok(_) => None,
    }
}

/// Impulse and step responses of one filter designed at `fs`, as the simulator runs it.
fn responses(f: &Filter, fs: f64, n: usize) -> (Vec<f64>, Vec<f64>) {
    let d = design(f, 1.0 / fs);
    let run = |x: &dyn Fn(usize) -> f64| {
        let mut s = FilterState::<f64>::new(&d);
        (0..n).map(|k| s.step(x(k), 1.0 / fs)).collect::<Vec<_>>()
    };
    (run(&|k| f64::from(u8::from(k == 0))), run(&|_| 1.0))
}

#[test]
fn filters_nmf_and_soft_dtw_match_scipy_scikit_learn_and_tslearn() {
    if let Some(reason) = references_missing() {
        snnc_tests::skip("filters_nmf_and_soft_dtw_match_scipy_scikit_learn_and_tslearn", &reason);
        return;
    }
    // Seed 003's chain at the Myo's and the gForcePro's rates.
    let mut filters = Vec::new();
    for fs in [200.0, 1000.0] {
        let n = 4 * fs as usize;
        let notch = Filter::Notch { freq: 50.0, q: 30.0 };
        let (imp, step) = responses(&notch, fs, n);
        filters.push(json!({"name": format!("notch 50 Hz Q 30 at {fs} Hz"), "kind": "notch", "freq": 50.0, "q": 30.0,
            "fs": fs, "n": n, "impulse": imp, "step": step}));
        for order in [2, 4] {
            let hp = Filter::Highpass { cutoff: 20.0, order };
            let (imp, step) = responses(&hp, fs, n);
            filters.push(json!({"name": format!("highpass 20 Hz order {order} at {fs} Hz"), "kind": "highpass",
                "freq": 20.0, "order": order, "fs": fs, "n": n, "impulse": imp, "step": step}));
        }
    }
    // A non-negative 8-channel matrix of two noisy synergies.
    let (m, n, k) = (300, 8, 2);
    let x: Vec<f64> = (0..m * n)
        .map(|ij| {
            let (i, j) = (ij / n, ij % n);
            let (u1, u2) = ((i as f64 * 0.05).sin().abs(), (i as f64 * 0.031).cos().abs());
            let noise = 0.05 * ((ij as f64 * 12.9898).sin() * 43758.5453).fract().abs();
            u1 * (0.2 + 0.1 * j as f64) + u2 * (0.9 - 0.1 * j as f64) + noise
        })
        .collect();
    let (tol, max_iter) = (1e-4, 1000);
    let ours = snnc::train::nmf::factor(&x, m, n, k, max_iter, tol).unwrap();
    let seqs = [
        (vec![0.0, 0.3, 0.7, 1.0, 0.6, 0.1], vec![0.1, 0.2, 0.9, 0.8, 0.0], 0.1),
        (
            (0..40).map(|i| (i as f64 / 6.0).sin()).collect(),
            (0..30).map(|i| ((i as f64 - 2.0) / 5.0).sin()).collect(),
            0.1,
        ),
        (vec![0.5; 10], vec![0.0, 1.0, 0.0], 1.0),
    ];
    let soft: Vec<_> = seqs.iter().map(|(a, b, g)| json!({"a": a, "b": b, "gamma": g})).collect();
    let req = json!({"filters": filters, "nmf": {"x": x, "m": m, "n": n, "k": k, "tol": tol, "max_iter": max_iter},
        "softdtw": soft});
    let script = snnc_tests::workspace().join("tests/references/check.py");
    let mut child = Command::new("python3")
        .arg(script)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("python3 runs");
    child.stdin.take().unwrap().write_all(&serde_json::to_vec(&req).unwrap()).unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success(), "check.py failed:\n{}", String::from_utf8_lossy(&out.stderr));
    let r: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON from check.py");
    for f in r["filters"].as_array().unwrap() {
        let d = f["rel_diff"].as_f64().unwrap();
        eprintln!("{}: largest difference to SciPy {d:.2e} (relative)", f["name"]);
        assert!(d <= 1e-9, "{}: {d:e} from SciPy", f["name"]);
    }
    let sk = r["nmf"]["error"].as_f64().unwrap();
    eprintln!(
        "NMF reconstruction error: ours {:.6} ({} iterations), scikit-learn {sk:.6} ({} iterations)",
        ours.error, ours.iterations, r["nmf"]["iterations"]
    );
    assert!((ours.error - sk).abs() <= 0.01 * sk, "NMF error {} vs scikit-learn {sk}", ours.error);
    for ((a, b, g), t) in seqs.iter().zip(r["softdtw"].as_array().unwrap()) {
        let (v, grad) = snnc::train::softdtw::value_and_grad(a, b, *g);
        let tv = t["value"].as_f64().unwrap();
        assert!((v - tv).abs() <= 1e-9 * tv.abs().max(1.0), "soft-DTW {v} vs tslearn {tv}");
        for (x, y) in grad.iter().zip(t["grad"].as_array().unwrap()) {
            let y = y.as_f64().unwrap();
            assert!((x - y).abs() <= 1e-9 * y.abs().max(1.0), "soft-DTW gradient {x} vs tslearn {y}");
        }
    }
}
