//! IK throughput: all eight branches per pose with `ikpath::ik`, and rs-opw-kinematics' `inverse`
//! on the same poses in the same run (conversion to its glam pose done outside the timed loop).
//!
//! Poses are FK images of seeded random joint vectors in (-pi, pi]^6, so every pose is reachable.
//! Throughput is per pose: criterion's "elements" are poses, so time/element is ns per pose.
//! Before timing, a correctness witness is printed: the worst FK residual over all returned solutions
//! and the number of poses on which both libraries return the same number of solutions.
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

fn bench_ik(c: &mut Criterion) {
    let robot = Robot::akb_irv1();
    let opw = OPWKinematics::new(opw_parameters(&robot));
    let mut rng = Rng(0x1c9a_7e55_0bad_cafe);
    let poses: Vec<Pose> = (0..POSES)
        .map(|_| {
            let q: [f64; 6] = std::array::from_fn(|_| (2.0 * rng.unit() - 1.0) * PI);
            fk(&robot, &q).unwrap()
        })
        .collect();
    let opw_poses: Vec<OpwPose> = poses.iter().map(to_opw).collect();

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
        "witness: {POSES} poses, ikpath {ours_total} solutions (worst FK residual {worst:.1e}), \
         rs-opw-kinematics {theirs_total} solutions, same count on {same_count} poses"
    );

    let mut g = c.benchmark_group("ik_per_pose");
    g.throughput(Throughput::Elements(POSES as u64));
    g.bench_function("ikpath_ik_all8", |b| {
        b.iter(|| {
            for p in &poses {
                black_box(ik(&robot, black_box(p)).unwrap());
            }
        })
    });
    g.bench_function("rs_opw_inverse", |b| {
        b.iter(|| {
            for p in &opw_poses {
                black_box(opw.inverse(black_box(p)));
            }
        })
    });
    g.finish();

    // Criterion measures wall time; on a shared machine the thread is descheduled part of the time.
    // The thread's own CPU time over the same loops gives the "one core" figure.
    let reps = 400;
    let cpu = |f: &dyn Fn()| {
        let t0 = thread_cpu_ns();
        for _ in 0..reps {
            f();
        }
        (thread_cpu_ns() - t0) as f64 / (reps * POSES) as f64
    };
    let ours = cpu(&|| {
        for p in &poses {
            black_box(ik(&robot, black_box(p)).unwrap());
        }
    });
    let theirs = cpu(&|| {
        for p in &opw_poses {
            black_box(opw.inverse(black_box(p)));
        }
    });
    eprintln!(
        "thread CPU time per pose: ikpath ik (8 branches) {ours:.0} ns, rs-opw-kinematics inverse {theirs:.0} ns, ratio {:.1}x",
        theirs / ours
    );
}

#[repr(C)]
struct Timespec {
    sec: i64,
    nsec: i64,
}

extern "C" {
    fn clock_gettime(clock: i32, ts: *mut Timespec) -> i32;
}

/// CPU time consumed by the calling thread, nanoseconds (Linux `CLOCK_THREAD_CPUTIME_ID`).
fn thread_cpu_ns() -> i64 {
    const CLOCK_THREAD_CPUTIME_ID: i32 = 3;
    let mut ts = Timespec { sec: 0, nsec: 0 };
    // SAFETY: clock_gettime writes one timespec into the valid pointer we pass.
    let rc = unsafe { clock_gettime(CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    assert_eq!(rc, 0);
    ts.sec * 1_000_000_000 + ts.nsec
}

criterion_group!(benches, bench_ik);
criterion_main!(benches);
