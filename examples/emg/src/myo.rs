//! The Myo armband recordings of libemg 2.0.3's source distribution
//! (`tests/data/myo_dataset/R_<rep>_C_<class>_EMG.csv`, MIT licence): one subject,
//! 8 channels at 200 Hz as raw int8, no header, 4 repetitions × 5 classes of about 3 s.
//! Repetition 3 was recorded after the armband was put on again.
//!
//! libemg's classes are hand gestures, not finger presses (its OneSubjectMyoDataset
//! names them close, open, rest, wrist flexion, wrist extension; the test files carry no
//! names). They stand in for four fingers: class 0 → thumb, 1 → index, 3 → middle,
//! 4 → ring; class 2 (rest) → none; the pinky is never pressed.

use crate::{Sample, Segment, CHANNELS};
use std::path::{Path, PathBuf};

pub const REPS: usize = 4;
pub const CLASSES: usize = 5;
/// The rest class.
pub const REST: usize = 2;
/// Largest file read (a recording of a few seconds is ~10 KB).
const MAX_BYTES: u64 = 16 << 20;

/// The finger label a libemg class stands for (`None`: rest).
pub fn finger_of(class: usize) -> Option<usize> {
    match class {
        0 => Some(0),
        1 => Some(1),
        3 => Some(2),
        4 => Some(3),
        _ => None,
    }
}

/// Every recording: `[rep][class]`.
pub struct Recordings {
    pub files: Vec<Vec<Segment>>,
}

/// Where the recordings are: `$SNNC_MYO_DATA` (`.ci/run` extracts them to
/// `target/libemg/myo_dataset`), else that folder under `workspace`.
pub fn default_dir(workspace: &Path) -> PathBuf {
    std::env::var_os("SNNC_MYO_DATA").map(PathBuf::from).unwrap_or_else(|| workspace.join("target/libemg/myo_dataset"))
}

impl Recordings {
    pub fn load(dir: &Path) -> Result<Recordings, String> {
        let files = (0..REPS)
            .map(|r| {
                (0..CLASSES)
                    .map(|c| {
                        let path = dir.join(format!("R_{r}_C_{c}_EMG.csv"));
                        Ok(Segment { samples: read(&path)?, finger: finger_of(c) })
                    })
                    .collect::<Result<Vec<_>, String>>()
            })
            .collect::<Result<Vec<_>, String>>()?;
        Ok(Recordings { files })
    }

    pub fn get(&self, rep: usize, class: usize) -> &Segment {
        &self.files[rep][class]
    }
}

/// One libemg file: rows of 8 integers in -128..=127.
pub fn read(path: &Path) -> Result<Vec<Sample>, String> {
    use std::io::Read;
    let file = std::fs::File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut text = String::new();
    file.take(MAX_BYTES + 1).read_to_string(&mut text).map_err(|e| format!("{}: {e}", path.display()))?;
    if text.len() as u64 > MAX_BYTES {
        return Err(format!("{}: larger than {MAX_BYTES} bytes", path.display()));
    }
    parse(&text).map_err(|(line, col, why)| format!("{}:{line}:{col}: {why}", path.display()))
}

/// Parse rows of 8 comma-separated int8 values; errors as (line, column, why).
pub fn parse(text: &str) -> Result<Vec<Sample>, (usize, usize, String)> {
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty()) {
        let mut s = [0i8; CHANNELS];
        let fields: Vec<&str> = line.split(',').collect();
        if fields.len() != CHANNELS {
            return Err((i + 1, 1, format!("{} fields, expected {CHANNELS}", fields.len())));
        }
        let mut col = 1;
        for (k, f) in fields.iter().enumerate() {
            let v: f64 = f.trim().parse().map_err(|_| (i + 1, col, format!("`{}` is not a number", f.trim())))?;
            if !(-128.0..=127.0).contains(&v) || v.fract() != 0.0 {
                return Err((i + 1, col, format!("`{}` is not an int8 value", f.trim())));
            }
            s[k] = v as i8;
            col += f.len() + 1;
        }
        out.push(s);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_parse_and_bad_values_point_at_their_column() {
        assert_eq!(parse("1,2,3,4,5,6,7,8\n-128,0,0,0,0,0,0,127\n").unwrap().len(), 2);
        assert_eq!(parse("1,2,3,4,5,6,7,8\n1,2,300,4,5,6,7,8\n").unwrap_err().0, 2);
        assert_eq!(parse("1,2,3,4,5,6,7,8\n1,2,300,4,5,6,7,8\n").unwrap_err().1, 5);
        assert!(parse("1,2,3\n").is_err());
        assert!(parse("1,2,x,4,5,6,7,8\n").is_err());
    }

    #[test]
    fn classes_map_onto_four_fingers_and_rest() {
        let f: Vec<_> = (0..CLASSES).map(finger_of).collect();
        assert_eq!(f, [Some(0), Some(1), None, Some(2), Some(3)]);
    }
}
