//! Nengo's `LIF.step`, bit for bit, fast. Every neuron gets exactly the operations of
//! the reference formula:
//!
//! ```text
//! r ← r − dt;  δ ← clip(dt − r, 0, dt);  v ← v − (J − v)·expm1(−δ/τ_rc)
//! v > 1:  spike, r ← τ_ref + dt + τ_rc·log1p(−(v − 1)/(J − 1)), v ← 0
//! else:   v ← max(v, v_min)
//! ```
//!
//! in three passes: a branch-free loop over all neurons the optimiser vectorises (with
//! δ = dt the factor is the constant `decay`, with δ = 0 it is expm1(−0) = −0), which
//! flags the neurons whose refractory period ends inside the step (a partial sub-step:
//! expm1 of a run-time value) and those that spiked; then the partial sub-steps, and the
//! spike times (log1p), each eight neurons at a time through [`Real::expm1_lanes`] and
//! [`Real::log1p_lanes`] (for f64 vectorised, [`crate::lanes`]).

use crate::real::Real;
use crate::spikes::Spikes;

/// Lanes per batch of the partial and spike passes.
pub const LANES: usize = 8;

/// Flag: the neuron spiked (its voltage is the pre-reset one until the spike pass).
pub(crate) const FIRED: u8 = 1;
/// Flag: the neuron's refractory period ends inside this step (untouched by the body).
pub(crate) const PARTIAL: u8 = 2;

#[derive(Debug, Clone, Copy)]
pub struct Lif<F> {
    pub dt: F,
    pub tau_rc: F,
    pub tau_ref: F,
    pub min_voltage: F,
    /// Output of a spiking neuron: amplitude / dt.
    pub spike: F,
    /// expm1(−dt/τ_rc).
    pub decay: F,
}

/// Up to eight neuron indices gathered for one lane call.
struct Batch {
    idx: [usize; LANES],
    len: usize,
}

impl Batch {
    fn new() -> Batch {
        Batch { idx: [0; LANES], len: 0 }
    }
    /// Adds `i`; true when the batch is full.
    #[inline(always)]
    fn push(&mut self, i: usize) -> bool {
        if let Some(slot) = self.idx.get_mut(self.len) {
            *slot = i;
            self.len += 1;
        }
        self.len == LANES
    }
    /// The neuron of lane `k`, below `N` (unused lanes repeat the first neuron; their
    /// results are dropped). The clamp lets the optimiser drop bounds checks.
    #[inline(always)]
    fn at<const N: usize>(&self, k: usize) -> usize {
        let i = match self.idx.get(k) {
            Some(&i) if k < self.len => i,
            _ => self.idx[0],
        };
        if i < N {
            i
        } else {
            0
        }
    }
}

impl<F: Real> Lif<F> {
    pub fn new(dt: F, tau_rc: F, tau_ref: F, min_voltage: F, amplitude: F) -> Lif<F> {
        Lif { dt, tau_rc, tau_ref, min_voltage, spike: amplitude / dt, decay: (-dt / tau_rc).expm1() }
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

    /// Step N neurons with input currents `j`; `out` gets spike heights (M = N), or is
    /// empty (M = 0) when nothing reads them; `spikes` gets the indices of the neurons
    /// that spiked, in order. Always inlined, so it is compiled
    /// with the target features of the caller (the multiversioned step).
    #[inline(always)]
    pub fn step<const N: usize, const M: usize>(
        &self,
        j: &[F; N],
        v: &mut [F; N],
        r: &mut [F; N],
        out: &mut [F; M],
        spikes: &mut Spikes<N>,
    ) {
        self.run(|i| j[i], v, r, out, spikes);
    }

    /// [`Self::step`] of an ensemble whose input currents are only its encoded input,
    /// `J = bias + enc · x` (`decode::encoded_current`, as `decode::encode` computes it),
    /// computed where it is used instead of through an array.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub fn step_encoded<const N: usize, const D: usize, const M: usize>(
        &self,
        enc: &[[F; D]; N],
        bias: &[F; N],
        x: &[F; D],
        v: &mut [F; N],
        r: &mut [F; N],
        out: &mut [F; M],
        spikes: &mut Spikes<N>,
    ) {
        self.run(|i| crate::decode::encoded_current(&enc[i], bias[i], x), v, r, out, spikes);
    }

    /// The three passes, with neuron `i`'s input current `j(i)` (`i < N`).
    #[inline(always)]
    fn run<const N: usize, const M: usize>(
        &self,
        j: impl Fn(usize) -> F + Copy,
        v: &mut [F; N],
        r: &mut [F; N],
        out: &mut [F; M],
        spikes: &mut Spikes<N>,
    ) {
        spikes.clear();
        let Spikes { idx, len, flags } = spikes;
        let mut any = self.body(j, v, r, out, flags);
        // Plain loops rather than closures over the flags: a closure that is not inlined
        // is compiled without the target features of the step version that inlines this
        // kernel (`j` is a one-line closure, always inlined).
        if any & PARTIAL != 0 {
            let (mut batch, mut scan) = (Batch::new(), Scan::new(PARTIAL));
            while let Some(i) = scan.next(flags) {
                if batch.push(i) {
                    any |= self.partial(&batch, j, v, r, out, flags);
                    batch.len = 0;
                }
            }
            if batch.len > 0 {
                any |= self.partial(&batch, j, v, r, out, flags);
            }
        }
        if any & FIRED != 0 {
            let (mut batch, mut scan) = (Batch::new(), Scan::new(FIRED));
            while let Some(i) = scan.next(flags) {
                if let Some(slot) = idx.get_mut(*len) {
                    *slot = i as u32;
                    *len += 1;
                }
                if batch.push(i) {
                    self.spike_times(&batch, j, v, r);
                    batch.len = 0;
                }
            }
            if batch.len > 0 {
                self.spike_times(&batch, j, v, r);
            }
        }
    }

    /// The branch-free pass over every neuron. Neurons with a partial sub-step are left
    /// untouched; neurons that spiked keep their pre-reset voltage. Returns the union of
    /// the flags.
    #[inline(always)]
    fn body<const N: usize, const M: usize>(
        &self,
        j: impl Fn(usize) -> F,
        v: &mut [F; N],
        r: &mut [F; N],
        out: &mut [F; M],
        flags: &mut [u8; N],
    ) -> u8 {
        let dt = self.dt;
        let mut any = 0u8;
        for i in 0..N {
            let (jj, v0, r0) = (j(i), v[i], r[i]);
            let rr = r0 - dt;
            let mut delta = dt - rr;
            delta = if delta < F::ZERO { F::ZERO } else { delta };
            delta = if delta > dt { dt } else { delta };
            let full = delta == dt;
            let part = !full & (delta != F::ZERO);
            let e = if full { self.decay } else { F::NEG_ZERO };
            let vn = v0 - (jj - v0) * e;
            let f = (vn > F::ONE) & !part;
            let kept = if vn < self.min_voltage { self.min_voltage } else { vn };
            v[i] = if part {
                v0
            } else if f {
                vn
            } else {
                kept
            };
            r[i] = if part { r0 } else { rr };
            if let Some(o) = out.get_mut(i) {
                *o = if f { self.spike } else { F::ZERO };
            }
            let flag = u8::from(f) | (u8::from(part) << 1);
            flags[i] = flag;
            any |= flag;
        }
        any
    }

    /// Partial sub-steps of up to eight neurons by the reference formula; those that
    /// spike are flagged and keep their pre-reset voltage. Returns FIRED if one did.
    #[inline(always)]
    fn partial<const N: usize, const M: usize>(
        &self,
        b: &Batch,
        j: impl Fn(usize) -> F,
        v: &mut [F; N],
        r: &mut [F; N],
        out: &mut [F; M],
        flags: &mut [u8; N],
    ) -> u8 {
        let dt = self.dt;
        let ix: [usize; LANES] = core::array::from_fn(|k| b.at::<N>(k));
        let rr: [F; LANES] = core::array::from_fn(|k| r[ix[k]] - dt);
        let arg: [F; LANES] = core::array::from_fn(|k| {
            let mut delta = dt - rr[k];
            if delta < F::ZERO {
                delta = F::ZERO;
            }
            if delta > dt {
                delta = dt;
            }
            -delta / self.tau_rc
        });
        let e = F::expm1_lanes(arg);
        let mut fired = 0;
        for (k, &i) in ix.iter().enumerate().take(b.len) {
            let vv = v[i] - (j(i) - v[i]) * e[k];
            if vv > F::ONE {
                if let Some(o) = out.get_mut(i) {
                    *o = self.spike;
                }
                v[i] = vv;
                flags[i] |= FIRED;
                fired = FIRED;
            } else {
                if let Some(o) = out.get_mut(i) {
                    *o = F::ZERO;
                }
                v[i] = if vv < self.min_voltage { self.min_voltage } else { vv };
                r[i] = rr[k];
            }
        }
        fired
    }

    /// Spike times of up to eight neurons that spiked; resets their voltage.
    #[inline(always)]
    fn spike_times<const N: usize>(&self, b: &Batch, j: impl Fn(usize) -> F, v: &mut [F; N], r: &mut [F; N]) {
        let ix: [usize; LANES] = core::array::from_fn(|k| b.at::<N>(k));
        let x: [F; LANES] = core::array::from_fn(|k| -(v[ix[k]] - F::ONE) / (j(ix[k]) - F::ONE));
        let l = F::log1p_lanes(x);
        for (&i, &lk) in ix.iter().zip(&l).take(b.len) {
            let t_spike = self.dt + self.tau_rc * lk;
            v[i] = F::ZERO;
            r[i] = self.tau_ref + t_spike;
        }
    }
}

/// The neurons whose flags have one bit, in order, skipping eight clear neurons at a
/// time. Flags of neurons already returned may change during the scan.
struct Scan {
    bit: u8,
    /// Next word (of eight flags) to load.
    word: usize,
    /// Lanes of the loaded word still to return (the flag's bit in each byte).
    pending: u64,
    /// Index of the loaded word's first neuron.
    base: usize,
}

impl Scan {
    fn new(bit: u8) -> Scan {
        Scan { bit, word: 0, pending: 0, base: 0 }
    }

    #[inline(always)]
    fn next<const N: usize>(&mut self, flags: &[u8; N]) -> Option<usize> {
        while self.pending == 0 {
            let start = self.word * 8;
            if start >= N {
                return None;
            }
            let mut w = [0u8; 8];
            match flags.get(start..start + 8) {
                Some(b) => w.copy_from_slice(b),
                None => {
                    for (d, x) in w.iter_mut().zip(flags.get(start..).unwrap_or(&[])) {
                        *d = *x;
                    }
                }
            }
            self.pending = u64::from_le_bytes(w) & u64::from_le_bytes([self.bit; 8]);
            self.base = start;
            self.word += 1;
        }
        let lane = self.pending.trailing_zeros() as usize / 8;
        self.pending &= self.pending - 1;
        Some(self.base + lane)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The reference loop, neuron by neuron.
    fn reference<F: Real, const N: usize>(p: &Lif<F>, j: &[F; N], v: &mut [F; N], r: &mut [F; N], out: &mut [F; N]) {
        for i in 0..N {
            p.step_one(j[i], &mut v[i], &mut r[i], &mut out[i]);
        }
    }

    /// The kernel against the reference for 2000 steps of random currents: given as an
    /// array (`step`) or, if `encoded`, as random 2-d inputs through random encoders.
    fn run<F: Real + PartialEq>(seed: u64, encoded: bool) {
        const N: usize = 203;
        let p = Lif::new(F::from_f64(0.001), F::from_f64(0.02), F::from_f64(0.002), F::ZERO, F::ONE);
        // A small LCG: the test needs varied currents, not good randomness.
        let mut s = seed;
        let mut next = || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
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
        let (mut v2, mut r2, mut o2) = (v1, r1, o1);
        let (mut v3, mut r3) = (v1, r1);
        let mut spikes = Spikes::<N>::new();
        let mut total = 0;
        for _ in 0..2000 {
            let x = [F::from_f64(next() * 2.0 - 1.0), F::from_f64(next() * 2.0 - 1.0)];
            if encoded {
                crate::decode::encode(&enc, &bias, &x, &mut j);
            } else {
                for x in j.iter_mut() {
                    *x = F::from_f64(next() * 6.0 - 2.0);
                }
            }
            reference(&p, &j, &mut v1, &mut r1, &mut o1);
            if encoded {
                p.step_encoded(&enc, &bias, &x, &mut v2, &mut r2, &mut o2, &mut spikes);
                // Without the output array: the same state and spikes.
                let mut spikes3 = Spikes::<N>::new();
                p.step_encoded(&enc, &bias, &x, &mut v3, &mut r3, &mut [], &mut spikes3);
                assert_eq!(spikes3.as_slice(), spikes.as_slice());
            } else {
                p.step(&j, &mut v2, &mut r2, &mut o2, &mut spikes);
                let mut spikes3 = Spikes::<N>::new();
                p.step(&j, &mut v3, &mut r3, &mut [], &mut spikes3);
                assert_eq!(spikes3.as_slice(), spikes.as_slice());
            }
            for i in 0..N {
                assert_eq!(v1[i].to_f64().to_bits(), v2[i].to_f64().to_bits(), "voltage {i}");
                assert_eq!(r1[i].to_f64().to_bits(), r2[i].to_f64().to_bits(), "refractory {i}");
                assert_eq!(o1[i], o2[i]);
                assert_eq!(v2[i].to_f64().to_bits(), v3[i].to_f64().to_bits(), "voltage without out {i}");
                assert_eq!(r2[i].to_f64().to_bits(), r3[i].to_f64().to_bits(), "refractory without out {i}");
            }
            let expected: std::vec::Vec<u32> = (0..N as u32).filter(|&i| o1[i as usize] != F::ZERO).collect();
            assert_eq!(spikes.as_slice(), &expected[..]);
            total += expected.len();
        }
        assert!(total > 5_000, "the test must exercise spikes: {total}");
    }

    #[test]
    fn vector_body_matches_the_reference_bit_for_bit() {
        run::<f64>(1, false);
        run::<f64>(2, false);
        run::<f32>(3, false);
    }

    #[test]
    fn encoded_currents_match_the_reference_bit_for_bit() {
        run::<f64>(4, true);
        run::<f32>(5, true);
    }

    #[test]
    fn expm1_of_negative_zero_is_negative_zero() {
        // The vector body relies on it for neurons in their refractory period.
        assert_eq!(libm::expm1(-0.0f64).to_bits(), (-0.0f64).to_bits());
        assert_eq!(libm::expm1f(-0.0f32).to_bits(), (-0.0f32).to_bits());
    }
}
