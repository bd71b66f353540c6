//! The malformed-model corpus: every `tests/malformed/*.snn` must be rejected with a clear,
//! correctly located diagnostic, without panicking.
//!
//! Each case is checked with [`snnc::front::check_file`]; all its diagnostics are rendered
//! (paths relative to the workspace root, so snapshots do not depend on the checkout's
//! location), followed by the exit code, and compared with the snapshot in
//! `tests/tests/snapshots/malformed__malformed@NAME.snn.snap`.
//!
//! Helper files that cases read (`use`d libraries, tables, recordings) live in
//! `tests/malformed/lib/` and `tests/malformed/tables/`; only the top-level `*.snn` files
//! are cases.
//!
//! To add a case, drop `NAME.snn` into `tests/malformed/` (start it with a `//` comment that
//! says what is wrong) and re-bless. To re-bless after a deliberate change of wording:
//!
//! ```text
//! INSTA_UPDATE=always cargo test -p snnc-tests --test malformed
//! git diff tests/tests/snapshots/      # review every changed message
//! ```
//!
//! (`cargo insta` is not installed; the environment variable does the same job.) A new case
//! without a snapshot fails under the default `INSTA_UPDATE` setting on CI; locally insta
//! writes a `.snap.new` file next to the snapshots for review.

use snnc::diag::{render, Severity};
use snnc::front::{check_file, check_text};
use snnc_tests::{on_stack, rendered, workspace, STACK};
use std::path::Path;

/// What the check of one case produced.
struct Outcome {
    /// Rendered diagnostics and the exit code, with workspace-relative paths.
    report: String,
    exit_code: u8,
    errors: usize,
    unlocated: Vec<String>,
    has_model: bool,
}

/// Check `path` on a big-stack thread; `Err` carries the panic message.
fn check_case(path: &Path) -> Result<Outcome, String> {
    let root = workspace();
    on_stack(&format!("check {}", path.display()), STACK, || {
        let checked = check_file(path);
        let mut report = rendered(&checked);
        let unlocated: Vec<String> = checked
            .diagnostics
            .list
            .iter()
            .filter(|d| d.primary.is_none())
            .map(|d| render(d, &checked.sources))
            .collect();
        let exit_code = checked.exit_code();
        report.push_str(&format!("exit code: {exit_code}\n"));
        let prefix = format!("{}{}", root.display(), std::path::MAIN_SEPARATOR);
        Outcome {
            report: report.replace(&prefix, ""),
            exit_code,
            errors: checked.diagnostics.list.iter().filter(|d| d.severity == Severity::Error).count(),
            unlocated,
            has_model: checked.model.is_some(),
        }
    })
}

#[test]
fn malformed() {
    insta::glob!("../malformed", "*.snn", |path| {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let out = match check_case(path) {
            Ok(out) => out,
            Err(msg) => panic!("{name}: the compiler panicked: {msg}"),
        };
        insta::assert_snapshot!(out.report);
        assert_eq!(out.exit_code, 1, "{name}: a malformed model exits with 1\n{}", out.report);
        assert!(out.errors >= 1, "{name}: expected at least one error\n{}", out.report);
        assert!(!out.has_model, "{name}: no model may be produced when there are errors");
        assert!(out.unlocated.is_empty(), "{name}: every diagnostic should point into a file:\n{:?}", out.unlocated);
        // The first line of every diagnostic is `FILE:LINE:COL: error[CODE]: message`.
        let first = out.report.lines().next().unwrap_or_default();
        let mut parts = first.splitn(4, ':');
        let file = parts.next().unwrap_or_default();
        assert!(file.ends_with(".snn") || file.ends_with(".toml"), "{name}: bad first line {first:?}");
        for _ in 0..2 {
            let n = parts.next().unwrap_or_default();
            assert!(n.parse::<usize>().is_ok_and(|n| n >= 1), "{name}: bad line/column in {first:?}");
        }
        assert!(parts.next().unwrap_or_default().starts_with(" error[E"), "{name}: bad first line {first:?}");
    });
}

/// Every case file says what is wrong with it in a leading `//` comment, and there are
/// enough of them for the corpus to mean something.
#[test]
fn corpus_is_documented() {
    let dir = workspace().join("tests/malformed");
    let mut count = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "snn") {
            count += 1;
            // Lossy: one case is deliberately not UTF-8.
            let text = String::from_utf8_lossy(&std::fs::read(&path).unwrap()).into_owned();
            let explained = text.lines().any(|l| l.trim_start().starts_with("//") || l.trim_start().starts_with("/*"));
            assert!(explained, "{}: add a comment saying what is wrong", path.display());
        }
    }
    assert!(count >= 45, "only {count} malformed cases");
}

/// Edge cases that look suspicious but are valid models.
#[test]
fn valid_edge_cases() {
    let cases: &[(&str, &str)] = &[
        ("empty file", ""),
        ("only whitespace", " \n\t\n\r\n   "),
        ("only a line comment", "// nothing here"),
        ("only a block comment", "/* nothing\n here */\n"),
        ("nested-looking comment", "/* /* */\n"),
        ("header only", "model m { dt = 1 ms, seed = 7 }\n"),
        ("empty header", "model m {}\n"),
        ("one ensemble", "ensemble a { neurons = 1 }"),
        ("no trailing newline", "ensemble a { neurons = 10 }\nensemble b { neurons = 10 }\na -> b"),
        ("crlf line ends", "ensemble a { neurons = 10 }\r\nensemble b { neurons = 10 }\r\na -> b\r\n"),
        ("commas everywhere", "ensemble a { neurons = 10, dims = 1, }\n"),
        ("unit after tab", "const tau = 10\tms\nensemble a { neurons = 10 }\na -> a { synapse = tau }\n"),
        ("underscores in numbers", "ensemble a { neurons = 10_000 }\n"),
        ("unicode in comments and strings", "// π ≈ 3.14159 — ok\noutput y { description = \"Größe\" }\n"),
        ("empty loop", "for i in 0..0 { ensemble e[i] { neurons = 10 } }\n"),
        ("empty group", "group g {}\n"),
    ];
    for (what, text) in cases {
        let path = workspace().join("tests/malformed/valid_edge_case.snn");
        let (code, model, rendered) = on_stack(what, STACK, || {
            let c = check_text(&path, text);
            (c.exit_code(), c.model.is_some(), rendered(&c))
        })
        .unwrap_or_else(|_| panic!("{what}: panicked"));
        assert_eq!(code, 0, "{what}: expected a valid model, got:\n{rendered}");
        assert!(model, "{what}: a valid model must produce IR");
    }
}
