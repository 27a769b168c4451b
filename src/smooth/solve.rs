//! Solving windows with Clarabel, the duration search, and the whole-plan smoother.
//!
//! Stages, named after the method: **timeline** (one tracking sample per point), per
//! reconfiguration **window** (pin boundary and end points, mark tracking samples), **duration
//! search** (the fewest reconfiguration samples whose window solves), **splice** (write the solved
//! window back), and finally **verify** ([`super::verify()`]).

use std::time::Instant;

use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus};

use crate::error::{check_finite, Error, Result};
use crate::kinematics::{jacobian, Branch};
use crate::path::ToolPath;
use crate::robot::{Joints, LimitSet, Robot};
use crate::Pose;

use super::condense::{condense, objective};
use super::problem::{assemble, ConicProgram, RowKind, RowTag, SampleKind, WindowLimits, WindowProblem, WindowSample};
use super::{
    verify, Sample, SampleRole, SmoothResult, SmoothSettings, SmoothSummary, SmoothTimings, Status, SwitchSummary,
    SwitchTiming, Trajectory,
};

/// Samples pinned at each end of a window: position, velocity and acceleration continuity.
const BOUNDARY: usize = 3;

/// One window's solve.
#[derive(Debug, Clone, PartialEq)]
pub struct WindowSolution {
    /// Outcome.
    pub status: Status,
    /// Interior-point iterations, summed over the working-set rounds.
    pub iterations: u32,
    /// Clarabel's solve time, seconds, summed over the rounds.
    pub solve_time_s: f64,
    /// Objective value (scaled units), where solved.
    pub objective: Option<f64>,
    /// Joint vectors per window sample, radians, where solved.
    pub joints: Option<Vec<Joints>>,
    /// Clarabel solves of the working-set method (1 when the first working set held).
    pub rounds: u32,
    /// Constraint rows handed to Clarabel in the last round (equality, inequality and cone rows).
    pub rows_solved: usize,
    /// Constraint rows of the whole program.
    pub rows_total: usize,
}

fn map_status(s: SolverStatus) -> Status {
    match s {
        SolverStatus::Solved => Status::Solved,
        SolverStatus::AlmostSolved => Status::AlmostSolved,
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => Status::Infeasible,
        SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => Status::Unbounded,
        SolverStatus::MaxIterations => Status::IterationLimit,
        SolverStatus::MaxTime => Status::TimeLimit,
        _ => Status::NumericalError,
    }
}

/// Samples around a violated row within which rows of the same limit and joint (or, for a cone,
/// both cones) join the working set with it: limits bind on runs of samples, so the neighbours of a
/// violated row are likely to bind next (this saves rounds, never changes the answer).
const WORKING_SET_SPREAD: usize = 3;

/// Tracking samples within this many samples of a free sample (or of a pinned sample inside the
/// window) start with their tool cones in the working set: that is where the reconfiguration pulls
/// the tool off the path.
const WORKING_SET_CONE_REACH: usize = 8;

/// A rate row starts in the working set (with its neighbours, [`WORKING_SET_SPREAD`]) when the
/// smooth guess uses more than this fraction of its limit; a position row when the guess comes
/// within `1 -` this fraction of the joint's range (or of pi for a one-sided limit) of the bound.
/// On the benchmark window 0.5 took 412 rows and 19 iterations, 0.7 154 rows and 17 iterations,
/// 0.9 and above missed rows and needed a second round.
const WORKING_SET_INITIAL_USE: f64 = 0.7;

/// A window with more free samples than this is solved whole. Most of its rows then sit on the
/// free samples, where they bind, and a relaxation without them leaves only the jerk term over a
/// long run, whose slowest modes are nearly flat: Clarabel needed ~100 iterations per round where
/// the whole program needs ~25 (Experiment 2, n = 1000, survey limits: 340-515 free samples).
const WORKING_SET_LONG_RUN: usize = 100;

/// Rounds after which the working-set method gives up shrinking and solves the whole program.
const WORKING_SET_MAX_ROUNDS: u32 = 8;

/// Index of (limit kind, joint, sample `t`) in a mark table of `8 * 6 * n` flags.
fn mark_key(tag: &RowTag, t: usize, n: usize) -> usize {
    (tag.kind.group() * 6 + tag.joint) * n + t
}

/// The samples within [`WORKING_SET_SPREAD`] of `t`, clipped to the window.
fn spread(t: usize, n: usize) -> std::ops::Range<usize> {
    t.saturating_sub(WORKING_SET_SPREAD)..(t + WORKING_SET_SPREAD + 1).min(n)
}

/// The first working set: the rows the smooth guess comes close to, and the cones near the
/// reconfiguration (see the constants above).
fn initial_working_set(prog: &ConicProgram, problem: &WindowProblem) -> (Vec<bool>, Vec<bool>) {
    // The guess is the origin of the variables: x = scaled(origin) (0 but for the lifted jerks).
    let (rows, _) = prog.slacks(&prog.scaled(&prog.origin));
    let n = prog.n;
    let near: Vec<bool> = rows
        .iter()
        .zip(&prog.limits)
        .map(|(&slack, &limit)| slack < (1.0 - WORKING_SET_INITIAL_USE) * limit)
        .collect();
    // Limits bind on runs of samples, and the smooth guess starts and ends its runs more gently
    // than the optimum: spread each row's neighbours of the same limit and joint in.
    let mut hot = vec![false; 8 * 6 * n];
    for (tag, _) in prog.inequalities.iter().zip(&near).filter(|(_, &x)| x) {
        for t in spread(tag.sample, n) {
            hot[mark_key(tag, t, n)] = true;
        }
    }
    let keep_rows = prog
        .inequalities
        .iter()
        .map(|tag| hot[mark_key(tag, tag.sample, n)])
        .collect();
    // Cones near a free sample or a pin between tracking samples (a reconfiguration's end point).
    let tracking = |k: &WindowSample| matches!(k.kind, SampleKind::Tracking { .. });
    let first = problem.samples.iter().position(tracking).unwrap_or(n);
    let last = problem.samples.iter().rposition(tracking).unwrap_or(0);
    let interior = |t: usize| match problem.samples[t].kind {
        SampleKind::Free => true,
        SampleKind::Fixed => first < t && t < last,
        SampleKind::Tracking { .. } => false,
    };
    let mut near = vec![false; n];
    for t in (0..n).filter(|&t| interior(t)) {
        for flag in &mut near[t.saturating_sub(WORKING_SET_CONE_REACH)..(t + WORKING_SET_CONE_REACH + 1).min(n)] {
            *flag = true;
        }
    }
    let keep_cones = prog.cone_tags.iter().map(|tag| near[tag.sample]).collect();
    (keep_rows, keep_cones)
}

/// Adds to the working set every row and cone left out that `x` violates (beyond the feasibility
/// tolerance), with its neighbours ([`WORKING_SET_SPREAD`]). Returns how many were violated.
fn grow_working_set(
    prog: &ConicProgram,
    x: &[f64],
    tol: f64,
    keep_rows: &mut [bool],
    keep_cones: &mut [bool],
) -> usize {
    let (rows, cones) = prog.slacks(x);
    let n = prog.n;
    // (group, joint, sample) of the violated rows, then every row near one of them.
    let mut hot = vec![false; 8 * 6 * n];
    let mut violated = 0;
    for (k, tag) in prog.inequalities.iter().enumerate() {
        if !keep_rows[k] && rows[k] < -tol * prog.limits[k].max(1.0) {
            violated += 1;
            for t in spread(tag.sample, n) {
                hot[mark_key(tag, t, n)] = true;
            }
        }
    }
    for (k, tag) in prog.cone_tags.iter().enumerate() {
        if !keep_cones[k] && cones[k] < -tol {
            violated += 1;
            for t in spread(tag.sample, n) {
                for kind in [RowKind::PositionCone, RowKind::OrientationCone] {
                    hot[mark_key(&RowTag { kind, ..*tag }, t, n)] = true;
                }
            }
        }
    }
    if violated > 0 {
        for (k, tag) in prog.inequalities.iter().enumerate() {
            keep_rows[k] |= hot[mark_key(tag, tag.sample, n)];
        }
        for (k, tag) in prog.cone_tags.iter().enumerate() {
            keep_cones[k] |= hot[mark_key(tag, tag.sample, n)];
        }
    }
    violated
}

/// Assembles and solves one window.
///
/// **Working set.** Of the window's thousands of limit rows and hundreds of tool cones only a few
/// dozen bind at the optimum (on the benchmark window, 40 of ~2,000 rows and 8 of 308 cones), and
/// the interior-point cost grows with every row. So Clarabel first gets only the rows the smooth
/// guess comes close to and the cones near the reconfiguration; every row left out is then checked
/// at the solution, and any violated one joins (with its neighbours) for another round. The
/// answer is exact: the last round's optimum minimises the objective over a superset of the
/// window's feasible set and satisfies every row of the window, so it is the window's optimum
/// (within Clarabel's tolerances); an infeasible round proves the window infeasible. After
/// [`WORKING_SET_MAX_ROUNDS`] rounds, or when a round fails otherwise (numerical error, iteration
/// limit), the whole program is solved instead.
/// The working set is used where it pays, on windows of at most [`WORKING_SET_LONG_RUN`] free
/// samples; a longer reconfiguration is solved whole (`ikpath reproduce`: 14 s with every window
/// whole, 20 s with the working set everywhere, 13-14 s with this rule).
/// `SolverSettings::working_set = false` always solves the whole program.
///
/// **Condensing.** The tracking samples far from the reconfiguration then carry no row at all,
/// only the banded objective: before each round, every run of such variables is minimised out in
/// closed form (a banded Cholesky and a small Schur complement per run, module `condense`), so
/// Clarabel sees only the samples near the reconfiguration, and the eliminated ones are recovered
/// exactly for the check. On the 201-sample benchmark window this leaves ~300 of the 1,400
/// variables.
///
/// # Errors
/// As [`assemble`]. An infeasible window, an iteration limit or a numerical failure is a
/// [`Status`] in the result.
///
/// # Complexity
/// Each interior-point iteration factors a banded KKT system: about `O(n)` for `n` samples; the
/// working set usually holds after one or two rounds.
///
/// # Example
/// ```
/// use ikpath::robot::JointLimit;
/// use ikpath::smooth::{solve_window, Status, SmoothSettings};
/// use ikpath::smooth::problem::{SampleKind, WindowLimits, WindowProblem, WindowSample};
/// let pin = |v: f64| WindowSample { reference: [v; 6], kind: SampleKind::Fixed };
/// let free = WindowSample { reference: [0.0; 6], kind: SampleKind::Free };
/// let mut samples = vec![pin(0.0); 3];
/// samples.extend(vec![free; 20]);
/// samples.extend(vec![pin(1.0); 3]);
/// let limits = WindowLimits { position: [JointLimit::NONE; 6], velocity: Some([1.0; 6]), acceleration: None };
/// let w = WindowProblem { h: 0.1, samples, limits };
/// assert_eq!(solve_window(&w, &SmoothSettings::default()).unwrap().status, Status::Solved);
/// let slow = WindowProblem { limits: WindowLimits { velocity: Some([0.1; 6]), ..limits }, ..w };
/// assert_eq!(solve_window(&slow, &SmoothSettings::default()).unwrap().status, Status::Infeasible);
/// ```
pub fn solve_window(problem: &WindowProblem, settings: &SmoothSettings) -> Result<WindowSolution> {
    let prog = assemble(problem, settings)?;
    let s = &settings.solver;
    let cs = DefaultSettings {
        max_iter: s.max_iter,
        tol_gap_abs: s.tol_gap_abs,
        tol_gap_rel: s.tol_gap_rel,
        tol_feas: s.tol_feas,
        verbose: false,
        direct_solve_method: s.linear_solver.method().to_string(),
        iterative_refinement_enable: s.iterative_refinement,
        ..DefaultSettings::default()
    };
    let rows_total = prog.b.len();
    let free = problem.samples.iter().filter(|s| s.kind == SampleKind::Free).count();
    let (mut keep_rows, mut keep_cones) = if s.working_set && free <= WORKING_SET_LONG_RUN {
        initial_working_set(&prog, problem)
    } else {
        (vec![true; prog.inequalities.len()], vec![true; prog.cone_tags.len()])
    };
    let mut out = WindowSolution {
        status: Status::SetupFailed,
        iterations: 0,
        solve_time_s: 0.0,
        objective: None,
        joints: None,
        rounds: 0,
        rows_solved: 0,
        rows_total,
    };
    if prog.variables() == 0 {
        // Every sample is pinned (e.g. a window between two reconfigurations on consecutive points
        // with no free sample): nothing to optimise, and Clarabel does not take an empty problem.
        // Rows only exist for stencils with a variable, so there is nothing to violate either.
        let x = [];
        let (rows, cones) = prog.slacks(&x);
        let ok = rows.iter().chain(&cones).all(|&r| r >= 0.0);
        out.status = if ok { Status::Solved } else { Status::Infeasible };
        out.objective = ok.then_some(0.0);
        out.joints = ok.then(|| prog.joints(&x));
        return Ok(out);
    }
    let blocks = prog.position_blocks();
    loop {
        out.rounds += 1;
        if out.rounds > WORKING_SET_MAX_ROUNDS {
            keep_rows.fill(true);
            keep_cones.fill(true);
        }
        let cons = prog.relaxation(&keep_rows, &keep_cones);
        out.rows_solved = cons.b.len();
        // Variables no kept row touches are minimised out exactly (see `condense`).
        let reduced = condense(&prog.p, &prog.c, &cons.a, &blocks);
        let (p, c, a) = match &reduced {
            Some(r) => (&r.p, &r.c[..], &r.a),
            None => (&prog.p, &prog.c[..], &cons.a),
        };
        let (status, x) = if reduced.as_ref().is_some_and(|r| r.kept.is_empty()) {
            // Every variable was minimised out: no kept row has a variable left (rows exist only
            // where one does), so the closed-form minimiser is the relaxation's optimum.
            (
                Status::Solved,
                reduced.as_ref().map(|r| r.expand(&[])).unwrap_or_default(),
            )
        } else {
            let Ok(mut solver) = DefaultSolver::new(p, c, a, &cons.b, &cons.cones, cs.clone()) else {
                out.status = Status::SetupFailed;
                return Ok(out);
            };
            solver.solve();
            let sol = &solver.solution;
            out.iterations += sol.iterations;
            out.solve_time_s += sol.solve_time;
            let x = match &reduced {
                Some(r) => r.expand(&sol.x),
                None => sol.x.clone(),
            };
            (map_status(sol.status), x)
        };
        let finite = x.iter().all(|v| v.is_finite());
        let everything = keep_rows.iter().all(|&k| k) && keep_cones.iter().all(|&k| k);
        if !status.is_solved() || !finite {
            // An infeasible relaxation proves the window infeasible. Any other failure of a
            // relaxation (a numerical error, an iteration limit) says nothing about the window:
            // solve it whole (found on a random path whose window is infeasible, where a
            // relaxation ended in a numerical error instead of a certificate).
            if status == Status::Infeasible || everything {
                out.status = if status.is_solved() {
                    Status::NumericalError
                } else {
                    status
                };
                return Ok(out);
            }
            keep_rows.fill(true);
            keep_cones.fill(true);
            continue;
        }
        if everything || grow_working_set(&prog, &x, s.tol_feas, &mut keep_rows, &mut keep_cones) == 0 {
            out.status = status;
            out.objective = Some(objective(&prog.p, &prog.c, &x));
            out.joints = Some(prog.joints(&x));
            return Ok(out);
        }
    }
}

/// One timeline node while the trajectory is being built.
#[derive(Debug, Clone, Copy)]
struct Node {
    q: Joints,
    role: SampleRole,
}

/// Makes joints that have no position limit continuous along the plan (adds multiples of 2 pi), so
/// a wrapped value crossing pi is not taken for a jump.
fn unwrap_continuous(robot: &Robot, limits: LimitSet, joints: &[Joints]) -> Vec<Joints> {
    let lim = robot.limits_for(limits);
    let mut out = joints.to_vec();
    for i in (0..6).filter(|&i| lim[i].is_unbounded()) {
        for k in 1..out.len() {
            let d = crate::robot::wrap(out[k][i] - out[k - 1][i]);
            out[k][i] = out[k - 1][i] + d;
        }
    }
    out
}

/// Fewest reconfiguration samples the velocity limits allow: `(m + 1) h >= |dq_i| / v_i`.
fn lower_bound(dq: &Joints, velocity: Option<&[f64; 6]>, h: f64) -> usize {
    let Some(v) = velocity else { return 0 };
    let steps = (0..6)
        .map(|i| (dq[i].abs() / (v[i] * h) - 1e-9).ceil())
        .fold(1.0, f64::max);
    (steps as usize).saturating_sub(1)
}

/// Smooths a complete plan: one tracking sample per point, a reconfiguration window around every
/// `at` in `reconfig_at`, each with the shortest reconfiguration duration that solves.
///
/// # Arguments
/// * `poses`: the path poses, base frame, one per point;
/// * `joints`, `labels`: the plan, one joint vector (radians) and label per point;
/// * `reconfig_at`: 1-based points where a reconfiguration arrives (between `at - 1` and `at`),
///   strictly increasing, e.g. from [`super::reconfigurations`];
/// * `limits`: the position limits that apply (rates come from the robot).
///
/// # Returns
/// The trajectory, a deterministic summary (per reconfiguration its added duration, status and
/// iterations; the verified figures) and the timings. An unsolved window (never feasible up to
/// `max_reconfiguration_samples`) is kept at that many samples, filled with a quintic
/// rest-to-rest blend, and its status says why; the verification then shows what it violates.
///
/// # Errors
/// [`Error::InvalidSetting`] for mismatched lengths, fewer than 2 points or a bad `reconfig_at`
/// list, and as [`SmoothSettings::validate`]; [`Error::NonFinite`] for a NaN joint value.
///
/// # Complexity
/// Per reconfiguration `O(log(m))` window solves for the duration search (growth by 1.5x, then
/// bisection), each `O(window)` per iteration.
///
/// # Example
/// ```
/// use ikpath::{fk, kinematics::Branch, robot::{LimitSet, Robot}};
/// use ikpath::smooth::{smooth, SmoothSettings};
/// let robot = Robot::akb_irv1();
/// let joints: Vec<[f64; 6]> = (0..30).map(|k| [0.01 * k as f64, 0.3, -0.2, 0.1, 0.5, 0.0]).collect();
/// let poses: Vec<_> = joints.iter().map(|q| fk(&robot, q).unwrap()).collect();
/// let labels = vec![Branch::PAPER[0]; 30];
/// let r = smooth(&robot, LimitSet::Table1, &poses, &joints, &labels, &[], &SmoothSettings::default()).unwrap();
/// assert_eq!(r.trajectory.samples.len(), 30);
/// assert!(r.summary.verified.limits_ok);
/// ```
pub fn smooth(
    robot: &Robot,
    limits: LimitSet,
    poses: &[Pose],
    joints: &[Joints],
    labels: &[Branch],
    reconfig_at: &[usize],
    settings: &SmoothSettings,
) -> Result<SmoothResult> {
    let started = Instant::now();
    settings.validate()?;
    let n = poses.len();
    if joints.len() != n || labels.len() != n {
        return Err(Error::InvalidSetting {
            field: "plan".into(),
            value: format!("{} poses, {} joint vectors, {} labels", n, joints.len(), labels.len()),
            reason: "one joint vector and one label per pose".into(),
        });
    }
    for q in joints {
        check_finite("plan.joints", q)?;
    }
    let path = ToolPath::new("smooth", poses.to_vec())?;
    if reconfig_at.windows(2).any(|w| w[0] >= w[1]) || reconfig_at.iter().any(|&a| a < 2 || a > n) {
        return Err(Error::InvalidSetting {
            field: "reconfigurations".into(),
            value: format!("{reconfig_at:?}"),
            reason: format!("1-based arrival points, strictly increasing, within 2..={n}"),
        });
    }
    let h = settings.timing.time_step(&path)?;
    let plan = unwrap_continuous(robot, limits, joints);
    let wl = WindowLimits {
        position: robot.limits_for(limits),
        velocity: robot.max_velocity().copied(),
        acceleration: robot.max_acceleration().copied(),
    };
    // Timeline stage.
    let mut nodes: Vec<Node> = plan
        .iter()
        .enumerate()
        .map(|(k, q)| Node {
            q: *q,
            role: SampleRole::Tracking { point: k + 1 },
        })
        .collect();
    let jac: Vec<_> = plan.iter().map(|q| jacobian(robot, q)).collect::<Result<_>>()?;
    let mut floor = 0usize;
    let mut switches = Vec::new();
    let mut timings = Vec::new();
    for (j, &at) in reconfig_at.iter().enumerate() {
        let t0 = Instant::now();
        // Window stage: old point `at - 1` (0-based at - 2), new point `at` (0-based at - 1).
        let sk = nodes
            .iter()
            .position(|nd| nd.role == SampleRole::Tracking { point: at - 1 })
            .unwrap_or(0);
        let sk1 = sk + 1;
        // The window may reach back 2 samples past the previous reconfiguration's arrival point
        // (`floor`), all pinned: without them a window clipped at `floor` would constrain neither
        // the velocity nor the acceleration across that point, which the previous window ends at.
        let a = floor.saturating_sub(2).max(sk.saturating_sub(settings.window));
        // The window ends at the latest at the next reconfiguration's departure point, which is
        // pinned (the jump to the next branch is that reconfiguration's business).
        let ceiling = reconfig_at.get(j + 1).map_or(nodes.len() - 1, |&next| sk + (next - at));
        let b = ceiling.min(sk1 + settings.window);
        let pin_before = BOUNDARY.min(sk - a);
        let pin_after = BOUNDARY.min(b - sk1);
        let kind_of = |idx: usize| -> WindowSample {
            let nd = nodes[idx];
            let pinned = idx == sk || idx == sk1 || idx < a + pin_before || idx + pin_after > b;
            match nd.role {
                SampleRole::Tracking { point } if !pinned => WindowSample {
                    reference: plan[point - 1],
                    kind: SampleKind::Tracking {
                        jacobian: jac[point - 1],
                    },
                },
                _ => WindowSample {
                    reference: nd.q,
                    kind: SampleKind::Fixed,
                },
            }
        };
        let before: Vec<WindowSample> = (a..=sk).map(kind_of).collect();
        let after: Vec<WindowSample> = (sk1..=b).map(kind_of).collect();
        let (qa, qb) = (nodes[sk].q, nodes[sk1].q);
        let build = |m: usize| -> WindowProblem {
            let mut samples = before.clone();
            samples.extend((1..=m).map(|j| {
                let s = j as f64 / (m + 1) as f64;
                WindowSample {
                    reference: std::array::from_fn(|i| qa[i] + s * (qb[i] - qa[i])),
                    kind: SampleKind::Free,
                }
            }));
            samples.extend(after.iter().copied());
            WindowProblem { h, samples, limits: wl }
        };
        let dq: Joints = std::array::from_fn(|i| qb[i] - qa[i]);
        let lb = lower_bound(&dq, wl.velocity.as_ref(), h);
        let max_m = settings.max_reconfiguration_samples;
        // Duration-search stage.
        let mut attempts = 0usize;
        let mut attempt = |m: usize| -> Result<WindowSolution> {
            attempts += 1;
            solve_window(&build(m), settings)
        };
        // A window needs one third difference (4 samples): between two reconfigurations on
        // consecutive points it has only the two pinned end points, so it gets free samples.
        let short = 4usize.saturating_sub(before.len() + after.len());
        let mut m = lb.max(short).min(max_m.max(short));
        // Grow by 1.5x until a window solves (or the cap is reached) ...
        let mut last = (m, attempt(m)?);
        let mut failed: Option<usize> = None;
        while !last.1.status.is_solved() && m < max_m {
            failed = Some(m);
            m = max_m.min((m + 1).max((m as f64 * 1.5).ceil() as usize));
            last = (m, attempt(m)?);
        }
        // ... then bisect between the last failure and the first success (feasibility is taken
        // to be monotone in the duration: a longer reconfiguration can always idle).
        if let (Some(lo), true) = (failed, last.1.status.is_solved()) {
            let (mut lo, mut hi) = (lo, last.0);
            while hi - lo > 1 {
                let mid = lo + (hi - lo) / 2;
                let sol = attempt(mid)?;
                if sol.status.is_solved() {
                    hi = mid;
                    last = (mid, sol);
                } else {
                    lo = mid;
                }
            }
        }
        // Splice stage.
        let (m, sol) = last;
        let window_q: Vec<Joints> = match &sol.joints {
            Some(q) => q.clone(),
            None => {
                // Unsolved: keep the window's current values, blend the reconfiguration.
                let mut q: Vec<Joints> = (a..=sk).map(|i| nodes[i].q).collect();
                q.extend((1..=m).map(|j| {
                    let s = j as f64 / (m + 1) as f64;
                    let blend = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
                    std::array::from_fn(|i| qa[i] + blend * (qb[i] - qa[i]))
                }));
                q.extend((sk1..=b).map(|i| nodes[i].q));
                q
            }
        };
        let roles: Vec<SampleRole> = (a..=sk)
            .map(|i| nodes[i].role)
            .chain(std::iter::repeat(SampleRole::Reconfiguration { at }).take(m))
            .chain((sk1..=b).map(|i| nodes[i].role))
            .collect();
        let replacement: Vec<Node> = window_q
            .iter()
            .zip(roles)
            .map(|(q, role)| Node { q: *q, role })
            .collect();
        nodes.splice(a..=b, replacement);
        floor = sk + 1 + m;
        switches.push(SwitchSummary {
            at,
            from: labels[at - 2],
            to: labels[at - 1],
            samples: m,
            added_duration: m as f64 * h,
            lower_bound_samples: lb,
            status: sol.status,
            iterations: sol.iterations,
            attempts,
            verified: empty_verified(),
        });
        timings.push(SwitchTiming {
            at,
            solve_time_s: sol.solve_time_s,
            search_time_s: t0.elapsed().as_secs_f64(),
        });
    }
    // Trajectory and verify stages.
    let samples: Vec<Sample> = nodes
        .iter()
        .enumerate()
        .map(|(idx, nd)| {
            let segment = match nd.role {
                SampleRole::Tracking { point } => 2 * reconfig_at.iter().filter(|&&a| a <= point).count(),
                SampleRole::Reconfiguration { at } => 2 * reconfig_at.iter().filter(|&&a| a <= at).count() - 1,
            };
            Sample {
                time: idx as f64 * h,
                q: nd.q,
                segment,
                role: nd.role,
            }
        })
        .collect();
    let trajectory = Trajectory { h, samples };
    let verified = verify(robot, limits, poses, &trajectory, settings)?;
    // Per-reconfiguration verified figures, over each window's final extent.
    let index_of = |p: usize| {
        trajectory
            .samples
            .iter()
            .position(|s| s.role == SampleRole::Tracking { point: p })
            .unwrap_or(0)
    };
    for sw in switches.iter_mut() {
        let first = index_of((sw.at - 1).saturating_sub(settings.window).max(1));
        let last = index_of((sw.at + settings.window).min(n));
        let part = Trajectory {
            h,
            samples: trajectory.samples[first..=last].to_vec(),
        };
        sw.verified = verify(robot, limits, poses, &part, settings)?;
    }
    let summary = SmoothSummary {
        h,
        samples: trajectory.samples.len(),
        duration: (trajectory.samples.len() - 1) as f64 * h,
        nominal_duration: (n - 1) as f64 * h,
        all_solved: switches.iter().all(|s| s.status.is_solved()),
        switches,
        verified,
    };
    Ok(SmoothResult {
        trajectory,
        summary,
        timings: SmoothTimings {
            switches: timings,
            total_s: started.elapsed().as_secs_f64(),
        },
    })
}

/// Placeholder figures, replaced once the whole trajectory exists.
fn empty_verified() -> super::Verified {
    super::Verified {
        max_abs_velocity: [0.0; 6],
        velocity_limit: None,
        max_abs_acceleration: [0.0; 6],
        acceleration_limit: None,
        max_abs_jerk: [0.0; 6],
        max_position_limit_excess: 0.0,
        max_tool_position_deviation_m: 0.0,
        max_tool_orientation_deviation_rad: 0.0,
        position_ok: true,
        velocity_ok: true,
        acceleration_ok: true,
        tool_deviation_ok: true,
        limits_ok: true,
    }
}
