//! Helpers shared by the workspace tests.
pub mod random_model;
