//! Collision checks on the ABB IRB 2400 (its own collision meshes, its SRDF) with a torch, in a
//! cell of a table, a post and a workpiece mesh of a few thousand triangles:
//! - one full-robot pose check (a clear pose: every pair is examined), ikpath's `is_clear` against
//!   rs-opw-kinematics 3.0's `collides()` on the same meshes, the same pairs (its `SafetyDistances`
//!   told the SRDF's disabled pairs) and the same touch-only rule, in the same run; its meshes are
//!   parry3d's f32 build (vertices rounded to 24-bit mantissas, about 1e-7 m at 1 m), ours f64;
//! - availability: 1000 points x 8 candidate configurations of a stroke over the table, as a batch
//!   of pose checks and as the availability filter itself, beside rs-opw-kinematics' `collides()`
//!   on the same candidates (target <= 50 ms);
//! - motion certificates of 1000 consecutive-configuration motions;
//! - the exact plan with motion checks over 1000 points of a seam in the welding cell of
//!   `experiments/cells/irb2400-seam.toml` with a second clamp (target <= 250 ms), and the same
//!   with a ball on the sweep of the plan's wrist flip, where the flip collides at hundreds of
//!   consecutive points.
//!
//! A correctness witness is printed before the timings: how many poses each library finds clear
//! and where they disagree, how many motions are certified clear, each plan's motion checks and
//! its motions re-certified, the checker's memory. Process CPU figures (every thread) are printed
//! beside criterion's wall clock: the machine is shared, and rs-opw-kinematics and the planner run
//! threads of their own.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main};
use ikpath::candidates::{Availability, CandidateSet};
use ikpath::kinematics::Pose;
use ikpath::path::ToolPath;
use ikpath::plan::{Criterion, Exact, PlanSettings, Problem};
use ikpath::robot::LimitSet;
#[path = "support/irb2400_cell.rs"]
mod irb2400_cell;
use ikpath::collision::Checker;
use ikpath::scene::Scene;
use irb2400_cell::{cell, rs_opw, Rng};

/// CPU time of the whole process, every thread (rs-opw-kinematics' `collides` and the planner
/// use rayon's), seconds.
fn process_cpu() -> f64 {
    #[repr(C)]
    struct Timespec {
        sec: i64,
        nsec: i64,
    }
    extern "C" {
        fn clock_gettime(clock: i32, ts: *mut Timespec) -> i32;
    }
    const CLOCK_PROCESS_CPUTIME_ID: i32 = 2;
    let mut ts = Timespec { sec: 0, nsec: 0 };
    // SAFETY: clock_gettime writes one timespec into the valid pointer we pass.
    let rc = unsafe { clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &mut ts) };
    assert_eq!(rc, 0);
    ts.sec as f64 + ts.nsec as f64 * 1e-9
}

fn bench(cr: &mut criterion::Criterion) {
    let c = cell();
    let (theirs, ours) = rs_opw(&c);
    let triangles: usize = c
        .scene
        .objects
        .iter()
        .filter_map(|o| o.placed.shape.mesh())
        .map(|m| m.triangles().len())
        .sum();
    let robot_triangles: usize = c
        .geometry
        .links()
        .iter()
        .flat_map(|l| &l.collision)
        .filter_map(|p| p.shape.mesh())
        .map(|m| m.triangles().len())
        .sum();
    println!(
        "cell: IRB 2400 ({robot_triangles} robot triangles, SRDF), torch, table, post, ring of {triangles} triangles; {} pairs checked; checker memory {} bytes (meshes, BVHs, hulls)",
        ours.pair_count(),
        ours.memory_bytes()
    );
    // witness: the two libraries on the same random poses
    let mut rng = Rng(0x1234_5678);
    let poses: Vec<[f64; 6]> = (0..2000).map(|_| rng.within(&c.robot)).collect();
    let (mut ours_clear, mut theirs_clear, mut disagree, mut near) = (0, 0, 0, 0);
    for q in &poses {
        let a = ours.is_clear(q);
        let b = !theirs.collides(q);
        ours_clear += usize::from(a);
        theirs_clear += usize::from(b);
        if a != b {
            disagree += 1;
            // a disagreement is only acceptable at a near-touch (the f32 meshes, the tessellated primitives)
            let d = ours.clearance(q).closest.map_or(f64::INFINITY, |d| d.distance);
            near += usize::from(d < 2e-3);
        }
    }
    println!("witness: of {} random poses, ikpath finds {ours_clear} clear, rs-opw-kinematics {theirs_clear}; they disagree on {disagree} ({near} of them within 2 mm of touching)", poses.len());
    if let Some(q) = poses.iter().find(|q| ours.is_clear(q) && theirs.collides(q)) {
        println!("witness: a pose ikpath finds clear and rs-opw-kinematics colliding: pairs {:?} (its numbering: joints 0-5, tool 100, base 101, objects 1000+)", theirs.collision_details(q));
    }
    let clear_pose = *poses
        .iter()
        .find(|q| ours.is_clear(q) && !theirs.collides(q))
        .unwrap_or_else(|| poses.iter().find(|q| ours.is_clear(q)).unwrap());
    let mut g = cr.benchmark_group("pose check (clear pose, all pairs)");
    g.bench_function("ikpath is_clear", |b| {
        b.iter(|| black_box(ours.is_clear(black_box(&clear_pose))))
    });
    g.bench_function("rs-opw-kinematics collides", |b| {
        b.iter(|| black_box(theirs.collides(black_box(&clear_pose))))
    });
    g.bench_function("ikpath clearance (exact minimum)", |b| {
        b.iter(|| black_box(ours.clearance(black_box(&clear_pose))))
    });
    g.bench_function("ikpath is_clear, 2000 random poses", |b| {
        b.iter(|| poses.iter().filter(|q| ours.is_clear(q)).count())
    });
    g.bench_function("rs-opw-kinematics collides, 2000 random poses", |b| {
        b.iter(|| poses.iter().filter(|q| !theirs.collides(q)).count())
    });
    g.finish();
    // availability-like: 1000 points x 8 candidates along a stroke over the table
    let stroke: Vec<Pose> = (0..1000)
        .map(|k| {
            let t = k as f64 / 999.0;
            Pose::from_xyz_rpy(
                [1.0, -0.5 + t, 0.55 + 0.1 * (6.0 * t).sin()],
                [0.0, std::f64::consts::PI, 0.0],
            )
            .unwrap()
        })
        .collect();
    let mut candidates = Vec::with_capacity(8000);
    for pose in &stroke {
        let sols = ikpath::kinematics::ik(&c.robot, pose).unwrap();
        for s in sols.solutions.iter() {
            candidates.push(s.as_ref().map_or([0.0; 6], |s| s.q));
        }
    }
    let clear = ours.are_clear(&candidates).iter().filter(|c| **c).count();
    let theirs_clear = candidates.iter().filter(|q| !theirs.collides(q)).count();
    println!(
        "witness: availability batch of {} candidates (1000 points x 8 branches): ikpath finds {clear} clear, rs-opw-kinematics {theirs_clear}",
        candidates.len()
    );
    let path = ToolPath::new("stroke", stroke).unwrap();
    let full = Availability::compute(&c.robot, &path, LimitSet::Table1, CandidateSet::All8).unwrap();
    let (av, removed) = full.without_collisions(&ours).unwrap();
    let total: usize = full.points().iter().map(Vec::len).sum();
    println!(
        "witness: the stroke's availability (IRB 2400 limits): {total} candidates, {} removed by the scene, {} points left uncovered",
        removed.len(),
        av.points().iter().filter(|p| p.is_empty()).count()
    );
    let mut g = cr.benchmark_group("availability 1000 x 8");
    g.sample_size(10);
    g.bench_function("ikpath are_clear (rayon)", |b| {
        b.iter(|| black_box(ours.are_clear(black_box(&candidates))))
    });
    g.bench_function("ikpath is_clear (one thread)", |b| {
        b.iter(|| candidates.iter().filter(|q| ours.is_clear(q)).count())
    });
    g.bench_function("ikpath Availability::without_collisions (rayon)", |b| {
        b.iter(|| black_box(full.without_collisions(black_box(&ours)).unwrap()))
    });
    g.bench_function("rs-opw-kinematics collides (one thread)", |b| {
        b.iter(|| candidates.iter().filter(|q| !theirs.collides(q)).count())
    });
    g.finish();
    let cpu = |f: &mut dyn FnMut()| {
        let mut best = f64::INFINITY;
        for _ in 0..5 {
            let t = process_cpu();
            f();
            best = best.min(process_cpu() - t);
        }
        best * 1e3
    };
    let ours_cpu = cpu(&mut || {
        black_box(candidates.iter().filter(|q| ours.is_clear(q)).count());
    });
    let theirs_cpu = cpu(&mut || {
        black_box(candidates.iter().filter(|q| !theirs.collides(q)).count());
    });
    println!(
        "process CPU (every thread), best of 5: ikpath is_clear over the 8000 candidates {ours_cpu:.1} ms, rs-opw-kinematics collides {theirs_cpu:.1} ms ({:.1}x)",
        theirs_cpu / ours_cpu
    );
    // motion certificates: consecutive configurations of one branch along the stroke
    let branch = (0..8)
        .max_by_key(|&b| (0..1000).filter(|k| ours.is_clear(&candidates[k * 8 + b])).count())
        .unwrap();
    let motions: Vec<([f64; 6], [f64; 6])> = (0..1000)
        .map(|k| (candidates[k * 8 + branch], candidates[(k + 1).min(999) * 8 + branch]))
        .collect();
    let certs = ours.certify_all(&motions);
    let certified = certs.iter().filter(|m| m.is_clear()).count();
    let steps: usize = certs.iter().map(|m| m.points.len()).sum();
    println!(
        "witness: 1000 consecutive motions of branch {branch}: {certified} certified clear, {steps} evaluations in all"
    );
    let mut g = cr.benchmark_group("motion certificates 1000");
    g.sample_size(10);
    g.bench_function("ikpath certify_all (rayon)", |b| {
        b.iter(|| black_box(ours.certify_all(black_box(&motions))))
    });
    g.bench_function("ikpath certify_straight (one thread)", |b| {
        b.iter(|| {
            motions
                .iter()
                .filter(|(a, b)| ours.certify_straight(a, b).is_clear())
                .count()
        })
    });
    g.finish();
    // the exact plan among clear plans, 1000 points of a seam in the welding cell
    for (name, scene) in seam_cells() {
        plan_bench(cr, &c, name, &scene, &cpu);
    }
}

/// The welding cell of `experiments/cells/irb2400-seam.toml` with a second clamp on the other
/// side of the seam (the plan reconfigures once, its wrist flip certified clear), and the same with
/// a ball of 2 cm on the torch tip's sweep half way through that flip (the flip collides at
/// every one of about 540 consecutive points, and the lazy edge checks must find where it does not).
fn seam_cells() -> Vec<(&'static str, Scene)> {
    let base = std::fs::read_to_string(irb2400_cell::repo("experiments/cells/irb2400-seam.toml")).unwrap();
    let clamp2 = "[[object]]\nname = \"clamp2\"\nbox = [0.06, 0.06, 0.33]\npose = [0.75, -0.2, 0.435, 0, 0, 0]\n";
    let ball = "[[object]]\nname = \"ball\"\nsphere = { radius = 0.02 }\npose = [0.9509, 0.0217, 0.3076, 0, 0, 0]\n";
    let scene = |extra: &str| Scene::from_toml_str(&format!("{base}\n{extra}"), "seam.toml".as_ref()).unwrap();
    vec![
        ("two clamps", scene(clamp2)),
        (
            "two clamps and a ball on the wrist flip's sweep",
            scene(&format!("{clamp2}{ball}")),
        ),
    ]
}

fn plan_bench(
    cr: &mut criterion::Criterion,
    c: &irb2400_cell::Cell,
    name: &str,
    scene: &Scene,
    cpu: &dyn Fn(&mut dyn FnMut()) -> f64,
) {
    let checker = Checker::new(&c.geometry, scene).unwrap();
    let seam: Vec<Pose> = (0..1000)
        .map(|k| {
            Pose::from_xyz_rpy(
                [0.9, -0.4 + 0.8 * k as f64 / 999.0, 0.42],
                [std::f64::consts::PI, 0.0, 0.0],
            )
            .unwrap()
        })
        .collect();
    let path = ToolPath::new("seam", seam).unwrap();
    let full = Availability::compute(&c.robot, &path, LimitSet::Table1, CandidateSet::All8).unwrap();
    let (av, removed) = full.without_collisions(&checker).unwrap();
    let s = PlanSettings::for_path(
        &c.robot,
        LimitSet::Table1,
        Criterion::Reconfiguration,
        &path,
        &Default::default(),
    )
    .unwrap();
    let problem = Problem::new(&av, &s).with_checker(Some(&checker));
    let p = Exact::default().solve(&problem).unwrap();
    let cert = p.certificate.as_ref().unwrap();
    let m = cert.motions.unwrap();
    let blind = Exact::default().solve(&Problem::new(&av, &s)).unwrap();
    let steps = av.points().len().saturating_sub(1);
    let unclear = |plan: &ikpath::plan::Plan| {
        (0..steps)
            .filter(|&i| match (plan.joints(i), plan.joints(i + 1)) {
                (Some(a), Some(b)) => !checker.certify_straight(&a, &b).is_clear(),
                _ => false,
            })
            .count()
    };
    println!(
        "witness ({name}): {} of {} candidates removed by the scene; the exact plan among clear plans: {:?} reconfigurations, {} motions certified ({} colliding) in {} rounds, blocked points {:?}, motions not clear on re-check {}; the plan without motion checks: {:?} reconfigurations, {} motions not clear",
        removed.len(),
        removed.len() + av.points().iter().map(Vec::len).sum::<usize>(),
        p.metrics.reconfigurations,
        m.certified,
        m.colliding,
        m.rounds,
        cert.blocked,
        unclear(&p),
        blind.metrics.reconfigurations,
        unclear(&blind),
    );
    let plan_cpu = cpu(&mut || {
        black_box(Exact::default().solve(&problem).unwrap());
    });
    println!("process CPU, best of 5 ({name}): the exact plan with motion checks {plan_cpu:.1} ms (both threads)");
    let mut g = cr.benchmark_group(format!("exact plan with motion checks, 1000 points, {name}"));
    g.sample_size(10);
    g.bench_function("ikpath Exact::solve with the checker", |b| {
        b.iter(|| black_box(Exact::default().solve(black_box(&problem)).unwrap()))
    });
    g.bench_function("ikpath Exact::solve without the checker", |b| {
        b.iter(|| black_box(Exact::default().solve(black_box(&Problem::new(&av, &s))).unwrap()))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
