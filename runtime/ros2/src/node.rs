//! The node without DDS: messages in, one step per tick, messages out, and the safety
//! rules. Holding: while a sensor topic (JointState, or one of `gate_topics`) is
//! missing, stale or refused, the network does not step (its integrators would wind up
//! on stale feedback) and the outputs repeat the last safe command, or the configured
//! safe pose.

use std::collections::BTreeMap;
use std::time::{Duration, Instant};

use snnc_runtime::Model;

use crate::binding::{MsgKind, Plan, TopicBinding};
use crate::config::Config;
use crate::guard::{self, Condition};
use crate::msg::{self, Float64MultiArray, JointState, JointTrajectory, JointTrajectoryPoint, Time};
use crate::robot::Robot;

/// A message to publish on output topic `topic` (an index into `Plan::outputs`).
#[derive(Debug, Clone, PartialEq)]
pub enum Outgoing {
    Trajectory(usize, JointTrajectory),
    State(usize, JointState),
    Array(usize, Float64MultiArray),
    Bool(usize, msg::Bool),
}

impl Outgoing {
    /// Its index in `Plan::outputs`.
    pub fn topic(&self) -> usize {
        match self {
            Outgoing::Trajectory(i, _) | Outgoing::State(i, _) | Outgoing::Array(i, _) | Outgoing::Bool(i, _) => *i,
        }
    }
}

#[derive(Debug, Default)]
struct Sensor {
    last_ok: Option<Instant>,
    condition: Option<Condition>,
    /// When this topic last reported each kind of event (a condition, or `valid`), and
    /// how many reports were held back since: a peer alternating good and bad messages
    /// gets a line a second, not one per message; a new kind is always reported.
    last_report: BTreeMap<String, (Instant, u64)>,
}

/// Reports per sensor topic at most this often.
const REPORT_EVERY: Duration = Duration::from_secs(1);

pub struct Core<M: Model> {
    net: Box<M>,
    pub plan: Plan,
    outputs: Vec<f64>,
    /// Per output channel: the range commands are clamped to.
    limits: Vec<(f64, f64)>,
    safe_pose: Vec<Option<f64>>,
    /// The last outputs published while healthy: what holding repeats.
    last_safe: Vec<Option<f64>>,
    sensors: Vec<Sensor>,
    /// Per input topic: whether it gates stepping (JointState inputs, and `gate_topics`).
    gated: Vec<bool>,
    timeout: Duration,
    max_stamp_age_ns: Option<i64>,
    time_from_start: msg::Duration,
    /// Per parameter: the range values are limited to (declared, and the driver's
    /// effort limit for `effort_params`).
    param_range: Vec<(f64, f64)>,
    holding: bool,
    steps: u64,
    /// Refused messages and other events, by kind.
    pub counters: BTreeMap<String, u64>,
    /// Reports not yet printed (each condition once per onset).
    pub reports: Vec<String>,
    reported: Vec<String>,
    scratch: Vec<(usize, f64)>,
}

impl<M: Model> Core<M> {
    pub fn new(config: &Config, robot: Option<&Robot>, publish_period: f64) -> Result<Core<M>, String> {
        let plan = Plan::of::<M>(config, robot)?;
        let n_out = M::OUTPUT_CHANNELS.len();
        let mut limits = vec![(f64::NEG_INFINITY, f64::INFINITY); n_out];
        let mut safe_pose = vec![None; n_out];
        let mut known_pose = Vec::new();
        for t in &plan.outputs {
            for p in &t.ports {
                for (k, wire) in p.joints.iter().enumerate() {
                    let ch = p.first_channel + k;
                    let label = M::OUTPUT_CHANNELS[ch].label.unwrap_or(wire);
                    let joint = robot.and_then(|r| r.joint(label));
                    let angle = matches!(p.field.as_str(), "position" | "positions");
                    if angle {
                        match joint.map(|j| (j.lower, j.upper)) {
                            Some((Some(lo), Some(hi))) => limits[ch] = (lo, hi),
                            _ => {
                                return Err(format!(
                                    "output `{}` commands joint `{label}`, which has no `lower` and `upper` in the robot table{}",
                                    p.port,
                                    if robot.is_none() { " (set `robot_table` in the configuration)" } else { "" }
                                ))
                            }
                        }
                        // Named as on the wire or as in the model's table.
                        for name in [wire.as_str(), label] {
                            if let Some(&v) = config.safe_pose.get(name) {
                                safe_pose[ch] = Some(v.clamp(limits[ch].0, limits[ch].1));
                                known_pose.push(name.to_string());
                            }
                        }
                    } else if p.field == "effort" {
                        let Some(e) = joint.and_then(|j| j.effort_limit) else {
                            return Err(format!(
                                "output `{}` sends an effort to joint `{label}`, which has no `effort_limit` in the robot table",
                                p.port
                            ));
                        };
                        limits[ch] = (-e, e);
                    }
                }
            }
        }
        if let Some(j) = config.safe_pose.keys().find(|j| !known_pose.contains(j)) {
            return Err(format!("[safe_pose] `{j}`: no commanded joint of that name"));
        }
        config.validate()?;
        let mut param_range: Vec<(f64, f64)> = M::PARAMS.iter().map(|p| (p.min, p.max)).collect();
        for base in &config.effort_params {
            let mut found = false;
            for (p, range) in M::PARAMS.iter().zip(&mut param_range) {
                let Some(joint) = p
                    .path
                    .strip_prefix(base.as_str())
                    .and_then(|r| r.strip_prefix('['))
                    .and_then(|r| r.strip_suffix(']'))
                else {
                    continue;
                };
                found = true;
                let limit = robot.and_then(|r| r.joint(joint)).and_then(|j| j.effort_limit);
                let Some(limit) = limit else {
                    return Err(format!(
                        "effort_params: `{}` needs an effort_limit for joint `{joint}` in the robot table",
                        p.path
                    ));
                };
                range.0 = range.0.max(-limit);
                range.1 = range.1.min(limit);
                if range.0 > range.1 {
                    return Err(format!(
                        "effort_params: `{}` is declared at least {}, above the driver's limit {limit}",
                        p.path, p.min
                    ));
                }
            }
            if !found {
                return Err(format!("effort_params: the model has no parameter `{base}[<joint>]`"));
            }
        }
        if let Some(t) = config.gate_topics.iter().find(|t| !plan.inputs.iter().any(|i| &i.topic == *t)) {
            return Err(format!("gate_topics: `{t}` is not an input topic of this node"));
        }
        let gated = plan
            .inputs
            .iter()
            .map(|t| t.kind == MsgKind::JointState || config.gate_topics.contains(&t.topic))
            .collect();
        let mut net = snnc_runtime::zeroed::boxed_zeroed::<M>();
        net.init();
        let mut core = Core {
            net,
            sensors: plan.inputs.iter().map(|_| Sensor::default()).collect(),
            gated,
            plan,
            outputs: vec![0.0; n_out],
            limits,
            param_range,
            safe_pose,
            last_safe: vec![None; n_out],
            timeout: Duration::from_secs_f64(config.timeout_ms / 1e3),
            max_stamp_age_ns: config.max_stamp_age_ms.map(|ms| (ms * 1e6) as i64),
            time_from_start: msg::Duration::from_secs_f64(
                config.time_from_start_ms.map_or(publish_period, |ms| ms / 1e3),
            ),
            holding: true,
            steps: 0,
            counters: BTreeMap::new(),
            reports: Vec::new(),
            reported: Vec::new(),
            scratch: Vec::new(),
        };
        for (name, &v) in &config.params {
            core.set_param(name, v).map_err(|e| format!("[params] {e}"))?;
        }
        Ok(core)
    }

    pub fn holding(&self) -> bool {
        self.holding
    }

    pub fn steps(&self) -> u64 {
        self.steps
    }

    fn count(&mut self, kind: &str) {
        *self.counters.entry(kind.to_string()).or_default() += 1;
    }

    /// Report `text` once per `key` (a topic and condition kind).
    fn report_once(&mut self, key: String, text: String) {
        if !self.reported.contains(&key) {
            self.reported.push(key);
            self.reports.push(text);
        }
    }

    /// Set parameter `name`, limited to its declared range and, for `effort_params`, to
    /// the driver's effort limit.
    pub fn set_param(&mut self, name: &str, value: f64) -> Result<(), String> {
        let Some(i) = M::PARAMS.iter().position(|p| p.path == name) else {
            let known: Vec<&str> = M::PARAMS.iter().map(|p| p.path).collect();
            return Err(format!("no parameter `{name}` (parameters: {})", known.join(", ")));
        };
        if !value.is_finite() {
            return Err(format!("`{name}` = {value}: must be finite"));
        }
        let (lo, hi) = self.param_range[i];
        let v = value.max(lo).min(hi);
        if v != value {
            self.count("param_clamped");
            self.reports.push(format!("parameter `{name}` = {value} limited to {v} (range {lo}..{hi})"));
        }
        self.net.set_param(i, v).map_err(|e| format!("parameter `{name}`: {e}"))
    }

    /// Set an input channel. The plan matched every channel to the model, so an index out
    /// of range is a bug in the binding: counted and reported, never dropped silently.
    fn set_channel(&mut self, ch: usize, v: f64) {
        if let Err(e) = self.net.set_channel(ch, v) {
            self.count("channel_out_of_range");
            self.reports.push(format!("input channel {e}"));
        }
    }

    /// A sensor message on input topic `i`, arrived at `now` (monotonic), `wall` by the
    /// wall clock (for `max_stamp_age_ms`).
    pub fn receive_joint_state(&mut self, i: usize, m: &JointState, now: Instant, wall: Time) {
        let mut scratch = std::mem::take(&mut self.scratch);
        let age = wall.to_nanos().saturating_sub(m.header.stamp.to_nanos());
        let result = match self.max_stamp_age_ns {
            Some(max) if age > max => Err(Condition::OldStamp { age_ms: age as f64 / 1e6 }),
            _ => guard::joint_state(&self.plan.inputs[i], m, &mut scratch),
        };
        match result {
            Ok(()) => {
                for &(ch, v) in &scratch {
                    self.set_channel(ch, v);
                }
                self.sensor_valid(i, now);
            }
            Err(c) => self.refuse(i, c, now),
        }
        self.scratch = scratch;
    }

    /// A valid message on gating topic `i`: fresh again, and reported when it ends a
    /// condition other than the initial wait.
    fn sensor_valid(&mut self, i: usize, now: Instant) {
        let s = &mut self.sensors[i];
        s.last_ok = Some(now);
        if let Some(c) = s.condition.take() {
            if !matches!(c, Condition::Waiting) {
                let text = format!("{}: valid again (was: {c})", self.plan.inputs[i].topic);
                self.sensor_report(i, "valid".into(), now, text);
            }
        }
    }

    /// Report `text` for sensor topic `i`, each `kind` (a report key) at most once per `REPORT_EVERY`.
    fn sensor_report(&mut self, i: usize, kind: String, now: Instant, text: String) {
        let log = &mut self.sensors[i].last_report;
        let held_back = match log.get_mut(&kind) {
            Some((at, n)) if now.saturating_duration_since(*at) < REPORT_EVERY => {
                *n += 1;
                return;
            }
            Some((_, n)) => std::mem::take(n),
            None => 0,
        };
        log.insert(kind, (now, 0));
        self.reports.push(if held_back > 0 { format!("{text} ({held_back} similar reports held back)") } else { text });
    }

    pub fn receive_array(&mut self, i: usize, m: &Float64MultiArray) {
        self.receive_vector(i, |p, out| guard::array(p, m, out));
    }

    pub fn receive_int8(&mut self, i: usize, m: &msg::Int8MultiArray) {
        self.receive_vector(i, |p, out| guard::int8_array(p, m, out));
    }

    /// A vector message on input topic `i`: `check` fills the channels or refuses it.
    fn receive_vector(
        &mut self,
        i: usize,
        check: impl FnOnce(&crate::binding::PortBinding, &mut Vec<(usize, f64)>) -> Result<(), Condition>,
    ) {
        let mut scratch = std::mem::take(&mut self.scratch);
        let now = Instant::now();
        match check(&self.plan.inputs[i].ports[0], &mut scratch) {
            Ok(()) => {
                for &(ch, v) in &scratch {
                    self.set_channel(ch, v);
                }
                if self.gated[i] {
                    self.sensor_valid(i, now);
                }
            }
            Err(c) => self.refuse(i, c, now),
        }
        self.scratch = scratch;
    }

    pub fn receive_bool(&mut self, i: usize, m: &msg::Bool) {
        let ch = self.plan.inputs[i].ports[0].first_channel;
        self.set_channel(ch, if m.data { 1.0 } else { 0.0 });
    }

    /// A sample on input topic `i` that DDS could not decode.
    pub fn undecodable(&mut self, i: usize, error: String, now: Instant) {
        self.refuse(i, Condition::Undecodable { error }, now);
    }

    /// A sample on the parameter topic that DDS could not decode.
    pub fn undecodable_params(&mut self, error: String) {
        self.count("bad_params");
        self.report_once("params undecodable".into(), format!("parameters: undecodable sample ({error}); ignored"));
    }

    /// Parameters by name: `layout.dim[k].label` = `data[k]`.
    pub fn receive_params(&mut self, m: &Float64MultiArray) {
        if m.layout.dim.len() != m.data.len() {
            self.count("bad_params");
            self.report_once(
                "params".into(),
                format!("parameters: {} labels for {} values; ignored", m.layout.dim.len(), m.data.len()),
            );
            return;
        }
        for (d, &v) in m.layout.dim.iter().zip(&m.data) {
            if let Err(e) = self.set_param(&d.label, v) {
                self.count("bad_params");
                self.report_once(format!("params {}", d.label), format!("parameters: {e}; ignored"));
            }
        }
    }

    fn refuse(&mut self, i: usize, c: Condition, now: Instant) {
        self.count(c.kind());
        let t = &self.plan.inputs[i];
        let sensor = self.gated[i];
        let text = format!(
            "{}: refused {} ({c}); {}",
            t.topic,
            t.kind.name(),
            if sensor { "holding" } else { "previous value kept" }
        );
        if sensor {
            if self.sensors[i].condition.as_ref().map(Condition::report_key) != Some(c.report_key()) {
                let text = format!("{text} [{} so far]", self.counters[c.kind()]);
                self.sensor_report(i, c.report_key(), now, text);
            }
            self.sensors[i].condition = Some(c);
        } else {
            let key = format!("{} {}", t.topic, c.kind());
            self.report_once(key, text);
        }
    }

    /// One tick of the step loop: staleness, then a step unless holding.
    pub fn tick(&mut self, now: Instant) {
        for (i, t) in self.plan.inputs.iter().enumerate() {
            if !self.gated[i] {
                continue;
            }
            let s = &mut self.sensors[i];
            match (s.last_ok, &s.condition) {
                (None, None) => {
                    s.condition = Some(Condition::Waiting);
                    self.reports.push(format!("{}: waiting for the first valid message; holding", t.topic));
                }
                (Some(at), None) if now.saturating_duration_since(at) > self.timeout => {
                    let c = Condition::Stale { age_ms: now.saturating_duration_since(at).as_secs_f64() * 1e3 };
                    *self.counters.entry(c.kind().into()).or_default() += 1;
                    self.reports.push(format!("{}: {c}; holding [{} so far]", t.topic, self.counters[c.kind()]));
                    s.condition = Some(c);
                }
                _ => {}
            }
        }
        let hold = self.sensors.iter().any(|s| s.condition.is_some());
        if hold != self.holding {
            self.reports.push(if hold {
                "holding the last safe command".into()
            } else {
                "inputs valid: stepping".into()
            });
            if hold {
                self.count("holds");
            }
        }
        self.holding = hold;
        if hold {
            for (o, (pose, last)) in self.outputs.iter_mut().zip(self.safe_pose.iter().zip(&self.last_safe)) {
                *o = pose.or(*last).unwrap_or(f64::NAN);
            }
            return;
        }
        self.net.advance();
        self.steps += 1;
        self.net.output_values(&mut self.outputs);
        let mut non_finite = 0;
        for ((o, &(lo, hi)), last) in self.outputs.iter_mut().zip(&self.limits).zip(&self.last_safe) {
            if o.is_finite() {
                *o = o.clamp(lo, hi);
            } else {
                // Never publish a non-finite command; repeat the last one.
                *o = last.unwrap_or(f64::NAN);
                non_finite += 1;
            }
        }
        if non_finite > 0 {
            self.count("non_finite_output");
        }
    }

    /// The output messages to publish now: trajectories stamped `command_stamp`, other
    /// messages `now`. A topic is left out while holding when nothing safe is known for it
    /// yet. While healthy, what is published becomes the command a hold repeats.
    pub fn messages(&mut self, command_stamp: Time, now: Time, out: &mut Vec<Outgoing>) {
        out.clear();
        for (i, t) in self.plan.outputs.iter().enumerate() {
            if let Some(m) = self.message(i, t, command_stamp, now) {
                out.push(m);
            }
        }
        if !self.holding {
            for (last, &o) in self.last_safe.iter_mut().zip(&self.outputs) {
                if o.is_finite() {
                    *last = Some(o);
                }
            }
        }
    }

    fn message(&self, i: usize, t: &TopicBinding, command_stamp: Time, now: Time) -> Option<Outgoing> {
        let values = |first: usize, size: usize| -> Option<Vec<f64>> {
            let v = &self.outputs[first..first + size];
            v.iter().all(|x| x.is_finite()).then(|| v.to_vec())
        };
        let stamp = if t.kind == MsgKind::JointTrajectory { command_stamp } else { now };
        let header = msg::Header { stamp, frame_id: String::new() };
        Some(match t.kind {
            MsgKind::JointTrajectory => {
                let mut point = JointTrajectoryPoint { time_from_start: self.time_from_start, ..Default::default() };
                // Ports on one topic name the same joints (checked by `Plan::of`).
                let names = &t.ports[0].joints;
                for p in &t.ports {
                    let v = values(p.first_channel, p.size)?;
                    match p.field.as_str() {
                        "positions" => point.positions = v,
                        "velocities" => point.velocities = v,
                        "accelerations" => point.accelerations = v,
                        _ => point.effort = v,
                    }
                }
                Outgoing::Trajectory(i, JointTrajectory { header, joint_names: names.clone(), points: vec![point] })
            }
            MsgKind::JointState => {
                let mut m = JointState { header, name: t.ports[0].joints.clone(), ..Default::default() };
                for p in &t.ports {
                    let v = values(p.first_channel, p.size)?;
                    match p.field.as_str() {
                        "position" => m.position = v,
                        "velocity" => m.velocity = v,
                        _ => m.effort = v,
                    }
                }
                Outgoing::State(i, m)
            }
            MsgKind::Float64MultiArray => {
                let p = &t.ports[0];
                Outgoing::Array(i, Float64MultiArray { data: values(p.first_channel, p.size)?, ..Default::default() })
            }
            MsgKind::Bool => Outgoing::Bool(i, msg::Bool { data: values(t.ports[0].first_channel, 1)?[0] > 0.5 }),
            // Input only (refused as an output by `Plan::of`).
            MsgKind::Int8MultiArray => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testmodel::{toy_robot, Toy};

    fn state(pos: [f64; 2]) -> JointState {
        JointState {
            name: vec!["R_b".into(), "R_a".into()],
            position: vec![pos[1], pos[0]],
            velocity: vec![f64::NAN; 2],
            effort: vec![0.0, 0.0],
            ..Default::default()
        }
    }

    fn command(core: &mut Core<Toy>) -> Option<Vec<f64>> {
        let mut out = Vec::new();
        core.messages(Time::default(), Time::default(), &mut out);
        out.into_iter().find_map(|m| match m {
            Outgoing::Trajectory(_, t) => Some(t.points[0].positions.clone()),
            _ => None,
        })
    }

    #[test]
    fn steps_on_valid_input_and_clamps_commands_to_the_joint_limits() {
        let robot = toy_robot();
        let mut core = Core::<Toy>::new(&Config::default(), Some(&robot), 0.008).unwrap();
        let t0 = Instant::now();
        core.tick(t0);
        assert!(core.holding());
        assert_eq!(command(&mut core), None, "nothing safe is known before the first valid input");
        // The toy commands twice the position it reads; joint a's upper limit is 1.0.
        core.receive_joint_state(0, &state([0.7, 0.2]), t0, Time::default());
        core.tick(t0);
        assert!(!core.holding());
        assert_eq!(command(&mut core), Some(vec![1.0, 0.4]));
    }

    #[test]
    fn refused_and_stale_input_hold_the_last_safe_command_and_report_once() {
        let robot = toy_robot();
        let mut core = Core::<Toy>::new(&Config::default(), Some(&robot), 0.008).unwrap();
        let t0 = Instant::now();
        core.receive_joint_state(0, &state([0.1, 0.2]), t0, Time::default());
        core.tick(t0);
        let safe = command(&mut core).unwrap();
        let mut nan = state([0.3, 0.3]);
        nan.position[0] = f64::NAN;
        core.reports.clear();
        for _ in 0..5 {
            core.receive_joint_state(0, &nan, t0, Time::default());
            core.tick(t0);
            assert!(core.holding());
            assert_eq!(command(&mut core).unwrap(), safe);
        }
        assert_eq!(core.counters["non_finite"], 5);
        assert_eq!(core.reports.iter().filter(|r| r.contains("refused")).count(), 1, "{:?}", core.reports);
        core.receive_joint_state(0, &state([0.3, 0.3]), t0, Time::default());
        core.tick(t0);
        assert!(!core.holding());
        assert_eq!(command(&mut core).unwrap(), vec![0.6, 0.6]);
        // Nothing for longer than the timeout (100 ms).
        core.tick(t0 + Duration::from_millis(150));
        assert!(core.holding());
        assert_eq!(core.counters["stale"], 1);
        core.tick(t0 + Duration::from_millis(250));
        assert_eq!(core.counters["stale"], 1, "one stale episode");
        assert_eq!(command(&mut core).unwrap(), vec![0.6, 0.6]);
    }

    #[test]
    fn a_gate_topic_is_waited_for_and_holds_when_stale_as_a_sensor_does() {
        let robot = toy_robot();
        let bad = Config { gate_topics: vec!["/nope".into()], ..Config::default() };
        let e = Core::<Toy>::new(&bad, Some(&robot), 0.008).err().unwrap();
        assert!(e.contains("`/nope` is not an input topic"), "{e}");
        let c = Config { gate_topics: vec!["/go".into()], timeout_ms: 100.0, ..Config::default() };
        let mut core = Core::<Toy>::new(&c, Some(&robot), 0.008).unwrap();
        let go = core.plan.inputs.iter().position(|t| t.topic == "/go").unwrap();
        let t0 = Instant::now();
        core.receive_joint_state(0, &state([0.1, 0.2]), t0, Time::default());
        core.tick(t0);
        assert!(core.holding(), "no /go yet");
        assert!(core.reports.iter().any(|r| r.contains("/go: waiting")), "{:?}", core.reports);
        core.receive_array(go, &Float64MultiArray { data: vec![1.0], ..Default::default() });
        core.tick(Instant::now());
        assert!(!core.holding(), "both fresh: stepping");
        // Joint states keep coming, /go stops: stale after the timeout.
        let later = Instant::now() + Duration::from_millis(150);
        core.receive_joint_state(0, &state([0.1, 0.2]), later, Time::default());
        core.tick(later);
        assert!(core.holding());
        assert_eq!(core.counters["stale"], 1);
    }

    #[test]
    fn old_stamps_are_refused_when_asked_and_reports_are_rate_limited() {
        let robot = toy_robot();
        let c = Config { max_stamp_age_ms: Some(50.0), ..Config::default() };
        let mut core = Core::<Toy>::new(&c, Some(&robot), 0.008).unwrap();
        let t0 = Instant::now();
        let mut m = state([0.1, 0.2]);
        m.header.stamp = Time::from_nanos(1_000_000_000);
        core.receive_joint_state(0, &m, t0, Time::from_nanos(1_020_000_000));
        core.tick(t0);
        assert!(!core.holding(), "20 ms old");
        core.receive_joint_state(0, &m, t0, Time::from_nanos(1_080_000_000));
        core.tick(t0);
        assert!(core.holding(), "80 ms old");
        assert_eq!(core.counters["old_stamp"], 1);
        // Alternating good and bad messages within a second: one line, not one per message.
        core.reports.clear();
        let mut nan = state([0.1, 0.2]);
        nan.position[1] = f64::NAN;
        for _ in 0..50 {
            core.receive_joint_state(0, &state([0.1, 0.2]), t0, Time::default());
            core.receive_joint_state(0, &nan, t0, Time::default());
        }
        let lines = |reports: &[String], what: &str| reports.iter().filter(|r| r.contains(what)).count();
        assert_eq!(
            (lines(&core.reports, "is NaN); holding"), lines(&core.reports, "valid again")),
            (1, 1),
            "{:?}",
            core.reports
        );
        assert_eq!(core.counters["non_finite"], 50);
        // A different defect within the second is a new report.
        let mut inf = state([0.1, 0.2]);
        inf.effort[0] = f64::INFINITY;
        core.receive_joint_state(0, &inf, t0, Time::default());
        assert_eq!(lines(&core.reports, "effort of `R_b` is inf"), 1, "{:?}", core.reports);
    }

    #[test]
    fn a_configured_safe_pose_replaces_the_last_command_while_holding() {
        let robot = toy_robot();
        let mut c = Config::default();
        c.safe_pose.insert("R_a".into(), 5.0);
        let mut core = Core::<Toy>::new(&c, Some(&robot), 0.008).unwrap();
        core.tick(Instant::now());
        assert_eq!(command(&mut core), None, "joint b has no safe pose and no last command");
        c.safe_pose.insert("R_b".into(), 0.3);
        let mut core = Core::<Toy>::new(&c, Some(&robot), 0.008).unwrap();
        core.tick(Instant::now());
        assert_eq!(command(&mut core), Some(vec![1.0, 0.3]), "safe pose clamped to the limits");
        c.safe_pose.insert("R_z".into(), 0.3);
        assert!(Core::<Toy>::new(&c, Some(&robot), 0.008).err().unwrap().contains("R_z"));
    }

    #[test]
    fn parameters_are_limited_to_their_range_and_unknown_ones_refused() {
        let robot = toy_robot();
        let mut core = Core::<Toy>::new(&Config::default(), Some(&robot), 0.008).unwrap();
        core.set_param("gain", 9.0).unwrap();
        assert_eq!(core.counters["param_clamped"], 1);
        assert!(core.set_param("gains", 1.0).unwrap_err().contains("parameters: gain"));
        let m = Float64MultiArray {
            layout: msg::MultiArrayLayout {
                dim: vec![msg::MultiArrayDimension { label: "nope".into(), size: 1, stride: 1 }],
                data_offset: 0,
            },
            data: vec![1.0],
        };
        core.receive_params(&m);
        assert_eq!(core.counters["bad_params"], 1);
    }

    #[test]
    fn effort_parameters_never_exceed_the_driver_limit() {
        // `gain` is not indexed by joint; `effort[R_a]` (declared 0..5) is.
        let robot = toy_robot();
        let c = Config { effort_params: vec!["gain".into()], ..Config::default() };
        assert!(Core::<Toy>::new(&c, Some(&robot), 0.008).err().unwrap().contains("no parameter `gain[<joint>]`"));
        let c = Config { effort_params: vec!["effort".into()], ..Config::default() };
        let mut core = Core::<Toy>::new(&c, Some(&robot), 0.008).unwrap();
        core.set_param("effort[R_a]", 1.7).unwrap();
        assert_eq!(core.net.effort, 1.0, "declared max 5, driver limit 1");
        assert_eq!(core.counters["param_clamped"], 1);
    }

    #[test]
    fn joint_commands_need_limits_in_the_robot_table() {
        let e = Core::<Toy>::new(&Config::default(), None, 0.008).err().unwrap();
        assert!(e.contains("robot_table"), "{e}");
    }
}
