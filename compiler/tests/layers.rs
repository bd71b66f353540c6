//! The stages form a DAG, and this test keeps it one: every `crate::…` and `super::…`
//! path in the library's non-test code is resolved to the module it names, and that
//! module must be one its own module may import (the table below, which
//! docs/architecture.md draws). Also: the library pulls in no command-line crates.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// Which units each unit may import. A unit is a top-level module, or a front-end
/// submodule (`front::load`); test code (`tests.rs`, `#[cfg(test)]` and after) is free.
const ALLOWED: &[(&str, &[&str])] = &[
    ("source", &[]),
    ("units", &[]),
    ("rng", &[]),
    ("diag", &["source"]),
    ("ir", &["diag", "source", "units"]),
    ("front::syntax", &["diag", "source", "units"]),
    ("front::tables", &["diag", "source"]),
    ("front::program", &["source", "front::syntax", "front::tables"]),
    ("front::stdlib", &[]),
    ("front::load", &["diag", "source", "front::program", "front::stdlib", "front::syntax", "front::tables"]),
    ("front::resolve", &["diag", "source", "units", "rng", "ir", "front::program", "front::syntax", "front::tables"]),
    (
        "front",
        &[
            "diag",
            "source",
            "ir",
            "front::load",
            "front::program",
            "front::resolve",
            "front::stdlib",
            "front::syntax",
            "front::tables",
        ],
    ),
    ("build", &["diag", "source", "rng", "ir"]),
    ("io", &["diag", "source", "ir", "front"]),
    ("sim", &["diag", "source", "ir", "build", "io"]),
    ("train", &["diag", "source", "rng", "ir", "build", "io", "sim"]),
    ("codegen", &["diag", "source", "ir", "build", "io"]),
    ("inspect", &["ir"]),
    ("graph", &["ir"]),
    ("fmt", &["diag", "source", "front::syntax"]),
    ("driver", &["diag", "source", "ir", "front", "build", "train", "codegen"]),
];

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The module path of a source file: `front/resolve/eval.rs` → `[front, resolve, eval]`.
fn module_of(file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(src()).unwrap().with_extension("");
    let mut parts: Vec<String> = rel.components().map(|c| c.as_os_str().to_string_lossy().into_owned()).collect();
    if parts.last().is_some_and(|p| p == "mod" || p == "lib") {
        parts.pop();
    }
    parts
}

/// The front end's submodules, each a unit of its own.
const FRONT: &[&str] = &["syntax", "tables", "program", "stdlib", "load", "resolve"];

/// The unit a module (or item) belongs to.
fn unit_of(module: &[String]) -> String {
    match module {
        [first, second, ..] if first == "front" && FRONT.contains(&second.as_str()) => format!("front::{second}"),
        [first, ..] => first.clone(),
        [] => String::new(),
    }
}

/// Absolute module paths named by `crate::` and `super::` paths in `code`.
fn references(module: &[String], code: &str) -> BTreeSet<Vec<String>> {
    let mut out = BTreeSet::new();
    let words: Vec<&str> = code.split(|c: char| !(c.is_alphanumeric() || c == '_' || c == ':')).collect();
    for w in words {
        let segs: Vec<&str> = w.split("::").filter(|s| !s.is_empty()).collect();
        let (mut base, rest): (Vec<String>, &[&str]) = match segs.first() {
            Some(&"crate") => (Vec::new(), &segs[1..]),
            Some(&"super") => {
                let mut base = module.to_vec();
                let mut rest = &segs[..];
                while rest.first() == Some(&"super") {
                    base.pop();
                    rest = &rest[1..];
                }
                (base, rest)
            }
            _ => continue,
        };
        // `crate::{a, b}` and `super::{…}` lists: the words inside are seen on their own
        // only without their prefix, so take the grouped names from the text after it.
        base.extend(rest.iter().take(2).map(|s| s.to_string()));
        if !base.is_empty() {
            out.insert(base);
        }
    }
    for (prefix_len, group) in grouped_imports(code) {
        let base: Vec<String> = if prefix_len == 0 { Vec::new() } else { module[..module.len() - prefix_len].to_vec() };
        for name in group {
            let mut p = base.clone();
            p.push(name);
            out.insert(p);
        }
    }
    out
}

/// `use crate::{a, b::c}` (prefix 0) and `use super::{x, y}` (prefix = number of
/// `super`s): the first segment of each item.
fn grouped_imports(code: &str) -> Vec<(usize, Vec<String>)> {
    let mut out = Vec::new();
    for (prefix, depth) in [("crate::{", 0usize), ("super::{", 1), ("super::super::{", 2)] {
        let mut rest = code;
        while let Some(i) = rest.find(prefix) {
            let after = &rest[i + prefix.len()..];
            let end = after.find('}').unwrap_or(after.len());
            let names = after[..end]
                .split(',')
                .filter_map(|item| item.trim().split("::").next().map(str::trim))
                .filter(|n| !n.is_empty() && *n != "self")
                .map(str::to_string)
                .collect();
            out.push((depth, names));
            rest = &after[end..];
        }
    }
    out
}

#[test]
fn every_module_imports_only_the_layers_below_it() {
    let mut files = Vec::new();
    rust_files(&src(), &mut files);
    files.sort();
    let mut violations = Vec::new();
    let mut seen_units = BTreeSet::new();
    for file in &files {
        let module = module_of(file);
        if module.last().is_some_and(|m| m == "tests" || m == "testing") || module.is_empty() {
            continue;
        }
        let text = std::fs::read_to_string(file).unwrap();
        let code = text.split("#[cfg(test)]").next().unwrap_or("");
        let code: String = code.lines().filter(|l| !l.trim_start().starts_with("//")).collect::<Vec<_>>().join("\n");
        let unit = unit_of(&module);
        seen_units.insert(unit.clone());
        let Some((_, allowed)) = ALLOWED.iter().find(|(u, _)| *u == unit) else {
            violations.push(format!("{}: unit `{unit}` is not in the layer table", file.display()));
            continue;
        };
        for r in references(&module, &code) {
            let target = unit_of(&r);
            if target == unit || target.is_empty() {
                continue;
            }
            if !allowed.contains(&target.as_str()) {
                violations.push(format!("{}: `{unit}` imports `{}`", file.display(), r.join("::")));
            }
        }
    }
    assert!(violations.is_empty(), "imports against the layer order:\n{}", violations.join("\n"));
    for (u, _) in ALLOWED {
        assert!(seen_units.contains(*u), "the layer table names `{u}`, which has no file");
    }
}

#[test]
fn the_layer_check_sees_a_violation() {
    let module: Vec<String> = ["codegen", "network"].iter().map(|s| s.to_string()).collect();
    let refs = references(&module, "use crate::sim::Simulator;\nlet x = super::pool::f();\nuse crate::{ir, build};");
    let units: BTreeSet<String> = refs.iter().map(|r| unit_of(r)).collect();
    assert!(units.contains("sim") && units.contains("codegen") && units.contains("ir") && units.contains("build"));
}

#[test]
fn the_library_pulls_in_no_command_line_crates() {
    let out = std::process::Command::new(env!("CARGO"))
        .args(["tree", "-p", "snnc", "-e", "normal", "--prefix", "none", "--offline"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let tree = String::from_utf8_lossy(&out.stdout);
    for name in ["clap ", "indicatif ", "plotters "] {
        assert!(!tree.lines().any(|l| l.starts_with(name)), "snnc depends on {name}:\n{tree}");
    }
}
