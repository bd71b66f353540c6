//! Nengo's `LIF.step`, bit for bit, fast. Every neuron gets exactly the operations of
//! the reference formula:
//!
//! ```text
//! r ← r − dt;  δ ← clip(dt − r, 0, dt);  v ← v − (J − v)·expm1(−δ/τ_rc)
//! v > 1:  spike, r ← τ_ref + dt + τ_rc·log1p(−(v − 1)/(J − 1)), v ← 0
//! else:   v ← max(v, v_min)
//! ```
//!
//! in two passes: a branch-free loop over all neurons that the optimiser vectorises,
//! which leaves the neurons that spiked above v = 1; then their spike times (log1p),
//! eight neurons at a time through [`Real::log1p_lanes`] (for f64 vectorised,
//! [`crate::lanes`]).
//!
//! The factor expm1(−δ/τ_rc) of a step is the constant `decay` when δ = dt and
//! expm1(−0) = −0 when δ = 0. The one step in between, where the refractory period ends
//! inside the step, needs expm1 of a run-time δ; but δ follows from the spike time alone
//! (the refractory time only counts down by dt), so the spike pass computes that
//! step's factor ahead, in the same lanes (`partial`, per neuron), and the body only
//! selects it. A spike thus costs one gathered batch, not two.
//!
//! So the refractory time itself is never needed again after the spike pass: all the
//! body must know is how many steps are left before that partial step. The kernel keeps
//! that count ([`Count`], a byte for any τ_ref under 250 steps) instead of the time r:
//! 0 — integrating (δ = dt), 1 — the partial step next, c ≥ 2 — refractory (δ = 0).
//!
//! An ensemble at rest (every voltage +0, none refractory) skips the steps whose inputs
//! provably keep every current at or below 0 ([`Rest`]).

use crate::real::Real;
use crate::spikes::Spikes;

/// Lanes per batch of the spike pass.
pub const LANES: usize = 8;

/// The kernel's refractory state of a neuron: steps until the one that ends its
/// refractory period (see the module's documentation). The compiler picks the smallest
/// type that holds [`Lif::countdown`]; larger counts saturate.
pub trait Count: Copy + PartialEq {
    const ZERO: Self;
    const ONE: Self;
    fn from_steps(n: u32) -> Self;
    /// One step less, stopping at 0.
    fn down(self) -> Self;
}

macro_rules! count {
    ($($t:ty),*) => {$(
        impl Count for $t {
            const ZERO: Self = 0;
            const ONE: Self = 1;
            #[inline(always)]
            fn from_steps(n: u32) -> Self {
                <$t>::try_from(n).unwrap_or(<$t>::MAX)
            }
            #[inline(always)]
            fn down(self) -> Self {
                self.saturating_sub(1)
            }
        }
    )*};
}
count!(u8, u16, u32);

#[derive(Debug, Clone, Copy)]
pub struct Lif<F> {
    pub dt: F,
    pub tau_rc: F,
    pub tau_ref: F,
    /// At most 0 (as in Nengo; the compiler rejects more): the kernel tells the neurons
    /// that spiked by v > 1, which no clipped voltage may reach.
    pub min_voltage: F,
    /// Output of a spiking neuron: amplitude / dt.
    pub spike: F,
    /// expm1(−dt/τ_rc).
    pub decay: F,
    /// Steps the spike pass counts the refractory time down to find the step where it
    /// ends: enough for τ_ref + dt (the largest time it starts from), plus two; the
    /// largest [`Count`] the kernel stores.
    pub countdown: u32,
    /// `step_encoded`: an input x with every |x_d| below `quiet_x` cannot change any
    /// neuron's current, nor then inputs s with every |s_k| below `quiet_s` (the compiler
    /// sets them so that |enc·x| and Σ|gain·s| each stay far below half an ulp of the
    /// smallest |bias|, and to 0 when a bias is 0 or tiny), so the kernel uses exact zeros
    /// instead: the same bits, without subnormal arithmetic. A decaying state can stop at
    /// a subnormal fixed point (such as 1e-323 ← 0.82 · 1e-323, rounded), and every
    /// product with it costs a microcode assist.
    pub quiet_x: F,
    pub quiet_s: F,
    /// `step_encoded`: when an ensemble rests and its inputs keep every current at or
    /// below 0, the step changes nothing and is skipped ([`Rest`]); `None` where the
    /// compiler cannot bound the currents.
    pub rest: Option<Rest<F>>,
}

/// An ensemble rests when every voltage is +0, no neuron is refractory and none spiked
/// (`Spikes::rest`, set by the step that found it so). A resting neuron whose current J
/// is at most 0 stays at +0 (v − (J − v)·decay ≤ 0, clipped to min_voltage = +0) and
/// does not spike, so a step in which no current can exceed 0 leaves every voltage,
/// output and spike as it was; only the refractory times, all ≤ 0 and so all meaning "not
/// refractory", are not counted down. Inhibited ensembles (the reflex gates) spend most
/// of a grasp there.
///
/// The test bounds every neuron's current from the inputs alone: with X = Σ|x_d|,
/// |enc_i · x| ≤ ρ·gain_i·X, so J_i ≤ bias_i + gain_i·(ρX + Σ s_k). Rounding adds at
/// most `slack`·(|bias_i| + gain_i·(ρX + Σ|s_k|)) to the computed current, so
/// `ρX + Σ s_k + slack·(ρX + Σ|s_k|) ≤ level`, with level = min over i of
/// −(bias_i + slack·|bias_i|)/gain_i, proves that every computed current is ≤ 0. The
/// compiler rounds ρ up and `level` down, and enables it only for positive gains, biases
/// of at least 2⁻⁶⁰ in magnitude, min_voltage = +0 and no initial voltage of −0 (so a
/// resting voltage is +0 bit for bit). A NaN or infinite input fails the test.
#[derive(Debug, Clone, Copy)]
pub struct Rest<F> {
    pub rho: F,
    pub level: F,
    /// Twice the relative rounding bound of the currents, so that it also covers the
    /// rounding of the test itself.
    pub slack: F,
}

impl<F: Real> Rest<F> {
    /// The test for an ensemble with `d`-dimensional encoders `enc` (row-major), biases
    /// and gains as the kernel has them, `k` inputs shared by all neurons, and its LIF
    /// `min_voltage` and initial voltages; `None` where it does not apply (see above).
    pub fn new(enc: &[F], d: usize, bias: &[F], gain: &[F], k: usize, min_voltage: F, v0: &[F]) -> Option<Rest<F>> {
        let neg_zero = |x: F| x == F::ZERO && x.to_f64().is_sign_negative();
        let n = bias.len();
        if n == 0 || gain.len() != n || enc.len() != n * d || neg_zero(min_voltage) || min_voltage != F::ZERO {
            return None;
        }
        if v0.iter().any(|&v| neg_zero(v)) {
            return None;
        }
        // Rounding bound of a current (d + k + 1 terms) and of the test (about as many
        // operations again), with room to spare.
        let slack = 4.0 * (d + k + 8) as f64 * F::UNIT_ROUNDOFF;
        // Offline arithmetic in f64, then ρ rounded up and the level down by far more
        // than the conversion to F can move them.
        let down = 1.0 / (1u64 << 20) as f64;
        let up = 1.0 + down;
        let (mut rho, mut level) = (0.0f64, f64::INFINITY);
        for i in 0..n {
            let (b, g) = (bias[i].to_f64(), gain[i].to_f64());
            if !(g > 0.0 && g.is_finite() && b.is_finite() && b.abs() >= 1.0 / (1u64 << 60) as f64) {
                return None;
            }
            let e = enc.get(i * d..(i + 1) * d)?.iter().fold(0.0f64, |m, &e| m.max(e.to_f64().abs()));
            if !e.is_finite() {
                return None;
            }
            rho = rho.max(e / g);
            level = level.min(-(b + slack * b.abs()) / g);
        }
        let level = level - level.abs() * down;
        if !(level.is_finite() && rho.is_finite()) {
            return None;
        }
        Some(Rest { rho: F::from_f64(rho * up), level: F::from_f64(level), slack: F::from_f64(slack) })
    }

    /// Whether inputs `x` and `s` keep every current of a resting ensemble at or below 0.
    #[inline(always)]
    fn holds(&self, x: &[F], s: &[F]) -> bool {
        // `if a < 0` keeps a NaN, so it reaches the sums and fails the comparison.
        let abs = |a: F| if a < F::ZERO { -a } else { a };
        let xs = x.iter().fold(F::ZERO, |acc, &a| acc + abs(a));
        let (sum, mag) = s.iter().fold((F::ZERO, F::ZERO), |(t, m), &a| (t + a, m + abs(a)));
        let ex = self.rho * xs;
        ex + sum + self.slack * (ex + mag) <= self.level
    }
}

impl<F: Real> Lif<F> {
    pub fn new(dt: F, tau_rc: F, tau_ref: F, min_voltage: F, amplitude: F) -> Lif<F> {
        // Saturating: a refractory period of 2³² steps never ends in practice.
        let steps = libm::ceil(((tau_ref + dt) / dt).to_f64());
        let countdown = if (0.0..4e9).contains(&steps) { steps as u32 + 2 } else { u32::MAX };
        Lif {
            dt,
            tau_rc,
            tau_ref,
            min_voltage,
            spike: amplitude / dt,
            decay: (-dt / tau_rc).expm1(),
            countdown,
            quiet_x: F::ZERO,
            quiet_s: F::ZERO,
            rest: None,
        }
    }

    /// One neuron by the reference formula; returns whether it spiked.
    #[inline]
    pub fn step_one(&self, j: F, v: &mut F, r: &mut F, out: &mut F) -> bool {
        let dt = self.dt;
        let rr = *r - dt;
        let mut delta = dt - rr;
        if delta < F::ZERO {
            delta = F::ZERO;
        }
        if delta > dt {
            delta = dt;
        }
        let mut vv = *v - (j - *v) * (-delta / self.tau_rc).expm1();
        if vv > F::ONE {
            *out = self.spike;
            let t_spike = dt + self.tau_rc * (-(vv - F::ONE) / (j - F::ONE)).log1p();
            *v = F::ZERO;
            *r = self.tau_ref + t_spike;
            true
        } else {
            *out = F::ZERO;
            if vv < self.min_voltage {
                vv = self.min_voltage;
            }
            *v = vv;
            *r = rr;
            false
        }
    }

    /// Step N neurons with input currents `j`; `r` and `partial` are the kernel's own
    /// state (the steps left of each neuron's refractory period, [`Count`], and the
    /// factor of the step that ends it); `out` gets spike heights (M = N), or is empty
    /// (M = 0) when nothing reads them; `spikes` gets the indices of the neurons that
    /// spiked, in order. Always inlined, so it is compiled
    /// with the target features of the caller (the multiversioned step).
    #[inline(always)]
    pub fn step<C: Count, const N: usize, const M: usize>(
        &self,
        j: &[F; N],
        v: &mut [F; N],
        r: &mut [C; N],
        partial: &mut [F; N],
        out: &mut [F; M],
        spikes: &mut Spikes<N>,
    ) {
        self.run(|i| j[i], v, r, partial, out, spikes);
    }

    /// [`Self::step`] of an ensemble whose input currents are its encoded input plus K
    /// inputs that are the same for every neuron, scaled by the neuron's gain: `J = (bias
    /// + enc · x) + gain · s₀ + gain · s₁ …` (`decode::encoded_current`, then the inputs
    /// in order, as the reference adds them), computed where it is used instead of
    /// through an array. `gain` is empty (G = 0) when K = 0.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub fn step_encoded<C: Count, const N: usize, const D: usize, const G: usize, const K: usize, const M: usize>(
        &self,
        enc: &[[F; D]; N],
        bias: &[F; N],
        x: &[F; D],
        gain: &[F; G],
        s: &[F; K],
        v: &mut [F; N],
        r: &mut [C; N],
        partial: &mut [F; N],
        out: &mut [F; M],
        spikes: &mut Spikes<N>,
    ) {
        if let Some(rest) = &self.rest {
            if spikes.rest && rest.holds(x, s) {
                spikes.clear();
                return;
            }
        }
        let below = |a: &[F], t: F| a.iter().all(|&a| a < t && -a < t);
        // Zero x alone: bias + enc·x is the bias either way. Zero s only with x: only
        // then is the current it is added to known (the bias). Copies, not references:
        // a reference chosen at run time keeps the optimiser from vectorising the body.
        let quiet = below(x, self.quiet_x);
        let x: [F; D] = if quiet { [F::ZERO; D] } else { *x };
        let s: [F; K] = if quiet && below(s, self.quiet_s) { [F::ZERO; K] } else { *s };
        let (x, s) = (&x, &s);
        let j = |i: usize| {
            let mut j = crate::decode::encoded_current(&enc[i], bias[i], x);
            if let Some(&g) = gain.get(i) {
                for &sk in s {
                    j += g * sk;
                }
            }
            j
        };
        self.run(j, v, r, partial, out, spikes);
    }

    /// The two passes, with neuron `i`'s input current `j(i)` (`i < N`).
    #[inline(always)]
    fn run<C: Count, const N: usize, const M: usize>(
        &self,
        j: impl Fn(usize) -> F + Copy,
        v: &mut [F; N],
        r: &mut [C; N],
        partial: &mut [F; N],
        out: &mut [F; M],
        spikes: &mut Spikes<N>,
    ) {
        spikes.clear();
        let Spikes { idx, len, rest } = spikes;
        if !self.body(j, v, r, partial, out) {
            // A scan, not a term of the body: it runs only on steps without spikes and
            // stops at the first neuron awake.
            *rest = self.rest.is_some() && v.iter().all(|&v| v == F::ZERO) && r.iter().all(|&c| c == C::ZERO);
            return;
        }
        *rest = false;
        *len = compact(v, idx);
        // The spike times in a loop of their own: the batches are independent, and the
        // CPU overlaps their latencies.
        for batch in idx.get(..*len).unwrap_or(&[]).chunks(LANES) {
            self.spike_times(batch, j, v, r, partial);
        }
    }

    /// δ = clip(dt − r, 0, dt) of a step whose refractory time, counted down, is `rr`:
    /// the time the neuron integrates (the reference's, which the spike pass's countdown
    /// repeats bit for bit).
    #[inline(always)]
    fn sub_step(&self, rr: F) -> F {
        let dt = self.dt;
        let delta = dt - rr;
        let delta = if delta < F::ZERO { F::ZERO } else { delta };
        if delta > dt {
            dt
        } else {
            delta
        }
    }

    /// The branch-free pass over every neuron; neurons that spiked keep their pre-reset
    /// voltage, so they are the ones with v > 1 (every other voltage is ≤ 1 or NaN, as
    /// min_voltage ≤ 0), which [`compact`] lists. Returns whether any neuron spiked.
    #[inline(always)]
    fn body<C: Count, const N: usize, const M: usize>(
        &self,
        j: impl Fn(usize) -> F,
        v: &mut [F; N],
        r: &mut [C; N],
        partial: &[F; N],
        out: &mut [F; M],
    ) -> bool {
        let mut any = false;
        for i in 0..N {
            let (jj, v0, c) = (j(i), v[i], r[i]);
            let e = if c == C::ZERO {
                self.decay
            } else if c == C::ONE {
                partial[i]
            } else {
                F::NEG_ZERO
            };
            let vn = v0 - (jj - v0) * e;
            // The clip leaves a spiking voltage (> 1 ≥ min_voltage) as it is.
            v[i] = if vn < self.min_voltage { self.min_voltage } else { vn };
            r[i] = c.down();
            let f = vn > F::ONE;
            if let Some(o) = out.get_mut(i) {
                *o = if f { self.spike } else { F::ZERO };
            }
            any |= f;
        }
        any
    }

    /// Spike times of up to eight neurons that spiked; resets their voltage, and finds
    /// the step their refractory period ends in and its factor expm1(−δ/τ_rc): the
    /// refractory time counts down by dt exactly as the reference counts it.
    #[inline(always)]
    fn spike_times<C: Count, const N: usize>(
        &self,
        batch: &[u32],
        j: impl Fn(usize) -> F,
        v: &mut [F; N],
        r: &mut [C; N],
        partial: &mut [F; N],
    ) {
        let dt = self.dt;
        // Lanes past the end repeat the last neuron; their results are dropped. Indices
        // are clamped to N − 1 where they are used and lanes run over 0..LANES, so the
        // optimiser can drop every bounds check: each would be a panicking path in
        // `step` (tests/no_panic.rs finds them in the optimised code).
        let top = N.saturating_sub(1);
        let last = batch.len().saturating_sub(1);
        let mut ix = [0usize; LANES];
        for (k, i) in ix.iter_mut().enumerate() {
            *i = batch.get(k.min(last)).map_or(0, |&i| i as usize);
        }
        let mut x = [F::ZERO; LANES];
        for k in 0..LANES {
            let i = ix[k].min(top);
            x[k] = -(v[i] - F::ONE) / (j(i) - F::ONE);
        }
        let l = F::log1p_lanes(x);
        let mut r0 = [F::ZERO; LANES];
        for k in 0..LANES {
            r0[k] = self.tau_ref + (dt + self.tau_rc * l[k]);
        }
        // The first step whose δ is not 0 (while refractory δ = 0; if it is dt, the
        // body uses `decay`, which is the same number).
        let (mut rk, mut delta, mut steps) = (r0, [F::ZERO; LANES], [0u32; LANES]);
        for n in 1..=self.countdown {
            for k in 0..LANES {
                rk[k] -= dt;
                let d = self.sub_step(rk[k]);
                let first = delta[k] == F::ZERO;
                steps[k] = if first { n } else { steps[k] };
                delta[k] = if first { d } else { delta[k] };
            }
            if delta.iter().all(|&d| d != F::ZERO) {
                break;
            }
        }
        let mut arg = [F::ZERO; LANES];
        for k in 0..LANES {
            arg[k] = -delta[k] / self.tau_rc;
        }
        let e = F::expm1_lanes(arg);
        for k in 0..batch.len().min(LANES) {
            let i = ix[k].min(top);
            v[i] = F::ZERO;
            r[i] = C::from_steps(steps[k]);
            partial[i] = e[k];
        }
    }
}

/// Writes the indices of the neurons that spiked (v > 1 after the body) to `idx`, in
/// order; returns how many. No branch per neuron: eight comparisons at a time become an
/// 8-bit mask, a table gives the positions of its set bits, all eight candidates are
/// stored and the count advances by the mask's popcount (a spike costs no mispredicted
/// branch).
#[inline(always)]
fn compact<F: Real, const N: usize>(v: &[F; N], idx: &mut [u32; N]) -> usize {
    let mut len = 0;
    let words = v.chunks_exact(8);
    let tail = words.remainder();
    for (w, chunk) in words.enumerate() {
        let mut mask = 0usize;
        for (k, &x) in chunk.iter().enumerate() {
            mask |= usize::from(x > F::ONE) << k;
        }
        let pos = SET_BITS[mask & 0xff].to_le_bytes();
        let base = (w * 8) as u32;
        // len ≤ 8w, so the eight slots lie inside `idx`.
        if let Some(out) = idx.get_mut(len..len + 8) {
            for (o, p) in out.iter_mut().zip(pos) {
                *o = base + u32::from(p);
            }
        }
        len += mask.count_ones() as usize;
    }
    let start = N - tail.len();
    for (k, &x) in tail.iter().enumerate() {
        if x > F::ONE {
            if let Some(slot) = idx.get_mut(len) {
                *slot = (start + k) as u32;
            }
            len += 1;
        }
    }
    len
}

/// For each 8-bit mask, the positions of its set bits in increasing order, one per byte
/// (the rest zero).
static SET_BITS: [u64; 256] = {
    let mut t = [0u64; 256];
    let mut m = 0;
    while m < 256 {
        let (mut bit, mut n) = (0, 0);
        while bit < 8 {
            if m >> bit & 1 != 0 {
                t[m] |= (bit as u64) << (8 * n);
                n += 1;
            }
            bit += 1;
        }
        m += 1;
    }
    t
};

#[cfg(test)]
mod tests {
    use super::*;

    /// Uniform numbers in [0, 1) from a small LCG: the tests need varied inputs, not good
    /// randomness.
    fn uniform(seed: u64) -> impl FnMut() -> f64 {
        let mut s = seed;
        move || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// Whether the kernel's count `c` and end factor `p` of a neuron say what the
    /// reference's refractory time `r` does of the steps ahead: `c` is the number of the
    /// first step whose δ is not 0, and `p` that step's factor, unless that step is the
    /// next and a whole one (then `c` may be 0, which uses `decay`).
    fn agrees<F: Real>(lif: &Lif<F>, r: F, c: impl Into<u32>, p: F) -> bool {
        let (mut rk, mut n, mut delta) = (r, 0, F::ZERO);
        while delta == F::ZERO && n <= lif.countdown {
            rk -= lif.dt;
            delta = lif.sub_step(rk);
            n += 1;
        }
        let factor = (-delta / lif.tau_rc).expm1();
        let same = |a: F, b: F| a.to_f64().to_bits() == b.to_f64().to_bits();
        match c.into() {
            0 => n == 1 && delta == lif.dt,
            c => c == n && same(p, factor),
        }
    }

    /// The reference loop, neuron by neuron.
    fn reference<F: Real, const N: usize>(p: &Lif<F>, j: &[F; N], v: &mut [F; N], r: &mut [F; N], out: &mut [F; N]) {
        for i in 0..N {
            p.step_one(j[i], &mut v[i], &mut r[i], &mut out[i]);
        }
    }

    /// The kernel against the reference for 2000 steps of random currents: given as an
    /// array (`step`) or, if `encoded`, as random 2-d inputs through random encoders
    /// (`with_gain`: plus two inputs shared by every neuron, scaled by random gains).
    fn run<F: Real + PartialEq>(seed: u64, encoded: bool, with_gain: bool) {
        const N: usize = 203;
        let p = Lif::new(F::from_f64(0.001), F::from_f64(0.02), F::from_f64(0.002), F::ZERO, F::ONE);
        let mut next = uniform(seed);
        let mut j = [F::ZERO; N];
        let mut enc = [[F::ZERO; 2]; N];
        let mut bias = [F::ZERO; N];
        for (e, b) in enc.iter_mut().zip(bias.iter_mut()) {
            *e = [F::from_f64(next() * 4.0 - 2.0), F::from_f64(next() * 4.0 - 2.0)];
            *b = F::from_f64(next() * 4.0 - 0.5);
        }
        let (mut v1, mut r1, mut o1) = ([F::ZERO; N], [F::ZERO; N], [F::ZERO; N]);
        for x in v1.iter_mut() {
            *x = F::from_f64(next());
        }
        let (mut v2, mut r2, mut o2, mut p2) = (v1, [0u8; N], o1, [F::ZERO; N]);
        let (mut v3, mut r3, mut p3) = (v1, r2, p2);
        let mut gain = [F::ZERO; N];
        for g in gain.iter_mut() {
            *g = F::from_f64(next() * 3.0);
        }
        let mut spikes = Spikes::<N>::new();
        let mut total = 0;
        for _ in 0..2000 {
            let x = [F::from_f64(next() * 2.0 - 1.0), F::from_f64(next() * 2.0 - 1.0)];
            // Two inputs the same for every neuron (such as a uniform inhibition).
            let inh = [F::from_f64(next() * 0.6 - 0.3), F::from_f64(-next() * 0.5)];
            if encoded {
                crate::decode::encode(&enc, &bias, &x, &mut j);
                if with_gain {
                    for s in inh {
                        for (jk, g) in j.iter_mut().zip(&gain) {
                            *jk += *g * s;
                        }
                    }
                }
            } else {
                for x in j.iter_mut() {
                    *x = F::from_f64(next() * 6.0 - 2.0);
                }
            }
            reference(&p, &j, &mut v1, &mut r1, &mut o1);
            let mut spikes3 = Spikes::<N>::new();
            if encoded && with_gain {
                p.step_encoded(&enc, &bias, &x, &gain, &inh, &mut v2, &mut r2, &mut p2, &mut o2, &mut spikes);
                // Without the output array: the same state and spikes.
                p.step_encoded(&enc, &bias, &x, &gain, &inh, &mut v3, &mut r3, &mut p3, &mut [], &mut spikes3);
            } else if encoded {
                p.step_encoded(&enc, &bias, &x, &[], &[], &mut v2, &mut r2, &mut p2, &mut o2, &mut spikes);
                p.step_encoded(&enc, &bias, &x, &[], &[], &mut v3, &mut r3, &mut p3, &mut [], &mut spikes3);
            } else {
                p.step(&j, &mut v2, &mut r2, &mut p2, &mut o2, &mut spikes);
                p.step(&j, &mut v3, &mut r3, &mut p3, &mut [], &mut spikes3);
            }
            assert_eq!(spikes3.as_slice(), spikes.as_slice());
            for i in 0..N {
                assert_eq!(v1[i].to_f64().to_bits(), v2[i].to_f64().to_bits(), "voltage {i}");
                assert!(agrees(&p, r1[i], r2[i], p2[i]), "refractory {i}: {} vs {}", r1[i].to_f64(), r2[i]);
                assert_eq!(o1[i], o2[i]);
                assert_eq!(v2[i].to_f64().to_bits(), v3[i].to_f64().to_bits(), "voltage without out {i}");
                assert_eq!(r2[i], r3[i], "refractory without out {i}");
            }
            let expected: std::vec::Vec<u32> = (0..N as u32).filter(|&i| o1[i as usize] != F::ZERO).collect();
            assert_eq!(spikes.as_slice(), &expected[..]);
            total += expected.len();
        }
        assert!(total > 5_000, "the test must exercise spikes: {total}");
    }

    #[test]
    fn vector_body_matches_the_reference_bit_for_bit() {
        run::<f64>(1, false, false);
        run::<f64>(2, false, false);
        run::<f32>(3, false, false);
    }

    #[test]
    fn encoded_currents_match_the_reference_bit_for_bit() {
        run::<f64>(4, true, false);
        run::<f32>(5, true, false);
    }

    #[test]
    fn shared_gained_inputs_match_the_reference_bit_for_bit() {
        run::<f64>(6, true, true);
        run::<f32>(7, true, true);
    }

    #[test]
    fn quiet_inputs_give_the_reference_bits() {
        // Subnormal and tiny inputs, replaced by zeros inside the kernel, against the
        // reference that computes with them; thresholds as the compiler sets them.
        const N: usize = 96;
        let mut p = Lif::new(0.001f64, 0.02, 0.002, 0.0, 1.0);
        let mut next = uniform(11u64);
        let enc: [[f64; 2]; N] = core::array::from_fn(|_| [next() * 4.0 - 2.0, next() * 4.0 - 2.0]);
        let bias: [f64; N] = core::array::from_fn(|_| (0.2 + next() * 2.0) * if next() < 0.3 { -1.0 } else { 1.0 });
        let gain: [f64; N] = core::array::from_fn(|_| 0.5 + next() * 3.0);
        let min_bias = bias.iter().fold(f64::INFINITY, |m, b| m.min(b.abs()));
        let e_max = enc.iter().fold(0.0f64, |m, e| m.max(e[0].abs() + e[1].abs()));
        p.quiet_x = min_bias * 2f64.powi(-62) / e_max;
        p.quiet_s = min_bias * 2f64.powi(-62) / (2.0 * 3.5);
        let (mut v1, mut r1, mut o1) = ([0.0f64; N], [0.0f64; N], [0.0f64; N]);
        let (mut v2, mut r2, mut p2, mut o2) = (v1, [0u8; N], r1, o1);
        let mut spikes = Spikes::<N>::new();
        let tiny = [0.0, -0.0, 5e-324, -1e-323, 2.2e-308, 1e-30];
        let mut j = [0.0f64; N];
        for step in 0..3000 {
            let pick = |k: usize| tiny[(step * 7 + k * 3) % tiny.len()];
            let x = if step % 3 == 0 { [next() - 0.5, next() - 0.5] } else { [pick(0), pick(1)] };
            let inh = if step % 4 == 0 { [next() - 0.5, pick(2)] } else { [pick(3), pick(4)] };
            crate::decode::encode(&enc, &bias, &x, &mut j);
            for sk in inh {
                for (jk, g) in j.iter_mut().zip(&gain) {
                    *jk += *g * sk;
                }
            }
            reference(&p, &j, &mut v1, &mut r1, &mut o1);
            p.step_encoded(&enc, &bias, &x, &gain, &inh, &mut v2, &mut r2, &mut p2, &mut o2, &mut spikes);
            for i in 0..N {
                assert_eq!(v1[i].to_bits(), v2[i].to_bits(), "voltage {i}, step {step}");
                assert!(agrees(&p, r1[i], r2[i], p2[i]), "refractory {i}, step {step}");
            }
        }
    }

    /// Refractory periods (τ_ref, with a seed each) against the reference: the countdown
    /// to the partial step must agree with the reference's. Strong currents, so that most
    /// neurons spike at once. Counts of type C.
    fn refractory<C: Count + Into<u32> + core::fmt::Debug, const N: usize>(periods: &[(f64, u64)]) {
        for &(tau_ref, seed) in periods {
            let p = Lif::new(0.001f64, 0.02, tau_ref, 0.0, 1.0);
            let mut next = uniform(seed);
            let (mut v1, mut r1, mut o1) = ([0.0f64; N], [0.0f64; N], [0.0f64; N]);
            let (mut v2, mut r2, mut p2, mut o2) = ([0.0f64; N], [C::ZERO; N], [0.0f64; N], [0.0f64; N]);
            let mut spikes = Spikes::<N>::new();
            let mut total = 0;
            let steps = 3000;
            for _ in 0..steps {
                let j: [f64; N] = core::array::from_fn(|_| next() * 80.0 - 1.0);
                reference(&p, &j, &mut v1, &mut r1, &mut o1);
                p.step(&j, &mut v2, &mut r2, &mut p2, &mut o2, &mut spikes);
                for i in 0..N {
                    assert_eq!(v1[i].to_bits(), v2[i].to_bits(), "voltage {i}, tau_ref {tau_ref}, N {N}");
                    assert!(agrees(&p, r1[i], r2[i], p2[i]), "refractory {i}, tau_ref {tau_ref}, N {N}: {:?}", r2[i]);
                }
                total += spikes.len();
            }
            // Each neuron spikes about once per refractory period and a step or two.
            let per_neuron = steps as f64 / (tau_ref * 1000.0 + 2.0);
            assert!(total as f64 > 0.7 * per_neuron * N as f64, "{total}");
        }
    }

    #[test]
    fn refractory_periods_of_several_steps_match_the_reference() {
        // Batches of eight only, a short last batch too, and only a short one.
        let periods = [(0.0035, 8u64), (0.0004, 9), (0.0, 10)];
        refractory::<u8, 64>(&periods);
        refractory::<u8, 13>(&periods);
        refractory::<u8, 5>(&periods);
        // A period a byte cannot count (260 steps): the wider counts.
        refractory::<u16, 16>(&[(0.26, 11)]);
        refractory::<u32, 16>(&[(0.26, 12)]);
    }

    /// An ensemble inhibited on and off, with inhibitions around the strength at which
    /// its currents cross 0: the skipped steps (resting, currents bounded ≤ 0) against the
    /// reference.
    fn rests<F: Real + PartialEq>(seed: u64, spoil: f64) -> (usize, usize) {
        const N: usize = 203;
        let lif = Lif::new(F::from_f64(0.001), F::from_f64(0.02), F::from_f64(0.002), F::ZERO, F::ONE);
        let mut next = uniform(seed);
        // Nengo's parametrisation: gain g, intercept c, bias 1 − g·c, encoder g·u, |u| = 1.
        let mut enc = [[F::ZERO; 2]; N];
        let (mut bias, mut gain) = ([F::ZERO; N], [F::ZERO; N]);
        for i in 0..N {
            let (g, c, a) = (0.5 + next() * 20.0, next() * 1.8 - 0.9, next() * core::f64::consts::TAU);
            gain[i] = F::from_f64(g);
            bias[i] = F::from_f64(1.0 - g * c);
            enc[i] = [F::from_f64(g * libm::cos(a)), F::from_f64(g * libm::sin(a))];
        }
        let flat: std::vec::Vec<F> = enc.iter().flatten().copied().collect();
        let v0 = [F::ZERO; N];
        let mut rest = Rest::new(&flat, 2, &bias, &gain, 2, F::ZERO, &v0).expect("applies");
        rest.level = F::from_f64(rest.level.to_f64() + spoil);
        let lif = Lif { rest: Some(rest), ..lif };
        let (mut v1, mut r1, mut o1) = (v0, [F::ZERO; N], [F::ZERO; N]);
        let (mut v2, mut r2, mut p2, mut o2) = (v0, [0u8; N], [F::ZERO; N], [F::ZERO; N]);
        let mut spikes = Spikes::<N>::new();
        let mut j = [F::ZERO; N];
        let (mut skipped, mut total) = (0, 0);
        for step in 0..6000 {
            let x = [F::from_f64(next() * 1.6 - 0.8), F::from_f64(next() * 1.6 - 0.8)];
            // Phases of 200 steps: released, then inhibited at a strength that sweeps
            // across the point where the last current reaches 0.
            let inh = if step / 200 % 2 == 0 {
                [F::from_f64(next() * 0.2 - 0.1), F::ZERO]
            } else {
                [F::from_f64(-1.0 - next() * 7.0), F::from_f64(-next() * 0.5)]
            };
            crate::decode::encode(&enc, &bias, &x, &mut j);
            for sk in inh {
                for (jk, g) in j.iter_mut().zip(&gain) {
                    *jk += *g * sk;
                }
            }
            reference(&lif, &j, &mut v1, &mut r1, &mut o1);
            skipped += usize::from(spikes.rest && rest.holds(&x, &inh));
            lif.step_encoded(&enc, &bias, &x, &gain, &inh, &mut v2, &mut r2, &mut p2, &mut o2, &mut spikes);
            for i in 0..N {
                assert_eq!(v1[i].to_f64().to_bits(), v2[i].to_f64().to_bits(), "voltage {i}, step {step}");
                assert_eq!(o1[i], o2[i], "output {i}, step {step}");
                assert!(agrees(&lif, r1[i], r2[i], p2[i]), "refractory {i}, step {step}");
            }
            let expected: std::vec::Vec<u32> = (0..N as u32).filter(|&i| o1[i as usize] != F::ZERO).collect();
            assert_eq!(spikes.as_slice(), &expected[..], "step {step}");
            total += expected.len();
        }
        (skipped, total)
    }

    #[test]
    fn resting_inhibited_ensembles_skip_steps_with_the_reference_bits() {
        for (seed, (skipped, spikes)) in [(12, rests::<f64>(12, 0.0)), (13, rests::<f32>(13, 0.0))] {
            // Both kinds of step must occur often.
            assert!(skipped > 1000 && spikes > 20_000, "seed {seed}: {skipped} skipped, {spikes} spikes");
        }
    }

    #[test]
    #[should_panic(expected = "voltage")]
    fn a_rest_level_too_high_is_caught() {
        // The test above can fail: a level raised by 0.1 skips steps whose currents are
        // positive.
        rests::<f64>(12, 0.1);
    }

    #[test]
    fn rest_applies_only_where_a_resting_voltage_is_plus_zero() {
        let (enc, bias, gain) = ([1.0f64, -1.0], [0.5, -0.5], [1.0, 1.0]);
        assert!(Rest::new(&enc, 1, &bias, &gain, 1, 0.0, &[0.0, 0.0]).is_some());
        assert!(Rest::new(&enc, 1, &bias, &gain, 1, -0.0, &[0.0, 0.0]).is_none());
        assert!(Rest::new(&enc, 1, &bias, &gain, 1, -1.0, &[0.0, 0.0]).is_none());
        assert!(Rest::new(&enc, 1, &bias, &gain, 1, 0.0, &[0.0, -0.0]).is_none());
        assert!(Rest::new(&enc, 1, &bias, &[1.0, 0.0], 1, 0.0, &[0.0, 0.0]).is_none());
        assert!(Rest::new(&enc, 1, &[0.5, 0.0], &gain, 1, 0.0, &[0.0, 0.0]).is_none());
        let rest = Rest::new(&enc, 1, &bias, &gain, 1, 0.0, &[0.0, 0.0]).expect("applies");
        // J = 0.5 + x + s at most: needs s ≤ −0.5 − |x|, with a little slack.
        assert!(rest.holds(&[0.25], &[-0.76]));
        assert!(!rest.holds(&[0.25], &[-0.75]));
        assert!(!rest.holds(&[f64::NAN], &[-10.0]));
        assert!(!rest.holds(&[0.0], &[f64::NEG_INFINITY]));
    }

    fn compacts<const N: usize>(seed: u64, density: f64) {
        // Voltages after the body: above 1 where spiking, else at most 1 (1 itself, NaN).
        let mut next = uniform(seed);
        let kept = [1.0, 0.0, -0.0, 0.5, f64::NAN, f64::NEG_INFINITY];
        let v: [f64; N] =
            core::array::from_fn(|i| if next() < density { 1.0 + f64::EPSILON + next() } else { kept[i % kept.len()] });
        let mut idx = [0u32; N];
        let len = compact(&v, &mut idx);
        let expected: std::vec::Vec<u32> = (0..N as u32).filter(|&i| v[i as usize] > 1.0).collect();
        assert_eq!(&idx[..len], &expected[..], "N = {N}, density {density}");
        let v32: [f32; N] = core::array::from_fn(|i| v[i] as f32);
        let len = compact(&v32, &mut idx);
        let expected: std::vec::Vec<u32> = (0..N as u32).filter(|&i| v32[i as usize] > 1.0).collect();
        assert_eq!(&idx[..len], &expected[..], "f32, N = {N}, density {density}");
    }

    #[test]
    fn compaction_lists_the_flagged_neurons_in_order() {
        for (k, d) in [0.0, 0.03, 0.5, 1.0].into_iter().enumerate() {
            compacts::<1>(k as u64, d);
            compacts::<7>(k as u64, d);
            compacts::<8>(k as u64, d);
            compacts::<203>(k as u64, d);
            compacts::<1000>(k as u64, d);
        }
    }

    #[test]
    fn expm1_of_negative_zero_is_negative_zero() {
        // The vector body relies on it for neurons in their refractory period.
        assert_eq!(libm::expm1(-0.0f64).to_bits(), (-0.0f64).to_bits());
        assert_eq!(libm::expm1f(-0.0f32).to_bits(), (-0.0f32).to_bits());
    }
}
