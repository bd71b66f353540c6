//! sEMG data for seed 000's classifier (`models/emg_reflex.snn`), shared by its
//! evaluation example and its tests:
//!
//! - [`myo`]: the real Myo armband recordings libemg 2.0.3 ships (`R_<rep>_C_<class>_EMG.csv`)
//!   and how their classes map onto the model's finger labels;
//! - [`synth`]: seed 000's own training protocol (Sec. 3.4), synthetic;
//! - [`stream`]: labelled segments laid end to end (in a random order with random rests
//!   between them), as the model's dataset CSV or input CSV;
//! - [`score`]: decisions per 250 ms window, confusion matrix (seed 000 Fig. 8) and
//!   balanced accuracy;
//! - [`cycles`]: open/close cycles with a closure reference for seed 003 (real Myo splices and synthetic);
//! - [`eval`]: one fold of the evaluation (training recording, test stream, scores);
//! - [`lda`]: the reference a network must match, a linear discriminant on the log-RMS
//!   of the same windows.

pub mod cycles;
pub mod eval;
pub mod lda;
pub mod myo;
pub mod score;
pub mod stream;
pub mod synth;

/// The Myo armband's sample rate (Hz) and channel count.
pub const RATE: f64 = 200.0;
pub const CHANNELS: usize = 8;
/// The model's finger labels, in its order; a segment with no finger is "none".
pub const FINGERS: [&str; 5] = ["thumb", "index", "middle", "ring", "pinky"];

/// One Myo sample: 8 raw int8 channels.
pub type Sample = [i8; CHANNELS];

/// A stretch of recording with one label: the pressed finger (index into [`FINGERS`]) or
/// `None` (rest).
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    pub samples: Vec<Sample>,
    pub finger: Option<usize>,
}

impl Segment {
    /// Samples `from..to` of this segment, same label.
    pub fn slice(&self, from: usize, to: usize) -> Segment {
        Segment { samples: self.samples[from.min(to)..to.min(self.samples.len())].to_vec(), finger: self.finger }
    }
}
