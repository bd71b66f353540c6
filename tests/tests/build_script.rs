//! A build script that compiles a model (`examples/build.rs`, `snnc::Compiler::compile`)
//! reruns when a file the compiler read changes: here the model's table, in a copy of
//! the example model outside the checkout (`SNNC_EXAMPLE_MODEL` points the script there).

use snnc_tests::workspace;
use std::path::Path;
use std::process::Command;

/// Build the example with its build script on `model`; the generated module's text.
fn build(model: &Path) -> String {
    let out = Command::new(env!("CARGO"))
        // Exactly the build `cargo test --workspace` made (the same packages, so the same
        // unified features; the same flags and wrapper, which CI sets to clippy-driver):
        // everything is fresh but the example's build script and what depends on it. A
        // build of `-p snnc-examples` alone would unify other features and rebuild much of
        // the workspace (minutes in CI).
        .args(["test", "--workspace", "--all-targets", "--no-run", "--offline", "--locked"])
        .args(["--message-format", "json", "-q"])
        .current_dir(workspace())
        .env("SNNC_EXAMPLE_MODEL", model)
        .output()
        .expect("cargo runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let stdout = String::from_utf8(out.stdout).unwrap();
    let out_dir = stdout
        .lines()
        .filter_map(|l| serde_json::from_str::<serde_json::Value>(l).ok())
        .filter(|m| {
            m["reason"] == "build-script-executed" && m["package_id"].as_str().unwrap_or("").contains("examples")
        })
        .find_map(|m| m["out_dir"].as_str().map(String::from))
        .expect("cargo reports the example's build script");
    std::fs::read_to_string(Path::new(&out_dir).join("oscillator.rs")).unwrap()
}

#[test]
fn editing_a_table_the_model_reads_rebuilds_the_crate() {
    let tmp = snnc_tests::temp_dir("build-script");
    let dir = tmp.path();
    for file in ["oscillator.snn", "oscillator.toml"] {
        std::fs::copy(workspace().join("examples/models").join(file), dir.join(file)).unwrap();
    }
    let model = dir.join("oscillator.snn");
    let first = build(&model);
    assert!(first.contains("200"), "the table's 200 neurons");
    // Let the file times differ even on a coarse clock, then edit the table only.
    std::thread::sleep(std::time::Duration::from_millis(1100));
    let table = dir.join("oscillator.toml");
    let text = std::fs::read_to_string(&table).unwrap().replace("neurons = 200", "neurons = 173");
    std::fs::write(&table, text).unwrap();
    let second = build(&model);
    assert_ne!(first, second, "editing the table must rerun the build script");
    assert!(second.contains("173"), "the rebuilt module has the table's new size");
}
