//! TOML tables with source positions.
//!
//! A table file is parsed by the `toml` crate into a spanned tree and kept whole: the
//! resolver reads fields on demand, and every value remembers where it stands in the file
//! so that a missing field or a wrong type is reported at the TOML line as well as at the
//! model line that read it.

use crate::diag::Diagnostic;
use crate::source::{FileId, Span};
use indexmap::IndexMap;
use std::collections::HashMap;
use std::rc::Rc;
use toml::de::{DeTable, DeValue};

#[derive(Debug)]
pub enum TKind {
    Str(String),
    Num(f64),
    Bool(bool),
    /// Dates and times have no meaning in a network; kept as text for messages.
    Datetime(String),
    Array(Vec<Rc<TVal>>),
    Table(IndexMap<String, Rc<TVal>>),
}

#[derive(Debug)]
pub struct TVal {
    pub kind: TKind,
    pub span: Span,
}

impl TVal {
    pub fn type_name(&self) -> &'static str {
        match &self.kind {
            TKind::Str(_) => "a string",
            TKind::Num(_) => "a number",
            TKind::Bool(_) => "a boolean",
            TKind::Datetime(_) => "a date",
            TKind::Array(_) => "an array",
            TKind::Table(_) => "a table",
        }
    }

    pub fn get(&self, key: &str) -> Option<&Rc<TVal>> {
        match &self.kind {
            TKind::Table(t) => t.get(key),
            _ => None,
        }
    }

    /// The `name` field of a row, which identifies it in names and channel labels.
    pub fn row_name(&self) -> Option<&str> {
        match self.get("name").map(|v| &v.kind) {
            Some(TKind::Str(s)) => Some(s),
            _ => None,
        }
    }

    /// Keys of a table, for "did you mean" help.
    pub fn keys(&self) -> Vec<&str> {
        match &self.kind {
            TKind::Table(t) => t.keys().map(String::as_str).collect(),
            _ => Vec::new(),
        }
    }
}

/// Parse TOML text already registered as `file` in the source map.
pub fn parse_table(file: FileId, text: &str) -> Result<Rc<TVal>, Diagnostic> {
    let root = DeTable::parse(text).map_err(|e| {
        let span = e.span().unwrap_or(0..0);
        let end = span.end.max(span.start + 1).min(text.len().max(span.start + 1));
        let msg = e.message().lines().next().unwrap_or("invalid TOML").trim().to_string();
        Diagnostic::error("E0211", format!("invalid TOML: {msg}")).at(Span::new(file, span.start, end), "here")
    })?;
    let span = root.span();
    let table = Rc::new(TVal {
        kind: TKind::Table(convert_table(file, root.get_ref())),
        span: Span::new(file, span.start, span.end),
    });
    check_values(&table)?;
    Ok(table)
}

/// What TOML allows but a model cannot use: `nan` and `inf` (refused in `.snn` constants
/// too; an integer too large for a float ends up here as well), and two rows of one array
/// with the same `name` (rows are reached and labelled by name).
fn check_values(v: &TVal) -> Result<(), Diagnostic> {
    match &v.kind {
        TKind::Num(x) if !x.is_finite() => Err(Diagnostic::error("E0215", "a table number must be finite")
            .at(v.span, "not a finite number")
            .help("`nan` and `inf` (or an integer beyond 64-bit floats) are not values a model can use")),
        TKind::Array(items) => {
            let mut names: HashMap<&str, &TVal> = HashMap::new();
            for item in items {
                check_values(item)?;
                if let (Some(name), Some(at)) = (item.row_name(), item.get("name")) {
                    if let Some(first) = names.insert(name, at) {
                        return Err(Diagnostic::error("E0215", format!("two rows are named `{name}`"))
                            .at(at.span, "second")
                            .also(first.span, "first")
                            .help("rows are reached and labelled by name; give each its own"));
                    }
                }
            }
            Ok(())
        }
        TKind::Table(t) => t.values().try_for_each(|x| check_values(x)),
        _ => Ok(()),
    }
}

fn convert_table(file: FileId, t: &DeTable) -> IndexMap<String, Rc<TVal>> {
    t.iter().map(|(k, v)| (k.get_ref().to_string(), convert(file, v.get_ref(), v.span()))).collect()
}

fn convert(file: FileId, v: &DeValue, span: std::ops::Range<usize>) -> Rc<TVal> {
    let kind = match v {
        DeValue::String(s) => TKind::Str(s.to_string()),
        DeValue::Integer(i) => {
            let text = i.as_str().replace('_', "");
            let n = match i.radix() {
                10 => text.parse::<f64>().unwrap_or(f64::NAN),
                r => i64::from_str_radix(&text, r).map(|n| n as f64).unwrap_or(f64::NAN),
            };
            TKind::Num(n)
        }
        DeValue::Float(f) => {
            let text = f.as_str().replace('_', "");
            TKind::Num(match text.as_str() {
                "inf" | "+inf" => f64::INFINITY,
                "-inf" => f64::NEG_INFINITY,
                "nan" | "+nan" | "-nan" => f64::NAN,
                t => t.parse().unwrap_or(f64::NAN),
            })
        }
        DeValue::Boolean(b) => TKind::Bool(*b),
        DeValue::Datetime(d) => TKind::Datetime(d.to_string()),
        DeValue::Array(a) => TKind::Array(a.iter().map(|x| convert(file, x.get_ref(), x.span())).collect()),
        DeValue::Table(t) => TKind::Table(convert_table(file, t)),
    };
    Rc::new(TVal { kind, span: Span::new(file, span.start, span.end) })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_values_and_their_positions() {
        let src =
            "prefix = \"Right_Hand_\"\n[[joints]]\nname = \"a\"\ntheta = 0.5\n[[joints]]\nname = \"b\"\ntheta = 1\n";
        let t = parse_table(FileId(3), src).unwrap();
        let joints = t.get("joints").unwrap();
        let TKind::Array(rows) = &joints.kind else { panic!() };
        assert_eq!(rows.len(), 2);
        assert_eq!(rows[1].row_name(), Some("b"));
        let theta = rows[1].get("theta").unwrap();
        assert!(matches!(theta.kind, TKind::Num(v) if v == 1.0));
        assert_eq!(&src[theta.span.range()], "1");
    }

    #[test]
    fn reports_toml_errors_with_a_position() {
        let d = parse_table(FileId(0), "a = 1\nb = [1, \n").unwrap_err();
        assert_eq!(d.code, "E0211");
        assert!(d.primary.unwrap().span.start >= 6);
    }
}
