//! snnc: a compiler for spiking neural network controllers.
//!
//! Stages, each in its own module, run in this order by the [`driver`]:
//!
//! ```text
//! front (text → IR) → ir::validate (graph) → build (every number) → train → { sim, codegen }
//! ```
//!
//! Each module imports only from the layers below it (checked by `tests/layers.rs`):
//! [`diag`], [`source`], [`units`], [`rng`] (shared) ← [`ir`] ← [`front`]; [`ir`] ←
//! [`build`] ← [`io`] ← [`sim`] ← [`train`]; [`build`], [`io`] ← [`codegen`], which never
//! imports the simulator it is checked against. [`inspect`], [`graph`] and [`fmt`] are tools
//! over the IR and the syntax tree. The `snnc` command lives in the `snnc-cli` crate, so this
//! library pulls in no command-line crates.

// Diagnostics are large on purpose (labels, notes, help) and only travel the error path.
#![allow(clippy::result_large_err)]
#![forbid(unsafe_code)]

pub mod build;
pub mod codegen;
pub mod diag;
pub mod driver;
pub mod fmt;
pub mod front;
pub mod graph;
pub mod inspect;
pub mod io;
pub mod ir;
pub mod rng;
pub mod sim;
pub mod source;
pub mod train;
pub mod units;

#[cfg(test)]
mod testing;

pub use driver::{Compiled, Compiler, Failed, Loaded};
pub use front::{check_file, Checked};
