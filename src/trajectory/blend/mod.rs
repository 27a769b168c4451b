//! Blends: through a reconfiguration without stopping, where that verifies and is faster.
//!
//! Stop-move-resume brakes the old segment to rest at point `at - 1`, makes the rest-to-rest joint
//! motion, and accelerates the new segment from rest at point `at`. A blend instead keeps the tool
//! moving along the path up to point `at - 1`, leaves it there at speed, and joins the new
//! segment at point `at` already moving; the joint motion in between is a window of the conic
//! program of [`window`] (squared jerk plus deviation, under position, velocity,
//! acceleration and jerk limits). The blend is kept only where it verifies on its own samples and
//! beats stop-move-resume by at least [`BlendSettings::min_saving`]; each reconfiguration reports
//! which [`super::Method`] it used.
//!
//! **The window, in time.** Let `A` be the old segment's timed path (duration `T_A`) and `B` the
//! new one's. The window starts at `t_a` in `A`, at or before the last speed maximum of `A` (where
//! `A` starts braking for its end) and in its second half, and ends at `t_b` in `B`, at or after
//! `B`'s first speed maximum and in its first half. On its tracking parts the reference follows the
//! joint path at a path speed that starts (ends) as `A` (`B`) at `t_a` (`t_b`) and changes at a
//! constant rate, so that it reaches point `at - 1` (leaves point `at`) an integer number of
//! steps later (before): no braking to rest. Between, `n` steps of free motion.
//!
//! **The window, as a curve.** The program's samples are the control points of a uniform cubic
//! B-spline with knots every [`BlendSettings::step`] seconds. Such a curve is `C2`, its jerk is
//! constant between knots, and its velocity, acceleration and jerk are bounded by the control
//! points' first, second and third differences over `h`, `h^2`, `h^3` (the convex-hull property of
//! the B-splines of its derivatives): so the program's difference rows bound the continuous
//! curve, not only its knots. A joint state `(q, v, a)` at a knot is three control points
//! (`u_k = q - a h^2/6`, `u_k+-1 = u_k + a h^2/2 +- h v`): pinning three makes the curve pass the
//! knot exactly in that state. The window pins the state of `A` at `t_a` (and of `B` at `t_b`), so
//! it joins both in position, velocity and acceleration; and the states at the departure from
//! point `at - 1` and the arrival at point `at`, so the tool is on the path up to the departure
//! knot and again from the arrival knot, where the curve depends only on tracking and pinned
//! points.
//!
//! **Effort.** The free motion cannot be shorter than the time-optimal motion between the departure
//! and arrival states (Ruckig's state-to-state time, [`super::reconfigure::state_to_state_duration`]):
//! the search starts there and tries at most [`BlendSettings::max_solves`] durations, each no longer
//! than what would still beat stopping; a reconfiguration longer than
//! [`BlendSettings::max_free_steps`] steps is not blended. So no window grows without bound, and
//! none is ever "infeasible": stop-move-resume always remains.

pub mod window;

use serde::{Deserialize, Serialize};

use self::window::problem::{SampleKind, WindowLimits, WindowProblem, WindowSample};
use self::window::{solve_window, WindowSettings};
use super::param::TimedPath;
use super::path::{deviation_at, DeviationBound};
use super::reconfigure::{state_to_state_duration, JointState, Motion};
use super::tool::tool_pose_and_speed;
use crate::error::{Error, Result};
use crate::kinematics::{jacobian, Pose};
use crate::motion_time::RateLimits;
use crate::robot::{JointLimit, Joints, Robot};
use crate::tol;

/// Settings of the blend. Plain data with [`Default`] and [`BlendSettings::validate`].
///
/// # Example
/// ```
/// let mut b = ikpath::trajectory::BlendSettings::default();
/// assert!(b.enabled && b.validate().is_ok());
/// b.step = 0.0;
/// assert!(b.validate().unwrap_err().to_string().contains("blend.step"));
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BlendSettings {
    /// Try blends at all (off: every reconfiguration stops).
    pub enabled: bool,
    /// Knot spacing of the window's B-spline, seconds (`> 0`): the blend's duration is a whole
    /// number of steps.
    pub step: f64,
    /// Most window programs solved per reconfiguration (`>= 1`).
    pub max_solves: usize,
    /// Reconfigurations whose free motion needs more steps than this are not blended (`>= 3`).
    pub max_free_steps: usize,
    /// Most steps of each tracking side of a window (`>= 4`): the window starts at most this many
    /// steps of path speed before the departure point, even when the old segment is still speeding
    /// up there (and likewise after the arrival).
    pub max_track_steps: usize,
    /// A blend is tried, and kept, only when it can save at least this many seconds over stopping
    /// (`>= 0`). The default, one knot step, skips window programs (milliseconds each) for savings
    /// below the blend's own time resolution.
    pub min_saving: f64,
    /// Fraction of the trajectory's deviation bound given to the window's linearised tool cones
    /// (in `(0, 1]`): the references themselves deviate up to the joint path's own deviation, and
    /// the kept blend must verify against the whole bound by true FK.
    pub cone_fraction: f64,
    /// The window program's weights, trust region and solver (its deviation bounds are replaced by
    /// `cone_fraction` of the trajectory's).
    pub window: WindowSettings,
}

impl Default for BlendSettings {
    fn default() -> Self {
        BlendSettings {
            enabled: true,
            step: 0.02,
            max_solves: 3,
            max_free_steps: 400,
            max_track_steps: 50,
            min_saving: 0.02,
            cone_fraction: 0.5,
            window: WindowSettings::default(),
        }
    }
}

impl BlendSettings {
    /// Checks every field.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming the first bad field (`blend.step`, `blend.max_solves`,
    /// `blend.max_free_steps`, `blend.min_saving`, `blend.cone_fraction`, `blend.window.*`).
    pub fn validate(&self) -> Result<()> {
        let bad = |field: &str, value: String, reason: &str| Err(Error::invalid_setting(field, value, reason));
        if !(self.step.is_finite() && self.step > 0.0) {
            return bad(
                "blend.step",
                self.step.to_string(),
                "must be a positive number of seconds",
            );
        }
        if self.max_solves == 0 {
            return bad("blend.max_solves", "0".into(), "must be at least 1");
        }
        // The upper caps keep the window's sample arithmetic (`free + 2 * track` steps) far from
        // overflow and its allocation within the trajectory's own sample cap.
        let cap = crate::tol::MAX_TRAJECTORY_SAMPLES;
        if !(3..=cap).contains(&self.max_free_steps) {
            return bad(
                "blend.max_free_steps",
                self.max_free_steps.to_string(),
                "must be at least 3 and at most tol::MAX_TRAJECTORY_SAMPLES",
            );
        }
        if !(4..=cap).contains(&self.max_track_steps) {
            return bad(
                "blend.max_track_steps",
                self.max_track_steps.to_string(),
                "must be at least 4 and at most tol::MAX_TRAJECTORY_SAMPLES",
            );
        }
        if !(self.min_saving.is_finite() && self.min_saving >= 0.0) {
            return bad(
                "blend.min_saving",
                self.min_saving.to_string(),
                "must be finite and >= 0",
            );
        }
        if !(self.cone_fraction > 0.0 && self.cone_fraction <= 1.0) {
            return bad(
                "blend.cone_fraction",
                self.cone_fraction.to_string(),
                "must be in (0, 1]",
            );
        }
        self.window.validate().map_err(|e| match e {
            Error::InvalidSetting { field, value, reason } => {
                Error::invalid_setting(format!("blend.window.{field}"), value, reason)
            }
            e => e,
        })
    }
}

/// What a blend needs to know about the trajectory around it.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Context<'a> {
    pub robot: &'a Robot,
    pub rates: &'a RateLimits,
    pub position: [JointLimit; 6],
    pub speed: f64,
    pub deviation: &'a DeviationBound,
    pub rate: f64,
}

/// One side's tracking reference: path parameter `s(x) = s0 + v0 x + c x^2` over `x` in
/// `[0, steps h]`, `x` the time since the window's start (old side) or until its end (new side,
/// where `v0` is then the negated speed).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Law {
    s0: f64,
    v0: f64,
    c: f64,
    steps: usize,
}

impl Law {
    fn s(&self, x: f64) -> f64 {
        self.s0 + self.v0 * x + self.c * x * x
    }
    fn sd(&self, x: f64) -> f64 {
        self.v0 + 2.0 * self.c * x
    }
}

/// A kept blend: a cubic B-spline window and where its tracking parts are on the path.
#[derive(Debug, Clone)]
pub struct Blend {
    /// Knot spacing, seconds.
    h: f64,
    /// Control points, radians.
    control: Vec<Joints>,
    /// 0-based tracking segments before and after.
    segment_before: usize,
    /// The old side's reference law (time since the window start).
    old: Law,
    /// The new side's reference law (time until the window end).
    new: Law,
    /// Local time of the old segment where the window starts, seconds.
    pub(crate) before_from: f64,
    /// Local time of the new segment where the window ends, seconds.
    pub(crate) after_until: f64,
    /// Window time of the departure from point `at - 1`, seconds.
    pub(crate) depart: f64,
    /// Window time of the arrival at point `at`, seconds.
    pub(crate) arrive: f64,
    /// Window duration, seconds.
    pub(crate) duration: f64,
    /// Seconds saved against stop-move-resume over the same stretch.
    pub(crate) saved: f64,
}

impl Blend {
    /// Position, velocity, acceleration at window time `tau` (clamped to the window).
    pub(crate) fn state(&self, tau: f64) -> (Joints, Joints, Joints) {
        let (k, u) = self.interval(tau);
        let p = &self.control[k..k + 4];
        let (u2, u3, w) = (u * u, u * u * u, 1.0 - u);
        let b = [
            w * w * w,
            3.0 * u3 - 6.0 * u2 + 4.0,
            -3.0 * u3 + 3.0 * u2 + 3.0 * u + 1.0,
            u3,
        ];
        let d = [-3.0 * w * w, 9.0 * u2 - 12.0 * u, -9.0 * u2 + 6.0 * u + 3.0, 3.0 * u2];
        let dd = [6.0 * w, 18.0 * u - 12.0, -18.0 * u + 6.0, 6.0 * u];
        let h = self.h;
        let comb = |c: &[f64; 4], scale: f64| -> Joints {
            std::array::from_fn(|i| (0..4).map(|m| c[m] * p[m][i]).sum::<f64>() * scale)
        };
        (
            comb(&b, 1.0 / 6.0),
            comb(&d, 1.0 / (6.0 * h)),
            comb(&dd, 1.0 / (6.0 * h * h)),
        )
    }

    /// Jerk on the knot interval containing `tau`, rad/s^3 (constant there).
    fn jerk(&self, tau: f64) -> Joints {
        let (k, _) = self.interval(tau);
        let p = &self.control[k..k + 4];
        let h3 = self.h * self.h * self.h;
        std::array::from_fn(|i| (p[3][i] - 3.0 * p[2][i] + 3.0 * p[1][i] - p[0][i]) / h3)
    }

    /// The knot interval of `tau` (its first control point) and the fraction into it.
    fn interval(&self, tau: f64) -> (usize, f64) {
        let x = (tau.clamp(0.0, self.duration) / self.h).max(0.0);
        let last = self.control.len() - 4;
        let k = (x.floor() as usize).min(last);
        (k, (x - k as f64).clamp(0.0, 1.0))
    }

    /// Where the tool should be at window time `tau`: (0-based segment, path parameter), `None`
    /// during the free motion.
    pub(crate) fn locate(&self, tau: f64) -> Option<(usize, f64)> {
        if tau <= self.depart {
            Some((self.segment_before, self.old.s(tau)))
        } else if tau >= self.arrive {
            Some((self.segment_before + 1, self.new.s(self.duration - tau)))
        } else {
            None
        }
    }
}

/// The three control points that make the curve pass a knot in state `(q, v, a)` (see the module
/// docs).
fn pins(state: &JointState, h: f64) -> [Joints; 3] {
    let (q, v, a) = state;
    let mid: Joints = std::array::from_fn(|i| q[i] - a[i] * h * h / 6.0);
    [
        std::array::from_fn(|i| mid[i] + a[i] * h * h / 2.0 - h * v[i]),
        mid,
        std::array::from_fn(|i| mid[i] + a[i] * h * h / 2.0 + h * v[i]),
    ]
}

/// The joint state on a timed path's geometric path at parameter `s`, path speed `sd` and path
/// acceleration `sdd`.
fn path_state(timed: &TimedPath, s: f64, sd: f64, sdd: f64) -> JointState {
    let p = timed.path().eval(s);
    (
        p.q,
        std::array::from_fn(|i| p.dq[i] * sd),
        std::array::from_fn(|i| p.dq[i] * sdd + p.ddq[i] * sd * sd),
    )
}

/// The latest time in the second half of `timed` at or before its last path-speed maximum (or
/// `max_steps` steps of `h` before its end, if that comes first) from which at least `min_steps`
/// steps remain at the speed there, with its `(s, sdot)`; `None` when there is none. `reverse`
/// looks from the start instead (the first maximum, the first half, the steps before it).
fn window_edge(
    timed: &TimedPath,
    h: f64,
    min_steps: usize,
    max_steps: usize,
    reverse: bool,
) -> Option<(f64, f64, f64)> {
    let total = timed.duration();
    let s_end = timed.path().s_end();
    let local = |t: f64| if reverse { t } else { total - t };
    let at = |x: f64| {
        let (s, sd, _, _) = timed.path_state(local(x));
        (s, sd)
    };
    let remaining = |x: f64| {
        let (s, _) = at(x);
        if reverse {
            s
        } else {
            s_end - s
        }
    };
    // walk from the end (start) while the path speed still rises: the braking (accelerating) part
    let mut x = 0.0;
    let reach = (total / 2.0).min(max_steps as f64 * h);
    while x + h <= reach && at(x + h).1 > at(x).1 * (1.0 + 1e-6) {
        x += h;
    }
    // then further in until enough path remains for `min_steps` steps
    loop {
        let (s, sd) = at(x);
        if sd > 0.0 && remaining(x) >= min_steps as f64 * h * sd {
            return Some((local(x), s, sd));
        }
        x += h;
        if x > total / 2.0 {
            return None;
        }
    }
}

/// Tries to blend the reconfiguration `j` (0-based) between timed segments `a` and `b` (whose
/// path poses are `poses_a`, `poses_b`), against its stop-move-resume `stop`. `Ok(None)` when no
/// blend verifies and beats stopping within the effort caps.
///
/// # Errors
/// Only for malformed data (a NaN state from a piece, a window program that cannot be assembled).
#[allow(clippy::too_many_arguments)]
pub(crate) fn try_blend(
    cx: &Context<'_>,
    settings: &BlendSettings,
    j: usize,
    a: &TimedPath,
    poses_a: &[Pose],
    b: &TimedPath,
    poses_b: &[Pose],
    stop: &Motion,
) -> Result<Option<Blend>> {
    let h = settings.step;
    const MIN_STEPS: usize = 4;
    let (Some((t_a, s_a, sd_a)), Some((t_b, s_b, sd_b))) = (
        window_edge(a, h, MIN_STEPS, settings.max_track_steps, false),
        window_edge(b, h, MIN_STEPS, settings.max_track_steps, true),
    ) else {
        return Ok(None);
    };
    // Old side: s = s_a + sd_a x + c x^2 reaches s_end after `d` steps.
    let s_end = a.path().s_end();
    // Rounded up, so that the law only slows down (`c <= 0`): the segment may be at a speed limit.
    let d = (((s_end - s_a) / (sd_a * h) - 1e-9).ceil() as usize).max(MIN_STEPS);
    let xd = d as f64 * h;
    let old = Law {
        s0: s_a,
        v0: sd_a,
        c: (s_end - s_a - sd_a * xd) / (xd * xd),
        steps: d,
    };
    // New side, in time until the window's end: s = s_b - sd_b y + c y^2 is 0 after `e` steps.
    let e = ((s_b / (sd_b * h) - 1e-9).ceil() as usize).max(MIN_STEPS);
    let ye = e as f64 * h;
    let new = Law {
        s0: s_b,
        v0: -sd_b,
        c: (sd_b * ye - s_b) / (ye * ye),
        steps: e,
    };
    let (sd_dep, sd_arr) = (old.sd(xd), -new.sd(ye));
    if !(sd_dep > 0.0 && sd_arr > 0.0) {
        return Ok(None);
    }
    let start = a.state(t_a);
    let end = b.state(t_b);
    let departure = path_state(a, s_end, sd_dep, 2.0 * old.c);
    let arrival = path_state(b, 0.0, sd_arr, 2.0 * new.c);
    let Ok(free_min) = state_to_state_duration(cx.rates, &departure, &arrival) else {
        return Ok(None);
    };
    let stop_time = (a.duration() - t_a) + stop.duration() + t_b;
    let n0 = ((free_min / h - 1e-9).ceil() as usize).max(3);
    // the longest free motion that still saves `min_saving`
    let budget = stop_time - settings.min_saving - (d + e) as f64 * h;
    if budget < n0 as f64 * h || n0 > settings.max_free_steps {
        return Ok(None);
    }
    let n_max = ((budget / h).floor() as usize).min(settings.max_free_steps);
    let delta = (n0 / 20).max(1);
    let mut tries: Vec<usize> = [0, 1, 3, 7, 15]
        .iter()
        .map(|k| n0 + k * delta)
        .filter(|&n| n <= n_max)
        .collect();
    tries.truncate(settings.max_solves);

    let mut window = settings.window.clone();
    window.max_position_deviation = settings.cone_fraction * cx.deviation.position;
    window.max_orientation_deviation = settings.cone_fraction * cx.deviation.orientation;
    let limits = WindowLimits {
        position: cx.position,
        velocity: Some(cx.rates.velocity),
        acceleration: Some(cx.rates.acceleration),
        jerk: cx.rates.jerk,
    };
    let fixed = |q: Joints| WindowSample {
        reference: q,
        kind: SampleKind::Fixed,
    };
    let tracking = |timed: &TimedPath, s: f64| -> Result<WindowSample> {
        let q = timed.path().eval(s).q;
        Ok(WindowSample {
            reference: q,
            kind: SampleKind::Tracking {
                jacobian: jacobian(cx.robot, &q)?,
            },
        })
    };
    for n in tries {
        // Control points: start pins (knot 1), old tracking, departure pins (knot d + 1), free,
        // arrival pins (knot d + n + 1), new tracking, end pins (knot d + n + e + 1).
        let mut samples: Vec<WindowSample> = pins(&(start.q, start.qd, start.qdd), h).map(fixed).to_vec();
        for k in 3..d {
            samples.push(tracking(a, old.s((k - 1) as f64 * h))?);
        }
        samples.extend(pins(&departure, h).map(fixed));
        let free = WindowSample {
            reference: departure.0,
            kind: SampleKind::Free,
        };
        samples.extend(std::iter::repeat(free).take(n - 3));
        samples.extend(pins(&arrival, h).map(fixed));
        for k in 3..e {
            // the k-th control point after the arrival's first pin sits at window time
            // (d + n + k - 1) h: (e - k + 1) h before the end
            samples.push(tracking(b, new.s((e - k + 1) as f64 * h))?);
        }
        samples.extend(pins(&(end.q, end.qd, end.qdd), h).map(fixed));
        let problem = WindowProblem { h, samples, limits };
        let solution = solve_window(&problem, &window)?;
        let Some(control) = solution.joints.filter(|_| solution.status.is_solved()) else {
            continue;
        };
        let duration = (d + n + e) as f64 * h;
        let blend = Blend {
            h,
            control,
            segment_before: j,
            old,
            new,
            before_from: t_a,
            after_until: t_b,
            depart: xd,
            arrive: xd + n as f64 * h,
            duration,
            saved: stop_time - duration,
        };
        if verifies(cx, &blend, a, poses_a, b, poses_b)? {
            return Ok(Some(blend));
        }
    }
    Ok(None)
}

/// Whether a blend holds every limit (sampled at twice the output rate and at every knot; jerk on
/// every knot interval), the speed cap and the deviation bound on its tracking parts.
fn verifies(
    cx: &Context<'_>,
    blend: &Blend,
    a: &TimedPath,
    poses_a: &[Pose],
    b: &TimedPath,
    poses_b: &[Pose],
) -> Result<bool> {
    let slack = 1.0 + tol::TRAJECTORY_RATE_SLACK;
    let r = cx.rates;
    let step = (0.5 / cx.rate).min(blend.h);
    let count = (blend.duration / step).ceil() as usize;
    let times = (0..=count).map(|k| (k as f64 * step).min(blend.duration));
    let knots = (0..=blend.control.len() - 3).map(|k| (k as f64 * blend.h).min(blend.duration));
    for tau in times.chain(knots) {
        let (q, qd, qdd) = blend.state(tau);
        let jerk = blend.jerk(tau);
        for i in 0..6 {
            let l = &cx.position[i];
            if qd[i].abs() > r.velocity[i] * slack
                || qdd[i].abs() > r.acceleration[i] * slack
                || r.jerk.is_some_and(|jl| jerk[i].abs() > jl[i] * slack)
                || q[i] < l.min - tol::TRAJECTORY_POSITION_SLACK
                || q[i] > l.max + tol::TRAJECTORY_POSITION_SLACK
            {
                return Ok(false);
            }
        }
        let Some((segment, s)) = blend.locate(tau) else {
            continue;
        };
        let (timed, poses) = if segment == blend.segment_before {
            (a, poses_a)
        } else {
            (b, poses_b)
        };
        let (pose, speed) = tool_pose_and_speed(cx.robot, &q, &qd)?;
        let (dp, dr) = deviation_at(poses, timed.path().waypoint_s(), s, &pose);
        if dp > cx.deviation.position || dr > cx.deviation.orientation || speed > cx.speed * slack {
            return Ok(false);
        }
    }
    Ok(true)
}
