//! The simulated hand: one position servo per actuated joint as the SVH driver runs it
//! (set-point ramp limited in speed, PD on position whose current is clipped at the
//! joint's limit), joint mechanics (inertia, viscous and Coulomb friction, end stops),
//! fingers as planar chains whose passive joints are coupled to the actuated ones, and
//! contact with an object. Reports what the driver reports: position and an effort
//! derived from the motor current, with measurement noise. Deterministic for a seed.

use crate::contact::Contact;
use crate::table::{Object, RobotTable, Servo, SimTable, TableError};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use std::path::Path;

/// One actuated joint.
#[derive(Debug, Clone)]
pub struct Joint {
    pub name: String,
    pub servo: Servo,
    /// Current limit (effort units): the driver's effort limit.
    pub limit: f64,
    pub lower: f64,
    pub upper: f64,
    /// Fastest set-point motion (rad/s), the driver's ramp.
    pub max_velocity: f64,
    // State.
    pub q: f64,
    pub qd: f64,
    /// The ramped set-point.
    pub w: f64,
    /// The clipped current (effort units) of the last sub-step.
    pub current: f64,
    /// Did the driver clip the current in the last control step?
    pub clipped: bool,
}

/// A finger: a planar chain; link `k` bends by `ratio · q[joint] + offset`.
#[derive(Debug, Clone)]
pub struct FingerChain {
    pub name: String,
    pub links: Vec<(f64, usize, f64, f64)>, // (length, joint index, ratio, offset)
}

pub struct Hand {
    pub joints: Vec<Joint>,
    pub fingers: Vec<FingerChain>,
    pub contact: Option<Contact>,
    /// Contact load per actuated joint (N·m), refilled every sub-step.
    load: Vec<f64>,
    effort_per_nm: f64,
    substeps: usize,
    noise: Option<Normal<f64>>,
    rng: ChaCha8Rng,
}

/// What the driver publishes after a step.
#[derive(Debug, Clone, PartialEq)]
pub struct Feedback {
    pub position: Vec<f64>,
    pub effort: Vec<f64>,
}

impl Hand {
    /// The hand described by the robot table (names, effort limits) and the simulation
    /// table, holding `object` (or nothing), with measurement noise from `seed`.
    pub fn new(robot: &RobotTable, sim: &SimTable, object: Option<&Object>, seed: u64) -> Result<Hand, String> {
        let mut joints = Vec::new();
        for r in &robot.joints {
            let s = sim.joints.iter().find(|j| j.name == r.name).ok_or_else(|| {
                format!("joint `{}` of robot `{}` has no row in the simulation table", r.name, robot.name)
            })?;
            let d = sim.servo;
            let servo = Servo {
                kp: s.kp.unwrap_or(d.kp),
                kd: s.kd.unwrap_or(d.kd),
                inertia: s.inertia.unwrap_or(d.inertia),
                viscous: s.viscous.unwrap_or(d.viscous),
                coulomb: s.coulomb.unwrap_or(d.coulomb),
                current_limit: d.current_limit,
            };
            if !(servo.kp > 0.0 && servo.inertia > 0.0 && r.lower < r.upper && s.max_velocity > 0.0) {
                return Err(format!("joint `{}`: need kp > 0, inertia > 0, lower < upper, max_velocity > 0", r.name));
            }
            joints.push(Joint {
                name: r.name.clone(),
                servo,
                limit: r.effort_limit.unwrap_or(d.current_limit),
                lower: r.lower,
                upper: r.upper,
                max_velocity: s.max_velocity,
                q: r.lower,
                qd: 0.0,
                w: r.lower,
                current: 0.0,
                clipped: false,
            });
        }
        let mut fingers = Vec::new();
        for f in &sim.fingers {
            let mut links = Vec::new();
            for l in &f.links {
                let j = joints
                    .iter()
                    .position(|j| j.name == l.joint)
                    .ok_or_else(|| format!("finger `{}`: link joint `{}` is not a robot joint", f.name, l.joint))?;
                if l.length.is_nan() || l.length <= 0.0 {
                    return Err(format!("finger `{}`: link lengths must be positive", f.name));
                }
                links.push((l.length, j, l.ratio, l.offset));
            }
            fingers.push(FingerChain { name: f.name.clone(), links });
        }
        if sim.substeps == 0 || sim.effort_per_newton_metre.is_nan() || sim.effort_per_newton_metre <= 0.0 {
            return Err("substeps and effort_per_newton_metre must be positive".into());
        }
        let contact = match object {
            Some(o) => Some(Contact::new(o, &fingers)?),
            None => None,
        };
        let noise = match sim.effort_noise {
            s if s > 0.0 => Some(Normal::new(0.0, s).map_err(|e| e.to_string())?),
            _ => None,
        };
        Ok(Hand {
            load: vec![0.0; joints.len()],
            joints,
            fingers,
            contact,
            effort_per_nm: sim.effort_per_newton_metre,
            substeps: sim.substeps,
            noise,
            rng: ChaCha8Rng::seed_from_u64(seed),
        })
    }

    /// The shipped SVH (`models/tables/`), holding the named object (`None`: free motion).
    pub fn svh(object: Option<&str>, seed: u64) -> Result<Hand, TableError> {
        Hand::from_tables(&crate::table::tables_dir(), "schunk_svh.toml", object, seed)
    }

    /// The hand of `dir/<robot>` with `dir/svh_sim.toml` and `dir/objects.toml`.
    pub fn from_tables(dir: &Path, robot: &str, object: Option<&str>, seed: u64) -> Result<Hand, TableError> {
        let robot_path = dir.join(robot);
        let robot: RobotTable = crate::table::read(&robot_path)?;
        let sim_path = dir.join("svh_sim.toml");
        let sim: SimTable = crate::table::read(&sim_path)?;
        let obj = match object {
            None => None,
            Some(name) => {
                let p = dir.join("objects.toml");
                let t: crate::table::ObjectTable = crate::table::read(&p)?;
                let o = t.get(name).cloned().ok_or_else(|| {
                    TableError::new(&p, format!("no object `{name}`; the table has {}", t.names().join(", ")))
                })?;
                Some(o)
            }
        };
        Hand::new(&robot, &sim, obj.as_ref(), seed).map_err(|m| TableError::new(&sim_path, m))
    }

    pub fn names(&self) -> Vec<String> {
        self.joints.iter().map(|j| j.name.clone()).collect()
    }

    /// Advance `dt` seconds with position commands `command` (hand joint order). Non-finite
    /// commands are ignored (the driver keeps its last set-point).
    pub fn step(&mut self, command: &[f64], dt: f64) {
        let h = dt / self.substeps as f64;
        for j in &mut self.joints {
            j.clipped = false;
        }
        for _ in 0..self.substeps {
            self.load.fill(0.0);
            if let Some(c) = &mut self.contact {
                c.torques(&self.fingers, &self.joints, h, &mut self.load);
            }
            for (k, j) in self.joints.iter_mut().enumerate() {
                let target = match command.get(k) {
                    Some(c) if c.is_finite() => c.clamp(j.lower, j.upper),
                    _ => j.w,
                };
                let dw = j.max_velocity * h;
                j.w += (target - j.w).clamp(-dw, dw);
                let demand = j.servo.kp * (j.w - j.q) - j.servo.kd * j.qd;
                j.current = demand.clamp(-j.limit, j.limit);
                j.clipped |= demand.abs() > j.limit;
                // Coulomb friction as a smooth sign (stiction is not modelled).
                let friction = j.servo.viscous * j.qd + j.servo.coulomb * (j.qd / 0.02).tanh();
                let load = self.load[k] * self.effort_per_nm;
                let qdd = (j.current - friction - load) / j.servo.inertia;
                j.qd += qdd * h;
                j.q += j.qd * h;
                if j.q < j.lower {
                    j.q = j.lower;
                    j.qd = j.qd.max(0.0);
                } else if j.q > j.upper {
                    j.q = j.upper;
                    j.qd = j.qd.min(0.0);
                }
            }
        }
    }

    /// Positions and efforts as the driver reports them.
    pub fn feedback(&mut self) -> Feedback {
        let position = self.joints.iter().map(|j| j.q).collect();
        let effort = self
            .joints
            .iter()
            .map(|j| j.current + self.noise.as_ref().map_or(0.0, |n| n.sample(&mut self.rng)))
            .collect();
        Feedback { position, effort }
    }

    /// Is the held object crushed (a burst balloon, a dented bottle)?
    pub fn crushed(&self) -> Option<f64> {
        self.contact.as_ref().and_then(|c| c.crushed_at)
    }

    /// Largest contact force (N) on the object so far.
    pub fn peak_force(&self) -> f64 {
        self.contact.as_ref().map_or(0.0, |c| c.peak_force)
    }

    /// Current contact force per finger (N), in `fingers` order.
    pub fn finger_forces(&self) -> Vec<f64> {
        match &self.contact {
            Some(c) => c.finger_force.clone(),
            None => vec![0.0; self.fingers.len()],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn open_command(h: &Hand) -> Vec<f64> {
        h.joints.iter().map(|j| j.lower).collect()
    }

    #[test]
    fn free_joint_reaches_the_command_without_clipping_at_rest() {
        let mut h = Hand::svh(None, 1).unwrap();
        let mut cmd = open_command(&h);
        cmd[2] = 0.8;
        for _ in 0..3000 {
            h.step(&cmd, 1e-3);
        }
        let f = h.feedback();
        assert!((f.position[2] - 0.8).abs() < 0.01, "{}", f.position[2]);
        assert!(f.effort[2].abs() < 1.0, "{}", f.effort[2]);
    }

    #[test]
    fn effort_is_clipped_at_the_driver_limit_against_a_stiff_object() {
        let mut h = Hand::svh(Some("pen"), 1).unwrap();
        let cmd: Vec<f64> = h.joints.iter().map(|j| j.upper).collect();
        for _ in 0..4000 {
            h.step(&cmd, 1e-3);
        }
        for j in &h.joints {
            assert!(j.current.abs() <= j.limit + 1e-12, "{}: {}", j.name, j.current);
        }
        let touching = h.joints.iter().filter(|j| j.current > 0.9 * j.limit).count();
        assert!(touching >= 2, "fingers pressing on the pen: {touching}");
    }

    #[test]
    fn same_seed_same_feedback() {
        let run = |seed| {
            let mut h = Hand::svh(Some("tennis_ball"), seed).unwrap();
            let cmd: Vec<f64> = h.joints.iter().map(|j| j.upper).collect();
            let mut out = Vec::new();
            for _ in 0..500 {
                h.step(&cmd, 1e-3);
                out.push(h.feedback());
            }
            out
        };
        assert_eq!(run(3), run(3));
        assert_ne!(run(3), run(4));
    }

    #[test]
    fn table_errors_are_reported_not_panicked() {
        let dir = std::env::temp_dir().join(format!("svh-hand-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let src = crate::table::tables_dir();
        for f in ["schunk_svh.toml", "objects.toml"] {
            std::fs::copy(src.join(f), dir.join(f)).unwrap();
        }
        let sim = std::fs::read_to_string(src.join("svh_sim.toml")).unwrap();
        std::fs::write(dir.join("svh_sim.toml"), sim.replace("Right_Hand_Pinky\"", "Right_Hand_Pinkie\"")).unwrap();
        let e = Hand::from_tables(&dir, "schunk_svh.toml", None, 0).err().unwrap().to_string();
        assert!(e.contains("Right_Hand_Pinky"), "{e}");
        let e = Hand::from_tables(&src, "schunk_svh.toml", Some("anvil"), 0).err().unwrap().to_string();
        assert!(e.contains("no object `anvil`"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
