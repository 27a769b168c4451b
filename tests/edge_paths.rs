//! Degenerate paths, each with its expected status, through the library and the CLI:
//! - a path of exactly 2 points (the minimum);
//! - repeated points: a zero-length path (every point the same pose), whose time step falls back to
//!   `tol::MIN_TIME_STEP`, and a path that dwells (consecutive repeated points);
//! - a path entirely outside the workspace: nothing is available anywhere, so availability is one
//!   uncovered run over the whole path and every strategy's plan is infeasible with exactly that
//!   run; the exact planner's status is `Infeasible`.

use std::path::PathBuf;
use std::process::Command;

use ikpath::candidates::{Availability, CandidateSet, Run};
use ikpath::execute::strategy;
use ikpath::kinematics::{fk, Pose};
use ikpath::path::{io, ToolPath};
use ikpath::plan::ExactStatus;
use ikpath::plan::Timing;
use ikpath::plan::{plan, Criterion, Exact, PlanSettings, Problem};
use ikpath::plan::{StrategyKind, StrategyOptions};
use ikpath::robot::{LimitSet, Robot};
use ikpath::tol;

/// Joint vectors well inside Table 1's limits for configuration 1 (front-above, noflip).
fn q(k: usize) -> [f64; 6] {
    let t = k as f64 * 0.02;
    [0.1 + t, 0.4, -0.3 + t, 0.2, 0.6, -0.1 + t]
}

fn path_of(poses: Vec<Pose>) -> ToolPath {
    ToolPath::new("edge", poses).unwrap()
}

/// Plans with every strategy; returns (kind, plan) pairs.
fn all_plans(
    robot: &Robot,
    path: &ToolPath,
    limits: LimitSet,
) -> (Availability, Vec<(StrategyKind, ikpath::plan::Plan)>) {
    let av = Availability::compute(robot, path, limits, CandidateSet::Paper4).unwrap();
    let dt = Timing::default().time_step(path).unwrap();
    let settings = PlanSettings::for_robot(robot, limits, Criterion::Label, Some(dt)).unwrap();
    let problem = Problem::new(&av, &settings);
    let plans = StrategyKind::ALL
        .iter()
        .map(|&k| (k, plan(&*strategy(k, &StrategyOptions::default()), &problem).unwrap()))
        .collect();
    (av, plans)
}

fn exact_status(av: &Availability, robot: &Robot, limits: LimitSet, dt: f64) -> (ExactStatus, f64) {
    let settings = PlanSettings::for_robot(robot, limits, Criterion::Label, Some(dt)).unwrap();
    let s = Exact::default().solve(&Problem::new(av, &settings)).unwrap();
    let c = s.certificate.expect("an exact plan carries its certificate");
    (c.status, c.cost.primary)
}

#[test]
fn two_point_path_plans_optimally_with_every_strategy() {
    let r = Robot::akb_irv1();
    let path = path_of(vec![fk(&r, &q(0)).unwrap(), fk(&r, &q(1)).unwrap()]);
    let (av, plans) = all_plans(&r, &path, LimitSet::Table1);
    assert_eq!(av.len(), 2);
    assert!(av.uncovered().is_empty());
    for (k, p) in &plans {
        assert!(p.metrics.feasible, "{k:?}");
        assert_eq!(p.choice().len(), 2, "{k:?}");
    }
    // Configuration 1 covers both points, so the optimum keeps it: 0 switches.
    let dt = Timing::default().time_step(&path).unwrap();
    assert_eq!(exact_status(&av, &r, LimitSet::Table1, dt), (ExactStatus::Optimal, 0.0));
    // One step of length L at the default 0.1 m/s.
    assert_eq!(dt, (path.length() / 0.1).max(tol::MIN_TIME_STEP));
}

#[test]
fn zero_length_path_falls_back_to_the_minimum_time_step() {
    let r = Robot::akb_irv1();
    let p = fk(&r, &q(3)).unwrap();
    let path = path_of(vec![p; 5]);
    assert_eq!(path.length(), 0.0);
    assert_eq!(Timing::default().time_step(&path).unwrap(), tol::MIN_TIME_STEP);
    let (av, plans) = all_plans(&r, &path, LimitSet::Table1);
    // Every point has the same candidates, so no strategy needs to switch, and no joint moves.
    assert!(av.points().windows(2).all(|w| w[0] == w[1]));
    for (k, p) in &plans {
        assert!(p.metrics.feasible, "{k:?}");
        assert_eq!(p.metrics.label_switches, 0, "{k:?}");
        assert_eq!(p.metrics.reconfigurations, Some(0), "{k:?}");
        assert!(
            p.metrics.joint_travel.unwrap().abs() < 1e-12,
            "{k:?}: {:?}",
            p.metrics.joint_travel
        );
    }
    assert_eq!(
        exact_status(&av, &r, LimitSet::Table1, tol::MIN_TIME_STEP),
        (ExactStatus::Optimal, 0.0)
    );
}

#[test]
fn dwelling_path_plans_like_the_path_without_repeats() {
    let r = Robot::akb_irv1();
    let distinct: Vec<Pose> = (0..6).map(|k| fk(&r, &q(k)).unwrap()).collect();
    let dwell: Vec<Pose> = distinct.iter().flat_map(|p| [*p, *p]).collect();
    let (a, pa) = all_plans(&r, &path_of(distinct), LimitSet::Table1);
    let (b, pb) = all_plans(&r, &path_of(dwell), LimitSet::Table1);
    assert_eq!(b.len(), 2 * a.len());
    for ((k, x), (_, y)) in pa.iter().zip(&pb) {
        assert_eq!(x.metrics.feasible, y.metrics.feasible, "{k:?}");
        // Repeating a point adds a zero step: the same switches and the same travel.
        assert_eq!(x.metrics.label_switches, y.metrics.label_switches, "{k:?}");
        let (tx, ty) = (x.metrics.joint_travel.unwrap(), y.metrics.joint_travel.unwrap());
        assert!((tx - ty).abs() < 1e-9, "{k:?}: {tx} vs {ty}");
    }
}

/// Far outside the reach (about 0.8 m) of the AKB-IRV1.
fn outside(n: usize) -> ToolPath {
    path_of(
        (0..n)
            .map(|k| Pose::from_xyz_rpy([3.0, 0.1 * k as f64, 2.0], [0.0, 0.0, 0.0]).unwrap())
            .collect(),
    )
}

#[test]
fn path_outside_the_workspace_is_one_uncovered_run_for_every_strategy() {
    let r = Robot::akb_irv1();
    let n = 7;
    let whole = vec![Run { first: 1, last: n }];
    for limits in [LimitSet::None, LimitSet::Survey, LimitSet::Table1] {
        let path = outside(n);
        let (av, plans) = all_plans(&r, &path, limits);
        assert!(av.points().iter().all(|p| p.is_empty()));
        assert_eq!(av.uncovered(), whole);
        assert!(av.runs().values().all(|runs| runs.is_empty()));
        for (k, p) in &plans {
            assert!(!p.metrics.feasible, "{k:?}");
            assert_eq!(p.metrics.uncovered, whole, "{k:?}");
            assert!(p.choice().iter().all(Option::is_none), "{k:?}");
            assert_eq!(p.metrics.label_switches, 0, "{k:?}");
        }
        let dt = Timing::default().time_step(&path).unwrap();
        assert_eq!(
            exact_status(&av, &r, limits, dt),
            (
                ExactStatus::Infeasible {
                    uncovered: whole.clone()
                },
                0.0
            )
        );
    }
}

// ---- the same through the command line ----

fn write_tmp(name: &str, path: &ToolPath) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ikpath-edge-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join(name);
    io::write(path, &f).unwrap();
    f
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = Command::new(env!("CARGO_BIN_EXE_ikpath")).args(args).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "ikpath {}: {stderr}", args.join(" "));
    assert!(!stderr.contains("panicked"), "{stderr}");
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn cli_edge_paths() {
    let r = Robot::akb_irv1();
    let two = write_tmp(
        "two.csv",
        &path_of(vec![fk(&r, &q(0)).unwrap(), fk(&r, &q(1)).unwrap()]),
    );
    let same = write_tmp("same.json", &path_of(vec![fk(&r, &q(3)).unwrap(); 4]));
    let far = write_tmp("far.csv", &outside(5));
    for s in ["paper", "exact", "fixed", "nearest"] {
        let v = json(&["plan", "--path", two.to_str().unwrap(), "--strategy", s, "--json"]);
        assert_eq!(v["points"], 2, "{s}: {v}");
        assert_eq!(v["feasible"], true, "{s}: {v}");
        let v = json(&["plan", "--path", same.to_str().unwrap(), "--strategy", s, "--json"]);
        assert_eq!(v["points"], 4, "{s}: {v}");
        assert_eq!(
            (v["feasible"].clone(), v["label_switches"].clone()),
            (true.into(), 0.into()),
            "{s}: {v}"
        );
        let v = json(&["plan", "--path", far.to_str().unwrap(), "--strategy", s, "--json"]);
        assert_eq!(v["feasible"], false, "{s}: {v}");
        assert_eq!(v["uncovered"], serde_json::json!([[1, 5]]), "{s}: {v}");
        assert_eq!(v["blocks"], serde_json::json!([]), "{s}: {v}");
    }
    let v = json(&[
        "availability",
        "--path",
        far.to_str().unwrap(),
        "--candidates",
        "8",
        "--limits",
        "none",
        "--json",
    ]);
    assert_eq!(v["uncovered"], serde_json::json!([[1, 5]]), "{v}");
    assert!(
        v["runs"]
            .as_object()
            .unwrap()
            .values()
            .all(|r| r == &serde_json::json!([])),
        "{v}"
    );
    let _ = std::fs::remove_dir_all(two.parent().unwrap());
}
