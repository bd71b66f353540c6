//! A simulated pointing arm and board for seed 002 (Tieck et al. 2019), built from TOML
//! tables (`models/tables/hollie_arm.toml`, `arm_sim.toml`): a new arm is a table edit.
//!
//! - [`arm`]: the joint chain, forward kinematics of the fingertip and its pointing ray;
//! - [`board`]: the board plane, board coordinates (corrections at (±1, 0), (0, ±1)) and
//!   the pointing error in millimetres;
//! - [`ik`]: inverse kinematics for pointing, closest to a reference pose;
//! - [`servo`]: position servos following the network's joint command;
//! - [`demos`]: the demonstrated motions (base and the four adaptations) the motor
//!   primitives are trained to, from inverse kinematics, as a CSV dataset;
//! - [`motion`]: closed-loop motions, their outcome (error, time, stillness) and seed
//!   002's target sets.
//!
//! HoLLiE's kinematics are not public: `arm_sim.toml` is an anthropomorphic stand-in.

pub mod arm;
pub mod board;
pub mod demos;
pub mod ik;
pub mod motion;
pub mod servo;
pub mod table;

pub use arm::Arm;
pub use servo::Servos;
