//! Reconfiguration motions: rest-to-rest, time-optimal, jerk-limited joint motions, computed by
//! Ruckig (the `ruckig` crate, the official Rust binding of its C++ core).
//!
//! At a reconfiguration the robot has stopped on the path at the old branch's joint vector; it
//! moves to the new branch's joint vector and stops there, then resumes tracking. That joint
//! motion always exists (the limits are finite and positive), so no reconfiguration is ever
//! infeasible. [`Motion::rest_to_rest`] asks Ruckig for it: every joint starts and ends at rest
//! (velocity and acceleration 0), stays within its velocity, acceleration and, where the robot has
//! them, jerk limits, and all joints arrive together at the time the slowest joint needs
//! (Ruckig's phase synchronisation: a straight line in joint space where Ruckig can keep the
//! limiting joint's timing for all joints, its time synchronisation otherwise; the duration is
//! the same either way).
//!
//! Its duration is [`rest_to_rest_duration`](crate::motion_time::rest_to_rest_duration), which the planner computes in closed form
//! ([`crate::motion_time`]); both routes give the same number (the tests compare them on random
//! joint vectors and limits, to 1e-9 relative).
//!
//! **Without jerk limits** Ruckig takes an infinite jerk and returns the acceleration-limited
//! (second-order, bang-coast-bang) motion. The acceleration then jumps between 0 and its limit, so
//! the sampled jerk is unbounded there, which is what "no jerk limit" means.

use std::sync::Arc;

use crate::error::{check_finite, Error, Result};
use crate::motion_time::RateLimits;
use crate::robot::Joints;

/// A joint state for [`state_to_state_duration`]: position (rad), velocity (rad/s), acceleration
/// (rad/s^2).
pub type JointState = (Joints, Joints, Joints);

/// Duration (seconds) of the time-optimal jerk-limited motion from joint state `from` to joint
/// state `to` (each position, velocity, acceleration), as Ruckig computes it (time-synchronised).
/// The blend uses it as the lower bound of the time a motion between two moving states needs.
///
/// # Errors
/// [`Error::NonFinite`] for a NaN or infinite value; as [`RateLimits::validate`];
/// [`Error::MotionGenerator`] when Ruckig finds no motion (a state beyond the limits).
///
/// # Complexity
/// One Ruckig calculation: a few microseconds.
///
/// # Example
/// ```
/// use ikpath::trajectory::{RateLimits, rest_to_rest_duration};
/// use ikpath::trajectory::state_to_state_duration;
/// let limits = RateLimits { velocity: [1.0; 6], acceleration: [1.0; 6], jerk: None };
/// let (a, b) = ([0.0; 6], [0.5; 6]);
/// let still = state_to_state_duration(&limits, &(a, [0.0; 6], [0.0; 6]), &(b, [0.0; 6], [0.0; 6])).unwrap();
/// assert!((still - rest_to_rest_duration(&limits, &a, &b)).abs() < 1e-9);
/// // already moving towards the target: faster
/// let moving = state_to_state_duration(&limits, &(a, [0.5; 6], [0.0; 6]), &(b, [0.0; 6], [0.0; 6])).unwrap();
/// assert!(moving < still);
/// ```
pub fn state_to_state_duration(limits: &RateLimits, from: &JointState, to: &JointState) -> Result<f64> {
    for (what, v) in [
        ("state.from.q", &from.0),
        ("state.from.qd", &from.1),
        ("state.from.qdd", &from.2),
        ("state.to.q", &to.0),
        ("state.to.qd", &to.1),
        ("state.to.qdd", &to.2),
    ] {
        check_finite(what, v)?;
    }
    limits.validate()?;
    let mut input = ruckig_input(limits);
    input.current_position = from.0.to_vec();
    input.current_velocity = from.1.to_vec();
    input.current_acceleration = from.2.to_vec();
    input.target_position = to.0.to_vec();
    input.target_velocity = to.1.to_vec();
    input.target_acceleration = to.2.to_vec();
    input.synchronization = ruckig::Synchronization::Time;
    let mut generator = ruckig::Ruckig::new_direct_and_offline(6);
    let mut trajectory = ruckig::Trajectory::new_direct(6);
    let result = generator.calculate(&mut input, &mut trajectory);
    if !matches!(result, ruckig::Result::Working | ruckig::Result::Finished) {
        return Err(Error::MotionGenerator {
            code: result as i32,
            what: format!("from state {from:?} to state {to:?}"),
        });
    }
    Ok(trajectory.get_duration())
}

/// Ruckig's input with the limits filled in (an infinite jerk when the robot has none).
fn ruckig_input(limits: &RateLimits) -> ruckig::InputParameter {
    let mut input = ruckig::InputParameter::new(6);
    input.max_velocity = limits.velocity.to_vec();
    input.max_acceleration = limits.acceleration.to_vec();
    input.max_jerk = match limits.jerk {
        Some(j) => j.to_vec(),
        None => vec![f64::INFINITY; 6],
    };
    input
}

/// Ruckig's computed trajectory. Ruckig's C++ `Trajectory` is plain data once calculated (the
/// per-joint profiles and their durations), and the only method called on it afterwards,
/// `at_time`, is `const` and touches no shared state; the binding marks it neither `Send` nor
/// `Sync` only because cxx marks every opaque C++ type so.
struct RuckigTrajectory(ruckig::Trajectory);

// SAFETY: see the type's docs: after construction the object is only read, through a `const`
// method without interior mutability, and freed once (by the last `Arc`).
unsafe impl Send for RuckigTrajectory {}
// SAFETY: as above: concurrent `at_time` calls only read.
unsafe impl Sync for RuckigTrajectory {}

/// A rest-to-rest, time-optimal, jerk-limited joint motion (Ruckig), queryable at any time.
/// Cheap to clone (the profile is shared).
#[derive(Clone)]
pub struct Motion {
    from: Joints,
    to: Joints,
    duration: f64,
    inner: Option<Arc<RuckigTrajectory>>,
}

impl std::fmt::Debug for Motion {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Motion")
            .field("from", &self.from)
            .field("to", &self.to)
            .field("duration", &self.duration)
            .finish()
    }
}

impl Motion {
    /// The time-optimal motion from rest at `from` to rest at `to` (radians) under `limits`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite joint value; as [`RateLimits::validate`];
    /// [`Error::MotionGenerator`] if Ruckig reports an error (it does not for valid input).
    ///
    /// # Complexity
    /// One Ruckig calculation: a few microseconds.
    ///
    /// # Example
    /// ```
    /// use ikpath::trajectory::{RateLimits, rest_to_rest_duration};
    /// use ikpath::trajectory::Motion;
    /// let limits = RateLimits::of_robot(&ikpath::robot::Robot::akb_irv1()).unwrap();
    /// let (a, b) = ([0.0; 6], [0.5, -0.2, 0.1, 3.0, 0.4, -2.0]);
    /// let m = Motion::rest_to_rest(&limits, &a, &b).unwrap();
    /// assert!((m.duration() - rest_to_rest_duration(&limits, &a, &b)).abs() < 1e-9);
    /// let (q, qd, qdd) = m.state(m.duration());
    /// assert!((q[3] - 3.0).abs() < 1e-9 && qd[3].abs() < 1e-9 && qdd[3].abs() < 1e-9);
    /// ```
    pub fn rest_to_rest(limits: &RateLimits, from: &Joints, to: &Joints) -> Result<Motion> {
        check_finite("reconfiguration.from", from)?;
        check_finite("reconfiguration.to", to)?;
        limits.validate()?;
        if from == to {
            return Ok(Motion {
                from: *from,
                to: *to,
                duration: 0.0,
                inner: None,
            });
        }
        let mut input = ruckig_input(limits);
        input.synchronization = ruckig::Synchronization::Phase;
        input.current_position = from.to_vec();
        input.target_position = to.to_vec();
        let mut generator = ruckig::Ruckig::new_direct_and_offline(6);
        let mut trajectory = ruckig::Trajectory::new_direct(6);
        let result = generator.calculate(&mut input, &mut trajectory);
        if !matches!(result, ruckig::Result::Working | ruckig::Result::Finished) {
            return Err(Error::MotionGenerator {
                code: result as i32,
                what: format!("from {from:?} to {to:?} (rest to rest)"),
            });
        }
        Ok(Motion {
            from: *from,
            to: *to,
            duration: trajectory.get_duration(),
            inner: Some(Arc::new(RuckigTrajectory(trajectory))),
        })
    }

    /// Duration, seconds.
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// Start joint vector, radians.
    pub fn from(&self) -> &Joints {
        &self.from
    }

    /// End joint vector, radians.
    pub fn to(&self) -> &Joints {
        &self.to
    }

    /// Position (rad), velocity (rad/s) and acceleration (rad/s^2) at time `t` seconds from the
    /// motion's start, `t` clamped to `[0, duration]` (at rest outside).
    ///
    /// # Complexity
    /// Constant (Ruckig evaluates the profile's phase polynomials); a few hundred nanoseconds
    /// with the binding's small allocations.
    pub fn state(&self, t: f64) -> (Joints, Joints, Joints) {
        let Some(inner) = &self.inner else {
            return (self.from, [0.0; 6], [0.0; 6]);
        };
        if t.is_nan() || t <= 0.0 {
            return (self.from, [0.0; 6], [0.0; 6]);
        }
        if t >= self.duration {
            return (self.to, [0.0; 6], [0.0; 6]);
        }
        let (p, v, a) = inner.0.at_time(t);
        let arr = |x: Vec<f64>| -> Joints { std::array::from_fn(|i| x.get(i).copied().unwrap_or(0.0)) };
        (arr(p), arr(v), arr(a))
    }
}
