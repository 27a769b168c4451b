//! The time criterion: the exact planner minimises the plan's model duration (seconds, the timing
//! model of `ikpath::plan::`), exactly.
//!
//! - brute force: on random instances up to 8 points x 8 candidates the DP's duration is the least
//!   over every candidate sequence (bit for bit), and its plan reaches it;
//! - two routes to one optimum: the DP equals petgraph's Dijkstra on the same layered graph, bit for
//!   bit, on narrow layers and on wide ones (the branch and bound and the pruning of rest-to-rest
//!   evaluations);
//! - on seeded random paths the time plan's model duration is never above any other strategy's
//!   (the paper's rule, fixed, nearest, exact under the count criteria);
//! - the model's pieces: a continuous step is the larger of the path's time and the joints'
//!   velocity-limited time; a reconfiguration is the rest-to-rest duration plus the stop and resume
//!   charges, which are half of `stop_resume_time` at the continuous step's joint velocity;
//! - executed against the model: a trajectory that stops at every reconfiguration never takes less
//!   than the model without its stop charges (a lower bound), and the ratio to the model is printed;
//! - bad input: no rates in the robot -> an error naming the missing field.
//!
//! Case count and seed come from the environment (`IKPATH_CASES`, `IKPATH_SEED`).

use ikpath::candidates::{Availability, Candidate, CandidateSet};
use ikpath::kinematics::Branch;
use ikpath::plan::LayeredGraph;
use ikpath::plan::StrategyKind;
use ikpath::plan::{Cost, Criterion, Exact, PlanSettings, Problem, TimeModel};
use ikpath::trajectory::{rest_to_rest_duration, RateLimits};
use ikpath::{
    execute::plan_path,
    plan::PlanOptions,
    robot::{LimitSet, Robot},
};
use proptest::prelude::*;
use proptest::strategy::ValueTree;

mod common;
use common::{cert, runner};

/// A random time-criterion instance: candidates with joint values, rates, step times, settings.
#[derive(Debug, Clone)]
struct Instance {
    availability: Availability,
    settings: PlanSettings,
}

fn rates() -> impl Strategy<Value = RateLimits> {
    (
        prop::array::uniform6(0.5..4.0f64),
        prop::array::uniform6(1.0..20.0f64),
        prop::option::of(prop::array::uniform6(5.0..200.0f64)),
    )
        .prop_map(|(velocity, acceleration, jerk)| RateLimits {
            velocity,
            acceleration,
            jerk,
        })
}

/// `points` points of up to `width` candidates (at least one each), joint values in `[-3, 3]`.
fn instance(points: std::ops::RangeInclusive<usize>, width: usize) -> impl Strategy<Value = Instance> {
    let cand = (0usize..8, prop::array::uniform6(-3.0..3.0f64));
    let point = prop::collection::vec(cand, 1..=width);
    (
        prop::collection::vec(point, points),
        rates(),
        prop::option::of(prop::array::uniform6(0.05..1.5f64)),
        prop::array::uniform6(any::<bool>()),
        prop::array::uniform6(prop_oneof![Just(1.0), 0.0..2.0f64]),
        0.0..0.5f64,
    )
        .prop_flat_map(|(pts, rates, continuity, wrap, weights, st)| {
            let n = pts.len();
            (
                Just((pts, rates, continuity, wrap, weights)),
                prop::collection::vec(prop_oneof![Just(st), 0.0..0.5f64], n - 1),
            )
        })
        .prop_map(|((pts, rates, continuity, wrap, weights), step_time)| {
            let points = pts
                .into_iter()
                .map(|p| p.into_iter().map(|(b, q)| Candidate::new(Branch::ALL[b], q)).collect())
                .collect();
            Instance {
                availability: Availability::new(CandidateSet::All8, points).expect("valid availability"),
                settings: PlanSettings {
                    criterion: Criterion::Time,
                    weights,
                    continuity,
                    wrap,
                    time: Some(TimeModel { rates, step_time }),
                    ..PlanSettings::default()
                },
            }
        })
}

/// Wide layers shaped like a free tool axis: per point a few tracks (one label each, drifting
/// smoothly along the path), each with many close samples, so that continuous steps, near ties and
/// groups whose bounds are close to the incumbent are common.
fn wide_instance() -> impl Strategy<Value = Instance> {
    (
        2usize..=12,
        prop::collection::vec(
            (
                0usize..8,
                prop::array::uniform6(-2.5..2.5f64),
                prop::array::uniform6(-0.05..0.05f64),
            ),
            2..=6,
        ),
        8usize..=40,
        rates(),
        prop::array::uniform6(0.05..0.3f64),
        prop::array::uniform6(any::<bool>()),
        any::<u64>(),
    )
        .prop_map(|(n, tracks, samples, rates, continuity, wrap, seed)| {
            let mut state = seed | 1;
            let mut noise = move || {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
            };
            let points = (0..n)
                .map(|i| {
                    let mut p = Vec::new();
                    for (b, base, drift) in &tracks {
                        for k in 0..samples {
                            let q = std::array::from_fn(|j| {
                                base[j] + drift[j] * i as f64 + 0.01 * k as f64 * (j as f64 - 2.5) + 0.002 * noise()
                            });
                            p.push(Candidate::new(Branch::ALL[*b], q));
                        }
                    }
                    p
                })
                .collect();
            Instance {
                availability: Availability::new(CandidateSet::All8, points).expect("valid availability"),
                settings: PlanSettings {
                    criterion: Criterion::Time,
                    weights: [1.0; 6],
                    continuity: Some(continuity),
                    wrap,
                    time: Some(TimeModel {
                        rates,
                        step_time: vec![0.02; n - 1],
                    }),
                    ..PlanSettings::default()
                },
            }
        })
}

/// The stop and resume charges of every candidate, from their definition (docs/conventions.md
/// section 10.2), written out here rather than taken from the library's table: per candidate the
/// least `TimeModel::end_charge` over the continuous steps (same label, no jump) into it (stop) and
/// out of it (resume), 0 where there is none.
fn charges(inst: &Instance) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let pts = inst.availability.points();
    let s = &inst.settings;
    let m = s.time.as_ref().expect("a time model");
    let continuous = |a: &Candidate, b: &Candidate| {
        let (qa, qb) = (a.q.expect("joints"), b.q.expect("joints"));
        (a.branch == b.branch && !s.is_jump(&qa, &qb)).then(|| s.step(&qa, &qb))
    };
    let least = |it: &mut dyn Iterator<Item = f64>| {
        let v = it.fold(f64::INFINITY, f64::min);
        if v.is_finite() {
            v
        } else {
            0.0
        }
    };
    let stop = (0..pts.len())
        .map(|i| {
            pts[i]
                .iter()
                .map(|b| match i {
                    0 => 0.0,
                    _ => least(
                        &mut pts[i - 1]
                            .iter()
                            .filter_map(|a| continuous(a, b))
                            .map(|d| m.end_charge(i - 1, &d)),
                    ),
                })
                .collect()
        })
        .collect();
    let resume = (0..pts.len())
        .map(|i| {
            pts[i]
                .iter()
                .map(|a| match pts.get(i + 1) {
                    None => 0.0,
                    Some(next) => least(
                        &mut next
                            .iter()
                            .filter_map(|b| continuous(a, b))
                            .map(|d| m.end_charge(i, &d)),
                    ),
                })
                .collect()
        })
        .collect();
    (stop, resume)
}

/// The least cost over every candidate sequence, summed left to right as the DP sums (depth-first
/// with the running sum: the resume charge of the first candidate, every step with the stop and
/// resume charges of a reconfiguration, the stop charge of the last), and one sequence reaching it.
fn brute_force(inst: &Instance) -> (Cost, Vec<usize>) {
    let pts = inst.availability.points();
    let s = &inst.settings;
    let (stop, resume) = charges(inst);
    let mut best: Option<(Cost, Vec<usize>)> = None;
    let mut seq = Vec::with_capacity(pts.len());
    let only = |primary: f64| Cost {
        primary,
        secondary: 0.0,
    };
    #[allow(clippy::too_many_arguments)]
    fn go(
        pts: &[Vec<Candidate>],
        s: &PlanSettings,
        charges: (&[Vec<f64>], &[Vec<f64>]),
        only: &dyn Fn(f64) -> Cost,
        seq: &mut Vec<usize>,
        cost: Cost,
        best: &mut Option<(Cost, Vec<usize>)>,
    ) {
        let (stop, resume) = charges;
        let i = seq.len();
        if i == pts.len() {
            let total = cost + only(stop[i - 1][seq[i - 1]]);
            if !matches!(best, Some((b, _)) if total >= *b) {
                *best = Some((total, seq.clone()));
            }
            return;
        }
        for k in 0..pts[i].len() {
            let c = if i == 0 {
                Cost::ZERO + only(resume[0][k])
            } else {
                let j = seq[i - 1];
                cost + Cost::charged_edge(s, i - 1, &pts[i - 1][j], &pts[i][k], stop[i - 1][j], resume[i][k])
            };
            seq.push(k);
            go(pts, s, charges, only, seq, c, best);
            seq.pop();
        }
    }
    go(pts, s, (&stop, &resume), &only, &mut seq, Cost::ZERO, &mut best);
    best.expect("every point has a candidate")
}

fn check_brute_force(inst: &Instance) -> Result<(), TestCaseError> {
    let p = Exact::default()
        .solve(&Problem::new(&inst.availability, &inst.settings))
        .expect("valid problem");
    let (bf, _) = brute_force(inst);
    let dp = cert(&p).cost;
    // The primary is the least rounded sum, bit for bit; the secondary breaks ties.
    prop_assert_eq!(
        dp.primary.to_bits(),
        bf.primary.to_bits(),
        "DP {:?} vs brute force {:?}",
        dp,
        bf
    );
    prop_assert!(dp.approx_eq(&bf, 1e-9), "DP {:?} vs brute force {:?}", dp, bf);
    // The plan reaches the certified duration.
    let md = p.metrics.model_duration.expect("a time model and joints");
    prop_assert!(
        (md - dp.primary).abs() <= 1e-9 * dp.primary.max(1.0),
        "{} vs {}",
        md,
        dp.primary
    );
    Ok(())
}

#[test]
fn dp_equals_brute_force_under_the_time_model() {
    runner(48)
        .run(&instance(2..=8, 4), |inst| check_brute_force(&inst))
        .unwrap();
    runner(48)
        .run(&instance(2..=5, 8), |inst| check_brute_force(&inst))
        .unwrap();
}

/// The largest instance the brute-force check covers, 8 points x 8 candidates (16.7 million
/// sequences), once.
#[test]
fn dp_equals_brute_force_on_eight_by_eight() {
    let mut r = runner(1);
    let tree = instance(8..=8, 8).new_tree(&mut r).expect("a value");
    let mut inst = tree.current();
    // Exactly 8 candidates everywhere: all eight branches, repeated from the drawn ones.
    let pts: Vec<Vec<Candidate>> = inst
        .availability
        .points()
        .iter()
        .map(|p| {
            (0..8)
                .map(|k| {
                    let c = p[k % p.len()];
                    let q = c.q.expect("joints").map(|v| v + 0.1 * k as f64);
                    Candidate::new(Branch::ALL[k], q)
                })
                .collect()
        })
        .collect();
    inst.availability = Availability::new(CandidateSet::All8, pts).expect("valid");
    check_brute_force(&inst).unwrap();
}

/// Wide layers (beyond the kernel's whole-layer scan: the branch and bound) and narrow ones: the
/// DP equals Dijkstra on the same graph, both components bit for bit.
#[test]
fn dp_equals_dijkstra_under_the_time_model() {
    let narrow = instance(2..=30, 8).boxed();
    let wide = instance(2..=6, 120).boxed();
    for (strategy, cases) in [(narrow, 32), (wide, 16), (wide_instance().boxed(), 48)] {
        runner(cases)
            .run(&strategy, |inst| {
                let p = Exact::default()
                    .solve(&Problem::new(&inst.availability, &inst.settings))
                    .expect("valid problem");
                let g = LayeredGraph::build(&inst.availability, &inst.settings).expect("small graph");
                let (dp, dj) = (cert(&p).cost, g.shortest_cost());
                prop_assert_eq!(
                    (dp.primary.to_bits(), dp.secondary.to_bits()),
                    (dj.primary.to_bits(), dj.secondary.to_bits()),
                    "DP {:?} vs Dijkstra {:?}",
                    dp,
                    dj
                );
                Ok(())
            })
            .unwrap();
    }
}

#[test]
fn the_model_steps_are_as_documented() {
    let rates = RateLimits {
        velocity: [1.0, 2.0, 1.0, 1.0, 1.0, 1.0],
        acceleration: [4.0; 6],
        jerk: Some([40.0; 6]),
    };
    let m = TimeModel {
        rates,
        step_time: vec![0.25, 0.25],
    };
    let s = PlanSettings {
        criterion: Criterion::Time,
        continuity: Some([0.5; 6]),
        time: Some(m.clone()),
        ..PlanSettings::default()
    };
    let c = |b: usize, q: [f64; 6]| Candidate::new(Branch::ALL[b], q);
    let a = c(0, [0.0; 6]);
    // Continuous: the path's 0.25 s, unless a joint needs longer (0.4 rad at 1 rad/s: 0.4 s;
    // 0.4 rad on joint 2 at 2 rad/s: 0.2 s).
    assert_eq!(m.step(&s.joint_step(), 0, &a, &c(0, [0.1; 6])), Some(0.25));
    assert_eq!(
        m.step(&s.joint_step(), 0, &a, &c(0, [0.4, 0.0, 0.0, 0.0, 0.0, 0.0])),
        Some(0.4)
    );
    assert_eq!(
        m.step(&s.joint_step(), 0, &a, &c(0, [0.0, 0.4, 0.0, 0.0, 0.0, 0.0])),
        Some(0.25)
    );
    // A label switch or a jump (0.6 > 0.5 rad): the rest-to-rest duration.
    for b in [c(1, [0.1; 6]), c(0, [0.6, 0.0, 0.0, 0.0, 0.0, 0.0])] {
        let want = rest_to_rest_duration(&rates, &[0.0; 6], &b.q.unwrap());
        assert_eq!(m.step(&s.joint_step(), 1, &a, &b), Some(want));
    }
    // The DP's edge is the same.
    assert_eq!(
        Cost::edge(&s, 0, &a, &c(0, [0.4, 0.0, 0.0, 0.0, 0.0, 0.0])).primary,
        0.4
    );
}

/// Every strategy of the registry and the exact planner under each criterion, on seeded random
/// paths: the time plan's model duration is the least.
#[test]
fn the_time_plan_is_never_slower_in_the_model() {
    let robot = Robot::akb_irv1();
    let cases = std::env::var("IKPATH_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(12u64);
    for seed in 0..cases {
        let path = ikpath::path::random::random_path(
            &robot,
            &ikpath::path::random::RandomPathSettings {
                seed: 0x7135 + seed,
                points: 40,
                ..Default::default()
            },
        )
        .expect("a random path");
        // The model optimum itself (the executed selection may pick a plan of larger model duration).
        let base = PlanOptions {
            limits: LimitSet::Survey,
            criterion: Criterion::Time,
            executed_selection: false,
            ..PlanOptions::default()
        };
        let time = plan_path(&robot, &path, &base).expect("plans");
        let best = time.metrics.model_duration.expect("the robot has rates");
        assert!(
            (best - cert(&time).cost.primary).abs() <= 1e-9 * best.max(1.0),
            "seed {seed}: the plan's model duration is its certified optimum"
        );
        let mut others = Vec::new();
        for kind in StrategyKind::ALL {
            others.push((
                kind.to_string(),
                PlanOptions {
                    strategy: kind,
                    ..base.clone()
                },
            ));
        }
        for criterion in [Criterion::Label, Criterion::Reconfiguration] {
            others.push((
                format!("exact/{criterion:?}"),
                PlanOptions {
                    criterion,
                    ..base.clone()
                },
            ));
        }
        for (name, o) in others {
            let p = plan_path(&robot, &path, &o).expect("plans");
            if !p.metrics.feasible {
                continue;
            }
            let d = p.metrics.model_duration.expect("the robot has rates");
            assert!(
                best <= d * (1.0 + 1e-12),
                "seed {seed}: time plan {best} s, {name} {d} s"
            );
        }
    }
}

#[test]
fn no_rates_is_an_error_naming_the_field() {
    let akb = Robot::akb_irv1();
    let bare = Robot::new("bare", "test", *akb.dh().unwrap(), *akb.limits(), Default::default()).unwrap();
    let path = ikpath::path::experiments::experiment(1, 20).unwrap();
    let o = PlanOptions {
        limits: LimitSet::Survey,
        criterion: Criterion::Time,
        ..PlanOptions::default()
    };
    let e = plan_path(&bare, &path, &o).unwrap_err().to_string();
    assert!(e.contains("max_velocity"), "{e}");
    // The count criteria still plan, without a model duration.
    let p = plan_path(
        &bare,
        &path,
        &PlanOptions {
            criterion: Criterion::Reconfiguration,
            ..o
        },
    )
    .unwrap();
    assert_eq!(p.metrics.model_duration, None);
    // Settings without a model refuse the time criterion.
    let s = PlanSettings {
        criterion: Criterion::Time,
        ..PlanSettings::default()
    };
    assert!(s.validate().unwrap_err().to_string().contains("criterion"));
}

/// Executed against the model on seeded random paths (AKB-IRV1, survey limits), each time plan
/// stopping at every reconfiguration (no blends):
/// - the executed duration is never below the model without its stop charges (the tool never
///   exceeds its cap, no joint its velocity limit, and a rest-to-rest motion is time-optimal), a
///   real lower bound;
/// - how close the model with its charges comes is printed (`--nocapture`): the report shows the
///   same ratio per suite.
#[test]
fn executed_durations_against_the_model() {
    use ikpath::plan::plan;
    use ikpath::trajectory::{self, Settings};
    let robot = Robot::akb_irv1();
    let cases = std::env::var("IKPATH_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(8u64);
    let mut settings = Settings::default();
    settings.blend.enabled = false;
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for seed in 0..cases {
        let path = ikpath::path::random::random_path(
            &robot,
            &ikpath::path::random::RandomPathSettings {
                seed: 0x5eed + seed,
                points: 60,
                ..Default::default()
            },
        )
        .expect("a random path");
        let o = PlanOptions {
            limits: LimitSet::Survey,
            criterion: Criterion::Time,
            ..PlanOptions::default()
        };
        let (a, s) = (
            o.availability(&robot, &path).unwrap(),
            o.settings(&robot, &path).unwrap(),
        );
        let p = plan(&Exact::default(), &Problem::new(&a, &s)).expect("plans");
        if !p.metrics.feasible {
            continue;
        }
        let t = trajectory::from_plan(&robot, LimitSet::Survey, &path, &p, &s, &settings).expect("executes");
        assert!(
            t.summary().verified.ok,
            "seed {seed}: {:?}",
            t.summary().verified.failures
        );
        // The model without charges, from its steps.
        let m = s.time.as_ref().unwrap();
        let uncharged: f64 = (1..p.len())
            .map(|i| {
                let (pa, pb) = (p.point(i - 1).unwrap(), p.point(i).unwrap());
                let c = |x: &ikpath::plan::PlanPoint| Candidate::new(x.label, x.joints.unwrap());
                m.step(&s.joint_step(), i - 1, &c(pa), &c(pb)).unwrap()
            })
            .sum();
        let executed = t.duration();
        assert!(
            executed >= uncharged * (1.0 - 1e-6),
            "seed {seed}: executed {executed} s below the uncharged model {uncharged} s"
        );
        let model = p.metrics.model_duration.unwrap();
        lo = lo.min(executed / model);
        hi = hi.max(executed / model);
        assert!(model >= uncharged, "seed {seed}: the charges are not negative");
    }
    println!("executed / model (with charges), {cases} paths: {lo:.4} .. {hi:.4}");
}
