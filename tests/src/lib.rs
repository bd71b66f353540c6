//! Helpers shared by the workspace tests (tests/tests/*.rs and tests/benches/*.rs): where
//! the workspace and its shipped models are, temporary directories, a big-stack runner,
//! rendered diagnostics, visible skips and golden traces; and the larger tools some tests are built on.
pub mod diagnostics;
pub mod golden;
pub mod layout;
pub mod llvm_ir;
pub mod random_model;
pub mod skip;
pub mod stack;
pub mod temp;

pub use diagnostics::rendered;
pub use layout::{workspace, SHIPPED_MODELS};
pub use skip::skip;
pub use stack::{on_stack, CLI_STACK, STACK};
pub use temp::{temp_dir, TempDir};
