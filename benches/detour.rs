//! Detour planning on the ABB IRB 2400 (its collision meshes, its SRDF, a torch), two queries:
//!
//! - **Around one obstacle**: a shoulder switch of one tool pose whose direct joint motion drives
//!   the wrist through a box (0.15 m) placed part-way along it, so the motion has to go around.
//! - **A narrow passage**: a base rotation by 1.8 rad across a wall 2 cm thick through the base
//!   axis, reaching beyond the arm's reach on every side, with one window: `window_wall` of
//!   `support/irb2400_cell.rs`, built from the robot's own meshes in the pass posture (upper arm
//!   upright, forearm level, wrist straight: the zero joint vector), 3 cm to spare around the base
//!   and turret (at every base angle), the upper arm, the elbow, and, as the window, the forearm,
//!   the wrist and the torch. The query's construction asserts the ends clear, the direct motion
//!   colliding, a way through the window clear, the window narrow (the forearm tilted by 6 cm at
//!   the wrist hits the wall), and that with the window closed ikpath's search finds no detour.
//!
//! For each query:
//! - ikpath's `plan_detour_checked` (RRT-Connect, shortcutting, every edge certified clear by the
//!   continuous certificate; default settings without the time budget: at most 4000 iterations)
//!   over 100 seeds: the median and worst planning time and how many were found, printed before
//!   the criterion timings; every found detour is re-checked at 200 samples per edge (a witness,
//!   not a timing);
//! - rs-opw-kinematics 3.0's `RRTPlanner::plan_rrt` (RRT-Connect over its own discrete collision
//!   checks every 3 degrees, no shortcutting, at most 4000 tries) on the same query, the same
//!   meshes (the wall's boxes as triangle meshes, which it checks like any other environment mesh)
//!   and the same joint limits, in the same run, 20 runs (its random generator is the thread's, so
//!   the runs cannot be seeded); each path it returns is checked by ikpath's checker at its own
//!   points and re-sampled at 20 points per step, and how many are clear is printed.
//!
//! Targets: median <= 50 ms, worst <= 500 ms.

use std::hint::black_box;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

use criterion::{criterion_group, criterion_main, Criterion};
use ikpath::collision::Checker;
use ikpath::detour::{plan_detour_checked, DetourProblem, DetourSettings};
use ikpath::geometry::{Placed, Shape};
use ikpath::kinematics::{fk, ik};
use ikpath::robot::Joints;
use ikpath::scene::SceneObject;

#[path = "support/irb2400_cell.rs"]
mod irb2400_cell;
use irb2400_cell::{cell, iso, rs_opw_within, window_passage, Cell};

fn lerp(a: &Joints, b: &Joints, s: f64) -> Joints {
    std::array::from_fn(|j| a[j] + s * (b[j] - a[j]))
}

/// The wrist (the origin of the link on body 5) at `q`.
fn wrist(c: &Cell, q: &Joints) -> [f64; 3] {
    let g = &c.geometry;
    let i = g.links().iter().position(|l| l.body == 5).unwrap();
    let t = g.link_frames(q)[i].translation.vector;
    [t.x, t.y, t.z]
}

/// The query: the cell with one box on the wrist part-way along a shoulder switch whose direct
/// motion then collides, and the two configurations.
fn query() -> (Cell, Joints, Joints) {
    let mut c = cell();
    // the bench cell's table, post and ring stay out: one obstacle, the shoulder switch around it
    c.scene.objects.clear();
    let free = Checker::new(&c.geometry, &c.scene).unwrap();
    let limits = *c.robot.limits();
    let inside = |q: &Joints| q.iter().zip(&limits).all(|(v, l)| l.contains(*v));
    let seeds: [Joints; 4] = [
        [0.4, 0.3, 0.2, 0.3, 0.8, 0.2],
        [-0.3, 0.5, -0.1, -0.2, 0.6, 0.0],
        [0.8, 0.2, 0.4, 0.5, 1.0, -0.4],
        [0.0, 0.4, 0.0, 0.0, 0.9, 0.0],
    ];
    for q0 in seeds {
        let sols = ik(&c.robot, &fk(&c.robot, &q0).unwrap()).unwrap();
        let within: Vec<Joints> = sols
            .solutions
            .iter()
            .flatten()
            .map(|s| s.q)
            .filter(|q| inside(q) && free.is_clear(q))
            .collect();
        for a in &within {
            for b in &within {
                if (a[0] - b[0]).abs() < 2.0 {
                    continue;
                }
                for s in [0.25, 0.75, 0.2, 0.8] {
                    let w = wrist(&c, &lerp(a, b, s));
                    if w[0].hypot(w[1]) < 0.4 {
                        continue;
                    }
                    let mut scene = c.scene.clone();
                    scene.objects = vec![SceneObject {
                        name: "block".into(),
                        placed: Placed::new(
                            Shape::Box {
                                size: [0.15, 0.15, 0.15],
                            },
                            iso(w, [0.0; 3]),
                        ),
                        file: None,
                    }];
                    let checker = Checker::new(&c.geometry, &scene).unwrap();
                    if checker.is_clear(a) && checker.is_clear(b) && !checker.certify_straight(a, b).is_clear() {
                        c.scene = scene;
                        return (c, *a, *b);
                    }
                }
            }
        }
    }
    panic!("no shoulder switch of the seeds gives the query");
}

/// The narrow passage: the cell (its objects replaced by the wall with the window open) and the
/// ends of the base rotation through it.
fn narrow_passage() -> (Cell, Joints, Joints) {
    let mut c = cell();
    c.scene.objects.clear();
    let pass = [0.0; 6];
    // a working posture: upper arm forward, wrist low and bent
    let posture = [0.0, 0.5, 0.3, 0.0, 0.8, 0.0];
    let w = window_passage(&c.geometry, &c.scene, &pass, &posture, 0.9, 0.03, 0.02);
    // with the window closed, the search the bench measures finds none
    let closed = DetourProblem::new(w.start, w.goal, *c.robot.limits());
    for seed in [1, 2] {
        let d = plan_detour_checked(&closed, &settings(seed), &w.closed_checker).unwrap();
        assert!(
            d.path.is_err(),
            "seed {seed}: a detour through the closed wall: {:?}",
            d.path
        );
    }
    c.scene = w.open;
    (c, w.start, w.goal)
}

fn settings(seed: u64) -> DetourSettings {
    DetourSettings {
        seed,
        budget_ms: None,
        ..Default::default()
    }
}

/// Both planners on one query: the figures printed, the criterion group run.
fn measure(cr: &mut Criterion, name: &str, c: &Cell, a: Joints, b: Joints) {
    let limits = *c.robot.limits();
    let lower = limits.map(|l| l.min);
    let upper = limits.map(|l| l.max);
    let (theirs, ours) = rs_opw_within(c, lower, upper);
    println!("query: {name}, {a:.3?} -> {b:.3?}");
    let problem = DetourProblem::new(a, b, limits);
    let mut times = Vec::new();
    let mut found = 0;
    let mut lengths = Vec::new();
    for seed in 1..=100 {
        let t = Instant::now();
        let d = plan_detour_checked(&problem, &settings(seed), &ours).unwrap();
        times.push(t.elapsed().as_secs_f64() * 1e3);
        if let Some(w) = d.waypoints() {
            found += 1;
            lengths.push(w.len());
            for e in w.windows(2) {
                for k in 0..=200 {
                    assert!(
                        ours.is_clear(&lerp(&e[0], &e[1], k as f64 / 200.0)),
                        "seed {seed}: a detour edge collides"
                    );
                }
            }
        }
    }
    times.sort_by(f64::total_cmp);
    lengths.sort();
    println!(
        "ikpath plan_detour_checked, 100 seeds: found {found}, median {:.1} ms, worst {:.1} ms, median {} waypoints",
        (times[49] + times[50]) / 2.0,
        times[99],
        lengths.get(lengths.len() / 2).copied().unwrap_or(0)
    );
    let stop = AtomicBool::new(false);
    let rrt = rs_opw_kinematics::rrt::RRTPlanner {
        step_size_joint_space: 3f64.to_radians(),
        max_try: 4000,
        smooth: 0,
        debug: false,
    };
    let mut theirs_times = Vec::new();
    // found; of those, clear at their own points by ikpath's checker, and re-sampled at 20 points
    // per step
    let (mut theirs_found, mut theirs_points, mut theirs_clear) = (0, 0, 0);
    for _ in 0..20 {
        let t = Instant::now();
        let r = rrt.plan_rrt(&a, &b, &theirs, &stop);
        theirs_times.push(t.elapsed().as_secs_f64() * 1e3);
        if let Ok(path) = r {
            theirs_found += 1;
            theirs_points += usize::from(path.iter().all(|q| ours.is_clear(q)));
            let clear = path
                .windows(2)
                .all(|e| (0..=20).all(|k| ours.is_clear(&lerp(&e[0], &e[1], k as f64 / 20.0))));
            theirs_clear += usize::from(clear);
        }
    }
    theirs_times.sort_by(f64::total_cmp);
    println!(
        "rs-opw-kinematics plan_rrt, 20 runs (its own random generator): found {theirs_found} (by ikpath's checker: {theirs_points} clear at their points, {theirs_clear} re-sampled at 20 points per step), median {:.1} ms, worst {:.1} ms",
        (theirs_times[9] + theirs_times[10]) / 2.0,
        theirs_times[19]
    );
    let mut g = cr.benchmark_group(format!("detour ({name})"));
    g.sample_size(20);
    let mut seed = 0;
    g.bench_function("ikpath plan_detour_checked", |bch| {
        bch.iter(|| {
            seed = seed % 100 + 1;
            black_box(plan_detour_checked(&problem, &settings(seed), &ours).unwrap())
        })
    });
    g.bench_function("rs-opw-kinematics plan_rrt", |bch| {
        bch.iter(|| black_box(rrt.plan_rrt(&a, &b, &theirs, &stop)))
    });
    g.finish();
}

fn bench(cr: &mut Criterion) {
    let (c, a, b) = query();
    measure(cr, "IRB 2400 shoulder switch around a box", &c, a, b);
    let (c, a, b) = narrow_passage();
    measure(cr, "IRB 2400 base rotation through a window in a wall", &c, a, b);
}

criterion_group!(benches, bench);
criterion_main!(benches);
