//! The stages run in order, with the continuous-time check and its tightening loop.

// Per-joint loops index several arrays by the joint number, as the formulas are written.
#![allow(clippy::needless_range_loop)]

use super::check::{self, IntervalRatios};
use super::grid::{self, Grid};
use super::jerk::{self, JerkScales, JerkSolution};
use super::profile::{GridProfile, Profile};
use super::settings::{LimitRatios, ParamSettings, ParamStatus, TrackingLimits};
use super::topp::{self, Scales};
use crate::robot::Robot;
use crate::tol;
use crate::trajectory::path::JointPath;

/// What a stage hands back: the profile, how it ended and the certified ratios.
pub(crate) type Outcome = (Profile, ParamStatus, LimitRatios);

/// Per-joint maxima over intervals.
pub(crate) fn summarise(ratios: &[IntervalRatios], jerk: bool) -> LimitRatios {
    let mut out = LimitRatios {
        velocity: [0.0; 6],
        acceleration: [0.0; 6],
        jerk: jerk.then_some([0.0; 6]),
        tool_speed: 0.0,
    };
    for r in ratios {
        for j in 0..6 {
            out.velocity[j] = out.velocity[j].max(r.vel[j]);
            out.acceleration[j] = out.acceleration[j].max(r.acc[j]);
            if let Some(jk) = out.jerk.as_mut() {
                jk[j] = jk[j].max(r.jerk[j]);
            }
        }
        out.tool_speed = out.tool_speed.max(r.tool_speed);
    }
    out
}

/// Lowers the scales at both ends of every interval whose bound exceeds a limit, in proportion to
/// the excess (and the margin once more); returns whether any did.
pub(crate) fn tighten(ratios: &[IntervalRatios], scales: &mut Scales, margin: f64) -> bool {
    let mut any = false;
    for (i, r) in ratios.iter().enumerate() {
        let speed = r.max_vel().max(r.tool);
        if speed > 1.0 {
            for p in [i, i + 1] {
                scales.vel[p] = scales.vel[p].min(scales.vel[p] / speed * (1.0 - margin));
            }
            any = true;
        }
        if r.max_acc() > 1.0 {
            for p in [i, i + 1] {
                scales.acc[p] = scales.acc[p].min(scales.acc[p] / r.max_acc() * (1.0 - margin));
            }
            any = true;
        }
    }
    any
}

/// The uniform slow-down `k >= 1` (time stretched by `k`) that brings every bound within its limit:
/// velocities scale by `1/k`, accelerations by `1/k^2`, jerks by `1/k^3`.
pub(crate) fn slowdown(ratios: &[IntervalRatios]) -> f64 {
    ratios.iter().fold(1.0_f64, |k, r| {
        k.max(r.max_vel())
            .max(r.tool)
            .max(r.max_acc().sqrt())
            .max(r.max_jerk().cbrt())
    })
}

/// Velocity + acceleration + tool speed: TOPP-RA, checked in continuous time, tightened where the
/// check finds an excess, slowed down uniformly past the tightening cap. `None` when a profile time
/// is not finite.
pub(crate) fn accel_only(
    grid: &Grid,
    limits: &TrackingLimits,
    settings: &ParamSettings,
) -> Option<(Vec<f64>, Outcome)> {
    let n = grid.s.len();
    let mut scales = Scales {
        vel: vec![1.0 - settings.margin; n],
        acc: vec![1.0 - settings.margin; n],
    };
    let mut tightenings = 0;
    loop {
        let x = topp::solve(grid, limits, &scales);
        let ratios = check::linear_profile(grid, limits, &x);
        let within = ratios
            .iter()
            .all(|r| r.max_vel() <= 1.0 && r.max_acc() <= 1.0 && r.tool <= 1.0);
        if within {
            let profile = GridProfile::from_linear(&grid.s, &x)?;
            let status = ParamStatus::Solved { tightenings };
            return Some((x, (Profile::Grid(profile), status, summarise(&ratios, false))));
        }
        if tightenings == settings.max_tightenings || !tighten(&ratios, &mut scales, settings.margin) {
            let k = slowdown(&ratios);
            let x: Vec<f64> = x.iter().map(|v| v / (k * k)).collect();
            let ratios = check::linear_profile(grid, limits, &x);
            let profile = GridProfile::from_linear(&grid.s, &x)?;
            return Some((
                x,
                (Profile::Grid(profile), ParamStatus::Slowed, summarise(&ratios, false)),
            ));
        }
        tightenings += 1;
    }
}

/// Bounds on every interval of a jerk-stage profile.
pub(crate) fn jerk_ratios(grid: &Grid, limits: &TrackingLimits, sol: &JerkSolution) -> Vec<IntervalRatios> {
    let n = grid.intervals();
    (0..n)
        .map(|i| {
            if i == 0 {
                jerk::piece_ratios(grid, limits, 0, sol.sigma_start)
            } else if i == n - 1 {
                jerk::piece_ratios(grid, limits, n - 1, sol.sigma_end)
            } else {
                let h = grid.step(i);
                let (x, u, v) = (sol.x[i], sol.u[i], sol.v(grid, i));
                check::interval(grid, limits, i, [x, 2.0 * u * h, v * h * h], [u, v * h], v)
            }
        })
        .collect()
}

/// Velocity + acceleration + jerk + tool speed: passes of the jerk stage under the velocity +
/// acceleration optimum `x_va` (an upper bound of every admissible profile, and the first pass's
/// reference for the linearised jerk bound), each later pass linearised about the previous one; the
/// fastest pass is checked in continuous time, tightened, slowed down past the cap. `None` when no
/// pass yields a profile.
pub(crate) fn with_jerk(
    grid: &Grid,
    limits: &TrackingLimits,
    settings: &ParamSettings,
    x_va: &[f64],
) -> Option<Outcome> {
    let n = grid.s.len();
    let mut scales = JerkScales {
        acc: vec![1.0 - settings.margin; n],
        jerk: vec![1.0 - settings.margin; n],
    };
    let floor = |c: f64| c.max(tol::PARAM_MIN_CAP);
    let speed = (1.0 - settings.margin.max(tol::JERK_SPEED_MARGIN)).powi(2) / (1.0 - settings.margin).powi(2);
    let mut caps: Vec<f64> = x_va.iter().map(|&c| floor(c * speed)).collect();
    let (_, mut mid_caps) = topp::velocity_caps(
        grid,
        limits,
        &vec![1.0 - settings.margin.max(tol::JERK_SPEED_MARGIN); n],
    );
    // The first reference: the velocity + acceleration optimum, and near the ends the fastest start
    // from rest under the jerk limit alone (s = J t^3 / 6 in path units, J = min_j J_j / |q'_j|),
    // x = (J^2 / 4) (6 s / J)^(4/3): both bound the jerk-limited optimum from above.
    let jl = limits.jerk?;
    let path_jerk = |i: usize| {
        (0..6)
            .filter(|&j| grid.d1[i][j].abs() > tol::PARAM_STILL_JOINT)
            .map(|j| jl[j] / grid.d1[i][j].abs())
            .fold(f64::INFINITY, f64::min)
    };
    let (j0, j1) = (path_jerk(0), path_jerk(n - 1));
    let ramp = |j: f64, d: f64| {
        if j.is_finite() {
            0.25 * j * j * (6.0 * d / j).powf(4.0 / 3.0)
        } else {
            f64::INFINITY
        }
    };
    let s_end = grid.s[n - 1];
    let mut xbar: Vec<f64> = (0..n)
        .map(|i| floor(caps[i].min(ramp(j0, grid.s[i])).min(ramp(j1, s_end - grid.s[i]))))
        .collect();
    let mut best: Option<(f64, JerkSolution, GridProfile, Vec<f64>)> = None;
    for _ in 0..settings.jerk_iterations {
        let Some(sol) = jerk::pass(grid, limits, (&caps, &mid_caps), &xbar, &scales) else {
            break;
        };
        let Some(profile) = GridProfile::from_jerk(&grid.s, &sol) else {
            break;
        };
        let duration = *profile.t.last()?;
        let next: Vec<f64> = sol.x.iter().map(|&x| floor(x)).collect();
        match &best {
            Some((d, ..)) if *d <= duration => {}
            _ => best = Some((duration, sol, profile, xbar.clone())),
        }
        xbar = next;
    }
    let (_, mut sol, mut profile, mut xbar) = best?;
    let mut tightenings = 0;
    loop {
        let ratios = jerk_ratios(grid, limits, &sol);
        let within = ratios
            .iter()
            .all(|r| r.max_vel() <= 1.0 && r.max_acc() <= 1.0 && r.max_jerk() <= 1.0 && r.tool <= 1.0);
        if within {
            let status = ParamStatus::Solved { tightenings };
            return Some((Profile::Grid(profile), status, summarise(&ratios, true)));
        }
        let mut any = false;
        for (i, r) in ratios.iter().enumerate() {
            let speed = r.max_vel().max(r.tool);
            if speed > 1.0 {
                mid_caps[i] /= speed * speed / (1.0 - settings.margin);
            }
            for p in [i, i + 1] {
                if speed > 1.0 {
                    caps[p] = floor(caps[p] / (speed * speed) * (1.0 - settings.margin));
                    xbar[p] = xbar[p].min(caps[p]);
                    any = true;
                }
                if r.max_acc() > 1.0 {
                    scales.acc[p] = scales.acc[p].min(scales.acc[p] / r.max_acc() * (1.0 - settings.margin));
                    any = true;
                }
                if r.max_jerk() > 1.0 {
                    scales.jerk[p] = scales.jerk[p].min(scales.jerk[p] / r.max_jerk() * (1.0 - settings.margin));
                    any = true;
                }
            }
        }
        let retry = if any && tightenings < settings.max_tightenings {
            jerk::pass(grid, limits, (&caps, &mid_caps), &xbar, &scales)
                .and_then(|s| GridProfile::from_jerk(&grid.s, &s).map(|p| (s, p)))
        } else {
            None
        };
        match retry {
            Some((s, p)) => {
                (sol, profile) = (s, p);
                tightenings += 1;
            }
            None => {
                let k = slowdown(&ratios);
                let (k2, k3) = (k * k, k * k * k);
                sol.x.iter_mut().for_each(|x| *x /= k2);
                sol.u.iter_mut().for_each(|u| *u /= k2);
                sol.sigma_start /= k3;
                sol.sigma_end /= k3;
                let profile = GridProfile::from_jerk(&grid.s, &sol)?;
                let ratios = jerk_ratios(grid, limits, &sol);
                return Some((Profile::Grid(profile), ParamStatus::Slowed, summarise(&ratios, true)));
            }
        }
    }
}

/// The stages in order on a path with `s_end > 0`: the grid, velocity + acceleration (+ tool speed),
/// and with jerk limits the grid split where that profile changes speed fast
/// ([`tol::JERK_SPEED_STEP`]; the jerk stage holds `d sddot / ds` constant per interval, and the jerk
/// `sqrt(x) (...)` varies with `sqrt(x)` inside it), then the jerk stage. `None` when a stage yields
/// no profile (the caller falls back to the conservative one).
pub(crate) fn run(
    robot: &Robot,
    path: &JointPath,
    limits: &TrackingLimits,
    settings: &ParamSettings,
) -> Option<Outcome> {
    let with_tool = limits.tool_speed.is_some();
    let jerk = limits.jerk.is_some();
    let mut g = grid::from_points(robot, path, grid::points(path, settings, jerk), with_tool);
    let (mut x_va, outcome) = accel_only(&g, limits, settings)?;
    if !jerk {
        return Some(outcome);
    }
    for _ in 0..tol::JERK_REFINE_ROUNDS {
        let Some(points) = grid::split_fast_changes(&g, &x_va, tol::JERK_SPEED_STEP) else {
            break;
        };
        if points.len() > tol::PARAM_MAX_GRID {
            break;
        }
        g = grid::from_points(robot, path, points, with_tool);
        x_va = accel_only(&g, limits, settings)?.0;
    }
    with_jerk(&g, limits, settings, &x_va)
}
