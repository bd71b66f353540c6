//! The soft-grasping controller (seed 001), compiled by snnc, in closed loop with the
//! simulated Schunk SVH hand:
//!
//!     cargo run --release -p snnc-examples --example softgrasp_demo -- --object balloon --grasp sphere
//!
//! grasps (held `--hold` seconds at the top, then released), prints a summary per
//! effort-controlled joint (contact, effort held, control error) and writes a plot of
//! positions, efforts, contact signals and control error.

use clap::{Parser, ValueEnum};
use std::io::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;
use svh_sim::episode::{self, Controller, Run, Scenario, Timing};
use svh_sim::{plot, report, Compiled, Hand};

/// `println!` that ends the program quietly when stdout is closed (`… | head`) instead of
/// panicking.
macro_rules! say {
    ($($t:tt)*) => {
        if writeln!(std::io::stdout(), $($t)*).is_err() {
            std::process::exit(0)
        }
    };
}

#[derive(Clone, Copy, ValueEnum, PartialEq, Debug)]
enum Variant {
    /// Classical cascaded PI controller (models/softgrasp.snn).
    Pi,
    /// PES-adaptive I part (models/softgrasp_adaptive.snn).
    Adaptive,
}

#[derive(Parser)]
#[command(about = "Closed loop: a compiled soft-grasping network drives the simulated SVH hand")]
struct Args {
    /// Object in the hand (models/tables/objects.toml), or `none` for free closing.
    #[arg(long, default_value = "tennis_ball")]
    object: String,
    /// Hand primitive (affordance) to activate (models/tables/affordances.toml).
    #[arg(long, default_value = "sphere")]
    grasp: String,
    /// Controller variant.
    #[arg(long, value_enum, default_value_t = Variant::Pi)]
    controller: Variant,
    /// Number of grasps, each held and released, 1 s at rest between them.
    #[arg(long, default_value_t = 1)]
    grasps: usize,
    /// Seconds the hand holds at the top of the cycle before the activation goes off
    /// (0: the paper's plain cycle, reopening at once).
    #[arg(long, default_value_t = 5.0)]
    hold: f64,
    /// Effort target for every controlled joint (default: the table's per joint).
    #[arg(long)]
    effort_target: Option<f64>,
    /// Seed of the effort-measurement noise.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Plot (.png or .svg).
    #[arg(long, default_value = "softgrasp_demo.png")]
    plot: PathBuf,
    /// Also write every sample as CSV.
    #[arg(long)]
    csv: Option<PathBuf>,
}

fn main() -> ExitCode {
    let args = Args::parse();
    match demo(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn demo(args: &Args) -> Result<(), String> {
    let object = (args.object != "none").then_some(args.object.as_str());
    let mut hand = Hand::svh(object, args.seed).map_err(|e| e.to_string())?;
    let mut ctl: Box<dyn Controller> = match args.controller {
        Variant::Pi => Box::new(Compiled::<softgrasp::Network>::new()),
        Variant::Adaptive => Box::new(Compiled::<softgrasp_adaptive::Network>::new()),
    };
    // The effort-controlled joints and their targets (pi_gains.toml, or --effort-target).
    let defaults = svh_sim::table::effort_targets(&svh_sim::table::tables_dir()).map_err(|e| e.to_string())?;
    let targets: Vec<(String, f64)> = defaults.into_iter().map(|(j, v)| (j, args.effort_target.unwrap_or(v))).collect();
    if !(args.hold.is_finite() && (0.0..=3600.0).contains(&args.hold)) {
        return Err(format!("--hold {}: give seconds from 0 to 3600", args.hold));
    }
    let period =
        svh_sim::table::affordance_period(&svh_sim::table::tables_dir(), &args.grasp).map_err(|e| e.to_string())?;
    let timing = Timing { period, hold: args.hold };
    let mut scenario = Scenario::held_repeated(&args.grasp, args.grasps.max(1), timing);
    scenario.effort_targets = targets.clone();
    let wall = std::time::Instant::now();
    let run = episode::run(ctl.as_mut(), &mut hand, &scenario)?;
    let secs = wall.elapsed().as_secs_f64();
    say!(
        "{} grasp(s) of `{}` on `{}` with the {:?} controller: {} steps in {secs:.2} s ({:.0} µs/step incl. hand)",
        args.grasps.max(1),
        args.grasp,
        args.object,
        args.controller,
        run.samples.len(),
        secs * 1e6 / run.samples.len() as f64
    );
    summary(&run, &targets, timing, args.grasps.max(1));
    let names: Vec<String> = targets.iter().map(|t| t.0.clone()).collect();
    let values: Vec<f64> = targets.iter().map(|t| t.1).collect();
    let panels = plot::grasp_panels(&run, &names, &values);
    plot::draw(&panels, 1e-3, &args.plot)?;
    say!("plot: {}", args.plot.display());
    if let Some(p) = &args.csv {
        std::fs::write(p, run.to_csv()).map_err(|e| format!("{}: {e}", p.display()))?;
        say!("samples: {}", p.display());
    }
    Ok(())
}

fn summary(run: &Run, targets: &[(String, f64)], timing: Timing, grasps: usize) {
    let dt = 1e-3;
    say!(
        "{:<34} {:>5} {:>9} {:>9} {:>9} {:>9} {:>10}",
        "joint (per grasp)",
        "grasp",
        "contact s",
        "effort",
        "min",
        "max",
        "settle s"
    );
    for (j, target) in targets {
        let Some(k) = run.joint(j) else { continue };
        let effort: Vec<f64> = run.samples.iter().map(|s| s.effort[k]).collect();
        let err = report::moving_mean(&effort.iter().map(|e| target - e).collect::<Vec<_>>(), 100);
        let mean = report::moving_mean(&effort, 100);
        let contact = run.probe(&format!("contact[{j}]")).unwrap_or_default();
        for g in 0..grasps {
            let at = g as f64 * timing.every();
            let start = (at / dt) as usize;
            // The hold ends when the activation goes off.
            let end = ((at + timing.release()) / dt) as usize;
            let end = end.min(effort.len());
            match report::first_above(&contact[..end.min(contact.len())], start, 0.5) {
                Some(c) if c + 500 >= end => {
                    // Contact too late for a hold window (0.5 s after contact until reopening).
                    say!("{:<34} {:>5} {:>9.2} {:>9}", j, g + 1, c as f64 * dt - at, "no hold")
                }
                Some(c) => {
                    let hold = &mean[c + 500..end];
                    let (lo, hi) =
                        hold.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
                    let avg = hold.iter().sum::<f64>() / hold.len().max(1) as f64;
                    // Settled: within 0.05 until the release, for 0.5 s at least.
                    let settle = report::settles(&err, c, end, 0.05, 500).map(|i| (i - c) as f64 * dt);
                    say!(
                        "{:<34} {:>5} {:>9.2} {:>9.2} {:>9.2} {:>9.2} {:>10}",
                        j,
                        g + 1,
                        c as f64 * dt - at,
                        avg,
                        lo,
                        hi,
                        settle.map_or("-".to_string(), |s| format!("{s:.2}"))
                    );
                }
                None => say!("{:<34} {:>5} {:>9}", j, g + 1, "none"),
            }
        }
    }
    match run.crushed_at {
        Some(t) => say!("object crushed at {t:.2} s (peak force {:.1} N)", run.peak_force),
        None => say!("object intact (peak finger force {:.1} N)", run.peak_force),
    }
}
