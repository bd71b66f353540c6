//! The node on DDS: configuration and flags, topics from the plan, and the step loop at
//! the model's rate on the monotonic clock.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use clap::Parser;
use ros2_client::{
    qos::{Durability, History, WhenFull},
    Context, MessageTypeName, Name, Node, NodeName, NodeOptions, Publisher, QosProfile, Subscription,
};
use snnc_runtime::Model;

use crate::binding::{MsgKind, Plan};
use crate::config::{CommandStamp, Config, Reliability};
use crate::msg::{Bool, Float64MultiArray, Int8MultiArray, JointState, JointTrajectory, RosMessage, Time};
use crate::node::{Core, Outgoing};
use crate::robot::Robot;
use crate::stats::Latency;

/// Command-line flags; each overrides the configuration file's key of the same name.
#[derive(Debug, Clone, Default, Parser)]
#[command(about = "The network as a ROS 2 node (see docs/ros2.md)")]
pub struct Options {
    /// Node configuration (TOML): topics, joint prefix, QoS, rates, safe pose, parameters.
    #[arg(long)]
    pub config: Option<PathBuf>,
    #[arg(long)]
    pub domain_id: Option<u16>,
    /// Steps per second (default: the model's 1/dt).
    #[arg(long)]
    pub rate_hz: Option<f64>,
    /// Publications per second (default: every step).
    #[arg(long)]
    pub publish_rate_hz: Option<f64>,
    /// Stop after this many seconds (default: until SIGINT or SIGTERM).
    #[arg(long)]
    pub duration: Option<f64>,
    /// Joint names on the wire: the robot table's prefix replaced by this one.
    #[arg(long)]
    pub joint_prefix: Option<String>,
    /// No valid sensor message for this long holds the outputs.
    #[arg(long)]
    pub timeout_ms: Option<f64>,
    /// Rename a model topic on the wire: `--topic /joint_states=/left_hand/joint_states`.
    #[arg(long = "topic", value_name = "MODEL=WIRE")]
    pub topics: Vec<String>,
    /// KeepLast depth of every topic.
    #[arg(long)]
    pub qos_depth: Option<i32>,
    /// Best-effort instead of reliable delivery.
    #[arg(long)]
    pub best_effort: bool,
    /// Start even when interfaces other than loopback are up (on the robot's network).
    #[arg(long)]
    pub allow_network: bool,
    /// Print the topic bindings and exit without starting DDS.
    #[arg(long)]
    pub print_plan: bool,
}

/// The `<model>_node` binary's `main` (`src/bin/node.rs` of a generated crate).
pub fn main<M: Model>() -> ExitCode {
    match run_args::<M>(std::env::args_os()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}

/// The node with command-line arguments given (the first is the program name); a usage
/// error or `--help` prints and exits, as `main` does.
pub fn run_args<M: Model>(args: impl IntoIterator<Item = impl Into<std::ffi::OsString> + Clone>) -> Result<(), String> {
    run::<M>(&Options::parse_from(args))
}

fn settings(opts: &Options) -> Result<(Config, Option<Robot>), String> {
    let mut c = match &opts.config {
        Some(p) => Config::load(p)?,
        None => Config::default(),
    };
    c.domain_id = opts.domain_id.unwrap_or(c.domain_id);
    c.rate_hz = opts.rate_hz.or(c.rate_hz);
    c.publish_rate_hz = opts.publish_rate_hz.or(c.publish_rate_hz);
    c.duration_s = opts.duration.or(c.duration_s);
    c.timeout_ms = opts.timeout_ms.unwrap_or(c.timeout_ms);
    if let Some(p) = &opts.joint_prefix {
        c.joint_prefix = Some(p.clone());
    }
    for t in &opts.topics {
        let (from, to) = t.split_once('=').ok_or_else(|| format!("--topic {t}: expected MODEL=WIRE"))?;
        c.topics.insert(from.into(), to.into());
    }
    c.qos.depth = opts.qos_depth.unwrap_or(c.qos.depth);
    if opts.best_effort {
        c.qos.reliability = Reliability::BestEffort;
    }
    c.validate()?;
    let robot = match &c.robot_table {
        Some(p) => Some(Robot::load(p, &c.robot_joints)?),
        None => None,
    };
    Ok((c, robot))
}

fn describe(plan: &Plan) -> String {
    let mut s = String::new();
    for (dir, topics) in [("subscribes", &plan.inputs), ("publishes", &plan.outputs)] {
        for t in topics {
            let ports: Vec<String> = t.ports.iter().map(|p| format!("{} <-> {}", p.port, p.field)).collect();
            s += &format!("{dir} {} [{}]: {}\n", t.topic, t.kind.name(), ports.join(", "));
            for p in t.ports.iter().filter(|p| !p.joints.is_empty()).take(1) {
                s += &format!("  joints: {}\n", p.joints.join(", "));
            }
        }
    }
    s
}

enum Sub {
    State(Subscription<JointState>),
    Array(Subscription<Float64MultiArray>),
    Int8(Subscription<Int8MultiArray>),
    Bool(Subscription<Bool>),
}

enum Pub {
    Trajectory(Publisher<JointTrajectory>),
    State(Publisher<JointState>),
    Array(Publisher<Float64MultiArray>),
    Bool(Publisher<Bool>),
}

struct Wire {
    node: Node,
    qos: QosProfile,
}

impl Wire {
    fn topic<T: RosMessage>(&mut self, name: &str) -> Result<ros2_client::dds::rustdds::Topic, String> {
        let n = Name::parse(name).map_err(|e| format!("topic `{name}`: {e:?}"))?;
        self.node
            .create_topic(&n, MessageTypeName::new(T::PACKAGE, T::NAME), &self.qos)
            .map_err(|e| format!("topic `{name}`: {e:?}"))
    }

    fn subscribe<T: RosMessage>(&mut self, name: &str) -> Result<Subscription<T>, String> {
        let t = self.topic::<T>(name)?;
        self.node.create_subscription::<T>(&t, None).map_err(|e| format!("subscription `{name}`: {e:?}"))
    }

    fn publish_on<T: RosMessage>(&mut self, name: &str) -> Result<Publisher<T>, String> {
        let t = self.topic::<T>(name)?;
        self.node.create_publisher::<T>(&t, None).map_err(|e| format!("publisher `{name}`: {e:?}"))
    }
}

/// Samples taken per topic per tick at most.
const DRAIN: usize = 4096;

/// Run the node until the duration ends or a signal arrives; print a JSON summary.
pub fn run<M: Model>(opts: &Options) -> Result<(), String> {
    let (config, robot) = settings(opts)?;
    let rate = config.rate_hz.unwrap_or(1.0 / M::DT);
    let publish_rate = config.publish_rate_hz.unwrap_or(rate).min(rate);
    let every = ((rate / publish_rate).round() as u64).max(1);
    let mut core = Core::<M>::new(&config, robot.as_ref(), every as f64 / rate)?;
    if opts.print_plan {
        print!("{}", describe(&core.plan));
        return Ok(());
    }
    if !opts.allow_network {
        crate::netns::check_loopback_only()?;
    }
    let stop = Arc::new(AtomicBool::new(false));
    let flag = stop.clone();
    ctrlc::set_handler(move || flag.store(true, Ordering::SeqCst)).map_err(|e| format!("signal handler: {e}"))?;

    let context = Context::with_options(ros2_client::ContextOptions::new().domain_id(config.domain_id))
        .map_err(|e| format!("DDS participant: {e:?}"))?;
    let node_name = NodeName::new("/", M::NAME).map_err(|e| format!("node name `{}`: {e:?}", M::NAME))?;
    let node =
        context.new_node(node_name, NodeOptions::new().enable_rosout(false)).map_err(|e| format!("node: {e:?}"))?;
    let reliability = match config.qos.reliability {
        Reliability::Reliable => QosProfile::publisher_default().reliability_reliable(WhenFull::Fail),
        Reliability::BestEffort => QosProfile::publisher_default().reliability_best_effort(),
    };
    let qos =
        reliability.durability(Durability::Volatile).history(History::KeepLast { depth: config.qos.depth as usize });
    let mut wire = Wire { node, qos };
    let mut subs = Vec::new();
    for t in &core.plan.inputs {
        subs.push(match t.kind {
            MsgKind::JointState => Sub::State(wire.subscribe(&t.topic)?),
            MsgKind::Float64MultiArray => Sub::Array(wire.subscribe(&t.topic)?),
            MsgKind::Int8MultiArray => Sub::Int8(wire.subscribe(&t.topic)?),
            MsgKind::Bool => Sub::Bool(wire.subscribe(&t.topic)?),
            MsgKind::JointTrajectory => return Err(format!("{}: JointTrajectory is an output type", t.topic)),
        });
    }
    let mut pubs = Vec::new();
    for t in &core.plan.outputs {
        pubs.push(match t.kind {
            MsgKind::JointTrajectory => Pub::Trajectory(wire.publish_on(&t.topic)?),
            MsgKind::JointState => Pub::State(wire.publish_on(&t.topic)?),
            MsgKind::Float64MultiArray => Pub::Array(wire.publish_on(&t.topic)?),
            MsgKind::Bool => Pub::Bool(wire.publish_on(&t.topic)?),
            MsgKind::Int8MultiArray => return Err(format!("{}: Int8MultiArray is an input type", t.topic)),
        });
    }
    let status = match &config.status_topic {
        Some(t) => Some(wire.publish_on::<Bool>(t)?),
        None => None,
    };
    let params = match &config.params_topic {
        Some(t) => Some(wire.subscribe::<Float64MultiArray>(t)?),
        None => None,
    };
    eprint!(
        "{}: {} neurons, {rate} Hz, publishing every {every} steps, domain {}\n{}",
        M::NAME,
        M::NEURONS,
        config.domain_id,
        describe(&core.plan)
    );

    // Per input and output topic, in plan order (no string keys in the loop).
    let mut received = vec![0u64; subs.len()];
    let mut published = vec![0u64; pubs.len()];
    let mut status_published = 0u64;
    let mut latency: Vec<Latency> = subs.iter().map(|_| Latency::default()).collect();
    let mut failures = 0u64;
    let mut outgoing = Vec::new();
    let period = Duration::from_secs_f64(1.0 / rate);
    let start = Instant::now();
    let end = config.duration_s.map(|s| start + Duration::from_secs_f64(s));
    let mut next = start;
    let (mut ticks, mut late) = (0u64, 0u64);
    while !stop.load(Ordering::SeqCst) && end.is_none_or(|e| Instant::now() < e) {
        let now = Instant::now();
        let wall = Time::now();
        for (i, s) in subs.iter().enumerate() {
            // A bounded drain: a flooding peer cannot starve the step.
            for _ in 0..DRAIN {
                let got = match s {
                    Sub::State(s) => take(s, |m| {
                        latency[i].add(wall.to_nanos().saturating_sub(m.header.stamp.to_nanos()) as f64 / 1e3);
                        core.receive_joint_state(i, &m, now, wall)
                    }),
                    Sub::Array(s) => take(s, |m| core.receive_array(i, &m)),
                    Sub::Int8(s) => take(s, |m| core.receive_int8(i, &m)),
                    Sub::Bool(s) => take(s, |m| core.receive_bool(i, &m)),
                };
                match got {
                    Ok(true) => received[i] += 1,
                    Ok(false) => break,
                    Err(e) => {
                        core.undecodable(i, e, now);
                        break;
                    }
                }
            }
        }
        if let Some(p) = &params {
            for _ in 0..DRAIN {
                match take(p, |m| core.receive_params(&m)) {
                    Ok(true) => {}
                    Ok(false) => break,
                    Err(e) => {
                        core.undecodable_params(e);
                        break;
                    }
                }
            }
        }
        core.tick(now);
        if ticks % every == 0 {
            let stamp = match config.command_stamp {
                CommandStamp::Zero => Time::default(),
                CommandStamp::Now => Time::now(),
            };
            core.messages(stamp, Time::now(), &mut outgoing);
            for m in outgoing.drain(..) {
                let i = m.topic();
                let r = send(&pubs[i], m);
                match r {
                    Ok(()) => published[i] += 1,
                    Err(e) => {
                        failures += 1;
                        if failures == 1 {
                            eprintln!("{}: publish failed: {e} (counted, reported once)", core.plan.outputs[i].topic);
                        }
                    }
                }
            }
            if let Some(s) = &status {
                if s.publish(Bool { data: core.holding() }).is_ok() {
                    status_published += 1;
                }
            }
        }
        for r in core.reports.drain(..) {
            eprintln!("{}: t={:.3} s: {r}", M::NAME, now.duration_since(start).as_secs_f64());
        }
        ticks += 1;
        next += period;
        let after = Instant::now();
        if after > next + period {
            // More than a period behind: skip ahead instead of bursting steps.
            late += 1;
            next = after;
        } else if next > after {
            std::thread::sleep(next - after);
        }
    }
    let elapsed = start.elapsed().as_secs_f64();
    let by_topic = |topics: &[crate::binding::TopicBinding], n: &[u64]| -> BTreeMap<String, u64> {
        topics.iter().zip(n).map(|(t, &n)| (t.topic.clone(), n)).collect()
    };
    let mut published = by_topic(&core.plan.outputs, &published);
    if let Some(t) = &config.status_topic {
        published.insert(t.clone(), status_published);
    }
    let summary = serde_json::json!({
        "model": M::NAME,
        "ticks": ticks,
        "steps": core.steps(),
        "seconds": elapsed,
        "tick_rate_hz": ticks as f64 / elapsed.max(1e-9),
        "late_ticks": late,
        "holding_at_exit": core.holding(),
        "received": by_topic(&core.plan.inputs, &received),
        "published": published,
        "publish_failures": failures,
        "conditions": core.counters,
        "latency_us": core.plan.inputs.iter().zip(&latency).filter(|(t, _)| t.kind == MsgKind::JointState).map(|(t, l)| (t.topic.clone(), l.json())).collect::<BTreeMap<_, _>>(),
    });
    println!("{summary}");
    Ok(())
}

/// Take one sample: `Ok(true)` handled, `Ok(false)` none waiting, `Err` undecodable.
fn take<T: RosMessage>(s: &Subscription<T>, mut handle: impl FnMut(T)) -> Result<bool, String> {
    match s.take() {
        Ok(Some((m, _info))) => {
            handle(m);
            Ok(true)
        }
        Ok(None) => Ok(false),
        Err(e) => Err(format!("{e}")),
    }
}

/// Publish `m` on `p` (built from the same plan entry, so the types agree).
fn send(p: &Pub, m: Outgoing) -> Result<(), String> {
    match (p, m) {
        (Pub::Trajectory(p), Outgoing::Trajectory(_, m)) => p.publish(m).map_err(|e| e.to_string()),
        (Pub::State(p), Outgoing::State(_, m)) => p.publish(m).map_err(|e| e.to_string()),
        (Pub::Array(p), Outgoing::Array(_, m)) => p.publish(m).map_err(|e| e.to_string()),
        (Pub::Bool(p), Outgoing::Bool(_, m)) => p.publish(m).map_err(|e| e.to_string()),
        _ => Err("message type does not match the topic".into()),
    }
}

#[cfg(test)]
mod tests {
    use crate::testmodel::Toy;

    #[test]
    fn a_generated_node_binary_compiles_against_this_api() {
        // `src/bin/node.rs` of every generated crate is `fn main() -> ExitCode {
        // ::snnc_ros2::main::<model::Network>() }`: this is its type.
        let main: fn() -> std::process::ExitCode = crate::main::<Toy>;
        let run = |args: Vec<String>| crate::run_args::<Toy>(args);
        let _ = (main, run);
    }
}
