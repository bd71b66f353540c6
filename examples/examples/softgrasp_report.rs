//! Reproduces the soft-grasping experiments of seed 001 (Sec. III) on the simulated SVH
//! hand with the compiled controllers, prints the figures and writes plots to
//! docs/softgrasp/:
//!
//!     cargo run --release -p snnc-examples --example softgrasp_report
//!
//! Every grasp is held for 5 s at the top of its cycle, then released (the activation
//! signal goes off; std/primitives.snn `hand_primitive`), as seed 001's experiments hold
//! an object until the controllers have settled.
//!
//! 1. free closing: each affordance's final joint values against the tables (target:
//!    within 0.05 rad);
//! 2. each object with its grasp: efforts held around the targets (seed 001: ±0.5, target:
//!    ≥ 95 % of the hold);
//! 3. the balloon: peak finger force and mean effort held per effort target;
//! 4. repeated grasps: time for the control error to stay within 0.05, and its bias and
//!    ripple at the end of each hold, PI and adaptive (seed 001: ~5 s PI, ~3 s adaptive
//!    after 5 grasps).

use std::io::Write as _;
use std::path::Path;
use svh_sim::episode::{self, Controller, Run, Scenario, Timing};
use svh_sim::table::{Affordance, AffordanceTable};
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

const DT: f64 = 1e-3;
/// How long every grasp holds at the top of its cycle.
const HOLD: f64 = 5.0;
/// Steps the control error must stay within its band before the release to count as
/// settled (0.5 s).
const SETTLED: usize = 500;

/// A held grasp of `affordance`: its period from the table, `HOLD` seconds at the top.
fn timing(affordance: &str) -> Result<Timing, String> {
    let period =
        svh_sim::table::affordance_period(&svh_sim::table::tables_dir(), affordance).map_err(|e| e.to_string())?;
    Ok(Timing { period, hold: HOLD })
}

fn met(ok: bool) -> &'static str {
    if ok {
        "met"
    } else {
        "NOT met"
    }
}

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
    let grasps: AffordanceTable = svh_sim::table::read(&tables.join("affordances.toml")).map_err(|e| e.to_string())?;

    say!("## 1. Free closing (no object): joint position over the last second of the hold vs the table");
    say!("{:<10} {:>10} {:>12}  worst joint", "affordance", "max |err|", "mean |err|");
    let mut worst_all = 0.0_f64;
    for a in &grasps.affordances {
        let mut hand = Hand::svh(None, 1).map_err(|e| e.to_string())?;
        let t = Timing { period: a.period, hold: HOLD };
        let run = episode::run(pi().as_mut(), &mut hand, &Scenario::held(&a.name, t))?;
        let want = table_final(&robot, a);
        let (from, to) = (step(t.release() - 1.0), step(t.release()));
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
        worst_all = worst_all.max(worst.0);
        if a.name == "sphere" {
            let names: Vec<String> = want.iter().map(|w| w.0.clone()).collect();
            let t: Vec<f64> = want.iter().map(|w| w.1).collect();
            let panels = vec![plot::grasp_panels(&run, &names, &t).remove(0)];
            plot::draw(&panels, DT, &out.join("free_closing_sphere.png"))?;
        }
    }
    say!(
        "target every joint within 0.05 rad of its table value: {} (worst {worst_all:.3} rad)",
        met(worst_all <= 0.05)
    );

    say!("\n## 2. Objects: effort during the hold (finger's contact + 0.5 s .. release), PI controller");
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
    let (mut held, mut joints) = (0, 0);
    for (object, grasp) in [
        ("tennis_ball", "sphere"),
        ("balloon", "sphere"),
        ("bottle", "cylinder"),
        ("pen", "pinch"),
        ("sponge", "cylinder"),
    ] {
        let mut ctl = pi();
        let mut hand = Hand::svh(Some(object), 1).map_err(|e| e.to_string())?;
        let t = timing(grasp)?;
        let mut sc = Scenario::held(grasp, t);
        sc.effort_targets = targets(None)?;
        let run = episode::run(ctl.as_mut(), &mut hand, &sc)?;
        let (h, n) = hold_table(&run, &sc.effort_targets, object, grasp, t)?;
        held += h;
        joints += n;
        if object == "tennis_ball" || object == "sponge" {
            draw(&run, &sc.effort_targets, &out.join(format!("{object}_{grasp}_pi.png")))?;
        }
    }
    say!(
        "target every joint in contact within ±0.5 for ≥ 95 % of the hold: {} ({held} of {joints} joints)",
        met(held == joints)
    );

    say!("\n## 3. The balloon: effort target vs crushing (sphere, PI)");
    for target in [Some(1.0), Some(1.5), None, Some(6.0)] {
        let mut ctl = pi();
        let mut hand = Hand::svh(Some("balloon"), 1).map_err(|e| e.to_string())?;
        let t = timing("sphere")?;
        let mut sc = Scenario::held("sphere", t);
        sc.effort_targets = targets(target)?;
        let run = episode::run(ctl.as_mut(), &mut hand, &sc)?;
        let label = target.map_or("table defaults (2-3)".to_string(), |t| format!("{t} on every joint"));
        // Mean effort of the controlled joints over the last second of the hold.
        let (from, to) = (step(t.release() - 1.0), step(t.release()));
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

    say!("\n## 4. Repeated grasps (sponge, cylinder, held {HOLD} s): time from the finger's contact until the");
    say!("##    control error (100 ms mean) stays within 0.05 until the release, for 0.5 s at least; '-' = not");
    let mut results = Vec::new();
    for (name, make) in [("PI", pi as fn() -> Box<dyn Controller>), ("adaptive", adaptive)] {
        let mut hand = Hand::svh(Some("sponge"), 1).map_err(|e| e.to_string())?;
        let (run, settling) = repeated(make().as_mut(), &mut hand, 5, name)?;
        draw(&run, &targets(None)?, &out.join(format!("sponge_cylinder_5x_{}.png", name.to_lowercase())))?;
        results.push(settling);
    }
    // Seed 001, Sec. III-C: PI about 5 s; adaptive about 3 s after 5 grasps, faster than
    // PI. Compared on the joints both settle in the last grasp.
    let (pi_s, ad_s) = (&results[0], &results[1]);
    let last = pi_s.first().map_or(0, |s| s.len().saturating_sub(1));
    let both: Vec<(f64, f64)> = pi_s.iter().zip(ad_s).filter_map(|(p, a)| Some((p[last]?, a[last]?))).collect();
    let faster = both.iter().filter(|(p, a)| a < p).count();
    say!(
        "target adaptive faster than PI in grasp {} on the joints both settle: {} ({faster} of {} joints; medians PI {} | adaptive {})",
        last + 1,
        met(!both.is_empty() && faster == both.len()),
        both.len(),
        cells(&[median(both.iter().map(|b| b.0))]).trim(),
        cells(&[median(both.iter().map(|b| b.1))]).trim(),
    );
    Ok(())
}

/// `n` held cylinder grasps of the sponge with the table's effort targets. Prints, per joint and grasp,
/// the time from the finger's contact (the controller's release) until the control error
/// (100 ms mean) stays within 0.05 until the grasp's release; and per grasp, over the last
/// second of the hold and averaged over the joints, the bias |mean control error| that an
/// I part removes and the ripple (standard deviation of the 100 ms mean) that it may add.
fn repeated(ctl: &mut dyn Controller, hand: &mut Hand, n: usize, name: &str) -> Result<(Run, Settling), String> {
    let t = timing("cylinder")?;
    let mut sc = Scenario::held_repeated("cylinder", n, t);
    sc.effort_targets = targets(None)?;
    let run = episode::run(ctl, hand, &sc)?;
    say!("{name}");
    let (mut bias, mut ripple) = (vec![0.0; n], vec![0.0; n]);
    let joints = sc.effort_targets.len() as f64;
    let mut settling = Vec::new();
    for (j, target) in &sc.effort_targets {
        let k = run.joint(j).ok_or("joint")?;
        let err: Vec<f64> =
            report::moving_mean(&run.samples.iter().map(|s| target - s.effort[k]).collect::<Vec<_>>(), 100);
        let contact = released(&run, j)?;
        let mut times = Vec::new();
        for g in 0..n {
            let start = step(g as f64 * t.every());
            let end = step(g as f64 * t.every() + t.release());
            let last = &err[end.saturating_sub(1000).max(start)..end];
            let mean = last.iter().sum::<f64>() / last.len() as f64;
            bias[g] += mean.abs() / joints;
            ripple[g] += (last.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / last.len() as f64).sqrt() / joints;
            times.push(
                report::first_above(&contact[..end], start, 0.5)
                    .and_then(|c| report::settles(&err, c, end, 0.05, SETTLED).map(|s| (s - c) as f64 * DT)),
            );
        }
        say!("  {:<34} {}", j.trim_start_matches("Right_Hand_"), cells(&times));
        settling.push(times);
    }
    let median: Vec<Option<f64>> = (0..n).map(|g| median(settling.iter().filter_map(|s| s[g]))).collect();
    let settled: Vec<String> = (0..n).map(|g| settling.iter().filter(|s| s[g].is_some()).count().to_string()).collect();
    say!("  {:<34} {}", "median of the settled joints", cells(&median));
    say!("  {:<34} {}", "joints settled", settled.join(" "));
    let fmt = |xs: &[f64]| xs.iter().map(|e| format!("{e:.3}")).collect::<Vec<_>>().join(" ");
    say!("  last second of each hold, grasps 1-{n}: bias {} | ripple {}", fmt(&bias), fmt(&ripple));
    Ok((run, settling))
}

/// Settling time (s) per joint and grasp; None where the error did not stay within 0.05.
type Settling = Vec<Vec<Option<f64>>>;

fn cells(times: &[Option<f64>]) -> String {
    times.iter().map(|s| s.map_or(format!("{:>5}", "-"), |s| format!("{s:>5.2}"))).collect::<Vec<_>>().join(" ")
}

fn median(xs: impl Iterator<Item = f64>) -> Option<f64> {
    let mut v: Vec<f64> = xs.collect();
    v.sort_by(f64::total_cmp);
    (!v.is_empty()).then(|| if v.len() % 2 == 1 { v[v.len() / 2] } else { (v[v.len() / 2 - 1] + v[v.len() / 2]) / 2.0 })
}

fn draw(run: &Run, targets: &[(String, f64)], path: &Path) -> Result<(), String> {
    let names: Vec<String> = targets.iter().map(|t| t.0.clone()).collect();
    let values: Vec<f64> = targets.iter().map(|t| t.1).collect();
    plot::draw(&plot::grasp_panels(run, &names, &values), DT, path)
}

/// The hold's table for one object; returns how many joints in contact held within ±0.5
/// for ≥ 95 % of the hold, and how many joints there are.
fn hold_table(
    run: &Run,
    targets: &[(String, f64)],
    object: &str,
    grasp: &str,
    t: Timing,
) -> Result<(usize, usize), String> {
    let end = step(t.release());
    let mut held = 0;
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
        held += usize::from(inside >= 0.95);
    }
    Ok((held, targets.len()))
}
