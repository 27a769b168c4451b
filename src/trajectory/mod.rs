//! Trajectories a controller can run: the plan's joint vectors, timed.
//!
//! The pipeline, one way: a plan's tracking segments (maximal runs of path points on one branch
//! with no reconfiguration) -> a geometric joint path per segment ([`path::JointPath`]: a C2 spline
//! through the segment's joint vectors, refined by IK until the tool stays within the deviation
//! bound of the Cartesian path) -> its time-optimal parameterisation from rest to rest under joint
//! velocity, acceleration and jerk limits and a tool-speed cap ([`param::parameterize`]) -> the
//! pieces chained with the rest-to-rest reconfiguration motions between segments.

pub mod param;
pub mod path;
