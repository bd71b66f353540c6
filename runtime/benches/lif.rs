//! The LIF kernel alone (`cargo bench -p snnc-runtime --bench lif`): an ensemble shaped
//! like softgrasp's (200 neurons, a 1-D or 2-D input turning on the unit circle), timed twice
//! side by side: as it fires (about a tenth of the neurons spike each step) and with
//! intercepts raised so that no neuron fires but every one integrates. The second gives
//! the cost of the body per neuron; the difference, per spike, the cost of the list of
//! spiking neurons and the spike pass. With the host's AVX2 where present, as the
//! generated step's dispatch would choose.

use snnc_runtime::lif::Lif;
use snnc_runtime::{Real, Spikes};
use std::time::Instant;

const N: usize = 200;
const STEPS: usize = 1000;

/// Uniform numbers in [0, 1) from an LCG: varied inputs, not good randomness.
fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut s = seed;
    move || {
        s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Encoders (gain folded in) and biases as Nengo's defaults make them: max rates
/// U(200, 400) Hz, intercepts U(−1, 1), unit encoders; intercepts then moved up by
/// `shift` (the same gains).
fn ensemble<F: Real, const D: usize>(shift: f64) -> (Box<[[F; D]; N]>, Box<[F; N]>) {
    let (tau_rc, tau_ref) = (0.02, 0.002);
    let mut u = uniform(7);
    let mut enc = Box::new([[F::ZERO; D]; N]);
    let mut bias = Box::new([F::ZERO; N]);
    for i in 0..N {
        let rate = 200.0 + 200.0 * u();
        let c = 2.0 * u() - 1.0;
        let j_max = 1.0 / (1.0 - ((tau_ref - 1.0 / rate) / tau_rc).exp());
        let gain = (j_max - 1.0) / (1.0 - c);
        let a = 2.0 * std::f64::consts::PI * u();
        enc[i] = unit::<F, D>(a).map(|e| e * F::from_f64(gain));
        bias[i] = F::from_f64(1.0 - gain * (c + shift));
    }
    (enc, bias)
}

/// A unit vector at angle `a` (1-D: the sign of cos a).
fn unit<F: Real, const D: usize>(a: f64) -> [F; D] {
    let mut e = [F::ZERO; D];
    match D {
        1 => e[0] = F::from_f64(if a.cos() < 0.0 { -1.0 } else { 1.0 }),
        _ => {
            e[0] = F::from_f64(a.cos());
            e[1] = F::from_f64(a.sin());
        }
    }
    e
}

struct State<F: Real> {
    v: [F; N],
    r: [u8; N],
    p: [F; N],
    spk: Spikes<N>,
}

/// Seconds per step (median of batches of STEPS) and spikes per step.
fn time<F: Real, const D: usize>(lif: &Lif<F>, enc: &[[F; D]; N], bias: &[F; N]) -> (f64, f64) {
    // 1-D: cos a, the value sweeping −1..1; 2-D: the unit circle.
    let xs: Vec<[F; D]> = (0..STEPS)
        .map(|k| {
            let a = 2.0 * std::f64::consts::PI * k as f64 / STEPS as f64;
            let mut x = [F::ZERO; D];
            x[0] = F::from_f64(a.cos());
            if D > 1 {
                x[1] = F::from_f64(a.sin());
            }
            x
        })
        .collect();
    let mut st = Box::new(State { v: [F::ZERO; N], r: [0; N], p: [F::ZERO; N], spk: Spikes::new() });
    let mut spikes = 0usize;
    let mut batch = |count: bool| {
        let start = Instant::now();
        for x in &xs {
            run(lif, enc, bias, x, &mut st);
            if count {
                spikes += st.spk.len();
            }
        }
        start.elapsed().as_secs_f64() / STEPS as f64
    };
    batch(false);
    let mut t: Vec<f64> = (0..31).map(|k| batch(k == 0)).collect();
    t.sort_by(f64::total_cmp);
    (t[t.len() / 2], spikes as f64 / STEPS as f64)
}

#[inline(always)]
fn step<F: Real, const D: usize>(lif: &Lif<F>, enc: &[[F; D]; N], bias: &[F; N], x: &[F; D], st: &mut State<F>) {
    lif.step_encoded::<u8, N, D, 0, 0, 0>(
        enc,
        bias,
        x,
        &[],
        &[],
        &mut st.v,
        &mut st.r,
        &mut st.p,
        &mut [],
        &mut st.spk,
    );
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn step_avx2<F: Real, const D: usize>(lif: &Lif<F>, enc: &[[F; D]; N], bias: &[F; N], x: &[F; D], st: &mut State<F>) {
    step(lif, enc, bias, x, st)
}

#[inline(never)]
fn run<F: Real, const D: usize>(lif: &Lif<F>, enc: &[[F; D]; N], bias: &[F; N], x: &[F; D], st: &mut State<F>) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: the CPU has the features the function is compiled with.
        return unsafe { step_avx2(lif, enc, bias, x, st) };
    }
    step(lif, enc, bias, x, st)
}

fn report<F: Real, const D: usize>(name: &str) {
    let lif = Lif::new(F::from_f64(0.001), F::from_f64(0.02), F::from_f64(0.002), F::ZERO, F::ONE);
    let (enc, bias) = ensemble::<F, D>(0.0);
    // Intercepts above 1: no current reaches 1 at |x| = 1, so none fires.
    let (enc_q, bias_q) = ensemble::<F, D>(2.0);
    let mut firing = Vec::new();
    let mut silent = Vec::new();
    let mut rate = 0.0;
    for _ in 0..5 {
        let (t, s) = time(&lif, &enc, &bias);
        firing.push(t);
        rate = s;
        let (t, s) = time(&lif, &enc_q, &bias_q);
        assert_eq!(s, 0.0, "the silent ensemble fired");
        silent.push(t);
    }
    let min = |t: &[f64]| t.iter().copied().fold(f64::INFINITY, f64::min);
    let (f, s) = (min(&firing), min(&silent));
    println!(
        "LIF kernel {name}, {N} neurons, {D}-D input: body {:.3} ns per neuron-step; \
         {rate:.1} spikes per step ({:.0} %): {:.2} ns per spike (list and spike pass); \
         firing step {:.2} µs",
        s * 1e9 / N as f64,
        100.0 * rate / N as f64,
        (f - s) * 1e9 / rate,
        f * 1e6
    );
}

fn main() {
    report::<f64, 1>("f64");
    report::<f64, 2>("f64");
    report::<f32, 1>("f32");
    report::<f32, 2>("f32");
}
