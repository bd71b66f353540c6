//! A crate compiled into a directory outside this workspace builds there with plain
//! `cargo build --offline` (the runtime vendored into it), its replay prints exactly what
//! `snnc simulate` prints, and a fresh controller binary of the user's own steps it.

use snnc::sim::Simulator;
use snnc_tests::workspace;
use std::path::Path;
use std::process::Command;

const STEPS: u64 = 800;

/// A model of the user's own, in the user's own directory: a standard template
/// (`std/…`, built into the compiler) and a table next to it.
const MODEL: &str = r#"model anywhere { dt = 1 ms, seed = 3 }
use "std/integrator.snn"
table cfg = "cfg.toml"
node drive { function = t => if t < 0.4 s then cfg.level else 0 }
net i = integrator(neurons = cfg.neurons)
drive -> i.u
output value
i.value -> value
probe held = i.value { synapse = 10 ms }
"#;

const CONTROLLER: &str = r#"fn main() {
    let mut net = anywhere::Network::boxed();
    for _ in 0..STEPS {
        net.step();
    }
    // Bits, so the test compares exactly.
    println!("{:016x}", net.probe_held()[0].to_bits());
}
"#;

fn cargo(dir: &Path, args: &[&str], target: &Path) {
    let out = Command::new(env!("CARGO"))
        .args(args)
        .current_dir(dir)
        .env("CARGO_TARGET_DIR", target)
        // A user's plain build: rustc itself, the user's flags (none).
        .env_remove("RUSTC_WORKSPACE_WRAPPER")
        .env_remove("RUSTFLAGS")
        .output()
        .expect("cargo runs");
    assert!(out.status.success(), "cargo {args:?} in {}:\n{}", dir.display(), String::from_utf8_lossy(&out.stderr));
}

#[test]
fn a_crate_compiled_outside_the_workspace_builds_replays_and_drops_into_a_controller() {
    let tmp = tempfile::Builder::new().prefix("snnc-anywhere-").tempdir_in(std::env::temp_dir()).unwrap();
    let root = tmp.path();
    assert!(!root.starts_with(workspace()), "the temporary directory must be outside the workspace");
    let project = root.join("my_controller");
    std::fs::create_dir_all(project.join("src")).unwrap();
    std::fs::write(root.join("cfg.toml"), "level = 0.8\nneurons = 120\n").unwrap();
    std::fs::write(root.join("anywhere.snn"), MODEL).unwrap();

    // `snnc compile anywhere.snn --out my_controller/net`, default runtime: vendored.
    let net = project.join("net");
    let compiled =
        snnc::Compiler::new().compile_crate(&root.join("anywhere.snn"), &net).unwrap_or_else(|e| panic!("{e}"));
    let manifest = std::fs::read_to_string(net.join("Cargo.toml")).unwrap();
    assert!(manifest.contains("path = \"vendor/snnc-runtime\""), "{manifest}");
    assert!(net.join("vendor/snnc-runtime/src/lib.rs").is_file() && net.join("vendor/snnc-ros2/Cargo.toml").is_file());
    assert!(!manifest.contains(&workspace().display().to_string()), "the crate must not point into the checkout");
    // Every file read, the built-in template excepted.
    assert_eq!(compiled.inputs, [root.join("anywhere.snn"), root.join("cfg.toml")]);

    // The workspace's lock file: the pinned versions of the crates the runtime names,
    // resolved offline from the registry cache the workspace build filled.
    std::fs::copy(workspace().join("Cargo.lock"), net.join("Cargo.lock")).unwrap();
    let target = workspace().join("target/anywhere");
    cargo(&net, &["build", "--offline", "-q", "--bins"], &target);
    let csv = root.join("replay.csv");
    let out = Command::new(target.join("debug/anywhere-replay"))
        .args(["--steps", &STEPS.to_string(), "--probe-out"])
        .arg(&csv)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));

    let loaded = snnc::Compiler::new().load(&root.join("anywhere.snn")).unwrap();
    let mut sim = Simulator::<f64>::new(&loaded.model, &loaded.graph, &loaded.built);
    for _ in 0..STEPS {
        sim.step();
    }
    let held = sim.probe_data(0).to_vec();
    let mut want = Vec::new();
    snnc::io::write_probes(&loaded.model, &[&held], STEPS as usize, &mut want).unwrap();
    assert!(std::fs::read(&csv).unwrap() == want, "the replay differs from `snnc simulate`");
    assert!(held[held.len() - 1] > 0.1, "the integrator holds what it integrated: {}", held[held.len() - 1]);

    // `cargo new my_controller`, the crate as a path dependency, `step()` in a loop.
    std::fs::write(
        project.join("Cargo.toml"),
        "[package]\nname = \"my_controller\"\nversion = \"0.1.0\"\nedition = \"2021\"\n\n\
         [dependencies]\nanywhere = { path = \"net\", default-features = false, features = [\"std\"] }\n",
    )
    .unwrap();
    std::fs::write(project.join("src/main.rs"), CONTROLLER.replace("STEPS", &STEPS.to_string())).unwrap();
    std::fs::copy(workspace().join("Cargo.lock"), project.join("Cargo.lock")).unwrap();
    cargo(&project, &["build", "--offline", "-q"], &target);
    let out = Command::new(target.join("debug/my_controller")).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let last = format!("{:016x}\n", held[held.len() - 1].to_bits());
    assert_eq!(String::from_utf8_lossy(&out.stdout), last, "the controller's network differs from the simulator");
}
