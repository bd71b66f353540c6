//! Parse, resolve and validate arbitrary text, then render every diagnostic. Neither the
//! front end nor the renderer may panic, hang or overflow the stack on any input.
//!
//! Run from `fuzz/` (stable toolchain; RUSTC_BOOTSTRAP lets it accept the nightly flags
//! cargo-fuzz passes):
//!
//! ```text
//! ASAN_OPTIONS=detect_leaks=0 RUSTC_BOOTSTRAP=1 cargo fuzz run parse_resolve corpus/parse_resolve seeds -- \
//!     -dict=snn.dict -max_len=4096 -max_total_time=900 -timeout=10 -detect_leaks=0
//! ```
//!
//! Without cargo-fuzz, the flags it passes build the same binary (the explicit `--target`
//! keeps them off the build scripts):
//!
//! ```text
//! RUSTC_BOOTSTRAP=1 RUSTFLAGS="-Cpasses=sancov-module -Cllvm-args=-sanitizer-coverage-level=4 \
//!     -Cllvm-args=-sanitizer-coverage-inline-8bit-counters -Cllvm-args=-sanitizer-coverage-pc-table \
//!     -Cllvm-args=-sanitizer-coverage-trace-compares --cfg fuzzing -Cdebug-assertions" \
//!     cargo build --release --target x86_64-unknown-linux-gnu
//! target/x86_64-unknown-linux-gnu/release/parse_resolve corpus seeds -dict=snn.dict -max_len=4096 \
//!     -max_total_time=600 -timeout=10
//! ```
//!
//! 2026-12-18 (`cd9bb81`, 600 s, no sanitizer): 605 485 runs, 3 432 new units, no crash and no
//! timeout; peak RSS 1 GB and the slowest unit 10 s, both a template tree that reaches the
//! 10⁶-object limit (3.4 s and 860 MB in a release build).
//!
//! Leak detection is off because the resolver leaks `Rc` cycles (a scope holds bindings
//! that hold the scope) on every model that defines a `fn` or `template`; with it on,
//! libFuzzer stops at the first seed. `artifacts/parse_resolve/leak-*` reproduces it.
//!
//! `use` and `table` paths in the input are looked up relative to the current directory.
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let checked = snnc::front::check_text(Path::new("fuzz.snn"), text);
    for d in &checked.diagnostics.list {
        let rendered = snnc::diag::render(d, &checked.sources);
        assert!(!rendered.is_empty());
    }
    // The exit code must agree with the diagnostics.
    let code = checked.exit_code();
    assert_eq!(code == 0, !checked.diagnostics.has_errors());
    assert_eq!(checked.model.is_some(), code == 0);
});
