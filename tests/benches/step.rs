//! Step time of generated code, side by side in one run (`cargo bench -p snnc-tests
//! --bench step`): the generated softgrasp crate, the reference simulator on the same
//! model, Nengo 4.1's simulator on the same network (if python3 has nengo), and a
//! generated network of 1 000 000 neurons (built into `target/bench-1m`). One core.

use snnc_tests::workspace;
use std::process::Command;
use std::time::Instant;

/// Median seconds per step over batches.
fn median(mut step: impl FnMut(), batches: usize, per_batch: usize) -> f64 {
    for _ in 0..per_batch {
        step();
    }
    let mut t: Vec<f64> = (0..batches)
        .map(|_| {
            let s = Instant::now();
            for _ in 0..per_batch {
                step();
            }
            s.elapsed().as_secs_f64() / per_batch as f64
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

fn main() {
    let file = workspace().join("models/softgrasp.snn");
    let loaded = snnc::Compiler::new().load(&file).expect("softgrasp builds");
    let model = &loaded.model;
    let n = model.total_neurons();

    let mut net = softgrasp::Network::boxed();
    // The grasp signal on, so the network is active.
    net.inputs.activate[0] = 1.0;
    let generated = median(
        || {
            net.step();
        },
        41,
        200,
    );
    println!(
        "generated softgrasp (f64): {:>9.2} µs/step median ({:.3} ns per neuron-step, {n} neurons)",
        generated * 1e6,
        generated * 1e9 / n as f64
    );
    let mut sim = snnc::sim::Simulator::<f64>::new(model, &loaded.graph, &loaded.built);
    let (id, _) = model.inputs().next().expect("an input");
    sim.set_input(id, &[1.0, 0.0, 0.0, 0.0]);
    let reference = median(|| sim.step(), 5, 20);
    println!(
        "reference simulator:       {:>9.2} µs/step  → generated is {:.0}× faster",
        reference * 1e6,
        reference / generated
    );

    let tmp = snnc_tests::temp_dir("step-bench");
    let export = tmp.path().join("softgrasp.json");
    let json = serde_json::json!({ "model": model, "built": loaded.built, "steps": 0, "ours": {} });
    std::fs::write(&export, serde_json::to_vec(&json).unwrap()).unwrap();
    match Command::new("python3").arg(workspace().join("tests/nengo/time_sim.py")).arg(&export).arg("200").output() {
        Ok(out) if out.status.success() => {
            let us: f64 = String::from_utf8_lossy(&out.stdout).trim().parse().unwrap_or(f64::NAN);
            println!(
                "Nengo 4.1 simulator:       {us:>9.2} µs/step  → generated is {:.0}× faster",
                us / (generated * 1e6)
            );
        }
        Ok(out) => {
            println!("Nengo timing skipped: {}", String::from_utf8_lossy(&out.stderr).lines().last().unwrap_or(""))
        }
        Err(e) => println!("Nengo timing skipped: {e}"),
    }
    drop(tmp);

    // Opt-in: the million-neuron crate takes about a minute to build (NEF) and about
    // three to compile (rustc); see docs/codegen.md.
    if std::env::var_os("SNNC_BENCH_1M").is_some() {
        million();
    } else {
        println!("1M-neuron network: set SNNC_BENCH_1M=1 to build and time it");
    }
}

/// 1000 ensembles of 1000 LIF neurons in a ring of decoded connections.
fn million() {
    let dir = workspace().join("target/bench-1m");
    std::fs::create_dir_all(&dir).unwrap();
    let mut text =
        String::from("model million { dt = 1 ms, seed = 1 }\nnode u { function = t => sin(2 * pi * t / 1 s) }\n");
    for i in 0..1000 {
        text += &format!("ensemble e{i} {{ neurons = 1000 }}\n");
    }
    text += "u -> e0\n";
    for i in 1..1000 {
        text += &format!("e{} -> e{i} : x => 0.9 * x\n", i - 1);
    }
    text += "probe out = e999 { synapse = 10 ms }\n";
    let file = dir.join("million.snn");
    std::fs::write(&file, text).unwrap();
    // f32: the precision a controller of this size would use.
    let (precision, name) = (snnc::codegen::Precision::F32, "f32");
    let out = dir.join(name);
    let start = Instant::now();
    snnc::Compiler::new()
        .precision(precision)
        .runtime(snnc::codegen::Runtime::Path(workspace().join("runtime")))
        .compile_crate(&file, &out)
        .expect("the million-neuron model compiles");
    let compile = start.elapsed().as_secs_f64();
    // Its own workspace: it lives under target/, inside this one.
    let manifest = std::fs::read_to_string(out.join("Cargo.toml")).unwrap();
    if !manifest.contains("[workspace]") {
        std::fs::write(out.join("Cargo.toml"), manifest + "\n[workspace]\n").unwrap();
    }
    let _ = std::fs::copy(workspace().join("Cargo.lock"), out.join("Cargo.lock"));
    let status = Command::new(env!("CARGO"))
        .args(["build", "--release", "--offline", "-q"])
        // Its binary is looked for in its own target/, wherever the caller's builds go.
        .env_remove("CARGO_TARGET_DIR")
        .current_dir(&out)
        .status()
        .expect("cargo runs");
    assert!(status.success());
    let bench =
        Command::new(out.join("target/release/million-replay")).args(["--steps", "1000", "--bench"]).output().unwrap();
    print!("1M-neuron ring ({name}, compiled in {compile:.1} s): {}", String::from_utf8_lossy(&bench.stdout));
}
