//! Shards of a suite and their merge, for batch schedulers (one Slurm array task per shard) and
//! clusters: `ikpath run SCENARIO --shard K/N --out DIR` runs part `K` of `N` of the suite's seed
//! range ([`super::seeds::SuiteSpec::range`]) into a report folder that also holds the part's
//! results in full ([`PART_FILE`], a [`SuitePart`]); `ikpath merge DIR... --out DIR` checks that the
//! parts make one suite, every shard once, and writes the report one run of the whole suite
//! writes, byte for byte apart from `timings.*` and the manifest.
//!
//! A part carries the scenario file's text, so the merge (and a Dask worker, `ikpath.suite`) needs
//! nothing else; floats are written in their shortest round-trip form and read back bit for bit.

use std::path::{Path as FsPath, PathBuf};
use std::time::Instant;

use serde::{Deserialize, Serialize};

use super::reproduce::{apply_tool_axis, check_inputs, check_out, environment, scenario_inputs, ReproduceSettings};
use super::run::{Outcome, PlanTimes, RunSettings, ScenarioResult, SuiteEntry, SuiteResult};
use super::scenario::Scenario;
use super::seeds::{run_range, SuiteSpec};
use super::write::write_report;
use crate::error::{Error, Result};
use crate::survey::Shard;
use crate::tool_axis::ToolAxis;

/// The file of a shard folder that holds its part of the suite.
pub const PART_FILE: &str = "suite-part.json";

/// The `format` of a part file.
pub const PART_FORMAT: &str = "ikpath suite part 1";

/// The command name in the manifest of a merged folder.
const MERGE: &str = "merge";

/// Part `shard` of a suite: which suite (the scenario file's text), which paths, and their results
/// in full.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SuitePart {
    /// [`PART_FORMAT`].
    pub format: String,
    /// The version of ikpath that ran it.
    pub version: String,
    /// The suite (the scenario's name).
    pub scenario: String,
    /// The scenario file as given (it anchors the scenario's relative paths).
    pub file: String,
    /// The scenario file's text.
    pub text: String,
    /// A free tool axis replacing the scenario's (`--tool-axis-free`).
    pub tool_axis: Option<ToolAxis>,
    /// The suite cut to its `quick_count` (`--quick`).
    pub quick: bool,
    /// Which part: `K/N`.
    pub shard: Shard,
    /// Paths of the whole suite.
    pub paths: usize,
    /// The part's first path (0-based path number; its seed is the suite's seed plus this).
    pub first: usize,
    /// Per path of the part, in seed order, its result.
    pub entries: Vec<SuiteEntry>,
    /// Per path, what its plans took (timings only).
    pub times: Vec<Vec<PlanTimes>>,
    /// Wall time of the part, seconds (timings only; a merge sums its parts').
    pub time_s: f64,
}

/// How to run a part: the flags of `ikpath run` that change results.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PartSettings {
    /// The shard, `K/N` (`1/1` is the whole suite).
    pub shard: Shard,
    /// Cut the suite to its `quick_count`.
    pub quick: bool,
    /// A free tool axis replacing the scenario's.
    pub tool_axis: Option<ToolAxis>,
}

impl Default for PartSettings {
    fn default() -> Self {
        PartSettings {
            shard: Shard::WHOLE,
            quick: false,
            tool_axis: None,
        }
    }
}

/// Parses a part's scenario and applies its tool axis.
fn scenario_of(text: &str, file: &str, tool_axis: Option<ToolAxis>) -> Result<Scenario> {
    let mut s = Scenario::from_toml_str(text, FsPath::new(file))?;
    if let Some(t) = tool_axis {
        apply_tool_axis(&mut s, t)?;
    }
    Ok(s)
}

fn not_a_suite(s: &Scenario) -> Error {
    Error::InputFile {
        path: s.file.display().to_string(),
        message: format!(
            "scenario {} has one path, not a suite: shards and the results database need a [path] random or random_availability seed range",
            s.name
        ),
    }
}

/// Runs part `settings.shard` of the suite of the scenario `text` (read from `file`), on the
/// current rayon pool.
///
/// # Errors
/// The scenario's errors (naming `file`); [`Error::InputFile`] for a scenario of one path;
/// [`Error::InvalidSetting`] (field `--shard`) for a shard the suite cannot have
/// ([`SuiteSpec::range`]); a path's error ([`super::run::suite_path`]).
///
/// # Complexity
/// One [`super::run::suite_path`] per path of the part.
///
/// # Example
/// ```
/// use ikpath::report::{merge, PartSettings, run_part};
/// use ikpath::survey::Shard;
/// let text = "name = \"s\"\nlimits = \"survey\"\n[path]\nrandom_availability = { seed = 1, count = 5, points = 30 }\n";
/// let part = |k| run_part(text, "s.toml", &PartSettings { shard: Shard { index: k, count: 2 }, ..Default::default() }).unwrap();
/// let whole = run_part(text, "s.toml", &PartSettings::default()).unwrap();
/// let merged = merge(&[("b".into(), part(2)), ("a".into(), part(1))]).unwrap();
/// assert_eq!(merged.entries, whole.entries);
/// ```
pub fn run_part(text: &str, file: &str, settings: &PartSettings) -> Result<SuitePart> {
    let scenario = scenario_of(text, file, settings.tool_axis)?;
    let spec = SuiteSpec::of(&scenario, settings.quick).ok_or_else(|| not_a_suite(&scenario))?;
    let range = spec.range(settings.shard)?;
    let run = RunSettings {
        quick: settings.quick,
        ..RunSettings::default()
    };
    let first = range.start;
    let r = run_range(&scenario, &run, &spec, range)?;
    Ok(SuitePart {
        format: PART_FORMAT.into(),
        version: env!("CARGO_PKG_VERSION").into(),
        scenario: scenario.name,
        file: file.into(),
        text: text.into(),
        tool_axis: settings.tool_axis,
        quick: settings.quick,
        shard: settings.shard,
        paths: spec.count,
        first,
        entries: r.entries,
        times: r.times,
        time_s: r.time_s,
    })
}

impl SuitePart {
    /// The part's scenario, parsed from its text.
    ///
    /// # Errors
    /// The scenario's errors (a robot file it names that is gone, for example).
    pub fn scenario(&self) -> Result<Scenario> {
        scenario_of(&self.text, &self.file, self.tool_axis)
    }

    /// The part as the result of its scenario: the report of it is the report of a run of these
    /// paths.
    ///
    /// # Errors
    /// As [`SuitePart::scenario`].
    pub fn into_result(self) -> Result<ScenarioResult> {
        let scenario = self.scenario()?;
        Ok(ScenarioResult {
            scenario,
            outcome: Outcome::Suite(SuiteResult {
                entries: self.entries,
                times: self.times,
                time_s: self.time_s,
            }),
            time_s: self.time_s,
        })
    }

    /// The part file's text (JSON).
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] if a number cannot be written (a non-finite float).
    pub fn to_json(&self) -> Result<String> {
        super::text::json(self)
    }

    /// Reads a part file's text, `origin` naming it in errors, and checks that it is consistent:
    /// its format and scenario, its shard of the suite, one entry per path of the shard with the
    /// path's seed, every entry with the scenario's strategies in order.
    ///
    /// # Errors
    /// [`Error::InputFile`] naming `origin` and the field at fault.
    ///
    /// # Example
    /// ```
    /// use ikpath::report::{PartSettings, run_part, SuitePart};
    /// let text = "name = \"s\"\nlimits = \"survey\"\n[path]\nrandom_availability = { seed = 1, count = 2, points = 30 }\n";
    /// let part = run_part(text, "s.toml", &PartSettings::default()).unwrap();
    /// assert_eq!(SuitePart::from_json(&part.to_json().unwrap(), "p.json").unwrap(), part);
    /// let e = SuitePart::from_json(&part.to_json().unwrap().replace("\"seed\": 2", "\"seed\": 7"), "p.json").unwrap_err();
    /// assert!(e.to_string().starts_with("p.json: entries[1].seed = 7"), "{e}");
    /// ```
    pub fn from_json(text: &str, origin: &str) -> Result<SuitePart> {
        let bad = |message: String| Error::InputFile {
            path: origin.to_string(),
            message,
        };
        let part: SuitePart = serde_json::from_str(crate::fsio::strip_bom(text))
            .map_err(|e| bad(format!("line {} column {}: {e}", e.line(), e.column())))?;
        if part.format != PART_FORMAT {
            return Err(bad(format!(
                "format = '{}': not a suite part of this ikpath (expected '{PART_FORMAT}')",
                part.format
            )));
        }
        let scenario = part
            .scenario()
            .map_err(|e| bad(format!("text: the scenario does not load: {e}")))?;
        if scenario.name != part.scenario {
            return Err(bad(format!(
                "scenario = '{}' but its text names '{}'",
                part.scenario, scenario.name
            )));
        }
        let spec = SuiteSpec::of(&scenario, part.quick)
            .ok_or_else(|| bad(format!("text: scenario {} has one path, not a suite", scenario.name)))?;
        if spec.count != part.paths {
            return Err(bad(format!(
                "paths = {} but the scenario's suite has {}",
                part.paths, spec.count
            )));
        }
        let range = spec
            .range(part.shard)
            .map_err(|e| bad(format!("shard = {}: {e}", part.shard)))?;
        if part.first != range.start || part.entries.len() != range.len() {
            return Err(bad(format!(
                "shard {} holds paths {}..{} ({} entries from path {}), expected paths {}..{}",
                part.shard,
                part.first,
                part.first + part.entries.len(),
                part.entries.len(),
                part.first,
                range.start,
                range.end
            )));
        }
        if part.times.len() != part.entries.len() {
            return Err(bad(format!(
                "times has {} paths, entries {}",
                part.times.len(),
                part.entries.len()
            )));
        }
        for (i, e) in part.entries.iter().enumerate() {
            let seed = spec.seed_of(range.start + i);
            if e.seed != seed {
                return Err(bad(format!(
                    "entries[{i}].seed = {} but path {} of the suite has seed {seed}",
                    e.seed,
                    range.start + i
                )));
            }
            let kinds: Vec<_> = e.metrics.iter().map(|(k, _)| *k).collect();
            if kinds != scenario.strategies || e.executed.len() != kinds.len() {
                return Err(bad(format!(
                    "entries[{i}]: its plans are not the scenario's strategies ({})",
                    scenario
                        .strategies
                        .iter()
                        .map(|k| k.name())
                        .collect::<Vec<_>>()
                        .join(", ")
                )));
            }
        }
        Ok(part)
    }
}

/// Merges the parts of one suite, each given with its name (a folder or file) for the errors, into
/// the whole suite (`1/1`), in seed order.
///
/// # Errors
/// [`Error::InputFile`] naming the part at fault: nothing to merge; parts of different ikpath
/// versions (or not of this one), of different scenarios (by name, or the same name with another
/// text), of different `--quick`, `--tool-axis-free` or shard counts; a shard given twice; a shard
/// missing.
///
/// # Complexity
/// `O(paths)`.
///
/// # Example
/// See [`run_part`].
pub fn merge(parts: &[(String, SuitePart)]) -> Result<SuitePart> {
    let bad = |name: &str, message: String| Error::InputFile {
        path: name.to_string(),
        message,
    };
    let Some((first_name, first)) = parts.first() else {
        return Err(Error::invalid_setting(
            "merge",
            "[]",
            "nothing to merge: give the shard folders",
        ));
    };
    let ours = env!("CARGO_PKG_VERSION");
    let mut seen: Vec<Option<&str>> = Vec::new();
    for (name, p) in parts {
        // a part made by `run_part` or read by `SuitePart::from_json` is a shard its suite can have
        if p.shard.validate().is_err() || p.shard.count > p.paths as u64 || p.paths as u64 > crate::tol::MAX_SUITE_COUNT
        {
            return Err(bad(
                name,
                format!(
                    "shard {} of a suite of {} paths: not a shard it can have",
                    p.shard, p.paths
                ),
            ));
        }
        if p.version != ours {
            return Err(bad(
                name,
                format!(
                    "written by ikpath {}, this is ikpath {ours}: run the shard again with this version",
                    p.version
                ),
            ));
        }
        if p.scenario != first.scenario {
            return Err(bad(
                name,
                format!(
                    "holds scenario {}, {first_name} holds {}: the parts come from different suites",
                    p.scenario, first.scenario
                ),
            ));
        }
        if p.text != first.text {
            return Err(bad(
                name,
                format!(
                    "scenario {}: its file's text differs from {first_name}'s (the file changed between the shards)",
                    p.scenario
                ),
            ));
        }
        if p.file != first.file {
            return Err(bad(
                name,
                format!("scenario file {} differs from {first_name}'s {}", p.file, first.file),
            ));
        }
        if (p.quick, p.tool_axis) != (first.quick, first.tool_axis) {
            return Err(bad(
                name,
                format!(
                    "--quick {} / --tool-axis-free {:?} differ from {first_name}'s ({} / {:?})",
                    p.quick, p.tool_axis, first.quick, first.tool_axis
                ),
            ));
        }
        if p.paths != first.paths {
            return Err(bad(
                name,
                format!(
                    "holds a suite of {} paths, {first_name} one of {}",
                    p.paths, first.paths
                ),
            ));
        }
        if p.shard.count != first.shard.count {
            return Err(bad(
                name,
                format!(
                    "is shard {}, {first_name} shard {}: the parts of one merge share N",
                    p.shard, first.shard
                ),
            ));
        }
        seen.resize(first.shard.count as usize, None);
        let slot = seen
            .get_mut(p.shard.index as usize - 1)
            .ok_or_else(|| bad(name, format!("shard {} is outside 1..={}", p.shard, p.shard.count)))?;
        if let Some(other) = slot {
            return Err(bad(name, format!("shard {} is given twice (also by {other})", p.shard)));
        }
        *slot = Some(name);
    }
    let missing: Vec<String> = seen
        .iter()
        .enumerate()
        .filter(|(_, s)| s.is_none())
        .map(|(k, _)| format!("{}/{}", k + 1, first.shard.count))
        .collect();
    if !missing.is_empty() {
        return Err(bad(
            first_name,
            format!(
                "suite {}: shard{} {} missing ({} of {} given)",
                first.scenario,
                if missing.len() == 1 { "" } else { "s" },
                missing.join(", "),
                parts.len(),
                first.shard.count
            ),
        ));
    }
    let mut ordered: Vec<&SuitePart> = parts.iter().map(|(_, p)| p).collect();
    ordered.sort_by_key(|p| p.shard.index);
    Ok(SuitePart {
        format: PART_FORMAT.into(),
        version: first.version.clone(),
        scenario: first.scenario.clone(),
        file: first.file.clone(),
        text: first.text.clone(),
        tool_axis: first.tool_axis,
        quick: first.quick,
        shard: Shard::WHOLE,
        paths: first.paths,
        first: 0,
        entries: ordered.iter().flat_map(|p| p.entries.iter().cloned()).collect(),
        times: ordered.iter().flat_map(|p| p.times.iter().cloned()).collect(),
        time_s: ordered.iter().map(|p| p.time_s).sum(),
    })
}

/// Writes the report of `result` into the folder `out` (swapped in whole, marked as `command`'s),
/// with `part`'s file beside it where given; appends to `settings.db`.
fn write_folder(
    command: &str,
    result: ScenarioResult,
    part: Option<String>,
    shard: Option<Shard>,
    setup: String,
    settings: &ReproduceSettings,
    start: Instant,
) -> Result<Vec<PathBuf>> {
    let env = environment(settings.commit.clone(), start);
    let out = &settings.out;
    let robot = result.scenario.robot.clone();
    let results = [result];
    let files = crate::fsio::replace_dir(out, command, "--out", |dir| {
        let mut files = write_report(dir, &robot, None, &results, &env, settings.quick)?;
        if let Some(text) = &part {
            let p = dir.join(PART_FILE);
            crate::fsio::write_file_unsynced(&p, text.as_bytes())?;
            files.push(p);
        }
        Ok(files
            .iter()
            .map(|f| out.join(f.strip_prefix(dir).unwrap_or(f)))
            .collect::<Vec<_>>())
    })?;
    if let Some(db) = &settings.db {
        let e = super::db::Experiment {
            result: &results[0],
            setup,
            shard,
            quick: settings.quick,
        };
        super::db::append(db, &[e], &env)?;
    }
    Ok(files)
}

fn check_db(
    settings: &ReproduceSettings,
    scenario: &str,
    spec: &SuiteSpec,
    range: std::ops::Range<usize>,
) -> Result<()> {
    match &settings.db {
        Some(db) if !range.is_empty() => super::db::check(
            db,
            &settings.out,
            &[(
                scenario.to_string(),
                spec.seed_of(range.start),
                spec.seed_of(range.end - 1),
            )],
        ),
        _ => Ok(()),
    }
}

/// `ikpath run FILE --shard K/N`: part `K/N` of the suite of the scenario `file` into the report
/// folder `settings.out` (swapped in whole as in [`super::reproduce::run_file`], marked as `run`'s),
/// the report of the part's paths with [`PART_FILE`] beside it; its rows appended to
/// `settings.db`.
///
/// # Errors
/// As [`super::reproduce::run_file`] and [`run_part`]; the database's ([`super::db::check`], checked
/// before anything runs).
pub fn run_shard(file: &FsPath, settings: &ReproduceSettings, shard: Shard) -> Result<Vec<PathBuf>> {
    let start = Instant::now();
    check_inputs(&settings.out, &[file.to_path_buf()])?;
    check_out(&settings.out, "run")?;
    let text = crate::builtin::read_to_string(file)?;
    let origin = file.display().to_string();
    let scenario = scenario_of(&text, &origin, settings.tool_axis)?;
    check_inputs(&settings.out, &scenario_inputs(&scenario))?;
    let spec = SuiteSpec::of(&scenario, settings.quick).ok_or_else(|| not_a_suite(&scenario))?;
    check_db(settings, &scenario.name, &spec, spec.range(shard)?)?;
    let part = run_part(
        &text,
        &origin,
        &PartSettings {
            shard,
            quick: settings.quick,
            tool_axis: settings.tool_axis,
        },
    )?;
    let json = part.to_json()?;
    let result = part.into_result()?;
    write_folder("run", result, Some(json), Some(shard), text, settings, start)
}

/// `ikpath merge DIR... --out DIR`: the shard folders `dirs` (each with its [`PART_FILE`]) merged
/// ([`merge`]) into the report one run of the whole suite writes (`settings.out`, swapped in whole,
/// marked as `merge`'s), its rows appended to `settings.db`.
///
/// # Errors
/// [`Error::InputFile`] naming a folder without a part file, a part file that does not read
/// ([`SuitePart::from_json`]), or parts that do not merge ([`merge`]); the output folder's and the
/// database's refusals, as for `run`.
///
/// # Example
/// See [`run_shard`].
pub fn merge_dirs(dirs: &[PathBuf], settings: &ReproduceSettings) -> Result<Vec<PathBuf>> {
    let start = Instant::now();
    let files: Vec<PathBuf> = dirs.iter().map(|d| d.join(PART_FILE)).collect();
    check_inputs(&settings.out, &files)?;
    check_out(&settings.out, MERGE)?;
    let mut parts = Vec::with_capacity(dirs.len());
    for (dir, file) in dirs.iter().zip(&files) {
        if !file.is_file() {
            return Err(Error::InputFile {
                path: dir.display().to_string(),
                message: format!("no {PART_FILE}: not a folder of `ikpath run --shard K/N`"),
            });
        }
        let origin = file.display().to_string();
        let part = SuitePart::from_json(&crate::fsio::read_text(file)?, &origin)?;
        parts.push((dir.display().to_string(), part));
    }
    let whole = merge(&parts)?;
    drop(parts);
    // the merged report is the one a run with the shards' own --quick writes
    let settings = &ReproduceSettings {
        quick: whole.quick,
        ..settings.clone()
    };
    let scenario = whole.scenario()?;
    check_inputs(&settings.out, &scenario_inputs(&scenario))?;
    let spec = SuiteSpec::of(&scenario, whole.quick).ok_or_else(|| not_a_suite(&scenario))?;
    check_db(settings, &scenario.name, &spec, 0..spec.count)?;
    let setup = whole.text.clone();
    let result = whole.into_result()?;
    write_folder(MERGE, result, None, None, setup, settings, start)
}

#[cfg(test)]
mod doc_examples {
    #[allow(unused_imports)]
    use super::*;

    #[test]
    fn run_shard_502() {
        use crate::report::ReproduceSettings;
        let dir = std::env::temp_dir().join(format!("ikpath-doc-shards-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("s.toml");
        std::fs::write(
            &file,
            "name = \"s\"\nlimits = \"survey\"\n[path]\nrandom_availability = { seed = 1, count = 4, points = 30 }\n",
        )
        .unwrap();
        let shard = |k: u64| {
            let out = dir.join(format!("shard{k}"));
            run_shard(
                &file,
                &ReproduceSettings {
                    out: out.clone(),
                    survey: false,
                    ..Default::default()
                },
                format!("{k}/2").parse().unwrap(),
            )
            .unwrap();
            out
        };
        let parts = [shard(1), shard(2)];
        assert!(parts[0].join(PART_FILE).is_file());
        let merged = ReproduceSettings {
            out: dir.join("merged"),
            survey: false,
            ..Default::default()
        };
        merge_dirs(&parts, &merged).unwrap();
        assert!(std::fs::read_to_string(dir.join("merged/REPORT.md"))
            .unwrap()
            .contains("4 instances"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
