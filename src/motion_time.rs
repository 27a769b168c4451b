//! How long joint motions take under the robot's rate limits, in closed form: the rate limits
//! themselves ([`RateLimits`]), the time-optimal rest-to-rest motion of one joint
//! ([`rest_to_rest_time`]) and of all six together ([`rest_to_rest_duration`], [`RestToRest`]), and
//! what a stop on the path adds ([`stop_resume_time`]).
//!
//! These are the durations a planner can afford per graph edge (a fraction of a microsecond, no
//! allocation): the timing model of the time criterion ([`crate::plan::time`]) is made of them, and
//! the trajectory's reconfiguration motions ([`crate::trajectory::reconfigure::Motion`], Ruckig) take
//! exactly [`rest_to_rest_duration`] (the tests compare both routes on random joint vectors and
//! limits, to 1e-9 relative).
//!
//! For one joint moving `d` radians from rest to rest under velocity `v`, acceleration `a` and jerk
//! `j` limits, the time-optimal profile accelerates to a peak velocity `w <= v`, cruises if `w = v`,
//! and decelerates symmetrically:
//!
//! ```text
//!   qd ^      ______________
//!      |     /              \          T(w) = w/a + a/j  (acceleration limit reached)
//!    w |    /                \         T(w) = 2 sqrt(w/j) (not reached); w/a without jerk
//!      |   /                  \        t = |d|/v + T(v)   when |d| >= v T(v)
//!      +--/--------------------\--> t
//!         <T(w)>          <T(w)>
//! ```
//!
//! **Without jerk limits** the closed forms take an infinite jerk (Ruckig's convention): the
//! acceleration-limited, bang-coast-bang motion. **Without velocity or acceleration limits** nothing
//! can be timed: [`RateLimits::of_robot`] refuses the robot with [`Error::MissingRates`] naming the
//! field.

use crate::error::{Error, Result};
use crate::robot::{Joints, Robot};

/// Per-joint rate limits of a motion (magnitudes): velocity rad/s, acceleration rad/s^2 and,
/// optionally, jerk rad/s^3. Plain data with [`RateLimits::validate`].
///
/// # Example
/// ```
/// use ikpath::trajectory::RateLimits;
/// let r = RateLimits::of_robot(&ikpath::robot::Robot::akb_irv1()).unwrap();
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
                return Err(Error::invalid_setting(
                    format!("limits.{what}[{i}]"),
                    values[i],
                    "a rate limit must be finite and > 0",
                ));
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
/// use ikpath::trajectory::rest_to_rest_time;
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
/// [`crate::trajectory::reconfigure::Motion::rest_to_rest`] between the same vectors, which Ruckig computes; this function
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
/// use ikpath::trajectory::{RateLimits, rest_to_rest_duration};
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
/// use ikpath::trajectory::{RateLimits, rest_to_rest_duration, RestToRest};
/// let limits = RateLimits::of_robot(&ikpath::robot::Robot::akb_irv1()).unwrap();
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
/// use ikpath::trajectory::{RateLimits, stop_resume_time};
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
