//! snnc: a compiler for spiking neural network controllers.
//!
//! Stages, each in its own module and each depending only on the ones before it:
//! [`syntax`] (text → AST) → [`resolve`] (AST + tables → [`ir`]) → later stages
//! (NEF build, simulation, code generation). [`load`] drives the front end; [`cli`] is
//! the `snnc` command.

// Diagnostics are large on purpose (labels, notes, help) and only travel the error path.
#![allow(clippy::result_large_err)]

pub mod cli;
pub mod codegen;
pub mod diag;
pub mod fmt;
pub mod inspect;
pub mod ir;
pub mod load;
pub mod nef;
pub mod plot;
pub mod resolve;
pub mod rng;
pub mod sim;
pub mod source;
pub mod syntax;
pub mod tables;
pub mod units;

pub use codegen::Compiler;
pub use load::{check_file, Checked};
