//! Streaming filters of filter nodes (EMG pre-processing): biquad sections in transposed
//! direct form II, running RMS or mean over a window, and an integrator. Coefficients
//! are computed by the compiler; these are the per-sample updates of `snnc simulate`.

use crate::real::Real;

/// One second-order section, `a0 = 1`.
#[derive(Debug, Clone, Copy)]
pub struct Biquad<F> {
    pub b: [F; 3],
    pub a: [F; 2],
}

impl<F: Real> Biquad<F> {
    #[inline]
    pub fn step(&self, z: &mut [F; 2], v: F) -> F {
        let y = self.b[0] * v + z[0];
        z[0] = self.b[1] * v - self.a[0] * y + z[1];
        z[1] = self.b[2] * v - self.a[1] * y;
        y
    }
}

/// The last `W` samples (squared for RMS); the mean is summed afresh each step.
#[derive(Clone, Copy)]
pub struct Window<F, const W: usize> {
    buf: [F; W],
    pos: usize,
}

impl<F: Real, const W: usize> Window<F, W> {
    pub fn new() -> Self {
        const { assert!(W > 0, "a window holds at least one sample") };
        Window { buf: [F::ZERO; W], pos: 0 }
    }

    #[inline]
    pub fn step(&mut self, x: F, rms: bool) -> F {
        if let Some(slot) = self.buf.get_mut(self.pos) {
            *slot = if rms { x * x } else { x };
        }
        self.pos = if self.pos + 1 == W { 0 } else { self.pos + 1 };
        let mut sum = F::ZERO;
        for v in &self.buf {
            sum += *v;
        }
        let mean = sum / F::from_f64(W as f64);
        if rms {
            mean.sqrt()
        } else {
            mean
        }
    }
}

impl<F: Real, const W: usize> Default for Window<F, W> {
    fn default() -> Self {
        Self::new()
    }
}

/// `acc ← acc + dt·x`.
#[inline]
pub fn integrate<F: Real>(acc: &mut F, dt: F, x: F) -> F {
    *acc += dt * x;
    *acc
}
