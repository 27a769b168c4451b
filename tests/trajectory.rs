//! Executed trajectories on real plans: the paper's Experiments 1-4 under every limit set where a
//! plan exists (every strategy, 4 and 8 candidates) and a seeded property test over random paths.
//! Every trajectory is checked from its output samples by a second route (own divided
//! differences, own FK distance to the path's polyline, the closed-form rest-to-rest time), not
//! through `verify`'s verdict, and against the plan it executes:
//! - every sample within every joint limit: position, and velocity / acceleration / jerk both from
//!   the sampled columns and from divided differences of the sampled values;
//! - rest at both ends; sample times `k / rate` with the last exactly at the end;
//! - on tracking samples, the tool speed (Jacobian) within the cap and the tool point within the
//!   deviation bound of the path's polyline (by FK), the orientation within its bound of the
//!   path's slerp;
//! - the reconfigurations are exactly the plan's (same count as `plan`'s metrics for the same
//!   settings, same points); a stop takes exactly the rest-to-rest time between its end states; a
//!   blend is off the path no longer than stop-move-resume over its window, and saves time;
//! - the summary adds up (duration, stop duration, savings) and agrees with the samples.
//!
//! Case count and seed of the property test come from `IKPATH_CASES` / `IKPATH_SEED`.

// Index loops mirror the per-joint formulas they check.
#![allow(clippy::needless_range_loop)]

use ikpath::candidates::{Availability, CandidateSet};
use ikpath::execute::strategy;
use ikpath::kinematics::{fk, jacobian};
use ikpath::path::random::{random_path, RandomPathSettings};
use ikpath::path::{experiments, ToolPath};
use ikpath::plan::Timing;
use ikpath::plan::{plan, Criterion, Plan, PlanSettings, Problem};
use ikpath::plan::{StrategyKind, StrategyOptions};
use ikpath::robot::{LimitSet, Robot};
use ikpath::trajectory::segment_deviation;
use ikpath::trajectory::{self, reconfiguration_points, Method, PlanData, SegmentId, Settings, Trajectory};
use ikpath::trajectory::{rest_to_rest_duration, RateLimits};
use nalgebra::Vector3;

mod common;

/// What the checks saw, summed over trajectories.
#[derive(Debug, Default, Clone, Copy)]
struct Seen {
    trajectories: usize,
    reconfigurations: usize,
    blends: usize,
    samples: usize,
}

fn plan_of(
    robot: &Robot,
    path: &ToolPath,
    limits: LimitSet,
    set: CandidateSet,
    kind: StrategyKind,
    criterion: Criterion,
) -> (PlanSettings, Plan) {
    let av = Availability::compute(robot, path, limits, set).unwrap();
    let dt = Timing::default().time_step(path).unwrap();
    let ps = PlanSettings::for_robot(robot, limits, criterion, Some(dt)).unwrap();
    let p = plan(
        strategy(kind, &StrategyOptions::default()).as_ref(),
        &Problem::new(&av, &ps),
    )
    .unwrap();
    (ps, p)
}

fn point_segment(a: &Vector3<f64>, b: &Vector3<f64>, x: &Vector3<f64>) -> f64 {
    let d = b - a;
    let l2 = d.norm_squared();
    let t = if l2 > 0.0 {
        ((x - a).dot(&d) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (x - (a + d * t)).norm()
}

/// `k! f[t0..tk]` for the values `v` at times `t` (k = len - 1): the k-th derivative at some time
/// inside the stencil.
fn divided(t: &[f64], v: &[f64]) -> f64 {
    let mut d = v.to_vec();
    for order in 1..t.len() {
        for i in 0..t.len() - order {
            d[i] = (d[i + 1] - d[i]) / (t[i + order] - t[i]);
        }
    }
    let k = t.len() - 1;
    d[0] * (1..=k).product::<usize>() as f64
}

/// Every property of the module docs; panics naming the first violation.
#[allow(clippy::too_many_arguments)]
fn check(
    robot: &Robot,
    limits: LimitSet,
    data: &PlanData,
    ps: &PlanSettings,
    p: &Plan,
    s: &Settings,
    traj: &Trajectory,
    what: &str,
) -> Seen {
    let rates = RateLimits::of_robot(robot).unwrap();
    let sum = traj.summary();
    let samples = traj.samples().unwrap();
    let n = samples.len();
    let lim = robot.limits_for(limits);
    let slack = 1.0 + 1e-6;
    assert_eq!(sum.samples, n, "{what}");
    // Sample times.
    for (k, x) in samples.iter().enumerate().take(n - 1) {
        assert_eq!(x.time, k as f64 / s.rate, "{what}: sample {k}");
    }
    assert_eq!(
        samples[n - 1].time,
        traj.duration(),
        "{what}: the last sample is the end"
    );
    assert!((sum.duration - traj.duration()).abs() < 1e-12);
    assert!(n == 1 || samples[n - 1].time - samples[n - 2].time <= 1.0 / s.rate + 1e-12);
    // Rest at both ends.
    for x in [&samples[0], &samples[n - 1]] {
        assert!(
            x.qd.iter().all(|v| v.abs() <= 1e-9),
            "{what}: not at rest at t = {}: {:?}",
            x.time,
            x.qd
        );
        if rates.jerk.is_some() {
            assert!(
                x.qdd.iter().all(|v| v.abs() <= 1e-9),
                "{what}: accelerating at t = {}: {:?}",
                x.time,
                x.qdd
            );
        }
    }
    // Columns and divided differences (stencils with a step below 0.1 ms are rounding noise).
    let t: Vec<f64> = samples.iter().map(|x| x.time).collect();
    for k in 0..n {
        let x = &samples[k];
        for i in 0..6 {
            assert!(
                x.q[i] >= lim[i].min - 1e-9 && x.q[i] <= lim[i].max + 1e-9,
                "{what}: joint {} = {} outside its limits at t = {}",
                i + 1,
                x.q[i],
                x.time
            );
            assert!(
                x.qd[i].abs() <= rates.velocity[i] * slack,
                "{what}: qd{} = {} at t = {}",
                i + 1,
                x.qd[i],
                x.time
            );
            assert!(
                x.qdd[i].abs() <= rates.acceleration[i] * slack,
                "{what}: qdd{} = {} at t = {}",
                i + 1,
                x.qdd[i],
                x.time
            );
        }
        for order in 1..=3 {
            if k + order >= n
                || t[k + 1..=k + order]
                    .iter()
                    .zip(&t[k..k + order])
                    .any(|(b, a)| b - a < 1e-4)
            {
                continue;
            }
            let ts = &t[k..=k + order];
            for i in 0..6 {
                let q: Vec<f64> = samples[k..=k + order].iter().map(|x| x.q[i]).collect();
                let d = divided(ts, &q);
                let (limit, name) = match order {
                    1 => (rates.velocity[i], "velocity"),
                    2 => (rates.acceleration[i], "acceleration"),
                    _ => match rates.jerk {
                        Some(j) => (j[i], "jerk"),
                        None => continue,
                    },
                };
                assert!(
                    d.abs() <= limit * slack + 1e-6,
                    "{what}: {name} of q{} by differences {} > {} at t = {}",
                    i + 1,
                    d,
                    limit,
                    t[k]
                );
                if order == 1 {
                    let qdd: Vec<f64> = samples[k..=k + 1].iter().map(|x| x.qdd[i]).collect();
                    if let Some(j) = rates.jerk {
                        let dj = divided(ts, &qdd);
                        assert!(
                            dj.abs() <= j[i] * slack + 1e-6,
                            "{what}: jerk of q{} from qdd {} > {} at t = {}",
                            i + 1,
                            dj,
                            j[i],
                            t[k]
                        );
                    }
                }
            }
        }
    }
    // Tool speed and deviation on tracking samples.
    let mut near = 0usize;
    let mut current = None;
    for x in &samples {
        let SegmentId::Track(k) = x.segment else {
            current = None;
            continue;
        };
        let seg = &sum.segments[k - 1];
        let poses = &data.poses[seg.first - 1..seg.last];
        if current != Some(k) {
            current = Some(k);
            near = 0;
        }
        let pose = fk(robot, &x.q).unwrap();
        let v = jacobian(robot, &x.q).unwrap().fixed_rows::<3>(0) * nalgebra::Vector6::from_row_slice(&x.qd);
        assert!(
            v.norm() <= s.speed * slack,
            "{what}: tool speed {} > {} at t = {}",
            v.norm(),
            s.speed,
            x.time
        );
        if poses.len() == 1 {
            let (dp, dr) = poses[0].distance(&pose);
            assert!(
                dp <= s.deviation.position + 1e-9 && dr <= s.deviation.orientation + 1e-9,
                "{what}"
            );
            continue;
        }
        // nearest polyline interval, searched forward from the previous sample's
        let lo = near.saturating_sub(3);
        let hi = (near + 40).min(poses.len() - 1);
        let (best, dp) = (lo..hi)
            .map(|j| {
                (
                    j,
                    point_segment(&poses[j].position, &poses[j + 1].position, &pose.position),
                )
            })
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap();
        near = best;
        assert!(
            dp <= s.deviation.position + 1e-9,
            "{what}: tool point {dp:.3e} m from the path at t = {} (segment {k}, interval {best})",
            x.time
        );
        let dr = (best.saturating_sub(1)..(best + 2).min(poses.len() - 1))
            .map(|j| segment_deviation(&poses[j], &poses[j + 1], &pose).1)
            .fold(f64::INFINITY, f64::min);
        assert!(
            dr <= s.deviation.orientation + 1e-9,
            "{what}: tool turned {dr:.3e} rad from the path at t = {}",
            x.time
        );
    }
    // Segment names in order: track1, reconf1, track2, ...
    let order = |id: SegmentId| match id {
        SegmentId::Track(k) => 2 * k - 2,
        SegmentId::Reconf(k) => 2 * k - 1,
        other => unreachable!("{what}: a plan that covers every point, without ends, has no {other}"),
    };
    assert!(
        samples.windows(2).all(|w| order(w[0].segment) <= order(w[1].segment)),
        "{what}"
    );
    // Reconfigurations: the plan's, timed no slower than stopping.
    let at = reconfiguration_points(ps, &data.labels, &data.joints);
    assert_eq!(
        Some(at.len()),
        p.metrics.reconfigurations,
        "{what}: plan and trajectory disagree on the count"
    );
    assert_eq!(
        sum.reconfigurations.iter().map(|r| r.at).collect::<Vec<_>>(),
        at,
        "{what}"
    );
    assert_eq!(sum.segments.len(), at.len() + 1);
    let mut saved = 0.0;
    let mut blends = 0;
    let segments: Vec<_> = traj.tracking_segments().collect();
    for (j, r) in sum.reconfigurations.iter().enumerate() {
        // the old branch's joint vector at point at - 1 and the new one's at point at
        let (qa, qb) = (
            segments[j].state(segments[j].duration()).q,
            segments[j + 1].state(0.0).q,
        );
        let close = |x: &[f64; 6], y: &[f64; 6]| x.iter().zip(y).all(|(a, b)| (a - b).abs() <= 1e-9);
        assert!(
            close(&qa, &data.joints[r.at - 2]) || ps.wrap.iter().any(|w| *w),
            "{what}: at {}",
            r.at
        );
        let closed = rest_to_rest_duration(&rates, &qa, &qb);
        assert!(
            (closed - r.rest_to_rest_duration).abs() <= 1e-9 * closed.max(1.0),
            "{what}: at {}: Ruckig {} vs closed form {}",
            r.at,
            r.rest_to_rest_duration,
            closed
        );
        match r.method {
            Method::Direct | Method::Detour => {
                assert!(
                    close(&traj.sample(r.start).0, &qa) && close(&traj.sample(r.end).0, &qb),
                    "{what}: at {}",
                    r.at
                );
                assert!(
                    ((r.end - r.start) - r.rest_to_rest_duration).abs() <= 1e-9,
                    "{what}: a stop takes the rest-to-rest time"
                );
                assert_eq!(r.stop_time, r.rest_to_rest_duration);
                assert_eq!(r.saved, 0.0);
            }
            Method::Blend => {
                blends += 1;
                assert!(r.saved >= s.blend.min_saving, "{what}: a blend must save time");
                assert!(
                    r.end - r.start <= r.stop_time - r.saved + 1e-9,
                    "{what}: off the path longer than its window"
                );
                assert!(r.stop_time >= r.rest_to_rest_duration, "{what}");
            }
        }
        saved += r.saved;
    }
    assert!(
        (sum.duration - (sum.stop_duration - saved)).abs() <= 1e-9 * sum.duration.max(1.0),
        "{what}: durations do not add up"
    );
    Seen {
        trajectories: 1,
        reconfigurations: at.len(),
        blends,
        samples: n,
    }
}

fn add(a: Seen, b: Seen) -> Seen {
    Seen {
        trajectories: a.trajectories + b.trajectories,
        reconfigurations: a.reconfigurations + b.reconfigurations,
        blends: a.blends + b.blends,
        samples: a.samples + b.samples,
    }
}

/// Every strategy with 4 and 8 candidates on `path`: the trajectory of every feasible plan is
/// checked; an infeasible plan is an error naming the uncovered point.
fn run_all(robot: &Robot, path: &ToolPath, limits: LimitSet, settings: &Settings) -> Seen {
    let mut seen = Seen::default();
    for set in [CandidateSet::Paper4, CandidateSet::All8] {
        for kind in StrategyKind::ALL {
            for criterion in [Criterion::Label, Criterion::Reconfiguration] {
                if kind != StrategyKind::Exact && criterion == Criterion::Reconfiguration {
                    continue; // the baselines do not minimise a criterion
                }
                let (ps, p) = plan_of(robot, path, limits, set, kind, criterion);
                let what = format!("{} {limits} {set:?} {kind} {criterion:?}", path.name());
                let r = trajectory::from_plan(robot, limits, path, &p, &ps, settings);
                if !p.metrics.feasible {
                    let e = r
                        .err()
                        .unwrap_or_else(|| panic!("{what}: an infeasible plan must not execute"))
                        .to_string();
                    assert!(e.contains("point"), "{what}: {e}");
                    continue;
                }
                let traj = r.unwrap_or_else(|e| panic!("{what}: {e}"));
                assert!(
                    traj.summary().verified.ok,
                    "{what}: {:?}",
                    traj.summary().verified.failures
                );
                let data = PlanData::from_plan(&p, path).unwrap();
                seen = add(seen, check(robot, limits, &data, &ps, &p, settings, &traj, &what));
            }
        }
    }
    seen
}

#[test]
fn experiments_under_every_limit_set() {
    let robot = Robot::akb_irv1();
    let s = Settings::default();
    let mut seen = Seen::default();
    for limits in [LimitSet::Table1, LimitSet::Survey, LimitSet::None] {
        for e in 1..=4 {
            let path = experiments::experiment(e, 200).unwrap();
            seen = add(seen, run_all(&robot, &path, limits, &s));
        }
    }
    eprintln!("experiments: {seen:?}");
    // Experiment 1 under the survey limits and all four without position limits are coverable.
    assert!(seen.trajectories >= 5 * 10, "{seen:?}");
    assert!(seen.reconfigurations > 0, "{seen:?}");
    // the blend path is exercised: some reconfigurations keep a verified blend (checked above)
    assert!(seen.blends > 0, "{seen:?}");
}

#[test]
fn experiments_at_1000_points_without_blends_and_with() {
    let robot = Robot::akb_irv1();
    for e in [1u8, 4] {
        let limits = if e == 1 { LimitSet::Survey } else { LimitSet::None };
        let path = experiments::experiment(e, 1000).unwrap();
        let (ps, p) = plan_of(
            &robot,
            &path,
            limits,
            CandidateSet::All8,
            StrategyKind::Exact,
            Criterion::Label,
        );
        let data = PlanData::from_plan(&p, &path).unwrap();
        let mut durations = Vec::new();
        for blend in [false, true] {
            let mut s = Settings::default();
            s.blend.enabled = blend;
            let traj = trajectory::build(&robot, limits, &data, &ps, &s).unwrap();
            assert!(traj.summary().verified.ok, "{:?}", traj.summary().verified.failures);
            check(
                &robot,
                limits,
                &data,
                &ps,
                &p,
                &s,
                &traj,
                &format!("experiment {e}, blend {blend}"),
            );
            durations.push(traj.duration());
        }
        // keeping the better of the two never makes the trajectory slower
        assert!(durations[1] <= durations[0] + 1e-9, "{durations:?}");
    }
}

#[test]
fn random_paths_property() {
    let robot = Robot::akb_irv1();
    let s = Settings::default();
    let totals = std::cell::Cell::new(Seen::default());
    let mut runner = common::runner_seeded(100, 0x7a1e_c70e);
    runner
        .run(&(0u64..1_000_000, proptest::bool::ANY), |(seed, table1)| {
            let path = random_path(
                &robot,
                &RandomPathSettings {
                    seed,
                    points: 120,
                    ..Default::default()
                },
            )
            .unwrap();
            let limits = if table1 { LimitSet::Table1 } else { LimitSet::Survey };
            let (ps, p) = plan_of(
                &robot,
                &path,
                limits,
                CandidateSet::All8,
                StrategyKind::Exact,
                Criterion::Reconfiguration,
            );
            if !p.metrics.feasible {
                return Ok(());
            }
            let traj = trajectory::from_plan(&robot, limits, &path, &p, &ps, &s).unwrap();
            assert!(
                traj.summary().verified.ok,
                "seed {seed} {limits}: {:?}",
                traj.summary().verified.failures
            );
            let data = PlanData::from_plan(&p, &path).unwrap();
            let seen = check(
                &robot,
                limits,
                &data,
                &ps,
                &p,
                &s,
                &traj,
                &format!("random seed {seed} {limits}"),
            );
            totals.set(add(totals.get(), seen));
            Ok(())
        })
        .unwrap();
    let t = totals.get();
    eprintln!("random paths: {t:?}");
    assert!(t.trajectories >= 50 && t.reconfigurations > 0, "{t:?}");
}

#[test]
fn plan_and_trajectory_agree_on_reconfigurations_without_limits() {
    // The count `plan` reports (its metrics) is the count the trajectory executes, for the same
    // flags; without position limits the joints are wrap-aware in both.
    let robot = Robot::akb_irv1();
    for e in 1..=4 {
        let path = experiments::experiment(e, 1000).unwrap();
        for set in [CandidateSet::Paper4, CandidateSet::All8] {
            let (ps, p) = plan_of(
                &robot,
                &path,
                LimitSet::None,
                set,
                StrategyKind::Exact,
                Criterion::Label,
            );
            let data = PlanData::from_plan(&p, &path).unwrap();
            let at = reconfiguration_points(&ps, &data.labels, &data.joints);
            assert_eq!(Some(at.len()), p.metrics.reconfigurations, "experiment {e} {set:?}");
        }
    }
}

#[test]
fn bad_settings_and_robots_are_errors_naming_the_field() {
    let robot = Robot::akb_irv1();
    let path = experiments::experiment(1, 20).unwrap();
    let (ps, p) = plan_of(
        &robot,
        &path,
        LimitSet::Survey,
        CandidateSet::All8,
        StrategyKind::Exact,
        Criterion::Label,
    );
    for (field, s) in [
        (
            "speed",
            Settings {
                speed: 0.0,
                ..Settings::default()
            },
        ),
        (
            "speed",
            Settings {
                speed: -0.1,
                ..Settings::default()
            },
        ),
        (
            "speed",
            Settings {
                speed: f64::NAN,
                ..Settings::default()
            },
        ),
        (
            "rate",
            Settings {
                rate: 0.0,
                ..Settings::default()
            },
        ),
        (
            "rate",
            Settings {
                rate: f64::INFINITY,
                ..Settings::default()
            },
        ),
    ] {
        let e = trajectory::from_plan(&robot, LimitSet::Survey, &path, &p, &ps, &s)
            .unwrap_err()
            .to_string();
        assert!(e.contains(field) && !e.contains('\n'), "{e}");
    }
    let bare = Robot::new(
        "bare",
        "test",
        *robot.dh().unwrap(),
        *robot.limits(),
        Default::default(),
    )
    .unwrap();
    let e = trajectory::from_plan(&bare, LimitSet::Survey, &path, &p, &ps, &Settings::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("max_velocity"), "{e}");
    // A plan that does not fit the path.
    let data = PlanData::from_plan(&p, &path).unwrap();
    let short = PlanData {
        poses: data.poses.clone(),
        joints: data.joints[1..].to_vec(),
        labels: data.labels[1..].to_vec(),
    };
    let e = trajectory::build(&robot, LimitSet::Survey, &short, &ps, &Settings::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("plan"), "{e}");
}

#[test]
fn without_jerk_limits_the_motion_is_acceleration_limited_and_verifies() {
    let akb = Robot::akb_irv1();
    let rates = ikpath::robot::Rates {
        jerk: None,
        ..*akb.rates()
    };
    let robot = Robot::new("no-jerk", "test", *akb.dh().unwrap(), *akb.limits(), rates).unwrap();
    let path = experiments::experiment(1, 200).unwrap();
    let (ps, p) = plan_of(
        &robot,
        &path,
        LimitSet::Survey,
        CandidateSet::All8,
        StrategyKind::Exact,
        Criterion::Label,
    );
    let traj = trajectory::from_plan(&robot, LimitSet::Survey, &path, &p, &ps, &Settings::default()).unwrap();
    let v = &traj.summary().verified;
    assert!(v.ok && v.max_jerk_ratio.is_none(), "{:?}", v.failures);
    assert!(traj.summary().limits.jerk.is_none());
    let data = PlanData::from_plan(&p, &path).unwrap();
    check(
        &robot,
        LimitSet::Survey,
        &data,
        &ps,
        &p,
        &Settings::default(),
        &traj,
        "no jerk limits",
    );
    // and it is faster than with them
    let with = trajectory::from_plan(&akb, LimitSet::Survey, &path, &p, &ps, &Settings::default()).unwrap();
    assert!(traj.duration() <= with.duration() + 1e-9);
}
