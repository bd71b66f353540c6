//! Reproduces the soft-grasping experiments of seed 001 (Sec. III) on the simulated SVH
//! hand with the compiled controllers (section 5: models rebuilt at run time, on the
//! reference simulator), prints the figures and writes plots to docs/softgrasp/:
//!
//!     cargo run --release -p snnc-examples --example softgrasp_report
//!
//! 1. free closing: each affordance's final joint values against the tables;
//! 2. each object with its grasp: efforts held around the targets (seed 001: ±0.5);
//! 3. the balloon: peak finger force and mean effort held per effort target;
//! 4. repeated grasps: time for the control error to stay within 0.05, and its bias and
//!    ripple at the end of each hold, PI and adaptive;
//! 5. the same with a longer affordance period (a table edit, rebuilt and run on the
//!    reference simulator).

use std::io::Write as _;
use std::path::Path;
use svh_sim::episode::{self, Controller, Run, Scenario};
use svh_sim::{plot, reference, report, Compiled, Hand};

/// `println!` that ends the program quietly when stdout is closed (`… | head`) instead of
/// panicking.
macro_rules! say {
    ($($t:tt)*) => {
        if writeln!(std::io::stdout(), $($t)*).is_err() {
            std::process::exit(0)
        }
    };
}

const DT: f64 = 1e-3;
const PERIOD: f64 = 8.0;
/// Section 5: an affordance period long enough for the controllers to settle. One grasp
/// only: slow one-shot oscillators (200 neurons) can stall just before the end of their
/// cycle (u ~ 0.2, where the decoding drift beats the slow rotation) until the next start
/// signal, which then only ends the stalled cycle; so every second grasp did not start
/// (16 s, the adaptive model's cylinder primitive; 20 s in a test model).
const LONG_PERIOD: f64 = 16.0;

fn activation(u: f64) -> f64 {
    (u.clamp(0.0, 1.0) * std::f64::consts::PI - std::f64::consts::FRAC_PI_2).sin() / 2.0 + 0.5
}

#[derive(serde::Deserialize)]
struct Robot {
    joints: Vec<RJoint>,
}
#[derive(serde::Deserialize)]
struct RJoint {
    name: String,
    primitive: String,
    theta_min: f64,
    theta_max: f64,
}
#[derive(serde::Deserialize)]
struct Grasps {
    affordances: Vec<Affordance>,
}
#[derive(serde::Deserialize)]
struct Affordance {
    name: String,
    max: std::collections::BTreeMap<String, f64>,
}

#[derive(serde::Deserialize)]
struct Gains {
    joints: Vec<GJoint>,
}
#[derive(serde::Deserialize)]
struct GJoint {
    name: String,
    primitive: String,
}

/// When `joint`'s effort controller is released: the reflex gate opens on contact at any
/// controlled joint of the same finger, so the largest of their contact signals.
fn released(run: &Run, joint: &str) -> Result<Vec<f64>, String> {
    let gains: Gains =
        svh_sim::table::read(&svh_sim::table::tables_dir().join("pi_gains.toml")).map_err(|e| e.to_string())?;
    let finger = &gains.joints.iter().find(|g| g.name == joint).ok_or_else(|| format!("{joint}: no gains"))?.primitive;
    let mut out = vec![0.0_f64; run.samples.len()];
    for g in gains.joints.iter().filter(|g| &g.primitive == finger) {
        let contact =
            run.probe(&format!("contact[{}]", g.name)).ok_or_else(|| format!("no probe contact[{}]", g.name))?;
        for (o, c) in out.iter_mut().zip(contact) {
            *o = o.max(c);
        }
    }
    Ok(out)
}

/// The step that ends at time `t`.
fn step(t: f64) -> usize {
    (t / DT).round() as usize
}

/// Final joint values of an affordance: eq. (2) of the finger primitive at the hand
/// primitive's closed activation.
fn table_final(robot: &Robot, a: &Affordance) -> Vec<(String, f64)> {
    robot
        .joints
        .iter()
        .map(|j| (j.name.clone(), j.theta_min + activation(a.max[&j.primitive]) * (j.theta_max - j.theta_min)))
        .collect()
}

fn pi() -> Box<dyn Controller> {
    Box::new(Compiled::<softgrasp::Network>::new())
}

fn adaptive() -> Box<dyn Controller> {
    Box::new(Compiled::<softgrasp_adaptive::Network>::new())
}

/// The effort-controlled joints with the table's targets (pi_gains.toml), or `value` on all.
fn targets(value: Option<f64>) -> Result<Vec<(String, f64)>, String> {
    let t = svh_sim::table::effort_targets(&svh_sim::table::tables_dir()).map_err(|e| e.to_string())?;
    Ok(t.into_iter().map(|(j, v)| (j, value.unwrap_or(v))).collect())
}

fn main() -> Result<(), String> {
    let out = Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/softgrasp");
    std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    let tables = svh_sim::table::tables_dir();
    let robot: Robot = svh_sim::table::read(&tables.join("schunk_svh.toml")).map_err(|e| e.to_string())?;
    let grasps: Grasps = svh_sim::table::read(&tables.join("affordances.toml")).map_err(|e| e.to_string())?;

    say!("## 1. Free closing (no object): joint position at the top of the cycle vs the table");
    say!("{:<10} {:>10} {:>12}  worst joint", "affordance", "max |err|", "mean |err|");
    for a in &grasps.affordances {
        let mut hand = Hand::svh(None, 1).map_err(|e| e.to_string())?;
        let run = episode::run(pi().as_mut(), &mut hand, &Scenario::grasp(&a.name, PERIOD))?;
        let want = table_final(&robot, a);
        // The top of the cycle: u = 1 at 0.1 s + T/2; mean over ±0.2 s.
        let (from, to) = (step(0.1 + PERIOD / 2.0 - 0.2), step(0.1 + PERIOD / 2.0 + 0.2));
        let mut worst = (0.0, String::new());
        let mut sum = 0.0;
        for (j, v) in &want {
            let k = run.joint(j).ok_or("joint")?;
            let got = run.samples[from..to].iter().map(|s| s.position[k]).sum::<f64>() / (to - from) as f64;
            let e = (got - v).abs();
            sum += e;
            if e > worst.0 {
                worst = (e, format!("{} ({got:.3} vs {v:.3})", j.trim_start_matches("Right_Hand_")));
            }
        }
        say!("{:<10} {:>10.3} {:>12.3}  {}", a.name, worst.0, sum / want.len() as f64, worst.1);
        if a.name == "sphere" {
            let names: Vec<String> = want.iter().map(|w| w.0.clone()).collect();
            let t: Vec<f64> = want.iter().map(|w| w.1).collect();
            let panels = vec![plot::grasp_panels(&run, &names, &t).remove(0)];
            plot::draw(&panels, DT, &out.join("free_closing_sphere.png"))?;
        }
    }

    say!("\n## 2. Objects: effort during the hold (finger's contact + 0.5 s .. reopening), PI controller");
    say!(
        "{:<12} {:<9} {:<34} {:>7} {:>7} {:>7} {:>9}",
        "object",
        "grasp",
        "joint",
        "target",
        "mean",
        "max|e|",
        "in ±0.5"
    );
    for (object, grasp) in [
        ("tennis_ball", "sphere"),
        ("balloon", "sphere"),
        ("bottle", "cylinder"),
        ("pen", "pinch"),
        ("sponge", "cylinder"),
    ] {
        let mut ctl = pi();
        let mut hand = Hand::svh(Some(object), 1).map_err(|e| e.to_string())?;
        let mut sc = Scenario::grasp(grasp, PERIOD);
        sc.effort_targets = targets(None)?;
        let run = episode::run(ctl.as_mut(), &mut hand, &sc)?;
        hold_table(&run, &sc.effort_targets, object, grasp)?;
        if object == "tennis_ball" || object == "sponge" {
            draw(&run, &sc.effort_targets, &out.join(format!("{object}_{grasp}_pi.png")))?;
        }
    }

    say!("\n## 3. The balloon: effort target vs crushing (sphere, PI)");
    for target in [Some(1.0), Some(1.5), None, Some(6.0)] {
        let mut ctl = pi();
        let mut hand = Hand::svh(Some("balloon"), 1).map_err(|e| e.to_string())?;
        let mut sc = Scenario::grasp("sphere", PERIOD);
        sc.effort_targets = targets(target)?;
        let run = episode::run(ctl.as_mut(), &mut hand, &sc)?;
        let label = target.map_or("table defaults (2-3)".to_string(), |t| format!("{t} on every joint"));
        // Mean effort of the controlled joints over the late hold (3.1 s .. reopening).
        let (from, to) = (step(PERIOD / 2.0 - 0.9), step(0.1 + PERIOD / 2.0));
        let mut held = 0.0;
        for (j, _) in &sc.effort_targets {
            let k = run.joint(j).ok_or("joint")?;
            held += run.samples[from..to].iter().map(|s| s.effort[k]).sum::<f64>() / (to - from) as f64;
        }
        let held = held / sc.effort_targets.len() as f64;
        match run.crushed_at {
            Some(t) => say!("target {label:<22}: burst at {t:.2} s (peak finger force {:.1} N)", run.peak_force),
            None => say!(
                "target {label:<22}: intact, peak finger force {:.1} N, mean effort held {held:.2}",
                run.peak_force
            ),
        }
        if target == Some(1.5) {
            draw(&run, &sc.effort_targets, &out.join("balloon_sphere_low_target.png"))?;
        }
    }

    say!("\n## 4. Repeated grasps (sponge, cylinder): time from the finger's contact until the control");
    say!("##    error (100 ms mean) stays within 0.05 until the reopening; '-' = not within the hold");
    for (name, make) in [("PI", pi as fn() -> Box<dyn Controller>), ("adaptive", adaptive)] {
        let mut hand = Hand::svh(Some("sponge"), 1).map_err(|e| e.to_string())?;
        let run = repeated(make().as_mut(), &mut hand, 5, PERIOD, name)?;
        draw(&run, &targets(None)?, &out.join(format!("sponge_cylinder_5x_{}.png", name.to_lowercase())))?;
    }

    // The affordance period is structure (the oscillator's recurrent weights), so a longer
    // one is a table edit and a rebuild: copies of the shipped model and tables, built here
    // and run on the reference simulator.
    say!(
        "\n## 5. A longer hold: one grasp with every affordance period {LONG_PERIOD} s (rebuilt, reference simulator)"
    );
    let dir = std::env::temp_dir().join(format!("snnc-report-{}", std::process::id()));
    let models = Path::new(env!("CARGO_MANIFEST_DIR")).join("../models");
    // The templates it uses are the built-in `std/…`; the tables are copied.
    reference::copy_tree(&models.join("tables"), &dir.join("tables")).map_err(|e| e.to_string())?;
    let table = dir.join("tables/affordances.toml");
    let text = std::fs::read_to_string(&table).map_err(|e| e.to_string())?;
    let text: Vec<String> = text
        .lines()
        .map(|l| if l.starts_with("period =") { format!("period = {LONG_PERIOD:.1}") } else { l.to_string() })
        .collect();
    std::fs::write(&table, text.join("\n") + "\n").map_err(|e| e.to_string())?;
    // One grasp: repeated slow cycles are not reliable (see LONG_PERIOD).
    for (name, file) in [("PI", "softgrasp.snn"), ("adaptive", "softgrasp_adaptive.snn")] {
        std::fs::copy(models.join(file), dir.join(file)).map_err(|e| e.to_string())?;
        let loaded = snnc::Compiler::new().load(&dir.join(file)).map_err(|e| e.to_string())?;
        let mut ctl = reference::SimController::new(&loaded)?;
        let mut hand =
            Hand::from_tables(&dir.join("tables"), "schunk_svh.toml", Some("sponge"), 1).map_err(|e| e.to_string())?;
        repeated(&mut ctl, &mut hand, 1, LONG_PERIOD, name)?;
    }
    std::fs::remove_dir_all(&dir).map_err(|e| e.to_string())?;
    Ok(())
}

/// `n` cylinder grasps `period` (the affordance period) apart with the table's effort
/// targets. Prints, per joint and grasp, the time from the finger's contact (the
/// controller's release) until the control error (100 ms mean) stays within 0.05 until
/// the reopening; and per grasp, over the last second of the hold and averaged over the
/// joints, the bias |mean control error| that an I part removes and the ripple (standard
/// deviation of the 100 ms mean) that it may add.
fn repeated(ctl: &mut dyn Controller, hand: &mut Hand, n: usize, period: f64, name: &str) -> Result<Run, String> {
    let mut sc = Scenario::repeated("cylinder", n, period);
    sc.effort_targets = targets(None)?;
    let run = episode::run(ctl, hand, &sc)?;
    let mut line = format!("{name:<9}");
    let (mut bias, mut ripple) = (vec![0.0; n], vec![0.0; n]);
    let joints = sc.effort_targets.len() as f64;
    for (j, target) in &sc.effort_targets {
        let k = run.joint(j).ok_or("joint")?;
        let err: Vec<f64> =
            report::moving_mean(&run.samples.iter().map(|s| target - s.effort[k]).collect::<Vec<_>>(), 100);
        let contact = released(&run, j)?;
        let mut cells = Vec::new();
        for g in 0..n {
            let start = step(g as f64 * period);
            let end = step((g as f64 + 0.5) * period + 0.1);
            let last = &err[end.saturating_sub(1000).max(start)..end];
            let mean = last.iter().sum::<f64>() / last.len() as f64;
            bias[g] += mean.abs() / joints;
            ripple[g] += (last.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / last.len() as f64).sqrt() / joints;
            let cell = report::first_above(&contact[..end], start, 0.5)
                .and_then(|c| report::settles(&err, c, end, 0.05).map(|s| format!("{:.2}", (s - c) as f64 * DT)))
                .unwrap_or_else(|| "-".into());
            cells.push(cell);
        }
        line += &format!(" {}: {}", j.trim_start_matches("Right_Hand_"), cells.join(" "));
        line += " |";
    }
    say!("{line}");
    let cells = |xs: &[f64]| xs.iter().map(|e| format!("{e:.3}")).collect::<Vec<_>>().join(" ");
    say!("{:<9} last second of each hold, grasps 1-{n}: bias {} | ripple {}", "", cells(&bias), cells(&ripple));
    Ok(run)
}

fn draw(run: &Run, targets: &[(String, f64)], path: &Path) -> Result<(), String> {
    let names: Vec<String> = targets.iter().map(|t| t.0.clone()).collect();
    let values: Vec<f64> = targets.iter().map(|t| t.1).collect();
    plot::draw(&plot::grasp_panels(run, &names, &values), DT, path)
}

fn hold_table(run: &Run, targets: &[(String, f64)], object: &str, grasp: &str) -> Result<(), String> {
    let end = step(0.1 + PERIOD / 2.0);
    for (j, target) in targets {
        let Some(k) = run.joint(j) else { continue };
        let contact = released(run, j)?;
        let Some(c) = report::first_above(&contact[..end], 0, 0.5) else {
            say!("{object:<12} {grasp:<9} {j:<34} {target:>7.2}   not released");
            continue;
        };
        let from = (c + 500).min(end);
        let mean = report::moving_mean(&run.samples.iter().map(|s| s.effort[k]).collect::<Vec<_>>(), 100);
        let hold = &mean[from..end];
        let avg = hold.iter().sum::<f64>() / hold.len().max(1) as f64;
        let maxe = report::max_abs(&hold.iter().map(|e| e - target).collect::<Vec<_>>(), 0, hold.len());
        let inside = hold.iter().filter(|e| (*e - target).abs() <= 0.5).count() as f64 / hold.len().max(1) as f64;
        say!("{object:<12} {grasp:<9} {j:<34} {target:>7.2} {avg:>7.2} {maxe:>7.2} {:>8.0}%", inside * 100.0);
    }
    Ok(())
}
