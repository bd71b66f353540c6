//! The node's configuration: a TOML file, then command-line flags over it.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Deserialize;

/// One TOML node configuration (docs/ros2.md lists every key).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// DDS domain (ROS_DOMAIN_ID).
    #[serde(default)]
    pub domain_id: u16,
    /// Steps per second; default the model's 1/dt.
    pub rate_hz: Option<f64>,
    /// Joint commands and other outputs per second; default every step.
    pub publish_rate_hz: Option<f64>,
    /// Stop after this many seconds (default: run until SIGINT/SIGTERM).
    pub duration_s: Option<f64>,
    /// Input topics (as on the wire) that gate stepping as JointState inputs do: the
    /// network waits for their first valid message and holds while one is stale or
    /// refused (a pointing target, say, that must be there before a motion starts).
    #[serde(default)]
    pub gate_topics: Vec<String>,
    /// No valid sensor (JointState) message received for this long holds the outputs.
    #[serde(default = "default_timeout_ms")]
    pub timeout_ms: f64,
    /// Also refuse a JointState whose `header.stamp` is older than this by the wall clock
    /// (only where the driver's clock is synchronised with this one); off by default.
    pub max_stamp_age_ms: Option<f64>,
    /// `header.stamp` of published JointTrajectory commands: `zero` (joint_trajectory_controller
    /// starts them on arrival, whatever the clocks) or `now` (wall clock).
    #[serde(default)]
    pub command_stamp: CommandStamp,
    /// The robot table (joints with `name`, `lower`, `upper`, `effort_limit`; `prefix`),
    /// relative to the configuration file.
    pub robot_table: Option<PathBuf>,
    /// The table's array of joint rows.
    #[serde(default = "default_joints_key")]
    pub robot_joints: String,
    /// Joint names on the wire: the robot table's `prefix` replaced by this one
    /// (`Left_Hand_` drives a left hand with a model built for the right).
    pub joint_prefix: Option<String>,
    /// std_msgs/Bool, true while the node holds its outputs.
    pub status_topic: Option<String>,
    /// std_msgs/Float64MultiArray: `layout.dim[k].label` names a parameter, `data[k]` its value.
    pub params_topic: Option<String>,
    /// Parameters indexed by joint that are efforts (`effort_target`): limited to the
    /// joint's `effort_limit` in the robot table, on top of the model's declared range.
    #[serde(default)]
    pub effort_params: Vec<String>,
    /// `time_from_start` of published trajectory points; default one publish period.
    pub time_from_start_ms: Option<f64>,
    #[serde(default)]
    pub qos: Qos,
    /// Model topic → topic on the wire.
    #[serde(default)]
    pub topics: BTreeMap<String, String>,
    /// Bindings added to the model's (`port` equal to a model binding replaces it).
    #[serde(default)]
    pub bind: Vec<Binding>,
    /// Joint angles published while holding, instead of the last safe command.
    #[serde(default)]
    pub safe_pose: BTreeMap<String, f64>,
    /// Initial parameter values (`"effort_target[Right_Hand_Thumb_Flexion]" = 2.0`).
    #[serde(default)]
    pub params: BTreeMap<String, f64>,
}

fn default_timeout_ms() -> f64 {
    100.0
}

fn default_joints_key() -> String {
    "joints".into()
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Qos {
    #[serde(default)]
    pub reliability: Reliability,
    /// KeepLast depth.
    #[serde(default = "default_depth")]
    pub depth: i32,
}

impl Default for Qos {
    fn default() -> Qos {
        Qos { reliability: Reliability::Reliable, depth: default_depth() }
    }
}

fn default_depth() -> i32 {
    100
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CommandStamp {
    #[default]
    Zero,
    Now,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Reliability {
    #[default]
    Reliable,
    BestEffort,
}

/// A model port bound to a topic field, as the model's `ros_topic`, `ros_type` and
/// `ros_field` attributes declare it.
#[derive(Debug, Clone, PartialEq, Eq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Binding {
    pub port: String,
    pub topic: String,
    #[serde(rename = "type")]
    pub ty: String,
    pub field: String,
}

impl Config {
    /// Read `path`; errors carry `path:line:col`. Relative paths inside are made
    /// relative to the file's folder.
    pub fn load(path: &Path) -> Result<Config, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut c: Config = parse(&text, path)?;
        if let Some(t) = &c.robot_table {
            c.robot_table = Some(path.parent().unwrap_or(Path::new(".")).join(t));
        }
        Ok(c)
    }
}

impl Config {
    /// Ranges the node can run with (a huge duration or rate would overflow the clock).
    pub fn validate(&self) -> Result<(), String> {
        let within = |what: &str, x: Option<f64>, lo: f64, hi: f64| match x {
            Some(v) if !(v.is_finite() && v >= lo && v <= hi) => {
                Err(format!("{what} = {v:?}: must be within {lo:?}..{hi:?}"))
            }
            _ => Ok(()),
        };
        within("rate_hz", self.rate_hz, 0.1, 100_000.0)?;
        within("publish_rate_hz", self.publish_rate_hz, 0.1, 100_000.0)?;
        within("duration_s", self.duration_s, 0.0, 1e7)?;
        within("timeout_ms", Some(self.timeout_ms), 0.0, 1e7)?;
        within("max_stamp_age_ms", self.max_stamp_age_ms, 0.0, 1e7)?;
        within("time_from_start_ms", self.time_from_start_ms, 0.0, 1e6)?;
        if self.domain_id > 232 {
            return Err(format!("domain_id = {}: must be within 0..232", self.domain_id));
        }
        if !(1..=100_000).contains(&self.qos.depth) {
            return Err(format!("qos.depth = {}: must be within 1..100000", self.qos.depth));
        }
        if let Some((j, v)) = self.safe_pose.iter().find(|(_, v)| !v.is_finite()) {
            return Err(format!("[safe_pose] `{j}` = {v}: must be finite"));
        }
        if let Some((p, v)) = self.params.iter().find(|(_, v)| !v.is_finite()) {
            return Err(format!("[params] `{p}` = {v}: must be finite"));
        }
        Ok(())
    }
}

/// Parse TOML into `T`, errors as `path:line:col: message`.
pub fn parse<T: for<'de> Deserialize<'de>>(text: &str, path: &Path) -> Result<T, String> {
    toml::from_str(text).map_err(|e| {
        let (line, col) = e.span().map_or((1, 1), |s| line_col(text, s.start));
        format!("{}:{line}:{col}: {}", path.display(), e.message())
    })
}

/// 1-based line and column (in characters) of byte offset `at`.
pub fn line_col(text: &str, at: usize) -> (usize, usize) {
    let before = &text[..at.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_and_errors_with_positions() {
        let c: Config = parse("domain_id = 3\n", Path::new("n.toml")).unwrap();
        assert_eq!((c.domain_id, c.timeout_ms, c.qos.depth), (3, 100.0, 100));
        assert_eq!(c.qos.reliability, Reliability::Reliable);
        let e = parse::<Config>("domain_id = 3\nrate = 5\n", Path::new("n.toml")).unwrap_err();
        assert!(e.starts_with("n.toml:2:1: unknown field `rate`"), "{e}");
        let e = parse::<Config>("[qos]\nreliability = \"sometimes\"\n", Path::new("n.toml")).unwrap_err();
        assert!(e.starts_with("n.toml:2:15:"), "{e}");
    }

    #[test]
    fn out_of_range_settings_are_refused() {
        let c = |text: &str| parse::<Config>(text, Path::new("n.toml")).unwrap().validate();
        assert!(c("duration_s = 1e300\n").unwrap_err().contains("duration_s"));
        assert!(c("rate_hz = 0.0\n").is_err());
        assert!(c("time_from_start_ms = -1.0\n").is_err());
        assert!(c("domain_id = 300\n").is_err());
        assert!(c("[qos]\ndepth = 0\n").is_err());
        assert!(c("[params]\nx = inf\n").is_err());
        assert!(c("rate_hz = 500.0\n").is_ok());
    }

    #[test]
    fn bindings_and_tables_of_names() {
        let c: Config = parse(
            "[[bind]]\nport = \"x\"\ntopic = \"/t\"\ntype = \"std_msgs/Bool\"\nfield = \"data\"\n\
             [params]\n\"effort_target[a]\" = 1.5\n[topics]\n\"/joint_states\" = \"/hand/joint_states\"\n",
            Path::new("n.toml"),
        )
        .unwrap();
        assert_eq!(c.bind[0].ty, "std_msgs/Bool");
        assert_eq!(c.params["effort_target[a]"], 1.5);
        assert_eq!(c.topics["/joint_states"], "/hand/joint_states");
    }
}
