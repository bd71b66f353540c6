//! The `snnc` command line on the `snnc` library: argument parsing (clap), progress bars
//! (indicatif) and plots (plotters) live here, so the library that build scripts depend
//! on pulls in none of them.

#![forbid(unsafe_code)]

mod commands;
pub mod plot;

pub use commands::main;
