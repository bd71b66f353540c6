//! Pointing motions in closed loop and how they are judged (seed 002 Sec. 3): a
//! controller's joint command each step, the servos following it, and the outcome: the
//! pointing error on the board, the motion time and whether the command stands still at
//! the end. Also the experiments' target sets (Fig. 7) and what combining the
//! demonstrations exactly would give, the method's own error before any spike.

use crate::demos::Demonstrations;
use crate::table::RobotPrimitive;
use crate::{Arm, Servos};

/// One closed-loop run: per step the command and the joint angles.
#[derive(Debug, Clone, Default)]
pub struct Motion {
    pub command: Vec<Vec<f64>>,
    pub q: Vec<Vec<f64>>,
}

/// What one motion gave.
#[derive(Debug, Clone, Copy)]
pub struct Outcome {
    /// Pointing error (m); `None`: not pointing at the board.
    pub error: Option<f64>,
    /// From the command's first change to its last (s).
    pub time: f64,
    /// How far any joint's command moved over the last second (rad).
    pub still: f64,
}

/// Run `steps` steps of `dt`: `command(k)` is the controller's joint command at step `k`
/// (the arm's joints in order), which the servos then follow for one step.
pub fn run(arm: &Arm, steps: usize, dt: f64, mut command: impl FnMut(usize) -> Vec<f64>) -> Motion {
    let mut servos = Servos::new(arm);
    let mut m = Motion { command: Vec::with_capacity(steps), q: Vec::with_capacity(steps) };
    for k in 0..steps {
        let c = command(k);
        servos.step(&c, dt);
        m.command.push(c);
        m.q.push(servos.q.clone());
    }
    m
}

impl Motion {
    /// The outcome against `target` (board coordinates).
    pub fn outcome(&self, arm: &Arm, target: [f64; 2], dt: f64) -> Outcome {
        let steps = self.command.len();
        let moved: Vec<usize> = (1..steps).filter(|&k| self.command[k] != self.command[k - 1]).collect();
        let (start, end) = (moved.first().copied().unwrap_or(0), moved.last().copied().unwrap_or(0));
        let from = steps.saturating_sub((1.0 / dt).round() as usize);
        let still = (from..steps)
            .flat_map(|k| self.command[k].iter().zip(&self.command[from]).map(|(a, b)| (a - b).abs()))
            .fold(0.0, f64::max);
        let error = self.q.last().and_then(|q| arm.board.error(&arm.ray(q), &arm.board.point(target[0], target[1])));
        Outcome { error, time: (end - start) as f64 * dt, still }
    }
}

/// How much a correction is needed for `target`: the target's projection on the
/// correction's board point, within 0..1 (the model's `need`).
pub fn need(p: &RobotPrimitive, target: [f64; 2]) -> f64 {
    (p.target[0] * target[0] + p.target[1] * target[1]).clamp(0.0, 1.0)
}

/// The error (m) of combining the demonstrations exactly, as the network combines its
/// primitives: the base plus each correction by its [`need`]. What the method itself
/// leaves, before any spike is counted.
pub fn combined(arm: &Arm, demos: &Demonstrations, target: [f64; 2]) -> Option<f64> {
    let base = &demos.goals[demos.base];
    let mut q = base.clone();
    for (k, p) in arm.primitives.iter().enumerate().filter(|&(k, _)| k != demos.base) {
        let share = need(p, target);
        q.iter_mut().zip(&demos.goals[k]).zip(base).for_each(|((q, g), b)| *q += share * (g - b));
    }
    arm.board.error(&arm.ray(&q), &arm.board.point(target[0], target[1]))
}

/// Which of seed 002's experiments a target set is (Fig. 7's colours).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Set {
    /// The base and the full corrections (red, Fig. 9).
    Learned,
    /// One partially disinhibited correction (black, Fig. 10).
    Partial,
    /// Two corrections inside the circle (green, Fig. 11).
    Pairs,
    /// The upper-right point with both corrections full (Sec. 3.4: 14 mm).
    Corner,
    /// Outside the circle (yellow): reported only.
    Outside,
}

impl Set {
    pub fn title(self) -> &'static str {
        match self {
            Set::Learned => "red: base and full corrections (Fig. 9)",
            Set::Partial => "black: one partial correction (Fig. 10)",
            Set::Pairs => "green: two corrections inside the circle (Fig. 11)",
            Set::Corner => "upper right, both corrections full (paper: 14 mm, own errors 12 mm)",
            Set::Outside => "yellow: outside the circle (reported only)",
        }
    }

    /// Inside the circle of the correction points: what the accuracy targets cover.
    pub fn inside(self) -> bool {
        matches!(self, Set::Learned | Set::Partial | Set::Pairs)
    }
}

/// Seed 002's targets, set by set (22 inside the circle).
pub fn experiments() -> Vec<(Set, Vec<[f64; 2]>)> {
    let h = std::f64::consts::FRAC_1_SQRT_2;
    vec![
        (Set::Learned, vec![[0.0, 0.0], [1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]]),
        (
            Set::Partial,
            vec![
                [0.5, 0.0],
                [-0.5, 0.0],
                [0.0, 0.5],
                [0.0, -0.5],
                [0.25, 0.0],
                [-0.75, 0.0],
                [0.0, 0.75],
                [0.0, -0.25],
            ],
        ),
        (
            Set::Pairs,
            vec![[0.5, 0.5], [-0.5, 0.5], [0.5, -0.5], [-0.5, -0.5], [h, h], [-h, h], [h, -h], [-h, -h], [0.3, 0.6]],
        ),
        (Set::Corner, vec![[1.0, 1.0]]),
        (Set::Outside, vec![[1.5, 0.0], [0.0, 1.5], [1.2, -0.8]]),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_demonstrations_combined_reach_the_learned_points_exactly() {
        let arm = Arm::shipped().unwrap();
        let d = crate::demos::demonstrate(&arm, 10.0).unwrap();
        for p in &arm.primitives {
            assert!(combined(&arm, &d, p.target).unwrap() < 1e-5, "{}", p.name);
        }
        // Between them the joint-space combination is not the board's: some error is left.
        let mid = combined(&arm, &d, [0.5, 0.5]).unwrap();
        assert!(mid > 1e-3 && mid < 0.05, "{mid} m");
        let n = experiments().iter().filter(|(s, _)| s.inside()).map(|(_, t)| t.len()).sum::<usize>();
        assert_eq!(n, 22);
    }

    #[test]
    fn a_held_command_is_still_and_the_motion_time_spans_its_changes() {
        let arm = Arm::shipped().unwrap();
        let start = arm.start();
        let m = run(&arm, 3000, 0.001, |k| {
            let s = (k as f64 / 1000.0).clamp(0.0, 1.0);
            start.iter().map(|q| q + 0.1 * s).collect()
        });
        let o = m.outcome(&arm, [0.0, 0.0], 0.001);
        assert!((o.time - 0.999).abs() < 1e-9, "{}", o.time);
        assert_eq!(o.still, 0.0);
        assert!((m.q[2999][0] - start[0] - 0.1).abs() < 1e-3, "the servos arrive: {:?}", m.q[2999]);
    }
}
