//! Checks of incoming messages before any value reaches the network. A sensor message
//! that fails holds the node's outputs (see `core`); the condition is reported once.

use crate::binding::{PortBinding, TopicBinding};
use crate::msg::{Float64MultiArray, Int8MultiArray, JointState};

/// Why a message was refused, or why the sensor input is unusable.
#[derive(Debug, Clone, PartialEq)]
pub enum Condition {
    /// No valid message yet.
    Waiting,
    MissingJoint {
        joint: String,
    },
    NonFinite {
        joint: String,
        field: String,
        value: f64,
    },
    LengthMismatch {
        field: String,
        len: usize,
        names: usize,
    },
    /// No valid message for longer than the timeout.
    Stale {
        age_ms: f64,
    },
    /// A vector message of the wrong size or with a non-finite element.
    BadArray {
        len: usize,
        expected: usize,
    },
    /// The DDS sample could not be decoded.
    Undecodable {
        error: String,
    },
    /// A joint named twice, or more names than any robot has.
    BadNames {
        detail: String,
    },
    /// `header.stamp` older than `max_stamp_age_ms` by the wall clock.
    OldStamp {
        age_ms: f64,
    },
}

/// More joint names than this in one JointState is refused (bounds the matching work).
pub const MAX_NAMES: usize = 256;

impl Condition {
    /// Counter name of the condition.
    pub fn kind(&self) -> &'static str {
        match self {
            Condition::Waiting => "waiting",
            Condition::MissingJoint { .. } => "missing_joint",
            Condition::NonFinite { .. } => "non_finite",
            Condition::LengthMismatch { .. } => "length_mismatch",
            Condition::Stale { .. } => "stale",
            Condition::BadArray { .. } => "bad_array",
            Condition::Undecodable { .. } => "undecodable",
            Condition::BadNames { .. } => "bad_names",
            Condition::OldStamp { .. } => "old_stamp",
        }
    }
}

impl Condition {
    /// What makes two reports "the same" for rate limiting: the kind, and the joint and
    /// field where there is one (a NaN in one joint and an inf in another both count).
    pub fn report_key(&self) -> String {
        match self {
            Condition::MissingJoint { joint } => format!("{} {joint}", self.kind()),
            Condition::NonFinite { joint, field, .. } => format!("{} {joint} {field}", self.kind()),
            Condition::LengthMismatch { field, .. } => format!("{} {field}", self.kind()),
            _ => self.kind().to_string(),
        }
    }
}

impl std::fmt::Display for Condition {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Condition::Waiting => write!(f, "no message yet"),
            Condition::MissingJoint { joint } => write!(f, "joint `{joint}` missing"),
            Condition::NonFinite { joint, field, value } => write!(f, "{field} of `{joint}` is {value}"),
            Condition::LengthMismatch { field, len, names } => write!(f, "{len} {field} values for {names} names"),
            Condition::Stale { age_ms } => write!(f, "no valid message for {age_ms:.0} ms"),
            Condition::BadArray { len, expected } => write!(f, "{len} values where {expected} finite ones are bound"),
            Condition::Undecodable { error } => write!(f, "undecodable sample: {error}"),
            Condition::BadNames { detail } => write!(f, "{detail}"),
            Condition::OldStamp { age_ms } => write!(f, "stamped {age_ms:.0} ms ago"),
        }
    }
}

/// `(channel, value)` for every input channel bound to this JointState, or why not.
/// Joints are found by name; joints the model does not use may be absent, extra or odd.
pub fn joint_state(t: &TopicBinding, m: &JointState, out: &mut Vec<(usize, f64)>) -> Result<(), Condition> {
    out.clear();
    if m.name.len() > MAX_NAMES {
        return Err(Condition::BadNames { detail: format!("{} joint names (at most {MAX_NAMES})", m.name.len()) });
    }
    for p in &t.ports {
        let values = match p.field.as_str() {
            "position" => &m.position,
            "velocity" => &m.velocity,
            _ => &m.effort,
        };
        if values.len() != m.name.len() {
            return Err(Condition::LengthMismatch { field: p.field.clone(), len: values.len(), names: m.name.len() });
        }
        for (k, joint) in p.joints.iter().enumerate() {
            let Some(i) = m.name.iter().position(|n| n == joint) else {
                return Err(Condition::MissingJoint { joint: joint.clone() });
            };
            if m.name[i + 1..].contains(joint) {
                return Err(Condition::BadNames { detail: format!("joint `{joint}` named twice") });
            }
            let v = values[i];
            if !v.is_finite() {
                return Err(Condition::NonFinite { joint: joint.clone(), field: p.field.clone(), value: v });
            }
            out.push((p.first_channel + k, v));
        }
    }
    Ok(())
}

/// `(channel, value)` for a Float64MultiArray bound to one port: `data` must have the
/// port's size and be finite.
pub fn array(p: &PortBinding, m: &Float64MultiArray, out: &mut Vec<(usize, f64)>) -> Result<(), Condition> {
    out.clear();
    if m.data.len() != p.size || m.data.iter().any(|v| !v.is_finite()) {
        return Err(Condition::BadArray { len: m.data.len(), expected: p.size });
    }
    out.extend(m.data.iter().enumerate().map(|(k, &v)| (p.first_channel + k, v)));
    Ok(())
}

/// `(channel, value)` for an Int8MultiArray bound to one port: `data` must have the
/// port's size.
pub fn int8_array(p: &PortBinding, m: &Int8MultiArray, out: &mut Vec<(usize, f64)>) -> Result<(), Condition> {
    out.clear();
    if m.data.len() != p.size {
        return Err(Condition::BadArray { len: m.data.len(), expected: p.size });
    }
    out.extend(m.data.iter().enumerate().map(|(k, &v)| (p.first_channel + k, f64::from(v))));
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::binding::MsgKind;

    fn binding() -> TopicBinding {
        let port = |field: &str, first| PortBinding {
            port: "x",
            field: field.into(),
            first_channel: first,
            size: 2,
            joints: vec!["a".into(), "b".into()],
        };
        TopicBinding {
            topic: "/joint_states".into(),
            kind: MsgKind::JointState,
            ports: vec![port("position", 0), port("effort", 2)],
        }
    }

    fn state(names: &[&str], pos: &[f64], eff: &[f64]) -> JointState {
        JointState {
            name: names.iter().map(|s| s.to_string()).collect(),
            position: pos.to_vec(),
            velocity: vec![f64::NAN; names.len()],
            effort: eff.to_vec(),
            ..JointState::default()
        }
    }

    #[test]
    fn joints_are_matched_by_name_and_unused_fields_may_be_nan() {
        let mut out = Vec::new();
        joint_state(&binding(), &state(&["z", "b", "a"], &[9.0, 2.0, 1.0], &[0.0, 0.2, 0.1]), &mut out).unwrap();
        assert_eq!(out, [(0, 1.0), (1, 2.0), (2, 0.1), (3, 0.2)]);
    }

    #[test]
    fn each_defect_has_its_condition() {
        let mut out = Vec::new();
        let t = binding();
        let e = joint_state(&t, &state(&["a"], &[1.0], &[0.1]), &mut out).unwrap_err();
        assert_eq!(e, Condition::MissingJoint { joint: "b".into() });
        let e = joint_state(&t, &state(&["a", "b"], &[1.0, f64::NAN], &[0.1, 0.2]), &mut out).unwrap_err();
        assert_eq!(e.kind(), "non_finite");
        let e = joint_state(&t, &state(&["a", "b"], &[1.0, 2.0], &[0.1, f64::INFINITY]), &mut out).unwrap_err();
        assert_eq!(e.to_string(), "effort of `b` is inf");
        let e = joint_state(&t, &state(&["a", "b"], &[1.0], &[0.1, 0.2]), &mut out).unwrap_err();
        assert_eq!(e, Condition::LengthMismatch { field: "position".into(), len: 1, names: 2 });
    }

    #[test]
    fn repeated_or_too_many_names_are_refused() {
        let mut out = Vec::new();
        let t = binding();
        let e = joint_state(&t, &state(&["a", "b", "a"], &[1.0, 2.0, 3.0], &[0.1, 0.2, 0.3]), &mut out).unwrap_err();
        assert_eq!(e.kind(), "bad_names");
        let many: Vec<String> = (0..MAX_NAMES + 1).map(|i| format!("j{i}")).collect();
        let big = JointState { name: many, ..JointState::default() };
        assert_eq!(joint_state(&t, &big, &mut out).unwrap_err().kind(), "bad_names");
    }

    #[test]
    fn arrays_need_the_port_size() {
        let p = &binding().ports[0];
        let mut out = Vec::new();
        let m = |data: &[f64]| Float64MultiArray { data: data.to_vec(), ..Default::default() };
        array(p, &m(&[1.0, 0.0]), &mut out).unwrap();
        assert_eq!(out, [(0, 1.0), (1, 0.0)]);
        assert_eq!(array(p, &m(&[1.0]), &mut out).unwrap_err().kind(), "bad_array");
        assert_eq!(array(p, &m(&[1.0, f64::NAN]), &mut out).unwrap_err().kind(), "bad_array");
        let raw = |data: &[i8]| Int8MultiArray { data: data.to_vec(), ..Default::default() };
        int8_array(p, &raw(&[-128, 127]), &mut out).unwrap();
        assert_eq!(out, [(0, -128.0), (1, 127.0)]);
        assert_eq!(int8_array(p, &raw(&[1, 2, 3]), &mut out).unwrap_err().kind(), "bad_array");
    }
}
