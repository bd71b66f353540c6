//! Neuron tuning: gain and bias from max rates and intercepts, and steady-state rates.
//! Formulas and their operation order follow Nengo 4.1 (`LIFRate.gain_bias`,
//! `LIFRate.step` with dt = 1, `RectifiedLinear`), so rates agree to the last bits.

use crate::ir::NeuronType;

/// Gain and bias for one neuron, or `None` when the parameters admit none (a max rate at
/// or above 1/τ_ref, or an intercept ≥ 1).
pub fn gain_bias(n: &NeuronType, max_rate: f64, intercept: f64) -> Option<(f64, f64)> {
    let (gain, bias) = match *n {
        NeuronType::Lif { tau_rc, tau_ref, .. } | NeuronType::LifRate { tau_rc, tau_ref, .. } => {
            if tau_ref > 0.0 && max_rate >= 1.0 / tau_ref {
                return None;
            }
            let x = 1.0 / (1.0 - ((tau_ref - (1.0 / max_rate)) / tau_rc).exp());
            let gain = (1.0 - x) / (intercept - 1.0);
            (gain, 1.0 - gain * intercept)
        }
        NeuronType::Relu { .. } => {
            let gain = max_rate / (1.0 - intercept);
            (gain, -intercept * gain)
        }
    };
    (gain.is_finite() && gain > 0.0 && bias.is_finite()).then_some((gain, bias))
}

/// Steady-state firing rate for input current `j`.
pub fn rate(n: &NeuronType, j: f64) -> f64 {
    match *n {
        NeuronType::Lif { tau_rc, tau_ref, amplitude, .. } | NeuronType::LifRate { tau_rc, tau_ref, amplitude } => {
            let j = j - 1.0;
            if j > 0.0 {
                amplitude / (tau_ref + tau_rc * (1.0 / j).ln_1p())
            } else {
                0.0
            }
        }
        NeuronType::Relu { amplitude } => amplitude * j.max(0.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lif_reaches_its_max_rate_at_one_and_is_silent_below_the_intercept() {
        let n = NeuronType::NENGO_LIF;
        let (g, b) = gain_bias(&n, 300.0, -0.2).unwrap();
        assert!((rate(&n, g * 1.0 + b) - 300.0).abs() < 1e-9);
        assert_eq!(rate(&n, g * -0.25 + b), 0.0);
        assert!(rate(&n, g * -0.19 + b) > 0.0);
        assert!(gain_bias(&n, 600.0, 0.0).is_none(), "above 1/tau_ref");
        assert!(gain_bias(&n, 300.0, 1.0).is_none(), "intercept 1 has no gain");
    }

    #[test]
    fn lif_rate_at_j_10_is_not_rounded_to_whole_steps() {
        // 1 / (0.002 + 0.02 ln(1 + 1/9)) = 243.47 Hz; rounding the refractory period to
        // whole 1 ms steps would give 200 Hz.
        let r = rate(&NeuronType::NENGO_LIF, 10.0);
        assert!((r - 243.474).abs() < 0.001, "{r}");
    }
}
