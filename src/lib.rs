#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

// Each item has one path: the modules below are the public surface, their own submodules are
// private behind the re-exports of each module's face. `Error` and `Result` sit at the root.

// `baselines/` sits at the top level of the repository because the user fixed the layout; its
// strategies implement the library's `Strategy` trait, so they compile as a module of the library.
#[path = "../baselines/mod.rs"]
pub mod baselines;
// Without the report (`default-features = false`) only part of these is used.
#[cfg_attr(not(feature = "report"), allow(dead_code, unused_imports))]
pub(crate) mod builtin;
pub mod candidates;
pub mod cell;
#[cfg(feature = "cli")]
pub mod cli;
pub mod collision;
pub mod detour;
mod error;
pub mod execute;
// Only the command line uses all of it (its output checks); the report and the library less.
#[cfg_attr(not(feature = "cli"), allow(dead_code, unused_imports))]
pub(crate) mod fsio;
pub mod geometry;
pub mod kinematics;
mod limits;
mod motion_time;
pub mod moveit;
pub mod path;
pub mod plan;
mod pose;
#[cfg(feature = "report")]
pub mod report;
pub mod robot;
pub mod ros;
pub mod scene;
mod strict;
pub mod survey;
mod timing;
pub mod tol;
mod tool_axis;
pub mod trajectory;
pub mod viewer;

pub use error::{Error, Result};
