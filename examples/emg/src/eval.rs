//! One fold of the evaluation: train on some recordings, stream a held-out one, score a
//! network's probes on it against the log-RMS discriminant of the same windows. The
//! network is run by the caller (the generated crate, or the reference simulator), from
//! the training dataset CSV and the stream this module writes.

use crate::myo::{self, Recordings};
use crate::score::{self, Confusion};
use crate::stream::Stream;
use crate::{lda, Segment};
use rand::SeedableRng;

/// Steps of 1 ms per Myo sample (200 Hz).
pub const STEPS_PER_SAMPLE: usize = 5;
/// Random rests between the test segments (seconds).
pub const RESTS: (f64, f64) = (0.5, 1.5);
/// Rest right after a press that still counts as the press's tail when counting
/// spurious reflex onsets (seconds).
pub const GRACE: f64 = 0.3;
/// Activation levels of a reflex onset (rise above `ON`, re-armed below `OFF`).
pub const ON: f64 = 0.5;
pub const OFF: f64 = 0.25;

/// A recording: a repetition of libemg's, or its first (`a`) or second (`b`) half.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Part {
    pub rep: usize,
    pub half: Option<bool>,
}

impl Part {
    /// `2`, `3a`, `3b`.
    pub fn parse(s: &str) -> Result<Part, String> {
        let s = s.trim();
        let (num, half) = match (s.strip_suffix('a'), s.strip_suffix('b')) {
            (Some(n), _) => (n, Some(false)),
            (_, Some(n)) => (n, Some(true)),
            _ => (s, None),
        };
        let rep: usize =
            num.parse().map_err(|_| format!("`{s}`: expected a repetition 0..3, optionally with a or b"))?;
        if rep >= myo::REPS {
            return Err(format!("`{s}`: there are repetitions 0..{}", myo::REPS - 1));
        }
        Ok(Part { rep, half })
    }

    /// `0,1,3a`.
    pub fn list(s: &str) -> Result<Vec<Part>, String> {
        s.split(',').map(Part::parse).collect()
    }

    pub fn segment(&self, rec: &Recordings, class: usize) -> Segment {
        let s = rec.get(self.rep, class);
        let n = s.samples.len();
        match self.half {
            None => s.clone(),
            Some(false) => s.slice(0, n / 2),
            Some(true) => s.slice(n / 2, n),
        }
    }

    pub fn name(&self) -> String {
        format!("{}{}", self.rep, self.half.map_or("", |b| if b { "b" } else { "a" }))
    }
}

/// Training recordings and the held-out one.
#[derive(Debug, Clone)]
pub struct Fold {
    pub train: Vec<Part>,
    pub test: Part,
}

impl Fold {
    pub fn new(train: &str, test: &str) -> Result<Fold, String> {
        Ok(Fold { train: Part::list(train)?, test: Part::parse(test)? })
    }

    /// The folds the seed 000 targets name: leave one out over 0–2; 0–2 → 3b (the band
    /// moved, not retrained); 0–2 + 3a → 3b (retrained with new data).
    pub fn standard() -> Vec<Fold> {
        let f = |a: &str, b: &str| Fold::new(a, b).expect("valid folds");
        vec![f("1,2", "0"), f("0,2", "1"), f("0,1", "2"), f("0,1,2", "3b"), f("0,1,2,3a", "3b")]
    }

    pub fn name(&self) -> String {
        format!("{}-to-{}", self.train.iter().map(Part::name).collect::<Vec<_>>().join("+"), self.test.name())
    }

    /// The training recording: each part's 5 classes in turn, end to end.
    pub fn training(&self, rec: &Recordings) -> Vec<Segment> {
        self.train.iter().flat_map(|p| (0..myo::CLASSES).map(|c| p.segment(rec, c))).collect()
    }

    /// The test stream: the held-out part's non-rest segments in a random order, rests
    /// cut from its rest recording after each.
    pub fn stream(&self, rec: &Recordings, seed: u64) -> Stream {
        let rest = self.test.segment(rec, myo::REST);
        let tests: Vec<Segment> =
            (0..myo::CLASSES).filter(|&c| c != myo::REST).map(|c| self.test.segment(rec, c)).collect();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        Stream::shuffled(&tests, &rest, RESTS, &mut rng)
    }
}

/// Probe traces by column (a probe CSV, `t` first).
pub struct Probes {
    pub columns: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl Probes {
    pub fn parse(csv: &str) -> Result<Probes, String> {
        let mut lines = csv.lines();
        let columns: Vec<String> = lines.next().ok_or("empty probe CSV")?.split(',').map(str::to_string).collect();
        let rows = lines
            .enumerate()
            .map(|(i, l)| {
                l.split(',').map(|v| v.parse::<f64>().map_err(|e| format!("probe CSV line {}: {e}", i + 2))).collect()
            })
            .collect::<Result<Vec<Vec<f64>>, String>>()?;
        Ok(Probes { columns, rows })
    }

    /// Probe `name` (its `name[i]` columns) as rows per step.
    pub fn get(&self, name: &str) -> Result<Vec<Vec<f64>>, String> {
        let idx: Vec<usize> = self
            .columns
            .iter()
            .enumerate()
            .filter(|(_, c)| c.as_str() == name || c.strip_prefix(name).is_some_and(|r| r.starts_with('[')))
            .map(|(i, _)| i)
            .collect();
        if idx.is_empty() {
            return Err(format!("the probe CSV has no probe `{name}`"));
        }
        Ok(self.rows.iter().map(|r| idx.iter().map(|&i| r[i]).collect()).collect())
    }
}

/// What one fold measured.
pub struct Scored {
    /// Decisions from the hand activation signal (what triggers the reflexes).
    pub activation: Confusion,
    /// Decisions from the classifier output (seed 000's Fig. 8 counts these).
    pub classifier: Confusion,
    pub lda: Confusion,
    /// Reflex onsets in all, and those during rest with the rest minutes.
    pub onsets: usize,
    pub spurious: (usize, f64),
    pub presses: usize,
}

impl Scored {
    pub fn spurious_per_minute(&self) -> f64 {
        self.spurious.0 as f64 / self.spurious.1.max(1e-9)
    }
}

/// Score the probes `classification.cls` and `activation` of a run on `stream`.
pub fn score(training: &[Segment], stream: &Stream, probes: &Probes, threshold: f64) -> Result<Scored, String> {
    let cls = probes.get("classification.cls")?;
    let act = probes.get("activation")?;
    let onsets = score::onsets(&act, ON, OFF);
    Ok(Scored {
        activation: score::confusion(stream, &act, STEPS_PER_SAMPLE, threshold),
        classifier: score::confusion(stream, &cls, STEPS_PER_SAMPLE, threshold),
        lda: lda_confusion(training, stream),
        onsets: onsets.len(),
        spurious: score::spurious_per_minute(stream, &onsets, STEPS_PER_SAMPLE, GRACE),
        presses: stream.spans.iter().filter(|s| s.2.is_some()).count(),
    })
}

/// The discriminant, trained on the 250 ms windows of the training segments and scored
/// on the stream's windows.
pub fn lda_confusion(training: &[Segment], stream: &Stream) -> Confusion {
    let ts = Stream::concat(training);
    let (x, y): (Vec<_>, Vec<_>) =
        score::windows(&ts).into_iter().map(|(a, b, k)| (lda::features(&ts.samples[a..b]), k)).unzip();
    let mut c = Confusion::default();
    let Some(model) = lda::Lda::fit(&x, &y) else { return c };
    for (a, b, k) in score::windows(stream) {
        c.add(k, model.predict(&lda::features(&stream.samples[a..b])));
    }
    c
}

/// Steps a network runs to play `stream`.
pub fn steps(stream: &Stream) -> u64 {
    (stream.samples.len() * STEPS_PER_SAMPLE) as u64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parts_and_folds_parse() {
        assert_eq!(Part::parse("3b").unwrap(), Part { rep: 3, half: Some(true) });
        assert_eq!(Part::list("0, 2a").unwrap(), [Part { rep: 0, half: None }, Part { rep: 2, half: Some(false) }]);
        assert!(Part::parse("4").is_err() && Part::parse("x").is_err());
        assert_eq!(Fold::standard()[4].name(), "0+1+2+3a-to-3b");
    }

    #[test]
    fn probes_are_gathered_by_name() {
        let p = Probes::parse("t,a[0],a[1],ab\n0.001,1,2,3\n").unwrap();
        assert_eq!(p.get("a").unwrap(), [vec![1.0, 2.0]]);
        assert_eq!(p.get("ab").unwrap(), [vec![3.0]]);
        assert!(p.get("b").is_err());
    }
}
