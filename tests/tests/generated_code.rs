//! What a reviewer of a generated crate is promised, checked on the crates under
//! `generated/` as they are written: every text file says it is `@generated`; every
//! `unsafe` carries a `// SAFETY:` comment right above it; no lint is allowed crate-wide
//! but clippy's style lints; the runtime is named by absolute paths, so an `include!`
//! next to user code cannot be shadowed; and no `Default` puts the network's whole state
//! on a caller's stack unasked.

use snnc_tests::workspace;
use std::path::{Path, PathBuf};

fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            if path.file_name().is_some_and(|n| n != "target") {
                files(&path, out);
            }
        } else {
            out.push(path);
        }
    }
}

/// Every file of every generated crate.
fn generated() -> Vec<PathBuf> {
    let mut out = Vec::new();
    files(&workspace().join("generated"), &mut out);
    out.sort();
    assert!(out.iter().filter(|p| p.ends_with("src/network.rs")).count() >= 5, "the shipped crates are there");
    out
}

fn rust_files() -> Vec<(PathBuf, String)> {
    generated()
        .into_iter()
        .filter(|p| p.extension().is_some_and(|e| e == "rs"))
        .map(|p| {
            let text = std::fs::read_to_string(&p).unwrap();
            (p, text)
        })
        .collect()
}

#[test]
fn every_written_text_file_says_it_is_generated() {
    for path in generated() {
        if path.extension().is_some_and(|e| e == "bin") {
            continue; // the constant pool: bytes, not text
        }
        let text = std::fs::read_to_string(&path).unwrap();
        let first = text.lines().next().unwrap_or("");
        assert!(first.contains("@generated"), "{}: first line {first:?}", path.display());
    }
}

/// Whether each `unsafe` in `text` has a `// SAFETY:` comment above it, attributes
/// between them allowed; the lines that have not.
fn undocumented_unsafe(text: &str) -> Vec<usize> {
    let lines: Vec<&str> = text.lines().collect();
    let mut bad = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        let code = line.split("//").next().unwrap_or("");
        if !code.split(|c: char| !c.is_alphanumeric() && c != '_').any(|w| w == "unsafe") {
            continue;
        }
        let above = lines[..i].iter().rev().map(|l| l.trim()).find(|l| !l.starts_with("#["));
        if !above.is_some_and(|l| l.starts_with("// SAFETY:")) {
            bad.push(i + 1);
        }
    }
    bad
}

#[test]
fn every_unsafe_in_generated_code_says_why_it_is_sound() {
    let mut total = 0;
    for (path, text) in rust_files() {
        let bad = undocumented_unsafe(&text);
        assert!(bad.is_empty(), "{}: `unsafe` without a SAFETY comment on lines {bad:?}", path.display());
        total += text.matches("unsafe").count();
    }
    assert!(total > 0, "the kernel calls and the Zeroable impl are there to check");
    // The check itself finds an undocumented block.
    assert_eq!(undocumented_unsafe("fn f() {\n    unsafe { g() }\n}\n"), [2]);
    assert!(
        undocumented_unsafe("// SAFETY: g has no preconditions.\n#[allow(unused_unsafe)]\nunsafe { g() }\n").is_empty()
    );
}

#[test]
fn only_clippy_style_lints_are_allowed_and_paths_are_absolute() {
    for (path, text) in rust_files() {
        for (i, line) in text.lines().enumerate() {
            let at = format!("{}:{}", path.display(), i + 1);
            if let Some(inner) = line.trim().strip_prefix("#![allow(") {
                assert_eq!(inner, "clippy::all)]", "{at}: a crate-wide allow");
            }
            assert!(!line.contains("dead_code"), "{at}: {line}");
            for name in ["snnc_runtime::", "snnc_ros2::", "multiversion::"] {
                for (k, _) in line.match_indices(name) {
                    let before = &line[..k];
                    assert!(
                        before.ends_with("::") || before.trim_end().ends_with("//!") || line.trim().starts_with("//"),
                        "{at}: `{name}` without a leading `::`: {line}"
                    );
                }
            }
        }
    }
}

#[test]
fn no_default_builds_a_whole_network_on_the_stack() {
    for (path, text) in rust_files() {
        assert!(!text.contains("impl Default for Network"), "{}", path.display());
    }
}
