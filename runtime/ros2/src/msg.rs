//! The ROS 2 messages a generated node exchanges, as serde structs. Field order and types
//! follow the `.msg` definitions exactly: CDR, the DDS wire format, is positional.

use serde::{Deserialize, Serialize};

/// A message with its ROS 2 type (`package/msg/Name`).
pub trait RosMessage: Serialize + for<'de> Deserialize<'de> + Clone + Send + 'static {
    const PACKAGE: &'static str;
    const NAME: &'static str;
}

macro_rules! ros_message {
    ($t:ty, $pkg:literal, $name:literal) => {
        impl RosMessage for $t {
            const PACKAGE: &'static str = $pkg;
            const NAME: &'static str = $name;
        }
    };
}

/// builtin_interfaces/Time.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Time {
    pub sec: i32,
    pub nanosec: u32,
}

impl Time {
    /// From nanoseconds since the epoch (negative before it), saturating at the range of
    /// `sec`.
    pub fn from_nanos(ns: i64) -> Time {
        let sec = ns.div_euclid(1_000_000_000);
        match i32::try_from(sec) {
            Ok(sec) => Time { sec, nanosec: ns.rem_euclid(1_000_000_000) as u32 },
            Err(_) if sec < 0 => Time { sec: i32::MIN, nanosec: 0 },
            Err(_) => Time { sec: i32::MAX, nanosec: 999_999_999 },
        }
    }

    pub fn to_nanos(self) -> i64 {
        self.sec as i64 * 1_000_000_000 + self.nanosec as i64
    }

    /// The system (wall) clock, as ROS stamps are.
    pub fn now() -> Time {
        let d = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).unwrap_or_default();
        Time::from_nanos(d.as_nanos() as i64)
    }
}

/// builtin_interfaces/Duration.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Duration {
    pub sec: i32,
    pub nanosec: u32,
}

impl Duration {
    /// Saturating (`as` saturates the float, `from_nanos` the seconds); NaN is zero.
    pub fn from_secs_f64(s: f64) -> Duration {
        let t = Time::from_nanos((s * 1e9).round() as i64);
        Duration { sec: t.sec, nanosec: t.nanosec }
    }
}

/// std_msgs/Header.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Header {
    pub stamp: Time,
    pub frame_id: String,
}

/// sensor_msgs/JointState.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct JointState {
    pub header: Header,
    pub name: Vec<String>,
    pub position: Vec<f64>,
    pub velocity: Vec<f64>,
    pub effort: Vec<f64>,
}

/// trajectory_msgs/JointTrajectoryPoint.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct JointTrajectoryPoint {
    pub positions: Vec<f64>,
    pub velocities: Vec<f64>,
    pub accelerations: Vec<f64>,
    pub effort: Vec<f64>,
    pub time_from_start: Duration,
}

/// trajectory_msgs/JointTrajectory.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct JointTrajectory {
    pub header: Header,
    pub joint_names: Vec<String>,
    pub points: Vec<JointTrajectoryPoint>,
}

/// std_msgs/MultiArrayDimension.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct MultiArrayDimension {
    pub label: String,
    pub size: u32,
    pub stride: u32,
}

/// std_msgs/MultiArrayLayout.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct MultiArrayLayout {
    pub dim: Vec<MultiArrayDimension>,
    pub data_offset: u32,
}

/// std_msgs/Float64MultiArray (EMG streams, activations, any vector).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Float64MultiArray {
    pub layout: MultiArrayLayout,
    pub data: Vec<f64>,
}

/// std_msgs/Int8MultiArray (raw EMG of a Myo armband).
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Int8MultiArray {
    pub layout: MultiArrayLayout,
    pub data: Vec<i8>,
}

/// std_msgs/Bool.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Bool {
    pub data: bool,
}

ros_message!(Time, "builtin_interfaces", "Time");
ros_message!(Duration, "builtin_interfaces", "Duration");
ros_message!(JointState, "sensor_msgs", "JointState");
ros_message!(JointTrajectory, "trajectory_msgs", "JointTrajectory");
ros_message!(Float64MultiArray, "std_msgs", "Float64MultiArray");
ros_message!(Int8MultiArray, "std_msgs", "Int8MultiArray");
ros_message!(Bool, "std_msgs", "Bool");

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_splits_nanoseconds_with_a_nonnegative_fraction() {
        assert_eq!(Time::from_nanos(1_500_000_000), Time { sec: 1, nanosec: 500_000_000 });
        assert_eq!(Time::from_nanos(-1), Time { sec: -1, nanosec: 999_999_999 });
        assert_eq!(Time::from_nanos(-1).to_nanos(), -1);
        assert_eq!(Duration::from_secs_f64(0.008), Duration { sec: 0, nanosec: 8_000_000 });
        assert_eq!(Time::from_nanos(i64::MAX).sec, i32::MAX);
        assert_eq!(Time::from_nanos(i64::MIN), Time { sec: i32::MIN, nanosec: 0 });
        assert_eq!(Duration::from_secs_f64(f64::NAN), Duration::default());
    }

    #[test]
    fn field_names_are_the_ros_ones() {
        let js: JointState = serde_json::from_str(
            r#"{"header":{"stamp":{"sec":1,"nanosec":2},"frame_id":"f"},"name":["a"],"position":[1.0],"velocity":[],"effort":[0.5]}"#,
        )
        .unwrap();
        assert_eq!(js.name, ["a"]);
        assert_eq!(js.header.stamp.nanosec, 2);
    }
}
