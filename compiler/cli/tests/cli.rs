//! The `snnc` binary: exit codes, outputs and files, as a user sees them.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn snnc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_snnc")).args(args).current_dir(root()).output().expect("snnc runs")
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).ancestors().nth(2).unwrap().to_path_buf()
}

fn scratch(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("snnc-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

#[test]
fn check_exit_codes_distinguish_valid_invalid_and_unreadable() {
    let ok = snnc(&["check", "models/softgrasp.snn"]);
    assert_eq!(ok.status.code(), Some(0), "{}", text(&ok.stderr));
    assert!(text(&ok.stderr).contains("ok: models/softgrasp.snn"));
    let bad = scratch("bad.snn", "ensemble a { neurons = 10 }\na -> missing\n");
    let out = snnc(&["check", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    let err = text(&out.stderr);
    assert!(err.contains("bad.snn:2:6: error[E0301]: unknown object `missing`"), "{err}");
    let out = snnc(&["check", "no/such/file.snn"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("error[E0001]: cannot read `no/such/file.snn`: no such file"));
    let out = snnc(&["check"]);
    assert_eq!(out.status.code(), Some(2), "usage error");
}

#[test]
fn inspect_json_has_the_documented_keys() {
    let out = snnc(&["inspect", "--json", "models/pointing.snn"]);
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in [
        "model",
        "dt",
        "seed",
        "totals",
        "inputs",
        "outputs",
        "probes",
        "params",
        "trainings",
        "datasets",
        "subnets",
        "ensembles",
    ] {
        assert!(v.get(key).is_some(), "missing key {key}");
    }
    assert_eq!(v["totals"]["population_neurons"], 450);
}

#[test]
fn a_dataset_is_replaced_from_the_command_line_and_a_bad_one_writes_nothing() {
    // A small model that fits decoders to a dataset; its own file and a user's.
    let model = r#"
        dataset rec = "own.csv"
        input u
        input y
        ensemble a { neurons = 50 }
        node out { size_in = 1, function = x => x }
        u -> a
        conn fit = a -> out : x => 0
        train t { kind = decoders, data = rec, learn = [fit], targets = y }
        probe out
    "#;
    let rows = |f: &dyn Fn(f64) -> f64| {
        let mut s = String::from("t,u,y\n");
        (0..500).for_each(|k| {
            s.push_str(&format!("{},{},{}\n", k as f64 * 1e-3, (k as f64 / 80.0).sin(), f((k as f64 / 80.0).sin())))
        });
        s
    };
    let m = scratch("ds_model.snn", model);
    scratch("own.csv", &rows(&|u| u));
    let mine = scratch("mine.csv", &rows(&|u| -u));
    let json = snnc(&["inspect", "--json", m.to_str().unwrap()]);
    let v: serde_json::Value = serde_json::from_slice(&json.stdout).unwrap();
    assert_eq!(v["datasets"][0]["name"], "rec");
    assert_eq!(v["datasets"][0]["columns"], serde_json::json!(["t", "u", "y"]));
    assert!(v["datasets"][0]["path"].as_str().unwrap().ends_with("own.csv"));
    // The decoders follow the dataset given: y = u, then y = −u.
    let export = |extra: &[&str], name: &str| {
        let out_path = m.with_file_name(name);
        let mut args = vec!["build", m.to_str().unwrap(), "--export", out_path.to_str().unwrap()];
        args.extend_from_slice(extra);
        let out = snnc(&args);
        assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
        assert!(text(&out.stdout).contains("training t: fit: 500 samples"), "{}", text(&out.stdout));
        let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out_path).unwrap()).unwrap();
        let w: Vec<f64> = v["built"]["connections"][1]["weights"]["data"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        w
    };
    let own = export(&[], "own.json");
    let swapped = export(&["--dataset", &format!("rec={}", mine.display())], "mine.json");
    assert!(
        own.iter().zip(&swapped).all(|(a, b)| (a + b).abs() < 1e-9 * (1.0 + a.abs())),
        "y = −u negates every decoder"
    );
    // A malformed row: its file:line:col, exit 1, and no crate directory.
    let bad = scratch("bad_ds.csv", "t,u,y\n0,0.1,0.2\n0.001,x,0.3\n");
    let crate_dir = m.with_file_name("never_written");
    let out = snnc(&[
        "compile",
        m.to_str().unwrap(),
        "--out",
        crate_dir.to_str().unwrap(),
        "--dataset",
        &format!("rec={}", bad.display()),
    ]);
    assert_eq!(out.status.code(), Some(1));
    let err = text(&out.stderr);
    assert!(err.contains("bad_ds.csv:3:7: error[E0903]: `x` is not a finite number"), "{err}");
    assert!(!crate_dir.exists(), "nothing written");
    // A name the model does not declare.
    let out = snnc(&["build", m.to_str().unwrap(), "--dataset", "nosuch=x.csv"]);
    assert_eq!(out.status.code(), Some(1));
    let err = text(&out.stderr);
    assert!(err.contains("error[E0216]") && err.contains("the model's datasets: rec"), "{err}");
    let out = snnc(&["build", m.to_str().unwrap(), "--dataset", "rec"]);
    assert_eq!(out.status.code(), Some(2), "NAME=PATH is required");
    // A `t` column that jumps to 10⁹ s is refused, not replayed for years.
    let long = scratch("long_ds.csv", "t,u,y\n0,0.1,0.1\n1e9,0.2,0.2\n");
    let t = std::time::Instant::now();
    let out = snnc(&["build", m.to_str().unwrap(), "--dataset", &format!("rec={}", long.display())]);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("error[E0504]: dataset `rec` lasts"), "{}", text(&out.stderr));
    assert!(t.elapsed().as_secs() < 10);
}

#[test]
fn compile_writes_a_whole_crate_or_nothing_and_only_where_it_may() {
    let model = scratch("tiny.snn", "input u\nensemble a { neurons = 20 }\nu -> a\nprobe a\n");
    let dir = model.with_file_name("tiny_crate");
    let _ = std::fs::remove_dir_all(&dir);
    let compile = |extra: &[&str]| {
        let mut args = vec!["compile", model.to_str().unwrap(), "--out", dir.to_str().unwrap()];
        args.extend_from_slice(extra);
        snnc(&args)
    };
    // A directory of someone else's files is refused, untouched; --force writes into it.
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("notes.txt"), "mine").unwrap();
    let out = compile(&[]);
    assert_eq!(out.status.code(), Some(2), "{}", text(&out.stderr));
    assert!(
        text(&out.stderr).contains("error[E0004]") && text(&out.stderr).contains("--force"),
        "{}",
        text(&out.stderr)
    );
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1, "nothing written");
    assert_eq!(compile(&["--force"]).status.code(), Some(0));
    // Its own crate it rewrites without --force.
    let out = compile(&[]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    // A file that cannot be written (here a directory in its place) fails the compile
    // before any file is replaced: no new Cargo.toml, no temporary files.
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("src/lib.rs")).unwrap();
    let out = compile(&["--force"]);
    assert_eq!(out.status.code(), Some(2), "{}", text(&out.stderr));
    assert!(!dir.join("Cargo.toml").exists(), "no file of a failed compile");
    let mut left = Vec::new();
    for e in std::fs::read_dir(&dir).unwrap().chain(std::fs::read_dir(dir.join("src")).unwrap()) {
        left.push(e.unwrap().file_name().to_string_lossy().into_owned());
    }
    left.sort();
    assert_eq!(left, ["lib.rs", "src"], "only what was there before");
    // A compile that fails before writing creates no directory.
    let _ = std::fs::remove_dir_all(&dir);
    let out = snnc(&["compile", "models/does_not_exist.snn", "--out", dir.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(!dir.exists());
    // A file where the directory should be.
    std::fs::write(&dir, "x").unwrap();
    assert!(text(&compile(&[]).stderr).contains("is not a directory"));
    let _ = std::fs::remove_file(&dir);
}

#[test]
fn an_ensemble_too_large_to_build_is_refused_before_allocating() {
    // `check` accepts it; its activities at 200 000 evaluation points (149 GiB) and the
    // solver's Gram matrix (75 GiB) would not fit.
    let m = scratch("huge.snn", "ensemble big { neurons = 100000 }\n");
    assert_eq!(snnc(&["check", m.to_str().unwrap()]).status.code(), Some(0));
    let t = std::time::Instant::now();
    let out = snnc(&["build", m.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stderr));
    let err = text(&out.stderr);
    assert!(
        err.contains("error[E0805]: ensemble `big`: 100000 neurons × 200000 evaluation points need 223.5 GiB"),
        "{err}"
    );
    assert!(t.elapsed().as_secs() < 10, "refused up front, not after sampling");
}

#[test]
fn a_file_that_is_not_utf8_is_located_and_check_and_fmt_agree_on_the_exit_code() {
    let dir = std::env::temp_dir().join(format!("snnc-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let model = dir.join("latin1.snn");
    std::fs::write(&model, b"input u\nprobe u // caf\xe9\n").unwrap();
    for cmd in ["check", "fmt"] {
        let out = snnc(&[cmd, model.to_str().unwrap()]);
        let err = text(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{cmd}: {err}");
        assert!(err.contains("latin1.snn:2:15: error[E0002]") && err.contains("invalid byte 0xe9"), "{cmd}: {err}");
    }
    // A CSV says so in its help.
    std::fs::write(&model, "input u\nprobe u\n").unwrap();
    let csv = dir.join("latin1.csv");
    std::fs::write(&csv, b"u\n1\n\xe9\n").unwrap();
    let out = snnc(&["simulate", model.to_str().unwrap(), "--steps", "2", "--input", csv.to_str().unwrap()]);
    let err = text(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("latin1.csv:3:1: error[E0002]") && err.contains("data files must be saved as UTF-8"), "{err}");
}

#[test]
fn an_ensemble_too_costly_to_sample_or_solve_is_refused_up_front() {
    // 1 024 dimensions build in seconds (the rotation of the sampled points runs along
    // contiguous rows; it took 19 s); 4 096 would take minutes and are refused, as is a
    // solve that fits in memory but would run for hours.
    let m = scratch("dims1024.snn", "ensemble a { neurons = 100, dims = 1024 }\n");
    let out = snnc(&["build", m.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    for (name, model, says) in [
        ("dims4096.snn", "ensemble a { neurons = 100, dims = 4096 }\n", "in 4096 dimensions takes 3.2e11 operations"),
        (
            "solve.snn",
            "ensemble big { neurons = 14000, eval_count = 28000 }\n",
            "14000 neurons × 28000 evaluation points take 5.5e12 operations",
        ),
    ] {
        let m = scratch(name, model);
        let t = std::time::Instant::now();
        let out = snnc(&["build", m.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(1), "{}", text(&out.stderr));
        let err = text(&out.stderr);
        assert!(err.contains("error[E0805]") && err.contains(says), "{err}");
        assert!(t.elapsed().as_secs() < 10, "refused up front, not after sampling");
    }
}

#[test]
fn a_value_that_drives_the_network_to_infinity_is_reported() {
    // One finite row of 1e308 (readable) through a transform of 10 overflows to inf.
    let m = scratch("overflow.snn", "input u\nnode n { size_in = 1, function = x => x[0] * 10 }\nu -> n\nprobe n\n");
    let input = scratch("overflow.csv", "u\n0\n1e308\n0\n");
    let out = snnc(&["simulate", m.to_str().unwrap(), "--steps", "5", "--input", input.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let err = text(&out.stderr);
    assert!(err.contains("warning[W0003]: probe `n` is inf at step"), "{err}");
    assert_eq!(err.matches("W0003").count(), 1, "once per run: {err}");
    // In f32, 1e39 is already beyond the range of the type: said before the run.
    let big = scratch("f32.csv", "u\n0\n1e39\n");
    let out = snnc(&[
        "simulate",
        m.to_str().unwrap(),
        "--steps",
        "3",
        "--input",
        big.to_str().unwrap(),
        "--precision",
        "f32",
    ]);
    let err = text(&out.stderr);
    assert!(err.contains("warning[W0004]: input `u` is 1e39 in data row 2"), "{err}");
    // Into an ensemble whose voltages nothing probes: its decoded value stays finite, but
    // the neurons it drove to NaN never fire again; said with the step and the object.
    let m = scratch("silenced.snn", "input u\nensemble e { neurons = 20 }\nu -> e\nprobe e\n");
    let out = snnc(&["simulate", m.to_str().unwrap(), "--steps", "5", "--input", input.to_str().unwrap()]);
    let err = text(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    assert!(err.contains("of `e` is NaN or infinite after step 3 (t = 0.003 s)"), "{err}");
    assert_eq!(err.matches("W0003").count(), 1, "once per run: {err}");
}

#[test]
fn input_csv_errors_say_what_is_wrong_once() {
    let m = scratch("csvmsg.snn", "input u\ninput v\nensemble a { neurons = 10 }\nu -> a\nv -> a\nprobe a\n");
    let run = |csv: &str| {
        let input = scratch("csvmsg.csv", csv);
        let out = snnc(&["simulate", m.to_str().unwrap(), "--steps", "3", "--input", input.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(1));
        text(&out.stderr)
    };
    let e = run("u,v\n1,\n");
    assert!(e.contains("csvmsg.csv:2:3: error[E0903]: an empty value"), "{e}");
    let e = run("u,t\n1,0\n");
    assert!(e.contains("csvmsg.csv:1:3: error[E0902]: `t` must be the first column"), "{e}");
    let e = run("u,v\n1,2\n1,2,3\n");
    assert!(e.contains("csvmsg.csv:3:1: error[E0901]: row has 3 fields, the header has 2"), "{e}");
    assert_eq!(e.matches("fields").count(), 1, "said once: {e}");
}

#[test]
fn fmt_check_reports_and_fmt_rewrites_in_place() {
    let messy = scratch("messy.snn", "ensemble   a{neurons=10}\n");
    let out = snnc(&["fmt", "--check", messy.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(std::fs::read_to_string(&messy).unwrap(), "ensemble   a{neurons=10}\n", "--check changes nothing");
    assert_eq!(snnc(&["fmt", messy.to_str().unwrap()]).status.code(), Some(0));
    assert_eq!(std::fs::read_to_string(&messy).unwrap(), "ensemble a { neurons = 10 }\n");
    assert_eq!(snnc(&["fmt", "--check", messy.to_str().unwrap()]).status.code(), Some(0));
    // A file that does not parse is left untouched.
    let broken = scratch("broken.snn", "ensemble a { neurons = }\n");
    assert_eq!(snnc(&["fmt", broken.to_str().unwrap()]).status.code(), Some(1));
    assert_eq!(std::fs::read_to_string(&broken).unwrap(), "ensemble a { neurons = }\n");
}

#[test]
fn simulate_writes_the_same_csv_twice_and_reads_inputs() {
    let model = scratch(
        "sim.snn",
        "model s { seed = 3 }\ninput u\nensemble a { neurons = 50 }\nu -> a\nprobe y = a { synapse = 10 ms }\nprobe u\n",
    );
    let input = scratch("in.csv", "t,u\n0,0\n0.05,1\n");
    let out1 = scratch("out1.csv", "");
    let out2 = scratch("out2.csv", "");
    for out in [&out1, &out2] {
        let r = snnc(&[
            "simulate",
            model.to_str().unwrap(),
            "--steps",
            "100",
            "--input",
            input.to_str().unwrap(),
            "--probe-out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(r.status.code(), Some(0), "{}", text(&r.stderr));
    }
    let a = std::fs::read_to_string(&out1).unwrap();
    assert_eq!(a, std::fs::read_to_string(&out2).unwrap(), "deterministic output");
    let lines: Vec<&str> = a.lines().collect();
    assert_eq!(lines[0], "t,y,u");
    assert_eq!(lines.len(), 101);
    // Zero-order hold: the row at t = 0.05 s drives the step that starts then (step 51).
    assert!(lines[50].ends_with(",0.0") && lines[51].ends_with(",1.0"), "{}\n{}", lines[50], lines[51]);
    let bad = scratch("bad.csv", "t,v\n0,1\n");
    let r = snnc(&["simulate", model.to_str().unwrap(), "--steps", "1", "--input", bad.to_str().unwrap()]);
    assert_eq!(r.status.code(), Some(1));
    assert!(text(&r.stderr).contains("bad.csv:1:3: error[E0902]: column `v` is not a model input channel"));
}

#[test]
fn build_export_is_json_with_every_parameter() {
    let export = scratch("params.json", "");
    let r = snnc(&["build", "--export", export.to_str().unwrap(), "tests/nengo/decode_1d.snn"]);
    assert_eq!(r.status.code(), Some(0), "{}", text(&r.stderr));
    assert!(text(&r.stdout).contains("solver RMSE"));
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&export).unwrap()).unwrap();
    let e = &v["built"]["ensembles"][0];
    for key in ["gain", "bias", "encoders", "eval_points", "initial_voltage"] {
        assert!(!e[key].is_null(), "missing {key}");
    }
    assert!(v["built"]["connections"][1]["decoders"].is_object());
}

#[test]
fn explain_knows_every_code() {
    let out = snnc(&["explain", "e0401"]);
    assert_eq!(out.status.code(), Some(0));
    assert!(text(&out.stdout).starts_with("E0401: units do not match"));
    assert_eq!(snnc(&["explain", "E9999"]).status.code(), Some(2));
}

/// The installed binary, not the checkout: `cargo install` copies the built `snnc` into
/// a `bin/` folder; here it is copied into a fresh directory, and a model there uses the
/// standard templates (built into the binary) and compiles with the runtime vendored.
#[test]
fn an_installed_snnc_works_in_any_directory() {
    let home = std::env::temp_dir().join(format!("snnc-installed-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&home);
    std::fs::create_dir_all(home.join("bin")).unwrap();
    let exe = home.join("bin/snnc");
    std::fs::copy(env!("CARGO_BIN_EXE_snnc"), &exe).unwrap();
    let project = home.join("project");
    std::fs::create_dir_all(&project).unwrap();
    std::fs::write(
        project.join("reach.snn"),
        "model reach { dt = 1 ms }\nuse \"std/primitives.snn\"\ninput go\noutput u\n\
         net h = hand_primitive(period = 2 s, osc_neurons = 50, hold_neurons = 20)\ngo -> h.start\nh.osc.osc -> u : x => hand_activation(x, 0, 1)\n",
    )
    .unwrap();
    let run = |args: &[&str]| Command::new(&exe).args(args).current_dir(&project).output().unwrap();
    let out = run(&["check", "reach.snn"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let out = run(&["compile", "reach.snn", "--out", "net", "--no-train"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let manifest = std::fs::read_to_string(project.join("net/Cargo.toml")).unwrap();
    assert!(manifest.contains("snnc-runtime = { path = \"vendor/snnc-runtime\""), "{manifest}");
    assert!(project.join("net/vendor/snnc-runtime/src/lif.rs").is_file());
    // `--runtime path=DIR` is read from the working directory, like every other path.
    let out = run(&["compile", "reach.snn", "--out", "net2", "--runtime", "path=../rt"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let manifest = std::fs::read_to_string(project.join("net2/Cargo.toml")).unwrap();
    assert!(manifest.contains(&format!("path = \"{}/../rt\"", project.display())), "{manifest}");
    assert!(!project.join("net2/vendor").exists());
    let out = run(&["compile", "reach.snn", "--runtime", "git"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("expected `auto`, `vendored`, `path=DIR` or `version=X`"));
    let out = run(&["check", "missing_std.snn"]);
    assert_eq!(out.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(&home);
}

#[test]
fn graph_prints_dot_and_reports_invalid_models() {
    let out = snnc(&["graph", "models/softgrasp.snn"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let dot = text(&out.stdout);
    assert!(dot.starts_with("// snnc graph: model softgrasp"), "{dot}");
    let body = dot.lines().find(|l| !l.starts_with("//")).unwrap();
    assert!(body.starts_with("digraph"), "{body}");
    assert!(dot.contains("subgraph \"cluster_reflexes.contact[…]\""), "clusters nest as in the model");
    assert!(!dot.contains(&root().display().to_string()), "no absolute paths");
    let expanded = text(&snnc(&["graph", "--expand", "models/softgrasp.snn"]).stdout);
    assert!(expanded.contains("subgraph \"cluster_reflexes.contact[Right_Hand_Thumb_Flexion]\""), "{expanded}");
    assert!(expanded.lines().count() > dot.lines().count());

    let bad = scratch("bad_graph.snn", "ensemble a { neurons = 10 }\na -> missing\n");
    let out = snnc(&["graph", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("error[E0301]: unknown object `missing`"), "{}", text(&out.stderr));
    assert!(out.stdout.is_empty());
    assert_eq!(snnc(&["graph", "no/such/file.snn"]).status.code(), Some(2));
}

#[test]
fn graph_out_writes_dot_and_needs_dot_for_svg() {
    let model = scratch("g.snn", "model g\ninput u\nensemble a { neurons = 20 }\nu -> a\n");
    let dir = model.parent().unwrap().to_path_buf();
    let dot_path = dir.join("g.dot");
    let out = snnc(&["graph", model.to_str().unwrap(), "--out", dot_path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let stdout = text(&snnc(&["graph", model.to_str().unwrap()]).stdout);
    assert_eq!(std::fs::read_to_string(&dot_path).unwrap(), stdout);
    let png = dir.join("g.png");
    assert_eq!(snnc(&["graph", model.to_str().unwrap(), "--out", png.to_str().unwrap()]).status.code(), Some(2));

    // Without Graphviz on PATH, an SVG is a usage error that says what is missing.
    let svg = dir.join("g.svg");
    let out = Command::new(env!("CARGO_BIN_EXE_snnc"))
        .args(["graph", model.to_str().unwrap(), "--out", svg.to_str().unwrap()])
        .env("PATH", dir.join("no-such-bin"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("needs Graphviz's `dot` program"), "{}", text(&out.stderr));
    assert!(!svg.exists());
    // With it, a real SVG.
    if Command::new("dot").arg("-V").output().is_ok_and(|o| o.status.success()) {
        let out = snnc(&["graph", model.to_str().unwrap(), "--out", svg.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
        assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    } else {
        // Visible past libtest's capture; CI installs Graphviz (.ci/run), so there it fails.
        let reason = "Graphviz `dot` is not on PATH (apt-get install graphviz)";
        assert!(std::env::var_os("CI").is_none(), "graph_out_writes_dot_and_needs_dot_for_svg: {reason}");
        let _ = writeln!(std::io::stderr(), "SKIPPED graph_out_writes_dot_and_needs_dot_for_svg (SVG part): {reason}");
    }
}

/// The diagrams under docs/graphs/ are what `snnc graph` prints for the shipped models.
#[test]
fn committed_graphs_are_current() {
    let models = ["softgrasp", "softgrasp_adaptive", "emg_reflex", "pointing", "semg_regression"];
    let mut stale = Vec::new();
    for m in models {
        let out = snnc(&["graph", &format!("models/{m}.snn")]);
        assert_eq!(out.status.code(), Some(0), "{m}: {}", text(&out.stderr));
        let committed = std::fs::read_to_string(root().join(format!("docs/graphs/{m}.dot"))).unwrap_or_default();
        if committed != text(&out.stdout) {
            stale.push(m);
        }
    }
    assert!(
        stale.is_empty(),
        "docs/graphs/ is stale for {stale:?}; regenerate with\n  for m in {}; do cargo run -q -p snnc-cli -- graph \
         models/$m.snn --out docs/graphs/$m.dot && dot -Tsvg docs/graphs/$m.dot -o docs/graphs/$m.svg; done",
        models.join(" ")
    );
}

/// Paths a hostile or careless user names: special files are refused when read and
/// written in place (never replaced) when written; an output never overwrites an input;
/// `fmt` leaves read-only files alone and formats through symlinks.
#[cfg(unix)]
#[test]
fn special_and_input_paths_are_never_clobbered() {
    use std::os::unix::fs::{FileTypeExt, PermissionsExt};
    let dir = std::env::temp_dir().join(format!("snnc-paths-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let model = dir.join("m.snn");
    std::fs::write(&model, "model m\nnode n { function = t => t / 1 s }\nprobe p = n\n").unwrap();
    let m = model.to_str().unwrap();
    let run = |args: &[&str]| Command::new(env!("CARGO_BIN_EXE_snnc")).args(args).current_dir(&dir).output().unwrap();

    // Reads: a device or a FIFO ends at once with an error, not 10 GB or a hang.
    let t = std::time::Instant::now();
    let out = run(&["check", "/dev/zero"]);
    assert_eq!(out.status.code(), Some(2), "{}", text(&out.stderr));
    assert!(text(&out.stderr).contains("it is a character device, not a regular file"), "{}", text(&out.stderr));
    let fifo = dir.join("fifo.snn");
    assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    let out = run(&["check", fifo.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("it is a FIFO or pipe"), "{}", text(&out.stderr));
    assert!(t.elapsed().as_secs() < 5, "special files are refused without reading them");

    // Writes: a FIFO given as --probe-out is written through, and stays a FIFO.
    let pipe = dir.join("probes.fifo");
    assert!(Command::new("mkfifo").arg(&pipe).status().unwrap().success());
    let reader = {
        let pipe = pipe.clone();
        std::thread::spawn(move || std::fs::read_to_string(pipe).unwrap())
    };
    let out = run(&["simulate", m, "--steps", "3", "--probe-out", pipe.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert!(reader.join().unwrap().starts_with("t,p\n0.001,0.001\n"));
    assert!(std::fs::metadata(&pipe).unwrap().file_type().is_fifo());

    // An output naming an input is refused before anything runs or is written.
    let before = std::fs::read(&model).unwrap();
    for args in [
        vec!["simulate", m, "--steps", "3", "--probe-out", m],
        vec!["simulate", m, "--steps", "3", "--plot", "./m.snn"],
        vec!["build", m, "--export", m],
        vec!["graph", m, "--out", m],
    ] {
        let out = run(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", text(&out.stderr));
        assert!(text(&out.stderr).contains("an input of this run"), "{args:?}: {}", text(&out.stderr));
    }
    assert_eq!(std::fs::read(&model).unwrap(), before);

    // `fmt` through a symlink formats the target and keeps the link; a read-only file is
    // reported, not rewritten.
    std::fs::write(&model, "model m\nnode n {function = t => t / 1 s}\nprobe p = n\n").unwrap();
    std::os::unix::fs::symlink("m.snn", dir.join("link.snn")).unwrap();
    let out = run(&["fmt", "link.snn"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert!(std::fs::symlink_metadata(dir.join("link.snn")).unwrap().file_type().is_symlink());
    assert!(std::fs::read_to_string(&model).unwrap().contains("node n { function = t => t / 1 s }"));
    let ro = dir.join("ro.snn");
    std::fs::write(&ro, "model m\nnode n {function = t => t / 1 s}\n").unwrap();
    std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o444)).unwrap();
    let out = run(&["fmt", "ro.snn"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("is read-only"), "{}", text(&out.stderr));
    assert!(std::fs::read_to_string(&ro).unwrap().contains("{function"));
    // No temporary files are left anywhere.
    let names: Vec<String> =
        std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    assert!(names.iter().all(|n| !n.ends_with(".tmp")), "{names:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `simulate` streams its rows: an interrupted run (Ctrl-C) stops, keeps the rows of the
/// steps it completed (whole rows only) and exits 130; an absurd step count is refused.
#[cfg(unix)]
#[test]
fn simulate_streams_rows_and_keeps_them_when_interrupted() {
    let model = scratch("stream.snn", "model stream\nnode n { function = t => t / 1 s }\nprobe p = n\n");
    let out_csv = model.with_file_name("stream.csv");
    let _ = std::fs::remove_file(&out_csv);
    let child = Command::new(env!("CARGO_BIN_EXE_snnc"))
        .args(["simulate", model.to_str().unwrap(), "--steps", "900000000", "--probe-out", out_csv.to_str().unwrap()])
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    assert!(Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap().success());
    let out = child.wait_with_output().unwrap();
    let err = text(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{err}");
    let done: usize =
        err.split("interrupted after ").nth(1).and_then(|s| s.split(' ').next()).unwrap().parse().unwrap();
    let csv = std::fs::read_to_string(&out_csv).unwrap();
    assert!(csv.ends_with('\n'), "whole rows only");
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(rows.len(), done + 1, "the header and one row per completed step");
    assert!(done > 0 && rows.iter().all(|r| r.split(',').count() == 2));
    assert_eq!(rows[done], format!("{},{}", done as f64 * 0.001, done as f64 * 0.001).as_str());

    let out = snnc(&["simulate", model.to_str().unwrap(), "--steps", "18446744073709551615"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("the limit is 1000000000 steps"), "{}", text(&out.stderr));
}
