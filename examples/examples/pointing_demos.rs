//! The demonstrated motions seed 002's motor primitives are trained to (Sec. 3.1), from
//! inverse kinematics of the simulated arm (`arm-sim`, tables `hollie_arm.toml` and
//! `arm_sim.toml`): the base motion to the board's centre and its adaptations to the four
//! correction targets, as the dataset `models/data/pointing_demos.csv`. Prints each
//! primitive's final pose, its joint change and where it points.
//!
//!     cargo run --release -p snnc-examples --example pointing_demos
//!     cargo run --release -p snnc-examples --example pointing_demos -- --tables DIR --out demos.csv
//!
//! Run it after editing either table; `arm-sim`'s tests fail while the shipped dataset is
//! stale.

use arm_sim::demos;
use arm_sim::Arm;
use clap::Parser;
use std::path::PathBuf;

#[derive(Parser)]
#[command(about = "Write the demonstrated pointing motions (seed 002) from the simulated arm's inverse kinematics")]
struct Args {
    /// Directory with hollie_arm.toml and arm_sim.toml (default: the shipped tables).
    #[arg(long)]
    tables: Option<PathBuf>,
    /// Where to write the dataset (default: models/data/pointing_demos.csv).
    #[arg(long)]
    out: Option<PathBuf>,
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

fn run(args: &Args) -> Result<(), String> {
    let tables = args.tables.clone().unwrap_or_else(arm_sim::table::tables_dir);
    let arm = Arm::load(&tables).map_err(|e| e.to_string())?;
    let d = demos::demonstrate(&arm, demos::TIME).map_err(|(name, e)| format!("the `{name}` motion: {e}"))?;
    let mut csv = Vec::new();
    d.write_csv(&mut csv, demos::EVERY).map_err(|e| e.to_string())?;
    let out = args.out.clone().unwrap_or_else(|| tables.join("../data/pointing_demos.csv"));
    snnc_runtime::files::write_file(&out, &csv).map_err(|e| format!("{}: {e}", out.display()))?;
    println!("{} ({} joints: {})", arm.name, arm.dof(), arm.names().join(", "));
    println!("start pose {:?}", d.start);
    for (k, p) in arm.primitives.iter().enumerate() {
        let (name, [x, y]) = (&p.name, p.target);
        let goal = &d.goals[k];
        let from = if k == d.base { &d.start } else { &d.goals[d.base] };
        let change: Vec<String> = goal.iter().zip(from).map(|(g, f)| format!("{:+.4}", g - f)).collect();
        let ray = arm.ray(goal);
        let err = arm.board.error(&ray, &arm.board.point(x, y)).unwrap_or(f64::NAN);
        println!(
            "{name:>5} ({x:+}, {y:+}): pose [{}]  change [{}] rad  tip {:.3?} m  error {:.4} mm",
            goal.iter().map(|v| format!("{v:.4}")).collect::<Vec<_>>().join(", "),
            change.join(", "),
            ray.tip.coords.as_slice(),
            err * 1e3
        );
    }
    println!("wrote {} ({} s every {} s)", out.display(), demos::TIME, demos::EVERY);
    Ok(())
}
