//! The indices of the neurons that spiked this step, in increasing order: what
//! event-driven decoding walks instead of every neuron.

#[derive(Clone, Copy)]
pub struct Spikes<const N: usize> {
    pub(crate) idx: [u32; N],
    pub(crate) len: usize,
    /// Whether every neuron rests after this step (`lif::Rest`): state of the kernel.
    pub(crate) rest: bool,
}

impl<const N: usize> Spikes<N> {
    pub const fn new() -> Self {
        Spikes { idx: [0; N], len: 0, rest: false }
    }

    #[inline]
    pub fn clear(&mut self) {
        self.len = 0;
    }

    /// Append `i` (callers push in increasing order; at most N pushes per step).
    #[inline]
    pub fn push(&mut self, i: usize) {
        if let Some(slot) = self.idx.get_mut(self.len) {
            *slot = i as u32;
            self.len += 1;
        }
    }

    #[inline]
    pub fn as_slice(&self) -> &[u32] {
        self.idx.get(..self.len).unwrap_or(&[])
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
}

impl<const N: usize> Default for Spikes<N> {
    fn default() -> Self {
        Self::new()
    }
}
