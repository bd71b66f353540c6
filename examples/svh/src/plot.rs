//! Plots of a closed-loop run: joint positions and commands, efforts and their targets,
//! contact signals, and the control error, for the effort-controlled joints. Drawn by
//! the compiler's plotter (`snnc_cli::plot::panels`).

use crate::episode::Run;
pub use snnc_cli::plot::{panels as draw, Line, Panel};

/// The standard panels of a grasp: per joint in `joints`, position and command, effort
/// and target, contact, control error (target − effort, filtered as the controller sees it).
pub fn grasp_panels(run: &Run, joints: &[String], targets: &[f64]) -> Vec<Panel> {
    let col = |f: &dyn Fn(&crate::episode::Sample) -> f64| run.samples.iter().map(f).collect::<Vec<f64>>();
    let panel = |title: &str| Panel { title: title.into(), lines: vec![], legend: true };
    let line = |name: String, values: Vec<f64>, secondary| Line { name, values, secondary };
    let mut pos = panel("joint position (solid) and command [rad]");
    let mut eff = panel("effort and target");
    let mut con = panel("contact signal");
    let mut err = panel("control error (target - effort, 100 ms mean)");
    for (j, target) in joints.iter().zip(targets) {
        let Some(k) = run.joint(j) else { continue };
        let short = j.trim_start_matches("Right_Hand_").to_string();
        pos.lines.push(line(short.clone(), col(&|s| s.position[k]), false));
        pos.lines.push(line(format!("{short} cmd"), col(&|s| s.command[k]), true));
        eff.lines.push(line(short.clone(), col(&|s| s.effort[k]), false));
        eff.lines.push(line(format!("{short} target"), vec![*target; run.samples.len()], true));
        if let Some(c) = run.probe(&format!("contact[{j}]")) {
            con.lines.push(line(short.clone(), c, false));
        }
        err.lines.push(line(short, crate::report::moving_mean(&col(&|s| target - s.effort[k]), 100), false));
    }
    vec![pos, eff, con, err]
}
