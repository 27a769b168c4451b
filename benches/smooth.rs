//! The executed trajectory of a plan, end to end, and its parts.
//!
//! - `smooth/exp4_survey_c8`: what `ikpath smooth --experiment 4 --limits survey --candidates 8`
//!   does (target <= 100 ms): availability of the 1000 points, the exact plan, and its trajectory
//!   (every tracking segment timed, every reconfiguration a Ruckig motion or a verified blend,
//!   sampled at 250 Hz and verified on every sample). Experiment 4 leaves points 1-8 uncovered
//!   under the survey limits, so the trajectory is that of the covered stretch 9-1000, as the report
//!   executes it. `exp4_trajectory` times the trajectory alone (the plan given), `exp4_no_blend`
//!   the same with every reconfiguration stopping.
//! - `reconfiguration/ruckig_rest_to_rest`: Ruckig's own calculation of one of those
//!   reconfigurations (the peer of the closed form beside it, `closed_form_duration`, which the
//!   time criterion uses as an edge cost; `closed_form_precomputed` with the limits' constants kept,
//!   `motion_time::RestToRest`).
//! - `smooth_window/6xN`: one blend window program (a wrist flip with jerk limits at the blend's
//!   default 20 ms knots, 40 tracking samples per side: about N = 150 samples).
//!
//! Each entry prints its correctness witness first (verification verdict, durations, Ruckig against
//! the closed form). Run: `cargo bench --bench smooth -- --warm-up-time 1 --measurement-time 3`.

use criterion::{criterion_group, criterion_main, Criterion};
use ikpath::candidates::{Availability, CandidateSet};
use ikpath::kinematics::{fk, ik, jacobian, Branch};
use ikpath::path::{experiments, ToolPath};
use ikpath::plan::Timing;
use ikpath::plan::{plan, Criterion as PlanCriterion, Exact, Plan, PlanSettings, Problem};
use ikpath::robot::{Joints, LimitSet, Robot};
use ikpath::trajectory::window::{solve_window, WindowSettings};
use ikpath::trajectory::window::{SampleKind, WindowLimits, WindowProblem, WindowSample};
use ikpath::trajectory::Motion;
use ikpath::trajectory::{self, Settings, Trajectory};
use ikpath::trajectory::{rest_to_rest_duration, stop_resume_time, RateLimits, RestToRest};

/// The trajectory of the covered stretch of a plan (the whole path when it is feasible).
fn covered_trajectory(
    robot: &Robot,
    path: &ToolPath,
    av: &Availability,
    ps: &PlanSettings,
    plan: &Plan,
    settings: &Settings,
) -> Trajectory {
    let first = plan.points().iter().position(Option::is_some).unwrap();
    let last = plan.points().iter().rposition(Option::is_some).unwrap();
    let sub_av = Availability::new(av.set(), av.points()[first..=last].to_vec()).unwrap();
    let choice = plan.choice()[first..=last].to_vec();
    let sub_plan = Plan::from_choice(plan.strategy.clone(), &sub_av, ps, choice).unwrap();
    let sub_path = ToolPath::new("covered", path.poses()[first..=last].to_vec()).unwrap();
    trajectory::from_plan(robot, LimitSet::Survey, &sub_path, &sub_plan, ps, settings).unwrap()
}

/// `ikpath smooth` on Experiment 4: availability, exact plan, trajectory of the covered stretch.
fn exp4(robot: &Robot, path: &ToolPath, settings: &Settings) -> Trajectory {
    let av = Availability::compute(robot, path, LimitSet::Survey, CandidateSet::All8).unwrap();
    let dt = Timing::default().time_step(path).unwrap();
    let ps = PlanSettings::for_robot(robot, LimitSet::Survey, PlanCriterion::Label, Some(dt)).unwrap();
    let exact = plan(&Exact::default(), &Problem::new(&av, &ps)).unwrap();
    covered_trajectory(robot, path, &av, &ps, &exact, settings)
}

/// A wrist-flip window (branch `1` -> `1f`) on a smooth joint trajectory, 20 ms knots: `side`
/// tracking samples per side (3 pinned at each end and one at each side of the switch) and free
/// samples for 1.3 times Ruckig's rest-to-rest time of the flip, under the AKB-IRV1's rates with jerk.
fn wrist_flip_window(robot: &Robot, side: usize) -> WindowProblem {
    let h = 0.02;
    let c = [0.2, 0.3, -0.3, 1.1, 0.6, 0.2];
    let amp = [0.1, 0.05, 0.05, 0.1, 0.1, 0.2];
    let q: Vec<Joints> = (0..2 * side)
        .map(|k| std::array::from_fn(|i| c[i] + amp[i] * (k as f64 * h + i as f64).sin()))
        .collect();
    let a = Branch::from_label("1").unwrap();
    let flip = |q: &Joints| ik(robot, &fk(robot, q).unwrap()).unwrap().get(a.flipped()).unwrap().q;
    let rates = RateLimits::of_robot(robot).unwrap();
    let free_count = (1.3 * rest_to_rest_duration(&rates, &q[side - 1], &flip(&q[side])) / h).ceil() as usize;
    let mut samples = Vec::new();
    for (k, qk) in q.iter().enumerate() {
        let reference = if k < side { *qk } else { flip(qk) };
        let pinned = k < 3 || k + 3 >= 2 * side || k == side - 1 || k == side;
        let kind = if pinned {
            SampleKind::Fixed
        } else {
            SampleKind::Tracking {
                jacobian: jacobian(robot, &reference).unwrap(),
            }
        };
        samples.push(WindowSample { reference, kind });
        if k == side - 1 {
            let free = WindowSample {
                reference,
                kind: SampleKind::Free,
            };
            samples.extend(std::iter::repeat(free).take(free_count));
        }
    }
    WindowProblem {
        h,
        samples,
        limits: WindowLimits {
            position: robot.limits_for(LimitSet::Table1),
            velocity: robot.max_velocity().copied(),
            acceleration: robot.max_acceleration().copied(),
            jerk: robot.max_jerk().copied(),
        },
    }
}

fn bench(cr: &mut Criterion) {
    let robot = Robot::akb_irv1();
    let path = experiments::experiment(4, 1000).unwrap();
    let settings = Settings::default();
    // Witness: the trajectory verifies; what the blends saved.
    let traj = exp4(&robot, &path, &settings);
    let s = traj.summary();
    let blends = s
        .reconfigurations
        .iter()
        .filter(|r| r.method == trajectory::Method::Blend)
        .count();
    eprintln!(
        "exp4 (points 9-1000): {} reconfigurations ({} blended), duration {:.3} s (stopping at all: {:.3} s), \
         {} samples, verified {}",
        s.reconfigurations.len(),
        blends,
        s.duration,
        s.stop_duration,
        s.samples,
        s.verified.ok
    );
    assert!(s.verified.ok, "{:?}", s.verified.failures);
    let mut g = cr.benchmark_group("smooth");
    g.sample_size(10);
    g.bench_function("exp4_survey_c8", |b| {
        b.iter(|| std::hint::black_box(exp4(&robot, &path, &settings)))
    });
    let av = Availability::compute(&robot, &path, LimitSet::Survey, CandidateSet::All8).unwrap();
    let dt = Timing::default().time_step(&path).unwrap();
    let ps = PlanSettings::for_robot(&robot, LimitSet::Survey, PlanCriterion::Label, Some(dt)).unwrap();
    let exact = plan(&Exact::default(), &Problem::new(&av, &ps)).unwrap();
    g.bench_function("exp4_trajectory", |b| {
        b.iter(|| std::hint::black_box(covered_trajectory(&robot, &path, &av, &ps, &exact, &settings)))
    });
    let mut stop_only = settings.clone();
    stop_only.blend.enabled = false;
    g.bench_function("exp4_no_blend", |b| {
        b.iter(|| std::hint::black_box(covered_trajectory(&robot, &path, &av, &ps, &exact, &stop_only)))
    });
    g.finish();

    // One of Experiment 4's reconfigurations: Ruckig against the closed form.
    let rates = RateLimits::of_robot(&robot).unwrap();
    let segments: Vec<_> = traj.tracking_segments().collect();
    let (from, to) = (segments[0].state(segments[0].duration()).q, segments[1].state(0.0).q);
    let m = Motion::rest_to_rest(&rates, &from, &to).unwrap();
    let closed = rest_to_rest_duration(&rates, &from, &to);
    eprintln!(
        "reconfiguration at point {}: Ruckig {:.9} s, closed form {:.9} s",
        s.reconfigurations[0].at,
        m.duration(),
        closed
    );
    assert!((m.duration() - closed).abs() < 1e-9);
    let mut g = cr.benchmark_group("reconfiguration");
    g.bench_function("ruckig_rest_to_rest", |b| {
        b.iter(|| std::hint::black_box(Motion::rest_to_rest(&rates, &from, &to).unwrap()))
    });
    g.bench_function("closed_form_duration", |b| {
        b.iter(|| {
            std::hint::black_box(rest_to_rest_duration(
                &rates,
                std::hint::black_box(&from),
                std::hint::black_box(&to),
            ))
        })
    });
    let timer = RestToRest::new(&rates);
    g.bench_function("closed_form_precomputed", |b| {
        b.iter(|| std::hint::black_box(timer.duration(std::hint::black_box(&from), std::hint::black_box(&to))))
    });
    let qd = segments[0].state(0.5 * segments[0].duration()).qd;
    g.bench_function("stop_resume_time", |b| {
        b.iter(|| std::hint::black_box(stop_resume_time(&rates, std::hint::black_box(&qd))))
    });
    g.finish();

    let w = wrist_flip_window(&robot, 40);
    let ws = WindowSettings::default();
    let sol = solve_window(&w, &ws).unwrap();
    eprintln!(
        "window: {} samples x 6 joints, status {:?}, {} iterations, {} rounds, {} of {} rows to Clarabel",
        w.samples.len(),
        sol.status,
        sol.iterations,
        sol.rounds,
        sol.rows_solved,
        sol.rows_total
    );
    let mut g = cr.benchmark_group("smooth_window");
    g.sample_size(20);
    g.bench_function("6x201", |b| {
        b.iter(|| std::hint::black_box(solve_window(&w, &ws).unwrap()))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
