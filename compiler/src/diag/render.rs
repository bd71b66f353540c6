//! Plain-text rendering of diagnostics.
//!
//! ```text
//! models/x.snn:3:5: error[E0301]: unknown name `fingr`
//!    |
//!  3 |     fingr[p] -> command[j]
//!    |     ^^^^^ not declared in this scope
//!    = help: did you mean `finger`?
//! ```
//!
//! Hand-written rather than delegated to codespan-reporting or annotate-snippets because
//! neither prints the `FILE:LINE:COL: severity[CODE]` first line that editors and CI
//! log parsers jump to.

use super::{Diagnostic, Label, Severity};
use crate::source::SourceMap;
use std::fmt::Write;
use unicode_width::UnicodeWidthChar;

pub fn render(d: &Diagnostic, sources: &SourceMap) -> String {
    let mut out = String::new();
    let sev = match d.severity {
        Severity::Error => "error",
        Severity::Warning => "warning",
    };
    match &d.primary {
        Some(l) => {
            let f = sources.get(l.span.file);
            let (line, col) = f.line_col(l.span.start as usize);
            let _ = writeln!(out, "{}:{line}:{col}: {sev}[{}]: {}", f.path.display(), d.code, d.message);
        }
        None => {
            let _ = writeln!(out, "{sev}[{}]: {}", d.code, d.message);
        }
    }
    let labels: Vec<&Label> = d.primary.iter().chain(d.secondary.iter()).collect();
    let gutter = labels
        .iter()
        .map(|l| sources.get(l.span.file).line_col(l.span.start as usize).0.to_string().len())
        .max()
        .unwrap_or(1);
    let pad = " ".repeat(gutter);
    for (i, l) in labels.iter().enumerate() {
        let f = sources.get(l.span.file);
        let (line, col) = f.line_col(l.span.start as usize);
        if i > 0 {
            // Secondary labels may be in another file (a table, a used library).
            let _ = writeln!(out, "{pad}--> {}:{line}:{col}", f.path.display());
        }
        let full = f.line_text(line);
        let line_start = f.line_start(line);
        let start = floor(full, l.span.start as usize - line_start);
        // A long line (a 10 MB one-line file) is shown as a window around the span.
        let (ws, we) = window(full, start);
        let text = &full[ws..we];
        let (open, close) = (if ws > 0 { "…" } else { "" }, if we < full.len() { "…" } else { "" });
        let shown = expand_tabs(text);
        let _ = writeln!(out, "{pad} |");
        let _ = writeln!(out, "{line:>gutter$} | {open}{}{close}", shown.trim_end());
        // Underline from the span start to its end or the end of the shown line.
        let start = start - ws;
        let end = (l.span.end as usize).saturating_sub(line_start + ws).min(text.len()).max(start);
        let lead = display_width(open) + display_width(&text[..floor(text, start)]);
        let width = display_width(&text[floor(text, start)..floor(text, end)]).max(1);
        let mark = if i == 0 { '^' } else { '-' };
        let underline = format!("{}{} {}", " ".repeat(lead), mark.to_string().repeat(width), l.text);
        let _ = writeln!(out, "{pad} | {}", underline.trim_end());
    }
    for n in &d.notes {
        let _ = writeln!(out, "{pad} = note: {n}");
    }
    if let Some(h) = &d.help {
        let _ = writeln!(out, "{pad} = help: {h}");
    }
    out
}

/// Longest line shown whole, in bytes; a longer one is cut to this around the label.
const MAX_SHOWN: usize = 240;

/// The byte range of `line` a snippet shows: all of it, or `MAX_SHOWN` bytes starting a
/// little before `at` (on character boundaries).
fn window(line: &str, at: usize) -> (usize, usize) {
    if line.len() <= MAX_SHOWN {
        return (0, line.len());
    }
    let from = floor(line, at.saturating_sub(MAX_SHOWN / 4));
    (from, floor(line, from + MAX_SHOWN))
}

fn floor(s: &str, mut i: usize) -> usize {
    i = i.min(s.len());
    while i > 0 && !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

fn expand_tabs(s: &str) -> String {
    s.replace('\t', "    ")
}

fn display_width(s: &str) -> usize {
    s.chars().map(|c| if c == '\t' { 4 } else { c.width().unwrap_or(0) }).sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::source::Span;

    #[test]
    fn renders_location_snippet_and_help() {
        let mut sm = SourceMap::new();
        let f = sm.add("m.snn", "model m\nfingr -> x\n".to_string());
        let d = Diagnostic::error("E0301", "unknown name `fingr`")
            .at(Span::new(f, 8, 13), "not declared in this scope")
            .help("did you mean `finger`?");
        let text = render(&d, &sm);
        assert_eq!(
            text,
            "m.snn:2:1: error[E0301]: unknown name `fingr`\n  |\n2 | fingr -> x\n  | ^^^^^ not declared in this scope\n  = help: did you mean `finger`?\n"
        );
    }

    #[test]
    fn a_long_line_is_shown_as_a_window_around_the_label() {
        let mut m = SourceMap::new();
        let line = format!("{}bad{}", "x ".repeat(50_000), " y".repeat(50_000));
        let f = m.add("long.snn", line.clone());
        let d = Diagnostic::error("E0301", "unknown").at(Span::new(f, 100_000, 100_003), "here");
        let out = render(&d, &m);
        assert!(out.len() < 2 * MAX_SHOWN + 200, "{} bytes", out.len());
        assert!(out.starts_with("long.snn:1:100001: error[E0301]"), "{out}");
        let lines: Vec<&str> = out.lines().collect();
        let (code, mark) = (lines[2], lines[3]);
        // The caret stands under `bad`.
        let col = mark.find('^').unwrap();
        assert_eq!(&code[code.char_indices().nth(mark[..col].chars().count()).unwrap().0..][..3], "bad", "{out}");
        assert!(code.contains('…'));
    }

    #[test]
    fn underline_accounts_for_wide_and_tab_characters() {
        let mut sm = SourceMap::new();
        let f = sm.add("m.snn", "\tµ x\n".to_string());
        let d = Diagnostic::error("E0001", "m").at(Span::new(f, 4, 5), "");
        let text = render(&d, &sm);
        assert!(text.contains("|       ^\n"), "{text}");
    }
}
