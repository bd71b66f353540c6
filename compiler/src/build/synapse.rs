//! Synapses discretised at the model's step, as Nengo's builder discretises its
//! `LinearFilter`s (zero-order hold), so the simulator and the generated code only run
//! the resulting recurrences.

use crate::ir::Synapse;
use serde::Serialize;

/// A synapse as a recurrence on its state.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum DiscreteSynapse {
    /// No filter: the value passes as it is.
    None,
    /// `x ← a·x + b·u`, output x.
    Lowpass { a: f64, b: f64 },
    /// Nengo's `NoD` form of 1/(τs + 1)²: `x ← A·x + B·u`, output x₂.
    Alpha { a: [[f64; 2]; 2], b: [f64; 2] },
}

impl DiscreteSynapse {
    pub fn new(s: Synapse, dt: f64) -> DiscreteSynapse {
        match s {
            Synapse::None => DiscreteSynapse::None,
            Synapse::Lowpass { tau } => {
                let (a, b) = lowpass(tau, dt);
                DiscreteSynapse::Lowpass { a, b }
            }
            Synapse::Alpha { tau } => {
                let (a, b) = alpha(tau, dt);
                DiscreteSynapse::Alpha { a, b }
            }
        }
    }

    /// State rows per filtered value.
    pub fn states(&self) -> usize {
        match self {
            DiscreteSynapse::None => 0,
            DiscreteSynapse::Lowpass { .. } => 1,
            DiscreteSynapse::Alpha { .. } => 2,
        }
    }
}

/// `x ← a·x + b·u` of a lowpass synapse at step `dt` (zero-order hold: a = e^(−dt/τ),
/// b = −expm1(−dt/τ)).
fn lowpass(tau: f64, dt: f64) -> (f64, f64) {
    ((-dt / tau).exp(), -(-dt / tau).exp_m1())
}

/// `x ← A·x + B·u` of an alpha synapse (Nengo's `NoD` form); the output is `x₂`.
fn alpha(tau: f64, dt: f64) -> ([[f64; 2]; 2], [f64; 2]) {
    let e = (-dt / tau).exp();
    let h = dt / tau;
    ([[e, 0.0], [h * e, e]], [1.0 - e, 1.0 - e * (1.0 + h)])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_lowpass_step_response_reaches_one_minus_e_after_tau() {
        // x after τ/dt steps of u = 1 from 0 is 1 − a^k = 1 − e^(−1).
        let DiscreteSynapse::Lowpass { a, b } = DiscreteSynapse::new(Synapse::Lowpass { tau: 0.01 }, 1e-3) else {
            panic!("lowpass")
        };
        let x = (0..10).fold(0.0, |x, _| a * x + b);
        assert!((x - (1.0 - (-1.0f64).exp())).abs() < 1e-12, "{x}");
    }

    #[test]
    fn an_alpha_impulse_response_peaks_at_tau() {
        // h(t) = t/τ² e^(−t/τ) peaks at t = τ.
        let dt = 1e-4;
        let DiscreteSynapse::Alpha { a, b } = DiscreteSynapse::new(Synapse::Alpha { tau: 0.005 }, dt) else {
            panic!("alpha")
        };
        let (mut x, mut best) = ([0.0f64; 2], (0.0, 0));
        for k in 0..1000 {
            let u = if k == 0 { 1.0 } else { 0.0 };
            x = [a[0][0] * x[0] + a[0][1] * x[1] + b[0] * u, a[1][0] * x[0] + a[1][1] * x[1] + b[1] * u];
            if x[1] > best.0 {
                best = (x[1], k);
            }
        }
        assert!((best.1 as f64 * dt - 0.005).abs() <= 2.0 * dt, "peak at step {}", best.1);
    }
}
