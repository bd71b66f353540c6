//! Golden traces: a CSV of a header and rows of numbers, written with `SNNC_BLESS` set and
//! otherwise compared bit for bit (every value printed with `{:?}`, which round-trips).

use std::path::Path;

/// A header line and rows of numbers.
#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    pub header: String,
    pub rows: Vec<Vec<f64>>,
}

impl Trace {
    fn csv(&self) -> String {
        let mut out = self.header.clone() + "\n";
        for r in &self.rows {
            out += &r.iter().map(|v| format!("{v:?}")).collect::<Vec<_>>().join(",");
            out.push('\n');
        }
        out
    }

    fn parse(text: &str, path: &Path) -> Trace {
        let mut lines = text.lines();
        let header = lines.next().unwrap_or_else(|| panic!("{}: empty", path.display())).to_string();
        let rows = lines
            .enumerate()
            .map(|(i, l)| {
                l.split(',')
                    .map(|v| v.parse().unwrap_or_else(|e| panic!("{}:{}: {v}: {e}", path.display(), i + 2)))
                    .collect()
            })
            .collect();
        Trace { header, rows }
    }
}

/// The stored trace at `path`; with `SNNC_BLESS` set, `fresh` is written there first.
pub fn stored(path: &Path, fresh: &Trace) -> Trace {
    if std::env::var_os("SNNC_BLESS").is_some() {
        std::fs::write(path, fresh.csv()).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    }
    let text =
        std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e} (bless with SNNC_BLESS=1)", path.display()));
    Trace::parse(&text, path)
}

/// `got` (from `who`) is `want`: the same columns, rows and bits.
pub fn assert_same(who: &str, got: &Trace, want: &Trace) {
    assert_eq!(got.header, want.header, "{who}: columns");
    assert_eq!(got.rows.len(), want.rows.len(), "{who}: rows");
    for (k, (g, w)) in got.rows.iter().zip(&want.rows).enumerate() {
        let same = g.len() == w.len() && g.iter().zip(w).all(|(a, b)| a.to_bits() == b.to_bits());
        assert!(same, "{who}: row {k} differs from the golden trace\n got {g:?}\nwant {w:?}");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_trace_round_trips_bit_for_bit_and_a_changed_bit_is_caught() {
        let t = Trace { header: "t,x".into(), rows: vec![vec![0.1, -0.0], vec![1e-300, 1.0 / 3.0]] };
        let back = Trace::parse(&t.csv(), Path::new("g.csv"));
        assert_same("round trip", &back, &t);
        let mut off = t.clone();
        off.rows[1][1] = f64::from_bits(off.rows[1][1].to_bits() + 1);
        assert!(std::panic::catch_unwind(|| assert_same("one bit", &off, &t)).is_err());
    }
}
