//! Scenario files (`experiments/*.toml`): what one comparison runs.
//!
//! A scenario names a robot, a limit set, a path source (one of: a paper experiment with its point
//! count, a path file, published availability, a seeded random suite), the candidate set, the
//! criterion, the strategies to compare and the smoothing settings. Unknown keys are errors, so a
//! typo never silently falls back to a default.
//!
//! ```toml
//! name = "exp1-n1000-survey-c8"
//! description = "Experiment 1, n = 1000, survey limits, all 8 branches"
//! robot = "akb-irv1"          # preset name, or a robot file relative to the scenario file
//! limits = "survey"           # none | survey | table1
//! candidates = "8"            # "4" | "8"
//! criterion = "label"         # label | reconfiguration | time
//! tool_axis_free = { step_deg = 10 }   # optional: rotation about the tool z axis free (range_deg = [min, max])
//! quick = true                # part of `reproduce --quick`
//!
//! [path]
//! experiment = 1
//! points = 1000
//!
//! [smoothing]
//! enabled = true
//! ```
//!
//! A scenario in a cell names the robot's other files and the scene, relative to the scenario file
//! (docs/conventions.md section 12): `package_path = ["..."]`, `srdf = "..."`, `joint_limits =
//! "..."`, `scene = "..."`. With a scene every strategy plans on the clear candidates, the exact
//! planner certifies its motions, every trajectory is verified against the scene, and the report
//! compares the plans made without the scene, executed in the cell.

use std::path::{Path as FsPath, PathBuf};

use serde::Deserialize;

use crate::candidates::CandidateSet;
use crate::cell::{Cell, CellFiles};
use crate::error::{Error, Result};
use crate::plan::registry::StrategyKind;
use crate::plan::Criterion;
use crate::robot::{LimitSet, Robot};
use crate::timing::Timing;
use crate::tool_axis::ToolAxis;

/// Where a scenario's path (or availability) comes from. Exactly one source per scenario.
#[derive(Debug, Clone, PartialEq)]
pub enum PathSource {
    /// One of the paper's Experiments 1-4, sampled at `points` points.
    Experiment {
        /// 1..=4.
        number: u8,
        /// Number of points, at least 2.
        points: usize,
    },
    /// A path file (CSV or JSON), resolved against the scenario file's folder.
    File(PathBuf),
    /// Published availability (JSON as printed by `ikpath availability --json`), resolved against
    /// the scenario file's folder. Plans then have labels only, no joint values.
    Availability(PathBuf),
    /// A suite of seeded random availability tables (labels only, no joint values, every point
    /// coverable: [`crate::candidates::Availability::random_coverable`]), for planner benchmarking on
    /// instances with many runs.
    RandomAvailability {
        /// Seed of the first table; table `k` uses `seed + k`.
        seed: u64,
        /// Number of tables.
        count: usize,
        /// Number of tables under `reproduce --quick`.
        quick_count: usize,
        /// Points per table.
        points: usize,
    },
    /// A suite of seeded random smooth paths.
    Random {
        /// Seed of the first path; path `k` uses `seed + k`.
        seed: u64,
        /// Number of paths.
        count: usize,
        /// Number of paths under `reproduce --quick`.
        quick_count: usize,
        /// Points per path.
        points: usize,
    },
}

/// Smoothing settings of a scenario.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SmoothingSection {
    /// Whether to smooth the plans (only plans with joint values and every point covered).
    #[serde(default = "yes")]
    pub enabled: bool,
}

impl Default for SmoothingSection {
    fn default() -> Self {
        SmoothingSection { enabled: true }
    }
}

fn yes() -> bool {
    true
}

/// A parsed, validated scenario.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// Unique name; file names in the report derive from it.
    pub name: String,
    /// One line for the report.
    pub description: String,
    /// The robot.
    pub robot: Robot,
    /// The robot file it was read from (resolved against the scenario file's folder), `None` for
    /// a preset.
    pub robot_file: Option<PathBuf>,
    /// The limit set.
    pub limits: LimitSet,
    /// The candidate set.
    pub candidates: CandidateSet,
    /// The primary criterion.
    pub criterion: Criterion,
    /// A free rotation about the tool z axis (`tool_axis_free`); `None`: the path's own declaration
    /// (a path file's `tool_axis_free`), fixed orientation without one.
    pub tool_axis: Option<ToolAxis>,
    /// Strategies to compare, in report order.
    pub strategies: Vec<StrategyKind>,
    /// The path source.
    pub source: PathSource,
    /// Whether `reproduce --quick` runs it.
    pub quick: bool,
    /// Path timing (nominal time step).
    pub timing: Timing,
    /// The line of the file's `[timing]` table, where it has one (errors of the time step name it).
    pub timing_line: Option<usize>,
    /// Smoothing.
    pub smoothing: SmoothingSection,
    /// The file it was read from.
    pub file: PathBuf,
    /// The robot's other files (`package_path`, `srdf`, `joint_limits`) and the `scene`, resolved
    /// against the scenario file's folder.
    pub cell_files: CellFiles,
    /// The cell they load (its robot is [`Scenario::robot`]): with a `scene`, the checker every
    /// plan is made and executed with ([`crate::cell`]).
    pub cell: Cell,
    /// Where each executed trajectory starts and ends off the path (`start`, `approach`,
    /// `retreat`, `home`; a configuration is six joint values in radians or a `group_state` of the
    /// `srdf`): with any of them the plans are executed as one trajectory each, from the start to
    /// home.
    pub ends: crate::trajectory::Ends,
    /// The wall-time budget of one detour search, milliseconds (`detour_budget`; `None`: the
    /// default of [`crate::detour::DetourSettings`]).
    pub detour_budget: Option<f64>,
    /// The robot as its file or preset gives it (before `joint_limits`).
    base_robot: Robot,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ScenarioFile {
    name: String,
    #[serde(default)]
    description: String,
    #[serde(default = "default_robot")]
    robot: String,
    #[serde(default = "default_limits")]
    limits: LimitSet,
    #[serde(default = "default_candidates")]
    candidates: CandidateSet,
    #[serde(default = "default_criterion")]
    criterion: Criterion,
    #[serde(default)]
    tool_axis_free: Option<ToolAxis>,
    #[serde(default)]
    strategies: Option<Vec<StrategyKind>>,
    #[serde(default)]
    quick: bool,
    path: PathSection,
    #[serde(default)]
    timing: Option<toml::Spanned<Timing>>,
    #[serde(default)]
    smoothing: SmoothingSection,
    #[serde(default)]
    package_path: Vec<String>,
    srdf: Option<String>,
    joint_limits: Option<String>,
    scene: Option<String>,
    #[serde(default)]
    start: Option<Configuration>,
    #[serde(default)]
    approach: Option<f64>,
    #[serde(default)]
    retreat: Option<f64>,
    #[serde(default)]
    home: Option<Configuration>,
    #[serde(default)]
    detour_budget: Option<f64>,
}

/// The ends of a scenario's trajectories given on the command line (`ikpath run --start ...`),
/// replacing the scenario file's keys where given: configurations as typed (six joint values in
/// radians, or a `group_state` name of the scenario's SRDF).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct EndsOverride {
    /// `--start`.
    pub start: Option<Vec<String>>,
    /// `--approach`, metres.
    pub approach: Option<f64>,
    /// `--retreat`, metres.
    pub retreat: Option<f64>,
    /// `--home`.
    pub home: Option<Vec<String>>,
    /// `--detour-budget`, milliseconds.
    pub detour_budget: Option<f64>,
}

impl EndsOverride {
    /// Whether nothing is replaced.
    pub fn is_empty(&self) -> bool {
        *self == EndsOverride::default()
    }
}

/// A configuration in a scenario file: six joint values (radians) or a `group_state` name.
#[derive(Debug, Deserialize)]
#[serde(untagged)]
enum Configuration {
    Joints([f64; 6]),
    Name(String),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct PathSection {
    experiment: Option<i64>,
    points: Option<i64>,
    file: Option<String>,
    availability: Option<String>,
    random: Option<RandomSection>,
    random_availability: Option<RandomSection>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RandomSection {
    seed: u64,
    count: i64,
    quick_count: Option<i64>,
    points: i64,
}

/// The cell of a scenario's robot: its files read from disk or compiled in
/// ([`crate::builtin::read_to_string`], [`crate::builtin::bytes`]).
fn load_cell(robot: Robot, robot_file: Option<&FsPath>, files: &CellFiles) -> Result<Cell> {
    let urdf = robot_file.filter(|p| crate::cell::is_urdf(p));
    let embedded = robot_file.is_some_and(|p| crate::builtin::lookup(p).is_some());
    Cell::with_robot(
        robot,
        urdf,
        files,
        &|p| crate::builtin::read_to_string(p),
        embedded.then_some(crate::builtin::bytes as crate::geometry::Embedded),
    )
}

fn default_robot() -> String {
    "akb-irv1".into()
}
// The planning defaults of scenario files are the library's (`PlanOptions::default()`), as on the
// command line and in Python.
fn default_limits() -> LimitSet {
    crate::plan::PlanOptions::default().limits
}
fn default_candidates() -> CandidateSet {
    crate::plan::PlanOptions::default().candidates
}
fn default_criterion() -> Criterion {
    crate::plan::PlanOptions::default().criterion
}

impl Scenario {
    /// Reads and validates a scenario file.
    ///
    /// A path under [`crate::builtin::ROOT`] names a compiled-in scenario
    /// ([`crate::builtin::EXPERIMENTS`]).
    ///
    /// # Errors
    /// [`Error::Io`] if unreadable; [`Error::InputFile`] naming the file and the key for a syntax
    /// error, an unknown key, a missing or doubled path source, an impossible value (experiment
    /// outside 1..=4, fewer than 2 or more than [`crate::tol::MAX_POINTS`] points, an empty suite),
    /// or a robot that cannot be loaded.
    ///
    /// # Example
    /// ```
    /// let f = std::env::temp_dir().join("ikpath-doc-scenario.toml");
    /// std::fs::write(&f, "name = \"demo\"\nlimits = \"survey\"\n[path]\nexperiment = 3\npoints = 20\n").unwrap();
    /// let s = ikpath::report::Scenario::from_file(&f).unwrap();
    /// assert_eq!(s.name, "demo");
    /// ```
    pub fn from_file(path: impl AsRef<FsPath>) -> Result<Scenario> {
        let path = path.as_ref();
        let text = crate::builtin::read_to_string(path)?;
        Scenario::from_toml_str(&text, path)
    }

    /// Parses scenario text; `file` names it in errors and anchors relative paths.
    ///
    /// # Errors
    /// As [`Scenario::from_file`], without the I/O error.
    ///
    /// # Example
    /// ```
    /// use ikpath::report::Scenario;
    /// let s = Scenario::from_toml_str("name = \"x\"\n[path]\nexperiment = 2\npoints = 20\n", "x.toml".as_ref()).unwrap();
    /// assert_eq!(s.strategies.len(), 4);
    /// assert!(Scenario::from_toml_str("name = \"x\"\ncolour = 1\n[path]\nexperiment = 2\n", "x.toml".as_ref()).is_err());
    /// ```
    pub fn from_toml_str(text: &str, file: &FsPath) -> Result<Scenario> {
        let text = crate::fsio::strip_bom(text);
        let origin = file.display().to_string();
        let err = |message: String| Error::InputFile {
            path: origin.clone(),
            message,
        };
        let f: ScenarioFile = toml::from_str(text).map_err(|e| {
            let line = e
                .span()
                .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1);
            match line {
                Some(l) => err(format!("line {l}: {}", e.message())),
                None => err(e.message().to_string()),
            }
        })?;
        let dir = file.parent().unwrap_or_else(|| FsPath::new("."));
        let resolve = |p: &str| -> PathBuf {
            let p = FsPath::new(p);
            if p.is_absolute() {
                p.to_path_buf()
            } else {
                dir.join(p)
            }
        };
        if f.name.is_empty()
            || !f
                .name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
        {
            return Err(err(format!(
                "name = '{}': use letters, digits, '-' and '_' only (it names report files)",
                f.name
            )));
        }
        let (robot, robot_file) = if [".toml", ".yaml", ".yml", ".urdf"].iter().any(|e| f.robot.ends_with(e)) {
            let p = resolve(&f.robot);
            let r = crate::builtin::read_to_string(&p)
                .and_then(|text| Robot::from_file_text(&text, &p))
                .map_err(|e| err(format!("robot = '{}': {e}", f.robot)))?;
            (r, Some(p))
        } else {
            (Robot::preset(&f.robot).map_err(|e| err(format!("robot: {e}")))?, None)
        };
        for (key, given) in [
            ("srdf", &f.srdf),
            ("joint_limits", &f.joint_limits),
            ("scene", &f.scene),
        ] {
            if let Some(g) = given {
                if !crate::builtin::is_file(&resolve(g)) {
                    return Err(err(format!("{key} = '{g}': no such file")));
                }
            }
        }
        let cell_files = CellFiles {
            package_paths: f.package_path.iter().map(|p| resolve(p)).collect(),
            srdf: f.srdf.as_deref().map(resolve),
            joint_limits: f.joint_limits.as_deref().map(resolve),
            scene: f.scene.as_deref().map(resolve),
        };
        let base_robot = robot.clone();
        let cell = load_cell(robot, robot_file.as_deref(), &cell_files).map_err(|e| err(e.to_string()))?;
        let robot = cell.robot().clone();
        let p = &f.path;
        let given = [
            p.experiment.is_some(),
            p.file.is_some(),
            p.availability.is_some(),
            p.random.is_some(),
            p.random_availability.is_some(),
        ]
        .iter()
        .filter(|g| **g)
        .count();
        if given != 1 {
            return Err(err(format!(
                "[path] needs exactly one of experiment, file, availability, random, random_availability (found {given})"
            )));
        }
        let count = |field: &str, v: i64, min: i64| -> Result<usize> {
            if v < min {
                Err(err(format!("path.{field} = {v}: must be at least {min}")))
            } else {
                Ok(v as usize)
            }
        };
        let points_count = |field: &str, v: i64| -> Result<usize> {
            let n = count(field, v, 2)?;
            if n > crate::tol::MAX_POINTS {
                return Err(err(format!(
                    "path.{field} = {v}: at most {} points (tol::MAX_POINTS)",
                    crate::tol::MAX_POINTS
                )));
            }
            Ok(n)
        };
        let source = if let Some(number) = p.experiment {
            if !(1..=4).contains(&number) {
                return Err(err(format!(
                    "path.experiment = {number}: the paper has Experiments 1 to 4"
                )));
            }
            PathSource::Experiment {
                number: number as u8,
                points: points_count("points", p.points.unwrap_or(1000))?,
            }
        } else if let Some(file) = &p.file {
            let pb = resolve(file);
            if !crate::builtin::is_file(&pb) {
                return Err(err(format!("path.file = '{file}': no such file")));
            }
            PathSource::File(pb)
        } else if let Some(file) = &p.availability {
            let pb = resolve(file);
            if !crate::builtin::is_file(&pb) {
                return Err(err(format!("path.availability = '{file}': no such file")));
            }
            PathSource::Availability(pb)
        } else {
            let (key, r) = match (&p.random, &p.random_availability) {
                (Some(r), _) => ("random", r),
                (None, Some(r)) => ("random_availability", r),
                (None, None) => unreachable!("exactly one source is set"),
            };
            let full = count(&format!("{key}.count"), r.count, 1)?;
            let quick = count(
                &format!("{key}.quick_count"),
                r.quick_count.unwrap_or(r.count.min(5)),
                1,
            )?;
            if quick > full {
                return Err(err(format!("path.{key}.quick_count = {quick} exceeds count = {full}")));
            }
            let points = points_count(&format!("{key}.points"), r.points)?;
            if full as u64 > crate::tol::MAX_SUITE_COUNT {
                return Err(err(format!(
                    "path.{key}.count = {full}: at most {} per suite (tol::MAX_SUITE_COUNT)",
                    crate::tol::MAX_SUITE_COUNT
                )));
            }
            let total = (full as u64).checked_mul(points as u64);
            if !matches!(total, Some(t) if t <= crate::tol::MAX_SUITE_POINTS) {
                return Err(err(format!(
                    "path.{key}: count x points = {full} x {points} exceeds {} points per suite (tol::MAX_SUITE_POINTS)",
                    crate::tol::MAX_SUITE_POINTS
                )));
            }
            if key == "random" {
                PathSource::Random {
                    seed: r.seed,
                    count: full,
                    quick_count: quick,
                    points,
                }
            } else {
                PathSource::RandomAvailability {
                    seed: r.seed,
                    count: full,
                    quick_count: quick,
                    points,
                }
            }
        };
        if p.points.is_some() && p.experiment.is_none() {
            return Err(err(
                "path.points applies to experiment sources only (random suites use random.points)".into(),
            ));
        }
        let line_of = |offset: usize| text[..offset.min(text.len())].matches('\n').count() + 1;
        let timing_line = f.timing.as_ref().map(|t| line_of(t.span().start));
        let timing = f.timing.map(toml::Spanned::into_inner).unwrap_or_default();
        timing.validate().map_err(|e| match timing_line {
            Some(l) => err(format!("line {l}: {e}")),
            None => err(e.to_string()),
        })?;
        if let Some(t) = &f.tool_axis_free {
            t.validate().map_err(|e| err(e.to_string()))?;
            if matches!(
                source,
                PathSource::Availability(_) | PathSource::RandomAvailability { .. }
            ) {
                return Err(err(
                    "tool_axis_free needs a path (experiment, file or random): availability tables have no poses to turn"
                        .into(),
                ));
            }
        }
        if f.criterion == Criterion::Time {
            if matches!(
                source,
                PathSource::Availability(_) | PathSource::RandomAvailability { .. }
            ) {
                return Err(err(
                    "criterion = \"time\" needs a path (experiment, file or random): availability tables have no step lengths or joint values to time"
                        .into(),
                ));
            }
            crate::trajectory::RateLimits::of_robot(&robot).map_err(|e| err(format!("criterion = \"time\": {e}")))?;
        }
        if cell.checker().is_some()
            && matches!(
                source,
                PathSource::Availability(_) | PathSource::RandomAvailability { .. }
            )
        {
            return Err(err(
                "scene needs a path (experiment, file or random): availability tables have no joint values to check"
                    .into(),
            ));
        }
        let strategies = f.strategies.unwrap_or_else(|| StrategyKind::ALL.to_vec());
        if strategies.is_empty() {
            return Err(err("strategies = []: name at least one strategy".into()));
        }
        let conf = |key: &str, c: &Option<Configuration>| -> Result<Option<crate::robot::Joints>> {
            match c {
                None => Ok(None),
                Some(Configuration::Joints(q)) => {
                    let words = q.map(|v| v.to_string());
                    let words: Vec<&str> = words.iter().map(String::as_str).collect();
                    Ok(Some(
                        cell.configuration(key, &words, |v| v).map_err(|e| err(e.to_string()))?,
                    ))
                }
                Some(Configuration::Name(n)) => Ok(Some(
                    cell.configuration(key, &[n.as_str()], |v| v)
                        .map_err(|e| err(e.to_string()))?,
                )),
            }
        };
        let ends = crate::trajectory::Ends {
            start: conf("start", &f.start)?,
            approach: f.approach,
            retreat: f.retreat,
            home: conf("home", &f.home)?,
        };
        ends.validate().map_err(|e| err(e.to_string()))?;
        if let Some(ms) = f.detour_budget {
            if !(ms.is_finite() && ms > 0.0) {
                return Err(err(format!(
                    "detour_budget = {ms}: must be a positive number of milliseconds"
                )));
            }
        }
        if !ends.is_empty() && !matches!(source, PathSource::Experiment { .. } | PathSource::File(_)) {
            return Err(err(
                "start, approach, retreat and home need one path (experiment or file) to execute".to_string(),
            ));
        }
        Ok(Scenario {
            ends,
            detour_budget: f.detour_budget,
            name: f.name,
            description: f.description,
            robot,
            robot_file,
            limits: f.limits,
            candidates: f.candidates,
            criterion: f.criterion,
            tool_axis: f.tool_axis_free,
            strategies,
            source,
            quick: f.quick,
            timing,
            timing_line,
            smoothing: f.smoothing,
            file: file.to_path_buf(),
            cell_files,
            cell,
            base_robot,
        })
    }

    /// The same scenario with the ends `o` gives replacing its own (`ikpath run --start ...`).
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming the flag (`--start`, `--home`: as
    /// [`crate::cell::Cell::configuration`]; `--approach`, `--retreat`, `--detour-budget`: not
    /// positive), or a scenario without one path to execute.
    ///
    /// # Example
    /// ```
    /// use ikpath::report::{EndsOverride, Scenario};
    /// let s = Scenario::from_toml_str("name = \"x\"\n[path]\nexperiment = 2\npoints = 20\n", "x.toml".as_ref()).unwrap();
    /// let o = EndsOverride { approach: Some(0.02), ..Default::default() };
    /// assert_eq!(s.with_ends(&o).unwrap().ends.approach, Some(0.02));
    /// ```
    pub fn with_ends(mut self, o: &EndsOverride) -> Result<Scenario> {
        let conf = |flag: &str, words: &Option<Vec<String>>| -> Result<Option<crate::robot::Joints>> {
            match words {
                None => Ok(None),
                Some(w) => {
                    let w: Vec<&str> = w.iter().map(String::as_str).collect();
                    Ok(Some(self.cell.configuration(flag, &w, |v| v)?))
                }
            }
        };
        let start = conf("--start", &o.start)?;
        let home = conf("--home", &o.home)?;
        for (flag, v, unit) in [
            ("--approach", o.approach, "metres"),
            ("--retreat", o.retreat, "metres"),
            ("--detour-budget", o.detour_budget, "milliseconds"),
        ] {
            if let Some(v) = v {
                if !(v.is_finite() && v > 0.0) {
                    return Err(Error::invalid_setting(
                        flag,
                        v,
                        format!("must be a positive number of {unit}"),
                    ));
                }
            }
        }
        self.ends.start = start.or(self.ends.start);
        self.ends.home = home.or(self.ends.home);
        self.ends.approach = o.approach.or(self.ends.approach);
        self.ends.retreat = o.retreat.or(self.ends.retreat);
        self.detour_budget = o.detour_budget.or(self.detour_budget);
        if !self.ends.is_empty() && !matches!(self.source, PathSource::Experiment { .. } | PathSource::File(_)) {
            return Err(Error::invalid_setting(
                "--start",
                &self.name,
                "start, approach, retreat and home need a scenario with one path (experiment or file)",
            ));
        }
        Ok(self)
    }

    /// The same scenario in another scene (`ikpath run --scene`), or in none.
    ///
    /// # Errors
    /// [`Error::InputFile`] naming the scenario file for a scene that cannot be loaded
    /// ([`crate::cell::Cell::with_robot`]).
    ///
    /// # Example
    /// ```
    /// use ikpath::report::Scenario;
    /// let s = Scenario::from_toml_str("name = \"x\"\n[path]\nexperiment = 2\npoints = 20\n", "x.toml".as_ref()).unwrap();
    /// assert!(s.with_scene(None).unwrap().cell.checker().is_none());
    /// ```
    pub fn with_scene(mut self, scene: Option<PathBuf>) -> Result<Scenario> {
        self.cell_files.scene = scene;
        self.cell = load_cell(self.base_robot.clone(), self.robot_file.as_deref(), &self.cell_files).map_err(|e| {
            Error::InputFile {
                path: self.file.display().to_string(),
                message: e.to_string(),
            }
        })?;
        self.robot = self.cell.robot().clone();
        Ok(self)
    }

    /// The nominal time step of `path` under the scenario's timing ([`Timing::time_step`]), with
    /// errors naming the scenario file and the line of its `[timing]` table.
    ///
    /// # Errors
    /// [`Error::InputFile`] naming the file (and line) when the step is not usable (a tool speed so
    /// small that the step is infinite).
    ///
    /// # Example
    /// ```
    /// use ikpath::report::Scenario;
    /// let s = Scenario::from_toml_str("name = \"x\"\n[path]\nexperiment = 1\npoints = 20\n[timing]\ntool_speed = 1e-310\n", "x.toml".as_ref()).unwrap();
    /// let path = ikpath::path::experiments::experiment(1, 20).unwrap();
    /// let e = s.time_step(&path).unwrap_err().to_string();
    /// assert!(e.starts_with("x.toml: line 5: ") && e.contains("timing.tool_speed"), "{e}");
    /// ```
    pub fn time_step(&self, path: &crate::path::ToolPath) -> Result<f64> {
        self.timing.time_step(path).map_err(|e| Error::InputFile {
            path: self.file.display().to_string(),
            message: match self.timing_line {
                Some(l) => format!("line {l}: {e}"),
                None => format!("[timing] (defaults): {e}"),
            },
        })
    }

    /// Every `*.toml` scenario in a folder, sorted by file name.
    ///
    /// # Errors
    /// [`Error::Io`] if the folder is unreadable; any scenario's error; [`Error::InputFile`] for two
    /// scenarios with the same name.
    ///
    /// # Example
    /// ```
    /// let dir = std::env::temp_dir().join("ikpath-doc-scenarios");
    /// std::fs::create_dir_all(&dir).unwrap();
    /// std::fs::write(dir.join("a.toml"), "name = \"a\"\n[path]\nexperiment = 1\npoints = 20\n").unwrap();
    /// let all = ikpath::report::Scenario::load_dir(&dir).unwrap();
    /// assert_eq!(all[0].name, "a");
    /// ```
    pub fn load_dir(dir: impl AsRef<FsPath>) -> Result<Vec<Scenario>> {
        let dir = dir.as_ref();
        let io = |cause| Error::Io {
            path: dir.display().to_string(),
            cause,
        };
        let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
            .map_err(io)?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .collect();
        files.sort();
        let mut out: Vec<Scenario> = Vec::with_capacity(files.len());
        for f in files {
            let s = Scenario::from_file(&f)?;
            if let Some(other) = out.iter().find(|o| o.name == s.name) {
                return Err(Error::InputFile {
                    path: f.display().to_string(),
                    message: format!("scenario name '{}' is also used by {}", s.name, other.file.display()),
                });
            }
            out.push(s);
        }
        Ok(out)
    }

    /// The compiled-in scenarios ([`crate::builtin::EXPERIMENTS`], the repository's `experiments/`
    /// when the library was built), sorted by file name: what `ikpath reproduce` runs from any
    /// directory.
    ///
    /// # Errors
    /// As [`Scenario::load_dir`] (the compiled-in files are tested, so none in practice).
    ///
    /// # Example
    /// ```
    /// let all = ikpath::report::Scenario::builtin().unwrap();
    /// assert!(all.iter().any(|s| s.name == "table5"));
    /// ```
    pub fn builtin() -> Result<Vec<Scenario>> {
        let mut out: Vec<Scenario> = Vec::with_capacity(crate::builtin::EXPERIMENTS.len());
        for f in crate::builtin::EXPERIMENTS {
            let path = f.virtual_path();
            let s = Scenario::from_toml_str(f.text, &path)?;
            if let Some(other) = out.iter().find(|o| o.name == s.name) {
                return Err(Error::InputFile {
                    path: path.display().to_string(),
                    message: format!("scenario name '{}' is also used by {}", s.name, other.file.display()),
                });
            }
            out.push(s);
        }
        Ok(out)
    }
}
