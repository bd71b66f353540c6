//! Physical units of values: a power of seconds. Time is s¹, frequency s⁻¹, plain
//! numbers s⁰. Enough for the quantities a network description has (durations, time
//! constants, rates) and strict enough to catch `synapse = 5` meant as `5 ms`.

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Dim(pub i8);

impl Dim {
    pub const NONE: Dim = Dim(0);
    pub const TIME: Dim = Dim(1);
    pub const FREQ: Dim = Dim(-1);

    pub fn name(self) -> String {
        match self.0 {
            0 => "a plain number".to_string(),
            1 => "a time".to_string(),
            -1 => "a frequency".to_string(),
            n => format!("a quantity in s^{n}"),
        }
    }

    /// An example unit for help messages.
    pub fn example(self) -> &'static str {
        match self.0 {
            1 => "e.g. `5 ms`",
            -1 => "e.g. `200 Hz`",
            _ => "",
        }
    }
}
