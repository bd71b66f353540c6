//! Scoring a classifier the way seed 000 reports it (Fig. 8): each 250 ms window of a
//! stream gets one decision — the finger whose mean output over the window is largest,
//! if that mean exceeds a threshold, else none — and decisions are counted against the
//! pressed finger in a confusion matrix. Balanced accuracy is the mean per-class recall
//! over the classes the stream holds.

use crate::stream::Stream;
use crate::{FINGERS, RATE};
use std::fmt::Write;

/// Decision window, in Myo samples (250 ms).
pub const WINDOW: usize = 50;
/// Classes: the fingers, then none.
pub const CLASSES: usize = FINGERS.len() + 1;
pub const NONE: usize = FINGERS.len();

/// Whole windows of each span, from its start (a remainder shorter than a window is
/// not scored): `(first sample, end sample, class)`.
pub fn windows(stream: &Stream) -> Vec<(usize, usize, usize)> {
    let mut out = Vec::new();
    for &(a, b, f) in &stream.spans {
        let mut s = a;
        while s + WINDOW <= b {
            out.push((s, s + WINDOW, f.unwrap_or(NONE)));
            s += WINDOW;
        }
    }
    out
}

/// The decision over one window of per-step outputs (one row of 5 per step).
pub fn decide(rows: &[Vec<f64>], threshold: f64) -> usize {
    let mut mean = [0.0; FINGERS.len()];
    for r in rows {
        mean.iter_mut().zip(r).for_each(|(m, x)| *m += x / rows.len() as f64);
    }
    let (k, best) =
        mean.iter().enumerate().fold((NONE, f64::NEG_INFINITY), |a, (k, &m)| if m > a.1 { (k, m) } else { a });
    if best > threshold {
        k
    } else {
        NONE
    }
}

/// The steps (at `steps_per_sample` steps per Myo sample) a window of samples covers.
pub fn steps_of(window: (usize, usize), steps_per_sample: usize) -> std::ops::Range<usize> {
    window.0 * steps_per_sample..window.1 * steps_per_sample
}

/// Decide every window of `stream` from a network's per-step outputs.
pub fn confusion(stream: &Stream, outputs: &[Vec<f64>], steps_per_sample: usize, threshold: f64) -> Confusion {
    let mut c = Confusion::default();
    for (a, b, truth) in windows(stream) {
        let r = steps_of((a, b), steps_per_sample);
        let r = r.start.min(outputs.len())..r.end.min(outputs.len());
        if !r.is_empty() {
            c.add(truth, decide(&outputs[r], threshold));
        }
    }
    c
}

/// Rows: the true class (fingers, then none); columns: the decision.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Confusion {
    pub counts: [[usize; CLASSES]; CLASSES],
}

impl Confusion {
    pub fn add(&mut self, truth: usize, decided: usize) {
        self.counts[truth][decided] += 1;
    }

    /// Recall of each class that occurs (`None` where it does not).
    pub fn recall(&self) -> [Option<f64>; CLASSES] {
        let mut out = [None; CLASSES];
        for (k, row) in self.counts.iter().enumerate() {
            let n: usize = row.iter().sum();
            if n > 0 {
                out[k] = Some(row[k] as f64 / n as f64);
            }
        }
        out
    }

    /// Mean recall over the classes that occur.
    pub fn balanced_accuracy(&self) -> f64 {
        let r: Vec<f64> = self.recall().into_iter().flatten().collect();
        r.iter().sum::<f64>() / r.len().max(1) as f64
    }

    /// Seed 000's Fig. 8: one row per true class, the fraction of its windows given
    /// each decision, then the number of windows.
    pub fn render(&self) -> String {
        let names: Vec<&str> = FINGERS.iter().copied().chain(["none"]).collect();
        let mut out = format!("{:>8} |", "pressed");
        names.iter().for_each(|n| write!(out, "{n:>7}").unwrap());
        out.push_str(" | windows\n");
        out.push_str(&format!("{}\n", "-".repeat(10 + 7 * CLASSES + 10)));
        for (k, row) in self.counts.iter().enumerate() {
            let n: usize = row.iter().sum();
            if n == 0 {
                continue;
            }
            write!(out, "{:>8} |", names[k]).unwrap();
            row.iter().for_each(|&c| write!(out, "{:>7.2}", c as f64 / n as f64).unwrap());
            writeln!(out, " | {n}").unwrap();
        }
        out
    }
}

/// Onsets of a per-step activation (`steps × 5`): the step and finger where an
/// activation rises above `on`; it must fall below `off` before it can start again.
pub fn onsets(activation: &[Vec<f64>], on: f64, off: f64) -> Vec<(usize, usize)> {
    let mut armed = [true; FINGERS.len()];
    let mut out = Vec::new();
    for (k, row) in activation.iter().enumerate() {
        for (f, &x) in row.iter().enumerate().take(FINGERS.len()) {
            if armed[f] && x > on {
                out.push((k, f));
                armed[f] = false;
            } else if x < off {
                armed[f] = true;
            }
        }
    }
    out
}

/// Onsets during rest (not within `grace` seconds after a press ended) and the minutes
/// of rest they fall in.
pub fn spurious_per_minute(
    stream: &Stream,
    onsets: &[(usize, usize)],
    steps_per_sample: usize,
    grace: f64,
) -> (usize, f64) {
    let g = (grace * RATE) as usize;
    let mut minutes = 0.0;
    let mut count = 0;
    for (i, &(a, b, f)) in stream.spans.iter().enumerate() {
        if f.is_some() {
            continue;
        }
        let a = if i > 0 && stream.spans[i - 1].2.is_some() { (a + g).min(b) } else { a };
        minutes += (b - a) as f64 / RATE / 60.0;
        let r = steps_of((a, b), steps_per_sample);
        count += onsets.iter().filter(|(k, _)| r.contains(k)).count();
    }
    (count, minutes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Segment;

    #[test]
    fn decisions_take_the_strongest_mean_above_threshold() {
        let rows = vec![vec![0.1, 0.9, 0.0, 0.0, 0.0], vec![0.1, 0.5, 0.8, 0.0, 0.0]];
        assert_eq!(decide(&rows, 0.5), 1);
        assert_eq!(decide(&rows, 0.8), NONE);
    }

    #[test]
    fn balanced_accuracy_weighs_classes_equally() {
        let mut c = Confusion::default();
        (0..9).for_each(|_| c.add(NONE, NONE));
        c.add(0, NONE);
        c.add(0, 0);
        assert!((c.balanced_accuracy() - 0.75).abs() < 1e-12);
        assert!(c.render().contains("thumb"));
    }

    #[test]
    fn windows_tile_each_span_and_rest_onsets_are_counted() {
        let s = Stream::concat(&[
            Segment { samples: vec![[0; 8]; 120], finger: Some(2) },
            Segment { samples: vec![[0; 8]; 260], finger: None },
        ]);
        let w = windows(&s);
        assert_eq!(
            w,
            [
                (0, 50, 2),
                (50, 100, 2),
                (120, 170, NONE),
                (170, 220, NONE),
                (220, 270, NONE),
                (270, 320, NONE),
                (320, 370, NONE)
            ]
        );
        // 5 steps per sample: an activation that starts in the press and once in rest.
        let mut act = vec![vec![0.0; 5]; 380 * 5];
        (10..500).for_each(|k| act[k][2] = 1.0);
        (1500..1600).for_each(|k| act[k][4] = 1.0);
        let on = onsets(&act, 0.5, 0.25);
        assert_eq!(on, [(10, 2), (1500, 4)]);
        let (n, minutes) = spurious_per_minute(&s, &on, 5, 0.3);
        assert_eq!(n, 1);
        assert!((minutes - 200.0 / RATE / 60.0).abs() < 1e-12);
    }
}
