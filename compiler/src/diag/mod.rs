//! Diagnostics: what went wrong, where, and how to fix it.
//!
//! The library's one error convention: every error is a [`Diagnostic`] (a code, a
//! message, a primary span, labels, notes, help). A function that stops at its first
//! error returns `Result<T, Diagnostic>` and its caller reports it; a stage that goes on
//! to find more pushes each into a [`Diagnostics`] sink and returns [`Result`], whose
//! [`Reported`] says at least one error is in the sink. The driver hands the sink and the
//! sources it points into to the caller (`driver::Failed`).
//!
//! Rendered as `FILE:LINE:COL: error[CODE]: message` (the form editors and `grep` know),
//! followed by the source line with a label and optional help, in the layout rustc uses.
//! Error codes are listed with an explanation in [`codes`].

pub mod codes;
mod render;

pub use render::render;

use crate::source::{SourceMap, Span};

/// Proof that an error was pushed into the [`Diagnostics`] sink; the caller skips what
/// failed (errors caused by it would only repeat it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Reported;

/// The result of a stage that reports into a [`Diagnostics`] sink.
pub type Result<T> = std::result::Result<T, Reported>;

/// Every diagnostic rendered, in order.
pub fn render_all(diags: &Diagnostics, sources: &SourceMap) -> String {
    diags.list.iter().map(|d| render(d, sources)).collect()
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Severity {
    Error,
    Warning,
}

#[derive(Debug, Clone)]
pub struct Label {
    pub span: Span,
    pub text: String,
}

#[derive(Debug, Clone)]
pub struct Diagnostic {
    pub severity: Severity,
    pub code: &'static str,
    pub message: String,
    /// Where the problem is; `None` for errors without a source location (I/O, usage).
    pub primary: Option<Label>,
    pub secondary: Vec<Label>,
    pub notes: Vec<String>,
    pub help: Option<String>,
}

impl Diagnostic {
    pub fn error(code: &'static str, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            severity: Severity::Error,
            code,
            message: message.into(),
            primary: None,
            secondary: Vec::new(),
            notes: Vec::new(),
            help: None,
        }
    }

    pub fn warning(code: &'static str, message: impl Into<String>) -> Diagnostic {
        Diagnostic { severity: Severity::Warning, ..Diagnostic::error(code, message) }
    }

    pub fn at(mut self, span: Span, text: impl Into<String>) -> Diagnostic {
        self.primary = Some(Label { span, text: text.into() });
        self
    }

    pub fn also(mut self, span: Span, text: impl Into<String>) -> Diagnostic {
        self.secondary.push(Label { span, text: text.into() });
        self
    }

    pub fn note(mut self, text: impl Into<String>) -> Diagnostic {
        self.notes.push(text.into());
        self
    }

    pub fn help(mut self, text: impl Into<String>) -> Diagnostic {
        self.help = Some(text.into());
        self
    }

    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}

/// Diagnostics gathered while a stage runs; stages keep going after an error where they
/// can so that one run reports several problems.
#[derive(Debug, Default)]
pub struct Diagnostics {
    pub list: Vec<Diagnostic>,
}

/// More errors than this and the rest are most likely consequences of the first ones.
pub const MAX_ERRORS: usize = 50;

impl Diagnostics {
    /// Add a diagnostic unless the same one is already here (a mistake inside a loop
    /// body would otherwise be reported once per iteration).
    pub fn push(&mut self, d: Diagnostic) {
        let key = |x: &Diagnostic| (x.code, x.primary.as_ref().map(|l| (l.span.file, l.span.start, l.span.end)));
        if self.list.iter().any(|o| key(o) == key(&d) && o.message == d.message) {
            return;
        }
        if self.error_count() < MAX_ERRORS || !d.is_error() {
            self.list.push(d);
        }
    }

    pub fn error_count(&self) -> usize {
        self.list.iter().filter(|d| d.is_error()).count()
    }

    pub fn has_errors(&self) -> bool {
        self.list.iter().any(Diagnostic::is_error)
    }

    pub fn extend(&mut self, other: Diagnostics) {
        for d in other.list {
            self.push(d);
        }
    }

    /// Push an error and return the proof of it.
    pub fn error(&mut self, d: Diagnostic) -> Reported {
        self.push(d);
        Reported
    }
}

/// The closest candidate by edit distance, for "did you mean" help; ties go to the
/// longer common prefix (`sinn` → `sin`, not `sign`). Names longer than 64 characters get
/// no suggestion: nobody mistypes those, and the comparison is quadratic.
pub fn suggest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let len = name.chars().count();
    if len > 64 {
        return None;
    }
    let limit = len.div_ceil(3);
    let prefix = |c: &str| name.chars().zip(c.chars()).take_while(|(a, b)| a == b).count();
    candidates
        .into_iter()
        .filter(|c| c.chars().count().abs_diff(len) <= limit)
        .map(|c| (edit_distance(name, c), c))
        .filter(|(d, _)| *d <= limit)
        .min_by(|a, b| a.0.cmp(&b.0).then(prefix(b.1).cmp(&prefix(a.1))).then(a.1.cmp(b.1)))
        .map(|(_, c)| c)
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != *cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggests_close_names_only() {
        let names = ["finger", "hand", "osc"];
        assert_eq!(suggest("fingr", names), Some("finger"));
        assert_eq!(suggest("hnad", names), Some("hand"));
        assert_eq!(suggest("completely_else", names), None);
        assert_eq!(suggest("sinn", ["sign", "sin"]), Some("sin"));
        let long = "x".repeat(100_000);
        assert_eq!(suggest(&long, [long.as_str()]), None);
    }
}
