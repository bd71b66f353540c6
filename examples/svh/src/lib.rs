//! A simulated Schunk SVH five-finger hand for closed-loop runs of the soft-grasping
//! controllers (seed 001), built from TOML tables (`models/tables/schunk_svh.toml`,
//! `svh_sim.toml`, `objects.toml`): a new object or hand is a table edit.
//!
//! - [`hand`]: servos with the driver's current limits, joint mechanics, coupled joints;
//! - [`contact`]: fingers against an object of some size and stiffness;
//! - [`episode`]: the loop with a [`episode::Controller`] (a compiled network or the
//!   reference simulator), joints matched by name;
//! - [`reference`]: snnc's reference simulator as a [`episode::Controller`], for models
//!   built at run time (a copied, edited table) and for checking the generated crates.

pub mod contact;
pub mod episode;
pub mod hand;
pub mod plot;
pub mod reference;
pub mod report;
pub mod table;

pub use episode::{Compiled, Controller, Run, Scenario};
pub use hand::Hand;
