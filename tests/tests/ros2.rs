//! The ROS 2 binding on real DDS against an independent peer (Eclipse Cyclone DDS from
//! Python, tests/ros2/): message conformance both ways, the soft-grasping node closing
//! the loop with a fake SVH driver, the safety guard against malformed and stale
//! input, and 1 kHz without loss. Each DDS test re-runs itself inside a private network
//! namespace with only loopback (tests/ros2/netns_run.sh) and refuses to run anywhere
//! else: RustDDS sends discovery on every interface it sees.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use serde_json::Value;

use snnc_tests::workspace;

/// One DDS test at a time: they share the two cores, and timing matters.
static SERIAL: Mutex<()> = Mutex::new(());

const CHILD: &str = "SNNC_ROS2_NETNS";

/// Run `body` inside a fresh loopback-only network namespace: the test re-executes
/// itself there (`--exact name`) and passes when that run passes.
fn in_private_network(name: &str, body: impl FnOnce()) {
    if std::env::var_os(CHILD).is_some() {
        if let Err(e) = snnc_ros2::netns::check_loopback_only() {
            panic!("refusing to run DDS: {e}");
        }
        body();
        return;
    }
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(reason) = dds_test_prerequisite_missing() {
        snnc_tests::skip(name, &reason);
        return;
    }
    let exe = std::env::current_exe().unwrap();
    let child = Command::new(workspace().join("tests/ros2/netns_run.sh"))
        .arg(exe)
        .args([name, "--exact", "--nocapture", "--test-threads=1"])
        .env(CHILD, "1")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("tests/ros2/netns_run.sh (needs unshare and ip)");
    let out = wait(child, 180, name);
    let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    eprintln!("{text}");
    assert!(out.status.success() && text.contains("1 passed"), "{name} in the private network namespace failed");
}

/// What a DDS test needs and this machine lacks, if anything: the Cyclone DDS peer
/// (python3 with cyclonedds), `ip`, and a private network namespace (`unshare`, as root
/// or with CAP_SYS_ADMIN). Required in CI (`CI` set), else the test is skipped with a
/// note, as the Nengo cross-check is.
fn dds_test_prerequisite_missing() -> Option<String> {
    let runs = |program: &str, args: &[&str]| {
        Command::new(program).args(args).stdin(Stdio::null()).stdout(Stdio::null()).stderr(Stdio::null()).status()
    };
    let peer = "the Cyclone DDS peer: python3 -m pip install -r tests/ros2/requirements.txt";
    match runs("python3", &["-c", "import cyclonedds"]) {
        Err(e) => return Some(format!("python3 not found ({e}); it runs {peer}")),
        Ok(s) if !s.success() => return Some(format!("python3 has no cyclonedds; install {peer}")),
        Ok(_) => {}
    }
    if let Err(e) = runs("ip", &["-V"]) {
        return Some(format!("`ip` not found ({e}): tests/ros2/netns_run.sh sets up loopback with it (iproute2)"));
    }
    match runs("unshare", &["--net", "--mount", "--propagation", "private", "true"]) {
        Err(e) => {
            Some(format!("`unshare` not found ({e}): the DDS tests run in a private network namespace (util-linux)"))
        }
        Ok(s) if !s.success() => Some(
            "`unshare --net --mount` failed: a private network namespace needs root (or CAP_SYS_ADMIN)".to_string(),
        ),
        Ok(_) => None,
    }
}

/// Set (to the node's arguments, one per line) when this test binary is started as the
/// soft-grasping node: `softgrasp_node` below runs what the generated `softgrasp_node`
/// binary runs, `snnc_ros2::main::<softgrasp::Network>`, linked into this binary. No
/// second build of the DDS stack with other features.
const NODE_ARGS: &str = "SNNC_ROS2_NODE_ARGS";

/// Not a test of its own: the node, when a DDS test starts this binary as one (see
/// `node_with`); otherwise it does nothing.
#[test]
fn softgrasp_node() {
    run_as_node::<softgrasp::Network>(NODE_ARGS, "softgrasp_node");
}

/// Run `M`'s node (what its generated `<name>` binary runs) and exit, when `env` holds
/// the node's arguments; otherwise do nothing.
fn run_as_node<M: snnc_runtime::Model>(env: &str, name: &str) {
    let Some(args) = std::env::var_os(env) else { return };
    let args: Vec<String> = args.to_string_lossy().lines().map(str::to_string).collect();
    let argv = std::iter::once(name.to_string()).chain(args);
    match snnc_ros2::run_args::<M>(argv) {
        Ok(()) => std::process::exit(0),
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2)
        }
    }
}

/// Set when this test binary is started as the sEMG reflex node (as `NODE_ARGS` for the
/// soft-grasping node).
const EMG_NODE_ARGS: &str = "SNNC_ROS2_EMG_NODE_ARGS";

/// Not a test of its own: the `emg_reflex_node`, when a DDS test starts this binary as one.
#[test]
fn emg_reflex_node() {
    run_as_node::<emg_reflex::Network>(EMG_NODE_ARGS, "emg_reflex_node");
}

/// Set when this test binary is started as the sEMG regression node.
const SEMG_NODE_ARGS: &str = "SNNC_ROS2_SEMG_NODE_ARGS";

/// Not a test of its own: the `semg_regression_node`, when a DDS test starts this binary
/// as one.
#[test]
fn semg_regression_node() {
    run_as_node::<semg_regression::Network>(SEMG_NODE_ARGS, "semg_regression_node");
}

/// Set when this test binary is started as the pointing node.
const POINTING_NODE_ARGS: &str = "SNNC_ROS2_POINTING_NODE_ARGS";

/// Not a test of its own: the `pointing_node`, when a DDS test starts this binary as one.
#[test]
fn pointing_node() {
    run_as_node::<pointing::Network>(POINTING_NODE_ARGS, "pointing_node");
}

/// Wait for `child` at most `secs`, killing it after.
fn wait(mut child: Child, secs: u64, what: &str) -> Output {
    let deadline = Instant::now() + Duration::from_secs(secs);
    loop {
        if child.try_wait().unwrap().is_some() {
            return child.wait_with_output().unwrap();
        }
        if Instant::now() > deadline {
            let _ = child.kill();
            let out = child.wait_with_output().unwrap();
            panic!(
                "{what}: no result within {secs} s\n{}{}",
                String::from_utf8_lossy(&out.stdout),
                String::from_utf8_lossy(&out.stderr)
            );
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn python(script: &str, args: &[&str]) -> Child {
    Command::new("python3")
        .arg(workspace().join("tests/ros2").join(script))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// The node with the shipped configuration and `extra` flags.
fn node(extra: &[&str]) -> Child {
    node_with(&workspace().join("models/ros2/softgrasp_node.toml"), extra)
}

fn node_with(config: &Path, extra: &[&str]) -> Child {
    start_node("softgrasp_node", NODE_ARGS, config, extra)
}

/// This binary as the node `name` (a test function above that runs it when `env` holds
/// its arguments).
fn start_node(name: &str, env: &str, config: &Path, extra: &[&str]) -> Child {
    let mut args = vec!["--config".to_string(), config.display().to_string()];
    args.extend(extra.iter().map(|a| a.to_string()));
    Command::new(std::env::current_exe().unwrap())
        .args([name, "--exact", "--nocapture", "--quiet", "--test-threads=1"])
        .env(env, args.join("\n"))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// Wait for a peer script and require it to succeed.
fn succeeded(child: Child, secs: u64, what: &str) -> Output {
    let out = wait(child, secs, what);
    assert!(out.status.success(), "{what} failed:\n{}", String::from_utf8_lossy(&out.stderr));
    out
}

/// The node's JSON summary (stdout's last line) and its reports (stderr).
fn finished(child: Child, secs: u64, what: &str) -> (Value, String) {
    let out = succeeded(child, secs, what);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    let summary = String::from_utf8_lossy(&out.stdout)
        .lines()
        .last()
        .and_then(|l| serde_json::from_str(l).ok())
        .unwrap_or(Value::Null);
    (summary, err)
}

fn read_json(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn scratch(name: &str) -> PathBuf {
    let dir = workspace().join("target/ros2-tests");
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

mod conformance {
    //! The Rust half of tests/ros2/conformance.py (role `rs`): publish every fixture on
    //! `/snnc_check/rs/<key>`, expect every fixture back on `/snnc_check/py/<key>`.

    use super::*;
    use ros2_client::qos::{Durability, History, WhenFull};
    use ros2_client::{
        Context, MessageTypeName, Name, Node, NodeName, NodeOptions, Publisher, QosProfile, Subscription,
    };
    use snnc_ros2::msg::{self, RosMessage};

    pub struct Lane<T: RosMessage> {
        key: &'static str,
        fixtures: Vec<T>,
        seen: Vec<bool>,
        publisher: Publisher<T>,
        subscription: Subscription<T>,
    }

    fn qos() -> QosProfile {
        QosProfile::publisher_default()
            .reliability_reliable(WhenFull::Wait(Duration::from_millis(100)))
            .durability(Durability::Volatile)
            .history(History::KeepLast { depth: 100 })
    }

    /// One message type's lane, whatever the type.
    pub trait Check {
        fn publish(&self);
        fn receive(&mut self);
        fn complete(&self) -> bool;
        fn missing(&self) -> String;
    }

    impl<T: RosMessage + std::fmt::Debug> Check for Lane<T> {
        fn publish(&self) {
            Lane::publish(self)
        }
        fn receive(&mut self) {
            Lane::receive(self)
        }
        fn complete(&self) -> bool {
            Lane::complete(self)
        }
        fn missing(&self) -> String {
            Lane::missing(self)
        }
    }

    impl<T: RosMessage + std::fmt::Debug> Lane<T> {
        pub fn new(node: &mut Node, fixtures: &Value, key: &'static str) -> Lane<T> {
            let fixtures: Vec<T> =
                serde_json::from_value(fixtures[key].clone()).unwrap_or_else(|e| panic!("fixtures.json `{key}`: {e}"));
            let topic = |side: &str| {
                let name = Name::parse(&format!("/snnc_check/{side}/{key}")).unwrap();
                node.create_topic(&name, MessageTypeName::new(T::PACKAGE, T::NAME), &qos()).unwrap()
            };
            let (out, back) = (topic("rs"), topic("py"));
            Lane {
                key,
                seen: vec![false; fixtures.len()],
                fixtures,
                publisher: node.create_publisher(&out, None).unwrap(),
                subscription: node.create_subscription(&back, None).unwrap(),
            }
        }

        pub fn publish(&self) {
            for f in &self.fixtures {
                let _ = self.publisher.publish(f.clone());
            }
        }

        /// Take what arrived; a message equal to no fixture fails with the differing fields.
        pub fn receive(&mut self) {
            while let Ok(Some((m, _))) = self.subscription.take() {
                // Debug text compares floats bit for bit (-0.0 differs from 0.0).
                match self.fixtures.iter().position(|f| format!("{f:?}") == format!("{m:?}")) {
                    Some(i) => self.seen[i] = true,
                    None => {
                        let got = serde_json::to_value(&m).unwrap();
                        let report: Vec<String> = self
                            .fixtures
                            .iter()
                            .enumerate()
                            .map(|(i, f)| {
                                format!(
                                    "fixture {i}: {}",
                                    differences(&serde_json::to_value(f).unwrap(), &got, "").join("; ")
                                )
                            })
                            .collect();
                        panic!("{}: received a message equal to no fixture: {m:?}\n{}", self.key, report.join("\n"));
                    }
                }
            }
        }

        pub fn complete(&self) -> bool {
            self.seen.iter().all(|&s| s)
        }

        pub fn missing(&self) -> String {
            format!("{}: {:?}", self.key, self.seen)
        }
    }

    /// Paths where two JSON trees differ.
    fn differences(want: &Value, got: &Value, at: &str) -> Vec<String> {
        match (want, got) {
            (Value::Object(a), Value::Object(b)) => a
                .iter()
                .flat_map(|(k, v)| differences(v, b.get(k).unwrap_or(&Value::Null), &format!("{at}.{k}")))
                .collect(),
            (Value::Array(a), Value::Array(b)) if a.len() == b.len() => {
                a.iter().zip(b).enumerate().flat_map(|(i, (x, y))| differences(x, y, &format!("{at}[{i}]"))).collect()
            }
            _ if want == got => Vec::new(),
            _ => vec![format!("{at}: expected {want}, received {got}")],
        }
    }

    pub fn node() -> Node {
        let context = Context::new().unwrap();
        context
            .new_node(NodeName::new("/", "snnc_conformance").unwrap(), NodeOptions::new().enable_rosout(false))
            .unwrap()
    }

    pub fn types_are_named_as_ros_2_names_them() {
        assert_eq!(
            MessageTypeName::new(msg::JointState::PACKAGE, msg::JointState::NAME).dds_msg_type(),
            "sensor_msgs::msg::dds_::JointState_"
        );
    }
}

#[test]
fn every_message_type_crosses_both_ways_field_by_field() {
    in_private_network("every_message_type_crosses_both_ways_field_by_field", || {
        use conformance::Lane;
        use snnc_ros2::msg::{Bool, Float64MultiArray, Int8MultiArray, JointState, JointTrajectory, Time};
        conformance::types_are_named_as_ros_2_names_them();
        let fixtures = read_json(&workspace().join("tests/ros2/fixtures.json"));
        let peer = python("conformance.py", &["--role", "py", "--timeout", "40"]);
        let mut node = conformance::node();
        let mut lanes: Vec<Box<dyn conformance::Check>> = vec![
            Box::new(Lane::<JointState>::new(&mut node, &fixtures, "joint_state")),
            Box::new(Lane::<JointTrajectory>::new(&mut node, &fixtures, "joint_trajectory")),
            Box::new(Lane::<Float64MultiArray>::new(&mut node, &fixtures, "float64_multi_array")),
            Box::new(Lane::<Int8MultiArray>::new(&mut node, &fixtures, "int8_multi_array")),
            Box::new(Lane::<Bool>::new(&mut node, &fixtures, "bool")),
            Box::new(Lane::<Time>::new(&mut node, &fixtures, "time")),
            Box::new(Lane::<snnc_ros2::msg::Duration>::new(&mut node, &fixtures, "duration")),
        ];
        let deadline = Instant::now() + Duration::from_secs(40);
        let mut done_at = None;
        // Publish the whole set every 250 ms until all came back, and 2 s more so the
        // peer completes too.
        while done_at.is_none_or(|at: Instant| at.elapsed() < Duration::from_secs(2)) {
            let missing: Vec<String> = lanes.iter().filter(|l| !l.complete()).map(|l| l.missing()).collect();
            assert!(Instant::now() < deadline, "not every fixture arrived from Cyclone DDS: {missing:?}");
            lanes.iter().for_each(|l| l.publish());
            for _ in 0..25 {
                std::thread::sleep(Duration::from_millis(10));
                lanes.iter_mut().for_each(|l| l.receive());
            }
            if done_at.is_none() && lanes.iter().all(|l| l.complete()) {
                done_at = Some(Instant::now());
            }
        }
        let out = wait(peer, 40, "conformance.py");
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success() && text.contains("\"ok\": true"),
            "the Cyclone DDS side failed:\n{text}\n{}",
            String::from_utf8_lossy(&out.stderr)
        );
    });
}

/// Per joint name, a number from a JSON object.
fn joint(v: &Value, name: &str) -> f64 {
    v[name].as_f64().unwrap_or(f64::NAN)
}

const FLEXION: [&str; 7] = [
    "Right_Hand_Thumb_Flexion",
    "Right_Hand_Index_Finger_Distal",
    "Right_Hand_Index_Finger_Proximal",
    "Right_Hand_Middle_Finger_Distal",
    "Right_Hand_Middle_Finger_Proximal",
    "Right_Hand_Ring_Finger",
    "Right_Hand_Pinky",
];

#[test]
fn a_fake_svh_driver_closes_the_loop_and_the_hand_grasps() {
    in_private_network("a_fake_svh_driver_closes_the_loop_and_the_hand_grasps", || {
        let out = scratch("fake_svh.json");
        let n = node(&["--duration", "8"]);
        // Cylinder grasp (affordance row 0) from 1 s; an object stops the fingers at 0.55 rad.
        let driver = python(
            "fake_svh.py",
            &[
                "--duration",
                "7.5",
                "--activate",
                "1,0,0,0",
                "--activate-at",
                "1.0",
                // Off before the top (5 s): the plain cycle, not a grasp held until released.
                "--activate-until",
                "3.0",
                "--object-stop",
                "0.55",
                "--out",
                out.to_str().unwrap(),
            ],
        );
        succeeded(driver, 60, "fake_svh.py");
        let (summary, reports) = finished(n, 60, "softgrasp_node");
        eprintln!("{reports}\n{summary}");
        let s = read_json(&out);
        assert!(s["commands_received"].as_u64().unwrap() > 500, "{s}");
        // The hand closed onto the object: the largest angle each finger joint reached.
        let trace = s["trace"].as_array().unwrap();
        let peak = |j: &str| trace.iter().map(|r| r[1][j].as_f64().unwrap_or(0.0)).fold(0.0, f64::max);
        let closed: Vec<(&str, f64)> = FLEXION.iter().map(|j| (*j, peak(j))).collect();
        let at_object = closed.iter().filter(|(_, p)| *p > 0.5).count();
        assert!(at_object >= 5, "only {at_object} of 7 finger joints reached the object: {closed:?}");
        // Fingers pressed on the object: efforts rose into the contact range.
        let effort = &s["max_effort"];
        let pressing = FLEXION.iter().filter(|j| joint(effort, j) > 1.0).count();
        assert!(pressing >= 4, "only {pressing} finger joints pressed on the object: {effort}");
        // And the primitive's one cycle ended: the hand reopened.
        let last = &trace.last().unwrap()[1];
        assert!(FLEXION.iter().all(|j| joint(last, j) < 0.3), "hand still closed at the end: {last}");
        assert_eq!(
            summary["conditions"]["non_finite"],
            Value::Null,
            "velocity is NaN on the SVH; it is not bound, so not refused: {summary}"
        );
    });
}

/// Real Myo samples for the sEMG node: from the shipped training recording (libemg's,
/// repetition 2), 1 s of rest, then each of its four gesture classes pressed for 1.5 s
/// with 1.5 s of rest after each, as `t,emg[…]` rows; and when each press starts (s)
/// with its finger.
fn emg_presses() -> (String, Vec<(f64, usize)>) {
    let text = std::fs::read_to_string(workspace().join("models/data/myo_train.csv")).unwrap();
    let rows: Vec<Vec<i8>> =
        text.lines().skip(1).map(|l| l.split(',').skip(1).map(|v| v.parse().unwrap()).collect()).collect();
    // Repetition 2 is rows 6000..9000; a class lasts ~600 rows, rest is the third.
    let rep2 = &rows[6000..9000];
    let of = |finger: Option<usize>| -> Vec<&Vec<i8>> {
        rep2.iter().filter(|r| (0..5).find(|&f| r[8 + f] == 1) == finger).collect()
    };
    let rest = of(None);
    let mut samples: Vec<&Vec<i8>> = rest[..200].to_vec();
    let mut presses = Vec::new();
    for f in 0..4 {
        presses.push((samples.len() as f64 / 200.0, f));
        samples.extend(of(Some(f)).into_iter().skip(100).take(300));
        samples.extend(rest.iter().skip(200 + 50 * f).take(300));
    }
    let mut csv = String::from("t,emg[0],emg[1],emg[2],emg[3],emg[4],emg[5],emg[6],emg[7]\n");
    for (i, r) in samples.iter().enumerate() {
        let v: Vec<String> = r[..8].iter().map(i8::to_string).collect();
        csv.push_str(&format!("{}.{:03},{}\n", i / 200, (i % 200) * 5, v.join(",")));
    }
    (csv, presses)
}

#[test]
fn recorded_emg_over_dds_triggers_one_reflex_per_press_on_the_right_finger() {
    in_private_network("recorded_emg_over_dds_triggers_one_reflex_per_press_on_the_right_finger", || {
        let (csv, presses) = emg_presses();
        let samples = csv.lines().count() as u64 - 1;
        let emg = scratch("emg_presses.csv");
        std::fs::write(&emg, csv).unwrap();
        let out = scratch("fake_svh_emg.json");
        let config = workspace().join("models/ros2/emg_reflex_node.toml");
        let n = start_node("emg_reflex_node", EMG_NODE_ARGS, &config, &["--duration", "17"]);
        const AT: f64 = 1.0;
        let driver = python(
            "fake_svh.py",
            &[
                "--duration",
                "16.5",
                "--rate",
                "200",
                "--activate",
                "",
                "--object-stop",
                "0",
                "--emg",
                emg.to_str().unwrap(),
                "--emg-at",
                &AT.to_string(),
                "--out",
                out.to_str().unwrap(),
            ],
        );
        succeeded(driver, 60, "fake_svh.py");
        let (summary, reports) = finished(n, 60, "emg_reflex_node");
        eprintln!("{reports}\n{summary}");
        let s = read_json(&out);
        assert_eq!(s["emg_sent"].as_u64().unwrap(), samples, "every recorded sample was sent");
        // Each finger's first reflex joint (range from the robot table's reflex rows).
        let joints =
            [("Thumb_Flexion", 0.3), ("Index_Finger_Distal", 0.9), ("Middle_Finger_Distal", 0.9), ("Ring_Finger", 0.7)];
        let trace = s["trace"].as_array().unwrap();
        for (f, (j, hi)) in joints.iter().enumerate() {
            let name = format!("Right_Hand_{j}");
            let q: Vec<(f64, f64)> =
                trace.iter().map(|r| (r[0].as_f64().unwrap(), r[1][&name].as_f64().unwrap_or(0.0))).collect();
            // Flexes: rises past half the range, then back below a quarter.
            let mut flexes = Vec::new();
            let mut up = false;
            for &(t, x) in &q {
                if !up && x > 0.5 * hi {
                    up = true;
                    flexes.push(t);
                } else if up && x < 0.25 * hi {
                    up = false;
                }
            }
            let press = AT + presses.iter().find(|p| p.1 == f).unwrap().0;
            assert_eq!(flexes.len(), 1, "{name}: flexes at {flexes:?} for one press at {press:.2} s");
            assert!(
                flexes[0] > press && flexes[0] < press + 2.0,
                "{name}: flex at {:.2} s, press at {press:.2} s",
                flexes[0]
            );
            let peak = q.iter().filter(|(t, _)| *t > press && *t < press + 2.5).map(|p| p.1).fold(0.0, f64::max);
            assert!(peak >= 0.9 * hi, "{name}: peak {peak} of {hi}");
        }
        // The pinky is never pressed: it never flexes.
        let pinky = trace.iter().map(|r| r[1]["Right_Hand_Pinky"].as_f64().unwrap_or(0.0)).fold(0.0, f64::max);
        assert!(pinky < 0.35, "the pinky flexed to {pinky}");
    });
}

/// The shipped model's third training cycle (real Myo sEMG: rest 1 s, close 1.4 s, rest
/// 0.4 s, open 1.4 s) as `t,emg[…]` rows, and when the close starts (s).
fn semg_cycle() -> (String, f64) {
    let text = std::fs::read_to_string(workspace().join("models/data/semg_cycles.csv")).unwrap();
    let mut csv = String::from("t,emg[0],emg[1],emg[2],emg[3],emg[4],emg[5],emg[6],emg[7]\n");
    for (i, l) in text.lines().skip(1 + 2 * 840).take(840).enumerate() {
        let emg: Vec<&str> = l.split(',').skip(1).take(8).collect();
        csv.push_str(&format!("{}.{:03},{}\n", i / 200, (i % 200) * 5, emg.join(",")));
    }
    (csv, 1.0)
}

#[test]
fn recorded_emg_over_dds_closes_the_ub_hand_during_the_close_and_opens_it_after() {
    in_private_network("recorded_emg_over_dds_closes_the_ub_hand_during_the_close_and_opens_it_after", || {
        let (csv, close) = semg_cycle();
        let samples = csv.lines().count() as u64 - 1;
        let emg = scratch("semg_cycle.csv");
        std::fs::write(&emg, csv).unwrap();
        let out = scratch("emg_streamer.json");
        let config = workspace().join("models/ros2/semg_regression_node.toml");
        let n = start_node("semg_regression_node", SEMG_NODE_ARGS, &config, &["--duration", "7"]);
        const AT: f64 = 1.0;
        let streamer = python(
            "emg_streamer.py",
            &[
                "--duration",
                "6.5",
                "--emg",
                emg.to_str().unwrap(),
                "--emg-at",
                &AT.to_string(),
                "--grasp",
                "1,0,0",
                "--out",
                out.to_str().unwrap(),
            ],
        );
        succeeded(streamer, 60, "emg_streamer.py");
        let (summary, reports) = finished(n, 60, "semg_regression_node");
        eprintln!("{reports}\n{summary}");
        let s = read_json(&out);
        assert_eq!(s["emg_sent"].as_u64().unwrap(), samples, "every recorded sample was sent");
        // The power grasp's index MCP (synergy weight 1.2 at full closure, ub_hand.toml).
        let q: Vec<(f64, f64)> = s["trace"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| (r[0].as_f64().unwrap(), r[1]["index_mcp"].as_f64().unwrap_or(0.0)))
            .collect();
        assert!(!q.is_empty(), "no command arrived");
        let peak =
            |from: f64, to: f64| q.iter().filter(|(t, _)| *t >= from && *t < to).map(|p| p.1).fold(0.0, f64::max);
        let start = AT + close;
        // Before the close: open; during it: closed to most of the synergy; after the
        // rest and during the open: open again.
        assert!(peak(AT + 0.3, start) < 0.3, "before the close: {}", peak(AT + 0.3, start));
        assert!(peak(start + 0.5, start + 1.4) > 0.8, "during the close: {}", peak(start + 0.5, start + 1.4));
        assert!(peak(start + 2.3, start + 3.2) < 0.3, "during the open: {}", peak(start + 2.3, start + 3.2));
    });
}

#[test]
fn malformed_and_stale_joint_states_hold_the_last_safe_command() {
    in_private_network("malformed_and_stale_joint_states_hold_the_last_safe_command", || {
        let out = scratch("bad_peer.json");
        // The node outlasts the peer's 9 s schedule by 2 s: a peer slow to start on a
        // loaded machine (a second of Python imports) still has every phase answered.
        let n = node(&["--duration", "11", "--timeout-ms", "100"]);
        let peer = python("bad_peer.py", &["--out", out.to_str().unwrap()]);
        succeeded(peer, 60, "bad_peer.py");
        let (summary, reports) = finished(n, 60, "softgrasp_node");
        eprintln!("{reports}\n{summary}");
        let r = read_json(&out);
        let hold = r["hold"].as_array().unwrap();
        let commands = r["commands"].as_array().unwrap();
        let held_during = |a: f64, b: f64| {
            hold.iter()
                .filter(|h| h[0].as_f64().unwrap() > a && h[0].as_f64().unwrap() < b)
                .map(|h| h[1].as_bool().unwrap())
                .collect::<Vec<_>>()
        };
        let mut bad_seconds = 0.0;
        for phase in r["phases"].as_array().unwrap() {
            let (kind, a, b) =
                (phase["kind"].as_str().unwrap(), phase["start"].as_f64().unwrap(), phase["end"].as_f64().unwrap());
            if kind == "good" {
                // Settled inside a good phase: not holding.
                let h = held_during(a + 0.2, b);
                assert!(!h.is_empty() && h.iter().all(|x| !x), "{kind} {a}..{b}: hold {h:?}");
                continue;
            }
            // A bad phase (after the stale timeout for `stale`): holding, and every command
            // is the same: one the node sent just before the hold began.
            let from = if kind == "stale" { a + 0.2 } else { a + 0.05 };
            let h = held_during(from, b);
            assert!(!h.is_empty() && h.iter().all(|x| *x), "{kind} {a}..{b}: hold {h:?}");
            let cmds: Vec<&Value> = commands
                .iter()
                .filter(|c| c[0].as_f64().unwrap() > from && c[0].as_f64().unwrap() < b)
                .map(|c| &c[2])
                .collect();
            assert!(cmds.len() > 10, "{kind}: {} commands", cmds.len());
            assert!(cmds.windows(2).all(|w| w[0] == w[1]), "{kind}: the held command changed");
            let before: Vec<&Value> = commands
                .iter()
                .filter(|c| c[0].as_f64().unwrap() > a - 0.1 && c[0].as_f64().unwrap() <= from)
                .map(|c| &c[2])
                .collect();
            assert!(before.contains(&cmds[0]), "{kind}: the held command is not the last one sent before the hold");
            bad_seconds += b - from;
        }
        // The network did not step while holding.
        let (ticks, steps) = (summary["ticks"].as_f64().unwrap(), summary["steps"].as_f64().unwrap());
        assert!(steps < ticks - 0.9 * bad_seconds * 1000.0, "{steps} steps in {ticks} ticks, {bad_seconds} s held");
        let c = &summary["conditions"];
        for kind in ["missing_joint", "non_finite", "length_mismatch", "undecodable"] {
            assert!(c[kind].as_u64().unwrap_or(0) >= 30, "{kind} not counted: {c}");
        }
        assert!(c["stale"].as_u64().unwrap_or(0) >= 1, "{c}");
        // Reported once per onset, not once per message.
        for (what, want) in [
            ("joint `Right_Hand_Index_Finger_Proximal` missing", 1),
            ("position of `Right_Hand_Thumb_Flexion` is NaN", 1),
            ("effort of `Right_Hand_Pinky` is inf", 1),
            ("8 position values for 9 names", 1),
            ("undecodable sample", 1),
        ] {
            let n = reports.lines().filter(|l| l.contains("refused") && l.contains(what)).count();
            assert_eq!(n, want, "`{what}` in\n{reports}");
        }
        // Stale: the silent phase, and the end of the run.
        let stale = reports.lines().filter(|l| l.contains("no valid message for") && l.contains("holding [")).count();
        assert!((1..=2).contains(&stale), "{stale} stale reports in\n{reports}");
        // Every command within the robot table's joint limits.
        let robot =
            snnc_ros2::robot::Robot::load(&workspace().join("models/tables/schunk_svh.toml"), "joints").unwrap();
        for c in commands {
            for (name, v) in c[1].as_array().unwrap().iter().zip(c[2].as_array().unwrap()) {
                let j = robot.joint(name.as_str().unwrap()).unwrap();
                let v = v.as_f64().unwrap();
                assert!(v >= j.lower.unwrap() && v <= j.upper.unwrap(), "{} = {v}", j.name);
            }
        }
    });
}

#[test]
fn one_kilohertz_both_ways_without_loss() {
    in_private_network("one_kilohertz_both_ways_without_loss", || {
        let out = scratch("flood.json");
        // The node publishes every step (1 kHz) and stops before the peer stops listening.
        // Domain 3 and a left hand (the model's joints are the right hand's): nothing
        // arrives unless the domain id and the joint prefix are applied.
        let config = scratch("flood_node.toml");
        let shipped = std::fs::read_to_string(workspace().join("models/ros2/softgrasp_node.toml")).unwrap();
        let table = workspace().join("models/tables/schunk_svh.toml");
        // Commands stamped with the wall clock, so the peer can measure their latency.
        let text = shipped.replace(
            "robot_table = \"../tables/schunk_svh.toml\"",
            &format!("robot_table = {:?}\ncommand_stamp = \"now\"", table.display().to_string()),
        );
        assert!(text.contains("command_stamp"), "the shipped configuration has no robot_table line");
        std::fs::write(&config, text).unwrap();
        let n = node_with(
            &config,
            &[
                "--duration",
                "6",
                "--publish-rate-hz",
                "1000",
                "--timeout-ms",
                "1000",
                "--domain-id",
                "3",
                "--joint-prefix",
                "Left_Hand_",
            ],
        );
        let peer = python(
            "flood.py",
            &[
                "--count",
                "3000",
                "--rate",
                "1000",
                "--depth",
                "100",
                "--linger",
                "4",
                "--domain",
                "3",
                "--prefix",
                "Left_Hand_",
                "--out",
                out.to_str().unwrap(),
            ],
        );
        succeeded(peer, 60, "flood.py");
        let (summary, reports) = finished(n, 60, "softgrasp_node");
        let f = read_json(&out);
        eprintln!("{reports}\nnode: {summary}\npeer: {f}");
        assert_eq!(summary["received"]["/joint_states"], 3000, "Cyclone -> node lost samples");
        let published = summary["published"]["/right_hand/joint_trajectory"].as_u64().unwrap();
        assert!(published > 3000, "{summary}");
        assert_eq!(f["received"].as_u64().unwrap(), published, "node -> Cyclone lost samples");
        assert!(f["achieved_rate_hz"].as_f64().unwrap() > 990.0, "{f}");
        let names: Vec<&str> = f["joint_names"].as_array().unwrap().iter().map(|n| n.as_str().unwrap()).collect();
        assert!(names.len() == 9 && names.iter().all(|n| n.starts_with("Left_Hand_")), "{names:?}");
        let conditions = summary["conditions"].as_object().unwrap();
        assert!(
            conditions.keys().all(|k| ["holds", "stale"].contains(&k.as_str())),
            "refused during the flood: {conditions:?}"
        );
        eprintln!(
            "latency (one way, not gated): Cyclone -> node p50 {} µs p99 {} µs; node -> Cyclone p50 {} µs p99 {} µs; node late ticks {}",
            summary["latency_us"]["/joint_states"]["p50"],
            summary["latency_us"]["/joint_states"]["p99"],
            f["latency_us"]["p50"],
            f["latency_us"]["p99"],
            summary["late_ticks"]
        );
    });
}

#[test]
fn the_node_refuses_to_start_beside_another_interface() {
    in_private_network("the_node_refuses_to_start_beside_another_interface", || {
        // A veth pair: interfaces that exist only inside this namespace.
        let ok = Command::new("ip")
            .args(["link", "add", "snncdummy0", "type", "veth", "peer", "name", "snncdummy1"])
            .status()
            .is_ok_and(|s| s.success());
        assert!(ok, "cannot add a veth pair in the namespace");
        let out = wait(node(&["--duration", "1"]), 30, "softgrasp_node");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{err}");
        assert!(err.contains("snncdummy0") && err.contains("other than loopback"), "{err}");
    });
}

/// Without the `ros2` feature, neither the compiler nor a generated crate pulls in DDS.
#[test]
fn without_the_feature_nothing_depends_on_rustdds() {
    // Not during a DDS test: cargo's CPU use would disturb its timing.
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let tree = |args: &[&str]| {
        let out = Command::new(env!("CARGO"))
            .current_dir(workspace())
            .args(["tree", "--locked", "--offline", "-e", "normal", "--prefix", "none"])
            .args(args)
            .output()
            .unwrap();
        assert!(out.status.success(), "cargo tree {args:?}: {}", String::from_utf8_lossy(&out.stderr));
        String::from_utf8_lossy(&out.stdout).into_owned()
    };
    let generated = snnc_tests::SHIPPED_MODELS.map(|model| model.replace('_', "-"));
    for package in ["snnc", "snnc-runtime"].into_iter().chain(generated.iter().map(String::as_str)) {
        let t = tree(&["-p", package]);
        assert!(
            t.contains(package) && !t.contains("rustdds") && !t.contains("ros2-client"),
            "{package} depends on DDS:\n{t}"
        );
    }
    // The check can fail: with the feature, DDS is there.
    assert!(tree(&["-p", "softgrasp", "--features", "ros2"]).contains("rustdds"));
}

/// The shipped node configurations bind their models (no DDS: configuration, robot
/// table and plan only).
#[test]
fn shipped_node_configurations_bind_their_models() {
    use snnc_ros2::{config::Config, node::Core, robot::Robot};
    fn plan<M: snnc_runtime::Model>(file: &str) -> String {
        let config = Config::load(&workspace().join("models/ros2").join(file)).unwrap();
        let robot = Robot::load(config.robot_table.as_ref().unwrap(), &config.robot_joints).unwrap();
        let core = Core::<M>::new(&config, Some(&robot), 0.008).unwrap_or_else(|e| panic!("{file}: {e}"));
        format!("{:?}", core.plan)
    }
    let p = plan::<softgrasp::Network>("softgrasp_node.toml");
    assert!(
        p.contains("/joint_states")
            && p.contains("/right_hand/joint_trajectory")
            && p.contains("/softgrasp/affordance"),
        "{p}"
    );
    // The adaptive model has the same ports: one configuration serves both.
    assert_eq!(plan::<softgrasp_adaptive::Network>("softgrasp_node.toml"), p);
    let p = plan::<emg_reflex::Network>("emg_reflex_node.toml");
    assert!(p.contains("/myo_raw/emg") && p.contains("Int8MultiArray"), "{p}");
    let p = plan::<semg_regression::Network>("semg_regression_node.toml");
    assert!(p.contains("/gforce/emg") && p.contains("/ub_hand/joint_trajectory"), "{p}");
}

#[test]
fn a_fake_arm_over_dds_points_where_the_generated_crate_points_offline() {
    in_private_network("a_fake_arm_over_dds_points_where_the_generated_crate_points_offline", || {
        // Seed 002 on the wire: a peer that plays the arm publishes the target (0.5, 0.5)
        // and follows the node's joint trajectories. The node steps while the target is
        // fresh (`gate_topics`), so its motion is the offline one step for step: the last
        // command must be the generated crate's own, and point within the offline error.
        let arm = arm_sim::Arm::shipped().unwrap();
        let target = [0.5, 0.5];
        let mut net = pointing::Network::boxed();
        net.inputs.target = target;
        let offline = (0..13_000).map(|_| net.step().command).last().unwrap();
        let start: Vec<String> = arm.start().iter().map(f64::to_string).collect();
        let out = scratch("fake_arm.json");
        let config = workspace().join("models/ros2/pointing_node.toml");
        let n = start_node("pointing_node", POINTING_NODE_ARGS, &config, &["--duration", "16"]);
        let peer = python(
            "fake_arm.py",
            &[
                "--duration",
                "15.5",
                "--target",
                "0.5,0.5",
                "--joints",
                &arm.names().join(","),
                "--start",
                &start.join(","),
                "--out",
                out.to_str().unwrap(),
            ],
        );
        succeeded(peer, 60, "fake_arm.py");
        let (summary, reports) = finished(n, 60, "pointing_node");
        eprintln!("{reports}\n{summary}");
        let s = read_json(&out);
        assert_eq!(s["unknown_joints"], 0, "the node commands the arm table's joints by name");
        let steps = summary["steps"].as_f64().unwrap();
        assert!(steps > 11_500.0, "{steps} steps: the motion (about 11 s) must have ended");
        let last: Vec<f64> = arm.names().iter().map(|j| s["final_command"][j].as_f64().unwrap()).collect();
        // Equal to the last digit JSON carries (serde_json's parser may round the last
        // bit; a spike is 0.005 rad).
        for (j, (got, want)) in arm.names().iter().zip(last.iter().zip(offline)) {
            assert!((got - want).abs() < 1e-12, "{j}: {got} over DDS, {want} offline");
        }
        let mm = arm.board.error(&arm.ray(&last), &arm.board.point(target[0], target[1])).unwrap() * 1e3;
        assert!(mm < 30.0, "points {mm:.1} mm from the target");
        let pos: Vec<f64> = arm.names().iter().map(|j| s["final_position"][j].as_f64().unwrap()).collect();
        assert!(pos.iter().zip(&last).all(|(p, c)| (p - c).abs() < 1e-3), "the arm arrived: {pos:?} for {last:?}");
    });
}
