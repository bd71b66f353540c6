//! Open/close cycles for seed 003's regressions (`models/semg_regression.snn`): sEMG with
//! the hand-closure reference the subject followed (0 open … 1 closed), as the model's
//! dataset CSV (`t`, `emg[0]`…`emg[7]`, `closure`).
//!
//! - [`real`]: the libemg Myo recordings of close, open and rest (classes 0, 1, 2)
//!   spliced into cycles: rest 1 s, close 1.4 s, rest 0.4 s, open 1.4 s (4.2 s). Each
//!   recording of about 3 s gives two pieces, so repetition r gives cycles 2r and 2r+1,
//!   eight in all, no sample in two cycles. The reference rises over the first 0.3 s of
//!   the close (a raised cosine), holds 1, and falls back over the first 0.3 s of the
//!   rest after it: the hand closes while the flexors hold the fist and relaxes after.
//! - [`synthetic`]: the paper's protocol in miniature: continuous cycles of rest,
//!   closing, holding and opening, with per-phase timing jitter and a lag between the
//!   reference (the protocol's profile, given a posteriori) and the muscles' drive, so
//!   that an instant-by-instant fit is misled and soft-DTW's alignment matters. Two
//!   antagonistic synergies over 8 channels: flexion (channels 4–7 mostly), extension
//!   (0–3 mostly).

use crate::myo::Recordings;
use crate::{Sample, CHANNELS, RATE};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

/// One cycle: samples at 200 Hz, the reference closure the dataset carries at each, and
/// the closure the hand should follow, which a replay is scored on (the same for the
/// real cycles; for the synthetic ones the reference is not synchronised with it).
#[derive(Debug, Clone, PartialEq)]
pub struct Cycle {
    pub samples: Vec<Sample>,
    pub closure: Vec<f64>,
    pub performed: Vec<f64>,
}

/// Samples per piece of a recording in a real cycle (1.4 s).
const PIECE: usize = 280;
/// The rest before the close (1 s); the rest of the rest piece follows the close.
const REST_BEFORE: usize = 200;
/// Samples of a reference ramp (0.3 s).
const RAMP: usize = 60;

/// libemg's classes used here.
const CLOSE: usize = 0;
const OPEN: usize = 1;
const REST: usize = 2;

/// A raised-cosine step from 0 to 1 over `len` samples, at sample `k`.
fn rise(k: usize, len: usize) -> f64 {
    if k >= len {
        1.0
    } else {
        0.5 - 0.5 * (std::f64::consts::PI * k as f64 / len as f64).cos()
    }
}

/// The eight real cycles, in order (cycle 2r + h from repetition r, piece h).
pub fn real(rec: &Recordings) -> Result<Vec<Cycle>, String> {
    let mut out = Vec::new();
    for r in 0..crate::myo::REPS {
        for h in 0..2 {
            let piece = |class: usize| -> Result<&[Sample], String> {
                let s = &rec.get(r, class).samples;
                s.get(h * PIECE..(h + 1) * PIECE)
                    .ok_or_else(|| format!("repetition {r} class {class}: {} samples, need {}", s.len(), 2 * PIECE))
            };
            let (rest, close, open) = (piece(REST)?, piece(CLOSE)?, piece(OPEN)?);
            let mut c = Cycle { samples: Vec::new(), closure: Vec::new(), performed: Vec::new() };
            c.samples.extend_from_slice(&rest[..REST_BEFORE]);
            c.closure.extend(std::iter::repeat_n(0.0, REST_BEFORE));
            c.samples.extend_from_slice(close);
            c.closure.extend((0..PIECE).map(|k| rise(k, RAMP)));
            c.samples.extend_from_slice(&rest[REST_BEFORE..]);
            c.closure.extend((0..PIECE - REST_BEFORE).map(|k| 1.0 - rise(k, RAMP)));
            c.samples.extend_from_slice(open);
            c.closure.extend(std::iter::repeat_n(0.0, PIECE));
            c.performed = c.closure.clone();
            out.push(c);
        }
    }
    Ok(out)
}

/// Synergy weights (channel gains) of flexion and extension.
const FLEXION: [f64; CHANNELS] = [0.15, 0.10, 0.20, 0.35, 0.80, 0.95, 0.85, 0.50];
const EXTENSION: [f64; CHANNELS] = [0.80, 0.90, 0.70, 0.40, 0.15, 0.10, 0.20, 0.35];

/// The nominal phases of a synthetic cycle (s): rest, closing, holding, opening.
const PHASES: [f64; 4] = [1.0, 1.2, 1.5, 1.2];

/// A cycle's closure profile over phases of `len` samples each, at sample `k`.
fn profile(len: [usize; 4], k: usize) -> f64 {
    let [rest, closing, hold, opening] = len;
    if k < rest {
        0.0
    } else if k < rest + closing {
        rise(k - rest, closing)
    } else if k < rest + closing + hold {
        1.0
    } else {
        1.0 - rise(k - rest - closing - hold, opening)
    }
}

/// `n` synthetic cycles of about 5 s, seeded. The subject performs each phase 25 % longer
/// or shorter than the protocol says, and the muscles act `lag` behind; the reference
/// the dataset carries is the protocol's profile stretched to the cycle's length (given
/// a posteriori, as seed 003 Sec. 2.3 says: not synchronised with the muscles), while
/// `performed` is the closure the hand should really follow, what a replay is scored on.
pub fn synthetic(n: usize, seed: u64) -> Vec<Cycle> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let noise = Normal::new(0.0, 1.0).expect("unit normal");
    let mut out = Vec::new();
    for _ in 0..n {
        let len: [usize; 4] = PHASES.map(|s| ((s * rng.random_range(0.75..1.25)) * RATE).round() as usize);
        let lag = (rng.random_range(0.04..0.12) * RATE).round() as usize;
        let total: usize = len.iter().sum();
        let nominal = PHASES.map(|s| (s * RATE).round() as usize);
        let stretch = nominal.iter().sum::<usize>() as f64 / total as f64;
        let closure: Vec<f64> = (0..total).map(|k| profile(nominal, (k as f64 * stretch) as usize)).collect();
        let performed: Vec<f64> = (0..total).map(|k| if k >= lag { profile(len, k - lag) } else { 0.0 }).collect();
        // The drives: flexion holds the closure (with a nonlinear recruitment, stronger
        // than linear near full closure), extension is active while the hand opens and a
        // little at rest.
        let mut samples = Vec::with_capacity(total);
        for k in 0..total {
            let c = performed[k];
            let prev = if k >= 1 { performed[k - 1] } else { 0.0 };
            let opening_now = (prev - c).max(0.0) * RATE;
            let flex = 0.1 + 0.9 * c.powf(1.5);
            let ext = 0.15 + 0.6 * opening_now.min(1.0) + 0.2 * (1.0 - c);
            let s: Sample = std::array::from_fn(|ch| {
                let amp = 40.0 * (flex * FLEXION[ch] + ext * EXTENSION[ch]);
                let v: f64 = noise.sample(&mut rng);
                (amp * v).round().clamp(-128.0, 127.0) as i8
            });
            samples.push(s);
        }
        out.push(Cycle { samples, closure, performed });
    }
    out
}

/// Cycles laid end to end as the model's dataset CSV at 200 Hz.
pub fn csv(cycles: &[&Cycle]) -> String {
    let mut s = String::from("t");
    for c in 0..CHANNELS {
        s.push_str(&format!(",emg[{c}]"));
    }
    s.push_str(",closure\n");
    let mut i = 0usize;
    for c in cycles {
        for (x, r) in c.samples.iter().zip(&c.closure) {
            s.push_str(&format!("{}.{:03}", i / 200, (i % 200) * 5));
            for v in x {
                s.push_str(&format!(",{v}"));
            }
            s.push_str(&format!(",{r:.6}\n"));
            i += 1;
        }
    }
    s
}

/// Cycles as an input CSV for `snnc simulate --input` (the dataset form without the
/// reference, which the model does not read at run time).
pub fn input_csv(cycles: &[&Cycle]) -> String {
    csv(cycles).lines().map(|l| l.rsplit_once(',').map_or(l, |(a, _)| a).to_string() + "\n").collect()
}

/// Model steps per 200 Hz sample at dt = 1 ms.
pub const STEPS_PER_SAMPLE: usize = 5;

/// The probes of the three methods, as the model names them, with their labels.
pub const METHODS: [(&str, &str); 3] = [("NMF", "closure_nmf"), ("AE", "closure_ae"), ("soft-DTW", "closure_sdtw")];

/// Held-out scores of one split.
pub struct Scores {
    /// Per method of [`METHODS`], RMSE against the reference over every step.
    pub rmse: [f64; 3],
    /// A constant predictor's: the training reference's mean.
    pub constant: f64,
    /// The reference held per step, and each method's output.
    pub reference: Vec<f64>,
    pub outputs: Vec<Vec<f64>>,
}

/// Steps the test cycles take at dt = 1 ms.
pub fn steps(test: &[&Cycle]) -> u64 {
    (test.iter().map(|c| c.samples.len()).sum::<usize>() * STEPS_PER_SAMPLE) as u64
}

/// Score a replay of `test` (its probe CSV) against the closure its cycles performed.
pub fn score(train: &[&Cycle], test: &[&Cycle], probes: &crate::eval::Probes) -> Result<Scores, String> {
    let reference: Vec<f64> = test.iter().flat_map(|c| c.performed.iter().copied()).collect();
    // The reference of the sample each step holds.
    let per_step: Vec<f64> = (0..steps(test) as usize).map(|k| reference[k / STEPS_PER_SAMPLE]).collect();
    let mut rmse = [0.0; 3];
    let mut outputs = Vec::new();
    for (i, (_, probe)) in METHODS.iter().enumerate() {
        let out: Vec<f64> = probes.get(probe)?.iter().map(|r| r[0]).collect();
        rmse[i] = self::rmse(&out, &per_step);
        outputs.push(out);
    }
    let train_ref: Vec<f64> = train.iter().flat_map(|c| c.closure.iter().copied()).collect();
    let mean = train_ref.iter().sum::<f64>() / train_ref.len().max(1) as f64;
    let constant = self::rmse(&vec![mean; per_step.len()], &per_step);
    Ok(Scores { rmse, constant, reference: per_step, outputs })
}

/// Root mean squared error of `output` against `reference`.
pub fn rmse(output: &[f64], reference: &[f64]) -> f64 {
    let n = output.len().min(reference.len()).max(1);
    (output.iter().zip(reference).map(|(a, b)| (a - b).powi(2)).sum::<f64>() / n as f64).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn synthetic_cycles_are_deterministic_and_follow_their_reference() {
        let a = synthetic(3, 7);
        assert_eq!(a, synthetic(3, 7));
        for c in &a {
            assert_eq!(c.samples.len(), c.closure.len());
            assert_eq!(c.samples.len(), c.performed.len());
            assert_ne!(c.closure, c.performed, "the reference is not synchronised with the motion");
            assert!(c.closure.iter().all(|v| (0.0..=1.0).contains(v)));
            assert!(c.closure.contains(&1.0) && c.closure[0] == 0.0);
        }
        // The flexor channels are louder when the hand is closed.
        let c = &a[0];
        let power = |closed: bool| {
            let k: Vec<usize> = (0..c.performed.len()).filter(|&k| (c.performed[k] > 0.9) == closed).collect();
            k.iter().map(|&k| f64::from(c.samples[k][5]).powi(2)).sum::<f64>() / k.len() as f64
        };
        assert!(power(true) > 4.0 * power(false));
    }

    #[test]
    fn csv_has_the_documented_columns() {
        let c = synthetic(1, 1);
        let text = csv(&[&c[0]]);
        let mut lines = text.lines();
        assert_eq!(lines.next().unwrap(), "t,emg[0],emg[1],emg[2],emg[3],emg[4],emg[5],emg[6],emg[7],closure");
        assert!(lines.next().unwrap().starts_with("0.000,"));
        assert_eq!(text.lines().count(), c[0].samples.len() + 1);
        assert!(!input_csv(&[&c[0]]).contains("closure"));
    }
}
