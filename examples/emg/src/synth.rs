//! Seed 000's training protocol (Sec. 3.4), synthetic: 60 s, 8 cycles of about 7.5 s;
//! in each cycle every finger from thumb to pinky is pressed once for 300–500 ms, with
//! rests between. Not a human recording: each finger drives the 8 channels with its own
//! fixed pattern (the paper: every channel is active for every finger, the combination
//! identifies it), as zero-mean noise whose amplitude follows a smooth press envelope,
//! over a resting noise floor — the amplitude-modulated noise sEMG is.

use crate::{Sample, Segment, CHANNELS, FINGERS, RATE};
use rand::{Rng, SeedableRng};
use rand_distr::{Distribution, StandardNormal};

/// Relative activation of each channel per finger (thumb..pinky).
const PATTERN: [[f64; CHANNELS]; 5] = [
    [0.9, 0.6, 0.2, 0.1, 0.1, 0.2, 0.5, 0.8],
    [0.3, 0.9, 0.8, 0.3, 0.1, 0.1, 0.2, 0.3],
    [0.2, 0.4, 0.9, 0.8, 0.3, 0.1, 0.1, 0.2],
    [0.1, 0.2, 0.4, 0.9, 0.8, 0.4, 0.1, 0.1],
    [0.1, 0.1, 0.2, 0.4, 0.8, 0.9, 0.6, 0.2],
];
/// RMS (int8 units) of a fully active channel, and of the resting floor.
const ACTIVE_RMS: f64 = 40.0;
const FLOOR_RMS: f64 = 2.0;

/// The protocol's timing.
#[derive(Debug, Clone, Copy)]
pub struct Protocol {
    pub cycles: usize,
    pub cycle_seconds: f64,
    pub press_seconds: (f64, f64),
}

impl Default for Protocol {
    fn default() -> Protocol {
        Protocol { cycles: 8, cycle_seconds: 7.5, press_seconds: (0.3, 0.5) }
    }
}

impl Protocol {
    /// The recording as alternating rests and presses (rest first).
    pub fn record(&self, seed: u64) -> Vec<Segment> {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let slot = self.cycle_seconds / FINGERS.len() as f64;
        let mut out = Vec::new();
        for _ in 0..self.cycles {
            for (f, pattern) in PATTERN.iter().enumerate() {
                let press = rng.random_range(self.press_seconds.0..=self.press_seconds.1);
                let lead = rng.random_range(0.2..=(slot - press - 0.2).max(0.2));
                out.push(noise(&mut rng, (lead * RATE) as usize, None, &[0.0; CHANNELS]));
                out.push(noise(&mut rng, (press * RATE) as usize, Some(f), pattern));
                out.push(noise(&mut rng, ((slot - lead - press).max(0.0) * RATE) as usize, None, &[0.0; CHANNELS]));
            }
        }
        out.retain(|s| !s.samples.is_empty());
        out
    }
}

/// `n` samples of noise with the given pattern under a raised-cosine envelope.
fn noise(rng: &mut impl Rng, n: usize, finger: Option<usize>, pattern: &[f64; CHANNELS]) -> Segment {
    let ramp = (0.05 * RATE) as usize;
    let samples = (0..n)
        .map(|i| {
            let edge = i.min(n - 1 - i);
            let env =
                if edge >= ramp { 1.0 } else { 0.5 - 0.5 * (std::f64::consts::PI * edge as f64 / ramp as f64).cos() };
            let mut s: Sample = [0; CHANNELS];
            for (c, v) in s.iter_mut().enumerate() {
                let rms = (FLOOR_RMS.powi(2) + (ACTIVE_RMS * pattern[c] * env).powi(2)).sqrt();
                let x: f64 = StandardNormal.sample(rng);
                *v = (x * rms).round().clamp(-128.0, 127.0) as i8;
            }
            s
        })
        .collect();
    Segment { samples, finger }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_protocol_presses_each_finger_once_per_cycle_in_order() {
        let segs = Protocol::default().record(1);
        let presses: Vec<usize> = segs.iter().filter_map(|s| s.finger).collect();
        assert_eq!(presses.len(), 40);
        assert!(presses.chunks(5).all(|c| c == [0, 1, 2, 3, 4]));
        let total: usize = segs.iter().map(|s| s.samples.len()).sum();
        assert!((total as f64 / RATE - 60.0).abs() < 0.5, "{total}");
        for s in segs.iter().filter(|s| s.finger.is_some()) {
            let secs = s.samples.len() as f64 / RATE;
            assert!((0.295..=0.5).contains(&secs), "{secs}");
        }
        assert_eq!(Protocol::default().record(1), segs, "deterministic");
    }
}
