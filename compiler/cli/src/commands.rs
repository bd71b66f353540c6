//! The `snnc` commands, each a thin layer over the library's driver
//! ([`snnc::Compiler`]).

use clap::{Parser, Subcommand, ValueEnum};
use snnc::codegen::Runtime;
use snnc::diag::{render, render_all, Diagnostic, Diagnostics};
use snnc::front;
use snnc::source::SourceMap;
use snnc::{Compiler, Failed, Loaded};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

#[derive(Parser)]
#[command(name = "snnc", version, about = "Compiler for spiking neural network controllers (.snn)")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Parse, resolve and validate models; print diagnostics.
    Check {
        #[arg(required = true)]
        files: Vec<PathBuf>,
        /// Also print how long each check took.
        #[arg(long)]
        time: bool,
    },
    /// Show what a model builds: ensembles, neurons, connections, per sub-network.
    Inspect {
        file: PathBuf,
        /// Print JSON (keys documented in docs/inspect.md).
        #[arg(long)]
        json: bool,
    },
    /// Draw the model as a Graphviz diagram (DOT on stdout; docs/graph.md).
    Graph {
        file: PathBuf,
        /// Draw every instance of a table-driven repetition instead of one marked `×N`.
        #[arg(long)]
        expand: bool,
        /// Write to a file instead: `.dot`/`.gv` as DOT, `.svg` rendered by Graphviz's
        /// `dot` program.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Lay out .snn files canonically (in place).
    Fmt {
        #[arg(required = true)]
        files: Vec<PathBuf>,
        /// Change nothing; exit 1 if a file is not formatted.
        #[arg(long)]
        check: bool,
        /// Print the formatted text instead of writing the file.
        #[arg(long, conflicts_with = "check")]
        stdout: bool,
    },
    /// Solve the NEF build (and run the model's training steps); print a build report.
    Build {
        file: PathBuf,
        /// Write every built parameter (gains, biases, encoders, eval points, decoders,
        /// initial voltages) and the IR as JSON.
        #[arg(long)]
        export: Option<PathBuf>,
        /// Skip the model's offline training steps.
        #[arg(long)]
        no_train: bool,
        /// Read the model's dataset NAME from PATH instead of the file the model names
        /// (repeatable; format in docs/simulate.md).
        #[arg(long = "dataset", value_name = "NAME=PATH", value_parser = dataset_option)]
        datasets: Vec<(String, PathBuf)>,
    },
    /// Run the reference simulator.
    Simulate {
        file: PathBuf,
        /// Number of steps.
        #[arg(long, conflicts_with = "duration", required_unless_present = "duration")]
        steps: Option<u64>,
        /// Simulated time, e.g. `2.5` (seconds).
        #[arg(long)]
        duration: Option<f64>,
        /// Input CSV (see docs/simulate.md).
        #[arg(long)]
        input: Option<PathBuf>,
        /// Write probe traces as CSV.
        #[arg(long)]
        probe_out: Option<PathBuf>,
        /// Plot the probes (.svg or .png).
        #[arg(long)]
        plot: Option<PathBuf>,
        #[arg(long, value_enum, default_value = "f64")]
        precision: Precision,
        /// Read the model's dataset NAME from PATH instead of the file the model names
        /// (repeatable; format in docs/simulate.md).
        #[arg(long = "dataset", value_name = "NAME=PATH", value_parser = dataset_option)]
        datasets: Vec<(String, PathBuf)>,
    },
    /// Compile a model to a Rust crate (network, typed inputs/outputs, `replay` binary).
    Compile {
        file: PathBuf,
        /// Crate directory (default `generated/<model>/`).
        #[arg(long)]
        out: Option<PathBuf>,
        #[arg(long, value_enum, default_value = "f64")]
        precision: Precision,
        /// Skip the model's offline training steps.
        #[arg(long)]
        no_train: bool,
        /// How the crate depends on the runtime crates: `vendored` (copies inside the
        /// crate, builds anywhere), `path=DIR` (a `runtime/` folder of an snnc checkout),
        /// `version=X` (a registry), or `auto`: the path inside an snnc checkout, else
        /// vendored.
        #[arg(long, default_value = "auto", value_parser = runtime_option)]
        runtime: Runtime,
        /// Write into `--out` even if it holds files snnc did not write.
        #[arg(long)]
        force: bool,
        /// Read the model's dataset NAME from PATH instead of the file the model names
        /// (repeatable; format in docs/simulate.md).
        #[arg(long = "dataset", value_name = "NAME=PATH", value_parser = dataset_option)]
        datasets: Vec<(String, PathBuf)>,
    },
    /// Explain a diagnostic code, e.g. `snnc explain E0401`.
    Explain { code: String },
}

/// Exit codes: 0 success, 1 invalid model (or unformatted with `fmt --check`), 2 usage
/// or I/O error.
pub fn main() -> ExitCode {
    // The front end recurses over expressions; a large stack keeps hostile input from
    // overflowing it (inputs are also bounded, see `syntax::MAX_NESTING`).
    let worker = std::thread::Builder::new().stack_size(256 << 20).spawn(run);
    match worker.map(|h| h.join()) {
        Ok(Ok(code)) => ExitCode::from(code),
        _ => ExitCode::from(3),
    }
}

fn run() -> u8 {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() { 2 } else { 0 };
        }
    };
    match cli.command {
        Command::Check { files, time } => check(&files, time),
        Command::Inspect { file, json } => inspect(&file, json),
        Command::Graph { file, expand, out } => graph(&file, expand, out.as_deref()),
        Command::Fmt { files, check, stdout } => fmt(&files, check, stdout),
        Command::Build { file, export, no_train, datasets } => {
            build(&file, export.as_deref(), with_datasets(Compiler::new().train(!no_train), datasets))
        }
        Command::Simulate { file, steps, duration, input, probe_out, plot, precision, datasets } => {
            let opts = SimOptions { steps, duration, input, probe_out, plot, precision };
            simulate(&file, &opts, with_datasets(Compiler::new(), datasets))
        }
        Command::Compile { file, out, precision, no_train, runtime, force, datasets } => {
            let compiler = Compiler::new().precision(precision.into()).train(!no_train).runtime(runtime).force(force);
            compile(&file, out.as_deref(), with_datasets(compiler, datasets))
        }
        Command::Explain { code } => match snnc::diag::codes::explain(&code) {
            Some(text) => {
                println!("{}: {text}", code.to_ascii_uppercase());
                0
            }
            None => {
                eprintln!("error: unknown diagnostic code `{code}`");
                2
            }
        },
    }
}

/// `--precision`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Precision {
    F32,
    F64,
}

impl From<Precision> for snnc::codegen::Precision {
    fn from(p: Precision) -> Self {
        match p {
            Precision::F32 => snnc::codegen::Precision::F32,
            Precision::F64 => snnc::codegen::Precision::F64,
        }
    }
}

struct SimOptions {
    steps: Option<u64>,
    duration: Option<f64>,
    input: Option<PathBuf>,
    probe_out: Option<PathBuf>,
    plot: Option<PathBuf>,
    precision: Precision,
}

/// Every diagnostic as rustc prints them, then the number of errors if more than one.
fn print_diagnostics(diags: &Diagnostics, sources: &SourceMap) {
    let stderr = std::io::stderr();
    let mut err = stderr.lock();
    let _ = write!(err, "{}", render_all(diags, sources));
    let n = diags.error_count();
    if n > 1 {
        let _ = writeln!(err, "{n} errors");
    }
}

fn check(files: &[PathBuf], time: bool) -> u8 {
    let mut worst = 0;
    for f in files {
        let start = Instant::now();
        let c = front::check_file(f);
        let elapsed = start.elapsed();
        print_diagnostics(&c.diagnostics, &c.sources);
        if let Some(m) = &c.model {
            let t = if time { format!(" in {:.1} ms", elapsed.as_secs_f64() * 1e3) } else { String::new() };
            eprintln!(
                "ok: {} — {} ensembles, {} neurons, {} connections{t}",
                f.display(),
                m.ensembles.len(),
                m.total_neurons(),
                m.connections.len()
            );
        }
        worst = worst.max(c.exit_code());
    }
    worst
}

fn inspect(file: &Path, json: bool) -> u8 {
    let c = front::check_file(file);
    print_diagnostics(&c.diagnostics, &c.sources);
    let Some(m) = &c.model else { return c.exit_code() };
    let r = snnc::inspect::report(m);
    if json {
        println!("{}", serde_json::to_string_pretty(&r).expect("report serialises"));
    } else {
        print!("{}", snnc::inspect::render_text(&r));
    }
    0
}

fn graph(file: &Path, expand: bool, out: Option<&Path>) -> u8 {
    let c = front::check_file(file);
    print_diagnostics(&c.diagnostics, &c.sources);
    let (Some(m), Some(g)) = (&c.model, &c.graph) else { return c.exit_code() };
    let dot = snnc::graph::dot(m, g, snnc::graph::Options { expand });
    let Some(path) = out else {
        // A closed stdout (`| head`) is not an error.
        let _ = std::io::stdout().write_all(dot.as_bytes());
        return 0;
    };
    if let Err(code) = not_an_input("--out", path, &c.sources.files_read()) {
        return code;
    }
    let ext = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
    let written = match ext.as_deref() {
        Some("dot" | "gv") => write_output(path, &dot),
        Some("svg") => return render_svg(&dot, path),
        _ => {
            eprintln!("error: `--out {}`: give a `.dot`, `.gv` or `.svg` file", path.display());
            return 2;
        }
    };
    match written {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("error[E0001]: cannot write `{}`: {e}", path.display());
            2
        }
    }
}

/// SVG through Graphviz's `dot` program, when it is installed. The pure-Rust renderer on
/// crates.io (layout-rs 0.1) parses `subgraph`s but flattens them, so it draws none of
/// the clusters (groups, template instances) that this diagram is about, and it knows no
/// `arrowhead=tee`; `dot` draws both. Without `dot` this is a usage error (exit 2), and
/// the DOT text is still available through `--out x.dot` or stdout.
fn render_svg(dot: &str, path: &Path) -> u8 {
    use std::process::{Command as Process, Stdio};
    let child = Process::new("dot")
        .arg("-Tsvg")
        .stdin(Stdio::piped())
        // The SVG comes back here and is written like every other output (write_output).
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn();
    let mut child = match child {
        Ok(c) => c,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            eprintln!(
                "error: `--out {}` needs Graphviz's `dot` program, which is not on PATH; install Graphviz \
                 (e.g. `apt-get install graphviz`), or write DOT with `--out {}` and render it elsewhere",
                path.display(),
                path.with_extension("dot").display()
            );
            return 2;
        }
        Err(e) => {
            eprintln!("error: cannot run `dot`: {e}");
            return 2;
        }
    };
    if let Some(mut stdin) = child.stdin.take() {
        // `dot` reads all of its input before it writes, so this cannot deadlock.
        let _ = stdin.write_all(dot.as_bytes());
    }
    match child.wait_with_output() {
        Ok(o) if o.status.success() => match snnc_runtime::files::write_file(path, &o.stdout) {
            Ok(()) => 0,
            Err(e) => {
                eprintln!("error[E0001]: cannot write `{}`: {e}", path.display());
                2
            }
        },
        Ok(o) => {
            eprintln!("error: `dot -Tsvg` failed ({}): {}", o.status, String::from_utf8_lossy(&o.stderr).trim());
            2
        }
        Err(e) => {
            eprintln!("error: cannot run `dot`: {e}");
            2
        }
    }
}

fn fmt(files: &[PathBuf], check: bool, stdout: bool) -> u8 {
    let mut worst = 0u8;
    for f in files {
        let mut sources = SourceMap::new();
        let id = match front::read_source(&mut sources, f, None) {
            Ok(id) => id,
            Err(d) => {
                eprint!("{}", render(&d, &sources));
                // As `check`: 2 for a file that cannot be read, 1 for one that is not a model.
                worst = worst.max(if d.code == "E0001" { 2 } else { 1 });
                continue;
            }
        };
        let text = sources.get(id).text.clone();
        let formatted = match snnc::fmt::format_source(id, &text) {
            Ok(t) => t,
            Err(d) => {
                eprint!("{}", render(&d, &sources));
                worst = worst.max(1);
                continue;
            }
        };
        if stdout {
            print!("{formatted}");
        } else if check {
            if formatted != text {
                eprintln!("not formatted: {}", f.display());
                worst = worst.max(1);
            }
        } else if formatted != text {
            if let Err(e) = write_output(f, &formatted) {
                let d = Diagnostic::error("E0001", format!("cannot write `{}`: {e}", f.display()));
                eprint!("{}", render(&d, &sources));
                worst = worst.max(2);
            }
        }
    }
    worst
}

fn progress_bar(len: u64, what: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(len);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} ({eta})")
            .expect("valid template")
            .progress_chars("=> "),
    );
    bar.set_message(what.to_string());
    bar
}

/// Check, build and train a model with progress bars for long training steps;
/// diagnostics are printed. `Err` is the exit code.
fn load(compiler: &Compiler, file: &Path) -> Result<Loaded, u8> {
    let mut bars: Option<indicatif::ProgressBar> = None;
    let mut progress = |name: &str, done: usize, total: usize| {
        let bar = bars.get_or_insert_with(|| progress_bar(total as u64, &format!("training {name}")));
        bar.set_position(done as u64);
        if done == total {
            bar.finish_and_clear();
            bars = None;
        }
    };
    match compiler.load_reporting(file, &mut progress) {
        Ok(l) => {
            print_diagnostics(&l.warnings, &l.sources);
            Ok(l)
        }
        Err(f) => Err(print_failure(&f)),
    }
}

fn print_failure(f: &Failed) -> u8 {
    print_diagnostics(&f.diagnostics, &f.sources);
    f.exit_code()
}

fn with_datasets(compiler: Compiler, datasets: Vec<(String, PathBuf)>) -> Compiler {
    datasets.into_iter().fold(compiler, |c, (name, path)| c.dataset(name, path))
}

/// `--dataset NAME=PATH`.
fn dataset_option(s: &str) -> Result<(String, PathBuf), String> {
    match s.split_once('=') {
        Some((name, path)) if !name.is_empty() && !path.is_empty() => Ok((name.to_string(), PathBuf::from(path))),
        _ => Err(format!("expected NAME=PATH, found `{s}`")),
    }
}

/// What the training steps reported, a line each.
fn training_report(l: &Loaded) -> String {
    let mut out = String::new();
    for r in &l.training {
        for line in &r.lines {
            out.push_str(&format!("training {}: {line}\n", r.step));
        }
    }
    out
}

fn build(file: &Path, export: Option<&Path>, compiler: Compiler) -> u8 {
    let start = Instant::now();
    let l = match load(&compiler, file) {
        Ok(l) => l,
        Err(code) => return code,
    };
    let (m, b) = (&l.model, &l.built);
    let elapsed = start.elapsed();
    print!("{}", training_report(&l));
    print!("{}", snnc::build::report::render(m, b));
    println!("built in {:.1} ms", elapsed.as_secs_f64() * 1e3);
    if let Some(path) = export {
        let json = serde_json::json!({ "model": m, "built": b });
        if let Err(code) = not_an_input("--export", path, &l.sources.files_read()) {
            return code;
        }
        if let Err(e) = write_output(path, &serde_json::to_string(&json).expect("serialisable")) {
            eprintln!("error[E0001]: cannot write `{}`: {e}", path.display());
            return 2;
        }
    }
    0
}

/// `--runtime`; a relative `path=DIR` is taken from the working directory, as every
/// other path on the command line (cargo would read it from the crate's directory).
fn runtime_option(s: &str) -> Result<Runtime, String> {
    match s.parse()? {
        Runtime::Path(dir) if dir.is_relative() => {
            let cwd = std::env::current_dir().map_err(|e| format!("no working directory: {e}"))?;
            Ok(Runtime::Path(cwd.join(dir)))
        }
        r => Ok(r),
    }
}

fn compile(file: &Path, out: Option<&Path>, compiler: Compiler) -> u8 {
    let start = Instant::now();
    let loaded = match load(&compiler, file) {
        Ok(l) => l,
        Err(code) => return code,
    };
    let trained = training_report(&loaded);
    let dir = match out {
        Some(d) => d.to_path_buf(),
        None => Path::new("generated").join(snnc::codegen::network::ident_from(&loaded.model.name)),
    };
    match compiler.write_crate(loaded, file, &dir) {
        Ok(c) => {
            let mut out = trained;
            let r = &c.report;
            out.push_str(&format!("compiled {} into {}\n", c.name, dir.display()));
            out.push_str(&format!("  neurons            {}\n", r.neurons));
            out.push_str(&format!("  state              {} bytes\n", r.state_bytes));
            out.push_str(&format!("  constants          {} bytes\n", r.constant_bytes));
            out.push_str(&format!(
                "  spiking objects    {} (event-driven decoding, {} fused columns)\n",
                r.event_driven_objects, r.fused_columns
            ));
            out.push_str(&format!("  rate objects       {} (dense decoding)\n", r.dense_objects));
            out.push_str(&format!(
                "  lowpass synapses   {} in {} merged groups\n",
                r.lowpass_filters, r.lowpass_groups
            ));
            if r.broadcast_connections > 0 {
                out.push_str(&format!(
                    "  broadcast          {} connections into neurons carry one row ({} rows fewer)\n",
                    r.broadcast_connections, r.broadcast_rows_saved
                ));
            }
            if !r.dropped_objects.is_empty() {
                out.push_str(&format!(
                    "  dropped            {} objects, {} neurons (reach no output or probe): {}\n",
                    r.dropped_objects.len(),
                    r.dropped_neurons,
                    r.dropped_objects.join(", ")
                ));
            }
            out.push_str(&format!(
                "  time               {:.0} ms (build {:.0} ms, code {:.0} ms)\n",
                start.elapsed().as_secs_f64() * 1e3,
                c.build_ms,
                c.codegen_ms
            ));
            // A closed stdout (`| head`) is not an error of the compile.
            let _ = std::io::stdout().write_all(out.as_bytes());
            0
        }
        Err(f) => print_failure(&f),
    }
}

fn simulate(file: &Path, o: &SimOptions, compiler: Compiler) -> u8 {
    let mut l = match load(&compiler, file) {
        Ok(l) => l,
        Err(code) => return code,
    };
    let table = match &o.input {
        Some(p) => match snnc::io::read_inputs(&l.model, p, &mut l.sources) {
            Ok(t) => Some(t),
            Err(d) => {
                eprint!("{}", render(&d, &l.sources));
                return if d.code == "E0001" { 2 } else { 1 };
            }
        },
        None => None,
    };
    if let (Some(t), Precision::F32) = (&table, o.precision) {
        if let Some(d) = snnc::io::f32_overflow(&l.model, t) {
            eprint!("{}", render(&d, &l.sources));
        }
    }
    // Every output checked before the run, which may be long.
    let inputs = l.sources.files_read();
    for (what, out) in [("--probe-out", &o.probe_out), ("--plot", &o.plot)] {
        if let Some(path) = out {
            if let Err(code) = not_an_input(what, path, &inputs) {
                return code;
            }
        }
    }
    if let Some(path) = &o.plot {
        if let Err(e) = crate::plot::check_path(path) {
            eprintln!("error[E0001]: cannot plot to `{}`: {e}", path.display());
            return 2;
        }
    }
    let (m, g, b) = (&l.model, &l.graph, &l.built);
    let steps = match (o.steps, o.duration) {
        (Some(s), _) => s,
        (None, Some(d)) if d.is_finite() && d >= 0.0 => (d / m.dt).round().min(u64::MAX as f64) as u64,
        _ => {
            eprintln!("error: give --steps N or --duration SECONDS (a finite, non-negative number)");
            return 2;
        }
    };
    if steps > MAX_STEPS {
        eprintln!(
            "error: {steps} steps ({:.3e} s of network time) is more than `simulate` runs: the limit is {MAX_STEPS} steps",
            steps as f64 * m.dt
        );
        return 2;
    }
    // The output is opened (and its path checked) before the run, and written as the run
    // goes: memory stays bounded whatever the number of steps.
    let mut out = match &o.probe_out {
        Some(path) => match snnc_runtime::files::Output::create(path) {
            Ok(out) => Some(out),
            Err(e) => {
                eprintln!("error[E0001]: cannot write `{}`: {e}", path.display());
                return 2;
            }
        },
        None => None,
    };
    let run = Run { table: table.as_ref(), steps, out: out.as_mut(), plot: o.plot.is_some() };
    let ran = match o.precision {
        Precision::F64 => run_sim::<f64>(m, g, b, run),
        Precision::F32 => run_sim::<f32>(m, g, b, run),
    };
    let ran = match ran {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error[E0001]: cannot write the probes: {e}");
            return 2;
        }
    };
    if let (Some(out), Some(path)) = (out, &o.probe_out) {
        if let Err(e) = out.finish() {
            eprintln!("error[E0001]: cannot write `{}`: {e}", path.display());
            return 2;
        }
    }
    if let Some(path) = &o.plot {
        let refs: Vec<&[f64]> = ran.plot.iter().map(Vec::as_slice).collect();
        let dt = m.dt * ran.plot_stride as f64;
        if let Err(e) = crate::plot::probes(m, &refs, ran.steps as usize / ran.plot_stride as usize, dt, path) {
            eprintln!("error[E0001]: cannot plot to `{}`: {e}", path.display());
            return 2;
        }
    }
    if ran.steps < steps {
        eprintln!(
            "interrupted after {} of {steps} steps; the outputs hold those {} steps (whole rows)",
            ran.steps, ran.steps
        );
        return 130;
    }
    eprintln!("simulated {} steps ({:.3} s) of {}", steps, steps as f64 * m.dt, m.name);
    0
}

/// The most steps `simulate` runs: 10⁹ (11.6 days of network time at 1 ms).
const MAX_STEPS: u64 = 1_000_000_000;
/// Steps simulated between two writes of probe rows.
const CHUNK: u64 = 1000;
/// The most samples per line a plot keeps; longer runs are plotted every `stride` steps.
const PLOT_POINTS: u64 = 20_000;

struct Run<'a> {
    table: Option<&'a snnc::io::InputTable>,
    steps: u64,
    out: Option<&'a mut snnc_runtime::files::Output>,
    plot: bool,
}

/// What a run did: the steps it completed (fewer when interrupted) and the plot's samples.
struct Ran {
    steps: u64,
    plot: Vec<Vec<f64>>,
    plot_stride: u64,
}

/// Warn (once per run) at the first probe value that is NaN or infinite. Whether it
/// warned.
fn warn_non_finite(m: &snnc::ir::Model, data: &[Vec<f64>], before: u64, bar: &indicatif::ProgressBar) -> bool {
    let Some(d) = snnc::io::non_finite(m, data, before) else { return false };
    bar.suspend(|| eprint!("{}", render(&d, &SourceMap::new())));
    true
}

fn run_sim<F: snnc::sim::Real>(
    m: &snnc::ir::Model,
    g: &snnc::ir::Graph,
    b: &snnc::build::BuiltModel,
    mut run: Run<'_>,
) -> std::io::Result<Ran> {
    let interrupted = interrupt_flag();
    let mut sim = snnc::sim::Simulator::<F>::new(m, g, b);
    let mut rows = snnc::io::ProbeRows::new(m);
    if let Some(out) = run.out.as_deref_mut() {
        out.write_all(rows.header().as_bytes())?;
    }
    let stride = run.steps.div_ceil(PLOT_POINTS).max(1);
    let mut plot: Vec<Vec<f64>> = vec![Vec::new(); m.probes.len()];
    let bar = progress_bar(run.steps, "simulating");
    let (mut done, mut pending) = (0u64, 0u64);
    let (mut warned_non_finite, mut warned_neuron) = (false, false);
    for k in 1..=run.steps {
        if let Some(t) = run.table {
            sim.feed(t, k);
        }
        sim.step();
        pending += 1;
        // Every step until the first: the step it names is exact (a scan of the neurons'
        // state, small beside the step itself).
        if !warned_neuron {
            if let Some((object, neuron)) = sim.non_finite_neuron() {
                let d = snnc::io::non_finite_neuron(m, object, neuron, k);
                bar.suspend(|| eprint!("{}", render(&d, &SourceMap::new())));
                warned_neuron = true;
            }
        }
        let stop = interrupted.load(std::sync::atomic::Ordering::Relaxed);
        if k.is_multiple_of(CHUNK) || k == run.steps || stop {
            let data = sim.take_probe_data();
            if !warned_non_finite {
                warned_non_finite = warn_non_finite(m, &data, done, &bar);
            }
            if let Some(out) = run.out.as_deref_mut() {
                let refs: Vec<&[f64]> = data.iter().map(Vec::as_slice).collect();
                out.write_all(rows.rows(&refs, pending as usize).as_bytes())?;
            }
            if run.plot {
                for ((p, d), kept) in m.probes.iter().zip(&data).zip(&mut plot) {
                    for (j, row) in d.chunks(p.size.max(1)).enumerate() {
                        if (done + j as u64 + 1).is_multiple_of(stride) {
                            kept.extend_from_slice(row);
                        }
                    }
                }
            }
            done = k;
            pending = 0;
            bar.set_position(k);
        }
        if stop {
            break;
        }
    }
    bar.finish_and_clear();
    Ok(Ran { steps: done, plot, plot_stride: stride })
}

/// Set by Ctrl-C (SIGINT) or SIGTERM while a simulation runs: the run stops after the
/// current step and keeps what it wrote. Installed once per process.
fn interrupt_flag() -> std::sync::Arc<std::sync::atomic::AtomicBool> {
    use std::sync::{atomic::AtomicBool, Arc, OnceLock};
    static FLAG: OnceLock<Arc<AtomicBool>> = OnceLock::new();
    FLAG.get_or_init(|| {
        let flag = Arc::new(AtomicBool::new(false));
        let set = flag.clone();
        // Without a handler (another one is installed) Ctrl-C ends the process as usual.
        let _ = ctrlc::set_handler(move || set.store(true, std::sync::atomic::Ordering::Relaxed));
        flag
    })
    .clone()
}

/// Every file the command line writes goes through `snnc_runtime::files::write_file`:
/// atomic for a regular file (an interrupted write leaves the old one), through symlinks,
/// a device or FIFO written in place (never replaced), a read-only file left alone.
fn write_output(path: &Path, text: &str) -> std::io::Result<()> {
    snnc_runtime::files::write_file(path, text.as_bytes())
}

/// Refuse an output path that names one of the inputs (`inputs`: the files the model was
/// read from, tables, datasets, `--input`).
fn not_an_input(what: &str, out: &Path, inputs: &[PathBuf]) -> Result<(), u8> {
    match inputs.iter().find(|i| snnc_runtime::files::same_file(out, i)) {
        Some(i) => {
            eprintln!(
                "error[E0001]: `{what} {}` would overwrite `{}`, an input of this run; write somewhere else",
                out.display(),
                i.display()
            );
            Err(2)
        }
        None => Ok(()),
    }
}
