//! IK throughput: all eight branches per pose with `ikpath::kinematics::ik`, beside rs-opw-kinematics'
//! `inverse` on the same poses in the same run (conversion to its glam pose done outside the timed
//! loop), on three robots: the AKB-IRV1 (with, as well, the previous DH-only solver frozen in
//! `tests/common/ik_dh_reference.rs`, timed with the pose checks of its public `ik` as callers
//! paid them: the AKB-IRV1 must not get slower), the Staubli TX40 (lateral
//! offset `b = 0.035 m`) and the KUKA KR 6 R700 sixx (`b = 0`, sign corrections on three joints).
//!
//! Poses are FK images of seeded random joint vectors in (-pi, pi]^6, so every pose is reachable.
//! Throughput is per pose: criterion's "elements" are poses, so time/element is ns per pose.
//! Before timing, a correctness witness is printed per robot: the worst FK residual over all
//! returned solutions and the number of poses on which both libraries return the same number of
//! solutions.
//!
//! Run: `cargo bench --bench ik -- --warm-up-time 1 --measurement-time 3`

use std::f64::consts::PI;
use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use ikpath::kinematics::{fk, ik, Pose};
use ikpath::robot::Robot;
use rs_opw_kinematics::kinematic_traits::{Kinematics, Pose as OpwPose};
use rs_opw_kinematics::kinematics_impl::OPWKinematics;

#[path = "../tests/common/opw.rs"]
mod opw;
use opw::{opw_parameters, to_opw};

#[path = "../tests/common/ik_dh_reference.rs"]
mod reference;

#[path = "support/thread_cpu.rs"]
mod thread_cpu;
use thread_cpu::thread_cpu_ns;

const POSES: usize = 1000;

/// xorshift64*: a few lines of seeded randomness, no dependency.
struct Rng(u64);
impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
}

struct Case {
    robot: Robot,
    opw: OPWKinematics,
    poses: Vec<Pose>,
    opw_poses: Vec<OpwPose>,
}

fn case(name: &str) -> Case {
    let robot = Robot::preset(name).unwrap();
    let opw = OPWKinematics::new(opw_parameters(&robot));
    let mut rng = Rng(0x1c9a_7e55_0bad_cafe);
    let poses: Vec<Pose> = (0..POSES)
        .map(|_| {
            let q: [f64; 6] = std::array::from_fn(|_| (2.0 * rng.unit() - 1.0) * PI);
            fk(&robot, &q).unwrap()
        })
        .collect();
    let opw_poses = poses.iter().map(to_opw).collect();
    // Correctness witness next to the timing.
    let (mut worst, mut ours_total, mut theirs_total, mut same_count) = (0.0f64, 0, 0, 0);
    for (p, o) in poses.iter().zip(&opw_poses) {
        let s = ik(&robot, p).unwrap();
        for sol in s.solutions.iter().flatten() {
            let (dp, dr) = fk(&robot, &sol.q).unwrap().distance(p);
            worst = worst.max(dp).max(dr);
        }
        let t = opw.inverse(o);
        ours_total += s.count();
        theirs_total += t.len();
        same_count += usize::from(s.count() == t.len());
    }
    eprintln!(
        "witness {name}: {POSES} poses, ikpath {ours_total} solutions (worst FK residual {worst:.1e}), \
         rs-opw-kinematics {theirs_total} solutions, same count on {same_count} poses"
    );
    Case {
        robot,
        opw,
        poses,
        opw_poses,
    }
}

fn bench_ik(c: &mut Criterion) {
    let cases = [case("akb-irv1"), case("staubli-tx40"), case("kuka-kr6-r700-sixx")];
    let akb = &cases[0];
    let old = reference::DhRobot::new(akb.robot.dh().unwrap());
    let mut agree = 0;
    for p in &akb.poses {
        let (n, o) = (ik(&akb.robot, p).unwrap(), reference::ik_reference(&old, p));
        agree += usize::from(n.solutions.iter().zip(&o.solutions).all(|(a, b)| match (a, b) {
            (Some(a), Some(b)) => a.branch == b.branch && a.q.iter().zip(b.q).all(|(x, y)| (x - y).abs() < 1e-9),
            (None, None) => true,
            _ => false,
        }));
    }
    eprintln!("witness akb-irv1: previous DH solver and the OPW solver agree slot by slot on {agree} of {POSES} poses");

    let mut g = c.benchmark_group("ik_per_pose");
    g.throughput(Throughput::Elements(POSES as u64));
    g.bench_function("akb-irv1/previous_dh_solver", |b| {
        b.iter(|| {
            for p in &akb.poses {
                black_box(reference::ik_reference_checked(&old, black_box(p)).unwrap());
            }
        })
    });
    for cs in &cases {
        let name = cs.robot.name();
        g.bench_function(format!("{name}/ikpath_ik_all8"), |b| {
            b.iter(|| {
                for p in &cs.poses {
                    black_box(ik(&cs.robot, black_box(p)).unwrap());
                }
            })
        });
        g.bench_function(format!("{name}/rs_opw_inverse"), |b| {
            b.iter(|| {
                for p in &cs.opw_poses {
                    black_box(cs.opw.inverse(black_box(p)));
                }
            })
        });
    }
    g.finish();

    // Criterion measures wall time; on a shared machine the thread is descheduled part of the time.
    // The thread's own CPU time over the same loops gives the "one core" figure; the rounds
    // alternate between the solvers so that a change of machine load hits all of them alike, and the
    // median round is reported.
    let reps = 40;
    let cpu = |f: &dyn Fn()| {
        let t0 = thread_cpu_ns();
        for _ in 0..reps {
            f();
        }
        (thread_cpu_ns() - t0) as f64 / (reps * POSES) as f64
    };
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let rounds = 11;
    let mut previous = Vec::new();
    let mut ours = vec![Vec::new(); cases.len()];
    let mut theirs = vec![Vec::new(); cases.len()];
    for _ in 0..rounds {
        previous.push(cpu(&|| {
            for p in &akb.poses {
                black_box(reference::ik_reference_checked(&old, black_box(p)).unwrap());
            }
        }));
        for (k, cs) in cases.iter().enumerate() {
            ours[k].push(cpu(&|| {
                for p in &cs.poses {
                    black_box(ik(&cs.robot, black_box(p)).unwrap());
                }
            }));
            theirs[k].push(cpu(&|| {
                for p in &cs.opw_poses {
                    black_box(cs.opw.inverse(black_box(p)));
                }
            }));
        }
    }
    let previous = median(previous);
    eprintln!("thread CPU time per pose (median of {rounds} alternating rounds):");
    for (k, cs) in cases.iter().enumerate() {
        let (o, t) = (median(ours[k].clone()), median(theirs[k].clone()));
        eprintln!(
            "  {:<20} b = {:.3} m: ikpath ik (8 branches) {o:.0} ns, rs-opw-kinematics inverse {t:.0} ns, ratio {:.1}x",
            cs.robot.name(),
            cs.robot.opw().b,
            t / o
        );
        if k == 0 {
            eprintln!(
                "  {:<20} previous DH-only solver {previous:.0} ns: the OPW solver takes {:.2}x its time",
                "akb-irv1",
                o / previous
            );
        }
    }
}

criterion_group!(benches, bench_ik);
criterion_main!(benches);
