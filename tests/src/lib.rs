//! Helpers shared by the workspace tests.
pub mod llvm_ir;
pub mod random_model;

/// The workspace root (the tests read models, tables and goldens from it).
pub fn workspace() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
}
