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
//! [`rest_to_rest_duration`] gives that duration without building the motion, in closed form: a
//! cost a planner can afford per graph edge. Both routes give the same number (the tests compare
//! them on random joint vectors and limits, to 1e-9 relative).
//!
//! **Without jerk limits** Ruckig takes an infinite jerk and returns the acceleration-limited
//! (second-order, bang-coast-bang) motion; the closed form does the same. The acceleration then
//! jumps between 0 and its limit, so the sampled jerk is unbounded there, which is what "no jerk
//! limit" means. **Without velocity or acceleration limits** nothing can be timed:
//! [`RateLimits::of_robot`] refuses the robot with [`Error::MissingRates`] naming the field.

use std::sync::Arc;

use crate::error::{check_finite, Error, Result};
use crate::robot::{Joints, Robot};

/// Per-joint rate limits of a motion (magnitudes): velocity rad/s, acceleration rad/s^2 and,
/// optionally, jerk rad/s^3. Plain data with [`RateLimits::validate`].
///
/// # Example
/// ```
/// use ikpath::trajectory::RateLimits;
/// let r = RateLimits::of_robot(&ikpath::Robot::akb_irv1()).unwrap();
/// assert!(r.jerk.is_some() && r.validate().is_ok());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RateLimits {
    /// Velocity limits, rad/s, `> 0`.
    pub velocity: Joints,
    /// Acceleration limits, rad/s^2, `> 0`.
    pub acceleration: Joints,
    /// Jerk limits, rad/s^3, `> 0`; `None`: acceleration-limited motions.
    pub jerk: Option<Joints>,
}

impl RateLimits {
    /// The robot's rates.
    ///
    /// # Errors
    /// [`Error::MissingRates`] naming `max_velocity` or `max_acceleration` when the robot has no
    /// such limits (jerk limits are optional).
    ///
    /// # Example
    /// ```
    /// use ikpath::{robot::Robot, trajectory::RateLimits};
    /// let akb = Robot::akb_irv1();
    /// let bare = Robot::new("bare", "test", *akb.dh().unwrap(), *akb.limits(), Default::default()).unwrap();
    /// let e = RateLimits::of_robot(&bare).unwrap_err().to_string();
    /// assert!(e.contains("max_velocity"), "{e}");
    /// ```
    pub fn of_robot(robot: &Robot) -> Result<RateLimits> {
        let missing = |field| Error::MissingRates {
            robot: robot.name().to_string(),
            field,
        };
        let velocity = *robot.max_velocity().ok_or_else(|| missing("max_velocity"))?;
        let acceleration = *robot.max_acceleration().ok_or_else(|| missing("max_acceleration"))?;
        let limits = RateLimits {
            velocity,
            acceleration,
            jerk: robot.max_jerk().copied(),
        };
        limits.validate()?;
        Ok(limits)
    }

    /// Checks every limit is finite and positive.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming the first bad entry (`limits.velocity[i]`, ...).
    ///
    /// # Example
    /// ```
    /// use ikpath::trajectory::RateLimits;
    /// let bad = RateLimits { velocity: [1.0; 6], acceleration: [0.0; 6], jerk: None };
    /// assert!(bad.validate().unwrap_err().to_string().contains("limits.acceleration[0]"));
    /// ```
    pub fn validate(&self) -> Result<()> {
        let mut fields = vec![("velocity", &self.velocity), ("acceleration", &self.acceleration)];
        if let Some(j) = &self.jerk {
            fields.push(("jerk", j));
        }
        for (what, values) in fields {
            if let Some(i) = (0..6).find(|&i| !(values[i].is_finite() && values[i] > 0.0)) {
                return Err(Error::InvalidSetting {
                    field: format!("limits.{what}[{i}]"),
                    value: values[i].to_string(),
                    reason: "a rate limit must be finite and > 0".into(),
                });
            }
        }
        Ok(())
    }
}

/// Shortest time (seconds) in which one joint moves `distance` (radians, any sign) from rest to
/// rest under velocity `v`, acceleration `a` and, when given, jerk `j` limits (all `> 0`).
///
/// The time-optimal profile accelerates to a peak velocity `w <= v`, cruises if `w = v`, and
/// decelerates symmetrically. Reaching velocity `w` from rest takes `T(w) = w/a + a/j` when the
/// acceleration limit is reached (`w >= a^2/j`), `T(w) = 2 sqrt(w/j)` otherwise, and covers
/// `w T(w) / 2`. So:
/// - `|d| >= v T(v)`: the velocity limit is reached, `t = |d|/v + T(v)`;
/// - else the peak `w` solves `|d| = w T(w)`: with the acceleration limit reached
///   (`|d| >= 2 a^3/j^2`), `t = a/j + sqrt((a/j)^2 + 4|d|/a)`; without, `t = 4 (|d| / (2j))^(1/3)`.
///
/// Without a jerk limit (`j = None`, Ruckig's infinite jerk): `T(w) = w/a`, so `t = |d|/v + v/a`
/// when `|d| >= v^2/a`, `t = 2 sqrt(|d|/a)` otherwise.
///
/// # Complexity
/// Constant: a division or two and one square or cube root; no allocation.
///
/// # Example
/// ```
/// use ikpath::trajectory::reconfigure::rest_to_rest_time;
/// // acceleration-limited: 1 rad at 1 rad/s^2 without reaching v = 10 rad/s takes 2 s
/// assert!((rest_to_rest_time(1.0, 10.0, 1.0, None) - 2.0).abs() < 1e-12);
/// // a jerk limit only adds time
/// assert!(rest_to_rest_time(1.0, 10.0, 1.0, Some(5.0)) > 2.0);
/// assert_eq!(rest_to_rest_time(0.0, 1.0, 1.0, Some(1.0)), 0.0);
/// ```
pub fn rest_to_rest_time(distance: f64, v: f64, a: f64, j: Option<f64>) -> f64 {
    JointTimer::new(v, a, j).time(distance)
}

/// Duration (seconds) of the rest-to-rest, time-optimal, jerk-limited motion between two joint
/// vectors: the slowest joint's [`rest_to_rest_time`] (every other joint can take longer, so the
/// synchronised motion takes exactly that long). Equal to the duration of
/// [`Motion::rest_to_rest`] between the same vectors, which Ruckig computes; this function
/// computes it in closed form, meant as an edge cost evaluated millions of times.
///
/// Joint differences are taken as given (`to - from`): unwrap joints without position limits
/// before calling if the short way round is meant.
///
/// # Complexity
/// Constant: six closed forms, a fraction of a microsecond (`benches/smooth.rs` times it beside Ruckig's
/// own calculation of the same motion, which takes microseconds); no allocation, no FFI. Limits are
/// not validated here (call [`RateLimits::validate`] once). [`RestToRest`] keeps the per-joint
/// constants for repeated calls under one set of limits.
///
/// # Example
/// ```
/// use ikpath::trajectory::{rest_to_rest_duration, RateLimits};
/// let limits = RateLimits { velocity: [1.0; 6], acceleration: [1.0; 6], jerk: None };
/// let mut to = [0.0; 6];
/// to[2] = 1.0; // 1 rad at 1 rad/s^2, never reaching 1 rad/s: 2 s
/// assert!((rest_to_rest_duration(&limits, &[0.0; 6], &to) - 2.0).abs() < 1e-12);
/// ```
pub fn rest_to_rest_duration(limits: &RateLimits, from: &Joints, to: &Joints) -> f64 {
    RestToRest::new(limits).duration(from, to)
}

/// [`rest_to_rest_duration`] with the per-joint constants of the limits computed once, for callers
/// that evaluate it many times under the same limits (a planner's edge cost).
///
/// # Example
/// ```
/// use ikpath::trajectory::{reconfigure::RestToRest, rest_to_rest_duration, RateLimits};
/// let limits = RateLimits::of_robot(&ikpath::Robot::akb_irv1()).unwrap();
/// let timer = RestToRest::new(&limits);
/// let (a, b) = ([0.0; 6], [0.4, -1.0, 0.2, 3.0, 0.001, -2.5]);
/// assert_eq!(timer.duration(&a, &b), rest_to_rest_duration(&limits, &a, &b));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RestToRest {
    joints: [JointTimer; 6],
}

/// One joint's constants of [`rest_to_rest_time`].
#[derive(Debug, Clone, Copy, PartialEq)]
struct JointTimer {
    v: f64,
    a: f64,
    j: Option<f64>,
    /// Time to reach `v` from rest.
    t_v: f64,
    /// Shortest distance at which the velocity limit is reached (`v t_v`).
    d_cruise: f64,
    /// Shortest distance at which the acceleration limit is reached (`2 a^3 / j^2`).
    d_accel: f64,
}

impl JointTimer {
    fn new(v: f64, a: f64, j: Option<f64>) -> JointTimer {
        let t_v = match j {
            None => v / a,
            Some(j) if v * j >= a * a => v / a + a / j,
            Some(j) => 2.0 * (v / j).sqrt(),
        };
        JointTimer {
            v,
            a,
            j,
            t_v,
            d_cruise: v * t_v,
            d_accel: j.map_or(0.0, |j| 2.0 * a * a * a / (j * j)),
        }
    }

    /// The formulas of [`rest_to_rest_time`].
    fn time(&self, distance: f64) -> f64 {
        let d = distance.abs();
        if d == 0.0 {
            0.0
        } else if d >= self.d_cruise {
            d / self.v + self.t_v
        } else {
            match self.j {
                None => 2.0 * (d / self.a).sqrt(),
                Some(j) if d >= self.d_accel => {
                    let r = self.a / j;
                    r + (r * r + 4.0 * d / self.a).sqrt()
                }
                Some(j) => 4.0 * (d / (2.0 * j)).cbrt(),
            }
        }
    }
}

impl RestToRest {
    /// The constants of `limits` (not validated: see [`RateLimits::validate`]).
    pub fn new(limits: &RateLimits) -> RestToRest {
        RestToRest {
            joints: std::array::from_fn(|i| {
                JointTimer::new(limits.velocity[i], limits.acceleration[i], limits.jerk.map(|j| j[i]))
            }),
        }
    }

    /// As [`rest_to_rest_duration`] (the same formulas: equal bit for bit).
    ///
    /// # Complexity
    /// Constant: per joint a comparison and a division in the usual case (a move long enough to
    /// reach the velocity limit), a square or cube root for short moves; no allocation.
    pub fn duration(&self, from: &Joints, to: &Joints) -> f64 {
        self.joints
            .iter()
            .enumerate()
            .map(|(i, c)| c.time(to[i] - from[i]))
            .fold(0.0, f64::max)
    }
}

/// Seconds a stop on the path adds: braking to rest from the joint velocity `qd` (rad/s) along the
/// path and accelerating back to it afterwards, beyond crossing the same stretch at constant
/// velocity. With [`rest_to_rest_duration`] it models what a stop-move-resume reconfiguration
/// costs over tracking on at full speed: arriving at `from` with joint velocity `qd_old` and
/// leaving `to` with `qd_new`, it adds `stop_resume_time(qd_old) / 2 + rest_to_rest_duration(from,
/// to) + stop_resume_time(qd_new) / 2` seconds (braking, the joint motion, accelerating).
///
/// For one joint braking from `|w|` with the fastest profile of [`rest_to_rest_time`] (a jerk
/// ramp, constant deceleration where the acceleration limit is reached, a jerk ramp back), the
/// braking takes `T(w)` (`w/a + a/j`, or `2 sqrt(w/j)` when the acceleration limit is not reached;
/// `w/a` without jerk) and covers `w T(w) / 2`, which at constant velocity takes `T(w) / 2`: it
/// adds `T(w) / 2`; accelerating back adds as much. On a joint path whose tangent is constant
/// over the braking distance (a straight joint path, or a short enough stop), all joints scale
/// together and the slowest joint sets `T`, so the result is `max_i T_i(|qd_i|)`: exact there, and
/// a model elsewhere (curvature changes the joint velocities during the stop). Half of it is the
/// cost of a stop at one end (the braking before a reconfiguration, or the start from rest after).
///
/// # Complexity
/// Constant: per joint a division or a square root; no allocation. Limits are not validated
/// here (call [`RateLimits::validate`] once).
///
/// # Example
/// ```
/// use ikpath::trajectory::{reconfigure::stop_resume_time, RateLimits};
/// let limits = RateLimits { velocity: [1.0; 6], acceleration: [2.0; 6], jerk: None };
/// let mut qd = [0.0; 6];
/// qd[1] = 0.5; // braking from 0.5 rad/s at 2 rad/s^2 takes 0.25 s and adds 0.125 s; twice that
/// assert!((stop_resume_time(&limits, &qd) - 0.25).abs() < 1e-12);
/// assert_eq!(stop_resume_time(&limits, &[0.0; 6]), 0.0);
/// ```
pub fn stop_resume_time(limits: &RateLimits, qd: &Joints) -> f64 {
    (0..6)
        .map(|i| {
            let w = qd[i].abs();
            let a = limits.acceleration[i];
            match limits.jerk.map(|j| j[i]) {
                None => w / a,
                Some(j) if w * j >= a * a => w / a + a / j,
                Some(j) => 2.0 * (w / j).sqrt(),
            }
        })
        .fold(0.0, f64::max)
}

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
/// use ikpath::trajectory::{reconfigure::state_to_state_duration, rest_to_rest_duration, RateLimits};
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
    /// use ikpath::trajectory::{reconfigure::Motion, rest_to_rest_duration, RateLimits};
    /// let limits = RateLimits::of_robot(&ikpath::Robot::akb_irv1()).unwrap();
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
