//! What every generated network offers beyond its own typed API, so tools (the `replay`
//! binary, benchmarks, the ROS binding) can drive any model.

use crate::zeroed::Zeroable;

/// One scalar channel of a model input, in the order of `Model::INPUT_CHANNELS`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Channel {
    /// The input's name in the model.
    pub input: &'static str,
    /// The input's size.
    pub size: usize,
    /// This channel's component.
    pub index: usize,
    /// The table row name of this component, when the input is sized by a table.
    pub label: Option<&'static str>,
}

/// A run-time parameter (`param` in the model).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Param {
    pub path: &'static str,
    /// In SI units.
    pub default: f64,
    /// Declared range (`-inf`/`inf` where none was declared).
    pub min: f64,
    pub max: f64,
}

impl Param {
    /// `value` limited to the declared range; `None` for NaN.
    pub fn clamp(&self, value: f64) -> Option<f64> {
        (!value.is_nan()).then(|| value.max(self.min).min(self.max))
    }
}

/// A model input or output with the `key = "value"` attributes declared on it (for
/// example `ros_topic`), so bindings such as ROS come from the model, not from code.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Port {
    pub name: &'static str,
    pub size: usize,
    /// Table row names of the components, when sized by a table (else empty).
    pub labels: &'static [&'static str],
    pub meta: &'static [(&'static str, &'static str)],
}

impl Port {
    /// The value of attribute `key`.
    pub fn meta(&self, key: &str) -> Option<&'static str> {
        self.meta.iter().find(|(k, _)| *k == key).map(|(_, v)| *v)
    }
}

/// An index past the end of `Model::INPUT_CHANNELS` or `Model::PARAMS`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OutOfRange {
    pub index: usize,
    /// How many there are.
    pub len: usize,
}

impl core::fmt::Display for OutOfRange {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "index {} is out of range (there are {})", self.index, self.len)
    }
}

pub trait Model: Zeroable {
    /// What the network computes in: `f64`, or `f32` for a crate compiled with
    /// `--precision f32` (which reads inputs beyond f32's range as infinite).
    type Real: crate::Real;
    const NAME: &'static str;
    /// Step in seconds.
    const DT: f64;
    /// Neurons in the model (before unused objects were dropped).
    const NEURONS: usize;
    const INPUT_CHANNELS: &'static [Channel];
    /// Every output component, in the order of `output_values` (`input` names the output).
    const OUTPUT_CHANNELS: &'static [Channel];
    /// Inputs and outputs with their attributes; their channels are consecutive in
    /// `INPUT_CHANNELS` / `OUTPUT_CHANNELS`, in this order.
    const INPUTS: &'static [Port];
    const OUTPUTS: &'static [Port];
    /// Run-time parameters, in the order of `set_param`.
    const PARAMS: &'static [Param];
    /// Probe CSV columns after `t`: `name` for size 1, else `name[i]`.
    const PROBE_COLUMNS: &'static [&'static str];
    /// Back to the state after the build (parameters keep their values).
    fn reset(&mut self);
    /// The initial state with default parameters, from any value (also all zeros).
    fn init(&mut self);
    /// Set channel `ch` of `INPUT_CHANNELS`; it holds until set again. An index past the
    /// end changes nothing and is reported.
    fn set_channel(&mut self, ch: usize, value: f64) -> Result<(), OutOfRange>;
    /// Set parameter `i` of `PARAMS`, limited to its range (a NaN value leaves it as it
    /// was); it holds until set again (`reset` keeps it). An index past the end changes
    /// nothing and is reported.
    fn set_param(&mut self, i: usize, value: f64) -> Result<(), OutOfRange>;
    /// Advance one step.
    fn advance(&mut self);
    /// The outputs after the last step, `OUTPUT_CHANNELS.len()` of them.
    fn output_values(&self, out: &mut [f64]);
    /// This step's probe values, `PROBE_COLUMNS.len()` of them.
    fn probe_values(&self, out: &mut [f64]);
    /// How many neurons spiked in the last step (LIF objects; 0 for a model without
    /// any): what the spike pass and event-driven decoding cost, reported by `--bench`.
    fn spikes(&self) -> usize;
}

/// The channel a CSV column names: `name` (size-1 input), `name[i]` or `name[row]`.
pub fn channel_of(channels: &[Channel], name: &str) -> Option<usize> {
    let (base, index) = match name.split_once('[') {
        Some((b, rest)) => (b, Some(rest.strip_suffix(']')?)),
        None => (name, None),
    };
    channels.iter().position(|c| {
        c.input == base
            && match index {
                None => c.size == 1,
                Some(i) => match i.parse::<usize>() {
                    Ok(k) => k == c.index,
                    Err(_) => c.label == Some(i),
                },
            }
    })
}

/// The row of an input table in force during step `k` (1-based: the step from
/// `(k−1)·dt` to `k·dt`). With a time column, the last row whose time is at or before the
/// step's start (Nengo's `PresentInput` presents row 0 at the first step), with a
/// tolerance for times written in decimal; without one, row `k−1`, the last row held
/// after the end. The one rule `snnc simulate` and `replay` both use.
pub fn row_at(times: Option<&[f64]>, rows: usize, k: u64, dt: f64) -> Option<usize> {
    if rows == 0 || k == 0 {
        return None;
    }
    match times {
        Some(ts) => {
            let t = (k - 1) as f64 * dt + 1e-9 * dt;
            ts.partition_point(|&x| x <= t).checked_sub(1)
        }
        None => Some((k as usize - 1).min(rows - 1)),
    }
}
