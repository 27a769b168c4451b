//! Writing the report folder: `REPORT.md`, `figures/*.svg`, `data/` (every table as CSV and JSON,
//! every plan and trajectory), and the run-dependent `timings.json` / `timings.md`.
//!
//! Everything but the two timing files is a pure function of the inputs: fixed ordering (scenario
//! files sorted by name, strategies in scenario order, labels in branch order), fixed float
//! formatting (a missing value as an em dash), no timestamps.

use std::fmt::Write as _;
use std::path::{Path as FsPath, PathBuf};

use serde::Serialize;

use super::folder::Writer;
use super::run::{Outcome, ScenarioResult};
use super::table::{num, opt_num, text, Table};
use super::text::json;
use super::{cells, paper, scenarios, suites, summary};
use crate::error::Result;
use crate::robot::Robot;
use crate::survey::SurveyResult;

/// The survey part of a report: the position (Table 3) and full (Table 4) surveys.
#[derive(Debug, Clone)]
pub struct SurveyBundle {
    /// The position survey.
    pub position: SurveyResult,
    /// The full survey.
    pub full: SurveyResult,
    /// Wall times, seconds (timings only): position, full.
    pub times_s: (f64, f64),
}

/// The environment and timings of a run: written to `timings.json` and `timings.md` only.
#[derive(Debug, Clone, Serialize)]
pub struct Environment {
    /// ikpath's version.
    pub version: String,
    /// The git commit, where known.
    pub commit: Option<String>,
    /// Logical CPUs.
    pub cpus: usize,
    /// Operating system and architecture.
    pub os: String,
    /// Total wall time of the run, seconds.
    pub total_s: f64,
}

/// Writes the whole report into `out` and returns the files written, in order. Each file is
/// written atomically, but the folder is filled file by file: [`super::reproduce::reproduce`] and
/// [`super::reproduce::run_file`] call this on a fresh folder that they then swap in whole
/// ([`crate::fsio::replace_dir`]).
///
/// `REPORT.md` opens with a one-screen summary (the paper's experiments and the random suites: where
/// the exact planner beats the paper's rule and by how much), then the paper's tables beside ours,
/// then the details of every scenario and suite.
///
/// # Errors
/// [`Error::Io`] when a file cannot be written; [`Error::InvalidSetting`] if a figure cannot be drawn.
///
/// # Complexity
/// Linear in the size of the results.
pub fn write_report(
    out: &FsPath,
    robot: &Robot,
    survey: Option<&SurveyBundle>,
    results: &[ScenarioResult],
    env: &Environment,
    quick: bool,
) -> Result<Vec<PathBuf>> {
    let mut w = Writer::new(out);
    let mut md = String::new();
    let _ = writeln!(md, "# ikpath comparison report\n");
    let _ = writeln!(
        md,
        "ikpath chooses, along a tool path, which of a 6-axis arm's IK configurations to use at every point. \
         This report compares its exact planner (a provably optimal choice) with the paper's pair-priority \
         rule and two industrial baselines on the paper's experiments and on seeded random suites. Written by \
         `ikpath reproduce{}` (ikpath {}); conventions in docs/conventions.md.\n",
        if quick { " --quick" } else { "" },
        env.version
    );
    if quick {
        let _ = writeln!(
            md,
            "**Quick run**: a reduced survey grid and a reduced scenario set (the ones marked `quick = true`, \
             random suites cut to their `quick_count`). Run `ikpath reproduce` for the full report.\n"
        );
    }
    summary::section(&mut w, &mut md, results)?;
    paper::measured_section(&mut md, robot, results);
    if let Some(s) = survey {
        paper::survey_section(&mut w, &mut md, robot, &s.position, &s.full)?;
    }
    paper::table5_section(&mut w, &mut md, results)?;
    paper::robot_section(&mut md, robot);
    scenarios::scenarios_section(&mut w, &mut md, results)?;
    cells::section(&mut w, &mut md, results)?;
    let suites: Vec<&ScenarioResult> = results
        .iter()
        .filter(|r| matches!(r.outcome, Outcome::Suite(_)))
        .collect();
    if !suites.is_empty() {
        suites::section(&mut w, &mut md, &suites)?;
        super::rows::section(&mut w, &mut md, &suites)?;
    }
    let _ = writeln!(md, "## 8. Reproducibility and timings\n");
    let _ = writeln!(
        md,
        "Every file in this folder except `timings.json` and `timings.md` is a pure function of the inputs (the \
         scenario files, the robot, the paper's data in `baselines/data/`): running the command again gives the \
         same bytes. Compute times (survey, availability, each strategy, smoothing) vary from run to run and \
         machine to machine: they are in [`timings.md`](timings.md) and `timings.json`, next to the environment \
         they were measured in.\n"
    );
    w.put("REPORT.md", &md)?;
    timings(&mut w, survey, results, env)?;
    Ok(w.into_files())
}

fn timings(w: &mut Writer, survey: Option<&SurveyBundle>, results: &[ScenarioResult], env: &Environment) -> Result<()> {
    #[derive(Serialize)]
    struct StrategyTime {
        strategy: &'static str,
        plan_s: f64,
        smooth_s: f64,
    }
    #[derive(Serialize)]
    struct ScenarioTime {
        scenario: String,
        total_s: f64,
        availability_s: Option<f64>,
        strategies: Vec<StrategyTime>,
    }
    #[derive(Serialize)]
    struct Timings<'a> {
        environment: &'a Environment,
        survey_position_s: Option<f64>,
        survey_full_s: Option<f64>,
        scenarios: Vec<ScenarioTime>,
    }
    let scenarios: Vec<ScenarioTime> = results
        .iter()
        .map(|r| match &r.outcome {
            Outcome::Single(s) => ScenarioTime {
                scenario: r.scenario.name.clone(),
                total_s: r.time_s,
                availability_s: Some(s.availability_time_s),
                strategies: s
                    .strategies
                    .iter()
                    .map(|x| StrategyTime {
                        strategy: x.strategy.name(),
                        plan_s: x.plan_time_s,
                        smooth_s: x.smooth_time_s,
                    })
                    .collect(),
            },
            Outcome::Suite(s) => ScenarioTime {
                scenario: r.scenario.name.clone(),
                total_s: s.time_s,
                availability_s: None,
                strategies: Vec::new(),
            },
        })
        .collect();
    let t = Timings {
        environment: env,
        survey_position_s: survey.map(|s| s.times_s.0),
        survey_full_s: survey.map(|s| s.times_s.1),
        scenarios,
    };
    w.put("timings.json", &json(&t)?)?;
    let mut md = String::new();
    let _ = writeln!(md, "# Timings (vary from run to run)\n");
    let _ = writeln!(
        md,
        "ikpath {} (commit {}), {} CPUs, {}; whole run {:.2} s wall.\n",
        env.version,
        env.commit.as_deref().unwrap_or("unknown"),
        env.cpus,
        env.os,
        env.total_s
    );
    if let Some(s) = survey {
        let _ = writeln!(
            md,
            "Surveys: position {:.3} s, full {:.3} s (all three limit sets).\n",
            s.times_s.0, s.times_s.1
        );
    }
    let mut tab = Table::new(&[
        "scenario",
        "total (s)",
        "availability (s)",
        "strategy",
        "plan (ms)",
        "smoothing (s)",
    ]);
    for sc in &t.scenarios {
        if sc.strategies.is_empty() {
            tab.push(vec![
                text(&sc.scenario),
                num(sc.total_s, 3),
                opt_num(sc.availability_s, 3),
            ]);
        }
        for st in &sc.strategies {
            tab.push(vec![
                text(&sc.scenario),
                num(sc.total_s, 3),
                opt_num(sc.availability_s, 3),
                text(st.strategy),
                num(st.plan_s * 1e3, 3),
                num(st.smooth_s, 3),
            ]);
        }
    }
    let _ = writeln!(md, "{}", tab.markdown());
    w.put("timings.md", &md)
}
