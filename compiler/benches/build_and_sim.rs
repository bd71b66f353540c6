//! `cargo bench -p snnc --bench build_and_sim`: NEF build time and reference-simulator
//! step time for the shipped soft-grasping model, and the same build timed in Nengo 4.1 in
//! the same run (if python3 with nengo is available) for the ratio.
//!
//! Figures are medians of several runs on this machine; nothing here asserts a time.

use std::path::Path;
use std::process::Command;
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
    let file = root.join("models/softgrasp.snn");
    let checked = snnc::front::check_file(&file);
    let (model, graph) = (checked.model.expect("softgrasp checks"), checked.graph.expect("softgrasp checks"));
    let n = model.total_neurons();
    println!(
        "model: softgrasp, {} ensembles, {n} neurons, {} connections",
        model.ensembles.len(),
        model.connections.len()
    );

    let start = Instant::now();
    let _ = snnc::front::check_file(&file);
    println!("check:            {:>9.1} ms", start.elapsed().as_secs_f64() * 1e3);

    let runs: Vec<f64> = (0..5)
        .map(|_| {
            let t = Instant::now();
            let b = snnc::build::build(&model, &mut Default::default()).expect("builds");
            std::hint::black_box(&b);
            t.elapsed().as_secs_f64()
        })
        .collect();
    let build = median(runs);
    println!(
        "NEF build:        {:>9.1} ms (median of 5, {} threads)",
        build * 1e3,
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );

    let built = snnc::build::build(&model, &mut Default::default()).expect("builds");
    for precision in ["f64", "f32"] {
        let steps = 500;
        let per_step = if precision == "f64" {
            time_sim::<f64>(&model, &graph, &built, steps)
        } else {
            time_sim::<f32>(&model, &graph, &built, steps)
        };
        println!(
            "simulate ({precision}):   {:>9.1} µs/step ({:.2} ns per neuron-step)",
            per_step * 1e6,
            per_step * 1e9 / n as f64
        );
    }

    // Nengo's build of the same network (same parameters and evaluation points; Nengo
    // samples nothing, only computes activities and solves), timed in the same run.
    let export = std::env::temp_dir().join(format!("snnc-bench-{}.json", std::process::id()));
    let json = serde_json::json!({ "model": model, "built": built, "steps": 0, "ours": {} });
    std::fs::write(&export, serde_json::to_vec(&json).unwrap()).unwrap();
    let script = root.join("tests/nengo/time_build.py");
    match Command::new("python3").arg(&script).arg(&export).output() {
        Ok(out) if out.status.success() => {
            let secs: f64 = String::from_utf8_lossy(&out.stdout).trim().parse().unwrap_or(f64::NAN);
            println!("Nengo 4.1 build:  {:>9.1} ms  → snnc is {:.1}× faster", secs * 1e3, secs / build);
        }
        Ok(out) => {
            println!("Nengo timing skipped: {}", String::from_utf8_lossy(&out.stderr).lines().last().unwrap_or(""))
        }
        Err(e) => println!("Nengo timing skipped: {e}"),
    }
    let _ = std::fs::remove_file(&export);
}

fn time_sim<F: snnc::sim::Real>(
    m: &snnc::ir::Model,
    g: &snnc::ir::Graph,
    b: &snnc::build::BuiltModel,
    steps: usize,
) -> f64 {
    let mut sim = snnc::sim::Simulator::<F>::new(m, g, b);
    for _ in 0..50 {
        sim.step();
    }
    let t = Instant::now();
    for _ in 0..steps {
        sim.step();
    }
    t.elapsed().as_secs_f64() / steps as f64
}
