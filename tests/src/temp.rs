//! Temporary directories that remove themselves, also when the test panics.

pub use tempfile::TempDir;

/// A fresh directory under the system's temporary directory, named `snnc-<purpose>-…`;
/// it is removed with everything in it when the returned [`TempDir`] is dropped (at the
/// end of the test, or while a failing test unwinds).
pub fn temp_dir(purpose: &str) -> TempDir {
    tempfile::Builder::new()
        .prefix(&format!("snnc-{purpose}-"))
        .tempdir()
        .unwrap_or_else(|e| panic!("cannot create a temporary directory for {purpose}: {e}"))
}
