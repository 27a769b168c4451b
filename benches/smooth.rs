//! One switch window of the smoother, 6 joints x ~200 samples (target <= 5 ms per solve), the same
//! switch in a default-size window (20 tracking samples per side), and the whole smoothing of a
//! one-switch plan (duration search included). The CPU time per solve is printed too (the machine
//! running the bench may be shared).
//!
//! The window: a wrist-flip reconfiguration (branch `1` -> `1f`) of the AKB-IRV1 on a smooth joint
//! trajectory, sampled at 20 ms, with 80 tracking samples on each side and the reconfiguration
//! samples the duration search found. Clarabel's faer backend is benchmarked on the same two
//! windows only with ikpath's `faer-sparse` feature (it pulls in a second faer, 0.21): entries
//! `*_faer`, after a witness that its status and objective match QDLDL's.
//!
//! Run: `cargo bench --bench smooth -- --warm-up-time 1 --measurement-time 3` (add
//! `--features faer-sparse` for the faer entries).
//!
//! History (2-core build machine). The first form, the whole program (lifted jerks, every row): after
//! dropping the lifted accelerations, leaving out implied rate rows and turning Clarabel's
//! iterative refinement off, 201-sample window 75-81 -> 27-33 ms, 81-sample window 19-21 -> 8.5-8.8
//! ms, one-switch plan with duration search 390-506 -> 146-157 ms; QDLDL against faer then: faer
//! 7-10 % slower. The current form, same windows, load average ~1: banded jerk term on tracking stencils,
//! the rows the tool cones imply left out (4,788 rows in all), a working set (534 rows handed to
//! Clarabel, one round) and condensing of the variables no kept row touches: **201-sample window
//! 3.15 ms** (3.05 ms CPU, 15 iterations), 81-sample window 3.05 ms, one-switch plan with duration
//! search 20.3 ms. The whole program in the new form (`working_set: false`) took 22-25 ms, 20
//! iterations (measured under load), so the working set and condensing give ~7x and the reformulation the rest.
//! Objectives of the two agree to 3e-9 relative (`tests/smooth.rs` checks it on random windows).

use criterion::{criterion_group, criterion_main, Criterion};
use ikpath::kinematics::{fk, ik, jacobian, Branch, Pose};
use ikpath::robot::{Joints, LimitSet, Robot};
use ikpath::smooth::problem::{SampleKind, WindowLimits, WindowProblem, WindowSample};
use ikpath::smooth::{smooth, solve_window, SmoothSettings};
use ikpath::timing::Timing;

const H: f64 = 0.02;

struct Case {
    robot: Robot,
    poses: Vec<Pose>,
    joints: Vec<Joints>,
    labels: Vec<Branch>,
    at: usize,
    settings: SmoothSettings,
}

fn case(window: usize) -> Case {
    let robot = Robot::akb_irv1();
    let n = 2 * window + 2;
    let c = [0.2, 0.3, -0.3, 1.1, 0.6, 0.2];
    let amp = [0.1, 0.05, 0.05, 0.1, 0.1, 0.2];
    let plan_a: Vec<Joints> = (0..n)
        .map(|k| std::array::from_fn(|i| c[i] + amp[i] * (k as f64 * H + i as f64).sin()))
        .collect();
    let poses: Vec<Pose> = plan_a.iter().map(|q| fk(&robot, q).unwrap()).collect();
    let a = Branch::from_label("1").unwrap();
    let at = window + 2; // 1-based: the switch sits in the middle
    let mut joints = plan_a.clone();
    let mut labels = vec![a; n];
    for k in at - 1..n {
        joints[k] = ik(&robot, &poses[k]).unwrap().get(a.flipped()).unwrap().q;
        labels[k] = a.flipped();
    }
    let settings = SmoothSettings {
        timing: Timing {
            duration: Some((n - 1) as f64 * H),
            tool_speed: 0.1,
        },
        window,
        ..SmoothSettings::default()
    };
    Case {
        robot,
        poses,
        joints,
        labels,
        at,
        settings,
    }
}

/// The window `smooth` builds for this case with `m` reconfiguration samples.
fn window_problem(c: &Case, m: usize) -> WindowProblem {
    let (sk, sk1) = (c.at - 2, c.at - 1);
    let n = c.joints.len();
    let mut samples = Vec::new();
    for k in 0..=sk {
        let kind = if k < 3 || k == sk {
            SampleKind::Fixed
        } else {
            SampleKind::Tracking {
                jacobian: jacobian(&c.robot, &c.joints[k]).unwrap(),
            }
        };
        samples.push(WindowSample {
            reference: c.joints[k],
            kind,
        });
    }
    for _ in 0..m {
        samples.push(WindowSample {
            reference: c.joints[sk],
            kind: SampleKind::Free,
        });
    }
    for k in sk1..n {
        let kind = if k == sk1 || k + 3 >= n {
            SampleKind::Fixed
        } else {
            SampleKind::Tracking {
                jacobian: jacobian(&c.robot, &c.joints[k]).unwrap(),
            }
        };
        samples.push(WindowSample {
            reference: c.joints[k],
            kind,
        });
    }
    WindowProblem {
        h: H,
        samples,
        limits: WindowLimits {
            position: c.robot.limits_for(LimitSet::Table1),
            velocity: c.robot.max_velocity().copied(),
            acceleration: c.robot.max_acceleration().copied(),
        },
    }
}

fn bench(cr: &mut Criterion) {
    let c = case(80);
    let r = smooth(
        &c.robot,
        LimitSet::Table1,
        &c.poses,
        &c.joints,
        &c.labels,
        &[c.at],
        &c.settings,
    )
    .unwrap();
    let sw = &r.summary.switches[0];
    let w = window_problem(&c, sw.samples);
    let sol = solve_window(&w, &c.settings).unwrap();
    // Correctness witness next to the timing.
    eprintln!(
        "window: {} samples x 6 joints ({} reconfiguration), status {:?}, {} iterations, clarabel solve {:.2} ms; \
         full smooth: {} attempts, +{:.2} s, limits_ok {}",
        w.samples.len(),
        sw.samples,
        sol.status,
        sol.iterations,
        sol.solve_time_s * 1e3,
        sw.attempts,
        sw.added_duration,
        r.summary.verified.limits_ok
    );
    // CPU time per solve (the machine is shared, so wall time alone overstates the cost).
    let reps = 10;
    let (cpu0, wall0) = (thread_cpu_ns(), std::time::Instant::now());
    for _ in 0..reps {
        std::hint::black_box(solve_window(&w, &c.settings).unwrap());
    }
    let (cpu1, wall) = (thread_cpu_ns(), wall0.elapsed().as_secs_f64());
    if let (Some(a), Some(b)) = (cpu0, cpu1) {
        eprintln!(
            "window solve: {:.2} ms CPU, {:.2} ms wall per solve (mean of {reps})",
            (b - a) as f64 / reps as f64 * 1e-6,
            wall / reps as f64 * 1e3
        );
    }
    let mut g = cr.benchmark_group("smooth_window");
    g.sample_size(20);
    g.bench_function("6x201_qdldl", |b| {
        b.iter(|| std::hint::black_box(solve_window(&w, &c.settings).unwrap()))
    });
    // The default window (20 tracking samples per side) with the same reconfiguration samples.
    let c20 = case(SmoothSettings::default().window);
    let w20 = window_problem(&c20, sw.samples);
    let sol20 = solve_window(&w20, &c.settings).unwrap();
    eprintln!(
        "default-size window: {} samples, status {:?}, {} iterations",
        w20.samples.len(),
        sol20.status,
        sol20.iterations
    );
    g.bench_function("6x81_default_window", |b| {
        b.iter(|| std::hint::black_box(solve_window(&w20, &c.settings).unwrap()))
    });
    #[cfg(feature = "faer-sparse")]
    faer_backend(
        &mut g,
        &[("6x201", &w, &sol), ("6x81_default_window", &w20, &sol20)],
        &c.settings,
    );
    g.finish();
    let mut g = cr.benchmark_group("smooth_plan");
    g.sample_size(10);
    g.bench_function("one_switch_with_duration_search", |b| {
        b.iter(|| {
            std::hint::black_box(
                smooth(
                    &c.robot,
                    LimitSet::Table1,
                    &c.poses,
                    &c.joints,
                    &c.labels,
                    &[c.at],
                    &c.settings,
                )
                .unwrap(),
            )
        })
    });
    g.finish();
}

/// With `--features faer-sparse`: the same windows with Clarabel's faer LDL. Witness first: the
/// status equals QDLDL's and the objective (scaled units) agrees within twice Clarabel's
/// duality-gap criterion `tol_gap_abs + tol_gap_rel |obj|`; then the CPU and wall time per solve of
/// both backends, measured alternately, and a criterion entry `<name>_faer` next to QDLDL's.
#[cfg(feature = "faer-sparse")]
fn faer_backend(
    g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    windows: &[(&str, &WindowProblem, &ikpath::smooth::WindowSolution)],
    settings: &SmoothSettings,
) {
    use ikpath::smooth::LinearSolver;
    let with = |b: LinearSolver| {
        let mut s = settings.clone();
        s.solver.linear_solver = b;
        s
    };
    let (qdldl, faer, auto) = (
        with(LinearSolver::Qdldl),
        with(LinearSolver::Faer),
        with(LinearSolver::Auto),
    );
    for &(name, w, base) in windows {
        let q = solve_window(w, &qdldl).unwrap();
        let f = solve_window(w, &faer).unwrap();
        let a = solve_window(w, &auto).unwrap();
        let (oq, of) = (q.objective.unwrap(), f.objective.unwrap());
        let tol = 2.0 * (qdldl.solver.tol_gap_abs + qdldl.solver.tol_gap_rel * oq.abs().max(of.abs()));
        assert_eq!(q.status, f.status, "{name}: status");
        assert!(
            (oq - of).abs() <= tol,
            "{name}: objective qdldl {oq} vs faer {of} (tol {tol:.1e})"
        );
        eprintln!(
            "{name}: status {:?}; objective qdldl {oq:.12}, faer {of:.12} (|diff| {:.1e} <= {tol:.1e}); \
             iterations qdldl {}, faer {}; auto = qdldl bit for bit: {}",
            f.status,
            (oq - of).abs(),
            q.iterations,
            f.iterations,
            a.objective == q.objective && a.joints == q.joints && base.objective == q.objective
        );
        let reps = 10;
        for (label, s) in [("qdldl", &qdldl), ("faer", &faer), ("qdldl", &qdldl), ("faer", &faer)] {
            let (cpu0, wall0) = (thread_cpu_ns(), std::time::Instant::now());
            for _ in 0..reps {
                std::hint::black_box(solve_window(w, s).unwrap());
            }
            let (cpu1, wall) = (thread_cpu_ns(), wall0.elapsed().as_secs_f64());
            if let (Some(a), Some(b)) = (cpu0, cpu1) {
                eprintln!(
                    "{name} {label}: {:.2} ms CPU, {:.2} ms wall per solve (mean of {reps})",
                    (b - a) as f64 / reps as f64 * 1e-6,
                    wall / reps as f64 * 1e3
                );
            }
        }
        g.bench_function(format!("{name}_faer"), |b| {
            b.iter(|| std::hint::black_box(solve_window(w, &faer).unwrap()))
        });
    }
}

/// CPU time of the calling thread, nanoseconds, from `/proc/thread-self/schedstat` (Linux);
/// `None` elsewhere.
fn thread_cpu_ns() -> Option<u64> {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()?
        .split_whitespace()
        .next()?
        .parse()
        .ok()
}

criterion_group!(benches, bench);
criterion_main!(benches);
