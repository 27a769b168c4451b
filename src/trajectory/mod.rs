//! Timed joint trajectories of a plan (placeholder, being written).

pub mod reconfigure;

pub use reconfigure::{rest_to_rest_duration, RateLimits};
