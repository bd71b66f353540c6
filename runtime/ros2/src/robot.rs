//! The robot table the node clamps its commands to: joint names, mechanical ranges and
//! the driver's effort limits (models/tables/schunk_svh.toml).

use std::path::Path;

use serde::Deserialize;

use crate::config::line_col;

#[derive(Debug, Clone, PartialEq)]
pub struct Robot {
    /// The prefix the table's joint names carry (`Right_Hand_`).
    pub prefix: Option<String>,
    pub joints: Vec<Joint>,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct Joint {
    pub name: String,
    /// Mechanical range (rad); commands are clamped to it.
    pub lower: Option<f64>,
    pub upper: Option<f64>,
    /// The driver's maximum effort; published efforts are clamped to ±this.
    pub effort_limit: Option<f64>,
}

impl Robot {
    /// Read the rows of array `key` of the TOML table at `path`.
    pub fn load(path: &Path, key: &str) -> Result<Robot, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        Robot::parse(&text, path, key)
    }

    pub fn parse(text: &str, path: &Path, key: &str) -> Result<Robot, String> {
        let table: toml::Table = crate::config::parse(text, path)?;
        let prefix = match table.get("prefix") {
            None => None,
            Some(toml::Value::String(s)) => Some(s.clone()),
            Some(_) => return Err(format!("{}:{}: `prefix` must be a string", path.display(), at(text, "prefix", 0))),
        };
        let rows = match table.get(key) {
            Some(toml::Value::Array(rows)) => rows,
            _ => return Err(format!("{}: no array of joint rows `[[{key}]]`", path.display())),
        };
        let mut joints = Vec::new();
        for (i, row) in rows.iter().enumerate() {
            let where_ =
                || format!("{}:{}: [[{key}]] row {}", path.display(), at(text, &format!("[[{key}]]"), i), i + 1);
            let j = Joint::deserialize(row.clone()).map_err(|e| format!("{}: {}", where_(), e.message()))?;
            let finite = |x: Option<f64>| x.is_none_or(f64::is_finite);
            if !(finite(j.lower) && finite(j.upper) && finite(j.effort_limit)) {
                return Err(format!("{}: limits must be finite", where_()));
            }
            if let (Some(a), Some(b)) = (j.lower, j.upper) {
                if a > b {
                    return Err(format!("{}: lower {a} > upper {b}", where_()));
                }
            }
            if j.effort_limit.is_some_and(|e| e < 0.0) {
                return Err(format!("{}: effort_limit must be at least 0", where_()));
            }
            joints.push(j);
        }
        Ok(Robot { prefix, joints })
    }

    pub fn joint(&self, name: &str) -> Option<&Joint> {
        self.joints.iter().find(|j| j.name == name)
    }
}

/// `line:col` of the `n`-th occurrence of `needle` at a line start (1:1 if absent).
fn at(text: &str, needle: &str, n: usize) -> String {
    let mut offset = 0;
    let mut seen = 0;
    for line in text.split_inclusive('\n') {
        if line.trim_start().starts_with(needle) {
            if seen == n {
                let (l, c) = line_col(text, offset + (line.len() - line.trim_start().len()));
                return format!("{l}:{c}");
            }
            seen += 1;
        }
        offset += line.len();
    }
    "1:1".into()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_rows_and_ignores_other_columns() {
        let r = Robot::parse(
            "prefix = \"R_\"\n[[joints]]\nname = \"R_a\"\nlower = 0.0\nupper = 1.0\neffort_limit = 2.0\nprimitive = \"x\"\n[[joints]]\nname = \"R_b\"\n",
            Path::new("r.toml"),
            "joints",
        )
        .unwrap();
        assert_eq!(r.prefix.as_deref(), Some("R_"));
        assert_eq!(r.joint("R_a").unwrap().effort_limit, Some(2.0));
        assert_eq!(r.joint("R_b").unwrap().upper, None);
    }

    #[test]
    fn row_errors_point_at_the_row() {
        let e = Robot::parse("[[joints]]\nname = \"a\"\n\n[[joints]]\nname = 3\n", Path::new("r.toml"), "joints")
            .unwrap_err();
        assert!(e.starts_with("r.toml:4:1: [[joints]] row 2:"), "{e}");
        let e = Robot::parse("[[joints]]\nname = \"a\"\nlower = 2.0\nupper = 1.0\n", Path::new("r.toml"), "joints")
            .unwrap_err();
        assert!(e.contains("lower 2 > upper 1"), "{e}");
        let e = Robot::parse("[[joints]\n", Path::new("r.toml"), "joints").unwrap_err();
        assert!(e.starts_with("r.toml:1:"), "{e}");
        assert!(Robot::parse("x = 1\n", Path::new("r.toml"), "joints").unwrap_err().contains("no array"));
    }
}
