//! Adding a grasp affordance is a table edit (seed 001's hand primitives are table rows):
//! copy the shipped soft-grasping model and its tables, add a "tripod" row to
//! affordances.toml, rebuild the model without touching any .snn file, and close the
//! simulated hand with the new grasp: every joint must come to its table value.

use svh_sim::episode::Timing;
use svh_sim::reference::{copy_tree, SimController};
use svh_sim::{episode, Hand, Scenario};

use snnc_tests::workspace;

const TRIPOD: &str = r#"
[[affordances]]
name = "tripod"
period = 8.0
min = { thumb = 0.0, thumb_opposition = 0.6, index = 0.0, middle = 0.0, ring = 0.0, pinky = 0.0, finger_spread = 0.2 }
max = { thumb = 0.5, thumb_opposition = 0.6, index = 0.7, middle = 0.7, ring = 0.0, pinky = 0.0, finger_spread = 0.2 }
"#;

/// eq. (1) and (2): the joint value at the closed activation `a` of its finger primitive.
fn final_value(lo: f64, hi: f64, a: f64) -> f64 {
    lo + ((a * std::f64::consts::PI - std::f64::consts::FRAC_PI_2).sin() / 2.0 + 0.5) * (hi - lo)
}

#[test]
fn a_new_affordance_row_is_a_new_grasp() {
    let dir = snnc_tests::temp_dir("tripod");
    let models = dir.path().join("models");
    copy_tree(&workspace().join("models/tables"), &models.join("tables")).unwrap();
    std::fs::copy(workspace().join("models/softgrasp.snn"), models.join("softgrasp.snn")).unwrap();
    let table = models.join("tables/affordances.toml");
    let mut text = std::fs::read_to_string(&table).unwrap();
    text += TRIPOD;
    std::fs::write(&table, text).unwrap();

    let loaded = snnc::Compiler::new().load(&models.join("softgrasp.snn")).unwrap();
    let mut ctl = SimController::new(&loaded).unwrap();
    let mut hand = Hand::from_tables(&models.join("tables"), "schunk_svh.toml", None, 1).unwrap();
    // Held 1 s at the top of the cycle (u = 1 at 0.1 s + T/2 = 4.1 s), measured over the
    // last half second of the hold.
    let timing = Timing { period: 8.0, hold: 1.0 };
    let mut scenario = Scenario::held("tripod", timing);
    scenario.duration = timing.release();
    let run = episode::run(&mut ctl, &mut hand, &scenario).unwrap();

    let want = [
        ("Right_Hand_Thumb_Flexion", final_value(0.1, 0.9, 0.5)),
        ("Right_Hand_Thumb_Opposition", final_value(0.25, 0.9, 0.6)),
        ("Right_Hand_Index_Finger_Distal", final_value(0.1, 1.33, 0.7)),
        ("Right_Hand_Index_Finger_Proximal", final_value(0.1, 0.8, 0.7)),
        ("Right_Hand_Middle_Finger_Distal", final_value(0.1, 1.33, 0.7)),
        ("Right_Hand_Middle_Finger_Proximal", final_value(0.1, 0.8, 0.7)),
        ("Right_Hand_Ring_Finger", final_value(0.1, 0.9, 0.0)),
        ("Right_Hand_Pinky", final_value(0.1, 0.9, 0.0)),
        ("Right_Hand_Finger_Spread", final_value(0.2, 0.5, 0.2)),
    ];
    let window = &run.samples[4600..5100];
    let mut report = String::new();
    let mut worst: f64 = 0.0;
    for (j, v) in want {
        let k = run.joint(j).unwrap();
        let got = window.iter().map(|s| s.position[k]).sum::<f64>() / window.len() as f64;
        worst = worst.max((got - v).abs());
        report += &format!("\n  {j}: {got:.3} (table {v:.3})");
    }
    drop(dir);
    // The shipped grasps close to within 0.016-0.028 rad of their table values (worst
    // joint after a 5 s hold, docs/softgrasp.md). The tripod's activations of 0.5-0.7 sit
    // where eq. (1) is steep, so the finger primitives' tracking error of a few
    // hundredths shows at 1.3x: measured 0.084 rad (index distal) after 1 s.
    assert!(worst < 0.1, "tripod closes off its table values by {worst:.3} rad:{report}");
    // And the grasp is the tripod's, not another one's: the ring finger stays open while
    // the index closes.
    let (ring, index) =
        (run.joint("Right_Hand_Ring_Finger").unwrap(), run.joint("Right_Hand_Index_Finger_Distal").unwrap());
    assert!(window[0].position[index] > 0.6 && window[0].position[ring] < 0.2, "{report}");
}
