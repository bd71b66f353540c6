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

/// [`rate`] of every current in `j`, in place, with the same operations on each element
/// (so the same bits), arranged in passes the compiler vectorises: only LIF's `ln_1p`
/// stays a scalar call. Filling activity matrices is a third of `snnc compile`.
pub fn rates_in_place(n: &NeuronType, j: &mut [f64]) {
    match *n {
        NeuronType::Lif { tau_rc, tau_ref, amplitude, .. } | NeuronType::LifRate { tau_rc, tau_ref, amplitude } => {
            // 1/(J − 1) where J − 1 > 0 (≥ 0: +0 at J = ∞), else −1 for "silent"; then
            // its ln_1p, ≥ 0 exactly where the neuron fires.
            for v in j.iter_mut() {
                let x = *v - 1.0;
                *v = if x > 0.0 { 1.0 / x } else { -1.0 };
            }
            for v in j.iter_mut() {
                if *v >= 0.0 {
                    *v = v.ln_1p();
                }
            }
            for v in j.iter_mut() {
                *v = if *v >= 0.0 { amplitude / (tau_ref + tau_rc * *v) } else { 0.0 };
            }
        }
        NeuronType::Relu { .. } => j.iter_mut().for_each(|v| *v = rate(n, *v)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rates_in_place_are_rate_bit_for_bit() {
        // Currents around the threshold J = 1 (J − 1 = ±0, subnormal, tiny), large ones,
        // and a sweep; for each neuron kind.
        let mut js = vec![1.0, 1.0 + f64::EPSILON, 1.0 - f64::EPSILON / 2.0, 0.0, -0.0, -3.0, 1e300, f64::MAX];
        js.extend([f64::INFINITY, f64::NEG_INFINITY, f64::NAN]);
        js.extend([f64::MIN_POSITIVE, 5e-324].map(|t| 1.0 + t));
        let mut s = 0x9e37_79b9_7f4a_7c15u64;
        for _ in 0..20_000 {
            s = s.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
            js.push(((s >> 11) as f64 / (1u64 << 53) as f64) * 40.0 - 10.0);
        }
        let kinds = [
            NeuronType::NENGO_LIF,
            NeuronType::LifRate { tau_rc: 0.05, tau_ref: 0.0, amplitude: 0.3 },
            NeuronType::Relu { amplitude: 2.0 },
        ];
        for n in &kinds {
            let mut out = js.clone();
            rates_in_place(n, &mut out);
            for (&j, &r) in js.iter().zip(&out) {
                assert_eq!(r.to_bits(), rate(n, j).to_bits(), "{n:?} at J = {j:e}");
            }
        }
    }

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
