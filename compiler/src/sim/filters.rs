//! Streaming filters for filter nodes: biquad sections (RBJ cookbook, bilinear
//! transform with pre-warping), running RMS and mean over a window, and an integrator.

use super::Real;
use crate::ir::Filter;
use std::f64::consts::PI;

/// One second-order section, normalised so a0 = 1.
#[derive(Debug, Clone, Copy)]
pub struct Biquad {
    pub b: [f64; 3],
    pub a: [f64; 2],
}

/// What a filter is made of at step `dt`: the code generator emits the same pieces.
#[derive(Debug, Clone)]
pub enum Design {
    Sections(Vec<Biquad>),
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
        Filter::Notch { freq, q } => Design::Sections(vec![notch(freq, q, fs)]),
        Filter::Highpass { cutoff, order } => Design::Sections(butterworth(cutoff, order, fs, true)),
        Filter::Lowpass { cutoff, order } => Design::Sections(butterworth(cutoff, order, fs, false)),
        Filter::Rms { window } | Filter::MovingAverage { window } => {
            Design::Window { len: ((window / dt).round() as usize).max(1), rms: matches!(f, Filter::Rms { .. }) }
        }
        Filter::Integrate => Design::Integrate,
    }
}

fn notch(f0: f64, q: f64, fs: f64) -> Biquad {
    let w = 2.0 * PI * f0 / fs;
    let alpha = w.sin() / (2.0 * q);
    let a0 = 1.0 + alpha;
    let c = -2.0 * w.cos();
    Biquad { b: [1.0 / a0, c / a0, 1.0 / a0], a: [c / a0, (1.0 - alpha) / a0] }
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

/// The state of one filter on one channel.
#[derive(Debug, Clone)]
pub enum FilterState<F: Real> {
    Sections { sections: Vec<(Biquad, [F; 2])> },
    Window { buf: Vec<F>, pos: usize, filled: usize, rms: bool },
    Integrate { acc: F },
}

impl<F: Real> FilterState<F> {
    pub fn new(f: &Filter, dt: f64) -> FilterState<F> {
        match design(f, dt) {
            Design::Sections(sections) => {
                FilterState::Sections { sections: sections.into_iter().map(|s| (s, [F::ZERO; 2])).collect() }
            }
            Design::Window { len, rms } => FilterState::Window { buf: vec![F::ZERO; len], pos: 0, filled: 0, rms },
            Design::Integrate => FilterState::Integrate { acc: F::ZERO },
        }
    }

    /// Filter one sample.
    pub fn step(&mut self, x: F, dt: F) -> F {
        match self {
            FilterState::Sections { sections } => {
                let mut v = x;
                // Transposed direct form II.
                for (s, z) in sections.iter_mut() {
                    let y = F::from_f64(s.b[0]) * v + z[0];
                    z[0] = F::from_f64(s.b[1]) * v - F::from_f64(s.a[0]) * y + z[1];
                    z[1] = F::from_f64(s.b[2]) * v - F::from_f64(s.a[1]) * y;
                    v = y;
                }
                v
            }
            FilterState::Window { buf, pos, filled, rms } => {
                buf[*pos] = if *rms { x * x } else { x };
                *pos = (*pos + 1) % buf.len();
                *filled = (*filled + 1).min(buf.len());
                // Summed afresh each step: no drift from a running sum.
                let mut sum = F::ZERO;
                for v in buf.iter() {
                    sum += *v;
                }
                let mean = sum / F::from_f64(buf.len() as f64);
                if *rms {
                    mean.sqrt()
                } else {
                    mean
                }
            }
            FilterState::Integrate { acc } => {
                *acc += dt * x;
                *acc
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gain(f: &Filter, freq: f64) -> f64 {
        let dt = 1e-3;
        let mut s = FilterState::<f64>::new(f, dt);
        let n = 4000;
        let mut peak: f64 = 0.0;
        for k in 0..n {
            let y = s.step((2.0 * PI * freq * k as f64 * dt).sin(), dt);
            if k > n / 2 {
                peak = peak.max(y.abs());
            }
        }
        peak
    }

    #[test]
    fn notch_removes_its_frequency_and_passes_others() {
        let f = Filter::Notch { freq: 50.0, q: 30.0 };
        assert!(gain(&f, 50.0) < 0.02);
        assert!((gain(&f, 10.0) - 1.0).abs() < 0.02);
    }

    #[test]
    fn butterworth_is_3db_down_at_cutoff() {
        for order in [1, 2, 3, 4] {
            let hp = Filter::Highpass { cutoff: 20.0, order };
            assert!((gain(&hp, 20.0) - 0.5f64.sqrt()).abs() < 0.03, "order {order}");
            assert!(gain(&hp, 2.0) < 0.15);
            let lp = Filter::Lowpass { cutoff: 20.0, order };
            assert!((gain(&lp, 20.0) - 0.5f64.sqrt()).abs() < 0.03, "order {order}");
        }
    }

    #[test]
    fn rms_of_a_sine_is_its_amplitude_over_root_two() {
        let mut s = FilterState::<f64>::new(&Filter::Rms { window: 0.2 }, 1e-3);
        let mut y = 0.0;
        for k in 0..1000 {
            y = s.step(2.0 * (2.0 * PI * 10.0 * k as f64 * 1e-3).sin(), 1e-3);
        }
        assert!((y - 2.0 / 2f64.sqrt()).abs() < 1e-3, "{y}");
    }
}
