//! Time-optimal parameterisation of a tracking segment, from rest to rest.
//!
//! Given a [`JointPath`] `q(s)`, find `s(t)`, `s(0) = 0`, `s(T) = s_end`, with `sdot = 0` at both ends
//! (and `sddot = 0` there when jerk is limited), minimising `T` subject to, for every joint `j` and
//! every `t`:
//!
//! ```text
//! |q'_j sdot| <= v_j,   |q'_j sddot + q''_j sdot^2| <= a_j,   |q'_j sdddot + 3 q''_j sdot sddot + q'''_j sdot^3| <= j_j,
//! |J_p(q) q'| sdot <= v_tool
//! ```
//!
//! (`'` is `d/ds`, `J_p` the linear rows of the geometric Jacobian).
//!
//! # Method
//!
//! **Velocity, acceleration, tool speed: TOPP-RA** (Pham and Pham, IEEE T-RO 2018; `topp`). With
//! `x = sdot^2` and `u = sddot` every limit above except jerk is linear in `(x, u)` at a given `s`,
//! so on a grid in `s` the problem is a chain of two-variable stages: a backward pass computes each
//! grid point's controllable set `[0, hi_i]` (the speeds from which rest at the end stays
//! reachable), a greedy forward pass from rest takes the largest admissible `u` at each stage. Each
//! stage's one-dimensional problem is solved exactly in closed form (the largest root of a concave
//! piecewise-linear function), not by an LP solver. Chosen over the convex formulation of
//! Verscheure et al. (IEEE TAC 2009, an SOCP over the same variables) because it is `O(N)` with a
//! small constant and needs no iterative solver: about 0.6 ms for a 1000-point segment here, 0.9-1.3
//! ms with the tool-speed cap (`benches/timing.rs`), against about 17 ms for the `toppra` package
//! on the same segment and grid; the SOCP would cost an interior-point solve of several thousand variables.
//!
//! **Jerk: a second reachability pass over `(sdot^2, sddot)`** (`jerk`). Jerk is not linear in
//! `(x, u)`, so the state becomes `z = (x, u)` with the control `v = d sddot / ds` constant per
//! interval; the jerk bound `|P| sqrt(x) <= J` is replaced by a linear bound about a reference
//! profile (first the velocity + acceleration optimum, then the previous pass) that implies it for
//! every `x`, so every pass is feasible; controllable sets are convex polygons, built by eliminating
//! `v` and simplified only by shrinking them (inner approximations stay controllable). The ends are
//! pieces of constant `sdddot` from rest with zero acceleration. This replaces a clarabel pass over
//! timed samples: it keeps the `O(N)` structure, and its result is a continuous `s(t)` rather than
//! samples. It is not proved time-optimal (the linearised bound is conservative away from the
//! reference and the polygons are inner approximations); the tests compare it with closed-form
//! S-curves.
//!
//! **Continuous time** (`check`). Between grid points the path is a cubic and the profile a
//! polynomial, so every constraint is a polynomial in the interval's local parameter, and its
//! Bernstein coefficients bound it: velocity, acceleration and jerk are bounded rigorously
//! everywhere, not only at grid points (the tool speed through the quadratic interpolant of
//! `|J_p q'|^2`, with the grid refined until that interpolant is within
//! [`tol::TOOL_INTERPOLATION`], far inside the margin). Where a bound exceeds a limit, the stage is
//! re-solved with that interval's limits tightened (at most [`ParamSettings::max_tightenings`]
//! times), then the profile is slowed down uniformly; [`ParamStatus`] says which happened. Every
//! grid problem is solved with the limits times `1 - margin` ([`tol::PARAM_MARGIN`]).
//!
//! # What is proved and what is tested
//!
//! - Feasibility: every returned profile satisfies every limit in continuous time, by the check
//!   above (the tool speed to third order in the grid step); `tests/trajectory_param.rs` checks it
//!   independently on dense samplings (2 kHz) and on finite differences of the positions at 250 Hz,
//!   on seeded random segments and on segments of Experiments 1-4, with the tool speed from the
//!   Jacobian and the tool's deviation from the Cartesian path by FK.
//! - Rest at both ends (zero acceleration too with jerk limits): by construction, and tested.
//! - Optimality, velocity + acceleration (+ tool speed): TOPP-RA's greedy profile is optimal for the
//!   grid problem (the paper's Theorem 2) when the grid is fine against the path's curvature (see
//!   `topp`: on grids of tens of intervals over a curved path it need not be); the grid problem is slower than the continuous optimum
//!   by about `C / N` on `N` intervals. Tested against an independent slow reference (numerical
//!   integration of the maximum acceleration and deceleration curves on a dense grid, the maximum
//!   velocity curve by bisection, written in the test support): within 1 % of it (0.51 % at worst
//!   over 300 seeded short segments with the default grid; 0.01-0.19 % on the Experiment segments)
//!   and never faster than it beyond its own discretisation error, which would mean a broken limit.
//!   Against closed forms (one joint: trapezoid, bang-bang) within 0.2 %.
//! - Jerk: within 1 % of the closed-form S-curves of one joint (tested), no proof beyond that.
//!
//! # Complexity
//!
//! `N` grid intervals (about `max(knot intervals, min_grid_intervals)`): velocity + acceleration +
//! tool speed `O(N)` time and memory per solve (`6` joints, a fixed number of constraint lines per
//! stage), plus one FK per grid point and midpoint for the tool speed; the continuous-time check
//! `O(N)`; each tightening re-solves once. The jerk stage is `O(N V B)` per pass, `V <=`
//! [`tol::JERK_MAX_VERTICES`] polygon vertices and `B` about 40 bounds per stage, times
//! [`ParamSettings::jerk_iterations`]: about 9.5-10.5 ms for a 1000-point segment here.

mod check;
mod eliminate;
mod grid;
mod jerk;
mod polygon;
mod profile;
mod settings;
mod solve;
mod topp;

use crate::error::Result;
use crate::robot::{Joints, Robot};

pub use super::path::JointPath;
use profile::Profile;
use settings::tool_velocity;
pub use settings::{LimitRatios, ParamSettings, ParamStatus, State, TrackingLimits};

/// A timed tracking segment, rest to rest: `s(t)` over a [`JointPath`].
#[derive(Debug, Clone)]
pub struct TimedPath {
    path: JointPath,
    robot: Robot,
    profile: Profile,
    status: ParamStatus,
    ratios: LimitRatios,
}

impl TimedPath {
    /// Duration, seconds (0 for a single point).
    pub fn duration(&self) -> f64 {
        self.profile.duration()
    }

    /// The joint state at time `t` (seconds), `t` clamped to `[0, duration]`.
    ///
    /// # Complexity
    /// `O(log n)`.
    pub fn state(&self, t: f64) -> State {
        let (s, sd, sdd, _) = self.profile.at(t);
        let p = self.path.eval(s);
        State {
            q: p.q,
            qd: std::array::from_fn(|j| p.dq[j] * sd),
            qdd: std::array::from_fn(|j| p.dq[j] * sdd + p.ddq[j] * sd * sd),
        }
    }

    /// The joint jerk at time `t` (rad/s^3, `t` clamped); at a knot of the path or a break of the
    /// profile, the value just after it.
    pub fn jerk(&self, t: f64) -> Joints {
        let (s, sd, sdd, sddd) = self.profile.at(t);
        let p = self.path.eval(s);
        std::array::from_fn(|j| p.dq[j] * sddd + 3.0 * p.ddq[j] * sd * sdd + p.dddq[j] * sd * sd * sd)
    }

    /// The path parameter and its first three time derivatives at `t`: `(s, sdot, sddot, sdddot)`.
    pub fn path_state(&self, t: f64) -> (f64, f64, f64, f64) {
        self.profile.at(t)
    }

    /// The time at which each input waypoint of the joint path is passed, seconds (non-decreasing;
    /// repeated waypoints share one time).
    pub fn waypoint_times(&self) -> Vec<f64> {
        self.path
            .waypoint_s()
            .iter()
            .map(|&s| self.profile.time_at(s))
            .collect()
    }

    /// The tool point's speed at `t`, m/s: `|J_p(q) qd|` from the Jacobian.
    pub fn tool_speed(&self, t: f64) -> f64 {
        let st = self.state(t);
        tool_velocity(&self.robot, &st.q, &st.qd).norm()
    }

    /// How the parameterisation ended.
    pub fn status(&self) -> ParamStatus {
        self.status
    }

    /// The limit ratios the parameterisation's own continuous-time check certified.
    pub fn ratios(&self) -> &LimitRatios {
        &self.ratios
    }

    /// The joint path this profile times.
    pub fn path(&self) -> &JointPath {
        &self.path
    }
}

/// Time-optimal parameterisation of `path` under `limits`, from rest to rest.
///
/// # Errors
/// [`Error::InvalidSetting`] for bad `limits` or `settings` (naming the field). An infeasible
/// problem does not exist here: standing still satisfies every limit, so a slower profile always does.
///
/// # Example
/// ```
/// use ikpath::{robot::Robot, kinematics::fk};
/// use ikpath::trajectory::{JointPath, parameterize, TrackingLimits};
/// let robot = Robot::akb_irv1();
/// let joints = [[0.0, 0.1, -0.2, 0.3, 0.5, 0.0], [0.3, 0.1, -0.2, 0.3, 0.5, 0.0]];
/// let poses: Vec<_> = joints.iter().map(|q| fk(&robot, q).unwrap()).collect();
/// let path = JointPath::through(&robot, &poses, &joints, &Default::default()).unwrap();
/// let limits = TrackingLimits::from_robot(&robot, None).unwrap();
/// let timed = parameterize(&robot, &path, &limits, &Default::default()).unwrap();
/// let end = timed.state(timed.duration());
/// assert!((end.q[0] - 0.3).abs() < 1e-9 && end.qd[0].abs() < 1e-12);
/// ```
pub fn parameterize(
    robot: &Robot,
    path: &JointPath,
    limits: &TrackingLimits,
    settings: &ParamSettings,
) -> Result<TimedPath> {
    limits.validate()?;
    settings.validate()?;
    let (profile, status, ratios) = if path.s_end() <= 0.0 {
        profile::conservative(robot, path, limits)
    } else {
        let solved = solve::run(robot, path, limits, settings);
        solved.unwrap_or_else(|| profile::conservative(robot, path, limits))
    };
    Ok(TimedPath {
        path: path.clone(),
        robot: robot.clone(),
        profile,
        status,
        ratios,
    })
}
