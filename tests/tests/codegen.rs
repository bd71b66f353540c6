//! The code generator against the reference simulator, bit for bit:
//! - the shipped models' generated crates (`generated/`, linked here) against
//!   `sim::Simulator` on the same inputs, in process;
//! - 50 random networks (`snnc_tests::random_model`), half in f32, compiled into a
//!   temporary workspace, whose `replay` binaries must write the very probe CSV that
//!   `snnc simulate` writes;
//! - `generated/` is what the compiler emits today, file for file (a stale, missing or
//!   extra file fails), and compiling twice gives the same files, byte for byte.

use snnc::codegen::{Precision, Runtime};
use snnc::ir::{Id, Model};
use snnc::sim::{Real, Simulator};
use snnc::Loaded;
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::process::Command;

use snnc_tests::{workspace, SHIPPED_MODELS};

fn load(path: &Path) -> Loaded {
    snnc::Compiler::new().load(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// A deterministic input for channel `ch` at step `k`: steps, ramps and a sine, so
/// every input moves (and the affordance signals of the grasp models switch on).
fn drive(k: u64, ch: usize) -> f64 {
    let t = k as f64 * 1e-3;
    match ch % 3 {
        0 => f64::from(u8::from((0.05..0.25).contains(&t))),
        1 => 0.6 * (2.0 * std::f64::consts::PI * t / (0.3 + 0.05 * ch as f64)).sin(),
        _ => (t * (1.0 + ch as f64 * 0.1)).min(1.5),
    }
}

/// Neurons of spiking objects that spiked in the simulator's last step (every shipped
/// model's spike height is nonzero).
fn sim_spikes(m: &Model, sim: &Simulator<f64>) -> usize {
    use snnc::ir::ObjRef;
    let ens = m.ensembles.iter().filter(|(_, e)| e.neuron.is_spiking()).map(|(id, _)| ObjRef::Ensemble(id));
    let pops = m.populations.iter().filter(|(_, p)| p.neuron.is_spiking()).map(|(id, _)| ObjRef::Population(id));
    ens.chain(pops).map(|obj| sim.spikes(obj).iter().filter(|&&x| x != 0.0).count()).sum()
}

/// Step the simulator and the generated network side by side; every probe value of every
/// step must have the same bits, and the network must count the simulator's spikes.
fn compare<N: snnc_runtime::Model>(model: &str, steps: u64) {
    let path = workspace().join(format!("models/{model}.snn"));
    let l = load(&path);
    let m = &l.model;
    let mut sim = Simulator::<f64>::new(m, &l.graph, &l.built);
    let mut net = snnc_runtime::zeroed::boxed_zeroed::<N>();
    net.init();
    let inputs: Vec<(Id<snnc::ir::Node>, usize)> = m.inputs().map(|(id, n)| (id, n.size_out)).collect();
    assert_eq!(N::INPUT_CHANNELS.len(), inputs.iter().map(|x| x.1).sum::<usize>());
    let cols = N::PROBE_COLUMNS.len();
    let mut got = vec![0.0; cols];
    let mut total_spikes = 0;
    for k in 1..=steps {
        let mut ch = 0;
        for &(id, size) in &inputs {
            let v: Vec<f64> = (ch..ch + size).map(|c| drive(k, c)).collect();
            sim.set_input(id, &v);
            for (i, x) in v.iter().enumerate() {
                net.set_channel(ch + i, *x).unwrap();
            }
            ch += size;
        }
        sim.step();
        net.advance();
        assert_eq!(net.spikes(), sim_spikes(m, &sim), "{model}: spikes of step {k}");
        total_spikes += net.spikes();
        net.probe_values(&mut got);
        let mut c = 0;
        for (p, probe) in m.probes.iter().enumerate() {
            let data = sim.probe_data(p);
            let want = &data[data.len() - probe.size..];
            for w in want {
                assert_eq!(
                    w.to_bits(),
                    got[c].to_bits(),
                    "{model}: step {k}, {} = {w} in the simulator, {} generated",
                    N::PROBE_COLUMNS[c],
                    got[c]
                );
                c += 1;
            }
        }
        assert_eq!(c, cols);
    }
    assert!(total_spikes > 0, "{model}: no spikes in {steps} steps");
}

#[test]
fn generated_softgrasp_matches_the_simulator() {
    compare::<softgrasp::Network>("softgrasp", 400);
}

#[test]
fn generated_softgrasp_adaptive_matches_the_simulator() {
    compare::<softgrasp_adaptive::Network>("softgrasp_adaptive", 400);
}

#[test]
fn generated_emg_reflex_matches_the_simulator() {
    compare::<emg_reflex::Network>("emg_reflex", 400);
}

#[test]
fn generated_pointing_matches_the_simulator() {
    compare::<pointing::Network>("pointing", 400);
}

#[test]
fn generated_semg_regression_matches_the_simulator() {
    compare::<semg_regression::Network>("semg_regression", 400);
}

/// Every file under `dir` (build output, a top-level `target/`, aside), by its path
/// relative to `dir` with `/` between components; nothing if `dir` does not exist.
fn read_tree(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(dir: &Path, rel: &str, out: &mut BTreeMap<String, Vec<u8>>) {
        let entries = std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
        for entry in entries {
            let entry = entry.unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
            let name = entry.file_name().to_string_lossy().into_owned();
            let path = if rel.is_empty() { name.clone() } else { format!("{rel}/{name}") };
            if entry.file_type().unwrap().is_dir() {
                if !(rel.is_empty() && name == "target") {
                    walk(&entry.path(), &path, out);
                }
            } else {
                let bytes = std::fs::read(entry.path()).unwrap_or_else(|e| panic!("{}: {e}", entry.path().display()));
                out.insert(path, bytes);
            }
        }
    }
    let mut out = BTreeMap::new();
    if dir.exists() {
        walk(dir, "", &mut out);
    }
    out
}

/// How two file trees differ at one path.
enum Difference {
    /// In both, with different bytes.
    Bytes,
    /// Only in the first tree.
    OnlyFirst,
    /// Only in the second tree.
    OnlySecond,
}

/// Every path at which `first` and `second` differ, in order.
fn differences(first: &BTreeMap<String, Vec<u8>>, second: &BTreeMap<String, Vec<u8>>) -> Vec<(String, Difference)> {
    let paths: BTreeSet<&String> = first.keys().chain(second.keys()).collect();
    paths
        .into_iter()
        .filter_map(|path| {
            let d = match (first.get(path), second.get(path)) {
                (Some(a), Some(b)) if a == b => return None,
                (Some(_), Some(_)) => Difference::Bytes,
                (Some(_), None) => Difference::OnlyFirst,
                (None, _) => Difference::OnlySecond,
            };
            Some((path.clone(), d))
        })
        .collect()
}

#[test]
fn generated_crates_are_fresh_and_compiling_is_deterministic() {
    let tmp = snnc_tests::temp_dir("fresh");
    // The crate records the model path as given (`snnc compile models/x.snn` at the
    // workspace root); the other tests use absolute paths.
    std::env::set_current_dir(workspace()).unwrap();
    let mut stale = String::new();
    for model in SHIPPED_MODELS {
        let src = PathBuf::from(format!("models/{model}.snn"));
        let out = tmp.path().join(model);
        let c = snnc::Compiler::new().runtime(Runtime::Path("../../runtime".into()));
        c.compile_crate(&src, &out).unwrap_or_else(|e| panic!("{model}: {e}"));
        let fresh = read_tree(&out);
        assert!(fresh.contains_key("Cargo.toml"), "{model}: the compiler wrote no Cargo.toml: {:?}", fresh.keys());
        let shipped = read_tree(&workspace().join("generated").join(model));
        let diffs = differences(&fresh, &shipped);
        for (path, d) in &diffs {
            let what = match d {
                Difference::Bytes => "is stale (differs from what the compiler writes)",
                Difference::OnlyFirst => "is missing (the compiler writes it)",
                Difference::OnlySecond => "is extra (the compiler does not write it: delete it)",
            };
            stale += &format!("  generated/{model}/{path} {what}\n");
        }
        if !diffs.is_empty() {
            stale += &format!("  → run `cargo run --release -p snnc-cli -- compile models/{model}.snn`\n");
        }
        if model == "softgrasp" {
            let again = tmp.path().join("again");
            c.compile_crate(&src, &again).unwrap();
            let report: Vec<String> = differences(&fresh, &read_tree(&again))
                .into_iter()
                .map(|(path, d)| match d {
                    Difference::Bytes => format!("{path}: different bytes"),
                    Difference::OnlyFirst => format!("{path}: written the first time only"),
                    Difference::OnlySecond => format!("{path}: written the second time only"),
                })
                .collect();
            assert!(report.is_empty(), "compiling {model} twice gave different files:\n  {}", report.join("\n  "));
        }
    }
    assert!(stale.is_empty(), "generated/ is not what the compiler writes today:\n{stale}");
}

/// Reference probe CSV from the simulator at precision `F`.
fn simulate<F: Real>(l: &Loaded, steps: u64) -> Vec<u8> {
    let m = &l.model;
    let mut sim = Simulator::<F>::new(m, &l.graph, &l.built);
    for _ in 0..steps {
        sim.step();
    }
    let data: Vec<Vec<f64>> = (0..m.probes.len()).map(|i| sim.probe_data(i).to_vec()).collect();
    let refs: Vec<&[f64]> = data.iter().map(Vec::as_slice).collect();
    let mut out = Vec::new();
    snnc::io::write_probes(m, &refs, steps as usize, &mut out).unwrap();
    out
}

#[test]
fn fifty_random_networks_replay_bit_identical_to_simulate() {
    const N: u64 = 50;
    const STEPS: u64 = 300;
    let dir = workspace().join("target/random-networks");
    let _ = std::fs::remove_dir_all(dir.join("nets"));
    std::fs::create_dir_all(dir.join("nets")).unwrap();
    let runtime = workspace().join("runtime");
    let mut members = Vec::new();
    let mut expected = Vec::new();
    for seed in 0..N {
        let text = snnc_tests::random_model::random_model(seed);
        let name = format!("r{seed}");
        let file = dir.join("nets").join(format!("{name}.snn"));
        std::fs::write(&file, &text).unwrap();
        let l = load(&file);
        let precision = if seed % 2 == 0 { Precision::F64 } else { Precision::F32 };
        let want = match precision {
            Precision::F64 => simulate::<f64>(&l, STEPS),
            Precision::F32 => simulate::<f32>(&l, STEPS),
        };
        snnc::Compiler::new()
            .precision(precision)
            .runtime(Runtime::Path(runtime.clone()))
            .compile_crate(&file, &dir.join("nets").join(&name))
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        members.push(format!("\"nets/{name}\""));
        expected.push((name, want, text));
    }
    // Names that are hard on the generated Rust: keywords, leading digits, spaces and
    // case. What `check` accepts must build (the collisions it refuses are in the
    // malformed corpus: input_names_same_identifier, table_rows_same_identifier).
    std::fs::write(
        dir.join("nets/tricky.toml"),
        "[[rows]]\nname = \"fn\"\n[[rows]]\nname = \"2nd\"\n[[rows]]\nname = \"A b\"\n[[rows]]\nname = \"self\"\n",
    )
    .unwrap();
    let text = "model tricky_names { dt = 1 ms, seed = 5 }\ntable t = \"tricky.toml\"\n\
                input type[t.rows]\noutput Self[t.rows]\nensemble e { neurons = 30, dims = 4 }\ntype -> e\ne -> Self\n\
                param loop = 1 { min = 0, max = 2 }\nnode gain { function = t => loop }\noutput match\ngain -> match\n\
                probe p = e { synapse = 10 ms }\nprobe P = e\nprobe p_ = gain\n";
    let file = dir.join("nets/tricky_names.snn");
    std::fs::write(&file, text).unwrap();
    let l = load(&file);
    let want = simulate::<f64>(&l, STEPS);
    snnc::Compiler::new()
        .runtime(Runtime::Path(runtime.clone()))
        .compile_crate(&file, &dir.join("nets/tricky_names"))
        .unwrap_or_else(|e| panic!("tricky_names: {e}"));
    members.push("\"nets/tricky_names\"".to_string());
    expected.push(("tricky-names".to_string(), want, text.to_string()));
    // An f32 crate: its replay warns at an input beyond f32's range (W0004, file:line:col)
    // and at the infinite probe value it leads to (W0003), as `snnc simulate` does.
    let file = dir.join("nets/overflow_f32.snn");
    std::fs::write(&file, "model overflow_f32 { dt = 1 ms }\ninput u\nnode n { size_in = 1, function = (t, x) => x * 10 }\nu -> n\nprobe n\n")
        .unwrap();
    snnc::Compiler::new()
        .precision(Precision::F32)
        .runtime(Runtime::Path(runtime.clone()))
        .compile_crate(&file, &dir.join("nets/overflow_f32"))
        .unwrap_or_else(|e| panic!("overflow_f32: {e}"));
    members.push("\"nets/overflow_f32\"".to_string());
    std::fs::write(
        dir.join("Cargo.toml"),
        format!(
            "[workspace]\nresolver = \"2\"\nmembers = [{}]\n\n[profile.release]\nopt-level = 1\ndebug = false\n",
            members.join(", ")
        ),
    )
    .unwrap();
    // The workspace's own lock file: the same pinned versions, nothing fetched.
    std::fs::copy(workspace().join("Cargo.lock"), dir.join("Cargo.lock")).unwrap();
    let status = Command::new(env!("CARGO"))
        .args(["build", "--release", "--offline", "--bins", "-q"])
        .current_dir(&dir)
        .env("CARGO_TARGET_DIR", dir.join("target"))
        // Generated code compiles without a warning (registry crates' lints are capped);
        // by rustc itself, not the lint wrapper CI builds the workspace with.
        .env("RUSTFLAGS", "-D warnings")
        .env_remove("RUSTC_WORKSPACE_WRAPPER")
        .status()
        .expect("cargo runs");
    assert!(status.success(), "the generated crates must build without warnings");
    let input = dir.join("overflow.csv");
    std::fs::write(&input, "u\n0\n1e39\n0\n").unwrap();
    let replay = |args: &[&str]| {
        Command::new(dir.join("target/release/overflow-f32-replay"))
            .args(args)
            .arg("--input")
            .arg(&input)
            .output()
            .unwrap()
    };
    let out = replay(&["--steps", "3"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(err.contains("overflow.csv:3:1: warning[W0004]: column `u` is 1e39: beyond the range of f32"), "{err}");
    assert!(err.contains("warning[W0003]: probe column `n` is inf at step 3"), "{err}");
    assert_eq!(String::from_utf8_lossy(&out.stdout).lines().nth(3), Some("0.003,inf"));
    let out = replay(&["--steps", "18446744073709551615"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("the limit is 1000000000 steps"));
    for (name, want, text) in expected {
        let csv = dir.join(format!("{name}.csv"));
        let out = Command::new(dir.join(format!("target/release/{name}-replay")))
            .args(["--steps", &STEPS.to_string(), "--probe-out"])
            .arg(&csv)
            .output()
            .unwrap();
        assert!(out.status.success(), "{name}: {}", String::from_utf8_lossy(&out.stderr));
        let got = std::fs::read(&csv).unwrap();
        if got != want {
            let line = got.split(|&c| c == b'\n').zip(want.split(|&c| c == b'\n')).position(|(a, b)| a != b);
            panic!("{name}: replay differs from simulate (first at CSV line {line:?})\n{text}");
        }
    }
}
