//! Synapse filters and delay lines. Filters of equal kind and time constant are merged
//! by the code generator into one state vector each (as Nengo's operator merger does),
//! so one loop advances all of them; their inputs are never summed before filtering,
//! which would change the rounding.

use crate::real::Real;

/// `x ← a·x + b·u` (zero-order-hold lowpass).
#[inline]
pub fn lowpass<F: Real, const K: usize>(a: F, b: F, x: &mut [F; K], u: &[F; K]) {
    for (x, u) in x.iter_mut().zip(u) {
        *x = a * *x + b * *u;
    }
}

/// Nengo's `NoD` form of the alpha synapse: two states per channel; the output is `x2`.
#[inline]
pub fn alpha<F: Real, const K: usize>(a: [[F; 2]; 2], b: [F; 2], x1: &mut [F; K], x2: &mut [F; K], u: &[F; K]) {
    for ((p, q), u) in x1.iter_mut().zip(x2.iter_mut()).zip(u) {
        let (s1, s2) = (*p, *q);
        *p = a[0][0] * s1 + a[0][1] * s2 + b[0] * *u;
        *q = a[1][0] * s1 + a[1][1] * s2 + b[1] * *u;
    }
}

/// A delay of `S` steps on an `R`-vector: reading gives what was written `S` writes ago.
#[derive(Clone, Copy)]
pub struct Delay<F, const S: usize, const R: usize> {
    data: [[F; R]; S],
    head: usize,
}

impl<F: Real, const S: usize, const R: usize> Delay<F, S, R> {
    pub fn new() -> Self {
        const { assert!(S > 0, "a delay line has at least one slot") };
        Delay { data: [[F::ZERO; R]; S], head: 0 }
    }

    #[inline]
    pub fn read(&self) -> &[F; R] {
        // `head < S` always; the fallback keeps the path panic-free.
        self.data.get(self.head).unwrap_or(&self.data[0])
    }

    #[inline]
    pub fn write(&mut self, v: &[F; R]) {
        if let Some(slot) = self.data.get_mut(self.head) {
            *slot = *v;
        }
        self.head = if self.head + 1 == S { 0 } else { self.head + 1 };
    }
}

impl<F: Real, const S: usize, const R: usize> Default for Delay<F, S, R> {
    fn default() -> Self {
        Self::new()
    }
}

/// Arrivals of explicit synapses with per-synapse delays: one row per future step.
#[derive(Clone, Copy)]
pub struct Arrivals<F, const R: usize, const SLOTS: usize> {
    rows: [[F; R]; SLOTS],
}

impl<F: Real, const R: usize, const SLOTS: usize> Arrivals<F, R, SLOTS> {
    pub fn new() -> Self {
        const { assert!(SLOTS > 0, "at least the current step's row") };
        Arrivals { rows: [[F::ZERO; R]; SLOTS] }
    }

    #[inline]
    fn slot(steps: u64) -> usize {
        (steps % SLOTS as u64) as usize
    }

    /// What arrives at step `steps`.
    #[inline]
    pub fn now(&self, steps: u64) -> &[F; R] {
        self.rows.get(Self::slot(steps)).unwrap_or(&self.rows[0])
    }

    /// Send `out` (the pre neurons' outputs) along the synapse lists (CSR by pre neuron:
    /// `offsets[i]..offsets[i + 1]` index `post`, `weight` and `delay`).
    #[inline]
    pub fn deliver(&mut self, steps: u64, out: &[F], offsets: &[u32], post: &[u32], weight: &[F], delay: &[u32]) {
        let now = Self::slot(steps);
        for (i, s) in out.iter().enumerate() {
            if *s == F::ZERO {
                continue;
            }
            let (Some(&a), Some(&b)) = (offsets.get(i), offsets.get(i + 1)) else { continue };
            for k in a as usize..b as usize {
                let (Some(&p), Some(&w), Some(&d)) = (post.get(k), weight.get(k), delay.get(k)) else { continue };
                let slot = (now + d as usize) % SLOTS;
                if let Some(x) = self.rows.get_mut(slot).and_then(|r| r.get_mut(p as usize)) {
                    *x += w * *s;
                }
            }
        }
    }

    /// Take the row of step `steps`, leaving zeros for the step `SLOTS` later.
    #[inline]
    pub fn take(&mut self, steps: u64) -> [F; R] {
        match self.rows.get_mut(Self::slot(steps)) {
            Some(row) => core::mem::replace(row, [F::ZERO; R]),
            None => [F::ZERO; R],
        }
    }
}

impl<F: Real, const R: usize, const SLOTS: usize> Default for Arrivals<F, R, SLOTS> {
    fn default() -> Self {
        Self::new()
    }
}
