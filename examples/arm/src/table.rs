//! The tables the simulated arm is made of: the robot table the model reads
//! (`hollie_arm.toml`: joint names, start pose, limits) and the simulation table
//! (`arm_sim.toml`: kinematic chain, servos, board). A new arm is a table edit; a table
//! that does not describe a usable arm is refused with the file and what is wrong.

use serde::Deserialize;
use std::fmt;
use std::path::{Path, PathBuf};

/// A table that could not be read or does not describe a usable arm.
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

/// Read and parse one TOML table; parse errors carry the file and line:col.
pub fn read<T: for<'de> Deserialize<'de>>(path: &Path) -> Result<T, TableError> {
    let text = std::fs::read_to_string(path).map_err(|e| TableError::new(path, e.to_string()))?;
    toml::from_str(&text).map_err(|e| {
        let source = snnc::source::SourceFile::new(path.to_path_buf(), text.clone());
        let at = e.span().map(|s| source.line_col(s.start)).map(|(l, c)| format!("{l}:{c}: ")).unwrap_or_default();
        TableError::new(path, format!("{at}{}", e.message()))
    })
}

/// `hollie_arm.toml`, the part the arm needs (the model reads the rest).
#[derive(Debug, Deserialize)]
pub struct RobotTable {
    pub name: String,
    pub joints: Vec<RobotJoint>,
    pub primitives: Vec<RobotPrimitive>,
}

/// A motor primitive: the base motion (`correction = false`) or a correction, with the
/// board point its demonstration ends at.
#[derive(Debug, Clone, Deserialize)]
pub struct RobotPrimitive {
    pub name: String,
    pub correction: bool,
    /// Board coordinates (x right, y up; 1 = the correction distance).
    pub target: [f64; 2],
}

#[derive(Debug, Clone, Deserialize)]
pub struct RobotJoint {
    pub name: String,
    /// The pose a motion starts from (rad).
    pub start: f64,
    /// Limits (rad), named as the ROS 2 node reads them.
    #[serde(rename = "lower")]
    pub min: f64,
    #[serde(rename = "upper")]
    pub max: f64,
}

/// `arm_sim.toml`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimTable {
    pub joints: Vec<SimJoint>,
    pub tool: Tool,
    pub board: BoardTable,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimJoint {
    /// A joint of the robot table.
    pub name: String,
    /// From the previous joint (or the shoulder) to this one, in the previous frame (m).
    pub offset: [f64; 3],
    /// Rotation axis in that frame.
    pub axis: [f64; 3],
    /// The servo's fastest motion (rad/s) and its time constant (s).
    pub max_velocity: f64,
    pub time_constant: f64,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tool {
    /// The fingertip in the last joint's frame (m).
    pub offset: [f64; 3],
    /// The finger's direction in that frame.
    pub pointing: [f64; 3],
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoardTable {
    /// The base target (m).
    pub centre: [f64; 3],
    /// Board x (right) and y (up) in the world frame.
    pub right: [f64; 3],
    pub up: [f64; 3],
    /// Distance of the correction targets from the centre (m).
    pub correction: f64,
}

/// Where the shipped tables are.
pub fn tables_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models/tables")
}

/// The length of a vector, or an error naming it when it is not a usable direction.
pub(crate) fn direction(path: &Path, what: &str, v: [f64; 3]) -> Result<[f64; 3], TableError> {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if !n.is_finite() || n < 1e-9 {
        return Err(TableError::new(path, format!("{what} {v:?} is not a direction (zero or not finite)")));
    }
    Ok([v[0] / n, v[1] / n, v[2] / n])
}

pub(crate) fn finite(path: &Path, what: &str, v: &[f64]) -> Result<(), TableError> {
    match v.iter().all(|x| x.is_finite()) {
        true => Ok(()),
        false => Err(TableError::new(path, format!("{what} {v:?} must be finite"))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_errors_name_file_line_and_column() {
        let dir = std::env::temp_dir().join(format!("arm-table-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("bad.toml");
        std::fs::write(&p, "[tool]\noffset = [0, 0]\npointing = [0, 0, 1]\n").unwrap();
        let e = read::<SimTable>(&p).unwrap_err().to_string();
        assert!(e.contains("bad.toml: 2:10:"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn shipped_tables_parse() {
        let d = tables_dir();
        let robot = read::<RobotTable>(&d.join("hollie_arm.toml")).unwrap();
        let sim = read::<SimTable>(&d.join("arm_sim.toml")).unwrap();
        assert_eq!(robot.joints.len(), 3, "three active joints (seed 002 Sec. 3.3)");
        assert_eq!(sim.joints.len(), 3);
    }
}
