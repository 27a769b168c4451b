//! A suite as data: a suite scenario (a `random` or `random_availability` path source) numbers its
//! paths `0..count`, path `k` with seed `seed + k`; a part of the suite is a contiguous range of
//! them. Every path's result depends on the scenario and its seed alone ([`super::run::suite_path`]),
//! so the parts of any partition, run anywhere and put back in seed order, give the whole suite's
//! result bit for bit.

use std::ops::Range;

use super::run::{run_paths, RunSettings, SuiteResult};
use super::scenario::{PathSource, Scenario};
use crate::error::{Error, Result};
use crate::survey::Shard;

/// The seed range of a suite scenario.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SuiteSpec {
    /// Seed of path 0.
    pub seed: u64,
    /// Number of paths (the `quick_count` under `--quick`).
    pub count: usize,
    /// Points per path.
    pub points: usize,
    /// Random availability tables (labels only) rather than random paths.
    pub tables: bool,
}

impl SuiteSpec {
    /// The suite of `scenario` (its `quick_count` paths under `quick`); `None` for a scenario of
    /// one path.
    ///
    /// # Example
    /// ```
    /// use ikpath::report::{Scenario, SuiteSpec};
    /// let s = Scenario::from_toml_str("name = \"s\"\n[path]\nrandom = { seed = 10, count = 8, quick_count = 2, points = 50 }\n", "s.toml".as_ref()).unwrap();
    /// let spec = SuiteSpec::of(&s, false).unwrap();
    /// assert_eq!((spec.seed, spec.count, spec.points), (10, 8, 50));
    /// assert_eq!(SuiteSpec::of(&s, true).unwrap().count, 2);
    /// ```
    pub fn of(scenario: &Scenario, quick: bool) -> Option<SuiteSpec> {
        let (seed, count, quick_count, points, tables) = match scenario.source {
            PathSource::Random {
                seed,
                count,
                quick_count,
                points,
            } => (seed, count, quick_count, points, false),
            PathSource::RandomAvailability {
                seed,
                count,
                quick_count,
                points,
            } => (seed, count, quick_count, points, true),
            _ => return None,
        };
        Some(SuiteSpec {
            seed,
            count: if quick { quick_count } else { count },
            points,
            tables,
        })
    }

    /// The seed of path `k` (0-based): `seed + k`, wrapping at `2^64`.
    ///
    /// # Example
    /// ```
    /// let spec = ikpath::report::SuiteSpec { seed: u64::MAX, count: 2, points: 10, tables: true };
    /// assert_eq!(spec.seed_of(1), 0);
    /// ```
    pub fn seed_of(&self, k: usize) -> u64 {
        self.seed.wrapping_add(k as u64)
    }

    /// The paths of shard `K/N` (0-based path numbers): `floor((K-1) n / N) .. floor(K n / N)` of the
    /// suite's `n` paths, contiguous, the shards of one `N` covering every path once, their lengths
    /// differing by at most one.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming `--shard` for `K` outside `1..=N`, or `N` above the number of
    /// paths (a shard would be empty).
    ///
    /// # Example
    /// ```
    /// use ikpath::{report::SuiteSpec, survey::Shard};
    /// let spec = SuiteSpec { seed: 0, count: 10, points: 10, tables: true };
    /// let parts: Vec<_> = (1..=4).map(|k| spec.range(Shard { index: k, count: 4 }).unwrap()).collect();
    /// assert_eq!(parts, vec![0..2, 2..5, 5..7, 7..10]);
    /// assert!(spec.range(Shard { index: 1, count: 11 }).is_err());
    /// ```
    pub fn range(&self, shard: Shard) -> Result<Range<usize>> {
        shard
            .validate()
            .map_err(|_| Error::invalid_setting("--shard", shard, "expected K/N with 1 <= K <= N"))?;
        if shard.count > self.count as u64 {
            return Err(Error::invalid_setting(
                "--shard",
                shard,
                format!("the suite has {} paths, so at most {} shards", self.count, self.count),
            ));
        }
        let n = self.count as u128;
        let at = |k: u64| ((k as u128 * n) / shard.count as u128) as usize;
        Ok(at(shard.index - 1)..at(shard.index))
    }
}

/// The paths `range` (0-based path numbers) of the suite of `scenario`, in parallel on the current
/// rayon pool, in seed order: the part of the suite's result they make.
///
/// # Errors
/// As [`super::run::suite_path`]; [`Error::InvalidSetting`] (field `range`) for a range outside the suite.
///
/// # Complexity
/// One [`super::run::suite_path`] per path of the range.
///
/// # Example
/// ```
/// use ikpath::report::{run_range, RunSettings, Scenario, SuiteSpec};
/// let s = Scenario::from_toml_str("name = \"s\"\nlimits = \"survey\"\n[path]\nrandom_availability = { seed = 3, count = 6, points = 30 }\n", "s.toml".as_ref()).unwrap();
/// let spec = SuiteSpec::of(&s, false).unwrap();
/// let whole = run_range(&s, &RunSettings::default(), &spec, 0..6).unwrap();
/// let (a, b) = (run_range(&s, &RunSettings::default(), &spec, 0..2).unwrap(), run_range(&s, &RunSettings::default(), &spec, 2..6).unwrap());
/// assert_eq!([a.entries, b.entries].concat(), whole.entries);
/// ```
pub fn run_range(
    scenario: &Scenario,
    settings: &RunSettings,
    spec: &SuiteSpec,
    range: Range<usize>,
) -> Result<SuiteResult> {
    if range.start > range.end || range.end > spec.count {
        return Err(Error::invalid_setting(
            "range",
            format!("{}..{}", range.start, range.end),
            format!("the suite has paths 0..{}", spec.count),
        ));
    }
    run_paths(scenario, settings, spec.seed, range, spec.points, spec.tables)
}

/// The scenario `ikpath run` means by `arg`, as its file (as given, or the built-in file's
/// virtual path) and text: the file if it exists, else the built-in scenario of that name, bare
/// (`random-survey-c8`, `random-survey-c8.toml`) or as its repository path
/// (`experiments/random-survey-c8.toml`).
///
/// # Errors
/// [`Error::InputFile`] naming `arg` when it is neither; the file's read errors.
///
/// # Example
/// ```
/// let (file, text) = ikpath::report::scenario_text("random-tables-c8".as_ref()).unwrap();
/// assert!(file.ends_with("experiments/random-tables-c8.toml") && text.contains("name = \"random-tables-c8\""));
/// assert!(ikpath::report::scenario_text("no-such-suite".as_ref()).is_err());
/// ```
pub fn scenario_text(arg: &std::path::Path) -> Result<(std::path::PathBuf, String)> {
    if arg.is_file() {
        return Ok((arg.to_path_buf(), crate::builtin::read_to_string(arg)?));
    }
    let text = arg.to_string_lossy();
    let bare = text.strip_prefix("experiments/").unwrap_or(&text);
    let name = bare.strip_suffix(".toml").unwrap_or(bare);
    if !name.contains(['/', '\\']) {
        if let Some(f) = crate::builtin::EXPERIMENTS
            .iter()
            .find(|f| f.file_name().strip_suffix(".toml") == Some(name))
        {
            return Ok((f.virtual_path(), f.text.to_string()));
        }
    }
    Err(Error::InputFile {
        path: arg.display().to_string(),
        message: "no such scenario file, and no built-in scenario of that name (`ikpath run --list` lists them)".into(),
    })
}
