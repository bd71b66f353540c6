//! Labelled segments laid end to end: a training dataset (the model's CSV format, see
//! docs/simulate.md) or a test stream — a recording's segments in a random order, with
//! random rests between them, so that a classifier cannot profit from the order the
//! recording was made in.

use crate::{Segment, CHANNELS, FINGERS, RATE};
use rand::seq::SliceRandom;
use rand::Rng;
use std::fmt::Write;

/// Samples at the Myo's rate and the labelled spans they fall into.
#[derive(Debug, Clone, Default)]
pub struct Stream {
    pub samples: Vec<crate::Sample>,
    /// `(first sample, end sample, finger)`, in order, covering every sample.
    pub spans: Vec<(usize, usize, Option<usize>)>,
}

impl Stream {
    pub fn push(&mut self, s: &Segment) {
        let start = self.samples.len();
        self.samples.extend_from_slice(&s.samples);
        self.spans.push((start, self.samples.len(), s.finger));
    }

    /// Segments one after another, in the order given.
    pub fn concat<'a>(segments: impl IntoIterator<Item = &'a Segment>) -> Stream {
        let mut out = Stream::default();
        segments.into_iter().for_each(|s| out.push(s));
        out
    }

    /// `segments` in a random order, each followed by a rest of `rest_seconds` (drawn
    /// uniformly) cut at a random place from `rest`.
    pub fn shuffled(segments: &[Segment], rest: &Segment, rest_seconds: (f64, f64), rng: &mut impl Rng) -> Stream {
        let mut order: Vec<&Segment> = segments.iter().collect();
        order.shuffle(rng);
        let mut out = Stream::default();
        for s in order {
            out.push(s);
            let n = ((rng.random_range(rest_seconds.0..=rest_seconds.1) * RATE) as usize).min(rest.samples.len());
            let from = rng.random_range(0..=rest.samples.len() - n);
            out.push(&rest.slice(from, from + n));
        }
        out
    }

    pub fn seconds(&self) -> f64 {
        self.samples.len() as f64 / RATE
    }

    /// The finger pressed at each sample.
    pub fn labels(&self) -> Vec<Option<usize>> {
        self.spans.iter().flat_map(|&(a, b, f)| std::iter::repeat_n(f, b - a)).collect()
    }

    /// The model's dataset CSV: `t` (s), `emg[0]`…`emg[7]` (raw int8), `label[0]`…
    /// `label[4]` (1 while that finger is pressed).
    pub fn dataset_csv(&self) -> String {
        self.csv(true)
    }

    /// An input CSV for `snnc simulate --input` or a generated crate's replay: `t` and
    /// `emg[0]`…`emg[7]`.
    pub fn input_csv(&self) -> String {
        self.csv(false)
    }

    fn csv(&self, labels: bool) -> String {
        let mut out = String::from("t");
        (0..CHANNELS).for_each(|c| write!(out, ",emg[{c}]").unwrap());
        if labels {
            (0..FINGERS.len()).for_each(|f| write!(out, ",label[{f}]").unwrap());
        }
        out.push('\n');
        for (i, (s, l)) in self.samples.iter().zip(self.labels()).enumerate() {
            // Times as exact decimals (i × 5 ms): no float noise in the file.
            write!(out, "{}.{:03}", i / 200, (i % 200) * 5).unwrap();
            s.iter().for_each(|v| write!(out, ",{v}").unwrap());
            if labels {
                (0..FINGERS.len()).for_each(|f| write!(out, ",{}", u8::from(l == Some(f))).unwrap());
            }
            out.push('\n');
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn seg(n: usize, finger: Option<usize>, v: i8) -> Segment {
        Segment { samples: vec![[v; CHANNELS]; n], finger }
    }

    #[test]
    fn a_dataset_has_the_documented_columns_and_times() {
        let s = Stream::concat(&[seg(2, None, 1), seg(1, Some(3), -2)]);
        let csv = s.dataset_csv();
        let lines: Vec<&str> = csv.lines().collect();
        assert!(lines[0].starts_with("t,emg[0],") && lines[0].ends_with(",label[3],label[4]"));
        assert_eq!(lines[1], "0.000,1,1,1,1,1,1,1,1,0,0,0,0,0");
        assert_eq!(lines[3], "0.010,-2,-2,-2,-2,-2,-2,-2,-2,0,0,0,1,0");
        assert_eq!(s.spans, [(0, 2, None), (2, 3, Some(3))]);
    }

    #[test]
    fn a_shuffled_stream_keeps_every_segment_and_puts_rests_between() {
        let segs = [seg(600, Some(0), 1), seg(600, Some(1), 2), seg(600, Some(2), 3)];
        let rest = seg(600, None, 0);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        use rand::SeedableRng;
        let s = Stream::shuffled(&segs, &rest, (0.5, 1.5), &mut rng);
        assert_eq!(s.spans.len(), 6);
        let mut fingers: Vec<_> = s.spans.iter().step_by(2).map(|x| x.2.unwrap()).collect();
        fingers.sort();
        assert_eq!(fingers, [0, 1, 2]);
        for &(a, b, f) in s.spans.iter().skip(1).step_by(2) {
            assert_eq!(f, None);
            assert!((100..=300).contains(&(b - a)), "{}", b - a);
        }
    }
}
