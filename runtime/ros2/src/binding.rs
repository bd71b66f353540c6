//! Which model ports bind to which topics and message fields: the model's `ros_topic`,
//! `ros_type`, `ros_field` attributes, then the configuration's `[[bind]]` and `[topics]`.
//! Joint-indexed fields are matched by joint name, never by position in the message.

use snnc_runtime::{Model, Port};

use crate::config::{Binding, Config};
use crate::robot::Robot;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MsgKind {
    JointState,
    JointTrajectory,
    Float64MultiArray,
    /// Input only: raw sensor streams (Myo EMG).
    Int8MultiArray,
    Bool,
}

impl MsgKind {
    /// `sensor_msgs/JointState` or `sensor_msgs/msg/JointState`.
    pub fn parse(ty: &str) -> Option<MsgKind> {
        let ty = ty.replace("/msg/", "/");
        Some(match ty.as_str() {
            "sensor_msgs/JointState" => MsgKind::JointState,
            "trajectory_msgs/JointTrajectory" => MsgKind::JointTrajectory,
            "std_msgs/Float64MultiArray" => MsgKind::Float64MultiArray,
            "std_msgs/Int8MultiArray" => MsgKind::Int8MultiArray,
            "std_msgs/Bool" => MsgKind::Bool,
            _ => return None,
        })
    }

    pub fn name(self) -> &'static str {
        match self {
            MsgKind::JointState => "sensor_msgs/JointState",
            MsgKind::JointTrajectory => "trajectory_msgs/JointTrajectory",
            MsgKind::Float64MultiArray => "std_msgs/Float64MultiArray",
            MsgKind::Int8MultiArray => "std_msgs/Int8MultiArray",
            MsgKind::Bool => "std_msgs/Bool",
        }
    }

    /// The fields a port can bind to, as inputs and as outputs.
    fn fields(self, input: bool) -> &'static [&'static str] {
        match (self, input) {
            (MsgKind::JointState, _) => &["position", "velocity", "effort"],
            (MsgKind::JointTrajectory, false) => &["positions", "velocities", "accelerations", "effort"],
            (MsgKind::JointTrajectory, true) => &[],
            (MsgKind::Float64MultiArray | MsgKind::Bool, _) | (MsgKind::Int8MultiArray, true) => &["data"],
            (MsgKind::Int8MultiArray, false) => &[],
        }
    }

    /// Fields indexed by joint name.
    pub fn by_joint(self) -> bool {
        matches!(self, MsgKind::JointState | MsgKind::JointTrajectory)
    }
}

/// One port's part of a topic.
#[derive(Debug, Clone, PartialEq)]
pub struct PortBinding {
    pub port: &'static str,
    pub field: String,
    /// The port's first channel in `INPUT_CHANNELS` / `OUTPUT_CHANNELS`.
    pub first_channel: usize,
    pub size: usize,
    /// Joint names on the wire, one per channel (joint-indexed messages only).
    pub joints: Vec<String>,
}

/// A topic and the ports bound to it (position and effort share `/joint_states`).
#[derive(Debug, Clone, PartialEq)]
pub struct TopicBinding {
    pub topic: String,
    pub kind: MsgKind,
    pub ports: Vec<PortBinding>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    pub inputs: Vec<TopicBinding>,
    pub outputs: Vec<TopicBinding>,
}

impl Plan {
    pub fn of<M: Model>(config: &Config, robot: Option<&Robot>) -> Result<Plan, String> {
        if let Some(b) = config.bind.iter().find(|b| !M::INPUTS.iter().chain(M::OUTPUTS).any(|p| p.name == b.port)) {
            return Err(format!("[[bind]] port `{}`: the model has no input or output of that name", b.port));
        }
        let inputs = topics(M::INPUTS, true, config, robot)?;
        let outputs = topics(M::OUTPUTS, false, config, robot)?;
        if inputs.is_empty() && outputs.is_empty() {
            return Err(format!(
                "model `{}` binds no port to ROS: give its inputs and outputs `ros_topic`, `ros_type` and `ros_field`, or add [[bind]] entries to the configuration",
                M::NAME
            ));
        }
        Ok(Plan { inputs, outputs })
    }
}

fn topics(ports: &[Port], input: bool, config: &Config, robot: Option<&Robot>) -> Result<Vec<TopicBinding>, String> {
    let dir = if input { "input" } else { "output" };
    let mut out: Vec<TopicBinding> = Vec::new();
    let mut first = 0;
    for p in ports {
        let start = first;
        first += p.size;
        let declared = match (p.meta("ros_topic"), p.meta("ros_type"), p.meta("ros_field")) {
            (Some(topic), Some(ty), Some(field)) => {
                Some(Binding { port: p.name.into(), topic: topic.into(), ty: ty.into(), field: field.into() })
            }
            (None, None, None) => None,
            _ => return Err(format!("{dir} `{}`: `ros_topic`, `ros_type` and `ros_field` go together", p.name)),
        };
        let Some(b) = config.bind.iter().find(|b| b.port == p.name).cloned().or(declared) else { continue };
        let kind = MsgKind::parse(&b.ty).ok_or_else(|| {
            format!(
                "{dir} `{}`: message type `{}` is not supported (JointState, JointTrajectory, Float64MultiArray, Int8MultiArray, Bool)",
                p.name, b.ty
            )
        })?;
        if !kind.fields(input).contains(&b.field.as_str()) {
            return Err(format!(
                "{dir} `{}`: {} has no {dir} field `{}` (fields: {})",
                p.name,
                kind.name(),
                b.field,
                kind.fields(input).join(", ")
            ));
        }
        if kind == MsgKind::Bool && p.size != 1 {
            return Err(format!("{dir} `{}`: std_msgs/Bool carries one value, the port has {}", p.name, p.size));
        }
        if !input && !kind.by_joint() && p.labels.iter().any(|l| robot.is_some_and(|r| r.joint(l).is_some())) {
            return Err(format!(
                "output `{}` is indexed by robot joints: bind it to a JointTrajectory or JointState, which name them, not to {}",
                p.name,
                kind.name()
            ));
        }
        let joints = if kind.by_joint() {
            if p.labels.len() != p.size {
                return Err(format!(
                    "{dir} `{}`: {} is matched by joint name, so the port must be sized by a table of joints",
                    p.name,
                    kind.name()
                ));
            }
            p.labels
                .iter()
                .map(|l| wire_joint(l, config, robot))
                .collect::<Result<_, _>>()
                .map_err(|e| format!("{dir} `{}`: {e}", p.name))?
        } else {
            Vec::new()
        };
        let topic = config.topics.get(&b.topic).cloned().unwrap_or(b.topic);
        let pb = PortBinding { port: p.name, field: b.field, first_channel: start, size: p.size, joints };
        match out.iter_mut().find(|t| t.topic == topic) {
            Some(t) if t.kind != kind => {
                return Err(format!("topic `{topic}` is bound as both {} and {}", t.kind.name(), kind.name()));
            }
            Some(t) if t.ports.iter().any(|q| q.field == pb.field) => {
                return Err(format!("topic `{topic}`: field `{}` is bound twice", pb.field));
            }
            Some(t) if kind.by_joint() && t.ports[0].joints != pb.joints => {
                return Err(format!(
                    "topic `{topic}`: ports `{}` and `{}` name different joints",
                    t.ports[0].port, pb.port
                ));
            }
            Some(t) if kind.by_joint() => t.ports.push(pb),
            Some(_) => return Err(format!("topic `{topic}`: a {} carries one port", kind.name())),
            None => out.push(TopicBinding { topic, kind, ports: vec![pb] }),
        }
    }
    Ok(out)
}

/// A model joint label as named on the wire: the robot table's prefix replaced by the
/// configured one.
pub fn wire_joint(label: &str, config: &Config, robot: Option<&Robot>) -> Result<String, String> {
    match (&config.joint_prefix, robot.and_then(|r| r.prefix.as_deref())) {
        (Some(new), Some(old)) => match label.strip_prefix(old) {
            Some(rest) => Ok(format!("{new}{rest}")),
            None => Err(format!("joint `{label}` does not start with the robot table's prefix `{old}`, so `joint_prefix` cannot rename it")),
        },
        (Some(_), None) => Err("`joint_prefix` needs a `prefix` in the robot table (the part it replaces)".into()),
        (None, _) => Ok(label.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testmodel::Toy;

    #[test]
    fn model_attributes_give_the_plan_and_shared_topics_merge() {
        let plan = Plan::of::<Toy>(&Config::default(), None).unwrap();
        assert_eq!(plan.inputs.len(), 2);
        let js = &plan.inputs[0];
        assert_eq!((js.topic.as_str(), js.kind), ("/joint_states", MsgKind::JointState));
        assert_eq!(
            js.ports.iter().map(|p| (p.field.as_str(), p.first_channel)).collect::<Vec<_>>(),
            [("position", 0), ("effort", 2)]
        );
        assert_eq!(js.ports[0].joints, ["R_a", "R_b"]);
        assert_eq!(plan.outputs[0].kind, MsgKind::JointTrajectory);
    }

    #[test]
    fn configuration_renames_topics_and_replaces_the_joint_prefix() {
        let robot = Robot { prefix: Some("R_".into()), joints: Vec::new() };
        let mut c = Config { joint_prefix: Some("L_".into()), ..Config::default() };
        c.topics.insert("/joint_states".into(), "/left/joint_states".into());
        let plan = Plan::of::<Toy>(&c, Some(&robot)).unwrap();
        assert_eq!(plan.inputs[0].topic, "/left/joint_states");
        assert_eq!(plan.inputs[0].ports[0].joints, ["L_a", "L_b"]);
        assert_eq!(plan.outputs[0].ports[0].joints, ["L_a", "L_b"]);
    }

    #[test]
    fn bad_bindings_are_explained() {
        let bind = |port: &str, ty: &str, field: &str| Config {
            bind: vec![Binding { port: port.into(), topic: "/t".into(), ty: ty.into(), field: field.into() }],
            ..Config::default()
        };
        let e = Plan::of::<Toy>(&bind("go", "std_msgs/String", "data"), None).unwrap_err();
        assert!(e.contains("not supported"), "{e}");
        let e = Plan::of::<Toy>(&bind("go", "std_msgs/Bool", "value"), None).unwrap_err();
        assert!(e.contains("no input field `value`"), "{e}");
        let e = Plan::of::<Toy>(&bind("go", "sensor_msgs/JointState", "position"), None).unwrap_err();
        assert!(e.contains("sized by a table of joints"), "{e}");
        let e = Plan::of::<Toy>(&bind("nothing", "std_msgs/Bool", "data"), None).unwrap_err();
        assert!(e.contains("no input or output"), "{e}");
        assert!(Plan::of::<Toy>(&bind("go", "std_msgs/msg/Bool", "data"), None).is_ok());
        // Renaming joints needs the table's prefix, and labels that carry it.
        let left = Config { joint_prefix: Some("L_".into()), ..Config::default() };
        assert!(Plan::of::<Toy>(&left, None).unwrap_err().contains("needs a `prefix`"));
        let robot = Robot { prefix: Some("Q_".into()), joints: Vec::new() };
        assert!(Plan::of::<Toy>(&left, Some(&robot)).unwrap_err().contains("does not start with"));
        // Joint-indexed outputs keep their names on the wire.
        let robot = crate::testmodel::toy_robot();
        let e = Plan::of::<Toy>(&bind("command", "std_msgs/Float64MultiArray", "data"), Some(&robot)).unwrap_err();
        assert!(e.contains("indexed by robot joints"), "{e}");
    }
}
