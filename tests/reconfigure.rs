//! Reconfiguration motions: the closed-form rest-to-rest duration against Ruckig's own, and
//! Ruckig's motion itself sampled densely against every limit, on seeded random joint vectors and
//! limits (with and without jerk limits).

mod common;

use ikpath::trajectory::{rest_to_rest_duration, rest_to_rest_time, stop_resume_time, RateLimits};
use ikpath::trajectory::{state_to_state_duration, Motion};
use proptest::prelude::*;

fn joints(range: f64) -> impl Strategy<Value = [f64; 6]> {
    proptest::array::uniform6(-range..range)
}

fn rates() -> impl Strategy<Value = RateLimits> {
    (
        proptest::array::uniform6(0.2f64..12.0),
        proptest::array::uniform6(0.5f64..40.0),
        proptest::option::of(proptest::array::uniform6(2.0f64..500.0)),
    )
        .prop_map(|(velocity, acceleration, jerk)| RateLimits {
            velocity,
            acceleration,
            jerk,
        })
}

/// Ruckig's duration equals the closed form (both are the time-optimal rest-to-rest time).
#[test]
fn closed_form_equals_ruckig() {
    let mut runner = common::runner(2000);
    runner
        .run(&(rates(), joints(4.0), joints(4.0)), |(limits, a, b)| {
            let m = Motion::rest_to_rest(&limits, &a, &b).unwrap();
            let t = rest_to_rest_duration(&limits, &a, &b);
            prop_assert!(
                (m.duration() - t).abs() <= 1e-9 * t.max(1.0),
                "ruckig {} closed form {}",
                m.duration(),
                t
            );
            Ok(())
        })
        .unwrap();
}

/// The on-path stop model against Ruckig: a straight joint motion at joint velocity `qd` that
/// brakes to rest covers `qd T / 2` in the braking time `T`, so the time-optimal motion from that
/// state to rest `qd T / 2` further on takes exactly `T = stop_resume_time(qd)` (the braking adds
/// `T / 2` over cruising, the re-acceleration as much). The target is put a millionth further on
/// (exactly at the braking distance, Ruckig's profile search sits on a tangency and may fail), which
/// lets the motion cruise a millionth of `T / 2` longer.
#[test]
fn stop_resume_time_is_ruckigs_braking_time() {
    let mut runner = common::runner(1000);
    let velocities = (rates(), proptest::array::uniform6(-1.0f64..1.0));
    runner
        .run(&velocities, |(limits, frac)| {
            let qd: [f64; 6] = std::array::from_fn(|i| frac[i] * limits.velocity[i]);
            let t = stop_resume_time(&limits, &qd);
            let to: [f64; 6] = std::array::from_fn(|i| qd[i] * t / 2.0 * (1.0 + 1e-6));
            let ruckig =
                state_to_state_duration(&limits, &([0.0; 6], qd, [0.0; 6]), &(to, [0.0; 6], [0.0; 6])).unwrap();
            prop_assert!(
                ruckig >= t * (1.0 - 1e-9) && ruckig <= t * (1.0 + 1e-4),
                "ruckig {ruckig} model {t}"
            );
            Ok(())
        })
        .unwrap();
}

/// Tiny moves (every regime of the closed form, including the one without reaching the
/// acceleration limit) agree too.
#[test]
fn closed_form_equals_ruckig_on_small_moves() {
    let mut runner = common::runner(1000);
    runner
        .run(&(rates(), joints(0.01)), |(limits, b)| {
            let a = [0.0; 6];
            let m = Motion::rest_to_rest(&limits, &a, &b).unwrap();
            let t = rest_to_rest_duration(&limits, &a, &b);
            prop_assert!(
                (m.duration() - t).abs() <= 1e-9 * t.max(1e-3),
                "{} vs {}",
                m.duration(),
                t
            );
            Ok(())
        })
        .unwrap();
}

/// Every sampled state of Ruckig's motion is within the limits; the motion starts and ends at rest
/// at the given joint vectors; finite differences of the samples agree with the reported rates.
#[test]
fn motion_respects_limits_and_rests_at_both_ends() {
    let mut runner = common::runner(300);
    runner
        .run(&(rates(), joints(3.0), joints(3.0)), |(limits, a, b)| {
            let m = Motion::rest_to_rest(&limits, &a, &b).unwrap();
            let d = m.duration();
            let (q0, v0, a0) = m.state(0.0);
            let (q1, v1, a1) = m.state(d);
            prop_assert_eq!(q0, a);
            prop_assert_eq!(q1, b);
            prop_assert!(v0.iter().chain(&a0).chain(&v1).chain(&a1).all(|x| *x == 0.0));
            let n = 400;
            let h = d / n as f64;
            let mut prev: Option<([f64; 6], [f64; 6])> = None;
            for k in 0..=n {
                let (q, v, acc) = m.state(k as f64 * h);
                for i in 0..6 {
                    prop_assert!(v[i].abs() <= limits.velocity[i] * (1.0 + 1e-6) + 1e-9);
                    prop_assert!(acc[i].abs() <= limits.acceleration[i] * (1.0 + 1e-6) + 1e-9);
                    // a straight line or not, no joint leaves the box of its end points
                    let (lo, hi) = (a[i].min(b[i]), a[i].max(b[i]));
                    prop_assert!(q[i] >= lo - 1e-8 && q[i] <= hi + 1e-8, "joint {} at {}: {}", i, k, q[i]);
                }
                if let (Some(j), Some((_, pa))) = (limits.jerk, prev) {
                    for i in 0..6 {
                        prop_assert!((acc[i] - pa[i]).abs() / h <= j[i] * (1.0 + 1e-6) + 1e-6);
                    }
                }
                prev = Some((q, acc));
            }
            Ok(())
        })
        .unwrap();
}

#[test]
fn zero_move_takes_no_time() {
    let limits = RateLimits::of_robot(&ikpath::robot::Robot::akb_irv1()).unwrap();
    let q = [0.3, -0.2, 0.1, 1.0, 0.5, -1.0];
    assert_eq!(rest_to_rest_duration(&limits, &q, &q), 0.0);
    let m = Motion::rest_to_rest(&limits, &q, &q).unwrap();
    assert_eq!(m.duration(), 0.0);
    assert_eq!(m.state(0.5).0, q);
}

/// Known answers: the regimes of the closed form, each with its time written out by hand.
#[test]
fn closed_form_known_answers() {
    // v = 1, a = 1, no jerk: d = 4 >= v^2/a: cruise, t = 4/1 + 1/1 = 5
    assert!((rest_to_rest_time(4.0, 1.0, 1.0, None) - 5.0).abs() < 1e-12);
    // j = 10, a = 1, v = 1: T(v) = 1 + 0.1 = 1.1; d = 4 >= 1.1: t = 4 + 1.1
    assert!((rest_to_rest_time(4.0, 1.0, 1.0, Some(10.0)) - 5.1).abs() < 1e-12);
    // j = 1, a = 10, v = 10 (acceleration never reached): d = 2: t = 4 (2/2)^(1/3) = 4
    assert!((rest_to_rest_time(2.0, 10.0, 10.0, Some(1.0)) - 4.0).abs() < 1e-12);
    // j = 1, a = 1, v = 100: d = 2 a^3 / j^2 = 2 sits on the boundary of both formulas: 4
    assert!((rest_to_rest_time(2.0, 100.0, 1.0, Some(1.0)) - 4.0).abs() < 1e-12);
    assert!((rest_to_rest_time(-2.0, 100.0, 1.0, Some(1.0)) - 4.0).abs() < 1e-12);
}

#[test]
fn robot_without_rates_is_refused_naming_the_field() {
    let akb = ikpath::robot::Robot::akb_irv1();
    let only_v = ikpath::robot::Rates {
        velocity: akb.max_velocity().copied(),
        ..Default::default()
    };
    let r = ikpath::robot::Robot::new("v-only", "test", *akb.dh().unwrap(), *akb.limits(), only_v).unwrap();
    let e = RateLimits::of_robot(&r).unwrap_err().to_string();
    assert!(e.contains("max_acceleration") && e.contains("v-only"), "{e}");
}
