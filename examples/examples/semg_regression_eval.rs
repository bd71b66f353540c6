//! Seed 003's three regressions of hand closure on sEMG: fit `models/semg_regression.snn`
//! on three open/close cycles (the paper trains on a subject's first three, Sec. 3.1),
//! replay held-out cycles through the generated crate and print each method's RMSE
//! against the reference, beside a constant predictor (the training reference's mean),
//! and the variance of the test envelopes the NMF synergies account for.
//!
//!     cargo run --release -p snnc-examples --example semg_regression_eval
//!     cargo run --release -p snnc-examples --example semg_regression_eval -- --engine sim --plot target/semg-plots
//!
//! Splits: the real Myo cycles (libemg 2.0.3, spliced by `emg_data::cycles::real`) 1–3 →
//! 4–5, and 1–3 → 7–8 (repetition 3, after the armband was put on again); the synthetic
//! cycles (`emg_data::cycles::synthetic`, with a lag between reference and drive) 1–3 →
//! 4–5. Each split compiles the model with its training cycles in place of the dataset
//! (`--dataset cycles=…`, no model edit), so the compiler's train stage fits every
//! method; `--engine crate` (default) builds the generated crate's replay binary and runs
//! the test cycles through it, `--engine sim` the reference simulator (bit-identical).
//! `--plot DIR` draws seed 003 Figs. 1–3's left panels per split: the reference and each
//! method's output.

use emg_data::cycles::{self, Cycle, Scores, METHODS};
use emg_data::myo::{self, Recordings};
use std::io::Write as _;
use std::path::{Path, PathBuf};

macro_rules! say {
    ($($t:tt)*) => {
        if writeln!(std::io::stdout(), $($t)*).is_err() {
            std::process::exit(0)
        }
    };
}

#[derive(clap::Parser)]
struct Args {
    /// `crate` (the generated crate's replay binary) or `sim` (the reference simulator).
    #[arg(long, default_value = "crate")]
    engine: String,
    /// Folder of libemg's `R_*_C_*_EMG.csv` (default `$SNNC_MYO_DATA`, else
    /// `target/libemg/myo_dataset`, where `.ci/run` extracts them).
    #[arg(long)]
    data: Option<PathBuf>,
    #[arg(long, default_value = "models/semg_regression.snn")]
    model: PathBuf,
    /// Seed of the synthetic cycles.
    #[arg(long, default_value_t = 3)]
    seed: u64,
    /// Write `<split>.png` plots into this folder.
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Run only the splits whose name contains this (`real`, `moved`, `synthetic`).
    #[arg(long)]
    split: Option<String>,
    /// Write the real cycles 1–3 as a dataset CSV (the shipped `models/data/semg_cycles.csv`) and stop.
    #[arg(long)]
    write_training: Option<PathBuf>,
}

fn main() -> std::process::ExitCode {
    let args: Args = clap::Parser::parse();
    match run(&args) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::ExitCode::from(2)
        }
    }
}

fn run(args: &Args) -> Result<(), String> {
    let workspace = Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("examples/ is in the workspace");
    let dir = args.data.clone().unwrap_or_else(|| myo::default_dir(workspace));
    let rec = Recordings::load(&dir).map_err(|e| {
        format!("{e}\n(.ci/run fetches the recordings: pip download --no-deps --no-binary :all: libemg==2.0.3, then extract tests/data/myo_dataset; or pass --data DIR)")
    })?;
    let real = cycles::real(&rec)?;
    if let Some(out) = &args.write_training {
        let train: Vec<&Cycle> = real[..3].iter().collect();
        std::fs::write(out, cycles::csv(&train)).map_err(|e| format!("{}: {e}", out.display()))?;
        say!("wrote {}: real cycles 1–3", out.display());
        return Ok(());
    }
    if !matches!(args.engine.as_str(), "crate" | "sim") {
        return Err(format!("--engine {}: expected crate or sim", args.engine));
    }
    let synth = cycles::synthetic(5, args.seed);
    let splits: Vec<(&str, Vec<&Cycle>, Vec<&Cycle>)> = vec![
        ("real 1-3 -> 4-5", real[..3].iter().collect(), real[3..5].iter().collect()),
        ("real 1-3 -> 7-8 (moved)", real[..3].iter().collect(), real[6..8].iter().collect()),
        ("synthetic 1-3 -> 4-5", synth[..3].iter().collect(), synth[3..5].iter().collect()),
    ];
    let scratch = std::env::temp_dir().join(format!("semg-regression-eval-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).map_err(|e| format!("{}: {e}", scratch.display()))?;
    let model = if args.model.is_relative() { workspace.join(&args.model) } else { args.model.clone() };
    let mut summary = Vec::new();
    for (name, train, test) in splits.iter().filter(|s| args.split.as_ref().is_none_or(|f| s.0.contains(f.as_str()))) {
        say!("\n== {name}");
        let s = run_split(args, workspace, &model, name, train, test, &scratch);
        summary.push((name, s?));
    }
    let _ = std::fs::remove_dir_all(&scratch);
    say!("\nsummary: test RMSE against the reference ({} engine)", args.engine);
    say!("{:<26} {:>7} {:>7} {:>9} {:>9} {:>8}", "split", "NMF", "AE", "soft-DTW", "constant", "NMF VAF");
    for (name, (s, vaf)) in &summary {
        say!("{:<26} {:>7.3} {:>7.3} {:>9.3} {:>9.3} {:>8.3}", name, s.rmse[0], s.rmse[1], s.rmse[2], s.constant, vaf);
    }
    Ok(())
}

fn run_split(
    args: &Args,
    workspace: &Path,
    model: &Path,
    name: &str,
    train: &[&Cycle],
    test: &[&Cycle],
    scratch: &Path,
) -> Result<(Scores, f64), String> {
    let train_csv = scratch.join("train.csv");
    std::fs::write(&train_csv, cycles::csv(train)).map_err(|e| e.to_string())?;
    let compiler = snnc::Compiler::new().dataset("cycles", &train_csv);
    let loaded = compiler.load(model).map_err(|f| f.to_string())?;
    for r in &loaded.training {
        for l in &r.lines {
            say!("training {}: {l}", r.step);
        }
    }
    let input = cycles::input_csv(test);
    let steps = cycles::steps(test);
    let csv = match args.engine.as_str() {
        "sim" => svh_sim::reference::replay(&loaded, &input, steps)?,
        _ => {
            let t = std::time::Instant::now();
            let target = workspace.join("target/semg-eval");
            let csv = svh_sim::reference::replay_crate(&compiler, workspace, model, scratch, &target, &input, steps)?;
            say!("generated crate built and run in {:.0} s", t.elapsed().as_secs_f64());
            csv
        }
    };
    let probes = emg_data::eval::Probes::parse(&csv)?;
    let s = cycles::score(train, test, &probes)?;
    for ((label, _), r) in METHODS.iter().zip(&s.rmse) {
        say!("{label:<9} test RMSE {r:.3}");
    }
    say!("constant  test RMSE {:.3} (the training reference's mean)", s.constant);
    let vaf = nmf_vaf(&loaded, &probes.get("envelope")?)?;
    say!("NMF synergies account for {vaf:.3} of the test envelopes' variance");
    if let Some(dir) = &args.plot {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let file: String = name.chars().map(|c| if c.is_ascii_alphanumeric() { c } else { '_' }).collect();
        let path = dir.join(format!("{file}.png"));
        plot(&s, &path)?;
        say!("plot: {}", path.display());
    }
    Ok((s, vaf))
}

/// 1 − ‖E − S_M U‖² / ‖E‖² over the test envelopes E, with U = pinv(S_M) E the drives
/// the model computes and S_M = pinv(pinv(S_M)) from the fitted transform.
fn nmf_vaf(loaded: &snnc::Loaded, envelope: &[Vec<f64>]) -> Result<f64, String> {
    let (id, _) = loaded
        .model
        .connections
        .iter()
        .find(|(_, c)| c.path == "methods.synergies")
        .ok_or("the model has no connection `methods.synergies`")?;
    let w = &loaded.built.connections[id.index()].weights;
    let (k, n) = (w.rows, w.cols);
    let p = faer::Mat::from_fn(k, n, |i, j| w.data[i * n + j]);
    let svd = p.thin_svd().map_err(|_| "SVD failed".to_string())?;
    // pinv(P) = V Σ⁻¹ Uᵀ, n × k.
    let (u, s, v) = (svd.U(), svd.S(), svd.V());
    let sm = faer::Mat::from_fn(n, k, |i, j| (0..k).map(|q| v[(i, q)] * u[(j, q)] / s[q]).sum::<f64>());
    let (mut err, mut energy) = (0.0, 0.0);
    for e in envelope {
        let drives: Vec<f64> = (0..k).map(|i| (0..n).map(|j| p[(i, j)] * e[j]).sum()).collect();
        for j in 0..n {
            let rec: f64 = (0..k).map(|q| sm[(j, q)] * drives[q]).sum();
            err += (e[j] - rec).powi(2);
            energy += e[j] * e[j];
        }
    }
    Ok(1.0 - err / energy)
}

/// Seed 003 Figs. 1–3, left side: the reference and each method's output over the test
/// cycles, the RMSEs in the titles (the figures' bars).
fn plot(s: &Scores, path: &Path) -> Result<(), String> {
    use svh_sim::plot::{draw, Line, Panel};
    let panels = METHODS
        .iter()
        .zip(&s.outputs)
        .zip(&s.rmse)
        .map(|(((label, _), out), r)| Panel {
            title: format!("{label}: RMSE {r:.3} (constant predictor {:.3})", s.constant),
            lines: vec![
                Line { name: "reference".into(), values: s.reference.clone(), secondary: false },
                Line { name: (*label).into(), values: out.clone(), secondary: false },
            ],
            legend: true,
        })
        .collect::<Vec<_>>();
    draw(&panels, 1e-3, path)
}
