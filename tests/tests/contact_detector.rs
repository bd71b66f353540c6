//! The soft-grasping contact detector (`std/contact.snn`, seed 001 Sec. II-D) on the
//! reference simulator with a constant or ramping joint: it must hold a steady contact
//! signal while a still joint presses (a flickering one switched the effort controller on
//! and off during every hold), stay silent below the effort threshold, while the joint
//! moves, and while the hand reopens.

use snnc::sim::Simulator;

/// Contact signal and the speed ensemble's decoded |d theta| (0 exactly when all its
/// neurons are silent, i.e. no motion inhibition) over the second second of a 2 s run,
/// joint index finger distal (effort limit 4.1, threshold 0.25).
struct Trace {
    contact: Vec<f64>,
    speed: Vec<f64>,
}

fn run(position: &str, effort: f64, release: f64) -> Trace {
    let tmp = snnc_tests::temp_dir("contact");
    let dir = tmp.path();
    let model = format!(
        r#"model contact_hold {{ dt = 1 ms, seed = 7 }}
use "std/contact.snn"
node position {{ function = t => {position} }}
node effort {{ function = t => {effort} / 4.1 }}
node release {{ function = t => {release} }}
net c = contact_detector(threshold = 0.25)
position -> c.position
effort -> c.effort
release -> c.release
probe contact = c.contact {{ synapse = 10 ms }}
probe speed = c.speed
"#
    );
    let file = dir.join("contact_hold.snn");
    std::fs::write(&file, model).unwrap();
    let l = snnc::Compiler::new().load(&file).unwrap();
    drop(tmp);
    let m = &l.model;
    let mut sim = Simulator::<f64>::new(m, &l.graph, &l.built);
    for _ in 0..2000 {
        sim.step();
    }
    let probe = |name: &str| {
        let i = m.probes.iter().position(|p| p.name == name).unwrap();
        sim.probe_data(i)[1000..].to_vec()
    };
    Trace { contact: probe("contact"), speed: probe("speed") }
}

fn min(xs: &[f64]) -> f64 {
    xs.iter().copied().fold(f64::INFINITY, f64::min)
}

fn max(xs: &[f64]) -> f64 {
    xs.iter().copied().fold(f64::NEG_INFINITY, f64::max)
}

#[test]
fn a_still_joint_pressing_gives_a_steady_contact() {
    // 1.6 of 4.1 is 0.14 of the limit above threshold: a weak hold (the table's targets
    // give 0.24-0.30).
    let t = run("0.35", 1.6, 0.0);
    assert!(min(&t.contact) > 0.6, "contact dips to {:.3} while the joint presses still", min(&t.contact));
    let mean = t.contact.iter().sum::<f64>() / t.contact.len() as f64;
    assert!(mean > 0.8, "contact only {mean:.3} on average");
    // The deadband is the speed neurons' threshold: a still joint leaves them silent, so
    // motion inhibits nothing (a residue of spiking noise halved the contact signal).
    assert!(t.speed.iter().all(|&v| v == 0.0), "|d theta| of a still joint decodes to {:.4}", max(&t.speed));
}

#[test]
fn no_contact_below_threshold_while_moving_or_reopening() {
    let below = run("0.35", 0.9, 0.0);
    assert!(max(&below.contact) < 0.05, "contact {:.3} below the effort threshold", max(&below.contact));
    // Closing at 0.5 rad/s with the same effort as the held grasp above: the effort
    // comes from the robot's own dynamics, not from an object.
    let moving = run("0.1 + 0.5 * t / 1 s", 1.6, 0.0);
    assert!(max(&moving.contact) < 0.1, "contact {:.3} on a moving joint", max(&moving.contact));
    let reopening = run("0.35", 3.0, 1.0);
    assert!(max(&reopening.contact) < 0.05, "contact {:.3} while the hand reopens", max(&reopening.contact));
}
