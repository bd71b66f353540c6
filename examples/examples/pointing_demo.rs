//! Seed 002's pointing motion in closed loop: the generated `pointing` crate (its trained
//! grid and go-neuron, `models/pointing.snn`) drives the simulated arm (`arm-sim`, the
//! tables `hollie_arm.toml` and `arm_sim.toml`) towards a target on the board, given in
//! board coordinates where the four correction targets are (±1, 0) and (0, ±1) (x right,
//! y up). Prints the pointing error in mm, the motion time and how still the command is
//! over the last second, and a last line `target=X,Y error_mm=E time_s=T` for scripts.
//!
//!     cargo run --release -p snnc-examples --example pointing_demo -- --target 0.5,-0.3
//!     cargo run --release -p snnc-examples --example pointing_demo -- --target 0,0 --plot target/pointing
//!
//!     cargo run --release -p snnc-examples --example pointing_demo -- --report
//!
//! `--plot DIR` writes `joints.svg` (commands and joint angles) and `raster.svg` (the
//! grid's spikes, Fig. 6). `--report` runs seed 002's experiments (Fig. 7): the base and
//! correction points (red, Fig. 9), single partially disinhibited corrections (black,
//! Fig. 10), pairs of corrections inside the circle (green, Fig. 11), the upper-right
//! point with both corrections full, and points outside the circle (yellow), with the
//! error per target and the median and maximum inside the circle. The grid -> motor
//! weights are still the model's placeholder rule, not trained to the demonstrations: the
//! errors measure that rule.

use arm_sim::{motion, motion::Motion, Arm};
use clap::Parser;
use plotters::prelude::*;
use pointing::Network;
use std::path::{Path, PathBuf};

#[derive(Parser)]
#[command(about = "Point the simulated arm at a board target with the generated pointing network (seed 002)")]
struct Args {
    /// Target in board coordinates, X,Y (corrections at ±1).
    #[arg(long, default_value = "0,0", allow_hyphen_values = true)]
    target: String,
    /// Seconds to run (the motion must end before).
    #[arg(long, default_value_t = 15.0)]
    seconds: f64,
    /// Write joints.svg and raster.svg into this directory.
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Run the paper's set of targets instead of one and report the errors.
    #[arg(long)]
    report: bool,
}

fn main() -> std::process::ExitCode {
    match run(&Args::parse()) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::ExitCode::from(2)
        }
    }
}

/// `X,Y` as two finite numbers.
fn board_point(s: &str) -> Result<[f64; 2], String> {
    let v: Vec<f64> = s
        .split(',')
        .map(|x| x.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|e| format!("--target {s}: {e}"))?;
    match v[..] {
        [x, y] if x.is_finite() && y.is_finite() => Ok([x, y]),
        _ => Err(format!("--target {s}: expected X,Y (two finite numbers)")),
    }
}

/// A closed-loop run: the motion and the grid's spikes (time, neuron).
struct Trace {
    motion: Motion,
    spikes: Vec<(f64, usize)>,
}

fn run(args: &Args) -> Result<(), String> {
    let target = board_point(&args.target)?;
    if !(args.seconds > 1.0 && args.seconds <= 600.0) {
        return Err(format!("--seconds {}: between 1 and 600", args.seconds));
    }
    if let Some(dir) = &args.plot {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    let arm = Arm::shipped().map_err(|e| e.to_string())?;
    if arm.names() != pointing::Outputs::COMMAND_ROWS {
        return Err(format!(
            "the network commands {:?}, the arm has {:?}",
            pointing::Outputs::COMMAND_ROWS,
            arm.names()
        ));
    }
    if args.report {
        report(&arm, args.seconds);
        return Ok(());
    }
    let trace = closed_loop(&arm, target, args.seconds);
    let o = trace.motion.outcome(&arm, target, pointing::DT);
    let q = trace.motion.q.last().expect("at least one step");
    let goal = arm.board.point(target[0], target[1]);
    let ray = arm.ray(q);
    println!(
        "{} ({} s, dt {} ms): target ({}, {}) = {:.3?} m",
        arm.name,
        args.seconds,
        pointing::DT * 1e3,
        target[0],
        target[1],
        goal.coords.as_slice()
    );
    println!("grid: {} spikes, the last at {:.2} s", trace.spikes.len(), trace.spikes.last().map_or(0.0, |s| s.0));
    println!("motion: {:.2} s; the command moves {:.2e} rad over the last second", o.time, o.still);
    println!(
        "final joints {:?} rad (start {:?})",
        q.iter().map(|v| (v * 1e4).round() / 1e4).collect::<Vec<_>>(),
        arm.start()
    );
    match arm.board.hit(&ray) {
        Some(h) => {
            let (bx, by) = arm.board.coordinates(&h);
            println!("points at board ({bx:.3}, {by:.3}): {:.1} mm from the target", o.error.unwrap_or(f64::NAN) * 1e3)
        }
        None => println!("does not point at the board"),
    }
    if let Some(dir) = &args.plot {
        plot_joints(&trace, &arm, &dir.join("joints.svg"))?;
        plot_raster(&trace.spikes, args.seconds, &dir.join("raster.svg"))?;
        println!("wrote {0}/joints.svg, {0}/raster.svg", dir.display());
    }
    let error = o.error.map_or("nan".to_string(), |e| format!("{:.2}", e * 1e3));
    println!("target={},{} error_mm={error} time_s={:.3}", target[0], target[1], o.time);
    Ok(())
}

/// Seed 002's experiments (Fig. 7), target by target.
fn report(arm: &Arm, seconds: f64) {
    let demos = arm_sim::demos::demonstrate(arm, arm_sim::demos::TIME).expect("the shipped demonstrations solve");
    let mut inside = Vec::new();
    let mut own = Vec::new();
    for (set, targets) in motion::experiments() {
        println!("{}", set.title());
        for t in targets {
            let o = closed_loop(arm, t, seconds).motion.outcome(arm, t, pointing::DT);
            let mm = o.error.map_or(f64::NAN, |e| e * 1e3);
            let ideal = motion::combined(arm, &demos, t).map_or(f64::NAN, |e| e * 1e3);
            println!(
                "  target=({:+.3}, {:+.3}) error_mm={mm:.1} combined_mm={ideal:.1} time_s={:.2} still_rad={:.1e}",
                t[0], t[1], o.time, o.still
            );
            if set.inside() {
                inside.push(mm);
            }
            if set == motion::Set::Learned {
                own.push((t, mm));
            }
            if set == motion::Set::Corner {
                // The corrections this corner combines: those its target needs.
                let sum: f64 =
                    own.iter().filter(|(p, _)| p != &[0.0, 0.0] && p[0] * t[0] + p[1] * t[1] > 0.0).map(|x| x.1).sum();
                println!("  both corrections' own errors summed: {sum:.1} mm; combined {mm:.1} mm");
            }
        }
    }
    inside.sort_by(f64::total_cmp);
    println!("combined_mm: the demonstrations combined exactly by the same shares (no spikes)");
    let median = inside[inside.len() / 2];
    let max = inside.last().copied().unwrap_or(f64::NAN);
    println!(
        "inside the circle: {} targets, median {median:.1} mm, max {max:.1} mm (targets: median <= 15, max <= 30)",
        inside.len()
    );
}

fn closed_loop(arm: &Arm, target: [f64; 2], seconds: f64) -> Trace {
    let mut net = Network::boxed();
    net.inputs.target = target;
    let steps = (seconds / pointing::DT).round() as usize;
    let mut spikes = Vec::new();
    let motion = motion::run(arm, steps, pointing::DT, |k| {
        let command = net.step().command.to_vec();
        let t = (k + 1) as f64 * pointing::DT;
        spikes.extend(net.probe_grid_spikes().iter().enumerate().filter(|(_, &s)| s != 0.0).map(|(i, _)| (t, i)));
        command
    });
    Trace { motion, spikes }
}

fn plot_joints(trace: &Trace, arm: &Arm, path: &Path) -> Result<(), String> {
    use snnc_cli::plot::{panels, Line, Panel};
    let mut p = Panel { title: "joint angle (solid) and command [rad]".into(), lines: Vec::new(), legend: true };
    for (j, name) in arm.names().iter().enumerate() {
        let short = name.trim_start_matches("right_arm_").to_string();
        p.lines.push(Line {
            name: short.clone(),
            values: trace.motion.q.iter().map(|q| q[j]).collect(),
            secondary: false,
        });
        p.lines.push(Line {
            name: format!("{short} cmd"),
            values: trace.motion.command.iter().map(|c| c[j]).collect(),
            secondary: true,
        });
    }
    panels(&[p], pointing::DT, path)
}

/// The grid's spikes, neuron index against time (seed 002 Fig. 6).
fn plot_raster(spikes: &[(f64, usize)], seconds: f64, path: &Path) -> Result<(), String> {
    let mut svg = String::new();
    {
        let area = SVGBackend::with_string(&mut svg, (1100, 500)).into_drawing_area();
        area.fill(&WHITE).map_err(|e| e.to_string())?;
        let mut chart = ChartBuilder::on(&area)
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(40)
            .build_cartesian_2d(0.0..seconds, 0.0..400.0)
            .map_err(|e| e.to_string())?;
        // Axis labels need a font (none on a bare machine: the points alone then).
        if snnc_cli::plot::register_font() {
            chart.configure_mesh().x_desc("t [s]").y_desc("grid neuron").draw().map_err(|e| e.to_string())?;
        }
        chart
            .draw_series(spikes.iter().map(|&(t, i)| Circle::new((t, i as f64), 1, BLACK.filled())))
            .map_err(|e| e.to_string())?;
        area.present().map_err(|e| e.to_string())?;
    }
    snnc_runtime::files::write_file(path, svg.as_bytes()).map_err(|e| format!("{}: {e}", path.display()))
}
