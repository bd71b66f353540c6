//! Inverse kinematics for pointing: joint angles whose ray passes through a target,
//! closest to a reference pose (three joints, two constraints: one redundant degree of
//! freedom, which the reference settles), within the joint limits.
//!
//! Minimised by L-BFGS (argmin, through the compiler's training wrapper) on the squared
//! distance of the target from the ray, plus a small pull towards the reference and a
//! stiff penalty outside the limits; the gradient is the chain's analytic Jacobian.

use crate::arm::Arm;
use nalgebra::Point3;
use snnc::train::optimise::{minimise, Loss};
use std::fmt;

/// Weight of the pull towards the reference (m² per rad²): 1 rad away costs as much as
/// missing by 1 mm, so it decides only along the redundant direction and moves the
/// solution off the target by micrometres.
const PULL: f64 = 1e-6;
/// Weight of the limit penalty (m² per rad² past a limit).
const LIMITS: f64 = 1e3;
/// A solution must pass within this of the target (m).
const TOLERANCE: f64 = 1e-5;

#[derive(Debug, Clone, PartialEq)]
pub enum IkError {
    /// No pose within the limits points there; the closest miss (m).
    Unreachable { miss: f64 },
}

impl fmt::Display for IkError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IkError::Unreachable { miss } => {
                write!(f, "no pose within the joint limits points there (closest miss {:.1} mm)", miss * 1e3)
            }
        }
    }
}

impl std::error::Error for IkError {}

struct Pointing<'a> {
    arm: &'a Arm,
    target: Point3<f64>,
    reference: &'a [f64],
}

impl Pointing<'_> {
    /// Squared distance of the target from the ray (from the tip when it is behind the
    /// finger: continuous, with a continuous gradient) and its gradient.
    fn miss(&self, q: &[f64]) -> (f64, Vec<f64>) {
        let j = self.arm.jacobian(q);
        let w = self.target - j.ray.tip;
        let along = w.dot(&j.ray.direction);
        let ahead = along > 0.0;
        let value = w.norm_squared() - if ahead { along * along } else { 0.0 };
        let grad = (0..q.len())
            .map(|i| {
                let dw = -j.d_tip[i];
                let mut g = 2.0 * w.dot(&dw);
                if ahead {
                    g -= 2.0 * along * (dw.dot(&j.ray.direction) + w.dot(&j.d_direction[i]));
                }
                g
            })
            .collect();
        (value, grad)
    }
}

impl Loss for Pointing<'_> {
    fn eval(&self, q: &[f64]) -> (f64, Vec<f64>) {
        let (mut value, mut grad) = self.miss(q);
        for (i, (joint, (&x, &r))) in self.arm.joints.iter().zip(q.iter().zip(self.reference)).enumerate() {
            value += PULL * (x - r) * (x - r);
            grad[i] += 2.0 * PULL * (x - r);
            let past = (x - joint.max).max(0.0) - (joint.min - x).max(0.0);
            value += LIMITS * past * past;
            grad[i] += 2.0 * LIMITS * past;
        }
        (value, grad)
    }
}

/// Joint angles that point the finger at `target`, starting from and closest to
/// `reference` (which need not point anywhere: the start pose, say).
pub fn point_at(arm: &Arm, target: &Point3<f64>, reference: &[f64]) -> Result<Vec<f64>, IkError> {
    let problem = Pointing { arm, target: *target, reference };
    let (q, _) = minimise(&problem, arm.clamp(reference), 500);
    // A second run from there: L-BFGS' memory of the far-away start no longer steers it.
    let (q, _) = minimise(&problem, arm.clamp(&q), 500);
    let q = arm.clamp(&q);
    let miss = problem.miss(&q).0.max(0.0).sqrt();
    let ray = arm.ray(&q);
    let on_board = arm.board.error(&ray, target).is_some_and(|e| e < TOLERANCE);
    if miss > TOLERANCE || !on_board {
        return Err(IkError::Unreachable { miss });
    }
    Ok(q)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_at_every_target_of_the_working_space_within_the_limits() {
        let arm = Arm::shipped().unwrap();
        let base = point_at(&arm, &arm.board.centre, &arm.start()).unwrap();
        for k in 0..25 {
            let (x, y) = ((k % 5) as f64 * 0.5 - 1.0, (k / 5) as f64 * 0.5 - 1.0);
            let target = arm.board.point(x, y);
            let q = point_at(&arm, &target, &base).unwrap_or_else(|e| panic!("({x}, {y}): {e}"));
            assert!(arm.within_limits(&q));
            let e = arm.board.error(&arm.ray(&q), &target).unwrap();
            assert!(e < 1e-5, "({x}, {y}): {e} m");
        }
    }

    #[test]
    fn stays_close_to_the_reference_along_the_redundant_direction() {
        let arm = Arm::shipped().unwrap();
        let base = point_at(&arm, &arm.board.centre, &arm.start()).unwrap();
        // Pointing at the same target again from its own solution does not move.
        let again = point_at(&arm, &arm.board.centre, &base).unwrap();
        let moved: f64 = again.iter().zip(&base).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(moved < 1e-3, "{moved} rad");
        // A small correction is a small joint change.
        let q = point_at(&arm, &arm.board.point(0.1, 0.0), &base).unwrap();
        let change: f64 = q.iter().zip(&base).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(change < 0.1, "{change} rad for 2.5 cm");
    }

    #[test]
    fn a_target_out_of_reach_is_an_error_not_a_pose() {
        let arm = Arm::shipped().unwrap();
        // 10 m to the left: the shoulder roll cannot swing the arm that far across.
        let e = point_at(&arm, &arm.board.point(-40.0, 0.0), &arm.start()).unwrap_err();
        assert!(matches!(e, IkError::Unreachable { .. }), "{e}");
    }
}
