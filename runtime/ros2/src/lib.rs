//! A ROS 2 node for any network snnc generates (`--features ros2` on a generated crate):
//! subscriptions and publications from the model's `ros_*` attributes and a TOML
//! configuration, joints matched by name, the step loop on a monotonic clock, and a
//! safety guard that holds the last safe command on missing, non-finite, inconsistent
//! or stale sensor data. DDS is RustDDS through `ros2-client`: no ROS install needed.
//! See docs/ros2.md.

pub mod binding;
pub mod config;
mod dds;
pub mod guard;
pub mod msg;
pub mod netns;
pub mod node;
pub mod robot;
mod stats;
#[cfg(test)]
mod testmodel;

pub use dds::{main, run, run_args, Options};
