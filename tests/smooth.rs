//! Known-answer problems for the smoother (Drake style), assembly against a dense reference, and
//! seeded stress tests on switching plans built from FK/IK of smooth joint trajectories.
//!
//! Case count and seed come from the environment (`IKPATH_CASES`, `IKPATH_SEED`).

// Index loops mirror the formulas they check (dense matrices, finite differences).
#![allow(clippy::needless_range_loop)]

use clarabel::solver::SupportedConeT::ZeroConeT as ClarabelZero;
use ikpath::error::Error;
use ikpath::kinematics::{fk, ik, Branch, Pose};
use ikpath::robot::{JointLimit, Joints, LimitSet, Robot};
use ikpath::smooth::problem::{assemble, SampleKind, WindowLimits, WindowProblem, WindowSample};
use ikpath::smooth::{
    reconfigurations, smooth, solve_window, write_csv, LinearSolver, SampleRole, SmoothResult, SmoothSettings, Status,
};
use ikpath::timing::Timing;
use ikpath::tol;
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
        let sol = solve_window(&rest_to_rest(n, h, d, None), &SmoothSettings::default()).unwrap();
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
    let sol = solve_window(&rest_to_rest(n, h, d, Some(vmax)), &SmoothSettings::default()).unwrap();
    assert_eq!(sol.status, Status::Solved);
    let q = sol.joints.unwrap();
    let peak = q
        .windows(2)
        .map(|w| ((w[1][0] - w[0][0]) / h).abs())
        .fold(0.0, f64::max);
    assert!(
        peak <= vmax * (1.0 + tol::SMOOTH_RATE_SLACK),
        "peak {peak} > limit {vmax}"
    );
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
        solve_window(&w, &SmoothSettings::default()).unwrap().status,
        Status::Infeasible
    );
    // A velocity limit of exactly 0 is a valid (infeasible) program, not a panic or an error.
    let w = rest_to_rest(21, 0.01, 1.0, Some(0.0));
    assert_eq!(
        solve_window(&w, &SmoothSettings::default()).unwrap().status,
        Status::Infeasible
    );
    // An iteration limit is a status too.
    let mut s = SmoothSettings::default();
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
    };
    let settings = SmoothSettings {
        deviation_weight: 0.3,
        jerk_weight: 2.0,
        ..SmoothSettings::default()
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
// Plans built from smooth joint trajectories.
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

fn settings_for(n: usize, h: f64) -> SmoothSettings {
    SmoothSettings {
        timing: Timing {
            duration: Some((n - 1) as f64 * h),
            tool_speed: 0.1,
        },
        ..SmoothSettings::default()
    }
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

#[test]
fn quadratic_reference_through_a_null_window_is_unchanged() {
    // A "reconfiguration" with no jump around a reference with zero third differences: the
    // reference is the unique optimum (objective 0), so the smoother must return it.
    let robot = Robot::akb_irv1();
    let (n, h) = (60usize, 0.02);
    let joints: Vec<Joints> = (0..n)
        .map(|k| {
            let t = k as f64 * h;
            std::array::from_fn(|i| [0.1, 0.3, -0.2, 0.8, 0.5, 0.1][i] + 0.1 * t + 0.05 * t * t * (i as f64 - 2.0))
        })
        .collect();
    let poses: Vec<Pose> = joints.iter().map(|q| fk(&robot, q).unwrap()).collect();
    let labels = vec![Branch::PAPER[0]; n];
    let r = smooth(
        &robot,
        LimitSet::Table1,
        &poses,
        &joints,
        &labels,
        &[31],
        &settings_for(n, h),
    )
    .unwrap();
    assert_eq!(r.summary.switches.len(), 1);
    assert_eq!(r.summary.switches[0].status, Status::Solved);
    assert_eq!(r.summary.switches[0].samples, 0);
    assert_eq!(r.trajectory.samples.len(), n);
    for (s, q) in r.trajectory.samples.iter().zip(&joints) {
        for i in 0..6 {
            assert!(
                (s.q[i] - q[i]).abs() < 1e-6,
                "{} joint {i}: {} vs {}",
                s.time,
                s.q[i],
                q[i]
            );
        }
    }
    assert!(r.summary.verified.limits_ok);
    // And with no reconfiguration at all, the output is the reference, bit for bit.
    let r = smooth(
        &robot,
        LimitSet::Table1,
        &poses,
        &joints,
        &labels,
        &[],
        &settings_for(n, h),
    )
    .unwrap();
    assert!(r.trajectory.samples.iter().zip(&joints).all(|(s, q)| s.q == *q));
}

/// Checks a smoothing result against the plan it came from: verified limits, tool deviation,
/// untouched samples outside the windows, the role / segment bookkeeping and the duration search.
fn check_result(r: &SmoothResult, joints: &[Joints], at: &[usize], window: usize) {
    let v = &r.summary.verified;
    assert!(r.summary.all_solved, "{:?}", r.summary.switches);
    assert!(v.velocity_ok && v.acceleration_ok && v.position_ok, "{v:?}");
    assert!(
        v.tool_deviation_ok,
        "tool deviation {} m, {} rad",
        v.max_tool_position_deviation_m, v.max_tool_orientation_deviation_rad
    );
    let samples = &r.trajectory.samples;
    // Every point appears once, in order; reconfiguration samples sit between at - 1 and at.
    let points: Vec<usize> = samples
        .iter()
        .filter_map(|s| match s.role {
            SampleRole::Tracking { point } => Some(point),
            _ => None,
        })
        .collect();
    assert_eq!(points, (1..=joints.len()).collect::<Vec<_>>());
    let added: usize = r.summary.switches.iter().map(|s| s.samples).sum();
    assert_eq!(samples.len(), joints.len() + added);
    // Samples farther than `window` points from every reconfiguration are the plan's own values.
    for s in samples {
        if let SampleRole::Tracking { point } = s.role {
            let far = at.iter().all(|&a| point + window < a - 1 || point > a + window);
            if far {
                assert_eq!(s.q, joints[point - 1], "point {point} changed outside every window");
            }
        }
    }
    // Switch end points are the plan's joint vectors (the tool is on the path there).
    for &a in at {
        for p in [a - 1, a] {
            let s = samples
                .iter()
                .find(|s| s.role == SampleRole::Tracking { point: p })
                .unwrap();
            assert!(s.q.iter().zip(&joints[p - 1]).all(|(x, y)| (x - y).abs() < 1e-7));
        }
    }
    // Segments: even while tracking, 2j - 1 inside the j-th reconfiguration, non-decreasing.
    assert!(samples.windows(2).all(|w| w[0].segment <= w[1].segment));
    for s in samples {
        if let SampleRole::Reconfiguration { at: a } = s.role {
            let j = at.iter().position(|&x| x == a).unwrap() + 1;
            assert_eq!(s.segment, 2 * j - 1);
        }
    }
    for s in &r.summary.switches {
        assert!(s.verified.limits_ok, "switch at {}: {:?}", s.at, s.verified);
        // A window's maxima cannot exceed the whole trajectory's.
        assert!((0..6).all(|i| s.verified.max_abs_acceleration[i] <= v.max_abs_acceleration[i]));
        assert!(s.samples >= s.lower_bound_samples);
        assert!((s.added_duration - s.samples as f64 * r.summary.h).abs() < 1e-12);
    }
}

#[test]
fn wrist_flip_switch_is_smoothed_within_every_limit() {
    let robot = Robot::akb_irv1();
    let (n, h) = (80usize, 0.02);
    let (poses, plan_a) = smooth_reference(
        &robot,
        n,
        h,
        [0.2, 0.3, -0.3, 1.1, 0.6, 0.2],
        [0.1, 0.05, 0.05, 0.1, 0.1, 0.2],
        [0.0, 1.0, 2.0, 0.5, 0.3, 0.0],
    );
    let a = branch_of(&robot, &poses[0], &plan_a[0]).unwrap();
    let b = a.flipped();
    let k_switch = 40usize; // 1-based arrival point
    let mut joints = plan_a.clone();
    let mut labels = vec![a; n];
    for k in k_switch - 1..n {
        let s = ik(&robot, &poses[k]).unwrap();
        joints[k] = s.get(b).unwrap().q;
        labels[k] = b;
        assert!(robot.within_limits(&joints[k], LimitSet::Table1));
    }
    let at = reconfigurations(&labels, &joints, None);
    assert_eq!(at, vec![k_switch]);
    let settings = settings_for(n, h);
    let r = smooth(&robot, LimitSet::Table1, &poses, &joints, &labels, &at, &settings).unwrap();
    check_result(&r, &joints, &at, settings.window);
    // The duration search is tight: one sample fewer does not solve.
    let m = r.summary.switches[0].samples;
    if m > r.summary.switches[0].lower_bound_samples {
        let fewer = SmoothSettings {
            max_reconfiguration_samples: m - 1,
            ..settings.clone()
        };
        let r2 = smooth(&robot, LimitSet::Table1, &poses, &joints, &labels, &at, &fewer).unwrap();
        assert!(!r2.summary.switches[0].status.is_solved());
        assert!(!r2.summary.all_solved);
    }
    eprintln!(
        "flip switch: {} samples, +{:.3} s, {} iterations; tool deviation {:.3e} m / {:.3e} rad",
        m,
        r.summary.switches[0].added_duration,
        r.summary.switches[0].iterations,
        r.summary.verified.max_tool_position_deviation_m,
        r.summary.verified.max_tool_orientation_deviation_rad
    );
    // CSV: header, one row per sample, the documented columns.
    let mut out = Vec::new();
    write_csv(&r.trajectory, &mut out).unwrap();
    let text = String::from_utf8(out).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "time,q1,q2,q3,q4,q5,q6,segment");
    assert_eq!(lines.len(), r.trajectory.samples.len() + 1);
    assert!(lines[1..].iter().all(|l| l.split(',').count() == 8));
    let last: Vec<f64> = lines[lines.len() - 1].split(',').map(|v| v.parse().unwrap()).collect();
    assert_eq!(last[7], 2.0);
    assert_eq!(last[0], r.summary.duration);
}

#[test]
fn two_close_switches_share_the_path_without_overlap() {
    // Flip at point 30 and back at point 42: the windows (20 points each side) would overlap; the
    // second may not reach back past the first's arrival point.
    let robot = Robot::akb_irv1();
    let (n, h) = (90usize, 0.02);
    let (poses, plan_a) = smooth_reference(
        &robot,
        n,
        h,
        [0.2, 0.3, -0.3, 1.1, 0.6, 0.2],
        [0.1, 0.05, 0.05, 0.1, 0.1, 0.2],
        [0.0, 1.0, 2.0, 0.5, 0.3, 0.0],
    );
    let a = branch_of(&robot, &poses[0], &plan_a[0]).unwrap();
    let mut joints = plan_a.clone();
    let mut labels = vec![a; n];
    for k in 29..41 {
        joints[k] = ik(&robot, &poses[k]).unwrap().get(a.flipped()).unwrap().q;
        labels[k] = a.flipped();
    }
    let at = reconfigurations(&labels, &joints, None);
    assert_eq!(at, vec![30, 42]);
    let settings = settings_for(n, h);
    let r = smooth(&robot, LimitSet::Table1, &poses, &joints, &labels, &at, &settings).unwrap();
    check_result(&r, &joints, &at, settings.window);
    assert_eq!(r.trajectory.samples.last().unwrap().segment, 4);
}

#[test]
fn random_switching_plans_hold_every_limit() {
    let robot = Robot::akb_irv1();
    let worst = std::cell::Cell::new((0.0f64, 0.0f64));
    let strategy = (
        prop::array::uniform6(-0.4f64..0.4),
        prop::array::uniform6(0.0f64..0.15),
        prop::array::uniform6(0.0f64..std::f64::consts::TAU),
        any::<bool>(),
        25usize..55,
    );
    runner(10)
        .run(&strategy, |(offset, amp, phase, elbow, k_switch)| {
            let (n, h) = (80usize, 0.02);
            // Around a pose with the wrist bent (q5 away from 0) and q4 large enough for a flip.
            let c = [
                0.2 + offset[0],
                0.3 + offset[1] * 0.5,
                -0.3 + offset[2] * 0.5,
                1.2 + offset[3] * 0.3,
                0.7 + offset[4],
                offset[5],
            ];
            let (poses, plan_a) = smooth_reference(&robot, n, h, c, amp, phase);
            let limits = if elbow { LimitSet::Survey } else { LimitSet::Table1 };
            prop_assume!(plan_a.iter().all(|q| robot.within_limits(q, limits)));
            let Some(a) = branch_of(&robot, &poses[0], &plan_a[0]) else {
                return Ok(());
            };
            prop_assume!(plan_a
                .iter()
                .zip(&poses)
                .all(|(q, p)| branch_of(&robot, p, q) == Some(a)));
            let b = if elbow { Branch::ALL[a.index() ^ 1] } else { a.flipped() };
            let mut joints = plan_a.clone();
            let mut labels = vec![a; n];
            for k in k_switch - 1..n {
                let Some(s) = ik(&robot, &poses[k]).unwrap().get(b).copied() else {
                    return Ok(());
                };
                prop_assume!(robot.within_limits(&s.q, limits));
                joints[k] = s.q;
                labels[k] = b;
            }
            // The new branch must itself be a smooth reference (no same-label jumps).
            let bound = ikpath::timing::continuity_bound(&robot, h).unwrap();
            let at = reconfigurations(&labels, &joints, bound);
            prop_assume!(at == vec![k_switch]);
            let settings = settings_for(n, h);
            let r = smooth(&robot, limits, &poses, &joints, &labels, &at, &settings).unwrap();
            check_result(&r, &joints, &at, settings.window);
            let v = &r.summary.verified;
            let w = worst.get();
            worst.set((
                w.0.max(v.max_tool_position_deviation_m / settings.max_position_deviation),
                w.1.max(v.max_tool_orientation_deviation_rad / settings.max_orientation_deviation),
            ));
            Ok(())
        })
        .unwrap();
    let w = worst.get();
    eprintln!(
        "worst true-FK deviation / bound: position {:.4}, orientation {:.4}",
        w.0, w.1
    );
}

#[test]
fn hopeless_settings_give_a_status_not_a_panic() {
    // A robot that can barely move: the reconfiguration never fits in the allowed samples.
    let akb = Robot::akb_irv1();
    let slow = Robot::new(
        "slow",
        "test",
        *akb.dh().unwrap(),
        *akb.limits(),
        ikpath::robot::Rates {
            velocity: Some([1e-3; 6]),
            acceleration: Some([1e-2; 6]),
            jerk: None,
        },
    )
    .unwrap();
    let (n, h) = (40usize, 0.02);
    let (poses, plan_a) = smooth_reference(&akb, n, h, [0.2, 0.3, -0.3, 1.1, 0.6, 0.2], [0.0; 6], [0.0; 6]);
    let a = branch_of(&akb, &poses[0], &plan_a[0]).unwrap();
    let mut joints = plan_a.clone();
    let mut labels = vec![a; n];
    for k in 20..n {
        joints[k] = ik(&akb, &poses[k]).unwrap().get(a.flipped()).unwrap().q;
        labels[k] = a.flipped();
    }
    let settings = SmoothSettings {
        max_reconfiguration_samples: 30,
        ..settings_for(n, h)
    };
    let r = smooth(&slow, LimitSet::Table1, &poses, &joints, &labels, &[21], &settings).unwrap();
    let s = &r.summary.switches[0];
    assert!(!s.status.is_solved(), "{s:?}");
    assert_eq!(s.status, Status::Infeasible);
    assert!(!r.summary.all_solved && !r.summary.verified.limits_ok);
    assert_eq!(r.trajectory.samples.len(), n + s.samples);
    // Bad calls are errors, not statuses.
    assert!(smooth(&akb, LimitSet::Table1, &poses, &joints, &labels, &[1], &settings).is_err());
    assert!(smooth(&akb, LimitSet::Table1, &poses, &joints[1..], &labels, &[], &settings).is_err());
    let bad = SmoothSettings { window: 1, ..settings };
    assert!(smooth(&akb, LimitSet::Table1, &poses, &joints, &labels, &[], &bad).is_err());
}

// ---------------------------------------------------------------------------------------------
// Linear-solver backends.
// ---------------------------------------------------------------------------------------------

#[test]
fn faer_backend_is_refused_without_the_feature_and_accepted_with_it() {
    let mut s = SmoothSettings::default();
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
fn backends_agree(w: &WindowProblem, settings: &SmoothSettings) {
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
    backends_agree(&rest_to_rest(n, h, d, Some(vmax)), &SmoothSettings::default());
    // ... and a wrist-flip switch smoothed end to end (tool-deviation cones, every limit).
    let robot = Robot::akb_irv1();
    let (n, h) = (80usize, 0.02);
    let (poses, plan_a) = smooth_reference(
        &robot,
        n,
        h,
        [0.2, 0.3, -0.3, 1.1, 0.6, 0.2],
        [0.1, 0.05, 0.05, 0.1, 0.1, 0.2],
        [0.0, 1.0, 2.0, 0.5, 0.3, 0.0],
    );
    let a = branch_of(&robot, &poses[0], &plan_a[0]).unwrap();
    let mut joints = plan_a.clone();
    let mut labels = vec![a; n];
    for k in 39..n {
        joints[k] = ik(&robot, &poses[k]).unwrap().get(a.flipped()).unwrap().q;
        labels[k] = a.flipped();
    }
    let run = |b: LinearSolver| {
        let mut s = settings_for(n, h);
        s.solver.linear_solver = b;
        smooth(&robot, LimitSet::Table1, &poses, &joints, &labels, &[40], &s).unwrap()
    };
    let (rq, rf) = (run(LinearSolver::Qdldl), run(LinearSolver::Faer));
    let (sq, sf) = (&rq.summary.switches[0], &rf.summary.switches[0]);
    assert_eq!((sq.status, sq.samples), (sf.status, sf.samples));
    assert!(rq.summary.verified.limits_ok && rf.summary.verified.limits_ok);
    let worst = rq
        .trajectory
        .samples
        .iter()
        .zip(&rf.trajectory.samples)
        .flat_map(|(a, b)| (0..6).map(move |i| (a.q[i] - b.q[i]).abs()))
        .fold(0.0, f64::max);
    eprintln!(
        "wrist flip, qdldl vs faer: {} samples each, max joint difference {worst:.3e} rad",
        rq.trajectory.samples.len()
    );
    assert!(
        worst <= SmoothSettings::default().solver.tol_gap_rel.sqrt() * std::f64::consts::PI,
        "{worst:.3e}"
    );
}

// ---------------------------------------------------------------------------------------------
// The working-set method against the whole program.
// ---------------------------------------------------------------------------------------------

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
                },
            };
            let on = SmoothSettings::default();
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
        },
    };
    let sol = solve_window(&w, &SmoothSettings::default()).unwrap();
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
        },
    };
    let on = SmoothSettings::default();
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
