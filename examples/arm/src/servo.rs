//! The arm's joint position servos: what a joint trajectory controller does with the
//! network's command, a first-order approach to the commanded angle, at most the joint's
//! speed, never past its limits. Deterministic.

use crate::arm::Arm;

#[derive(Debug, Clone)]
pub struct Servos<'a> {
    arm: &'a Arm,
    /// Joint angles (rad).
    pub q: Vec<f64>,
}

impl<'a> Servos<'a> {
    /// At the arm's start pose.
    pub fn new(arm: &'a Arm) -> Servos<'a> {
        Servos { arm, q: arm.start() }
    }

    /// Follow `command` for `dt` seconds. A joint without a command (fewer values, or
    /// a non-finite one) holds its angle.
    pub fn step(&mut self, command: &[f64], dt: f64) {
        for (i, (q, j)) in self.q.iter_mut().zip(&self.arm.joints).enumerate() {
            let Some(&c) = command.get(i).filter(|c| c.is_finite()) else { continue };
            let target = c.clamp(j.min, j.max);
            // Exact for the first-order lag; the speed limit caps it.
            let approach = if j.time_constant > 0.0 { -(-dt / j.time_constant).exp_m1() } else { 1.0 };
            let dq = ((target - *q) * approach).clamp(-j.max_velocity * dt, j.max_velocity * dt);
            *q = (*q + dq).clamp(j.min, j.max);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reaches_the_command_at_most_at_the_joints_speed_and_never_past_a_limit() {
        let arm = Arm::shipped().unwrap();
        let mut s = Servos::new(&arm);
        let start = s.q.clone();
        let command = [-1.0, 0.5, 10.0];
        s.step(&command, 0.1);
        for (i, j) in arm.joints.iter().enumerate() {
            assert!((s.q[i] - start[i]).abs() <= j.max_velocity * 0.1 + 1e-12, "joint {i}");
        }
        for _ in 0..1000 {
            s.step(&command, 0.01);
        }
        assert!((s.q[0] + 1.0).abs() < 1e-9 && (s.q[1] - 0.5).abs() < 1e-9, "{:?}", s.q);
        assert!((s.q[2] - arm.joints[2].max).abs() < 1e-9 && s.q[2] <= arm.joints[2].max, "held at the elbow's limit");
        let held = s.q.clone();
        s.step(&[f64::NAN, 0.5], 0.01);
        assert_eq!(s.q, held, "NaN and missing commands hold");
    }
}
