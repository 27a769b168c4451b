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
//! criterion = "label"         # label | reconfiguration
//! quick = true                # part of `reproduce --quick`
//!
//! [path]
//! experiment = 1
//! points = 1000
//!
//! [smoothing]
//! enabled = true
//! ```

use std::path::{Path as FsPath, PathBuf};

use serde::Deserialize;

use crate::candidates::CandidateSet;
use crate::error::{Error, Result};
use crate::plan::registry::StrategyKind;
use crate::plan::Criterion;
use crate::robot::{LimitSet, Robot};
use crate::timing::Timing;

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
    /// The limit set.
    pub limits: LimitSet,
    /// The candidate set.
    pub candidates: CandidateSet,
    /// The primary criterion.
    pub criterion: Criterion,
    /// Strategies to compare, in report order.
    pub strategies: Vec<StrategyKind>,
    /// The path source.
    pub source: PathSource,
    /// Whether `reproduce --quick` runs it.
    pub quick: bool,
    /// Path timing (nominal time step).
    pub timing: Timing,
    /// Smoothing.
    pub smoothing: SmoothingSection,
    /// The file it was read from.
    pub file: PathBuf,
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
    strategies: Option<Vec<StrategyKind>>,
    #[serde(default)]
    quick: bool,
    path: PathSection,
    #[serde(default)]
    timing: Option<Timing>,
    #[serde(default)]
    smoothing: SmoothingSection,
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

fn default_robot() -> String {
    "akb-irv1".into()
}
fn default_limits() -> LimitSet {
    LimitSet::Table1
}
fn default_candidates() -> CandidateSet {
    CandidateSet::Paper4
}
fn default_criterion() -> Criterion {
    Criterion::Label
}

impl Scenario {
    /// Reads and validates a scenario file.
    ///
    /// # Errors
    /// [`Error::Io`] if unreadable; [`Error::InputFile`] naming the file and the key for a syntax
    /// error, an unknown key, a missing or doubled path source, an impossible value (experiment
    /// outside 1..=4, fewer than 2 or more than [`crate::tol::MAX_POINTS`] points, an empty suite),
    /// or a robot that cannot be loaded.
    ///
    /// # Example
    /// ```
    /// let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/experiments/");
    /// let s = ikpath::report::scenario::Scenario::from_file(format!("{dir}table5.toml")).unwrap();
    /// assert_eq!(s.name, "table5");
    /// ```
    pub fn from_file(path: impl AsRef<FsPath>) -> Result<Scenario> {
        let path = path.as_ref();
        let text = crate::fsio::read_text(path)?;
        Scenario::from_toml_str(&text, path)
    }

    /// Parses scenario text; `file` names it in errors and anchors relative paths.
    ///
    /// # Errors
    /// As [`Scenario::from_file`], without the I/O error.
    ///
    /// # Example
    /// ```
    /// use ikpath::report::scenario::Scenario;
    /// let s = Scenario::from_toml_str("name = \"x\"\n[path]\nexperiment = 2\npoints = 20\n", "x.toml".as_ref()).unwrap();
    /// assert_eq!(s.strategies.len(), 4);
    /// assert!(Scenario::from_toml_str("name = \"x\"\ncolour = 1\n[path]\nexperiment = 2\n", "x.toml".as_ref()).is_err());
    /// ```
    pub fn from_toml_str(text: &str, file: &FsPath) -> Result<Scenario> {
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
        let robot = if [".toml", ".yaml", ".yml", ".urdf"].iter().any(|e| f.robot.ends_with(e)) {
            let p = resolve(&f.robot);
            Robot::from_file(&p).map_err(|e| err(format!("robot = '{}': {e}", f.robot)))?
        } else {
            Robot::preset(&f.robot).map_err(|e| err(format!("robot: {e}")))?
        };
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
            if !pb.is_file() {
                return Err(err(format!("path.file = '{file}': no such file")));
            }
            PathSource::File(pb)
        } else if let Some(file) = &p.availability {
            let pb = resolve(file);
            if !pb.is_file() {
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
        let timing = f.timing.unwrap_or_default();
        timing.validate().map_err(|e| err(e.to_string()))?;
        let strategies = f.strategies.unwrap_or_else(|| StrategyKind::ALL.to_vec());
        if strategies.is_empty() {
            return Err(err("strategies = []: name at least one strategy".into()));
        }
        Ok(Scenario {
            name: f.name,
            description: f.description,
            robot,
            limits: f.limits,
            candidates: f.candidates,
            criterion: f.criterion,
            strategies,
            source,
            quick: f.quick,
            timing,
            smoothing: f.smoothing,
            file: file.to_path_buf(),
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
    /// let all = ikpath::report::scenario::Scenario::load_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/experiments")).unwrap();
    /// assert!(all.len() >= 34);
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
}
