//! Filter designs for filter nodes at their sample rate: biquad sections (the notch of
//! SciPy's `iirnotch`, Butterworth by the bilinear transform with pre-warping, as SciPy's
//! `butter`), windows for running RMS and mean, and an integrator. The simulator and the code generator run what is designed here.

use crate::ir::Filter;
use serde::Serialize;
use std::f64::consts::PI;

/// One second-order section, normalised so a0 = 1.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Biquad {
    pub b: [f64; 3],
    pub a: [f64; 2],
}

/// What a filter is made of at step `dt`: the simulator runs and the code generator emits
/// these pieces.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Design {
    Sections {
        sections: Vec<Biquad>,
    },
    /// A window of `len` samples, averaging squares (RMS) or values.
    Window {
        len: usize,
        rms: bool,
    },
    Integrate,
}

pub fn design(f: &Filter, dt: f64) -> Design {
    let fs = 1.0 / dt;
    match *f {
        Filter::Notch { freq, q } => Design::Sections { sections: vec![notch(freq, q, fs)] },
        Filter::Highpass { cutoff, order } => Design::Sections { sections: butterworth(cutoff, order, fs, true) },
        Filter::Lowpass { cutoff, order } => Design::Sections { sections: butterworth(cutoff, order, fs, false) },
        Filter::Rms { window } | Filter::MovingAverage { window } => {
            Design::Window { len: ((window / dt).round() as usize).max(1), rms: matches!(f, Filter::Rms { .. }) }
        }
        Filter::Integrate => Design::Integrate,
    }
}

/// The second-order IIR notch of SciPy's `iirnotch` (bandwidth f0/Q at −3 dB):
/// β = tan(bw/2), gain 1/(1+β), b = gain·[1, −2cos ω0, 1], a = [1, −2·gain·cos ω0, 2·gain − 1].
fn notch(f0: f64, q: f64, fs: f64) -> Biquad {
    let w = 2.0 * PI * f0 / fs;
    let gain = 1.0 / (1.0 + (w / q / 2.0).tan());
    let c = -2.0 * w.cos();
    Biquad { b: [gain, gain * c, gain], a: [gain * c, 2.0 * gain - 1.0] }
}

/// Butterworth sections of the given order: pole pairs with Q = 1 / (2 cos θ_k), and a
/// first-order section when the order is odd.
fn butterworth(fc: f64, order: usize, fs: f64, high: bool) -> Vec<Biquad> {
    let w = 2.0 * PI * fc / fs;
    let (sw, cw) = (w.sin(), w.cos());
    let mut out = Vec::new();
    for k in 0..order / 2 {
        // Pole angles from the negative real axis: (2k+1)π/2N for even orders, (k+1)π/N
        // for odd ones (whose remaining pole is real).
        let theta = if order.is_multiple_of(2) {
            PI * (2 * k + 1) as f64 / (2 * order) as f64
        } else {
            PI * (k + 1) as f64 / order as f64
        };
        let q = 1.0 / (2.0 * theta.cos());
        let alpha = sw / (2.0 * q);
        let a0 = 1.0 + alpha;
        let (b0, b1) = if high { ((1.0 + cw) / 2.0, -(1.0 + cw)) } else { ((1.0 - cw) / 2.0, 1.0 - cw) };
        out.push(Biquad { b: [b0 / a0, b1 / a0, b0 / a0], a: [-2.0 * cw / a0, (1.0 - alpha) / a0] });
    }
    if order % 2 == 1 {
        // Bilinear first-order section: K = tan(w/2).
        let k = (w / 2.0).tan();
        let a0 = k + 1.0;
        let (b0, b1) = if high { (1.0 / a0, -1.0 / a0) } else { (k / a0, k / a0) };
        out.push(Biquad { b: [b0, b1, 0.0], a: [(k - 1.0) / a0, 0.0] });
    }
    out
}
