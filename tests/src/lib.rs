//! Helpers shared by the workspace tests.
pub mod closed_loop;
pub mod random_model;
