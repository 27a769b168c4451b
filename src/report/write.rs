//! Writing the report folder: `REPORT.md`, `figures/*.svg`, `data/` (every table as CSV and JSON,
//! every plan and trajectory), and the run-dependent `timings.json` / `timings.md`.
//!
//! Everything but the two timing files is a pure function of the inputs: fixed ordering (scenario
//! files sorted by name, strategies in scenario order, labels in branch order), fixed float
//! formatting (a missing value as an em dash), no timestamps.

use std::fmt::Write as _;
use std::path::{Path as FsPath, PathBuf};

use serde::Serialize;

use super::run::{Outcome, ScenarioResult};
use super::table::{num, opt_num, text, Table};
use super::{paper, scenarios, suites, summary};
use crate::candidates::Run;
use crate::error::{Error, Result};
use crate::plan::Plan;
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

/// The report folder being written: its files, in order, and the figure counter of `REPORT.md`.
pub(crate) struct Writer {
    root: PathBuf,
    files: Vec<PathBuf>,
    figures: usize,
}

impl Writer {
    /// The folder written into.
    pub(crate) fn root(&self) -> &FsPath {
        &self.root
    }

    /// Writes `content` to `rel` (a `/`-separated path inside the folder).
    pub(crate) fn put(&mut self, rel: &str, content: &str) -> Result<()> {
        let p = self.root.join(rel);
        if let Some(dir) = p.parent() {
            std::fs::create_dir_all(dir).map_err(|cause| Error::Io {
                path: dir.display().to_string(),
                cause,
            })?;
        }
        // Each file atomically; no fsync each: `reproduce` and `run` build the folder beside the
        // target and swap it in whole (`fsio::replace_dir`).
        crate::fsio::write_file_unsynced(&p, content.as_bytes())?;
        self.files.push(p);
        Ok(())
    }

    /// Records files written by someone else (the survey's SVG writer) into the folder.
    pub(crate) fn extend(&mut self, files: impl IntoIterator<Item = PathBuf>) {
        self.files.extend(files);
    }

    /// Writes a table as `rel_stem.csv` and `rel_stem.json`.
    pub(crate) fn table(&mut self, rel_stem: &str, t: &Table) -> Result<()> {
        self.put(&format!("{rel_stem}.csv"), &t.csv())?;
        self.put(&format!("{rel_stem}.json"), &json(&t.json())?)
    }

    /// Writes a figure to `rel` and embeds it in `md`: the image (with `alt` as its text), then its
    /// numbered caption on the line below.
    pub(crate) fn figure(&mut self, md: &mut String, rel: &str, svg: &str, alt: &str, caption: &str) -> Result<()> {
        self.put(rel, svg)?;
        self.embed(md, rel, alt, caption);
        Ok(())
    }

    /// Embeds the figure at `rel` (already written) in `md` with its numbered caption.
    pub(crate) fn embed(&mut self, md: &mut String, rel: &str, alt: &str, caption: &str) {
        self.figures += 1;
        let alt = alt.replace(['[', ']'], "");
        let _ = writeln!(md, "![{alt}]({rel})\n*Figure {}. {caption}*\n", self.figures);
    }
}

/// Pretty JSON with a final newline.
pub(crate) fn json<T: Serialize>(v: &T) -> Result<String> {
    serde_json::to_string_pretty(v)
        .map(|s| s + "\n")
        .map_err(|e| Error::InvalidSetting {
            field: "report".into(),
            value: String::new(),
            reason: format!("serialising failed: {e}"),
        })
}

/// `1-20, 31-40`, or an em dash for none.
pub(crate) fn runs_text(runs: &[Run]) -> String {
    if runs.is_empty() {
        return "—".into();
    }
    runs.iter()
        .map(|r| format!("{}-{}", r.first, r.last))
        .collect::<Vec<_>>()
        .join(", ")
}

/// `3 [5-245] → 1 [246-475]`, or an em dash for an empty plan.
pub(crate) fn sequence_text(plan: &Plan) -> String {
    if plan.metrics.blocks.is_empty() {
        return "—".into();
    }
    plan.metrics
        .blocks
        .iter()
        .map(|b| format!("{} [{}-{}]", b.label, b.first, b.last))
        .collect::<Vec<_>>()
        .join(" → ")
}

/// `3→1 @246, 1f→3f @753`, or an em dash for none.
pub(crate) fn switches_text(plan: &Plan) -> String {
    if plan.metrics.switches.is_empty() {
        return "—".into();
    }
    plan.metrics
        .switches
        .iter()
        .map(|s| format!("{}→{} @{}", s.from, s.to, s.at))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The name of a criterion as in scenario files and on the command line (`label`, ...).
pub(crate) fn criterion_name(c: crate::plan::Criterion) -> String {
    serde_json::to_value(c)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default()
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
    let mut w = Writer {
        root: out.to_path_buf(),
        files: Vec::new(),
        figures: 0,
    };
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
        paper::survey_section(&mut w, &mut md, robot, s)?;
    }
    paper::table5_section(&mut w, &mut md, results)?;
    paper::robot_section(&mut md, robot);
    scenarios::scenarios_section(&mut w, &mut md, results)?;
    let suites: Vec<&ScenarioResult> = results
        .iter()
        .filter(|r| matches!(r.outcome, Outcome::Suite(_)))
        .collect();
    if !suites.is_empty() {
        suites::section(&mut w, &mut md, &suites)?;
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
    Ok(w.files)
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
