//! The `snnc` command line.

use crate::diag::{render, Diagnostic};
use crate::load::{self, Checked};
use crate::source::SourceMap;
use clap::{Parser, Subcommand};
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
        Command::Fmt { files, check, stdout } => fmt(&files, check, stdout),
        Command::Explain { code } => match crate::diag::codes::explain(&code) {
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

fn print_diagnostics(c: &Checked) {
    let stderr = std::io::stderr();
    let mut err = stderr.lock();
    for d in &c.diagnostics.list {
        let _ = write!(err, "{}", render(d, &c.sources));
    }
    let n = c.diagnostics.error_count();
    if n > 1 {
        let _ = writeln!(err, "{n} errors");
    }
}

fn check(files: &[PathBuf], time: bool) -> u8 {
    let mut worst = 0;
    for f in files {
        let start = Instant::now();
        let c = load::check_file(f);
        let elapsed = start.elapsed();
        print_diagnostics(&c);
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
    let c = load::check_file(file);
    print_diagnostics(&c);
    let Some(m) = &c.model else { return c.exit_code() };
    let r = crate::inspect::report(m);
    if json {
        println!("{}", serde_json::to_string_pretty(&r).expect("report serialises"));
    } else {
        print!("{}", crate::inspect::render_text(&r));
    }
    0
}

fn fmt(files: &[PathBuf], check: bool, stdout: bool) -> u8 {
    let mut worst = 0u8;
    for f in files {
        let mut sources = SourceMap::new();
        let id = match load::read_source(&mut sources, f, None) {
            Ok(id) => id,
            Err(d) => {
                eprint!("{}", render(&d, &sources));
                worst = worst.max(2);
                continue;
            }
        };
        let text = sources.get(id).text.clone();
        let formatted = match crate::fmt::format_source(id, &text) {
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
            if let Err(e) = write_atomically(f, &formatted) {
                let d = Diagnostic::error("E0001", format!("cannot write `{}`: {e}", f.display()));
                eprint!("{}", render(&d, &sources));
                worst = worst.max(2);
            }
        }
    }
    worst
}

/// Write through a temporary file and rename, so an interrupted write never leaves a
/// half-written model behind.
fn write_atomically(path: &Path, text: &str) -> std::io::Result<()> {
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = dir.join(format!(".{name}.snnc-fmt.tmp"));
    std::fs::write(&tmp, text)?;
    if let Ok(meta) = std::fs::metadata(path) {
        let _ = std::fs::set_permissions(&tmp, meta.permissions());
    }
    std::fs::rename(&tmp, path).inspect_err(|_| {
        let _ = std::fs::remove_file(&tmp);
    })
}
