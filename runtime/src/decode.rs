//! Weighted sums `out = W · x` for connections and decoded probes. Every row is summed
//! in neuron order, as the reference simulator does, so the bits agree; the vectors run
//! across rows (independent sums), never across one row's terms.
//!
//! Weights are stored by column (one `[F; R]` per pre neuron), so the columns of all of
//! an ensemble's outgoing connections can be fused into one `R`-wide sweep.

use crate::real::Real;
use crate::spikes::Spikes;

/// Event-driven: `out[r] = Σ cols[j][r]` over the neurons `j` that spiked, with the spike
/// height already folded into `cols`. A neuron that did not spike adds ±0 in the
/// reference sum, which leaves it unchanged (the sum starts at +0 and never becomes −0),
/// so skipping it gives the same bits.
#[inline]
pub fn spikes<F: Real, const N: usize, const R: usize>(cols: &[[F; R]; N], spikes: &Spikes<N>, out: &mut [F; R]) {
    *out = [F::ZERO; R];
    for &j in spikes.as_slice() {
        if let Some(col) = cols.get(j as usize) {
            for (o, w) in out.iter_mut().zip(col) {
                *o += *w;
            }
        }
    }
}

/// Event-driven with weights that change at run time (learned): `Σ cols[j][r] · s`.
#[inline]
pub fn spikes_scaled<F: Real, const N: usize, const R: usize>(
    cols: &[[F; R]; N],
    spikes: &Spikes<N>,
    height: F,
    out: &mut [F; R],
) {
    *out = [F::ZERO; R];
    for &j in spikes.as_slice() {
        if let Some(col) = cols.get(j as usize) {
            for (o, w) in out.iter_mut().zip(col) {
                *o += *w * height;
            }
        }
    }
}

/// Dense, column-major: `out[r] = Σ_j cols[j][r] · x[j]`.
#[inline]
pub fn dense<F: Real, const N: usize, const R: usize>(cols: &[[F; R]; N], x: &[F; N], out: &mut [F; R]) {
    *out = [F::ZERO; R];
    for (col, xj) in cols.iter().zip(x) {
        for (o, w) in out.iter_mut().zip(col) {
            *o += *w * *xj;
        }
    }
}

/// Input currents of an ensemble: `j[k] = bias[k] + Σ_d enc[k][d] · x[d]` (the dot
/// product first, from +0, as the reference).
#[inline]
pub fn encode<F: Real, const N: usize, const D: usize>(enc: &[[F; D]; N], bias: &[F; N], x: &[F; D], j: &mut [F; N]) {
    for ((j, e), b) in j.iter_mut().zip(enc).zip(bias) {
        *j = encoded_current(e, *b, x);
    }
}

/// One neuron's current `bias + e · x`, the dot product first, from +0 (the simulator's
/// order, so results are bit-identical).
#[inline(always)]
pub fn encoded_current<F: Real, const D: usize>(e: &[F; D], bias: F, x: &[F; D]) -> F {
    let mut dot = F::ZERO;
    for (w, x) in e.iter().zip(x) {
        dot += *w * *x;
    }
    bias + dot
}

/// `a[i]`, or zero past the end: for indices the compiler has checked, without a panic path.
#[inline(always)]
pub fn at<F: Real>(a: &[F], i: usize) -> F {
    a.get(i).copied().unwrap_or(F::ZERO)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn event_driven_sum_equals_the_dense_sum_bit_for_bit() {
        const N: usize = 97;
        const R: usize = 3;
        let mut cols = [[0.0f64; R]; N];
        for (j, c) in cols.iter_mut().enumerate() {
            for (r, w) in c.iter_mut().enumerate() {
                *w = ((j * 7 + r * 13) as f64).sin() * 1e-3;
            }
        }
        let height = 1.0 / 0.001;
        let mut x = [0.0f64; N];
        let mut s = Spikes::<N>::new();
        for j in (0..N).filter(|j| j % 5 == 1 || j % 7 == 3) {
            x[j] = height;
            s.push(j);
        }
        let mut scaled = cols;
        scaled.iter_mut().flatten().for_each(|w| *w *= height);
        let (mut a, mut b, mut c) = ([0.0; R], [0.0; R], [0.0; R]);
        dense(&cols, &x, &mut a);
        spikes(&scaled, &s, &mut b);
        spikes_scaled(&cols, &s, height, &mut c);
        for r in 0..R {
            assert_eq!(a[r].to_bits(), b[r].to_bits());
            assert_eq!(a[r].to_bits(), c[r].to_bits());
        }
    }
}
