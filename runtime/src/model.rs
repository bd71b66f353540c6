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

pub trait Model: Zeroable {
    const NAME: &'static str;
    /// Step in seconds.
    const DT: f64;
    /// Neurons in the model (before unused objects were dropped).
    const NEURONS: usize;
    const INPUT_CHANNELS: &'static [Channel];
    /// Probe CSV columns after `t`: `name` for size 1, else `name[i]`.
    const PROBE_COLUMNS: &'static [&'static str];
    /// Back to the state after the build (parameters keep their values).
    fn reset(&mut self);
    /// The initial state with default parameters, from any value (also all zeros).
    fn init(&mut self);
    /// Set channel `ch` of `INPUT_CHANNELS`; it holds until set again.
    fn set_channel(&mut self, ch: usize, value: f64);
    /// Advance one step.
    fn advance(&mut self);
    /// This step's probe values, `PROBE_COLUMNS.len()` of them.
    fn probe_values(&self, out: &mut [f64]);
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
