//! Solving one window with Clarabel: a working set of the rows likely to bind, on a condensed
//! program, checked against every row left out.

use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus};

use crate::error::Result;
use crate::robot::Joints;

use super::condense::{condense, objective};
use super::problem::{assemble, ConicProgram, RowKind, RowTag, SampleKind, WindowProblem, WindowSample};
use super::settings::{Status, WindowSettings};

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

/// Index of (limit kind, joint, sample `t`) in a mark table of `RowKind::GROUPS * 6 * n` flags.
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
    let mut hot = vec![false; RowKind::GROUPS * 6 * n];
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
    let mut hot = vec![false; RowKind::GROUPS * 6 * n];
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
/// use ikpath::trajectory::window::{solve_window, Status, WindowSettings};
/// use ikpath::trajectory::window::{SampleKind, WindowLimits, WindowProblem, WindowSample};
/// let pin = |v: f64| WindowSample { reference: [v; 6], kind: SampleKind::Fixed };
/// let free = WindowSample { reference: [0.0; 6], kind: SampleKind::Free };
/// let mut samples = vec![pin(0.0); 3];
/// samples.extend(vec![free; 20]);
/// samples.extend(vec![pin(1.0); 3]);
/// let limits = WindowLimits { position: [JointLimit::NONE; 6], velocity: Some([1.0; 6]), acceleration: None, jerk: None };
/// let w = WindowProblem { h: 0.1, samples, limits };
/// assert_eq!(solve_window(&w, &WindowSettings::default()).unwrap().status, Status::Solved);
/// let slow = WindowProblem { limits: WindowLimits { velocity: Some([0.1; 6]), ..limits }, ..w };
/// assert_eq!(solve_window(&slow, &WindowSettings::default()).unwrap().status, Status::Infeasible);
/// ```
pub fn solve_window(problem: &WindowProblem, settings: &WindowSettings) -> Result<WindowSolution> {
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
