//! Trajectories a controller can run: the plan's joint vectors, timed.
//!
//! The pipeline, one way: a plan's tracking segments (maximal runs of path points on one branch
//! with no reconfiguration) -> a geometric joint path per segment ([`path::JointPath`]) -> its
//! time-optimal parameterisation from rest to rest ([`param::parameterize`]) -> the pieces chained
//! with the rest-to-rest reconfiguration motions between segments ([`reconfigure`]).

pub mod param;
pub mod path;
pub mod reconfigure;

pub use reconfigure::{rest_to_rest_duration, RateLimits};
