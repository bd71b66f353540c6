//! The demonstrated motions of seed 002 (Sec. 3.1): a base motion from the start pose to
//! pointing at the board's centre, and four adaptations of it towards the correction
//! targets right, left, up and down. The paper created them by hand on the robot; here
//! they come from inverse kinematics of the simulated arm (each adaptation closest to the
//! base pose), with a minimum-jerk time course over the motion. They are the data the
//! motor primitives are trained to reproduce: the base primitive the base motion, each
//! correction primitive its adaptation minus the base. The primitives, their board
//! targets and their order are the robot table's (`[[primitives]]`).

use crate::arm::Arm;
use crate::ik::{self, IkError};
use std::io::{self, Write};

/// The shipped dataset's motion time (s; "a complete pointing motion takes about 10 s",
/// Sec. 3.3) and sample spacing (s).
pub const TIME: f64 = 10.0;
pub const EVERY: f64 = 0.01;

#[derive(Debug, Clone)]
pub struct Demonstrations {
    pub start: Vec<f64>,
    /// Final pose of each primitive's motion, in [`Arm::primitives`]' order, and which
    /// is the base.
    pub goals: Vec<Vec<f64>>,
    pub base: usize,
    /// Duration of a motion (s).
    pub time: f64,
}

/// Minimum-jerk progress from 0 to 1 over `s` in [0, 1] (zero velocity and acceleration
/// at both ends).
pub fn min_jerk(s: f64) -> f64 {
    let s = s.clamp(0.0, 1.0);
    s * s * s * (10.0 + s * (-15.0 + 6.0 * s))
}

/// The demonstrations for `arm`, each lasting `time` seconds.
pub fn demonstrate(arm: &Arm, time: f64) -> Result<Demonstrations, (String, IkError)> {
    let start = arm.start();
    let point = |k: usize| arm.board.point(arm.primitives[k].target[0], arm.primitives[k].target[1]);
    let fail = |k: usize| move |e| (arm.primitives[k].name.clone(), e);
    let base = ik::point_at(arm, &point(arm.base), &start).map_err(fail(arm.base))?;
    let goals = (0..arm.primitives.len())
        .map(|k| if k == arm.base { Ok(base.clone()) } else { ik::point_at(arm, &point(k), &base).map_err(fail(k)) })
        .collect::<Result<_, _>>()?;
    Ok(Demonstrations { start, goals, base: arm.base, time })
}

impl Demonstrations {
    /// Joint angles of primitive `k`'s demonstrated motion at `t`: the base motion from
    /// the start pose, or the base motion plus the adaptation to the correction's pose.
    pub fn at(&self, k: usize, t: f64) -> Vec<f64> {
        let s = min_jerk(t / self.time);
        let base = &self.goals[self.base];
        (0..self.start.len())
            .map(|j| self.start[j] + s * (base[j] - self.start[j]) + s * (self.goals[k][j] - base[j]))
            .collect()
    }

    /// What primitive `k` is trained to produce at `t`: the base motion's angles, a
    /// correction's difference from the base motion.
    pub fn taught(&self, k: usize, t: f64) -> Vec<f64> {
        let own = self.at(k, t);
        if k == self.base {
            return own;
        }
        own.iter().zip(self.at(self.base, t)).map(|(a, b)| a - b).collect()
    }

    /// The dataset: `t` (s) every `every` seconds from 0 to the motion's end, and
    /// `demo[i]`, i = k · joints + j, what primitive `k` is taught for joint `j` (rad;
    /// [`Demonstrations::taught`]), primitives and joints in the robot table's order.
    pub fn write_csv(&self, out: &mut impl Write, every: f64) -> io::Result<()> {
        let joints = self.start.len();
        let mut header = vec!["t".to_string()];
        header.extend((0..self.goals.len() * joints).map(|i| format!("demo[{i}]")));
        writeln!(out, "{}", header.join(","))?;
        let rows = (self.time / every).round() as usize;
        for r in 0..=rows {
            let t = r as f64 * every;
            let mut row = vec![format!("{t:.3}")];
            for k in 0..self.goals.len() {
                row.extend(self.taught(k, t).iter().map(|v| format!("{v:.9}")));
            }
            writeln!(out, "{}", row.join(","))?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_demonstration_ends_pointing_at_its_target_and_starts_at_rest() {
        let arm = Arm::shipped().unwrap();
        let d = demonstrate(&arm, 10.0).unwrap();
        for (k, p) in arm.primitives.iter().enumerate() {
            let name = &p.name;
            assert_eq!(d.at(k, 0.0), arm.start(), "{name}");
            let end = d.at(k, 10.0);
            let e = arm.board.error(&arm.ray(&end), &arm.board.point(p.target[0], p.target[1])).unwrap();
            assert!(e < 1e-5, "{name}: {e} m");
            assert!(arm.within_limits(&end), "{name}");
        }
        assert!((min_jerk(0.5) - 0.5).abs() < 1e-15 && min_jerk(-1.0) == 0.0 && min_jerk(2.0) == 1.0);
    }

    /// `models/data/pointing_demos.csv` is what the tables give: regenerate it with
    /// `cargo run --release -p snnc-examples --example pointing_demos` after a table edit.
    #[test]
    fn the_shipped_dataset_is_fresh() {
        let arm = Arm::shipped().unwrap();
        let mut fresh = Vec::new();
        demonstrate(&arm, TIME).unwrap().write_csv(&mut fresh, EVERY).unwrap();
        let path = crate::table::tables_dir().join("../data/pointing_demos.csv");
        let shipped = std::fs::read_to_string(&path).unwrap();
        let fresh = String::from_utf8(fresh).unwrap();
        let (a, b): (Vec<&str>, Vec<&str>) = (shipped.lines().collect(), fresh.lines().collect());
        assert_eq!(a.len(), b.len(), "{}: stale (rows)", path.display());
        assert_eq!(a[0], b[0], "header");
        for (i, (x, y)) in a.iter().zip(&b).enumerate().skip(1) {
            for (u, v) in x.split(',').zip(y.split(',')) {
                let (u, v): (f64, f64) = (u.parse().unwrap(), v.parse().unwrap());
                assert!((u - v).abs() < 1e-7, "{}: stale at row {i}: {u} vs {v}", path.display());
            }
        }
    }
}
