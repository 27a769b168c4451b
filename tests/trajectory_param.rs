//! The time parameterisation of tracking segments: known answers (one joint moving a distance along
//! a straight joint path: bang-bang, trapezoid, jerk-limited S-curve), degenerate segments, bad
//! settings, and the seeded property test (every limit on a dense sampling and on finite
//! differences at 250 Hz, rest at both ends, tool deviation by true FK).

#![allow(clippy::needless_range_loop)] // per-joint checks index several arrays by joint

mod common;
#[path = "trajectory_support/mod.rs"]
mod support;

use ikpath::kinematics::{fk, Pose};
use ikpath::robot::{Joints, Robot};
use ikpath::trajectory::{parameterize, ParamSettings, ParamStatus, TimedPath, TrackingLimits};
use ikpath::trajectory::{DeviationBound, JointPath};
use ikpath::Error;
use proptest::prelude::*;

const Q0: Joints = [0.1, 0.2, -0.3, 0.4, 0.8, -0.2];

fn path_through(robot: &Robot, joints: &[Joints], bound: DeviationBound) -> (Vec<Pose>, JointPath) {
    let poses: Vec<Pose> = joints.iter().map(|q| fk(robot, q).unwrap()).collect();
    let path = JointPath::through(robot, &poses, joints, &bound).unwrap();
    (poses, path)
}

fn limits(v: f64, a: f64, j: Option<f64>) -> TrackingLimits {
    TrackingLimits {
        velocity: [v; 6],
        acceleration: [a; 6],
        jerk: j.map(|j| [j; 6]),
        tool_speed: None,
    }
}

/// Time-optimal rest-to-rest time of a double integrator over distance `d` under `|v| <= v`,
/// `|a| <= a`: bang-bang or trapezoid.
fn trapezoid(d: f64, v: f64, a: f64) -> f64 {
    if v * v / a < d {
        d / v + v / a
    } else {
        2.0 * (d / a).sqrt()
    }
}

/// Time-optimal rest-to-rest time (zero acceleration at both ends) of a triple integrator over `d`
/// under `v`, `a`, `j`: the symmetric S-curve. Accelerating to a peak speed `vp` takes
/// `vp / a + a / j` over `vp (vp / a + a / j) / 2` when `vp >= a^2 / j` (the acceleration limit is
/// reached), else `2 sqrt(vp / j)` over `vp sqrt(vp / j)`; the peak is `v` when both ramps fit in
/// `d`, else the `vp` whose two ramps cover `d` (bisection).
fn s_curve(d: f64, v: f64, a: f64, j: f64) -> f64 {
    let ramp = |vp: f64| {
        if vp >= a * a / j {
            (vp / a + a / j, vp * (vp / a + a / j) / 2.0)
        } else {
            (2.0 * (vp / j).sqrt(), vp * (vp / j).sqrt())
        }
    };
    let (t, s) = ramp(v);
    if 2.0 * s <= d {
        return 2.0 * t + (d - 2.0 * s) / v;
    }
    let (mut lo, mut hi) = (0.0, v);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if 2.0 * ramp(mid).1 < d {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    2.0 * ramp(0.5 * (lo + hi)).0
}

/// Joint 6 alone turning by `d`: the tool point stays, the tool spins about its own axis, which is
/// the slerp between the two poses, so the joint path stays the straight line (no insertions) with
/// `|dq6/ds| = 1`.
fn joint6(robot: &Robot, d: f64, points: usize) -> (Vec<Pose>, JointPath) {
    let joints: Vec<Joints> = (0..points)
        .map(|k| {
            let mut q = Q0;
            q[5] += d * k as f64 / (points - 1) as f64;
            q
        })
        .collect();
    let (poses, path) = path_through(robot, &joints, DeviationBound::default());
    assert_eq!(path.deviation().inserted, 0);
    (poses, path)
}

#[test]
fn known_answers_velocity_and_acceleration() {
    let robot = Robot::akb_irv1();
    // (distance, v, a): bang-bang (v never reached), trapezoid, a short move.
    for (d, v, a) in [(1.0, 10.0, 2.0), (1.0, 0.5, 2.0), (2.0, 2.7, 8.7), (0.01, 1.0, 1.0)] {
        for points in [2, 7] {
            let (_, path) = joint6(&robot, d, points);
            let timed = parameterize(&robot, &path, &limits(v, a, None), &ParamSettings::default()).unwrap();
            let exact = trapezoid(d, v, a);
            let ratio = timed.duration() / exact;
            assert!(
                ratio >= 1.0 - 1e-9,
                "d {d} v {v} a {a}: {} faster than the optimum {exact}",
                timed.duration()
            );
            assert!(ratio <= 1.002, "d {d} v {v} a {a}: {} vs {exact}", timed.duration());
        }
    }
}

#[test]
fn known_answers_jerk() {
    let robot = Robot::akb_irv1();
    // S-curves: acceleration limit reached or not, velocity limit reached or not.
    for (d, v, a, j) in [
        (1.0, 10.0, 2.0, 20.0),
        (1.0, 0.5, 2.0, 20.0),
        (2.0, 2.7, 8.7, 87.0),
        (0.3, 2.7, 8.7, 87.0),
        (0.01, 1.0, 1.0, 10.0),
    ] {
        let (_, path) = joint6(&robot, d, 2);
        let timed = parameterize(&robot, &path, &limits(v, a, Some(j)), &ParamSettings::default()).unwrap();
        let exact = s_curve(d, v, a, j);
        let ratio = timed.duration() / exact;
        assert!(
            ratio >= 1.0 - 1e-9,
            "d {d}: {} faster than the optimum {exact}",
            timed.duration()
        );
        assert!(
            ratio <= 1.01,
            "d {d} v {v} a {a} j {j}: {} vs {exact} ({ratio})",
            timed.duration()
        );
        let end = timed.state(timed.duration());
        assert!(
            end.qd[5].abs() < 1e-12 && end.qdd[5].abs() < 1e-9,
            "rest with zero acceleration at the end"
        );
    }
}

/// Two joints moving together on a straight joint path: the path parameter's limits are the
/// tightest joint's, `v_s = min_j v_j / |q'_j|`, `a_s = min_j a_j / |q'_j|`.
#[test]
fn known_answer_two_joints() {
    let robot = Robot::akb_irv1();
    let mut q1 = Q0;
    q1[1] += 0.3;
    q1[2] -= 0.4;
    let big = DeviationBound {
        position: 10.0,
        orientation: 10.0,
    };
    let (_, path) = path_through(&robot, &[Q0, q1], big);
    let lim = TrackingLimits {
        velocity: [2.0, 0.6, 1.0, 2.0, 2.0, 2.0],
        acceleration: [5.0, 3.0, 1.5, 5.0, 5.0, 5.0],
        jerk: None,
        tool_speed: None,
    };
    let (d1, d2) = (0.3 / 0.5, 0.4 / 0.5); // |q'| of joints 2 and 3 (s is the chord, 0.5)
    let vs = (lim.velocity[1] / d1).min(lim.velocity[2] / d2);
    let as_ = (lim.acceleration[1] / d1).min(lim.acceleration[2] / d2);
    let exact = trapezoid(0.5, vs, as_);
    let timed = parameterize(&robot, &path, &lim, &ParamSettings::default()).unwrap();
    let ratio = timed.duration() / exact;
    assert!((1.0 - 1e-9..=1.002).contains(&ratio), "{} vs {exact}", timed.duration());
}

#[test]
fn single_point_and_repeated_waypoints() {
    let robot = Robot::akb_irv1();
    let lim = TrackingLimits::from_robot(&robot, Some(0.1)).unwrap();
    // One point, and the same point five times: duration 0, at rest.
    for n in [1, 5] {
        let (_, path) = path_through(&robot, &vec![Q0; n], DeviationBound::default());
        assert_eq!(path.s_end(), 0.0);
        let timed = parameterize(&robot, &path, &lim, &ParamSettings::default()).unwrap();
        assert_eq!(timed.duration(), 0.0);
        assert_eq!(timed.status(), ParamStatus::Point);
        assert_eq!(timed.waypoint_times(), vec![0.0; n]);
        let st = timed.state(1.0);
        assert_eq!(st.q, Q0);
        assert!(st.qd.iter().chain(&st.qdd).all(|v| *v == 0.0));
    }
    // Repeated waypoints inside a motion: zero-length stretches share one time.
    let mut q1 = Q0;
    q1[5] += 0.5;
    let mut q2 = q1;
    q2[5] += 0.5;
    let joints = [Q0, Q0, q1, q1, q1, q2];
    let (poses, path) = path_through(&robot, &joints, DeviationBound::default());
    assert_eq!(path.knots().len(), 3);
    let timed = parameterize(&robot, &path, &lim, &ParamSettings::default()).unwrap();
    let wt = timed.waypoint_times();
    assert!(wt[0] == 0.0 && wt[1] == 0.0 && wt[2] == wt[3] && wt[3] == wt[4] && wt[2] > 0.0);
    assert!((wt[5] - timed.duration()).abs() < 1e-12);
    for (k, &t) in wt.iter().enumerate() {
        let q = timed.state(t).q;
        assert!(
            q.iter().zip(&joints[k]).all(|(a, b)| (a - b).abs() < 1e-9),
            "waypoint {k}"
        );
    }
    let f = support::dense_check(&robot, &timed, &lim, &poses, 2000.0);
    support::assert_within(&f, (1e-3, 5e-3), "repeated waypoints");
}

/// Joint 6 turning one way and back: at the turn every joint stands still (`q' = 0`), and the path
/// speed there is bounded by the acceleration alone (`|q''| sdot^2 <= a`).
#[test]
fn turn_where_all_joints_stand_still() {
    let robot = Robot::akb_irv1();
    let mut q1 = Q0;
    q1[5] += 1.0;
    let joints = [Q0, q1, Q0];
    let (poses, path) = path_through(&robot, &joints, DeviationBound::default());
    let mid = path.eval(path.waypoint_s()[1]);
    assert!(mid.dq.iter().all(|d| d.abs() < 1e-12));
    for jerk in [None, Some(50.0)] {
        let lim = limits(2.0, 3.0, jerk);
        let timed = parameterize(&robot, &path, &lim, &ParamSettings::default()).unwrap();
        assert!(
            matches!(timed.status(), ParamStatus::Solved { .. }),
            "{:?}",
            timed.status()
        );
        let f = support::dense_check(&robot, &timed, &lim, &poses, 2000.0);
        support::assert_within(&f, (1e-3, 5e-3), "turn");
        // Joint 6 is at rest at the turn, so each half is at least a rest-to-rest move of 1 rad
        // under velocity and acceleration (with jerk limits the turn need not have zero
        // acceleration, so that is the bound in both cases): never faster than twice that.
        let va = limits(2.0, 3.0, None);
        let single = parameterize(&robot, &joint6(&robot, 1.0, 2).1, &va, &ParamSettings::default()).unwrap();
        assert!(timed.duration() >= 2.0 * trapezoid(1.0, 2.0, 3.0) * (1.0 - 1e-9));
        assert!(single.duration() >= trapezoid(1.0, 2.0, 3.0) * (1.0 - 1e-9));
    }
}

/// A tool path across the wrist singularity: the wrist joints swing fast while the tool barely
/// moves. No NaN, no panic, every limit held.
#[test]
fn across_the_wrist_singularity() {
    let robot = Robot::akb_irv1();
    let mut qa = Q0;
    qa[4] = 0.02;
    let mut qb = qa;
    qb[4] = -0.02;
    qb[3] += 0.3;
    qb[5] -= 0.3;
    let joints: Vec<Joints> = (0..11)
        .map(|k| {
            let w = k as f64 / 10.0;
            std::array::from_fn(|j| qa[j] + w * (qb[j] - qa[j]))
        })
        .collect();
    let (poses, path) = path_through(&robot, &joints, DeviationBound::default());
    for lim in [
        TrackingLimits::from_robot(&robot, Some(0.1)).unwrap(),
        limits(2.0, 5.0, None),
    ] {
        let timed = parameterize(&robot, &path, &lim, &ParamSettings::default()).unwrap();
        assert!(timed.duration().is_finite() && timed.duration() > 0.0);
        let f = support::dense_check(&robot, &timed, &lim, &poses, 2000.0);
        support::assert_within(&f, (1e-3, 5e-3), "wrist singularity");
    }
}

#[test]
fn bad_settings_name_the_field() {
    let robot = Robot::akb_irv1();
    let (_, path) = joint6(&robot, 0.5, 2);
    let good = TrackingLimits::from_robot(&robot, Some(0.1)).unwrap();
    let field = |e: Error| match e {
        Error::InvalidSetting { field, .. } => field,
        other => panic!("expected InvalidSetting, got {other}"),
    };
    let run = |l: &TrackingLimits, s: &ParamSettings| parameterize(&robot, &path, l, s).map(|_| ());
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let mut l = good;
        l.velocity[3] = bad;
        assert_eq!(
            field(run(&l, &ParamSettings::default()).unwrap_err()),
            "limits.velocity"
        );
        let mut l = good;
        l.acceleration[0] = bad;
        assert_eq!(
            field(run(&l, &ParamSettings::default()).unwrap_err()),
            "limits.acceleration"
        );
        let mut l = good;
        l.jerk.as_mut().unwrap()[5] = bad;
        assert_eq!(field(run(&l, &ParamSettings::default()).unwrap_err()), "limits.jerk");
        let l = TrackingLimits {
            tool_speed: Some(bad),
            ..good
        };
        assert_eq!(
            field(run(&l, &ParamSettings::default()).unwrap_err()),
            "limits.tool_speed"
        );
        let s = ParamSettings {
            margin: if bad == 0.0 { 0.6 } else { bad },
            ..Default::default()
        };
        assert_eq!(field(run(&good, &s).unwrap_err()), "param.margin");
        let d = DeviationBound {
            position: bad,
            orientation: 1e-3,
        };
        assert_eq!(field(d.validate().unwrap_err()), "deviation.position");
    }
    let msg = run(
        &TrackingLimits {
            velocity: [1.0, 1.0, -2.0, 1.0, 1.0, 1.0],
            ..good
        },
        &ParamSettings::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(msg.contains("limits.velocity") && msg.contains("joint 3"), "{msg}");
    for s in [
        ParamSettings {
            subdivisions: 0,
            ..Default::default()
        },
        ParamSettings {
            min_grid_intervals: 3,
            ..Default::default()
        },
        ParamSettings {
            min_jerk_grid_intervals: 0,
            ..Default::default()
        },
        ParamSettings {
            jerk_iterations: 0,
            ..Default::default()
        },
    ] {
        assert!(field(run(&good, &s).unwrap_err()).starts_with("param."));
    }
    // Joint vectors that are not the poses' IK, and mismatched lengths.
    let poses = vec![fk(&robot, &Q0).unwrap(); 2];
    let mut other = Q0;
    other[0] += 0.1;
    let e = JointPath::through(&robot, &poses, &[Q0, other], &DeviationBound::default()).unwrap_err();
    assert_eq!(field(e), "joints[1]");
    let e = JointPath::through(&robot, &poses, &[Q0], &DeviationBound::default()).unwrap_err();
    assert_eq!(field(e), "joints");
}

/// The seeded property test: random tracking segments of 2 to 60 points, random limits (the
/// robot's scaled, jerk or not, a tool-speed cap or not); every limit held on a 2 kHz sampling and
/// on finite differences of q at 250 Hz, rest at both ends, the tool within the deviation bound by
/// FK, the waypoints passed in order.
#[test]
fn random_segments_hold_every_limit() {
    let robot = Robot::akb_irv1();
    let base = TrackingLimits::from_robot(&robot, Some(0.1)).unwrap();
    let strategy = (
        any::<u64>(),
        2usize..60,
        0.02f64..1.0,
        (0.3f64..3.0, 0.3f64..3.0, 0.3f64..3.0),
        prop::option::of(0.02f64..1.0),
        any::<bool>(),
    );
    let mut runner = common::runner(48);
    runner
        .run(&strategy, |(seed, points, scale, (kv, ka, kj), tool, jerk)| {
            let (poses, joints) = support::segment(&robot, seed % 100_000, points, scale);
            let path = JointPath::through(&robot, &poses, &joints, &DeviationBound::default()).unwrap();
            let lim = TrackingLimits {
                velocity: base.velocity.map(|v| v * kv),
                acceleration: base.acceleration.map(|a| a * ka),
                jerk: if jerk {
                    base.jerk.map(|j| j.map(|x| x * kj))
                } else {
                    None
                },
                tool_speed: tool,
            };
            let timed = parameterize(&robot, &path, &lim, &ParamSettings::default()).unwrap();
            check_timed(&robot, &timed, &lim, &poses, &joints, path.deviation().within_bound);
            Ok(())
        })
        .unwrap();
}

fn check_timed(
    robot: &Robot,
    timed: &TimedPath,
    lim: &TrackingLimits,
    poses: &[Pose],
    joints: &[Joints],
    within: bool,
) {
    let d = timed.duration();
    assert!(d.is_finite() && d >= 0.0);
    assert!(
        matches!(
            timed.status(),
            ParamStatus::Solved { .. } | ParamStatus::Point | ParamStatus::Slowed
        ),
        "status {:?}",
        timed.status()
    );
    if timed.status() == ParamStatus::Slowed {
        // The uniform slow-down past the tightening cap costs little: against many more tightenings.
        let more = ParamSettings {
            max_tightenings: 64,
            ..Default::default()
        };
        let tighter = parameterize(robot, timed.path(), lim, &more).unwrap();
        assert!(
            d <= 1.001 * tighter.duration(),
            "slowed down to {d}, {} with more tightenings",
            tighter.duration()
        );
    }
    let (a, b) = (timed.state(0.0), timed.state(d));
    for j in 0..6 {
        assert!(a.qd[j] == 0.0 && b.qd[j].abs() < 1e-12, "rest at both ends");
        if lim.jerk.is_some() {
            assert!(
                a.qdd[j].abs() < 1e-12 && b.qdd[j].abs() < 1e-9,
                "zero acceleration at both ends"
            );
        }
    }
    let wt = timed.waypoint_times();
    assert!(wt.windows(2).all(|w| w[0] <= w[1]) && wt[0] == 0.0 && (wt[wt.len() - 1] - d).abs() < 1e-9);
    for (k, &t) in wt.iter().enumerate() {
        let q = timed.state(t).q;
        assert!(
            q.iter().zip(&joints[k]).all(|(x, y)| (x - y).abs() < 1e-8),
            "waypoint {k} at {t}"
        );
    }
    let f = support::dense_check(robot, timed, lim, poses, 2000.0);
    let bound = if within {
        (1e-3, 5e-3)
    } else {
        (f64::INFINITY, f64::INFINITY)
    };
    support::assert_within(&f, bound, "random segment");
}

fn reference_limits(lim: &TrackingLimits) -> support::reference::RefLimits {
    support::reference::RefLimits {
        velocity: lim.velocity,
        acceleration: lim.acceleration,
        tool_speed: lim.tool_speed,
    }
}

/// Checks `timed` against the independent reference of `path` on `n` and `2 n` grid intervals:
/// never faster than the reference (beyond the reference's own discretisation error, estimated from
/// its two grids, and rounding), and within 1 % of it. Returns `duration / reference`.
fn against_reference(robot: &Robot, path: &JointPath, lim: &TrackingLimits, timed: &TimedPath, n: usize) -> f64 {
    let (reference, err) = support::reference::reference_duration(robot, path, &reference_limits(lim), n);
    let d = timed.duration();
    assert!(
        err <= 1e-3 * reference,
        "the reference has not converged: {reference} +- {err}"
    );
    assert!(
        d >= reference - 2.0 * err - 1e-9 * reference,
        "{d} is faster than the time-optimal reference {reference} (+- {err}): some limit must be broken"
    );
    assert!(
        d <= 1.01 * reference,
        "{d} is more than 1 % slower than the reference {reference}"
    );
    d / reference
}

/// The reference itself against the closed forms (one joint: trapezoid or bang-bang), so that the
/// optimality test below compares with a reference known to be right.
#[test]
fn reference_matches_closed_forms() {
    let robot = Robot::akb_irv1();
    for (d, v, a) in [(1.0, 10.0, 2.0), (1.0, 0.5, 2.0), (2.0, 2.7, 8.7)] {
        let (_, path) = joint6(&robot, d, 3);
        let lim = support::reference::RefLimits {
            velocity: [v; 6],
            acceleration: [a; 6],
            tool_speed: None,
        };
        let (r, err) = support::reference::reference_duration(&robot, &path, &lim, 2000);
        let exact = trapezoid(d, v, a);
        assert!(
            (r - exact).abs() <= 1e-4 * exact && err <= 1e-4 * exact,
            "{r} +- {err} vs {exact}"
        );
    }
}

/// Optimality on small cases: seeded random segments of 2 to 8 points under random velocity,
/// acceleration and (or not) tool-speed limits, against the independent reference.
#[test]
fn duration_matches_an_independent_reference() {
    let robot = Robot::akb_irv1();
    let base = TrackingLimits::from_robot(&robot, None).unwrap();
    let strategy = (
        any::<u64>(),
        2usize..9,
        0.05f64..1.0,
        (0.3f64..3.0, 0.3f64..3.0),
        prop::option::of(0.02f64..1.0),
    );
    let worst = std::cell::Cell::new(0.0f64);
    let mut runner = common::runner(24);
    runner
        .run(&strategy, |(seed, points, scale, (kv, ka), tool)| {
            let (_, joints) = support::segment(&robot, seed % 100_000, points, scale);
            let poses: Vec<Pose> = joints.iter().map(|q| fk(&robot, q).unwrap()).collect();
            let path = JointPath::through(&robot, &poses, &joints, &DeviationBound::default()).unwrap();
            let lim = TrackingLimits {
                velocity: base.velocity.map(|v| v * kv),
                acceleration: base.acceleration.map(|a| a * ka),
                jerk: None,
                tool_speed: tool,
            };
            let timed = parameterize(&robot, &path, &lim, &ParamSettings::default()).unwrap();
            let r = against_reference(&robot, &path, &lim, &timed, 4000);
            worst.set(worst.get().max(r));
            Ok(())
        })
        .unwrap();
    println!("largest duration / reference: {}", worst.get());
}

/// The longest tracking segment of each of the paper's Experiments 1-4 (1000 points; the longest
/// run of consecutive points on one branch without a joint jump): every limit held in continuous
/// time under the robot's rates with and without jerk, with and without the 0.1 m/s tool-speed cap,
/// rest at both ends; without jerk, the duration against the independent reference.
#[test]
fn experiment_segments() {
    use ikpath::kinematics::Branch;
    use ikpath::path::experiments::{experiment, DEFAULT_POINTS, NUMBERS};
    let robot = Robot::akb_irv1();
    let rates = TrackingLimits::from_robot(&robot, Some(0.1)).unwrap();
    for number in NUMBERS {
        let tool_path = experiment(number, DEFAULT_POINTS).unwrap();
        let all = tool_path.poses();
        let (first, joints) = Branch::ALL
            .iter()
            .flat_map(|&b| support::runs_on_branch(&robot, all, b))
            .max_by_key(|(_, run)| run.len())
            .unwrap_or_else(|| panic!("Experiment {number}: no segment"));
        let poses = &all[first..first + joints.len()];
        let path = JointPath::through(&robot, poses, &joints, &DeviationBound::default()).unwrap();
        for (jerk, tool) in [(true, true), (false, true), (true, false), (false, false)] {
            let lim = TrackingLimits {
                jerk: if jerk { rates.jerk } else { None },
                tool_speed: if tool { rates.tool_speed } else { None },
                ..rates
            };
            let timed = parameterize(&robot, &path, &lim, &ParamSettings::default()).unwrap();
            check_timed(&robot, &timed, &lim, poses, &joints, path.deviation().within_bound);
            if !jerk {
                let n = 20 * path.knots().len();
                let r = against_reference(&robot, &path, &lim, &timed, n);
                println!(
                    "Experiment {number}: {} points from {first}, tool cap {tool}: {} s, {r} x reference",
                    joints.len(),
                    timed.duration()
                );
            }
        }
    }
}

/// A seeded case whose jerk stage once bounced off the speed cap in alternate intervals (the
/// profile bulged above the cap between grid points).
#[test]
fn speed_cap_without_bouncing() {
    let robot = Robot::akb_irv1();
    let base = TrackingLimits::from_robot(&robot, Some(0.1)).unwrap();
    let (poses, joints) = support::segment(&robot, 12775727492977286947u64 % 100_000, 54, 0.8826614357114895);
    let path = JointPath::through(&robot, &poses, &joints, &DeviationBound::default()).unwrap();
    let lim = TrackingLimits {
        velocity: base.velocity.map(|v| v * 0.733742490716826),
        acceleration: base.acceleration.map(|a| a * 2.0868229643386975),
        jerk: base.jerk.map(|j| j.map(|x| x * 0.749915894763777)),
        tool_speed: None,
    };
    let timed = parameterize(&robot, &path, &lim, &ParamSettings::default()).unwrap();
    check_timed(&robot, &timed, &lim, &poses, &joints, path.deviation().within_bound);
}

/// A seeded case whose jerk-stage end piece was cut by the acceleration at its inner end: the end
/// piece's `sdddot` must follow the cut (it once did not, and `sdot` jumped where the piece
/// starts, which only finite differences see). Coarse grid, no margin, tightening allowed.
#[test]
fn end_piece_cut_by_the_acceleration() {
    let robot = Robot::akb_irv1();
    let lim = TrackingLimits::from_robot(&robot, Some(0.1)).unwrap();
    let (poses, joints) = support::segment(&robot, 10099167577844069373u64 % 100_000, 15, 0.32030381696718313);
    let path = JointPath::through(&robot, &poses, &joints, &DeviationBound::default()).unwrap();
    let settings = ParamSettings {
        margin: 0.0,
        min_grid_intervals: 20,
        min_jerk_grid_intervals: 20,
        ..Default::default()
    };
    let timed = parameterize(&robot, &path, &lim, &settings).unwrap();
    check_timed(&robot, &timed, &lim, &poses, &joints, path.deviation().within_bound);
}
