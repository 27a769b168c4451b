//! Time parameterisation of one tracking segment: 1000 waypoints, 6 joints, the AKB-IRV1's rates.
//!
//! Entries:
//! - `timing/path_1000`: building the [`JointPath`] (spline through the waypoints, FK deviation
//!   check, inserted IK solutions where needed) — not part of the targets, shown for scale;
//! - `timing/va_tool_1000`: [`parameterize`] under velocity + acceleration + 0.1 m/s tool-speed cap
//!   (target <= 1 ms);
//! - `timing/jerk_1000`: the same with the robot's jerk limits (target <= 10 ms).
//!
//! The segment comes from the seeded random path family (`tests/trajectory_support`, seed 7, first
//! branch that holds all 1000 points). Before measuring, each entry's result is checked: status
//! `Solved`, at rest at both ends. The bench also writes the segment's waypoints and limits to
//! `target/timing_segment.json` for the peer, `benches/toppra_peer.py` (the `toppra` Python package
//! on the same waypoints, velocity + acceleration, 1000 grid points), to be run right after it:
//!
//! ```text
//! cargo bench --bench timing -- --warm-up-time 1 --measurement-time 3
//! python3 benches/toppra_peer.py target/timing_segment.json
//! ```
//!
//! Figures (criterion medians; toppra: median of 30 calls, run right after in the same shell):
//!
//! | entry | quiet (load 0.6) | load 2 | load 4 (tool speed from `jacobian`) | load 9 (CPU time per call) |
//! |---|---|---|---|---|
//! | `va_1000` (velocity + acceleration) | | 0.63 ms | 0.79 ms | 0.55 ms |
//! | `va_tool_1000` (+ 0.1 m/s tool cap; target 1 ms) | 0.93 ms | 1.27 ms | 1.20 ms | 0.88 ms |
//! | `jerk_1000` (+ jerk limits; target 10 ms) | 9.54 ms | 10.5 ms | 10.4 ms | 10.15 ms |
//! | `path_1000` (joint path) | 2.94 ms | 3.05 ms | 2.33 ms | |
//! | toppra 0.6.10 `compute_parameterization` (velocity + acceleration) | 17.3 ms | 16.6 ms | 17.9 ms | 17.8 ms |
//!
//! Durations: ikpath 1.3934 s (velocity + acceleration), 4.4238 s (+ tool cap), 4.5292 s (+ jerk);
//! toppra 1.3941 s (velocity + acceleration; its limits hold at grid points only, ikpath's between
//! them too). Ratio on the same problem (velocity + acceleration), toppra / ikpath: 26x (load 2),
//! 23x (load 4), 32x (load 9, CPU time); toppra's velocity + acceleration against ikpath with the tool cap as
//! well: 19x (quiet).

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use ikpath::robot::Robot;
use ikpath::trajectory::{parameterize, ParamSettings, ParamStatus, TrackingLimits};
use ikpath::trajectory::{DeviationBound, JointPath};

#[path = "../tests/trajectory_support/mod.rs"]
mod support;

fn write_segment(joints: &[[f64; 6]], limits: &TrackingLimits) {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target");
    let rows: Vec<String> = joints
        .iter()
        .map(|q| format!("[{}]", q.map(|v| format!("{v:.17e}")).join(",")))
        .collect();
    let fmt = |a: &[f64; 6]| format!("[{}]", a.map(|v| v.to_string()).join(","));
    let text = format!(
        "{{\"velocity\":{},\"acceleration\":{},\"joints\":[{}]}}\n",
        fmt(&limits.velocity),
        fmt(&limits.acceleration),
        rows.join(",")
    );
    if let Err(e) = std::fs::write(dir.join("timing_segment.json"), text) {
        eprintln!("timing: could not write the peer's segment: {e}");
    }
}

fn bench(c: &mut Criterion) {
    let robot = Robot::akb_irv1();
    let (poses, joints) = support::segment(&robot, 7, 1000, 1.0);
    let bound = DeviationBound::default();
    let path = JointPath::through(&robot, &poses, &joints, &bound).expect("a valid segment");
    let with_jerk = TrackingLimits::from_robot(&robot, Some(0.1)).expect("the robot has rates");
    assert!(with_jerk.jerk.is_some());
    let va = TrackingLimits {
        jerk: None,
        ..with_jerk
    };
    write_segment(&joints, &va);
    let settings = ParamSettings::default();
    let va_only = TrackingLimits { tool_speed: None, ..va };
    // `va` (no tool cap) is the peer's problem.
    for (name, lim) in [("va", &va_only), ("va_tool", &va), ("jerk", &with_jerk)] {
        let t = parameterize(&robot, &path, lim, &settings).expect("valid limits");
        assert!(
            matches!(t.status(), ParamStatus::Solved { .. }),
            "{name}: {:?}",
            t.status()
        );
        let (a, b) = (t.state(0.0), t.state(t.duration()));
        assert!(
            a.qd.iter().chain(&b.qd).all(|v| v.abs() < 1e-12),
            "{name}: rest at both ends"
        );
        // CPU time per call (the machine is shared, so wall time alone overstates the cost).
        let reps = 50;
        let (cpu0, wall0) = (thread_cpu_ns(), std::time::Instant::now());
        for _ in 0..reps {
            black_box(parameterize(&robot, black_box(&path), lim, &settings).unwrap());
        }
        let (cpu1, wall) = (thread_cpu_ns(), wall0.elapsed().as_secs_f64());
        let cpu = match (cpu0, cpu1) {
            (Some(a), Some(b)) => format!("{:.3} ms CPU", (b - a) as f64 * 1e-6 / reps as f64),
            _ => "CPU time unavailable".into(),
        };
        eprintln!(
            "timing/{name}_1000: {} knots, duration {:.4} s, {:?}; {cpu}, {:.3} ms wall per call (mean of {reps})",
            path.knots().len(),
            t.duration(),
            t.status(),
            wall * 1e3 / reps as f64
        );
    }
    let mut g = c.benchmark_group("timing");
    g.sample_size(20);
    g.bench_function("path_1000", |b| {
        b.iter(|| JointPath::through(&robot, black_box(&poses), black_box(&joints), &bound).unwrap())
    });
    g.bench_function("va_1000", |b| {
        b.iter(|| parameterize(&robot, black_box(&path), &va_only, &settings).unwrap())
    });
    g.bench_function("va_tool_1000", |b| {
        b.iter(|| parameterize(&robot, black_box(&path), &va, &settings).unwrap())
    });
    g.bench_function("jerk_1000", |b| {
        b.iter(|| parameterize(&robot, black_box(&path), &with_jerk, &settings).unwrap())
    });
    g.finish();
}

/// This thread's CPU time, nanoseconds (Linux).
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
