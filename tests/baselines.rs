//! The baselines on known-answer availability tables (each answer derived in its comment), on the
//! paper's Table 5, and as properties on seeded random tables and random paths.

use std::collections::BTreeMap;

use ikpath::baselines::{Fixed, Nearest};
use ikpath::baselines::{Pair, Paper};
use ikpath::candidates::{Availability, Candidate, CandidateSet, Run};
use ikpath::execute::strategy;
use ikpath::kinematics::Branch;
use ikpath::path::random::{random_path, RandomPathSettings};
use ikpath::plan::{plan, Exact, Plan, PlanSettings, Problem, Strategy};
use ikpath::plan::{StrategyKind, StrategyOptions};
use ikpath::robot::{LimitSet, Robot};
use ikpath::Error;
use proptest::prelude::*;

mod common;
use common::runner;

fn b(label: &str) -> Branch {
    Branch::from_label(label).unwrap()
}

/// A published-style table: `n` points, runs per label.
fn table(n: usize, runs: &[(&str, &[(usize, usize)])]) -> Availability {
    let mut m = BTreeMap::new();
    for (l, rs) in runs {
        m.insert(b(l), rs.iter().map(|&(first, last)| Run { first, last }).collect());
    }
    let set = if runs.iter().any(|(l, _)| l.ends_with('f')) {
        CandidateSet::All8
    } else {
        CandidateSet::Paper4
    };
    Availability::from_runs(set, n, &m).unwrap()
}

fn run(s: &dyn Strategy, a: &Availability) -> Plan {
    plan(s, &Problem::new(a, &PlanSettings::default())).unwrap()
}

fn blocks(p: &Plan) -> Vec<(String, usize, usize)> {
    p.metrics
        .blocks
        .iter()
        .map(|b| (b.label.label().to_string(), b.first, b.last))
        .collect()
}

fn bl(v: &[(&str, usize, usize)]) -> Vec<(String, usize, usize)> {
    v.iter().map(|&(l, f, t)| (l.to_string(), f, t)).collect()
}

fn table5() -> Availability {
    Availability::read_json(concat!(env!("CARGO_MANIFEST_DIR"), "/baselines/data/table5.json")).unwrap()
}

/// The shipped file is the paper's Table 5, exactly.
#[test]
fn table5_file_is_the_papers_table() {
    let a = table5();
    assert_eq!(a.len(), 1000);
    assert_eq!(
        a,
        table(
            1000,
            &[
                ("1", &[(532, 1000)]),
                ("2", &[(1, 457)]),
                ("3", &[(389, 873)]),
                ("4", &[(168, 436)])
            ]
        )
    );
    assert!(a.uncovered().is_empty());
    assert!(!a.has_joints());
}

/// The paper's Table 5 through the pair-priority rule: what the text reports, 2 -> 3 -> 1 with 2
/// transitions. Where ours fall: configuration 3 from point 458 (the first point where 2 is no
/// longer available; the paper names 457, the last point of 2's segment: the same boundary) and
/// configuration 1 from point 532 (the first point of 1's segment, where the priority pair becomes
/// available again and the fill from the rear pair ends: the paper's 532). Not 874, where 3's run
/// ends: Step 3 fills only the points the priority pair cannot cover (see `paper::step3`).
#[test]
fn paper_rule_on_table5() {
    let a = table5();
    let t = Paper::default().trace(&a);
    let (pair, coverage) = (t.priority, t.coverage);
    // Front covers 1..=457 and 532..=1000: 457 + 469; rear 168..=873: 706 (the paper: 925 and 705).
    assert_eq!((pair, coverage), (Pair::Front, (457 + 469, 873 - 168 + 1)));
    let p = run(&Paper::default(), &a);
    assert!(p.metrics.feasible);
    assert_eq!(p.metrics.label_switches, 2);
    assert_eq!(blocks(&p), bl(&[("2", 1, 457), ("3", 458, 531), ("1", 532, 1000)]));
    let at: Vec<(usize, &str, &str)> = p
        .metrics
        .switches
        .iter()
        .map(|s| (s.at, s.from.label(), s.to.label()))
        .collect();
    assert_eq!(at, vec![(458, "2", "3"), (532, "3", "1")]);
    // Step 4 has nothing to merge here: Step 3 already gives the final labels.
    let t = Paper::default().trace(&a);
    assert_eq!(t.step3, t.step4);
    // And 2 is the minimum: the exact planner agrees on the count (no single label covers 1..1000,
    // and no two labels' runs chain from 1 to 1000: 2 ends at 457, and only 1 reaches 1000, from 532).
    assert_eq!(run(&Exact::default(), &a).metrics.label_switches, 2);
}

/// The paper's reference data file is well-formed and self-consistent.
#[test]
fn paper_sequences_file_is_consistent() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/baselines/data/paper_sequences.json"
    ))
    .unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert!(v["source"].as_str().unwrap().contains("Section 4"));
    let ex = v["experiments"].as_array().unwrap();
    assert_eq!(ex.len(), 4);
    for (k, e) in ex.iter().enumerate() {
        assert_eq!(e["experiment"], k + 1);
        let seq = e["sequence"].as_array().unwrap();
        let at = e["transition_points"].as_array().unwrap();
        assert_eq!(seq.len(), at.len() + 1);
        assert_eq!(e["transitions"].as_u64().unwrap() as usize, at.len());
        assert!(seq
            .iter()
            .all(|l| Branch::from_label(l.as_str().unwrap()).is_some_and(|b| b.is_paper())));
        assert!(at.windows(2).all(|w| w[0].as_u64() < w[1].as_u64()));
    }
}

/// One label everywhere: no switch, that label (with another label around only partly).
#[test]
fn known_answer_single_label() {
    let a = table(10, &[("4", &[(1, 10)]), ("1", &[(3, 6)])]);
    // Rear covers 10 points, front 4: rear pair; 4 reaches the end from point 1.
    let p = run(&Paper::default(), &a);
    assert_eq!(blocks(&p), bl(&[("4", 1, 10)]));
    assert_eq!(p.metrics.label_switches, 0);
}

/// Rear priority and a fill from the front pair at the start: 1 on 1..4, then 3 from 5.
#[test]
fn known_answer_fill_from_other_pair() {
    let a = table(20, &[("1", &[(1, 10)]), ("3", &[(5, 20)])]);
    // Front 10 points, rear 16: rear pair. Points 1..=4 only 1 (front) is available: filled with 1.
    let p = run(&Paper::default(), &a);
    assert_eq!(blocks(&p), bl(&[("1", 1, 4), ("3", 5, 20)]));
    assert_eq!(p.metrics.label_switches, 1);
}

/// Step 3 reaches furthest: at point 1 both 1 and 2 are available; 2 reaches 9, 1 reaches 4.
#[test]
fn known_answer_reaches_furthest() {
    let a = table(12, &[("1", &[(1, 4), (8, 12)]), ("2", &[(1, 9)])]);
    let p = run(&Paper::default(), &a);
    // 2 until it ends at 9, then 1 (the only front member at 10).
    assert_eq!(blocks(&p), bl(&[("2", 1, 9), ("1", 10, 12)]));
}

/// Step 4 merges: Step 3 gives 2 [1,3], 3 [4,5] (fill), 1 [6,8]; 3 is also available on 6..=8, so
/// 1's block takes label 3: 2 [1,3], 3 [4,8], one switch (the minimum: 2 alone ends at 3).
#[test]
fn known_answer_step4_merge() {
    let a = table(8, &[("2", &[(1, 3)]), ("1", &[(6, 8)]), ("3", &[(4, 8)])]);
    let t = Paper::default().trace(&a);
    assert_eq!(t.priority, Pair::Front); // front 6 points, rear 5
    let l = |v: &[Option<Branch>]| v.iter().map(|x| x.unwrap().label()).collect::<String>();
    assert_eq!(l(&t.step3), "22233111");
    assert_eq!(l(&t.step4), "22233333");
    let p = run(&Paper::default(), &a);
    assert_eq!(p.metrics.label_switches, 1);
    assert_eq!(run(&Exact::default(), &a).metrics.label_switches, 1);
}

/// Tie in Step 2 coverage goes to the front pair; tie in reach to the lower label.
#[test]
fn known_answer_ties() {
    let a = table(6, &[("2", &[(1, 6)]), ("1", &[(1, 6)]), ("3", &[(1, 6)])]);
    let t = Paper::default().trace(&a);
    assert_eq!(t.priority, Pair::Front);
    assert_eq!(blocks(&run(&Paper::default(), &a)), bl(&[("1", 1, 6)]));
}

/// Uncovered points are reported, never dropped; everything else is covered.
#[test]
fn known_answer_uncovered_gap() {
    let a = table(8, &[("1", &[(1, 3), (6, 8)])]);
    for s in [&Paper::default() as &dyn Strategy, &Fixed::default(), &Exact::default()] {
        let p = run(s, &a);
        assert!(!p.metrics.feasible);
        assert_eq!(p.metrics.uncovered, vec![Run { first: 4, last: 5 }]);
        assert_eq!(p.metrics.label_switches, 0);
        assert_eq!(blocks(&p), bl(&[("1", 1, 3), ("1", 6, 8)]));
    }
}

/// With 8 candidates the flipped partners join their shoulder's pair.
#[test]
fn eight_candidates_pairs() {
    // Front: 1f on 1..=10; rear 3 on 1..=6. Front covers 10: priority front, 1f throughout.
    let a = table(10, &[("1f", &[(1, 10)]), ("3", &[(1, 6)])]);
    let t = Paper::default().trace(&a);
    assert_eq!((t.priority, t.coverage), (Pair::Front, (10, 6)));
    assert_eq!(blocks(&run(&Paper::default(), &a)), bl(&[("1f", 1, 10)]));
}

#[test]
fn fixed_and_nearest_basics() {
    let c = |l: &str, q1: f64| Candidate {
        branch: b(l),
        q: Some([q1, 0.0, 0.0, 0.0, 0.0, 0.0]),
        tool_angle: 0.0,
    };
    let a = Availability::new(
        CandidateSet::Paper4,
        vec![
            vec![c("1", 0.0), c("3", 3.0)],
            vec![c("3", 2.9)],
            vec![],
            vec![c("1", 2.0), c("3", 3.0)],
        ],
    )
    .unwrap();
    // fixed 1: points 2 and 3 uncovered (3 has nothing at all, 2 has no 1).
    let f = run(&Fixed::default(), &a);
    assert_eq!(f.choice(), vec![Some(0), None, None, Some(0)]);
    // fixed 3: point 3 only.
    assert_eq!(
        run(&Fixed { label: b("3") }, &a).metrics.uncovered,
        vec![Run { first: 3, last: 3 }]
    );
    // nearest from home 0: 1 at point 1; only 3 at point 2; restart from home after the gap: 1 (2.0 < 3.0).
    let n = run(&Nearest::default(), &a);
    assert_eq!(n.choice(), vec![Some(0), Some(0), None, Some(0)]);
    // From home 3.0 it starts at 3 and, after the gap, picks 3 again.
    let n3 = run(
        &Nearest {
            home: [3.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        },
        &a,
    );
    assert_eq!(n3.choice(), vec![Some(1), Some(0), None, Some(1)]);
    // fixed with a flipped label on the 4-candidate set is a malformed call.
    let e = plan(&Fixed { label: b("1f") }, &Problem::new(&a, &PlanSettings::default()));
    assert!(matches!(e, Err(Error::InvalidSetting { .. })));
}

#[test]
fn nearest_needs_joint_values() {
    let e = plan(&Nearest::default(), &Problem::new(&table5(), &PlanSettings::default())).unwrap_err();
    match e {
        Error::InvalidSetting { reason, .. } => assert!(reason.contains("joint values")),
        other => panic!("{other:?}"),
    }
}

/// A non-finite home is refused, naming the joint: with it every distance would be NaN and the
/// first choice arbitrary.
#[test]
fn nearest_refuses_a_non_finite_home() {
    let c = Candidate {
        branch: b("1"),
        q: Some([0.0; 6]),
        tool_angle: 0.0,
    };
    let a = Availability::new(CandidateSet::Paper4, vec![vec![c], vec![c]]).unwrap();
    for bad in [f64::NAN, f64::INFINITY] {
        let mut home = [0.0; 6];
        home[2] = bad;
        let e = plan(&Nearest { home }, &Problem::new(&a, &PlanSettings::default())).unwrap_err();
        match e {
            Error::NonFinite { what, index, .. } => assert_eq!((what.as_str(), index), ("home", 2)),
            other => panic!("{other:?}"),
        }
    }
}

/// Within a label, 2pi copies: least travel from the previous choice, first at the start.
#[test]
fn copies_pick_least_travel() {
    let two_pi = 2.0 * std::f64::consts::PI;
    let c = |q6: f64| Candidate {
        branch: b("1"),
        q: Some([0.0, 0.0, 0.0, 0.0, 0.0, q6]),
        tool_angle: 0.0,
    };
    let a = Availability::new(
        CandidateSet::Paper4,
        vec![
            vec![c(3.0), c(3.0 - two_pi)],
            vec![c(3.2), c(3.2 - two_pi)],
            vec![c(-3.0 + two_pi), c(-3.0)],
        ],
    )
    .unwrap();
    for strat in [&Paper::default() as &dyn Strategy, &Fixed::default()] {
        let p = run(strat, &a);
        // 3.0 -> 3.2 -> 2pi - 3.0 = 3.28: always the copy near the previous value.
        assert_eq!(p.choice(), vec![Some(0), Some(0), Some(0)]);
    }
    // nearest from home 0 picks the copy nearest 0 at point 1: 3.0 vs 3.28: 3.0 (index 0).
    assert_eq!(run(&Nearest::default(), &a).choice()[0], Some(0));
}

/// Properties on seeded random tables: the paper rule uses only available candidates, leaves
/// exactly the points with no candidate uncovered, needs at least the exact planner's switches,
/// and gives the same labels on a table and on its JSON round trip.
#[test]
fn paper_rule_properties_on_random_tables() {
    runner(300)
        .run(
            &(any::<u64>(), 2usize..200, prop::bool::ANY, 0usize..4),
            |(seed, n, eight, max_runs)| {
                let set = if eight {
                    CandidateSet::All8
                } else {
                    CandidateSet::Paper4
                };
                let a = Availability::random(seed, n, set, max_runs).unwrap();
                let p = run(&Paper::default(), &a);
                for (i, c) in p.choice().iter().enumerate() {
                    match c {
                        Some(k) => prop_assert!(*k < a.points()[i].len()),
                        None => prop_assert!(a.points()[i].is_empty(), "coverable point {} left uncovered", i + 1),
                    }
                }
                prop_assert_eq!(&p.metrics.uncovered, &a.uncovered());
                let e = run(&Exact::default(), &a);
                prop_assert!(p.metrics.label_switches >= e.metrics.label_switches);
                let back = Availability::from_record(&a.to_record()).unwrap();
                prop_assert_eq!(&back, &a);
                prop_assert_eq!(run(&Paper::default(), &back).choice(), p.choice());
                // Step 4 never adds switches.
                let t = Paper::default().trace(&a);
                let switches = |v: &[Option<Branch>]| {
                    v.windows(2)
                        .filter(|w| matches!((w[0], w[1]), (Some(x), Some(y)) if x != y))
                        .count()
                };
                prop_assert!(switches(&t.step4) <= switches(&t.step3));
                Ok(())
            },
        )
        .unwrap();
}

/// On random paths (joint values known), every strategy of the registry gives a valid plan; the
/// covering ones cover every coverable point; nobody beats the exact planner's switch count; the
/// paper rule on the labels-only version of the same availability picks the same labels.
#[test]
fn all_strategies_on_random_paths() {
    let robot = Robot::akb_irv1();
    for seed in 0..12 {
        let path = random_path(
            &robot,
            &RandomPathSettings {
                seed,
                points: 120,
                ..Default::default()
            },
        )
        .unwrap();
        for (limits, set) in [
            (LimitSet::Table1, CandidateSet::All8),
            (LimitSet::Survey, CandidateSet::Paper4),
        ] {
            let a = Availability::compute(&robot, &path, limits, set).unwrap();
            assert!(a.has_joints());
            let settings = PlanSettings {
                wrap: PlanSettings::wrap_for(&robot, limits),
                ..Default::default()
            };
            let pr = Problem::new(&a, &settings);
            let exact = plan(&Exact::default(), &pr).unwrap();
            for k in StrategyKind::ALL {
                let p = plan(strategy(k, &StrategyOptions::default()).as_ref(), &pr).unwrap();
                assert_eq!(p.strategy, k.name());
                if k != StrategyKind::Fixed {
                    assert_eq!(p.metrics.uncovered, a.uncovered(), "{k} seed {seed}");
                }
                assert!(
                    p.metrics.label_switches >= exact.metrics.label_switches || !p.metrics.feasible,
                    "{k} seed {seed}"
                );
                assert!(p.metrics.reconfigurations.is_some());
            }
            let labels = |_: &Availability, p: &Plan| -> Vec<Option<Branch>> { p.labels() };
            let published = Availability::from_record(&a.to_record()).unwrap();
            let p1 = run(&Paper::default(), &a);
            let p2 = run(&Paper::default(), &published);
            assert_eq!(labels(&a, &p1), labels(&published, &p2));
        }
    }
}

#[test]
fn availability_record_checks() {
    let bad = |text: &str, field: &str| {
        let e = Availability::parse_json(text, "a.json").unwrap_err().to_string();
        assert!(e.starts_with("a.json: ") && e.contains(field), "{e}");
    };
    bad(r#"{"points": 5, "runs": {"1": [[1, 6]]}}"#, "runs.1");
    bad(r#"{"points": 5, "runs": {"1": [[0, 3]]}}"#, "line 1 column");
    bad(r#"{"points": 5, "runs": {"1": [[3, 2]]}}"#, "line 1 column");
    bad(r#"{"points": 5, "runs": {"7": [[1, 2]]}}"#, "unknown branch label");
    bad(
        r#"{"points": 5, "candidates": "4", "runs": {"1f": [[1, 2]]}}"#,
        "runs.1f",
    );
    bad(r#"{"points": 5, "runs": {"1": [[1, 3], [2, 5]]}}"#, "runs.1");
    bad(
        r#"{"points": 5, "runs": {"1": [[1, 3]]}, "uncovered": [[4, 4]]}"#,
        "uncovered",
    );
    bad(
        r#"{"points": 5, "runs": {"1": [[1, 3]]}, "uncovered": []}"#,
        "uncovered",
    );
    bad(r#"{"points": 1, "runs": {}}"#, "points");
    // Absent uncovered is fine; a correct one too.
    assert!(Availability::parse_json(r#"{"points": 5, "runs": {"1": [[1, 3]]}}"#, "a.json").is_ok());
    assert!(Availability::parse_json(
        r#"{"points": 5, "runs": {"1": [[1, 3]]}, "uncovered": [[4, 5]]}"#,
        "a.json"
    )
    .is_ok());
    // 8 candidates inferred from a flipped label.
    assert_eq!(
        Availability::parse_json(r#"{"points": 3, "runs": {"2f": [[1, 3]]}}"#, "a.json")
            .unwrap()
            .set(),
        CandidateSet::All8
    );
}

/// Availability computed from a path agrees with IK and the limits point by point (two routes).
#[test]
fn computed_availability_matches_ik_and_limits() {
    let robot = Robot::akb_irv1();
    let path = random_path(
        &robot,
        &RandomPathSettings {
            seed: 5,
            points: 80,
            ..Default::default()
        },
    )
    .unwrap();
    for limits in LimitSet::ALL {
        let a = Availability::compute(&robot, &path, limits, CandidateSet::Paper4).unwrap();
        for (i, pose) in path.poses().iter().enumerate() {
            let inside = ikpath::kinematics::ik(&robot, pose)
                .unwrap()
                .within_limits(&robot, limits);
            for br in Branch::PAPER {
                assert_eq!(a.points()[i].iter().any(|c| c.branch == br), inside[br.index()]);
            }
            for c in &a.points()[i] {
                let (dp, dr) = ikpath::kinematics::fk(&robot, &c.q.unwrap()).unwrap().distance(pose);
                assert!(dp < 1e-9 && dr < 1e-9);
            }
        }
        // Runs and uncovered partition the points.
        let covered: usize = a.points().iter().filter(|p| !p.is_empty()).count();
        let unc: usize = a.uncovered().iter().map(|r| r.len()).sum();
        assert_eq!(covered + unc, a.len());
    }
}

/// With a joint wider than 2pi, 8-candidate availability holds the 2pi copies, and the baselines'
/// within-label pick (least travel from the previous choice) never travels more than always taking
/// the first copy.
#[test]
fn copies_in_computed_availability() {
    use ikpath::robot::JointLimit;
    let akb = Robot::akb_irv1();
    let mut limits = *akb.limits();
    limits[5] = JointLimit {
        min: -2.0 * std::f64::consts::PI,
        max: 2.0 * std::f64::consts::PI,
    };
    let wide = Robot::new("wide", "test", *akb.dh().unwrap(), limits, Default::default()).unwrap();
    let path = random_path(
        &wide,
        &RandomPathSettings {
            seed: 11,
            points: 100,
            ..Default::default()
        },
    )
    .unwrap();
    let a = Availability::compute(&wide, &path, LimitSet::Table1, CandidateSet::All8).unwrap();
    let mut copies = 0;
    for (i, pose) in path.poses().iter().enumerate() {
        let sols = ikpath::kinematics::ik(&wide, pose).unwrap();
        for br in Branch::ALL {
            let want = sols.get(br).map_or(0, |s| {
                ikpath::kinematics::expand_copies(&wide, LimitSet::Table1, &s.q).len()
            });
            let got = a.points()[i].iter().filter(|c| c.branch == br).count();
            assert_eq!(got, want, "point {} branch {br}", i + 1);
            copies += got.saturating_sub(1);
        }
    }
    assert!(copies > 0, "the wide q6 range gives copies");
    let s = PlanSettings::default();
    for strat in [&Paper::default() as &dyn Strategy, &Fixed { label: b("1") }] {
        let p = plan(strat, &Problem::new(&a, &s)).unwrap();
        // Each pick is the least-travel copy of its label from the previous choice (first copy after
        // an uncovered point or at the start).
        for i in 0..a.len() {
            let Some(c) = p.point(i) else { continue };
            match (i > 0).then(|| p.point(i - 1)).flatten() {
                None => assert_eq!(p.choice()[i], a.points()[i].iter().position(|d| d.branch == c.label)),
                Some(prev) => {
                    let d = s.travel(&prev.joints.unwrap(), &c.joints.unwrap());
                    for o in a.points()[i].iter().filter(|o| o.branch == c.label) {
                        assert!(d <= s.travel(&prev.joints.unwrap(), &o.q.unwrap()));
                    }
                }
            }
        }
    }
}
