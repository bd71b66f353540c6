//! Nengo's `LIF.step`, bit for bit, fast: lanes of 8 neurons go through a branch-free
//! body the optimiser vectorises; the rare neurons whose refractory period ends inside
//! the step (a partial sub-step, which needs `expm1` of a run-time value) and the
//! neurons that spiked (whose spike time needs `log1p`) are finished on a scalar path
//! afterwards. Every neuron gets exactly the operations of the reference formula:
//!
//! ```text
//! r ← r − dt;  δ ← clip(dt − r, 0, dt);  v ← v − (J − v)·expm1(−δ/τ_rc)
//! v > 1:  spike, r ← τ_ref + dt + τ_rc·log1p(−(v − 1)/(J − 1)), v ← 0
//! else:   v ← max(v, v_min)
//! ```
//!
//! With δ = dt the factor is the constant `decay`; with δ = 0 it is expm1(−0) = −0.

use crate::real::Real;
use crate::spikes::Spikes;

/// Lanes per vector body (8 × f64 is one AVX-512 register, two AVX2 ones).
pub const LANES: usize = 8;
const _: () = assert!(LANES == 8, "lane masks are one byte per lane in a u64");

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

    /// Step N neurons with input currents `j`; `out` gets spike heights, `spikes` the
    /// indices of the neurons that spiked, in order. Always inlined, so it is compiled
    /// with the target features of the caller (the multiversioned step).
    #[inline(always)]
    pub fn step<const N: usize>(
        &self,
        j: &[F; N],
        v: &mut [F; N],
        r: &mut [F; N],
        out: &mut [F; N],
        spikes: &mut Spikes<N>,
    ) {
        spikes.clear();
        let (jc, jt) = j.as_chunks::<LANES>();
        let (vc, vt) = v.as_chunks_mut::<LANES>();
        let (rc, rt) = r.as_chunks_mut::<LANES>();
        let (oc, ot) = out.as_chunks_mut::<LANES>();
        for (c, (((jl, vl), rl), ol)) in jc.iter().zip(vc.iter_mut()).zip(rc.iter_mut()).zip(oc.iter_mut()).enumerate()
        {
            let (fired, partial) = self.lanes(jl, vl, rl, ol);
            if fired | partial != 0 {
                self.finish(c * LANES, fired, partial, jl, vl, rl, ol, spikes);
            }
        }
        let base = jc.len() * LANES;
        for (k, (((j, v), r), o)) in jt.iter().zip(vt.iter_mut()).zip(rt.iter_mut()).zip(ot.iter_mut()).enumerate() {
            if self.step_one(*j, v, r, o) {
                spikes.push(base + k);
            }
        }
    }

    /// The branch-free body. Neurons with a partial sub-step are left untouched; neurons
    /// that spiked keep their pre-reset voltage for [`Self::finish`]. Returns the lane
    /// masks (spiked, partial), one byte per lane (so the comparisons vectorise).
    #[inline(always)]
    fn lanes(&self, j: &[F; LANES], v: &mut [F; LANES], r: &mut [F; LANES], out: &mut [F; LANES]) -> (u64, u64) {
        let dt = self.dt;
        let mut fired = [0u8; LANES];
        let mut partial = [0u8; LANES];
        for l in 0..LANES {
            let (jj, v0, r0) = (j[l], v[l], r[l]);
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
            v[l] = if part {
                v0
            } else if f {
                vn
            } else {
                kept
            };
            r[l] = if part { r0 } else { rr };
            out[l] = if f { self.spike } else { F::ZERO };
            fired[l] = u8::from(f);
            partial[l] = u8::from(part);
        }
        (u64::from_le_bytes(fired), u64::from_le_bytes(partial))
    }

    /// The scalar rest of a lane group: partial sub-steps by the reference formula,
    /// spike times of the others, then the spike indices in order.
    #[allow(clippy::too_many_arguments)]
    #[inline(never)]
    fn finish<const N: usize>(
        &self,
        base: usize,
        mut fired: u64,
        partial: u64,
        j: &[F; LANES],
        v: &mut [F; LANES],
        r: &mut [F; LANES],
        out: &mut [F; LANES],
        spikes: &mut Spikes<N>,
    ) {
        for l in bits(fired) {
            let vn = v[l];
            let t_spike = self.dt + self.tau_rc * (-(vn - F::ONE) / (j[l] - F::ONE)).log1p();
            v[l] = F::ZERO;
            r[l] = self.tau_ref + t_spike;
        }
        for l in bits(partial) {
            if self.step_one(j[l], &mut v[l], &mut r[l], &mut out[l]) {
                fired |= 1 << (8 * l);
            }
        }
        for l in bits(fired) {
            spikes.push(base + l);
        }
    }
}

/// Lanes whose mask byte is set, lowest first.
#[inline]
fn bits(mut m: u64) -> impl Iterator<Item = usize> {
    core::iter::from_fn(move || {
        (m != 0).then(|| {
            let l = m.trailing_zeros() as usize / 8;
            m &= !(0xFF << (8 * l));
            l
        })
    })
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

    fn run<F: Real + PartialEq>(seed: u64) {
        const N: usize = 203;
        let p = Lif::new(F::from_f64(0.001), F::from_f64(0.02), F::from_f64(0.002), F::ZERO, F::ONE);
        // A small LCG: the test needs varied currents, not good randomness.
        let mut s = seed;
        let mut next = || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut j = [F::ZERO; N];
        let (mut v1, mut r1, mut o1) = ([F::ZERO; N], [F::ZERO; N], [F::ZERO; N]);
        for x in v1.iter_mut() {
            *x = F::from_f64(next());
        }
        let (mut v2, mut r2, mut o2) = (v1, r1, o1);
        let mut spikes = Spikes::<N>::new();
        let mut total = 0;
        for _ in 0..2000 {
            for x in j.iter_mut() {
                *x = F::from_f64(next() * 6.0 - 2.0);
            }
            reference(&p, &j, &mut v1, &mut r1, &mut o1);
            p.step(&j, &mut v2, &mut r2, &mut o2, &mut spikes);
            for i in 0..N {
                assert_eq!(v1[i].to_f64().to_bits(), v2[i].to_f64().to_bits(), "voltage {i}");
                assert_eq!(r1[i].to_f64().to_bits(), r2[i].to_f64().to_bits(), "refractory {i}");
                assert_eq!(o1[i], o2[i]);
            }
            let expected: std::vec::Vec<u32> = (0..N as u32).filter(|&i| o1[i as usize] != F::ZERO).collect();
            assert_eq!(spikes.as_slice(), &expected[..]);
            total += expected.len();
        }
        assert!(total > 5_000, "the test must exercise spikes: {total}");
    }

    #[test]
    fn vector_body_matches_the_reference_bit_for_bit() {
        run::<f64>(1);
        run::<f64>(2);
        run::<f32>(3);
    }

    #[test]
    fn expm1_of_negative_zero_is_negative_zero() {
        // The vector body relies on it for neurons in their refractory period.
        assert_eq!(libm::expm1(-0.0f64).to_bits(), (-0.0f64).to_bits());
        assert_eq!(libm::expm1f(-0.0f32).to_bits(), (-0.0f32).to_bits());
    }
}
