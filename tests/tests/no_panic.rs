//! `step` has no panicking path: in every shipped model's crate, built as a controller
//! would build it (release, here with fat LTO so that the runtime, libm and std are in
//! one module), no function that `step` can reach — its SIMD versions, the kernels, the
//! libm functions, the CPU-feature dispatch — calls a `noreturn` function (a panic, an
//! abort, a trap), and none reaches a function outside the program (the C library);
//! softgrasp compiled in f32 too.
//! The analysis is `snnc_tests::llvm_ir`; the check is on the optimised IR, so it holds
//! for the code that runs, whatever the source looks like.

use snnc::codegen::{Precision, Runtime};
use snnc_tests::llvm_ir::{Finding, Module};
use snnc_tests::{workspace, SHIPPED_MODELS};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The newest `.ll` file of `stem` (a crate or binary name with `_`) in `deps`.
fn newest_ir(deps: &Path, stem: &str) -> PathBuf {
    let prefix = format!("{stem}-");
    std::fs::read_dir(deps)
        .unwrap()
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| {
            let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
            name.starts_with(&prefix) && name.ends_with(".ll")
        })
        .max_by_key(|p| p.metadata().and_then(|m| m.modified()).ok())
        .unwrap_or_else(|| panic!("no IR of {stem} in {}", deps.display()))
}

/// `cargo build` of replay binaries (`args`, run in `dir`) as a controller would build
/// them, with fat LTO and the whole program's optimised IR written next to them.
fn build_with_ir(dir: &Path, target: &Path, args: &[String]) {
    let status = Command::new(env!("CARGO"))
        .args(["build", "--release", "--offline", "-q", "--bins"])
        .args(args)
        .current_dir(dir)
        .env("CARGO_TARGET_DIR", target)
        .env("CARGO_PROFILE_RELEASE_LTO", "fat")
        .env("CARGO_PROFILE_RELEASE_CODEGEN_UNITS", "1")
        .env("CARGO_PROFILE_RELEASE_DEBUG", "false")
        .env("RUSTFLAGS", "--emit=llvm-ir,link")
        // As a controller builds it: rustc itself, not CI's lint wrapper.
        .env_remove("RUSTC_WORKSPACE_WRAPPER")
        .status()
        .expect("cargo runs");
    assert!(status.success(), "the replay binaries build: {args:?}");
}

/// What `Network::step` of the crate whose replay's IR is `ir` reaches that it must
/// not, as lines of a report.
fn check(model: &str, ir: &Path) -> String {
    let m = Module::parse(&std::fs::read_to_string(ir).unwrap());
    // `Network::step` (never inlined: it holds the dispatch to the SIMD versions) and
    // the body's versions and resolver.
    let mut roots = m.defined_matching("7Network4step17h");
    assert_eq!(roots.len(), 1, "{model}: Network::step");
    // The dispatch is followed: the SIMD versions are reached from `step` itself.
    let from_step = m.reachable(&roots);
    let versions = m.defined_matching("_version17h");
    let missed: Vec<&String> = versions.iter().filter(|v| !from_step.contains(*v)).collect();
    assert!(versions.len() >= 2 && missed.is_empty(), "{model}: versions {versions:?}, not reached {missed:?}");
    roots.extend(m.defined_matching("step_body"));
    let mut report = String::new();
    for f in m.findings(&roots, &[]) {
        let (what, path) = match f {
            Finding::NoReturn { path } => ("panics or aborts", path),
            Finding::External { path } => ("calls outside the program", path),
        };
        report += &format!("{model}: step {what}:\n    {}\n", path.join("\n    → "));
    }
    report
}

#[test]
fn step_reaches_no_panic_abort_or_external_function() {
    let target = workspace().join("target/no-panic");
    let mut args = Vec::new();
    for model in SHIPPED_MODELS {
        let krate = model.replace('_', "-");
        args.extend(["-p".into(), krate.clone(), "--features".into(), format!("{krate}/replay")]);
    }
    build_with_ir(&workspace(), &target, &args);
    let mut report = String::new();
    for model in SHIPPED_MODELS {
        report += &check(model, &newest_ir(&target.join("release/deps"), &format!("{model}_replay")));
    }
    assert!(report.is_empty(), "{report}");
}

#[test]
fn step_in_f32_reaches_no_panic_abort_or_external_function() {
    // softgrasp compiled in f32 (the kernels' other instantiation), renamed so that its
    // artifacts are told apart, in a workspace of its own under target/.
    let dir = workspace().join("target/no-panic/f32");
    // Beside it, the tables it reads, as in models/ (its templates are the built-in std/…).
    let tables = dir.join("tables");
    std::fs::create_dir_all(&tables).unwrap();
    for entry in std::fs::read_dir(workspace().join("models/tables")).unwrap() {
        let path = entry.unwrap().path();
        if path.is_file() {
            std::fs::copy(&path, tables.join(path.file_name().unwrap())).unwrap();
        }
    }
    let text = std::fs::read_to_string(workspace().join("models/softgrasp.snn")).unwrap();
    let file = dir.join("softgrasp32.snn");
    std::fs::write(&file, text.replacen("model softgrasp {", "model softgrasp32 {", 1)).unwrap();
    let out = dir.join("softgrasp32");
    snnc::Compiler::new()
        .precision(Precision::F32)
        .runtime(Runtime::Path(workspace().join("runtime")))
        .compile_crate(&file, &out)
        .expect("softgrasp compiles in f32");
    let manifest = std::fs::read_to_string(out.join("Cargo.toml")).unwrap();
    if !manifest.contains("[workspace]") {
        std::fs::write(out.join("Cargo.toml"), manifest + "\n[workspace]\n").unwrap();
    }
    std::fs::copy(workspace().join("Cargo.lock"), out.join("Cargo.lock")).unwrap();
    let target = workspace().join("target/no-panic");
    build_with_ir(&out, &target, &["--features".into(), "replay".into()]);
    let report = check("softgrasp32", &newest_ir(&target.join("release/deps"), "softgrasp32_replay"));
    assert!(report.is_empty(), "{report}");
}
