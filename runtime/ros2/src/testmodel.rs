//! A hand-written two-joint model for the node's unit tests: it commands twice the
//! position it reads.

use snnc_runtime::{Channel, Model, OutOfRange, Param, Port, Zeroable};

use crate::robot::{Joint, Robot};

#[derive(Default)]
pub struct Toy {
    pos: [f64; 2],
    cmd: [f64; 2],
    gain: f64,
    pub effort: f64,
}

// SAFETY: floats only.
unsafe impl Zeroable for Toy {}

const JOINTS: &[&str] = &["R_a", "R_b"];
const fn ch(input: &'static str, size: usize, index: usize, label: Option<&'static str>) -> Channel {
    Channel { input, size, index, label }
}

impl Model for Toy {
    type Real = f64;
    const NAME: &'static str = "toy";
    const DT: f64 = 0.001;
    const NEURONS: usize = 0;
    const INPUT_CHANNELS: &'static [Channel] = &[
        ch("position", 2, 0, Some("R_a")),
        ch("position", 2, 1, Some("R_b")),
        ch("effort", 2, 0, Some("R_a")),
        ch("effort", 2, 1, Some("R_b")),
        ch("go", 1, 0, None),
    ];
    const OUTPUT_CHANNELS: &'static [Channel] = &[ch("command", 2, 0, Some("R_a")), ch("command", 2, 1, Some("R_b"))];
    const INPUTS: &'static [Port] = &[
        Port {
            name: "position",
            size: 2,
            labels: JOINTS,
            meta: &[("ros_topic", "/joint_states"), ("ros_type", "sensor_msgs/JointState"), ("ros_field", "position")],
        },
        Port {
            name: "effort",
            size: 2,
            labels: JOINTS,
            meta: &[("ros_topic", "/joint_states"), ("ros_type", "sensor_msgs/JointState"), ("ros_field", "effort")],
        },
        Port {
            name: "go",
            size: 1,
            labels: &[],
            meta: &[("ros_topic", "/go"), ("ros_type", "std_msgs/Float64MultiArray"), ("ros_field", "data")],
        },
    ];
    const OUTPUTS: &'static [Port] = &[Port {
        name: "command",
        size: 2,
        labels: JOINTS,
        meta: &[("ros_topic", "/cmd"), ("ros_type", "trajectory_msgs/JointTrajectory"), ("ros_field", "positions")],
    }];
    const PARAMS: &'static [Param] = &[
        Param { path: "gain", default: 1.0, min: 0.0, max: 2.0 },
        Param { path: "effort[R_a]", default: 0.5, min: 0.0, max: 5.0 },
    ];
    const PROBE_COLUMNS: &'static [&'static str] = &[];
    fn reset(&mut self) {
        self.pos = [0.0; 2];
        self.cmd = [0.0; 2];
    }
    fn init(&mut self) {
        self.reset();
        self.gain = 1.0;
        self.effort = 0.5;
    }
    /// No neurons.
    fn spikes(&self) -> usize {
        0
    }
    fn set_channel(&mut self, ch: usize, value: f64) -> Result<(), OutOfRange> {
        let x = self.pos.get_mut(ch).ok_or(OutOfRange { index: ch, len: 2 })?;
        *x = value;
        Ok(())
    }
    fn set_param(&mut self, i: usize, value: f64) -> Result<(), OutOfRange> {
        let p = Self::PARAMS.get(i).ok_or(OutOfRange { index: i, len: Self::PARAMS.len() })?;
        match (i, p.clamp(value)) {
            (0, Some(v)) => self.gain = v,
            (_, Some(v)) => self.effort = v,
            (_, None) => {}
        }
        Ok(())
    }
    fn advance(&mut self) {
        self.cmd = self.pos.map(|p| 2.0 * p);
    }
    fn output_values(&self, out: &mut [f64]) {
        out.copy_from_slice(&self.cmd);
    }
    fn probe_values(&self, _out: &mut [f64]) {}
}

pub fn toy_robot() -> Robot {
    let joint =
        |name: &str, upper| Joint { name: name.into(), lower: Some(0.0), upper: Some(upper), effort_limit: Some(1.0) };
    Robot { prefix: Some("R_".into()), joints: vec![joint("R_a", 1.0), joint("R_b", 1.5)] }
}
