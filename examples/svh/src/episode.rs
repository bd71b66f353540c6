//! The closed loop: a grasp controller (a compiled network, or the reference simulator)
//! reads the hand's positions and efforts, its commands drive the hand, every
//! millisecond. Joints are matched by name, never by index.

use crate::hand::Hand;
use snnc_runtime::Model;

/// A grasp controller with the soft-grasping models' interface: inputs `activate`
/// (per affordance), `position` and `effort` (per joint), output `command` (per joint),
/// parameters `effort_target[joint]`.
pub trait Controller {
    /// Step in seconds.
    fn dt(&self) -> f64;
    /// Row names of an input or output (`activate`, `position`, `effort`, `command`).
    fn rows(&self, port: &str) -> Vec<String>;
    /// The channel of row `row` of input `port`, for `set_input` (resolved once, not per step).
    fn input(&self, port: &str, row: usize) -> Option<usize>;
    /// Set an input channel; it holds until set again.
    fn set_input(&mut self, channel: usize, value: f64);
    /// Set a run-time parameter by its model path; false when there is none.
    fn set_param(&mut self, path: &str, value: f64) -> bool;
    /// Advance one step; `command` receives the `command` output.
    fn step(&mut self, command: &mut [f64]);
    /// Probe columns and this step's values.
    fn probe_columns(&self) -> Vec<String>;
    fn probe_values(&self, out: &mut [f64]);
}

/// Any compiled network (`snnc_runtime::Model`) as a controller.
pub struct Compiled<M: Model> {
    pub net: Box<M>,
    outputs: Vec<f64>,
    command: Vec<usize>,
}

impl<M: Model> Compiled<M> {
    pub fn new() -> Compiled<M> {
        let mut net = snnc_runtime::zeroed::boxed_zeroed::<M>();
        net.init();
        let command = (0..M::OUTPUT_CHANNELS.len()).filter(|&i| M::OUTPUT_CHANNELS[i].input == "command").collect();
        Compiled { net, outputs: vec![0.0; M::OUTPUT_CHANNELS.len()], command }
    }
}

impl<M: Model> Default for Compiled<M> {
    fn default() -> Self {
        Self::new()
    }
}

fn label(c: &snnc_runtime::Channel) -> String {
    c.label.map_or_else(|| c.index.to_string(), str::to_string)
}

impl<M: Model> Controller for Compiled<M> {
    fn dt(&self) -> f64 {
        M::DT
    }

    fn rows(&self, port: &str) -> Vec<String> {
        let chans = M::INPUT_CHANNELS.iter().chain(M::OUTPUT_CHANNELS);
        chans.filter(|c| c.input == port).map(label).collect()
    }

    fn input(&self, port: &str, row: usize) -> Option<usize> {
        M::INPUT_CHANNELS.iter().position(|c| c.input == port && c.index == row)
    }

    fn set_input(&mut self, channel: usize, value: f64) {
        // Channels come from `input`, which found them in `M::INPUT_CHANNELS`.
        let in_range = self.net.set_channel(channel, value);
        debug_assert!(in_range.is_ok());
    }

    fn set_param(&mut self, path: &str, value: f64) -> bool {
        match M::PARAMS.iter().position(|p| p.path == path) {
            Some(i) => self.net.set_param(i, value).is_ok(),
            None => false,
        }
    }

    fn step(&mut self, command: &mut [f64]) {
        self.net.advance();
        self.net.output_values(&mut self.outputs);
        for (c, &i) in command.iter_mut().zip(&self.command) {
            *c = self.outputs[i];
        }
    }

    fn probe_columns(&self) -> Vec<String> {
        M::PROBE_COLUMNS.iter().map(|s| s.to_string()).collect()
    }

    fn probe_values(&self, out: &mut [f64]) {
        self.net.probe_values(out);
    }
}

/// When each affordance's activation signal is on: `(affordance, from, to)` in seconds.
#[derive(Debug, Clone, Default)]
pub struct Scenario {
    pub activations: Vec<(String, f64, f64)>,
    /// Effort targets set at the start: `(joint, value)`.
    pub effort_targets: Vec<(String, f64)>,
    pub duration: f64,
}

impl Scenario {
    /// One grasp held until released: the signal on from `Timing::START` until
    /// `timing.release()`, run until the hand has reopened and rested 1 s. A hold of 0
    /// ends the signal at the top: the paper's plain cycle.
    pub fn held(affordance: &str, timing: Timing) -> Scenario {
        Scenario::held_repeated(affordance, 1, timing)
    }

    /// `n` held grasps of the same affordance, `timing.every()` apart.
    pub fn held_repeated(affordance: &str, n: usize, timing: Timing) -> Scenario {
        let every = timing.every();
        let activations = (0..n).map(|k| {
            let at = k as f64 * every;
            (affordance.to_string(), at + Timing::START, at + timing.release())
        });
        Scenario { activations: activations.collect(), effort_targets: vec![], duration: n as f64 * every }
    }
}

/// When a held grasp's phases happen (s from the grasp's start), from the affordance's
/// period T and the hold time (std/primitives.snn: `hand_primitive`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Timing {
    pub period: f64,
    /// How long the hand holds at the top of the cycle before the signal goes off.
    pub hold: f64,
}

impl Timing {
    /// The activation signal goes on.
    pub const START: f64 = 0.1;
    /// The oscillator's slowest reopening half-cycle (`slowest` / 2, std/oscillator.snn).
    pub const LONGEST_REOPENING: f64 = 4.0;

    /// The top of the cycle (u = 1), T/2 after the start.
    pub fn top(&self) -> f64 {
        Timing::START + self.period / 2.0
    }

    /// The signal goes off and the hand starts to reopen.
    pub fn release(&self) -> f64 {
        self.top() + self.hold
    }

    /// The hand is open again: the second half-cycle after the release.
    pub fn reopened(&self) -> f64 {
        self.release() + (self.period / 2.0).min(Timing::LONGEST_REOPENING)
    }

    /// From one grasp's start to the next: reopened and 1 s at rest.
    pub fn every(&self) -> f64 {
        self.reopened() + 1.0
    }
}

/// One step of the loop, in the hand's joint order.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    pub t: f64,
    pub position: Vec<f64>,
    pub effort: Vec<f64>,
    pub command: Vec<f64>,
    pub probes: Vec<f64>,
}

/// A finished run.
#[derive(Debug, Clone)]
pub struct Run {
    pub joints: Vec<String>,
    pub probe_columns: Vec<String>,
    pub samples: Vec<Sample>,
    pub crushed_at: Option<f64>,
    pub peak_force: f64,
}

/// Index of each of `names` in `of`, by name.
pub fn match_names(names: &[String], of: &[String], what: &str) -> Result<Vec<usize>, String> {
    names.iter().map(|n| of.iter().position(|o| o == n).ok_or_else(|| format!("{what}: no joint `{n}`"))).collect()
}

/// Run `scenario` with `ctl` driving `hand`. Feedback measured after step k is the
/// controller's input at step k+1 (one step of transport delay, as through a driver).
pub fn run(ctl: &mut dyn Controller, hand: &mut Hand, scenario: &Scenario) -> Result<Run, String> {
    let joints = hand.names();
    let dt = ctl.dt();
    let pos_map = match_names(&ctl.rows("position"), &joints, "controller input `position`")?;
    let eff_map = match_names(&ctl.rows("effort"), &joints, "controller input `effort`")?;
    let cmd_rows = ctl.rows("command");
    let cmd_map = match_names(&cmd_rows, &joints, "controller output `command`")?;
    let affordances = ctl.rows("activate");
    let channels = |port: &str, rows: usize| -> Result<Vec<usize>, String> {
        (0..rows)
            .map(|r| ctl.input(port, r).ok_or_else(|| format!("controller input `{port}` has no row {r}")))
            .collect()
    };
    let act_ch = channels("activate", affordances.len())?;
    let pos_ch = channels("position", pos_map.len())?;
    let eff_ch = channels("effort", eff_map.len())?;
    let mut acts = Vec::new();
    for (a, from, to) in &scenario.activations {
        let i = affordances
            .iter()
            .position(|x| x == a)
            .ok_or_else(|| format!("no affordance `{a}`; the controller has {}", affordances.join(", ")))?;
        acts.push((i, *from, *to));
    }
    for (j, v) in &scenario.effort_targets {
        if !ctl.set_param(&format!("effort_target[{j}]"), *v) {
            return Err(format!("joint `{j}` has no effort target"));
        }
    }
    let probe_columns = ctl.probe_columns();
    let mut probes = vec![0.0; probe_columns.len()];
    let mut raw = vec![0.0; cmd_rows.len()];
    // Until the controller speaks, the driver holds the open hand.
    let mut command: Vec<f64> = hand.joints.iter().map(|j| j.q).collect();
    let steps = (scenario.duration / dt).round() as u64;
    let mut samples = Vec::with_capacity(steps as usize);
    let mut fb = hand.feedback();
    for k in 1..=steps {
        let t0 = (k - 1) as f64 * dt;
        for (a, &ch) in act_ch.iter().enumerate() {
            let on = acts.iter().any(|&(i, from, to)| i == a && t0 >= from && t0 < to);
            ctl.set_input(ch, f64::from(u8::from(on)));
        }
        for (&ch, &j) in pos_ch.iter().zip(&pos_map) {
            ctl.set_input(ch, fb.position[j]);
        }
        for (&ch, &j) in eff_ch.iter().zip(&eff_map) {
            ctl.set_input(ch, fb.effort[j]);
        }
        ctl.step(&mut raw);
        for (row, &j) in cmd_map.iter().enumerate() {
            command[j] = raw[row];
        }
        hand.step(&command, dt);
        fb = hand.feedback();
        ctl.probe_values(&mut probes);
        samples.push(Sample {
            t: k as f64 * dt,
            position: fb.position.clone(),
            effort: fb.effort.clone(),
            command: command.clone(),
            probes: probes.clone(),
        });
    }
    Ok(Run { joints, probe_columns, samples, crushed_at: hand.crushed(), peak_force: hand.peak_force() })
}

/// Drive one input port of `ctl` with a signal (row `k` holds during step `k + 1`;
/// after the last row the last values hold) for `steps` steps, its `command` output
/// driving `hand`: the open loop of a controller that reads no feedback, such as the sEMG
/// reflexes (port `emg`).
pub fn drive(
    ctl: &mut dyn Controller,
    hand: &mut Hand,
    port: &str,
    signal: &[Vec<f64>],
    steps: u64,
) -> Result<Run, String> {
    let joints = hand.names();
    let dt = ctl.dt();
    let cmd_rows = ctl.rows("command");
    let cmd_map = match_names(&cmd_rows, &joints, "controller output `command`")?;
    let width = signal.first().map_or(0, Vec::len);
    let channels: Vec<usize> = (0..width)
        .map(|r| ctl.input(port, r).ok_or_else(|| format!("controller input `{port}` has no row {r}")))
        .collect::<Result<_, _>>()?;
    let probe_columns = ctl.probe_columns();
    let mut probes = vec![0.0; probe_columns.len()];
    let mut raw = vec![0.0; cmd_rows.len()];
    let mut command: Vec<f64> = hand.joints.iter().map(|j| j.q).collect();
    let mut samples = Vec::with_capacity(steps as usize);
    for k in 1..=steps {
        if let Some(row) = signal.get(k as usize - 1) {
            for (&ch, &v) in channels.iter().zip(row) {
                ctl.set_input(ch, v);
            }
        }
        ctl.step(&mut raw);
        for (row, &j) in cmd_map.iter().enumerate() {
            command[j] = raw[row];
        }
        hand.step(&command, dt);
        let fb = hand.feedback();
        ctl.probe_values(&mut probes);
        samples.push(Sample {
            t: k as f64 * dt,
            position: fb.position,
            effort: fb.effort,
            command: command.clone(),
            probes: probes.clone(),
        });
    }
    Ok(Run { joints, probe_columns, samples, crushed_at: hand.crushed(), peak_force: hand.peak_force() })
}

impl Run {
    /// The run as CSV: `t`, then per joint `position[j]`, `effort[j]`, `command[j]`, then
    /// the probes. Values in Rust's shortest round-trip form, so the file is exact.
    pub fn to_csv(&self) -> String {
        let mut s = String::from("t");
        for what in ["position", "effort", "command"] {
            for j in &self.joints {
                s += &format!(",{what}[{j}]");
            }
        }
        for p in &self.probe_columns {
            s += &format!(",{p}");
        }
        s.push('\n');
        for x in &self.samples {
            s += &format!("{:?}", x.t);
            for v in x.position.iter().chain(&x.effort).chain(&x.command).chain(&x.probes) {
                s += &format!(",{v:?}");
            }
            s.push('\n');
        }
        s
    }

    /// Column `name` of a probe over time.
    pub fn probe(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.probe_columns.iter().position(|c| c == name)?;
        Some(self.samples.iter().map(|s| s.probes[i]).collect())
    }

    pub fn joint(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j == name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn held_grasps_keep_the_signal_on_until_the_release() {
        let t = Timing { period: 8.0, hold: 5.0 };
        assert_eq!((t.top(), t.release(), t.reopened(), t.every()), (4.1, 9.1, 13.1, 14.1));
        // A slow cycle reopens at the oscillator's slowest speed, not over T/2.
        assert_eq!(Timing { period: 16.0, hold: 5.0 }.reopened(), 8.1 + 5.0 + 4.0);
        let sc = Scenario::held_repeated("cylinder", 2, t);
        assert_eq!(sc.activations, vec![("cylinder".into(), 0.1, 9.1), ("cylinder".into(), 14.2, 23.2)]);
        assert_eq!(sc.duration, 28.2);
    }
}
