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
    /// A free rotation about the tool z axis that replaces the scenario's (`ikpath run
    /// --tool-axis-free`); `None`: each scenario's own.
    pub tool_axis: Option<crate::tool_axis::ToolAxis>,
    /// A scene file that replaces the scenario's (`ikpath run --scene`); `None`: each scenario's own.
    pub scene: Option<PathBuf>,
    /// `ikpath run --view FILE`: [`run_file`] also writes the scenario's viewer page there (outside
    /// the report folder); `None` for none. [`reproduce`] ignores it.
    pub view: Option<PathBuf>,
    /// A results database (SQLite) to append every suite's rows to (`--db`; [`super::db`]).
    pub db: Option<PathBuf>,
    /// `ikpath run --start`, `--approach`, `--retreat`, `--home`, `--detour-budget`: replace the
    /// scenario's keys in [`run_file`] (default: none). [`reproduce`] ignores them.
    pub ends: super::scenario::EndsOverride,
}

impl Default for ReproduceSettings {
    fn default() -> Self {
        ReproduceSettings {
            experiments: None,
            out: PathBuf::from("report"),
            quick: false,
            survey: true,
            commit: None,
            tool_axis: None,
            scene: None,
            view: None,
            db: None,
            ends: Default::default(),
        }
    }
}

/// The survey grid of a run: the paper's (30 samples per position axis, 30 per angle), or for
/// `--quick` 10 per position axis and 4 per angle.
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

fn run_all_with_progress(
    scenarios: &[Scenario],
    settings: &RunSettings,
    progress: &(dyn Fn(Progress<'_>) + Sync),
) -> Result<Vec<ScenarioResult>> {
    scenarios
        .par_iter()
        .map(|s| {
            let r = run_scenario(s, settings);
            progress(Progress::Done(&s.name));
            r
        })
        .collect::<Vec<_>>()
        .into_iter()
        .collect()
}

/// What [`reproduce_with_progress`] reports while it runs, for a progress bar: first the number of
/// steps, then each step as it finishes (the two surveys, every scenario, in the order they finish,
/// and the writing of the report).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Progress<'a> {
    /// The run has this many steps.
    Start(u64),
    /// A step is done: `survey position`, `survey full`, a scenario's name, or `report`.
    Done(&'a str),
}

/// The whole job: every scenario of `settings.experiments` (the compiled-in ones by default; only
/// the quick ones with `settings.quick`), the surveys, the report in `settings.out`. Returns the
/// files written.
///
/// The report folder is built beside `settings.out` and swapped in whole
/// ([`crate::fsio::replace_dir`]): after a failure or an interrupt `settings.out` holds the previous
/// report or the new one, never a mix. It is marked as `reproduce`'s
/// ([`crate::fsio::MANIFEST`]); a folder holding another command's report (`ikpath run`) or files
/// ikpath did not write is refused before anything runs.
///
/// # Errors
/// A scenario file's error (naming the file and key), an I/O error writing the report;
/// [`crate::Error::InvalidSetting`] (field `--out`) for an output folder that another command wrote,
/// that ikpath did not write, or that holds the scenario folder or a file a scenario reads.
///
/// # Complexity
/// Dominated by the full survey (~27 000 positions x 27 000 orientations, culled and cut short) and
/// the smoothing of every feasible plan.
pub fn reproduce(settings: &ReproduceSettings) -> Result<Vec<PathBuf>> {
    reproduce_with_progress(settings, &|_| {})
}

/// [`reproduce`], calling `progress` as it goes ([`Progress`]; from several threads at once, hence
/// `Sync`). The report's bytes do not depend on it.
///
/// # Errors
/// As [`reproduce`].
///
/// # Example
/// ```
/// use std::sync::atomic::{AtomicU64, Ordering};
/// use ikpath::report::{Progress, reproduce_with_progress, ReproduceSettings};
/// let out = std::env::temp_dir().join(format!("ikpath-doc-progress-{}", std::process::id()));
/// let settings = ReproduceSettings { out: out.clone(), quick: true, survey: false, ..Default::default() };
/// let (steps, done) = (AtomicU64::new(0), AtomicU64::new(0));
/// reproduce_with_progress(&settings, &|p| match p {
///     Progress::Start(n) => steps.store(n, Ordering::Relaxed),
///     Progress::Done(_) => { done.fetch_add(1, Ordering::Relaxed); }
/// }).unwrap();
/// assert!(steps.load(Ordering::Relaxed) > 1);
/// assert_eq!(done.load(Ordering::Relaxed), steps.load(Ordering::Relaxed));
/// # std::fs::remove_dir_all(&out).unwrap();
/// ```
pub fn reproduce_with_progress(
    settings: &ReproduceSettings,
    progress: &(dyn Fn(Progress<'_>) + Sync),
) -> Result<Vec<PathBuf>> {
    let start = Instant::now();
    check_out(&settings.out, REPRODUCE)?;
    let mut scenarios = match &settings.experiments {
        Some(dir) => {
            check_inputs(&settings.out, std::slice::from_ref(dir))?;
            Scenario::load_dir(dir)?
        }
        None => Scenario::builtin()?,
    };
    let inputs: Vec<PathBuf> = scenarios.iter().flat_map(scenario_inputs).collect();
    check_inputs(&settings.out, &inputs)?;
    if settings.quick {
        scenarios.retain(|s| s.quick);
    }
    check_db(settings, &scenarios)?;
    let robot = Robot::akb_irv1();
    let surveys = if settings.survey { 2 } else { 0 };
    progress(Progress::Start(surveys + scenarios.len() as u64 + 1));
    let survey = if settings.survey {
        let s = survey_settings(settings.quick);
        let t = Instant::now();
        let position = survey_position(&robot, &s)?;
        let tp = t.elapsed().as_secs_f64();
        progress(Progress::Done("survey position"));
        let t = Instant::now();
        let full = survey_full(&robot, &s)?;
        progress(Progress::Done("survey full"));
        Some(SurveyBundle {
            position,
            full,
            times_s: (tp, t.elapsed().as_secs_f64()),
        })
    } else {
        None
    };
    let run = RunSettings {
        quick: settings.quick,
        ..RunSettings::default()
    };
    let results = run_all_with_progress(&scenarios, &run, progress)?;
    let files = write(REPRODUCE, &robot, survey.as_ref(), &results, settings, start)?;
    progress(Progress::Done("report"));
    Ok(files)
}

/// The command names in the report folders' manifests.
const REPRODUCE: &str = "reproduce";
const RUN: &str = "run";

/// Refuses, before any work, an output folder the command may not replace.
pub(super) fn check_out(out: &FsPath, command: &str) -> Result<()> {
    // The same check runs again at the swap; here it saves a run whose output would be refused.
    crate::fsio::replace_dir_check(out, command, "--out")
}

/// The files a scenario reads besides itself.
pub(super) fn scenario_inputs(s: &Scenario) -> Vec<PathBuf> {
    let mut v = vec![s.file.clone()];
    v.extend(s.robot_file.clone());
    v.extend(s.cell_files.srdf.clone());
    v.extend(s.cell_files.joint_limits.clone());
    v.extend(s.cell_files.scene.clone());
    match &s.source {
        super::scenario::PathSource::File(f) | super::scenario::PathSource::Availability(f) => v.push(f.clone()),
        _ => {}
    }
    v
}

pub(super) fn check_inputs(out: &FsPath, inputs: &[PathBuf]) -> Result<()> {
    let refs: Vec<&FsPath> = inputs.iter().map(PathBuf::as_path).collect();
    crate::fsio::check_dir_holds_no_input("--out", out, &refs)
}

/// One scenario file into a report folder (no surveys), swapped in whole as in [`reproduce`] and
/// marked as `run`'s: it never replaces `reproduce`'s report.
///
/// # Errors
/// As [`reproduce`].
pub fn run_file(file: &FsPath, settings: &ReproduceSettings) -> Result<Vec<PathBuf>> {
    let start = Instant::now();
    check_inputs(&settings.out, &[file.to_path_buf()])?;
    check_out(&settings.out, RUN)?;
    let mut scenario = Scenario::from_file(file)?;
    check_inputs(&settings.out, &scenario_inputs(&scenario))?;
    if let Some(t) = settings.tool_axis {
        apply_tool_axis(&mut scenario, t)?;
    }
    if !settings.ends.is_empty() {
        scenario = scenario.with_ends(&settings.ends)?;
    }
    if let Some(scene) = &settings.scene {
        check_inputs(&settings.out, std::slice::from_ref(scene))?;
        scenario = scenario.with_scene(Some(scene.clone()))?;
        if matches!(
            scenario.source,
            crate::report::scenario::PathSource::Availability(_)
                | crate::report::scenario::PathSource::RandomAvailability { .. }
        ) {
            return Err(crate::error::Error::invalid_setting(
                "--scene",
                scene.display(),
                format!(
                    "scenario {} plans availability tables, which have no joint values to check",
                    scenario.name
                ),
            ));
        }
    }
    check_db(settings, std::slice::from_ref(&scenario))?;
    let run = RunSettings {
        quick: settings.quick,
        ..RunSettings::default()
    };
    if let Some(view) = &settings.view {
        check_view(view, &settings.out, &scenario)?;
    }
    let robot = scenario.robot.clone();
    let results = vec![run_scenario(&scenario, &run)?];
    let mut files = write(RUN, &robot, None, &results, settings, start)?;
    if let Some(view) = &settings.view {
        super::viewer::write_run_page(view, &results[0])?;
        files.push(view.clone());
    }
    Ok(files)
}

/// Refuses, before the scenario runs, a `--view` page that cannot be written: a scenario without
/// one path of poses (a suite, published availability), a file inside the report folder (which is
/// replaced whole), or one of the scenario's inputs.
fn check_view(view: &FsPath, out: &FsPath, scenario: &Scenario) -> Result<()> {
    use super::scenario::PathSource;
    let refuse = |reason: String| crate::error::Error::invalid_setting("--view", view.display(), reason);
    match scenario.source {
        PathSource::Experiment { .. } | PathSource::File(_) => {}
        PathSource::Availability(_) => {
            return Err(refuse(format!(
                "scenario {} plans published availability, which has no poses to show",
                scenario.name
            )))
        }
        PathSource::Random { .. } | PathSource::RandomAvailability { .. } => {
            return Err(refuse(format!(
                "scenario {} is a suite of paths; the viewer shows one path",
                scenario.name
            )))
        }
    }
    let absolute = |p: &FsPath| std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf());
    if absolute(view).starts_with(absolute(out)) {
        return Err(refuse(format!(
            "is inside the report folder {}, which is replaced whole; write the page elsewhere",
            out.display()
        )));
    }
    let inputs = scenario_inputs(scenario);
    let refs: Vec<&FsPath> = inputs.iter().map(PathBuf::as_path).collect();
    crate::fsio::check_not_input("--view", view, &refs)
}

/// Replaces `scenario`'s free tool axis with `t` (`ikpath run --tool-axis-free`).
///
/// # Errors
/// As [`crate::tool_axis::ToolAxis::validate`]; [`crate::error::Error::InvalidSetting`] (field
/// `--tool-axis-free`) for a scenario that plans availability tables.
pub(super) fn apply_tool_axis(scenario: &mut Scenario, t: crate::tool_axis::ToolAxis) -> Result<()> {
    t.validate()?;
    if matches!(
        scenario.source,
        crate::report::scenario::PathSource::Availability(_)
            | crate::report::scenario::PathSource::RandomAvailability { .. }
    ) {
        return Err(crate::error::Error::invalid_setting(
            "--tool-axis-free",
            t.step_deg,
            format!(
                "scenario {} plans availability tables, which have no poses to turn",
                scenario.name
            ),
        ));
    }
    scenario.tool_axis = Some(t);
    Ok(())
}

/// The environment of a run that started at `start` (its timings' header).
pub(super) fn environment(commit: Option<String>, start: Instant) -> Environment {
    Environment {
        version: env!("CARGO_PKG_VERSION").to_string(),
        commit,
        cpus: std::thread::available_parallelism().map_or(1, |n| n.get()),
        os: format!("{} {}", std::env::consts::OS, std::env::consts::ARCH),
        total_s: start.elapsed().as_secs_f64(),
    }
}

/// Refuses, before any work, a results database the suites of `scenarios` cannot be appended to
/// ([`super::db::check`]): one that is not ikpath's, one that holds some of their seeds already,
/// one inside the output folder.
fn check_db(settings: &ReproduceSettings, scenarios: &[Scenario]) -> Result<()> {
    let Some(db) = &settings.db else { return Ok(()) };
    let planned: Vec<(String, u64, u64)> = scenarios
        .iter()
        .filter_map(|s| {
            let spec = super::seeds::SuiteSpec::of(s, settings.quick)?;
            Some((s.name.clone(), spec.seed_of(0), spec.seed_of(spec.count - 1)))
        })
        .collect();
    super::db::check(db, &settings.out, &planned)
}

fn write(
    command: &str,
    robot: &Robot,
    survey: Option<&SurveyBundle>,
    results: &[ScenarioResult],
    settings: &ReproduceSettings,
    start: Instant,
) -> Result<Vec<PathBuf>> {
    let env = environment(settings.commit.clone(), start);
    let out = &settings.out;
    let files = crate::fsio::replace_dir(out, command, "--out", |dir| {
        write_report(dir, robot, survey, results, &env, settings.quick).map(|files| {
            files
                .iter()
                .map(|f| out.join(f.strip_prefix(dir).unwrap_or(f)))
                .collect::<Vec<_>>()
        })
    })?;
    if let Some(db) = &settings.db {
        let experiments: Vec<super::db::Experiment> = results
            .iter()
            .filter(|r| matches!(r.outcome, super::run::Outcome::Suite(_)))
            .map(|r| {
                Ok(super::db::Experiment {
                    result: r,
                    setup: crate::builtin::read_to_string(&r.scenario.file)?,
                    shard: None,
                    quick: settings.quick,
                })
            })
            .collect::<Result<_>>()?;
        super::db::append(db, &experiments, &env)?;
    }
    Ok(files)
}

#[cfg(test)]
mod doc_examples {
    #[allow(unused_imports)]
    use super::*;

    #[test]
    fn survey_settings_63() {
        let s = super::survey_settings(true);
        assert_eq!(s.x.samples, 10);
    }
}
