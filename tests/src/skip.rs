//! Skipping a test whose peer or data is missing, visibly; under CI (`CI` set) the test
//! fails instead, so a missing install there cannot pass as a green run.

use std::io::Write;

/// Report that `test` (the test function's name) cannot run for `reason` (what is
/// missing, and how to install it); the caller then returns. The notice goes straight to
/// the process's stderr: libtest captures only the print macros of a passing test, so an
/// `eprintln!` would never be seen. With `CI` set, this panics with `reason` instead.
#[track_caller]
pub fn skip(test: &str, reason: &str) {
    if std::env::var_os("CI").is_some() {
        panic!("{test}: CI needs what is missing: {reason}");
    }
    let _ = writeln!(std::io::stderr(), "SKIPPED {test}: {reason}");
}
