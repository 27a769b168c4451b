//! The time criterion's executed selection (`ikpath::execute::`, conventions section 10.2): on
//! seeded random paths the exact planner's time plan executes no slower than any other strategy's
//! plan, each executed here on its own (`plan_path` with that strategy and criterion, then
//! `trajectory::from_plan`), its trajectory verifies, its certificate is the model optimum's, and
//! the selection turned off gives the plain dynamic programme's plan. Paths with uncovered points
//! are selected stretch by stretch.
//!
//! Case counts and the seed come from `IKPATH_CASES` / `IKPATH_SEED` (tests/common).

mod common;

#[path = "common/cli.rs"]
mod cli;

use ikpath::candidates::Run;
use ikpath::execute::{execute, ExecuteProblem, ExecuteSettings, Source};
use ikpath::execute::{Selection, MODEL_OPTIMUM};
use ikpath::path::experiments::experiment;
use ikpath::path::random::{random_path, RandomPathSettings};
use ikpath::path::ToolPath;
use ikpath::plan::{plan, Exact, Problem};
use ikpath::plan::{StrategyKind, StrategyOptions};
use ikpath::trajectory::{self, from_plan_stretches};
use ikpath::{
    candidates::CandidateSet,
    execute::plan_path,
    plan::{Criterion, PlanOptions},
    robot::{LimitSet, Robot},
};
use proptest::strategy::{Strategy as _, ValueTree as _};

/// Slack on comparing executed durations, seconds.
const SLACK: f64 = 1e-9;

/// Seeds from the seeded runner: `count` (or `IKPATH_CASES`) of them.
fn seeds(count: u32) -> Vec<u64> {
    let mut runner = common::runner(count);
    let cases = runner.config().cases;
    (0..cases)
        .map(|_| (0u64..1 << 40).new_tree(&mut runner).expect("a seed").current())
        .collect()
}

/// The seeded random path of `points` points for `robot`.
fn seeded_path(robot: &Robot, seed: u64, points: usize) -> ToolPath {
    random_path(
        robot,
        &RandomPathSettings {
            seed,
            points,
            ..RandomPathSettings::default()
        },
    )
    .unwrap()
}

/// Every other plan of `path`, planned independently through `plan_path`: each strategy under each
/// criterion (the exact planner under the time criterion with the selection off: the model
/// optimum), and `fixed` at every label of the candidate set.
fn others(base: &PlanOptions) -> Vec<(String, PlanOptions)> {
    let mut out = Vec::new();
    for criterion in [Criterion::Time, Criterion::Reconfiguration, Criterion::Label] {
        for kind in StrategyKind::ALL {
            let o = PlanOptions {
                strategy: kind,
                criterion,
                executed_selection: false,
                ..base.clone()
            };
            out.push((format!("{kind} ({criterion:?})"), o));
        }
    }
    for &label in base.candidates.branches() {
        let o = PlanOptions {
            strategy: StrategyKind::Fixed,
            strategy_options: StrategyOptions {
                fixed: label,
                ..base.strategy_options
            },
            executed_selection: false,
            ..base.clone()
        };
        out.push((format!("fixed {label}"), o));
    }
    out
}

/// A plan's executed stretches, as (stretch, duration, verified), executed independently.
fn executed(robot: &Robot, path: &ToolPath, o: &PlanOptions, p: &ikpath::plan::Plan) -> Vec<(Run, f64, bool)> {
    let av = o.availability(robot, path).unwrap();
    let s = o.settings(robot, path).unwrap();
    let ts = trajectory::Settings {
        speed: o.timing.tool_speed,
        ..Default::default()
    };
    from_plan_stretches(robot, o.limits, path, p, &av, &s, &ts)
        .unwrap()
        .into_iter()
        .map(|x| (x.stretch, x.trajectory.duration(), x.trajectory.summary().verified.ok))
        .collect()
}

/// The executed selection of `path` under `options` with the time criterion, executed with
/// `trajectory`, through the execute layer (the selection `plan_path` makes).
fn fastest_plan(robot: &Robot, path: &ToolPath, options: &PlanOptions, trajectory: &trajectory::Settings) -> Selection {
    let time = PlanOptions {
        criterion: Criterion::Time,
        ..options.clone()
    };
    let av = time.availability(robot, path).unwrap();
    let s = time.settings(robot, path).unwrap();
    let problem = ExecuteProblem::new(robot, time.limits, Some(path), &av, &s, vec![Source::exact_time()]);
    let settings = ExecuteSettings {
        trajectory: trajectory.clone(),
        ..ExecuteSettings::of_options(&time)
    };
    let mut solution = execute(&problem, &settings).unwrap();
    solution.plans.pop().unwrap().selection.expect("the executed selection")
}

/// The properties of one path: see the module docs.
fn check(robot: &Robot, path: &ToolPath, base: &PlanOptions, what: &str) -> Selection {
    let selected = plan_path(robot, path, base).unwrap();
    let ts = trajectory::Settings {
        speed: base.timing.tool_speed,
        ..Default::default()
    };
    let sel = fastest_plan(robot, path, base, &ts);
    assert_eq!(sel.plan, selected, "{what}: plan_path returns the selection's plan");
    assert_eq!(sel.contenders[0].name, MODEL_OPTIMUM);

    // The certificate is the plain dynamic programme's, and turning the selection off gives its plan.
    let av = base.availability(robot, path).unwrap();
    let settings = base.settings(robot, path).unwrap();
    let dp = plan(&Exact::default(), &Problem::new(&av, &settings)).unwrap();
    assert_eq!(
        selected.certificate, dp.certificate,
        "{what}: the certificate is unchanged"
    );
    let off = plan_path(
        robot,
        path,
        &PlanOptions {
            executed_selection: false,
            ..base.clone()
        },
    )
    .unwrap();
    assert_eq!(off, dp, "{what}: without the selection, the dynamic programme's plan");
    let certified = common::cert(&dp).cost.primary;
    let model = selected.metrics.model_duration.unwrap();
    assert!(
        model >= certified - 1e-9 * certified.max(1.0),
        "{what}: {model} below the optimum {certified}"
    );

    // The selected plan, executed here: it verifies, and its duration is the one recorded.
    let mine = executed(robot, path, base, &selected);
    assert_eq!(mine.len(), sel.stretches.len(), "{what}");
    for (s, (run, d, ok)) in sel.stretches.iter().zip(&mine) {
        assert_eq!(s.stretch, *run);
        assert!(ok, "{what}: stretch {run:?} of the selected plan verifies");
        assert!(
            (s.executed_duration - d).abs() <= SLACK,
            "{what}: {} vs {d}",
            s.executed_duration
        );
    }
    // A stretch leaves the model optimum only for a contender faster by more than the tie bound.
    for (k, s) in sel.stretches.iter().enumerate() {
        let model_run = sel.contenders[0].stretches[k].as_ref().filter(|e| e.verified);
        if let (true, Some(m)) = (s.contender != 0, model_run) {
            assert!(
                s.executed_duration < m.duration - ikpath::tol::SELECTION_TIE,
                "{what}: stretch {:?} to {} at {} s, the model optimum {} s",
                s.stretch,
                s.name,
                s.executed_duration,
                m.duration
            );
        }
    }
    let total: f64 = mine.iter().map(|m| m.1).sum();
    if !mine.is_empty() {
        let recorded = selected.metrics.executed_duration.unwrap();
        assert!(
            (recorded - total).abs() <= SLACK,
            "{what}: recorded {recorded} s, executed {total} s"
        );
    }

    // Every other plan, executed here: per stretch of the selected plan it covers, no faster.
    for (name, o) in others(base) {
        let p = plan_path(robot, path, &o).unwrap();
        let theirs = executed(robot, path, &o, &p);
        for (run, d, _) in &mine {
            // Their trajectory on this stretch: a stretch of theirs equal to it (the time plan
            // covers every coverable point, so a plan covering all of it has exactly this stretch).
            let Some((_, t, their_ok)) = theirs.iter().find(|(r, _, _)| r == run) else {
                continue;
            };
            if *their_ok {
                assert!(
                    d <= &(t + SLACK),
                    "{what}: stretch {run:?}: selected {d} s, {name} {t} s"
                );
            }
        }
        if p.metrics.feasible && !mine.is_empty() {
            let t: f64 = theirs.iter().map(|x| x.1).sum();
            if theirs.iter().all(|x| x.2) {
                assert!(total <= t + SLACK, "{what}: selected {total} s, {name} {t} s");
            }
        }
    }
    sel
}

/// Seeds of paths (50 points, akb-irv1, survey limits, 8 candidates; 40 points, kuka-kr6-r700-sixx,
/// Table 1 limits) on which another strategy's plan was measured to execute faster than the model
/// optimum by 5 ms or more: a selection that kept the model optimum fails on them.
const AKB_SLOWER_OPTIMUM: [u64; 2] = [30, 42];
const KUKA_SLOWER_OPTIMUM: [u64; 3] = [19, 30, 55];

#[test]
fn akb_irv1_random_paths_survey_limits() {
    let robot = Robot::akb_irv1();
    for seed in seeds(4).into_iter().chain(AKB_SLOWER_OPTIMUM) {
        let path = seeded_path(&robot, seed, 50);
        let base = PlanOptions {
            criterion: Criterion::Time,
            limits: LimitSet::Survey,
            candidates: CandidateSet::All8,
            ..PlanOptions::default()
        };
        check(&robot, &path, &base, &format!("akb-irv1 seed {seed}"));
        let four = PlanOptions {
            candidates: CandidateSet::Paper4,
            ..base
        };
        let sel = check(&robot, &path, &four, &format!("akb-irv1 4 candidates seed {seed}"));
        assert!(
            sel.contenders.iter().all(|c| !c.name.ends_with('f')),
            "the paper's set has no wrist flips"
        );
    }
}

#[test]
fn an_opw_preset_random_paths_table1_limits() {
    let robot = Robot::load("kuka-kr6-r700-sixx").unwrap();
    for seed in seeds(3).into_iter().chain(KUKA_SLOWER_OPTIMUM) {
        let path = seeded_path(&robot, seed, 40);
        let base = PlanOptions {
            criterion: Criterion::Time,
            limits: LimitSet::Table1,
            candidates: CandidateSet::All8,
            ..PlanOptions::default()
        };
        check(&robot, &path, &base, &format!("kuka-kr6-r700-sixx seed {seed}"));
    }
}

#[test]
fn a_path_with_uncovered_points_is_selected_stretch_by_stretch() {
    let robot = Robot::akb_irv1();
    let path = experiment(3, 200).unwrap();
    let base = PlanOptions {
        criterion: Criterion::Time,
        limits: LimitSet::Survey,
        candidates: CandidateSet::All8,
        ..PlanOptions::default()
    };
    let sel = check(&robot, &path, &base, "experiment 3");
    assert!(
        !sel.plan.metrics.feasible,
        "experiment 3 leaves points uncovered under the survey limits"
    );
    assert!(
        sel.stretches.len() >= 2,
        "{:?}",
        sel.stretches.iter().map(|s| s.stretch).collect::<Vec<_>>()
    );
    // Each stretch's winner covers it, and every contender's row has one entry per stretch.
    for (k, s) in sel.stretches.iter().enumerate() {
        let c = &sel.contenders[s.contender];
        assert!(c.chosen.contains(&s.stretch));
        assert_eq!(c.stretches[k].map(|e| e.duration), Some(s.executed_duration));
    }
    let sum: f64 = sel.stretches.iter().map(|s| s.executed_duration).sum();
    assert_eq!(sel.executed_duration, Some(sum));
    // A contender that covers a stretch but not the path still competes for that stretch.
    assert!(sel.contenders.iter().all(|c| c.stretches.len() == sel.stretches.len()));
}

#[test]
fn above_the_cap_the_model_optimum_is_returned_unexecuted() {
    let robot = Robot::akb_irv1();
    let path = experiment(1, ikpath::tol::MAX_SELECTION_POINTS + 1).unwrap();
    let base = PlanOptions {
        criterion: Criterion::Time,
        limits: LimitSet::Survey,
        ..PlanOptions::default()
    };
    let sel = fastest_plan(&robot, &path, &base, &trajectory::Settings::default());
    let skipped = sel.skipped.expect("skipped");
    assert_eq!(skipped.points, path.len());
    assert!(sel.contenders.is_empty() && sel.executed_duration.is_none());
    let off = plan_path(
        &robot,
        &path,
        &PlanOptions {
            executed_selection: false,
            ..base
        },
    )
    .unwrap();
    assert_eq!(sel.plan, off);
}

#[test]
fn smooth_criterion_time_is_no_slower_than_smooth_paper() {
    let robot = Robot::akb_irv1();
    let dir = std::env::temp_dir().join(format!("ikpath-time-selection-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut compared = 0;
    for seed in seeds(2).into_iter().chain(AKB_SLOWER_OPTIMUM) {
        let path = seeded_path(&robot, seed, 50);
        let file = dir.join(format!("path-{seed}.csv"));
        ikpath::path::io::write(&path, &file).unwrap();
        let f = file.to_str().unwrap();
        let common = ["--path", f, "--limits", "survey", "--candidates", "8"];
        // smooth selects with its own trajectory settings: the defaults, and no blend at 0.15 m/s.
        for flags in [&[][..], &["--no-blend", "--speed", "0.15"][..]] {
            let run = |extra: &[&str]| {
                let mut args = vec!["smooth", "--json"];
                args.extend_from_slice(&common);
                args.extend_from_slice(flags);
                args.extend_from_slice(extra);
                cli::ikpath(&args)
            };
            let (code, out, err) = run(&["--criterion", "time"]);
            if code == 2 && err.contains("infeasible") {
                continue; // nothing to smooth on this path
            }
            assert_eq!(code, 0, "seed {seed} {flags:?}: {err}");
            let time: serde_json::Value = serde_json::from_str(&out).unwrap();
            let (code, out, err) = run(&["--strategy", "paper"]);
            if code == 3 || (code == 2 && err.contains("infeasible")) {
                continue; // the paper's plan leaves points uncovered or does not verify: no comparison
            }
            assert_eq!(code, 0, "{err}");
            let paper: serde_json::Value = serde_json::from_str(&out).unwrap();
            let (t, p) = (time["duration"].as_f64().unwrap(), paper["duration"].as_f64().unwrap());
            assert!(
                t <= p + SLACK,
                "seed {seed} {flags:?}: smooth --criterion time {t} s, --strategy paper {p} s"
            );
            compared += 1;
            if !flags.is_empty() {
                continue;
            }
            // plan --criterion time reports the same executed seconds, its contenders, and why.
            let mut args = vec!["plan", "--criterion", "time"];
            args.extend_from_slice(&common);
            let (code, text, err) = cli::ikpath(&args);
            assert_eq!(code, 0, "{err}");
            assert!(text.lines().any(|l| l.starts_with("chosen: ")), "{text}");
            args.push("--json");
            let (code, out, err) = cli::ikpath(&args);
            assert_eq!(code, 0, "{err}");
            let plan: serde_json::Value = serde_json::from_str(&out).unwrap();
            assert!((plan["executed_duration"].as_f64().unwrap() - t).abs() <= SLACK);
            let contenders = plan["time_selection"]["contenders"].as_array().unwrap();
            assert_eq!(contenders[0]["name"], MODEL_OPTIMUM);
            let paper_row = contenders.iter().find(|c| c["name"] == "paper").unwrap();
            assert!((paper_row["executed_duration"].as_f64().unwrap() - p).abs() <= SLACK);
        }
    }
    assert!(compared > 0, "no path had both plans smoothed");
    std::fs::remove_dir_all(&dir).ok();
}

#[cfg(feature = "report")]
#[test]
fn a_scenario_under_the_time_criterion_runs_the_selection() {
    use ikpath::report::Scenario;
    use ikpath::report::{run_scenario, Outcome, RunSettings};
    let text = "name = \"t\"\nlimits = \"survey\"\ncandidates = \"8\"\ncriterion = \"time\"\n\
                [path]\nexperiment = 3\npoints = 120\n";
    let s = Scenario::from_toml_str(text, "t.toml".as_ref()).unwrap();
    let r = run_scenario(&s, &RunSettings::default()).unwrap();
    let Outcome::Single(single) = r.outcome else {
        panic!("a single path")
    };
    let sum = |k: StrategyKind| -> Option<f64> {
        let e = single.strategies.iter().find(|e| e.strategy == k)?;
        let runs = e.smoothing.as_ref()?.as_ref().ok()?;
        runs.iter()
            .all(|o| o.trajectory.summary().verified.ok)
            .then(|| runs.iter().map(|o| o.trajectory.duration()).sum())
    };
    let exact = single
        .strategies
        .iter()
        .find(|e| e.strategy == StrategyKind::Exact)
        .unwrap();
    let p = exact.plan.as_ref().unwrap();
    let mine = sum(StrategyKind::Exact).expect("the selected plan executes and verifies");
    assert_eq!(p.metrics.executed_duration, Some(mine));
    for k in [StrategyKind::Paper, StrategyKind::Nearest] {
        let other = single.strategies.iter().find(|e| e.strategy == k).unwrap();
        let covers_same = other
            .plan
            .as_ref()
            .is_ok_and(|o| o.metrics.uncovered == p.metrics.uncovered);
        if let (true, Some(t)) = (covers_same, sum(k)) {
            assert!(mine <= t + SLACK, "{k}: {t} s, selected {mine} s");
        }
    }
}

/// With a free tool axis the selection executes no slower than every strategy with the freedom,
/// and no slower than the time plan at the path's own orientation (which the freedom contains):
/// the freedom never costs executed seconds.
#[test]
fn a_free_tool_axis_never_makes_the_time_plan_slower() {
    let robot = Robot::akb_irv1();
    for seed in seeds(6) {
        let path = seeded_path(&robot, seed, 40);
        let fixed = PlanOptions {
            criterion: Criterion::Time,
            limits: LimitSet::Survey,
            candidates: CandidateSet::All8,
            ..PlanOptions::default()
        };
        let free = PlanOptions {
            tool_axis: Some(ikpath::path::ToolAxis {
                step_deg: 30.0,
                range_deg: None,
            }),
            ..fixed.clone()
        };
        let sel = check(&robot, &path, &free, &format!("free axis seed {seed}"));
        let at_zero = plan_path(
            &robot,
            &path,
            &PlanOptions {
                executed_selection: false,
                ..fixed.clone()
            },
        )
        .unwrap();
        if !(sel.plan.metrics.feasible && at_zero.metrics.feasible) {
            continue;
        }
        let zero: f64 = executed(&robot, &path, &fixed, &at_zero).iter().map(|x| x.1).sum();
        let d = sel.executed_duration.expect("executed");
        assert!(
            d <= zero + SLACK,
            "seed {seed}: free-axis time plan {d} s, fixed-orientation time plan {zero} s"
        );
    }
}
