//! `ikpath reproduce` and `ikpath run`: load scenarios, run the surveys and every scenario, write
//! the report.

use std::path::{Path as FsPath, PathBuf};
use std::time::Instant;

use rayon::prelude::*;

use super::run::{run_scenario, RunSettings, ScenarioResult};
use super::scenario::Scenario;
use super::write::{write_report, Environment, SurveyBundle};
use crate::error::Result;
use crate::robot::Robot;
use crate::survey::{survey_full, survey_position, Axis, SurveySettings};

/// What `reproduce` runs. Plain data with `Default`.
#[derive(Debug, Clone, PartialEq)]
pub struct ReproduceSettings {
    /// The folder of scenario files; `None` (the default) runs the compiled-in scenarios
    /// ([`crate::builtin::EXPERIMENTS`], the repository's `experiments/`), from any directory.
    pub experiments: Option<PathBuf>,
    /// The report folder (default `report/`).
    pub out: PathBuf,
    /// Reduced run for CI: only scenarios with `quick = true`, random suites cut to their
    /// `quick_count`, and a small survey grid.
    pub quick: bool,
    /// Whether to run the workspace surveys (Tables 3 and 4).
    pub survey: bool,
    /// The git commit to record in the timings, where known.
    pub commit: Option<String>,
}

impl Default for ReproduceSettings {
    fn default() -> Self {
        ReproduceSettings {
            experiments: None,
            out: PathBuf::from("report"),
            quick: false,
            survey: true,
            commit: None,
        }
    }
}

/// The survey grid of a run: the paper's (30 samples per position axis, 30 per angle), or for
/// `--quick` 10 per position axis and 4 per angle.
///
/// # Example
/// ```
/// let s = ikpath::report::reproduce::survey_settings(true);
/// assert_eq!(s.x.samples, 10);
/// ```
pub fn survey_settings(quick: bool) -> SurveySettings {
    let mut s = SurveySettings::default();
    if quick {
        s.x = Axis::new(s.x.min, s.x.max, 10);
        s.y = Axis::new(s.y.min, s.y.max, 10);
        s.z = Axis::new(s.z.min, s.z.max, 10);
        s.roll = Axis::new(s.roll.min, s.roll.max, 4);
        s.pitch = Axis::new(s.pitch.min, s.pitch.max, 4);
        s.yaw = Axis::new(s.yaw.min, s.yaw.max, 4);
    }
    s
}

/// Runs the surveys for the report.
///
/// # Errors
/// As [`survey_position`] and [`survey_full`].
pub fn run_surveys(robot: &Robot, quick: bool) -> Result<SurveyBundle> {
    let settings = survey_settings(quick);
    let t = Instant::now();
    let position = survey_position(robot, &settings)?;
    let tp = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let full = survey_full(robot, &settings)?;
    Ok(SurveyBundle {
        position,
        full,
        times_s: (tp, t.elapsed().as_secs_f64()),
    })
}

/// Runs scenarios in parallel, results in the given order.
///
/// # Errors
/// The first scenario error, in scenario order.
pub fn run_all(scenarios: &[Scenario], settings: &RunSettings) -> Result<Vec<ScenarioResult>> {
    scenarios
        .par_iter()
        .map(|s| run_scenario(s, settings))
        .collect::<Vec<_>>()
        .into_iter()
        .collect()
}

/// The whole job: every scenario of `settings.experiments` (the compiled-in ones by default; only
/// the quick ones with `settings.quick`), the surveys, the report in `settings.out`. Returns the
/// files written.
///
/// # Errors
/// A scenario file's error (naming the file and key), an I/O error writing the report.
///
/// # Complexity
/// Dominated by the full survey (~27 000 positions x 27 000 orientations, culled and cut short) and
/// the smoothing of every feasible plan.
pub fn reproduce(settings: &ReproduceSettings) -> Result<Vec<PathBuf>> {
    let start = Instant::now();
    let mut scenarios = match &settings.experiments {
        Some(dir) => Scenario::load_dir(dir)?,
        None => Scenario::builtin()?,
    };
    if settings.quick {
        scenarios.retain(|s| s.quick);
    }
    let robot = Robot::akb_irv1();
    let survey = if settings.survey {
        Some(run_surveys(&robot, settings.quick)?)
    } else {
        None
    };
    let run = RunSettings {
        quick: settings.quick,
        ..RunSettings::default()
    };
    let results = run_all(&scenarios, &run)?;
    write(&settings.out, &robot, survey.as_ref(), &results, settings, start)
}

/// One scenario file into a report folder (no surveys).
///
/// # Errors
/// As [`reproduce`].
pub fn run_file(file: &FsPath, settings: &ReproduceSettings) -> Result<Vec<PathBuf>> {
    let start = Instant::now();
    let scenario = Scenario::from_file(file)?;
    let run = RunSettings {
        quick: settings.quick,
        ..RunSettings::default()
    };
    let robot = scenario.robot.clone();
    let results = vec![run_scenario(&scenario, &run)?];
    write(&settings.out, &robot, None, &results, settings, start)
}

fn write(
    out: &FsPath,
    robot: &Robot,
    survey: Option<&SurveyBundle>,
    results: &[ScenarioResult],
    settings: &ReproduceSettings,
    start: Instant,
) -> Result<Vec<PathBuf>> {
    let env = Environment {
        version: env!("CARGO_PKG_VERSION").to_string(),
        commit: settings.commit.clone(),
        cpus: std::thread::available_parallelism().map_or(1, |n| n.get()),
        os: format!("{} {}", std::env::consts::OS, std::env::consts::ARCH),
        total_s: start.elapsed().as_secs_f64(),
    };
    write_report(out, robot, survey, results, &env, settings.quick)
}
