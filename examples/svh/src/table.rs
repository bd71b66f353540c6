//! The TOML tables the simulated hand is made of: the robot table the models read
//! (`schunk_svh.toml`: joint names and the driver's effort limits), the simulation table
//! (`svh_sim.toml`: servo, mechanics, finger geometry, couplings) and the objects
//! (`objects.toml`). A new robot or object is a table edit.

use serde::Deserialize;
use std::fmt;
use std::path::{Path, PathBuf};

/// A table that could not be read or does not describe a usable hand.
#[derive(Debug)]
pub struct TableError {
    pub path: PathBuf,
    pub message: String,
}

impl fmt::Display for TableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.path.display(), self.message)
    }
}

impl std::error::Error for TableError {}

impl TableError {
    pub fn new(path: &Path, message: impl Into<String>) -> TableError {
        TableError { path: path.to_path_buf(), message: message.into() }
    }
}

/// Read and parse one TOML table; errors carry the file and, from the parser, line:col.
pub fn read<T: for<'de> Deserialize<'de>>(path: &Path) -> Result<T, TableError> {
    let text = std::fs::read_to_string(path).map_err(|e| TableError::new(path, e.to_string()))?;
    toml::from_str(&text).map_err(|e| {
        let source = snnc::source::SourceFile::new(path.to_path_buf(), text.clone());
        let at = e.span().map(|s| source.line_col(s.start)).map(|(l, c)| format!("{l}:{c}: ")).unwrap_or_default();
        TableError::new(path, format!("{at}{}", e.message()))
    })
}

/// `schunk_svh.toml`, the part the hand needs.
#[derive(Debug, Deserialize)]
pub struct RobotTable {
    pub name: String,
    pub joints: Vec<RobotJoint>,
}

#[derive(Debug, Deserialize)]
pub struct RobotJoint {
    pub name: String,
    /// Mechanical range (rad).
    pub lower: f64,
    pub upper: f64,
    /// The driver's current limit, when the paper gives one.
    pub effort_limit: Option<f64>,
}

/// `svh_sim.toml`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimTable {
    /// Effort units per N·m of joint torque (the driver reports a current-derived effort).
    pub effort_per_newton_metre: f64,
    /// Integration sub-steps per control step.
    pub substeps: usize,
    /// Standard deviation of the measured effort's noise (effort units).
    pub effort_noise: f64,
    /// Default servo of every joint; a joint row may override any field.
    pub servo: Servo,
    pub joints: Vec<SimJoint>,
    pub fingers: Vec<Finger>,
}

/// A joint's position servo and mechanics, in effort units and radians.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Servo {
    /// Position gain (effort per rad of position error).
    pub kp: f64,
    /// Velocity damping of the controller (effort per rad/s).
    pub kd: f64,
    /// Reflected inertia of motor and gear (effort · s² / rad).
    pub inertia: f64,
    /// Viscous friction (effort per rad/s).
    pub viscous: f64,
    /// Coulomb friction (effort).
    pub coulomb: f64,
    /// Current limit of joints without a driver effort limit in the robot table.
    pub current_limit: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimJoint {
    /// A joint of the robot table.
    pub name: String,
    /// Fastest set-point motion (rad/s): the driver's ramp (`dwmx` × rad per tick).
    pub max_velocity: f64,
    pub kp: Option<f64>,
    pub kd: Option<f64>,
    pub inertia: Option<f64>,
    pub viscous: Option<f64>,
    pub coulomb: Option<f64>,
}

/// A finger in its flexion plane: links from the palm outwards, each bent by a joint
/// whose angle is a linear function of one actuated joint (coupled joints).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Finger {
    pub name: String,
    pub links: Vec<Link>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Link {
    /// Length (m).
    pub length: f64,
    /// The actuated joint that bends this link's joint.
    pub joint: String,
    /// Joint angle = ratio · actuated angle + offset.
    #[serde(default = "one")]
    pub ratio: f64,
    #[serde(default)]
    pub offset: f64,
}

fn one() -> f64 {
    1.0
}

/// `objects.toml`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectTable {
    pub objects: Vec<Object>,
}

/// An object held in the hand: in each touching finger's flexion plane, a disc.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Object {
    pub name: String,
    /// Radius of the cross-section (m).
    pub radius: f64,
    /// Centre in the finger planes (m): along the open finger from its base, towards the palm side.
    pub centre: [f64; 2],
    /// Per-finger radius where the cross-section differs (e.g. the small fingers on a sphere).
    #[serde(default)]
    pub finger_radius: std::collections::BTreeMap<String, f64>,
    /// Per-finger centre where the finger's plane sees the object elsewhere (the thumb).
    #[serde(default)]
    pub finger_centre: std::collections::BTreeMap<String, [f64; 2]>,
    /// Fingers that can touch it.
    pub touches: Vec<String>,
    /// Contact stiffness (N/m) and damping (N·s/m).
    pub stiffness: f64,
    pub damping: f64,
    /// Contact force (N) at which it is crushed: a balloon bursts, a bottle dents.
    pub crush_force: f64,
    /// Stiffness factor after crushing (0: nothing left to hold).
    #[serde(default)]
    pub crushed_stiffness: f64,
}

/// `pi_gains.toml`, the part a closed loop needs: the effort-controlled joints and the
/// default of each one's `effort_target` param (the soft-grasping models read the same rows).
#[derive(Debug, Deserialize)]
pub struct GainsTable {
    pub joints: Vec<GainsJoint>,
}

#[derive(Debug, Deserialize)]
pub struct GainsJoint {
    pub name: String,
    pub effort_target: f64,
}

/// The effort-controlled joints of `dir/pi_gains.toml` with their default targets.
pub fn effort_targets(dir: &Path) -> Result<Vec<(String, f64)>, TableError> {
    let t: GainsTable = read(&dir.join("pi_gains.toml"))?;
    Ok(t.joints.into_iter().map(|j| (j.name, j.effort_target)).collect())
}

/// `affordances.toml`: the hand primitives.
#[derive(Debug, Deserialize)]
pub struct AffordanceTable {
    pub affordances: Vec<Affordance>,
}

#[derive(Debug, Deserialize)]
pub struct Affordance {
    pub name: String,
    /// The one-shot oscillator's period (s).
    pub period: f64,
    /// Each finger primitive's activation at the top of the cycle.
    pub max: std::collections::BTreeMap<String, f64>,
}

/// The period (s) of affordance `name`'s hand primitive, `dir/affordances.toml`.
pub fn affordance_period(dir: &Path, name: &str) -> Result<f64, TableError> {
    let path = dir.join("affordances.toml");
    let t: AffordanceTable = read(&path)?;
    t.affordances
        .into_iter()
        .find(|a| a.name == name)
        .map(|a| a.period)
        .ok_or_else(|| TableError::new(&path, format!("no affordance `{name}`")))
}

/// Where the shipped tables are.
pub fn tables_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models/tables")
}

impl ObjectTable {
    pub fn get(&self, name: &str) -> Option<&Object> {
        self.objects.iter().find(|o| o.name == name)
    }

    pub fn names(&self) -> Vec<&str> {
        self.objects.iter().map(|o| o.name.as_str()).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_errors_name_file_line_and_column() {
        let dir = std::env::temp_dir().join(format!("svh-table-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("bad.toml");
        std::fs::write(&p, "[[objects]]\nname = \"x\"\nradius = \"big\"\n").unwrap();
        let e = read::<ObjectTable>(&p).unwrap_err().to_string();
        assert!(e.contains("bad.toml: 3:10:"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn shipped_tables_parse() {
        let d = tables_dir();
        read::<RobotTable>(&d.join("schunk_svh.toml")).unwrap();
        read::<SimTable>(&d.join("svh_sim.toml")).unwrap();
        assert_eq!(effort_targets(&d).unwrap().len(), 5, "five effort-controlled joints");
        assert!(affordance_period(&d, "cylinder").unwrap() > 0.0);
        assert!(affordance_period(&d, "no such grasp").unwrap_err().to_string().contains("no affordance"));
        let o = read::<ObjectTable>(&d.join("objects.toml")).unwrap();
        for name in ["tennis_ball", "balloon", "bottle", "pen", "sponge"] {
            assert!(o.get(name).is_some(), "{name}");
        }
    }
}
