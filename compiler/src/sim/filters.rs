//! Streaming filters for filter nodes: the state of each designed filter
//! ([`crate::build::filters`]) on one channel, and its step.

use super::Real;
use crate::build::filters::{Biquad, Design};

/// The state of one filter on one channel.
#[derive(Debug, Clone)]
pub enum FilterState<F: Real> {
    Sections { sections: Vec<(Biquad, [F; 2])> },
    Window { buf: Vec<F>, pos: usize, filled: usize, rms: bool },
    Integrate { acc: F },
}

impl<F: Real> FilterState<F> {
    pub fn new(d: &Design) -> FilterState<F> {
        match *d {
            Design::Sections { ref sections } => {
                FilterState::Sections { sections: sections.iter().map(|s| (*s, [F::ZERO; 2])).collect() }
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
    use crate::build::filters::design;
    use crate::ir::Filter;
    use std::f64::consts::PI;

    fn gain(f: &Filter, freq: f64) -> f64 {
        let dt = 1e-3;
        let mut s = FilterState::<f64>::new(&design(f, dt));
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
        let mut s = FilterState::<f64>::new(&design(&Filter::Rms { window: 0.2 }, 1e-3));
        let mut y = 0.0;
        for k in 0..1000 {
            y = s.step(2.0 * (2.0 * PI * 10.0 * k as f64 * 1e-3).sin(), 1e-3);
        }
        assert!((y - 2.0 / 2f64.sqrt()).abs() < 1e-3, "{y}");
    }
}
