//! Where the tests find the workspace's files: its root, and the models it ships.

use std::path::{Path, PathBuf};

/// The workspace root (the tests read models, tables and goldens from it).
pub fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("tests/ is inside the workspace").to_path_buf()
}

/// The shipped models: `models/<name>.snn`, each with its generated crate in
/// `generated/<name>/` (package `<name>` with `-` for `_`). A unit test keeps this list
/// equal to the `models/*.snn` files, so a new model is not left out of the tests that
/// go over all of them.
pub const SHIPPED_MODELS: [&str; 5] = ["softgrasp", "softgrasp_adaptive", "emg_reflex", "pointing", "semg_regression"];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shipped_models_are_the_models_directory() {
        let dir = workspace().join("models");
        let mut on_disk: Vec<String> = std::fs::read_dir(&dir)
            .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
            .map(|e| e.unwrap().path())
            .filter(|p| p.is_file() && p.extension().is_some_and(|e| e == "snn"))
            .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
            .collect();
        on_disk.sort();
        let mut listed: Vec<String> = SHIPPED_MODELS.iter().map(|m| m.to_string()).collect();
        listed.sort();
        assert_eq!(listed, on_disk, "snnc_tests::SHIPPED_MODELS must list every models/*.snn file, and only those");
    }
}
