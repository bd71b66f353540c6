//! Seed 000's classifier on real sEMG: train `models/emg_reflex.snn` from some of
//! libemg's Myo recordings, stream a held-out one through the compiled network — its
//! segments in a random order with random rests between them — and score a decision per
//! 250 ms window against a linear discriminant on log-RMS features of the same windows.
//!
//!     cargo run --release -p snnc-examples --example emg_reflex_eval -- --train 0,1 --test 2
//!     cargo run --release -p snnc-examples --example emg_reflex_eval     # every fold
//!
//! A recording is a repetition `0`..`3` of libemg's `R_<rep>_C_<class>_EMG.csv` (each of
//! its 5 classes), or its first or second half (`3a`, `3b`). Repetition 3 was recorded
//! after the armband was put on again. Without `--train`/`--test` it runs the folds the
//! targets name: leave one out over 0–2; 0–2 → 3b (the moved band, not retrained);
//! 0–2 + 3a → 3b (retrained with new data: a dataset swap, no model edit).
//!
//! Each fold compiles the model with the training recording in place of its dataset
//! (`--dataset emg_recording=…`), builds the generated crate (`--engine crate`, the
//! default; `--engine sim` runs the reference simulator instead, bit-identical and
//! without a cargo build) and runs it on the stream. It prints the confusion matrix in
//! seed 000's Fig. 8 form, per-class recall, balanced accuracy, the discriminant's, and
//! reflex onsets during rest; `--plot DIR` writes the channels, classifier output,
//! activation and joint commands of each fold (seed 000 Fig. 11's panels).

use emg_data::eval::{self, Fold, Probes, Scored};
use emg_data::myo::{self, Recordings};
use emg_data::score::{Confusion, NONE};
use emg_data::stream::Stream;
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
    /// Training recordings, e.g. `0,1` or `0,1,2,3a`.
    #[arg(long, requires = "test")]
    train: Option<String>,
    /// The held-out recording, e.g. `2` or `3b`.
    #[arg(long, requires = "train")]
    test: Option<String>,
    /// `crate` (the generated crate's replay binary) or `sim` (the reference simulator).
    #[arg(long, default_value = "crate")]
    engine: String,
    /// Folder of libemg's `R_*_C_*_EMG.csv` (default `$SNNC_MYO_DATA`, else
    /// `target/libemg/myo_dataset`, where `.ci/run` extracts them).
    #[arg(long)]
    data: Option<PathBuf>,
    #[arg(long, default_value = "models/emg_reflex.snn")]
    model: PathBuf,
    /// Seed of the test stream's order and rests.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Decision threshold on a window's mean output.
    #[arg(long, default_value_t = 0.5)]
    threshold: f64,
    /// Write `<fold>.png` plots into this folder.
    #[arg(long)]
    plot: Option<PathBuf>,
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
    let folds = match (&args.train, &args.test) {
        (Some(tr), Some(te)) => vec![Fold::new(tr, te)?],
        _ => Fold::standard(),
    };
    if !matches!(args.engine.as_str(), "crate" | "sim") {
        return Err(format!("--engine {}: expected crate or sim", args.engine));
    }
    let scratch = std::env::temp_dir().join(format!("emg-reflex-eval-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).map_err(|e| format!("{}: {e}", scratch.display()))?;
    let model = if args.model.is_relative() { workspace.join(&args.model) } else { args.model.clone() };
    let mut summary = Vec::new();
    for fold in &folds {
        let s = run_fold(args, workspace, &model, &rec, fold, &scratch);
        summary.push((fold.name(), s?));
    }
    let _ = std::fs::remove_dir_all(&scratch);
    say!("\nsummary: balanced accuracy per 250 ms window over the classes present ({} engine)", args.engine);
    say!(
        "{:<16} {:>10} {:>10} {:>6} {:>6} {:>12} {:>10}",
        "fold",
        "activation",
        "classifier",
        "LDA",
        "rest",
        "onsets/press",
        "rest/min"
    );
    for (name, s) in &summary {
        say!(
            "{:<16} {:>10.3} {:>10.3} {:>6.3} {:>6.3} {:>12.2} {:>10.2}",
            name,
            s.activation.balanced_accuracy(),
            s.classifier.balanced_accuracy(),
            s.lda.balanced_accuracy(),
            s.activation.recall()[NONE].unwrap_or(f64::NAN),
            s.onsets as f64 / s.presses.max(1) as f64,
            s.spurious_per_minute()
        );
    }
    Ok(())
}

fn run_fold(
    args: &Args,
    workspace: &Path,
    model: &Path,
    rec: &Recordings,
    fold: &Fold,
    scratch: &Path,
) -> Result<Scored, String> {
    let name = fold.name();
    say!("\n== fold {name}");
    let training = fold.training(rec);
    let train_csv = scratch.join(format!("{name}.train.csv"));
    std::fs::write(&train_csv, Stream::concat(&training).dataset_csv()).map_err(|e| e.to_string())?;
    let stream = fold.stream(rec, args.seed);
    say!(
        "training recording {:.1} s; test stream {:.1} s, {} segments in a random order",
        Stream::concat(&training).seconds(),
        stream.seconds(),
        stream.spans.len()
    );
    // The user's recording in place of the model's dataset: no model edit.
    let compiler = snnc::Compiler::new().dataset("emg_recording", &train_csv);
    let csv = match args.engine.as_str() {
        "sim" => {
            let loaded = compiler.load(model).map_err(|f| f.to_string())?;
            svh_sim::reference::replay(&loaded, &stream.input_csv(), eval::steps(&stream))?
        }
        _ => through_crate(&compiler, workspace, model, &stream, scratch)?,
    };
    let probes = Probes::parse(&csv)?;
    let s = eval::score(&training, &stream, &probes, args.threshold)?;
    say!("hand activation signal (rows: pressed finger; columns: detected):\n{}", s.activation.render());
    say!("per-class recall: {}", recall_line(&s.activation));
    say!(
        "balanced accuracy: activation {:.3}, classifier output {:.3}; LDA on log-RMS {:.3}",
        s.activation.balanced_accuracy(),
        s.classifier.balanced_accuracy(),
        s.lda.balanced_accuracy()
    );
    say!(
        "reflex onsets: {} for {} presses; during rest {} in {:.2} min",
        s.onsets,
        s.presses,
        s.spurious.0,
        s.spurious.1
    );
    if let Some(dir) = &args.plot {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let path = dir.join(format!("{name}.png"));
        plot(&stream, &probes, &path)?;
        say!("plot: {}", path.display());
    }
    Ok(s)
}

fn recall_line(c: &Confusion) -> String {
    let names: Vec<&str> = emg_data::FINGERS.iter().copied().chain(["none"]).collect();
    c.recall().iter().zip(names).filter_map(|(r, n)| r.map(|r| format!("{n} {r:.2}"))).collect::<Vec<_>>().join(", ")
}

/// The stream through the generated crate's replay binary.
fn through_crate(
    compiler: &snnc::Compiler,
    workspace: &Path,
    model: &Path,
    stream: &Stream,
    scratch: &Path,
) -> Result<String, String> {
    let t = std::time::Instant::now();
    let target = workspace.join("target/emg-eval");
    let csv = svh_sim::reference::replay_crate(
        compiler,
        workspace,
        model,
        scratch,
        &target,
        &stream.input_csv(),
        eval::steps(stream),
    )?;
    say!("generated crate built and run in {:.0} s", t.elapsed().as_secs_f64());
    Ok(csv)
}

/// Seed 000 Fig. 11's panels: the 8 channels, the classifier output, the activation
/// signal and the joint commands, over the stream.
fn plot(stream: &Stream, probes: &Probes, path: &Path) -> Result<(), String> {
    use svh_sim::plot::{draw, Line, Panel};
    let emg: Vec<Line> = (0..emg_data::CHANNELS)
        .map(|c| Line {
            name: format!("emg[{c}]"),
            values: stream
                .samples
                .iter()
                .flat_map(|s| std::iter::repeat_n(f64::from(s[c]), eval::STEPS_PER_SAMPLE))
                .collect(),
            secondary: false,
        })
        .collect();
    let per_finger = |rows: Vec<Vec<f64>>| -> Vec<Line> {
        emg_data::FINGERS
            .iter()
            .enumerate()
            .map(|(f, n)| Line { name: n.to_string(), values: rows.iter().map(|r| r[f]).collect(), secondary: false })
            .collect()
    };
    let truth: Vec<Line> = emg_data::FINGERS
        .iter()
        .enumerate()
        .map(|(f, n)| Line {
            name: format!("{n} pressed"),
            values: stream
                .labels()
                .iter()
                .flat_map(|l| std::iter::repeat_n(f64::from(u8::from(*l == Some(f))), eval::STEPS_PER_SAMPLE))
                .collect(),
            secondary: false,
        })
        .collect();
    let cmd = probes.get("command")?;
    let commands: Vec<Line> = (0..cmd.first().map_or(0, Vec::len))
        .map(|j| Line { name: format!("command[{j}]"), values: cmd.iter().map(|r| r[j]).collect(), secondary: false })
        .collect();
    let panels = vec![
        Panel { title: "sEMG, 8 channels [int8]".into(), lines: emg, legend: false },
        Panel { title: "pressed finger (label)".into(), lines: truth, legend: true },
        Panel { title: "classifier output".into(), lines: per_finger(probes.get("classification.cls")?), legend: true },
        Panel { title: "hand activation signal".into(), lines: per_finger(probes.get("activation")?), legend: true },
        Panel { title: "joint commands [rad]".into(), lines: commands, legend: false },
    ];
    draw(&panels, 1e-3, path)
}
