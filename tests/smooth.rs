//! The blend's window program: known-answer problems (Drake style), assembly against a dense
//! reference, jerk-limited windows against Ruckig's time-optimal motions, the working-set method
//! against the whole program, and the linear-solver backends.
//!
//! Case count and seed come from the environment (`IKPATH_CASES`, `IKPATH_SEED`).

// Index loops mirror the formulas they check (dense matrices, finite differences).
#![allow(clippy::needless_range_loop)]

use clarabel::solver::SupportedConeT::ZeroConeT as ClarabelZero;
use ikpath::kinematics::{fk, ik, Branch, Pose};
use ikpath::robot::{JointLimit, Joints, LimitSet, Robot};
use ikpath::trajectory::window::{assemble, SampleKind, WindowLimits, WindowProblem, WindowSample};
use ikpath::trajectory::window::{solve_window, LinearSolver, Status, WindowSettings};
use ikpath::Error;
use proptest::prelude::*;

/// A dense row-major copy of a CSC matrix.
fn to_dense(m: &clarabel::algebra::CscMatrix<f64>) -> Vec<Vec<f64>> {
    let mut d = vec![vec![0.0; m.n]; m.m];
    for (j, span) in m.colptr.windows(2).enumerate() {
        for k in span[0]..span[1] {
            d[m.rowval[k]][j] += m.nzval[k];
        }
    }
    d
}

mod common;

fn runner(default_cases: u32) -> proptest::test_runner::TestRunner {
    common::runner_seeded(default_cases, 0x5e00_7e55)
}

// ---------------------------------------------------------------------------------------------
// Known answer 1: one joint, rest to rest from 0 to D, minimum jerk.
//
// Continuous optimum (no rate limit): q(s) = D (10 s^3 - 15 s^4 + 6 s^5), s = t / T, with peak
// velocity 1.875 D / T at s = 1/2. The discrete problem pins 3 samples at each end (q = q' = q'' = 0
// by finite differences) and minimises the sum of squared third differences; its effective start
// lies between t_1 and t_2 (and symmetrically at the end), so against the quintic on
// [t_2, t_{N-3}] (T' = (N - 5) h) the time shift is below h at the start, the duration off by
// below 2h, and the position error below (peak velocity) * h = 1.875 D h / T' plus O(h^2). That is
// the tolerance; the error must also fall at first order as h halves.
// ---------------------------------------------------------------------------------------------

fn rest_to_rest(n: usize, h: f64, d: f64, velocity: Option<f64>) -> WindowProblem {
    let pin = |v: f64| WindowSample {
        reference: [v, 0.0, 0.0, 0.0, 0.0, 0.0],
        kind: SampleKind::Fixed,
    };
    let free = WindowSample {
        reference: [0.0; 6],
        kind: SampleKind::Free,
    };
    let mut samples = vec![pin(0.0); 3];
    samples.extend(vec![free; n - 6]);
    samples.extend(vec![pin(d); 3]);
    WindowProblem {
        h,
        samples,
        limits: WindowLimits {
            position: [JointLimit::NONE; 6],
            velocity: velocity.map(|v| [v; 6]),
            acceleration: Some([1e3; 6]),
            jerk: None,
        },
    }
}

fn quintic(s: f64) -> f64 {
    s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)
}

/// Max |q_1(t_k) - D quintic((t_k - t_2) / T')| over the window.
fn quintic_error(q: &[Joints], d: f64) -> f64 {
    let n = q.len();
    let tp = (n - 5) as f64;
    (0..n)
        .map(|k| {
            let s = ((k as f64 - 2.0) / tp).clamp(0.0, 1.0);
            (q[k][0] - d * quintic(s)).abs()
        })
        .fold(0.0, f64::max)
}

#[test]
fn rest_to_rest_approaches_the_quintic() {
    let (d, total) = (1.0, 1.0);
    let mut errors = Vec::new();
    for n in [51usize, 101, 201] {
        let h = total / (n - 1) as f64;
        let sol = solve_window(&rest_to_rest(n, h, d, None), &WindowSettings::default()).unwrap();
        assert_eq!(sol.status, Status::Solved);
        let q = sol.joints.unwrap();
        let tol = 1.875 * d / (n - 5) as f64; // peak velocity * h, with h / T' = 1 / (n - 5)
        let err = quintic_error(&q, d);
        assert!(err <= tol, "n = {n}: error {err:e} > {tol:e}");
        // the other joints stay at rest
        assert!(q.iter().all(|qk| qk[1..].iter().all(|v| v.abs() < 1e-7)));
        errors.push(err);
    }
    // First-order convergence: doubling the samples at least ~halves the error.
    assert!(errors[1] < 0.6 * errors[0] && errors[2] < 0.6 * errors[1], "{errors:?}");
}

#[test]
fn velocity_limited_rest_to_rest_touches_the_limit() {
    let (d, total, n) = (1.0, 1.0, 201usize);
    let h = total / (n - 1) as f64;
    let tp = (n - 5) as f64 * h;
    let vmax = 0.75 * 1.875 * d / tp;
    let sol = solve_window(&rest_to_rest(n, h, d, Some(vmax)), &WindowSettings::default()).unwrap();
    assert_eq!(sol.status, Status::Solved);
    let q = sol.joints.unwrap();
    let peak = q
        .windows(2)
        .map(|w| ((w[1][0] - w[0][0]) / h).abs())
        .fold(0.0, f64::max);
    assert!(peak <= vmax * (1.0 + 1e-6), "peak {peak} > limit {vmax}");
    assert!(peak >= vmax * (1.0 - 1e-4), "limit not active: peak {peak} < {vmax}");
    let tol = 1.875 * d * h / tp;
    assert!(
        quintic_error(&q, d) > 2.0 * tol,
        "the limited solution should differ from the quintic"
    );
}

#[test]
fn infeasible_window_is_a_status() {
    // D = 1 rad in ~0.2 s at 0.1 rad/s: impossible.
    let w = rest_to_rest(21, 0.01, 1.0, Some(0.1));
    assert_eq!(
        solve_window(&w, &WindowSettings::default()).unwrap().status,
        Status::Infeasible
    );
    // A velocity limit of exactly 0 is a valid (infeasible) program, not a panic or an error.
    let w = rest_to_rest(21, 0.01, 1.0, Some(0.0));
    assert_eq!(
        solve_window(&w, &WindowSettings::default()).unwrap().status,
        Status::Infeasible
    );
    // An iteration limit is a status too.
    let mut s = WindowSettings::default();
    s.solver.max_iter = 1;
    let w = rest_to_rest(101, 0.01, 1.0, None);
    assert_eq!(solve_window(&w, &s).unwrap().status, Status::IterationLimit);
}

// ---------------------------------------------------------------------------------------------
// Assembly against a dense reference.
// ---------------------------------------------------------------------------------------------

#[test]
fn assembly_matches_a_dense_reference() {
    let robot = Robot::akb_irv1();
    let q0 = [0.1, 0.2, -0.3, 0.9, 0.5, 0.2];
    let j = ikpath::kinematics::jacobian(&robot, &q0).unwrap();
    let at = |k: f64| -> Joints { std::array::from_fn(|i| q0[i] + 0.01 * k * (i as f64 + 1.0)) };
    let kinds = [
        SampleKind::Fixed,
        SampleKind::Fixed,
        SampleKind::Tracking { jacobian: j },
        SampleKind::Free,
        SampleKind::Free,
        SampleKind::Tracking { jacobian: j },
        SampleKind::Fixed,
    ];
    let samples: Vec<_> = kinds
        .iter()
        .enumerate()
        .map(|(k, &kind)| WindowSample {
            reference: at(k as f64),
            kind,
        })
        .collect();
    let n = samples.len();
    let limits = WindowLimits {
        position: robot.limits_for(LimitSet::Table1),
        velocity: robot.max_velocity().copied(),
        acceleration: robot.max_acceleration().copied(),
        jerk: robot.max_jerk().copied(),
    };
    let settings = WindowSettings {
        deviation_weight: 0.3,
        jerk_weight: 2.0,
        ..WindowSettings::default()
    };
    let w = WindowProblem {
        h: 0.05,
        samples: samples.clone(),
        limits,
    };
    let prog = assemble(&w, &settings).unwrap();
    let full = prog.full();
    // CSC well-formed: sorted rows, P upper triangular.
    for m in [&prog.p, &full.a] {
        for c in 0..m.n {
            let rows = &m.rowval[m.colptr[c]..m.colptr[c + 1]];
            assert!(rows.windows(2).all(|r| r[0] < r[1]), "unsorted column {c}");
        }
    }
    let pd = to_dense(&prog.p);
    for r in 0..pd.len() {
        for c in 0..r {
            assert_eq!(pd[r][c], 0.0, "P not upper triangular at ({r},{c})");
        }
    }
    // Dense reference: the objective kappa (wj |D3 u|^2 + wd |E (u - rho)|^2), evaluated with dense
    // third-difference matrices at random points (fixed samples at their pinned values), against
    // 1/2 x'Px + c'x at x = scaled(q): the two must differ by the same constant at every point.
    let nv = prog.variables();
    let fixed = samples.iter().filter(|s| s.kind == SampleKind::Fixed).count();
    assert_eq!(nv, 6 * (n - fixed + prog.lifted.len()));
    assert!((0..n).all(|t| (samples[t].kind == SampleKind::Fixed) == prog.position_index(0, t).is_none()));
    let mut d3 = vec![vec![0.0; n]; n - 3];
    for t in 0..n - 3 {
        for (a, cf) in [-1.0, 3.0, -3.0, 1.0].iter().enumerate() {
            d3[t][t + a] = *cf;
        }
    }
    let kappa = prog.objective_scale;
    let mut constants = Vec::new();
    for trial in 0..3 {
        let xq: Vec<Joints> = (0..n)
            .map(|k| match samples[k].kind {
                SampleKind::Fixed => samples[k].reference,
                _ => std::array::from_fn(|i| at(k as f64)[i] + 0.003 * ((k * 7 + i * 3 + trial) % 5) as f64),
            })
            .collect();
        // joints() inverts scaled(), and holds fixed samples at their pins exactly
        let back = prog.joints(&prog.scaled(&xq));
        assert!(back
            .iter()
            .zip(&xq)
            .all(|(a, b)| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12)));
        let x = prog.scaled(&xq);
        let mut quad = 0.0;
        for r in 0..nv {
            for c in 0..nv {
                let v = if r <= c { pd[r][c] } else { pd[c][r] };
                quad += 0.5 * x[r] * v * x[c];
            }
        }
        let lin: f64 = prog.c.iter().zip(&x).map(|(a, b)| a * b).sum();
        let mut direct = 0.0;
        for i in 0..6 {
            let u: Vec<f64> = (0..n).map(|t| xq[t][i] / prog.scale[i]).collect();
            for row in &d3 {
                let v: f64 = row.iter().zip(&u).map(|(a, b)| a * b).sum();
                direct += kappa * settings.jerk_weight * v * v;
            }
            for (t, s) in samples.iter().enumerate() {
                if matches!(s.kind, SampleKind::Tracking { .. }) {
                    let rho = s.reference[i] / prog.scale[i];
                    direct += kappa * settings.deviation_weight * (u[t] - rho).powi(2);
                }
            }
        }
        constants.push((direct - (quad + lin), direct.abs().max(1.0)));
        // The scaled point satisfies every lifted jerk's definition (the equality rows).
        let res = prog.residuals(&x);
        for (row, r) in res.iter().enumerate().take(prog.equalities) {
            assert!(r.abs() < 1e-9, "jerk definition row {row}: {r}");
        }
    }
    for &(k, size) in &constants[1..] {
        assert!((k - constants[0].0).abs() <= 1e-9 * size, "{constants:?}");
    }
    let ClarabelZero(zeros) = full.cones[0] else {
        panic!("first cone is the zero cone")
    };
    assert_eq!(zeros, prog.equalities);
    // Free samples 3 and 4: stencils 0..=3 touch them, all lifted.
    assert_eq!(prog.lifted, vec![0, 1, 2, 3]);
    assert_eq!(prog.equalities, 6 * prog.lifted.len());
    // Constraints at the reference (inside every limit): zero rows vanish, the rest are >= 0,
    // and each cone's slack is (eps, 0, 0, 0).
    let r: Vec<Joints> = samples.iter().map(|s| s.reference).collect();
    let xr = prog.scaled(&r);
    let ad = to_dense(&full.a);
    let slack: Vec<f64> = (0..ad.len())
        .map(|row| full.b[row] - (0..nv).map(|c| ad[row][c] * xr[c]).sum::<f64>())
        .collect();
    // The row-major residuals agree with the CSC matrix.
    let residuals = prog.residuals(&xr);
    assert!(slack.iter().zip(&residuals).all(|(a, b)| (a - b).abs() < 1e-12));
    let mut row = 0;
    for cone in &full.cones {
        use clarabel::solver::SupportedConeT::*;
        let d = match cone {
            ZeroConeT(d) => {
                (row..row + d).for_each(|k| assert!(slack[k].abs() < 1e-9));
                *d
            }
            NonnegativeConeT(d) => {
                assert_eq!(*d, prog.inequalities.len());
                (row..row + d).for_each(|k| assert!(slack[k] >= -1e-9, "row {k}: {}", slack[k]));
                *d
            }
            SecondOrderConeT(d) => {
                assert_eq!(*d, 4);
                assert!(slack[row] > 0.0 && (row + 1..row + 4).all(|k| slack[k].abs() < 1e-9));
                *d
            }
            _ => panic!("unexpected cone"),
        };
        row += d;
    }
    assert_eq!(row, full.b.len());
    assert_eq!(prog.cone_tags.len(), 4, "two cones per tracking sample");
    // And the cone rows of a displaced point give J (q - r), by a dense 6x6 product.
    let mut disp = r.clone();
    disp[2][1] += 0.01;
    disp[2][4] -= 0.02;
    let xd = prog.scaled(&disp);
    let dq = nalgebra::Vector6::from_iterator((0..6).map(|i| disp[2][i] - r[2][i]));
    let want = j * dq;
    let cone_rows = full.b.len() - 16; // four cones of 4 rows; the first two belong to sample 2
    for k in 0..3 {
        let s = full.b[cone_rows + 1 + k] - (0..nv).map(|c| ad[cone_rows + 1 + k][c] * xd[c]).sum::<f64>();
        assert!(
            (s.abs() - want[k].abs()).abs() < 1e-12,
            "linear row {k}: {s} vs {}",
            want[k]
        );
        let s = full.b[cone_rows + 5 + k] - (0..nv).map(|c| ad[cone_rows + 5 + k][c] * xd[c]).sum::<f64>();
        assert!((s.abs() - want[3 + k].abs()).abs() < 1e-12, "angular row {k}");
    }
    // A relaxation keeps the pins and exactly the chosen rows and cones, in program order.
    let keep_rows: Vec<bool> = (0..prog.inequalities.len()).map(|k| k % 3 == 0).collect();
    let rel = prog.relaxation(&keep_rows, &[false, true, false, false]);
    let kept: Vec<usize> = (0..prog.equalities)
        .chain(
            (0..prog.inequalities.len())
                .filter(|k| k % 3 == 0)
                .map(|k| prog.equalities + k),
        )
        .chain((0..4).map(|k| prog.equalities + prog.inequalities.len() + 4 + k))
        .collect();
    assert_eq!(rel.a.m, kept.len());
    let rd = to_dense(&rel.a);
    for (new, &old) in kept.iter().enumerate() {
        assert_eq!(rd[new], ad[old], "relaxation row {new} (program row {old})");
        assert_eq!(rel.b[new], full.b[old]);
    }
}

// ---------------------------------------------------------------------------------------------
// Jerk rows: no window is faster than Ruckig.
//
// With three equal pins at each end the window's samples are the control points of a cubic
// B-spline that starts and ends at rest, whose velocity, acceleration and jerk are bounded by the
// samples' first, second and third differences over h, h^2, h^3. A window that solves under
// velocity, acceleration and jerk limits is therefore a jerk-limited rest-to-rest motion of
// duration (n - 3) h (knot 1 to knot n - 2), which can never beat the time-optimal one: Ruckig's.
// ---------------------------------------------------------------------------------------------

fn jerk_window(n: usize, h: f64, d: Joints, v: f64, a: f64, j: f64) -> WindowProblem {
    let pin = |q: Joints| WindowSample {
        reference: q,
        kind: SampleKind::Fixed,
    };
    let free = WindowSample {
        reference: [0.0; 6],
        kind: SampleKind::Free,
    };
    let mut samples = vec![pin([0.0; 6]); 3];
    samples.extend(vec![free; n - 6]);
    samples.extend(vec![pin(d); 3]);
    WindowProblem {
        h,
        samples,
        limits: WindowLimits {
            position: [JointLimit::NONE; 6],
            velocity: Some([v; 6]),
            acceleration: Some([a; 6]),
            jerk: Some([j; 6]),
        },
    }
}

#[test]
fn jerk_limited_windows_never_beat_ruckig_and_hold_the_jerk_bound() {
    use ikpath::trajectory::{rest_to_rest_duration, RateLimits};
    let strategy = (
        prop::array::uniform6(-1.5f64..1.5),
        0.5f64..3.0,
        2.0f64..10.0,
        20.0f64..200.0,
    );
    let counts = std::cell::Cell::new((0usize, 0usize));
    runner(40)
        .run(&strategy, |(d, v, a, j)| {
            let limits = RateLimits {
                velocity: [v; 6],
                acceleration: [a; 6],
                jerk: Some([j; 6]),
            };
            let t_min = rest_to_rest_duration(&limits, &[0.0; 6], &d);
            let h = 0.01;
            // knot 1 to knot n - 2: (n - 3) steps
            let steps_min = (t_min / h).ceil() as usize;
            for (steps, expect_feasible) in [
                (steps_min.saturating_sub(2).max(3), false),
                (steps_min + steps_min / 5 + 6, true),
            ] {
                let w = jerk_window(steps + 3, h, d, v, a, j);
                let sol = solve_window(&w, &WindowSettings::default()).unwrap();
                if steps as f64 * h < t_min {
                    prop_assert!(
                        !sol.status.is_solved(),
                        "{} steps of {} s beat Ruckig's {} s",
                        steps,
                        h,
                        t_min
                    );
                }
                let (mut infeasible, mut feasible) = counts.get();
                if let Some(q) = sol.joints.filter(|_| sol.status.is_solved()) {
                    feasible += 1;
                    for k in 0..q.len() - 3 {
                        for i in 0..6 {
                            let d3 = q[k + 3][i] - 3.0 * q[k + 2][i] + 3.0 * q[k + 1][i] - q[k][i];
                            prop_assert!(
                                d3.abs() / (h * h * h) <= j * (1.0 + 1e-6),
                                "jerk {} > {}",
                                d3.abs() / (h * h * h),
                                j
                            );
                        }
                    }
                } else {
                    infeasible += 1;
                    prop_assert!(
                        !expect_feasible,
                        "{} steps (Ruckig {} s) did not solve: {:?}",
                        steps,
                        t_min,
                        sol.status
                    );
                }
                counts.set((infeasible, feasible));
            }
            Ok(())
        })
        .unwrap();
    let (infeasible, feasible) = counts.get();
    eprintln!("jerk windows: {feasible} solved, {infeasible} infeasible");
    assert!(infeasible > 0 && feasible > 0);
}

// ---------------------------------------------------------------------------------------------
// Linear-solver backends.
// ---------------------------------------------------------------------------------------------

#[test]
fn faer_backend_is_refused_without_the_feature_and_accepted_with_it() {
    let mut s = WindowSettings::default();
    s.solver.linear_solver = LinearSolver::Faer;
    let with_feature = cfg!(feature = "faer-sparse");
    match s.validate() {
        Ok(()) => assert!(with_feature, "faer accepted without the feature"),
        Err(Error::InvalidSetting { field, value, .. }) => {
            assert!(!with_feature, "faer refused with the feature");
            assert_eq!(field, "solver.linear_solver");
            assert_eq!(value, "faer");
        }
        Err(e) => panic!("wrong error: {e}"),
    }
    // The solver entry points validate too: an error, never a panic inside Clarabel.
    let w = rest_to_rest(21, 0.01, 1.0, None);
    assert_eq!(solve_window(&w, &s).is_ok(), cfg!(feature = "faer-sparse"));
    // The always-available backends pass.
    for b in [LinearSolver::Auto, LinearSolver::Qdldl] {
        s.solver.linear_solver = b;
        assert!(s.validate().is_ok(), "{b:?}");
    }
}

/// Solves `w` with QDLDL and with faer and checks they agree to the solver's tolerance: the same
/// status; objectives (scaled units) within twice Clarabel's duality-gap criterion
/// `tol_gap_abs + tol_gap_rel |obj|` (each solve is that close to the optimum); joint values within
/// `sqrt(tol_gap_rel)` of the window's largest joint excursion (an interior-point solution is
/// accurate to about the square root of its objective accuracy, relative to the problem's scale).
#[cfg(feature = "faer-sparse")]
fn backends_agree(w: &WindowProblem, settings: &WindowSettings) {
    let with = |b: LinearSolver| {
        let mut s = settings.clone();
        s.solver.linear_solver = b;
        solve_window(w, &s).unwrap()
    };
    let (q, f) = (with(LinearSolver::Qdldl), with(LinearSolver::Faer));
    assert_eq!(q.status, f.status);
    assert!(q.status.is_solved(), "{:?}", q.status);
    let (oq, of) = (q.objective.unwrap(), f.objective.unwrap());
    let s = &settings.solver;
    let obj_tol = 2.0 * (s.tol_gap_abs + s.tol_gap_rel * oq.abs().max(of.abs()));
    assert!((oq - of).abs() <= obj_tol, "objective {oq} vs {of} (tol {obj_tol:.3e})");
    let (jq, jf) = (q.joints.unwrap(), f.joints.unwrap());
    assert_eq!(jq.len(), jf.len());
    let mut lo = [f64::INFINITY; 6];
    let mut hi = [f64::NEG_INFINITY; 6];
    for v in &jq {
        for i in 0..6 {
            lo[i] = lo[i].min(v[i]);
            hi[i] = hi[i].max(v[i]);
        }
    }
    let scale = (0..6).map(|i| hi[i] - lo[i]).fold(0.0, f64::max).max(1.0);
    let q_tol = s.tol_gap_rel.sqrt() * scale;
    let worst = jq
        .iter()
        .zip(&jf)
        .flat_map(|(a, b)| (0..6).map(move |i| (a[i] - b[i]).abs()))
        .fold(0.0, f64::max);
    eprintln!(
        "qdldl vs faer: {} samples, objective {oq:.12} vs {of:.12}, iterations {} vs {}, max joint difference {worst:.3e} rad (tol {q_tol:.1e})",
        jq.len(),
        q.iterations,
        f.iterations
    );
    assert!(worst <= q_tol, "joint difference {worst:.3e} > {q_tol:.3e}");
}

#[cfg(feature = "faer-sparse")]
#[test]
fn qdldl_and_faer_give_the_same_window_solution() {
    // A velocity-limited rest-to-rest move (limit active) ...
    let (d, total, n) = (1.0, 1.0, 201usize);
    let h = total / (n - 1) as f64;
    let vmax = 0.75 * 1.875 * d / ((n - 5) as f64 * h);
    backends_agree(&rest_to_rest(n, h, d, Some(vmax)), &WindowSettings::default());
}

// ---------------------------------------------------------------------------------------------
// The working-set method against the whole program.
// ---------------------------------------------------------------------------------------------

/// Poses and joints of `q(t) = c + amp sin(w t + phase)`, `n` points `h` apart.
fn smooth_reference(
    robot: &Robot,
    n: usize,
    h: f64,
    c: Joints,
    amp: Joints,
    phase: Joints,
) -> (Vec<Pose>, Vec<Joints>) {
    let joints: Vec<Joints> = (0..n)
        .map(|k| std::array::from_fn(|i| c[i] + amp[i] * (k as f64 * h + phase[i]).sin()))
        .collect();
    let poses = joints.iter().map(|q| fk(robot, q).unwrap()).collect();
    (poses, joints)
}

/// The branch of `q` (the IK branch whose solution is `q`).
fn branch_of(robot: &Robot, pose: &Pose, q: &Joints) -> Option<Branch> {
    let sols = ik(robot, pose).unwrap();
    sols.solutions
        .iter()
        .flatten()
        .find(|s| s.q.iter().zip(q).all(|(a, b)| ikpath::robot::wrap(a - b).abs() < 1e-7))
        .map(|s| s.branch)
}

/// On random wrist-flip windows (random smooth plan, window length, reconfiguration samples and
/// rate limits scaled from loose to infeasible): the working-set solve and the whole-program solve
/// agree on the status; where solved, the working-set point satisfies every row of the whole
/// program (to the feasibility tolerance) and the objectives agree to the gap tolerance, so it is
/// an optimum of the whole program. (The joint values themselves need not agree closely: on a long
/// free run the jerk objective is nearly flat in its slowest modes, whose eigenvalues fall like
/// `m^-6`, and two points within the gap tolerance of the optimum can differ by ~1e-3 rad there.)
#[test]
fn working_set_matches_the_whole_program() {
    let robot = Robot::akb_irv1();
    let strategy = (
        prop::array::uniform6(-0.3f64..0.3),
        prop::array::uniform6(0.0f64..0.15),
        10usize..40,
        0usize..45,
        0.3f64..3.0,
        any::<bool>(),
    );
    let stats = std::cell::Cell::new((0usize, 0usize, 0u32, 0usize));
    runner(80)
        .run(&strategy, |(offset, amp, side, m, rate_scale, survey)| {
            let h = 0.02;
            let n = 2 * side + 2;
            let c = [
                0.2 + offset[0],
                0.3 + offset[1] * 0.5,
                -0.3 + offset[2] * 0.5,
                1.1 + offset[3],
                0.6 + offset[4],
                offset[5],
            ];
            let (poses, plan) = smooth_reference(&robot, n, h, c, amp, [0.0, 1.0, 2.0, 3.0, 4.0, 5.0]);
            let limits = if survey { LimitSet::Survey } else { LimitSet::Table1 };
            let Some(a) = branch_of(&robot, &poses[0], &plan[0]) else {
                return Ok(());
            };
            let flipped: Option<Vec<Joints>> = poses[side + 1..]
                .iter()
                .map(|p| ik(&robot, p).unwrap().get(a.flipped()).map(|s| s.q))
                .collect();
            let Some(flipped) = flipped else { return Ok(()) };
            let mut samples = Vec::new();
            for k in 0..=side {
                let kind = if k < 3 || k == side {
                    SampleKind::Fixed
                } else {
                    SampleKind::Tracking {
                        jacobian: ikpath::kinematics::jacobian(&robot, &plan[k]).unwrap(),
                    }
                };
                samples.push(WindowSample {
                    reference: plan[k],
                    kind,
                });
            }
            samples.extend((0..m).map(|_| WindowSample {
                reference: plan[side],
                kind: SampleKind::Free,
            }));
            for (j, q) in flipped.iter().enumerate() {
                let kind = if j == 0 || j + 3 >= flipped.len() {
                    SampleKind::Fixed
                } else {
                    SampleKind::Tracking {
                        jacobian: ikpath::kinematics::jacobian(&robot, q).unwrap(),
                    }
                };
                samples.push(WindowSample { reference: *q, kind });
            }
            let scale = |r: Option<&[f64; 6]>| r.map(|r| r.map(|v| v * rate_scale));
            let w = WindowProblem {
                h,
                samples,
                limits: WindowLimits {
                    position: robot.limits_for(limits),
                    velocity: scale(robot.max_velocity()),
                    acceleration: scale(robot.max_acceleration()),
                    jerk: scale(robot.max_jerk()),
                },
            };
            let on = WindowSettings::default();
            let mut off = on.clone();
            off.solver.working_set = false;
            let (ws, whole) = (solve_window(&w, &on).unwrap(), solve_window(&w, &off).unwrap());
            prop_assert_eq!(
                ws.status,
                whole.status,
                "working set {:?} vs whole {:?}",
                ws,
                whole.status
            );
            let (mut solved, mut rows, mut rounds, mut relaxed) = stats.get();
            if let (Some(q), Some(o), Some(ow)) = (&ws.joints, ws.objective, whole.objective) {
                let prog = assemble(&w, &on).unwrap();
                let (rs, cs) = prog.slacks(&prog.scaled(q));
                let tol = 10.0 * on.solver.tol_feas;
                for (k, r) in rs.iter().enumerate() {
                    let b = prog.limits[k].max(1.0);
                    prop_assert!(*r >= -tol * b, "row {:?}: slack {}", prog.inequalities[k], r);
                }
                for (k, r) in cs.iter().enumerate() {
                    prop_assert!(*r >= -tol, "cone {:?}: {}", prog.cone_tags[k], r);
                }
                let gap = 2.0 * (on.solver.tol_gap_abs + on.solver.tol_gap_rel * o.abs().max(ow.abs()));
                prop_assert!((o - ow).abs() <= gap, "objective {} vs {} (tol {:e})", o, ow, gap);
                solved += 1;
                rows += ws.rows_solved;
                rounds += ws.rounds;
                relaxed += usize::from(ws.rows_solved < ws.rows_total);
            }
            stats.set((solved, rows, rounds, relaxed));
            Ok(())
        })
        .unwrap();
    let (solved, rows, rounds, relaxed) = stats.get();
    eprintln!(
        "working set: {solved} solved windows ({relaxed} ended on a relaxation), {rows} rows solved in all, \
         {rounds} rounds in all"
    );
    assert!(
        relaxed > 0,
        "no case ended on a relaxation: the generator does not test the working set"
    );
}

/// A window whose samples are all pinned has no variable (Clarabel refuses an empty problem, and
/// panicked on it before this was handled): it is solved, and returns its pins exactly.
#[test]
fn all_pinned_window_is_solved_without_a_solver() {
    let samples: Vec<WindowSample> = (0..6)
        .map(|k| WindowSample {
            reference: [0.1 * k as f64; 6],
            kind: SampleKind::Fixed,
        })
        .collect();
    let w = WindowProblem {
        h: 0.1,
        samples: samples.clone(),
        limits: WindowLimits {
            position: [JointLimit::NONE; 6],
            velocity: Some([1.0; 6]),
            acceleration: Some([1.0; 6]),
            jerk: Some([1.0; 6]),
        },
    };
    let sol = solve_window(&w, &WindowSettings::default()).unwrap();
    assert_eq!(sol.status, Status::Solved);
    assert_eq!((sol.iterations, sol.rows_solved), (0, 0));
    let q = sol.joints.unwrap();
    assert!(q.iter().zip(&samples).all(|(a, s)| *a == s.reference));
}

/// A window whose first working set is empty (no free sample, no interior pin, no rate limit):
/// every variable is minimised out in closed form, no Clarabel call (it panics on an empty
/// problem); the rows left out are still checked, and the answer is the whole program's.
#[test]
fn window_with_an_empty_working_set_is_solved_in_closed_form() {
    let robot = Robot::akb_irv1();
    let q0 = [0.1, 0.2, -0.3, 0.9, 0.5, 0.2];
    let samples: Vec<WindowSample> = (0..30)
        .map(|k| {
            let q: Joints = std::array::from_fn(|i| q0[i] + 0.001 * (k as f64 * 0.3 + i as f64).sin());
            let kind = if !(3..27).contains(&k) {
                SampleKind::Fixed
            } else {
                SampleKind::Tracking {
                    jacobian: ikpath::kinematics::jacobian(&robot, &q).unwrap(),
                }
            };
            WindowSample { reference: q, kind }
        })
        .collect();
    let w = WindowProblem {
        h: 0.02,
        samples,
        limits: WindowLimits {
            position: [JointLimit::NONE; 6],
            velocity: None,
            acceleration: None,
            jerk: None,
        },
    };
    let on = WindowSettings::default();
    let mut off = on.clone();
    off.solver.working_set = false;
    let (ws, whole) = (solve_window(&w, &on).unwrap(), solve_window(&w, &off).unwrap());
    assert_eq!((ws.status, whole.status), (Status::Solved, Status::Solved));
    let (o, ow) = (ws.objective.unwrap(), whole.objective.unwrap());
    assert!(
        (o - ow).abs() <= 2.0 * (on.solver.tol_gap_abs + on.solver.tol_gap_rel * ow.abs()),
        "{o} vs {ow}"
    );
    let prog = assemble(&w, &on).unwrap();
    let (rows, cones) = prog.slacks(&prog.scaled(ws.joints.as_ref().unwrap()));
    assert!(rows.iter().chain(&cones).all(|&r| r >= -1e-9));
}
