//! Collision checks on the ABB IRB 2400 (its own collision meshes, its SRDF) with a torch, in a
//! cell of a table, a post and a workpiece mesh of a few thousand triangles:
//! - one full-robot pose check (a clear pose: every pair is examined), ikpath's `is_clear` against
//!   rs-opw-kinematics 3.0's `collides()` on the same meshes, the same pairs (its `SafetyDistances`
//!   told the SRDF's disabled pairs) and the same touch-only rule, in the same run; its meshes are
//!   parry3d's f32 build (vertices rounded to 24-bit mantissas, about 1e-7 m at 1 m), ours f64;
//! - an availability-like batch: 1000 points x 8 candidate configurations (target <= 50 ms);
//! - motion certificates of 1000 consecutive-configuration motions (what a planner with motion
//!   checks needs; the whole plan target is <= 250 ms).
//!
//! A correctness witness is printed before the timings: how many poses each library finds clear
//! and where they disagree, how many motions are certified clear, and the checker's memory.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main};
use ikpath::candidates::{Availability, CandidateSet};
use ikpath::kinematics::Pose;
use ikpath::path::ToolPath;
use ikpath::plan::{Criterion, Exact, PlanSettings, Problem};
use ikpath::robot::LimitSet;
#[path = "support/irb2400_cell.rs"]
mod irb2400_cell;
#[path = "support/thread_cpu.rs"]
mod thread_cpu;
use irb2400_cell::{cell, rs_opw, Rng};
use thread_cpu::thread_cpu;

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
        let sols = ikpath::ik(&c.robot, pose).unwrap();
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
            let t = thread_cpu();
            f();
            best = best.min(thread_cpu() - t);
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
        "thread CPU, best of 5: ikpath is_clear over the 8000 candidates {ours_cpu:.1} ms, rs-opw-kinematics collides {theirs_cpu:.1} ms ({:.1}x)",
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
    // the exact plan among clear plans: lazy edge checks over the stroke's clear candidates
    let s = PlanSettings::for_path(
        &c.robot,
        LimitSet::Table1,
        Criterion::Reconfiguration,
        &path,
        &Default::default(),
    )
    .unwrap();
    let problem = Problem::new(&av, &s).with_checker(Some(&ours));
    let p = Exact::default().solve(&problem).unwrap();
    let cert = p.certificate.as_ref().unwrap();
    let m = cert.motions.unwrap();
    let blind = Exact::default().solve(&Problem::new(&av, &s)).unwrap();
    let unclear = (0..av.points().len().saturating_sub(1))
        .filter(|&i| match (blind.joints(i), blind.joints(i + 1)) {
            (Some(a), Some(b)) => !ours.certify_straight(&a, &b).is_clear(),
            _ => false,
        })
        .count();
    let recheck = (0..av.points().len().saturating_sub(1))
        .filter(|&i| !cert.blocked.contains(&(i + 2)))
        .filter(|&i| match (p.joints(i), p.joints(i + 1)) {
            (Some(a), Some(b)) => !ours.certify_straight(&a, &b).is_clear(),
            _ => false,
        })
        .count();
    println!(
        "witness: exact plan among clear plans: {:?} reconfigurations, {} motions certified ({} colliding) in {} rounds, blocked points {:?}; motions of the plan not clear on re-check: {recheck}; the same plan without motion checks has {:?} reconfigurations and {unclear} motions that are not clear",
        p.metrics.reconfigurations,
        m.certified,
        m.colliding,
        m.rounds,
        cert.blocked,
        blind.metrics.reconfigurations
    );
    let plan_cpu = cpu(&mut || {
        black_box(Exact::default().solve(&problem).unwrap());
    });
    println!("thread CPU, best of 5: the exact plan with motion checks {plan_cpu:.1} ms");
    let mut g = cr.benchmark_group("exact plan with motion checks, 1000 points");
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
