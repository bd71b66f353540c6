//! The arm: a serial chain of revolute joints from the tables, its forward kinematics
//! (fingertip and pointing ray) and the Jacobian of both.

use crate::board::Board;
use crate::table::{self, RobotPrimitive, RobotTable, SimTable, TableError};
use nalgebra::{Point3, Rotation3, Unit, Vector3};
use std::path::Path;

#[derive(Debug, Clone)]
pub struct Joint {
    pub name: String,
    /// The pose a motion starts from and the limits (rad).
    pub start: f64,
    pub min: f64,
    pub max: f64,
    offset: Vector3<f64>,
    axis: Unit<Vector3<f64>>,
    /// Servo: fastest motion (rad/s) and time constant (s).
    pub max_velocity: f64,
    pub time_constant: f64,
}

#[derive(Debug, Clone)]
pub struct Arm {
    pub name: String,
    pub joints: Vec<Joint>,
    tool: Vector3<f64>,
    pointing: Unit<Vector3<f64>>,
    pub board: Board,
    /// The primitives in the table's order (the dataset's and the model's), and which
    /// one is the base.
    pub primitives: Vec<RobotPrimitive>,
    pub base: usize,
}

/// Where the finger is and where it points, in the shoulder frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ray {
    pub tip: Point3<f64>,
    pub direction: Unit<Vector3<f64>>,
}

/// A ray and its derivatives by each joint angle.
pub struct RayJacobian {
    pub ray: Ray,
    pub d_tip: Vec<Vector3<f64>>,
    pub d_direction: Vec<Vector3<f64>>,
}

impl Arm {
    /// `hollie_arm.toml` and `arm_sim.toml` from `dir`.
    pub fn load(dir: &Path) -> Result<Arm, TableError> {
        let robot_path = dir.join("hollie_arm.toml");
        let sim_path = dir.join("arm_sim.toml");
        Arm::new(&table::read(&robot_path)?, &robot_path, &table::read(&sim_path)?, &sim_path)
    }

    /// The shipped tables (`models/tables`).
    pub fn shipped() -> Result<Arm, TableError> {
        Arm::load(&table::tables_dir())
    }

    /// The arm of a robot table and a simulation table, joints matched by name (the
    /// chain runs in the robot table's order).
    pub fn new(robot: &RobotTable, robot_path: &Path, sim: &SimTable, sim_path: &Path) -> Result<Arm, TableError> {
        if robot.joints.is_empty() {
            return Err(TableError::new(robot_path, "the arm has no joints"));
        }
        let mut joints = Vec::new();
        for r in &robot.joints {
            table::finite(robot_path, &format!("joint `{}`: start, min, max", r.name), &[r.start, r.min, r.max])?;
            if r.min >= r.max || r.start < r.min || r.start > r.max {
                return Err(TableError::new(
                    robot_path,
                    format!(
                        "joint `{}`: needs min < max and start within them (start {}, min {}, max {})",
                        r.name, r.start, r.min, r.max
                    ),
                ));
            }
            let s = sim.joints.iter().find(|s| s.name == r.name).ok_or_else(|| {
                TableError::new(sim_path, format!("no row for joint `{}` of {}", r.name, robot_path.display()))
            })?;
            table::finite(sim_path, &format!("joint `{}`: offset", s.name), &s.offset)?;
            if !(s.max_velocity > 0.0
                && s.max_velocity.is_finite()
                && s.time_constant >= 0.0
                && s.time_constant.is_finite())
            {
                return Err(TableError::new(
                    sim_path,
                    format!("joint `{}`: max_velocity must be > 0 and time_constant >= 0", s.name),
                ));
            }
            let axis = table::direction(sim_path, &format!("joint `{}`: axis", s.name), s.axis)?;
            joints.push(Joint {
                name: r.name.clone(),
                start: r.start,
                min: r.min,
                max: r.max,
                offset: Vector3::from(s.offset),
                axis: Unit::new_unchecked(Vector3::from(axis)),
                max_velocity: s.max_velocity,
                time_constant: s.time_constant,
            });
        }
        if let Some(s) = sim.joints.iter().find(|s| !robot.joints.iter().any(|r| r.name == s.name)) {
            return Err(TableError::new(
                sim_path,
                format!("joint `{}` is not a joint of {}", s.name, robot_path.display()),
            ));
        }
        let bases: Vec<usize> = (0..robot.primitives.len()).filter(|&k| !robot.primitives[k].correction).collect();
        let [base] = bases[..] else {
            return Err(TableError::new(
                robot_path,
                format!("needs one base primitive (`correction = false`), has {}", bases.len()),
            ));
        };
        for p in &robot.primitives {
            table::finite(robot_path, &format!("primitive `{}`: target", p.name), &p.target)?;
        }
        table::finite(sim_path, "tool offset", &sim.tool.offset)?;
        let pointing = table::direction(sim_path, "tool pointing", sim.tool.pointing)?;
        Ok(Arm {
            name: robot.name.clone(),
            joints,
            tool: Vector3::from(sim.tool.offset),
            pointing: Unit::new_unchecked(Vector3::from(pointing)),
            board: Board::new(&sim.board, sim_path)?,
            primitives: robot.primitives.clone(),
            base,
        })
    }

    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    pub fn start(&self) -> Vec<f64> {
        self.joints.iter().map(|j| j.start).collect()
    }

    pub fn names(&self) -> Vec<&str> {
        self.joints.iter().map(|j| j.name.as_str()).collect()
    }

    /// `q` limited to the joints' ranges.
    pub fn clamp(&self, q: &[f64]) -> Vec<f64> {
        q.iter().zip(&self.joints).map(|(&x, j)| x.clamp(j.min, j.max)).collect()
    }

    pub fn within_limits(&self, q: &[f64]) -> bool {
        q.iter().zip(&self.joints).all(|(&x, j)| x >= j.min && x <= j.max)
    }

    /// The fingertip and its pointing direction at joint angles `q`.
    pub fn ray(&self, q: &[f64]) -> Ray {
        self.jacobian(q).ray
    }

    /// The ray and its derivative by each joint: a revolute joint at `p` about world
    /// axis `a` moves a point `x` by `a × (x − p)` and turns a direction `d` by `a × d`.
    pub fn jacobian(&self, q: &[f64]) -> RayJacobian {
        assert_eq!(q.len(), self.dof(), "one angle per joint");
        let mut rot = Rotation3::identity();
        let mut at = Point3::origin();
        let mut axes = Vec::with_capacity(self.dof());
        for (j, &angle) in self.joints.iter().zip(q) {
            at += rot * j.offset;
            let axis = rot * j.axis;
            axes.push((at, axis));
            rot *= Rotation3::from_axis_angle(&j.axis, angle);
        }
        let tip = at + rot * self.tool;
        let direction = rot * self.pointing;
        RayJacobian {
            ray: Ray { tip, direction },
            d_tip: axes.iter().map(|(p, a)| a.cross(&(tip - p))).collect(),
            d_direction: axes.iter().map(|(_, a)| a.cross(&direction)).collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn approx(a: Vector3<f64>, b: [f64; 3]) -> bool {
        (a - Vector3::from(b)).norm() < 1e-12
    }

    #[test]
    fn hangs_down_at_zero_and_points_forward_when_raised() {
        let arm = Arm::shipped().unwrap();
        let r = arm.ray(&[0.0, 0.0, 0.0]);
        assert!(approx(r.tip.coords, [0.0, 0.0, -0.62]), "{:?}", r.tip);
        assert!(approx(r.direction.into_inner(), [0.0, 0.0, -1.0]));
        // Shoulder pitch −90°: the straight arm points along x, towards the board.
        let r = arm.ray(&[-std::f64::consts::FRAC_PI_2, 0.0, 0.0]);
        assert!(approx(r.tip.coords, [0.62, 0.0, 0.0]), "{:?}", r.tip);
        // Elbow +90° with the arm hanging: the forearm points forward from 0.30 m down.
        let r = arm.ray(&[0.0, 0.0, std::f64::consts::FRAC_PI_2]);
        assert!(approx(r.tip.coords, [0.32, 0.0, -0.30]), "{:?}", r.tip);
        // Raised forward, positive roll swings the arm to the right (−y).
        let r = arm.ray(&[-std::f64::consts::FRAC_PI_2, 0.3, 0.0]);
        assert!(r.direction.y < -0.29, "{:?}", r.direction);
    }

    #[test]
    fn the_jacobian_matches_finite_differences() {
        let arm = Arm::shipped().unwrap();
        let q = [-1.2, 0.4, 0.7];
        let j = arm.jacobian(&q);
        let h = 1e-6;
        for i in 0..3 {
            let (mut a, mut b) = (q, q);
            a[i] += h;
            b[i] -= h;
            let (ra, rb) = (arm.ray(&a), arm.ray(&b));
            let d_tip = (ra.tip - rb.tip) / (2.0 * h);
            let d_dir = (ra.direction.into_inner() - rb.direction.into_inner()) / (2.0 * h);
            assert!((d_tip - j.d_tip[i]).norm() < 1e-8, "joint {i}: {d_tip:?} vs {:?}", j.d_tip[i]);
            assert!((d_dir - j.d_direction[i]).norm() < 1e-8, "joint {i}");
        }
    }

    #[test]
    fn a_table_that_is_not_an_arm_is_refused() {
        let d = table::tables_dir();
        let robot: RobotTable = table::read(&d.join("hollie_arm.toml")).unwrap();
        let sim_path = d.join("arm_sim.toml");
        let good: SimTable = table::read(&sim_path).unwrap();
        let p = Path::new("x.toml");
        let mut sim = table::read::<SimTable>(&sim_path).unwrap();
        sim.joints[1].axis = [0.0; 3];
        assert!(Arm::new(&robot, p, &sim, p).unwrap_err().message.contains("not a direction"));
        let mut sim = table::read::<SimTable>(&sim_path).unwrap();
        sim.joints.pop();
        assert!(Arm::new(&robot, p, &sim, p).unwrap_err().message.contains("no row for joint `right_arm_elbow`"));
        let mut sim = table::read::<SimTable>(&sim_path).unwrap();
        sim.joints[0].name = "wrist".into();
        assert!(Arm::new(&robot, p, &sim, p).is_err());
        let mut sim = table::read::<SimTable>(&sim_path).unwrap();
        sim.tool.offset[0] = f64::NAN;
        assert!(Arm::new(&robot, p, &sim, p).unwrap_err().message.contains("finite"));
        let mut bad = table::read::<RobotTable>(&d.join("hollie_arm.toml")).unwrap();
        bad.joints[2].start = 5.0;
        assert!(Arm::new(&bad, p, &good, p).unwrap_err().message.contains("start within"));
        let mut bad = table::read::<RobotTable>(&d.join("hollie_arm.toml")).unwrap();
        bad.primitives[2].correction = false;
        assert!(Arm::new(&bad, p, &good, p).unwrap_err().message.contains("one base primitive"));
        let mut bad = table::read::<RobotTable>(&d.join("hollie_arm.toml")).unwrap();
        bad.primitives[1].target[0] = f64::INFINITY;
        assert!(Arm::new(&bad, p, &good, p).unwrap_err().message.contains("finite"));
    }

    #[test]
    fn the_primitives_keep_the_table_order_and_the_base_is_found_in_it() {
        let d = table::tables_dir();
        let mut robot: RobotTable = table::read(&d.join("hollie_arm.toml")).unwrap();
        robot.primitives.rotate_left(2);
        let sim_path = d.join("arm_sim.toml");
        let arm = Arm::new(&robot, Path::new("x.toml"), &table::read(&sim_path).unwrap(), &sim_path).unwrap();
        assert_eq!(arm.primitives[arm.base].name, "base");
        assert_eq!(arm.base, 3);
        let names: Vec<&str> = arm.primitives.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ["down", "left", "right", "base", "up"]);
    }
}
