//! The `replay` binary of a generated crate: reads the input CSV `snnc simulate` reads
//! and writes the probe CSV it writes (same columns, same number formatting), so the two
//! can be compared byte for byte. Format: docs/simulate.md.

use crate::model::{channel_of, Model};
use crate::real::Real;
use clap::Parser;
use std::format;
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;
use std::string::String;
use std::vec;
use std::vec::Vec;
use std::{eprintln, println};

/// Input CSVs larger than this are refused before reading (as `snnc simulate` does).
const MAX_INPUT_BYTES: u64 = 64 << 20;

#[derive(Parser)]
#[command(about = "Run the generated network on an input CSV and write its probes as CSV")]
struct Args {
    /// Number of steps.
    #[arg(long, conflicts_with = "duration", required_unless_present = "duration")]
    steps: Option<u64>,
    /// Simulated time in seconds.
    #[arg(long)]
    duration: Option<f64>,
    /// Input CSV (columns named after model input channels; optional `t` first).
    #[arg(long)]
    input: Option<PathBuf>,
    /// Where to write the probe CSV (standard output if absent).
    #[arg(long)]
    probe_out: Option<PathBuf>,
    /// Only time the steps (no probe CSV; inputs from `--input` are applied): print the
    /// median µs per step and ns per neuron-step over batches of 100 steps.
    #[arg(long)]
    bench: bool,
}

/// A parsed input table: which channel each column drives and the rows.
pub struct Inputs {
    pub columns: Vec<usize>,
    pub times: Option<Vec<f64>>,
    pub values: Vec<f64>,
    pub rows: usize,
    /// The first value the model's precision reads as infinite (finite in f64, beyond
    /// f32's range in an f32 crate): a warning, W0004 as `snnc simulate` gives it.
    pub beyond_range: Option<DataError>,
}

/// An error in a data file, located at `line:col` (1-based; columns count fields).
#[derive(Debug)]
pub struct DataError {
    pub line: usize,
    pub col: usize,
    pub message: String,
}

impl Inputs {
    pub fn parse<M: Model>(text: &str) -> Result<Inputs, DataError> {
        let err = |line: usize, col: usize, message: String| DataError { line, col, message };
        // Flexible: a row of the wrong length is reported once, by the check below.
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(true)
            .flexible(true)
            .trim(csv::Trim::All)
            .from_reader(text.as_bytes());
        let headers = reader.headers().map_err(|e| err(1, 1, format!("cannot read the CSV header: {e}")))?.clone();
        let timed = headers.get(0) == Some("t");
        let mut columns = Vec::new();
        for (i, h) in headers.iter().enumerate().skip(usize::from(timed)) {
            match channel_of(M::INPUT_CHANNELS, h) {
                Some(c) if columns.contains(&c) => {
                    return Err(err(1, i + 1, format!("column `{h}` drives a channel another column drives")))
                }
                Some(c) => columns.push(c),
                None => return Err(err(1, i + 1, crate::files::unknown_column(h, i))),
            }
        }
        let (mut values, mut times, mut rows) = (Vec::new(), Vec::new(), 0);
        let mut beyond_range = None;
        for (r, rec) in reader.records().enumerate() {
            let rec = rec.map_err(|e| {
                let line = e.position().map_or(r + 2, |p| p.line() as usize);
                err(line, 1, format!("malformed CSV row: {e}"))
            })?;
            let line = rec.position().map_or(r + 2, |p| p.line() as usize);
            if rec.len() != headers.len() {
                return Err(err(line, 1, format!("row has {} fields, the header has {}", rec.len(), headers.len())));
            }
            for (c, field) in rec.iter().enumerate() {
                let v: f64 = field
                    .parse()
                    .ok()
                    .filter(|v: &f64| v.is_finite())
                    .ok_or_else(|| err(line, c + 1, crate::files::not_a_number(field)))?;
                if timed && c == 0 {
                    if times.last().is_some_and(|&p| v < p) {
                        return Err(err(line, 1, "times must not decrease".into()));
                    }
                    times.push(v);
                } else {
                    if beyond_range.is_none() && !<M::Real as Real>::from_f64(v).to_f64().is_finite() {
                        let message = format!(
                            "column `{}` is {v:?}: beyond the range of {}, the precision this crate computes in, so it reads it as infinite",
                            &headers[c],
                            core::any::type_name::<M::Real>()
                        );
                        beyond_range = Some(err(line, c + 1, message));
                    }
                    values.push(v);
                }
            }
            rows += 1;
        }
        Ok(Inputs { columns, times: timed.then_some(times), values, rows, beyond_range })
    }

    /// The row in force during step `k` (1-based), by [`crate::model::row_at`].
    pub fn row_at(&self, k: u64, dt: f64) -> Option<&[f64]> {
        let r = crate::model::row_at(self.times.as_deref(), self.rows, k, dt)?;
        let w = self.columns.len();
        self.values.get(r * w..(r + 1) * w)
    }
}

/// Set the input row in force during step `k`.
fn apply<M: Model>(net: &mut M, inputs: Option<&Inputs>, k: u64) {
    if let Some(t) = inputs {
        if let Some(row) = t.row_at(k, M::DT) {
            for (&ch, &v) in t.columns.iter().zip(row) {
                // Every column was matched to one of `M`'s channels when the file was read.
                let in_range = net.set_channel(ch, v);
                debug_assert!(in_range.is_ok());
            }
        }
    }
}

/// Steps between two writes of probe rows.
const CHUNK: u64 = 1000;
/// The most steps a replay runs, as `snnc simulate`: 10⁹.
const MAX_STEPS: u64 = 1_000_000_000;

/// The first probe value that was NaN or infinite: its step, column and value.
pub struct NonFinite {
    pub step: u64,
    pub column: &'static str,
    pub value: f64,
}

/// How a replay went: the steps it ran (fewer when `stop` was raised) and the first
/// probe value that was not finite.
pub struct Replayed {
    pub steps: u64,
    pub non_finite: Option<NonFinite>,
}

/// Run `M` as `snnc simulate` would and hand the probe CSV to `sink` in whole rows, a
/// chunk of steps at a time (memory stays bounded whatever the steps); checks `stop`
/// between chunks.
pub fn stream<M: Model>(
    net: &mut M,
    inputs: Option<&Inputs>,
    steps: u64,
    stop: &dyn Fn() -> bool,
    sink: &mut dyn FnMut(&str) -> std::io::Result<()>,
) -> std::io::Result<Replayed> {
    let mut out = String::from("t");
    for c in M::PROBE_COLUMNS {
        out.push(',');
        out.push_str(&crate::files::csv_field(c));
    }
    out.push('\n');
    let mut probes = vec![0.0; M::PROBE_COLUMNS.len()];
    let mut non_finite = None;
    for k in 1..=steps {
        apply(net, inputs, k);
        net.advance();
        net.probe_values(&mut probes);
        out.push_str(&format!("{}", k as f64 * M::DT));
        for (i, v) in probes.iter().enumerate() {
            out.push_str(&format!(",{v:?}"));
            if !v.is_finite() && non_finite.is_none() {
                non_finite = Some(NonFinite { step: k, column: M::PROBE_COLUMNS[i], value: *v });
            }
        }
        out.push('\n');
        if k.is_multiple_of(CHUNK) || k == steps {
            sink(&out)?;
            out.clear();
            if stop() {
                return Ok(Replayed { steps: k, non_finite });
            }
        }
    }
    if steps == 0 {
        sink(&out)?;
    }
    Ok(Replayed { steps, non_finite })
}

/// Run `M` as `snnc simulate` would and collect the probe CSV.
pub fn run<M: Model>(net: &mut M, inputs: Option<&Inputs>, steps: u64) -> String {
    let mut csv = String::new();
    let ran = stream(net, inputs, steps, &|| false, &mut |rows| {
        csv.push_str(rows);
        Ok(())
    });
    ran.expect("a String takes every row");
    csv
}

/// `main` of the replay binary. Exit codes as `snnc`: 1 for a bad data file, 2 for usage
/// or I/O errors.
pub fn main<M: Model>() -> ExitCode {
    let args = Args::parse();
    let steps = match (args.steps, args.duration) {
        (Some(s), _) => s,
        (None, Some(d)) if d.is_finite() && d >= 0.0 => (d / M::DT).round().min(u64::MAX as f64) as u64,
        _ => {
            eprintln!("error: give --steps N or --duration SECONDS (a finite, non-negative number)");
            return ExitCode::from(2);
        }
    };
    if steps > MAX_STEPS {
        eprintln!(
            "error: {steps} steps ({:.3e} s of network time) is more than a replay runs: the limit is {MAX_STEPS} steps",
            steps as f64 * M::DT
        );
        return ExitCode::from(2);
    }
    let inputs = match &args.input {
        None => None,
        Some(p) => {
            let text = match crate::files::read_bounded(p, MAX_INPUT_BYTES) {
                Ok(bytes) => match String::from_utf8(bytes) {
                    Ok(t) => t,
                    Err(_) => {
                        eprintln!("error: cannot read `{}`: it is not UTF-8 text", p.display());
                        return ExitCode::from(2);
                    }
                },
                Err(e) => {
                    eprintln!("error: cannot read `{}`: {e}", p.display());
                    return ExitCode::from(2);
                }
            };
            match Inputs::parse::<M>(&text) {
                Ok(t) => {
                    if let Some(w) = &t.beyond_range {
                        eprintln!("{}:{}:{}: warning[W0004]: {}", p.display(), w.line, w.col, w.message);
                    }
                    Some(t)
                }
                Err(e) => {
                    eprintln!("{}:{}:{}: error: {}", p.display(), e.line, e.col, e.message);
                    return ExitCode::from(1);
                }
            }
        }
    };
    let mut net = crate::zeroed::boxed_zeroed::<M>();
    net.init();
    if args.bench {
        let mut batches = Vec::new();
        let (mut done, mut spikes) = (0, 0);
        while done < steps.max(100) {
            let start = std::time::Instant::now();
            for k in done + 1..=done + 100 {
                apply(&mut *net, inputs.as_ref(), k);
                net.advance();
                spikes += net.spikes();
            }
            batches.push(start.elapsed().as_secs_f64() / 100.0);
            done += 100;
        }
        batches.sort_by(f64::total_cmp);
        let median = batches[batches.len() / 2];
        println!(
            "{}: {:.2} µs/step median over {} batches of 100 steps ({:.3} ns per neuron-step, {} neurons, {:.1} spikes per step)",
            M::NAME,
            median * 1e6,
            batches.len(),
            median * 1e9 / M::NEURONS.max(1) as f64,
            M::NEURONS,
            spikes as f64 / done as f64
        );
        return ExitCode::SUCCESS;
    }
    // The output is opened (its path checked) before the run and written as it goes; on
    // Ctrl-C the rows so far are kept, whole (a regular file is replaced only then).
    let mut file = match &args.probe_out {
        Some(p) => match crate::files::Output::create(p) {
            Ok(f) => Some(f),
            Err(e) => {
                eprintln!("error: cannot write `{}`: {e}", p.display());
                return ExitCode::from(2);
            }
        },
        None => None,
    };
    let stdout = std::io::stdout();
    let mut sink = |rows: &str| match file.as_mut() {
        Some(f) => f.write_all(rows.as_bytes()),
        None => stdout.lock().write_all(rows.as_bytes()),
    };
    let interrupted = interrupt_flag();
    let stop = || interrupted.load(std::sync::atomic::Ordering::Relaxed);
    let start = std::time::Instant::now();
    let ran = stream(&mut *net, inputs.as_ref(), steps, &stop, &mut sink);
    let elapsed = start.elapsed();
    let written = ran.and_then(|r| file.take().map_or(Ok(()), crate::files::Output::finish).map(|()| r));
    let ran = match written {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: cannot write the probes: {e}");
            return ExitCode::from(2);
        }
    };
    if let Some(n) = &ran.non_finite {
        eprintln!(
            "warning[W0003]: probe column `{}` is {} at step {} (t = {} s): an input far out of range drove the network there; the probe CSV holds it as `{}`",
            n.column,
            n.value,
            n.step,
            n.step as f64 * M::DT,
            n.value
        );
    }
    if ran.steps < steps {
        eprintln!("interrupted after {} of {steps} steps; the output holds those steps (whole rows)", ran.steps);
        return ExitCode::from(130);
    }
    eprintln!("replayed {steps} steps of {} in {:.3} s (including CSV formatting)", M::NAME, elapsed.as_secs_f64());
    ExitCode::SUCCESS
}

/// Raised by Ctrl-C (or SIGTERM); without a handler (another one is installed) the
/// signal ends the process as usual.
fn interrupt_flag() -> std::sync::Arc<std::sync::atomic::AtomicBool> {
    let flag = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let set = flag.clone();
    let _ = ctrlc::set_handler(move || set.store(true, std::sync::atomic::Ordering::Relaxed));
    flag
}
