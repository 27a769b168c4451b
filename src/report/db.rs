//! The results database: every suite run (or shard, or merge) appends its rows
//! ([`super::rows::SuiteRow`]) to one SQLite file (`--db FILE.sqlite`), in the shape of OMPL's
//! benchmark database (tables `experiments`, `plannerConfigs`, `runs`, `enums`, `progress`), so
//! that tools reading OMPL's databases (Planner Arena) read ikpath's: an experiment is a suite run
//! over a seed range, a planner configuration is a plan (a strategy, or the time plan) with its
//! criterion, a run is one plan of one path. The schema is [`SCHEMA`]; the query that gives the
//! report's suite totals is [`TOTALS_QUERY`] (both in docs/conventions.md).
//!
//! Appending is one transaction: after an interrupt or a full disk the database holds every row of
//! the run or none. A run whose seeds the database already holds for the same suite is refused
//! before anything is computed, so appending the shards of a suite gives the rows of one run, and
//! nothing is counted twice.
//!
//! SQLite comes compiled in (rusqlite's `bundled` feature, the crate feature `db`); without that
//! feature `--db` is refused with a message saying so.

use std::path::Path;

use super::rows::{RowTotals, SuiteRow};
use super::run::ScenarioResult;
use super::write::Environment;
use crate::error::{Error, Result};
use crate::survey::Shard;

/// The schema (SQLite): OMPL's tables with their own columns first, then ikpath's.
pub const SCHEMA: &str = "\
CREATE TABLE IF NOT EXISTS ikpath_schema (version INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS experiments (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    name VARCHAR(512),        -- the suite (scenario name)
    totaltime REAL,           -- wall time of the run, s
    timelimit REAL,           -- 0: no limit
    memorylimit REAL,         -- 0: no limit
    runcount INTEGER,         -- paths run
    version VARCHAR(128),     -- 'ikpath X.Y.Z'
    hostname VARCHAR(1024),
    cpuinfo TEXT,             -- 'N CPUs, os arch'
    date DATETIME,            -- UTC, 'YYYY-MM-DD HH:MM:SS'
    seed INTEGER,             -- the first path's seed
    setup TEXT,               -- the scenario file's text
    scenario_file TEXT,       -- the scenario file as given
    seed_first INTEGER,       -- seed range of the run, inclusive
    seed_last INTEGER,
    shard TEXT,               -- 'K/N' for ikpath run --shard, else NULL
    quick BOOLEAN,            -- the suite cut to its quick_count
    robot TEXT,
    limits TEXT,
    candidates INTEGER,
    criterion TEXT,
    executed BOOLEAN          -- the scenario executes its plans ([smoothing] enabled)
);
CREATE TABLE IF NOT EXISTS plannerConfigs (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    name VARCHAR(512) NOT NULL,  -- the plan: a strategy, or 'exact (time)'
    settings TEXT                -- '{\"criterion\": ...}'
);
CREATE TABLE IF NOT EXISTS enums (
    name VARCHAR(512), value INTEGER, description TEXT,
    PRIMARY KEY (name, value)
);
CREATE TABLE IF NOT EXISTS runs (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    experimentid INTEGER,
    plannerid INTEGER,
    time REAL,                   -- planning wall time, s (a timing)
    solved BOOLEAN,              -- every point covered (NULL: no plan)
    seed INTEGER,                -- the path's seed
    robot TEXT,
    strategy TEXT,
    criterion TEXT,
    points INTEGER,
    uncoverable INTEGER,         -- points with no candidate
    planned BOOLEAN,
    error TEXT,                  -- why it could not plan
    uncovered INTEGER,
    label_switches INTEGER,
    jumps INTEGER,
    reconfigurations INTEGER,
    primary_count INTEGER,
    joint_travel REAL,           -- rad
    model_seconds REAL,
    executed_seconds REAL,
    verified BOOLEAN,            -- the executed trajectory verified on every sample
    execution_time REAL,         -- executing wall time, s (a timing)
    FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE,
    FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE
);
CREATE TABLE IF NOT EXISTS progress (
    runid INTEGER, time REAL,
    PRIMARY KEY (runid, time),
    FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE
);
";

/// The schema's version, kept in `ikpath_schema`.
pub const SCHEMA_VERSION: i64 = 1;

/// Per suite and plan, the totals of the report's rows section ([`super::rows::totals`]):
/// `paths`, `planned`, `uncovered`, `label_switches`, `reconfigurations` and `joint_travel` (NULL
/// when a planned path has none), `executed`, `executed_seconds`, `verified`.
pub const TOTALS_QUERY: &str = "\
SELECT e.name AS suite, r.strategy,
       COUNT(*) AS paths,
       SUM(r.planned) AS planned,
       COALESCE(SUM(CASE WHEN r.planned THEN r.uncovered END), 0) AS uncovered,
       COALESCE(SUM(CASE WHEN r.planned THEN r.label_switches END), 0) AS label_switches,
       CASE WHEN COUNT(CASE WHEN r.planned THEN r.reconfigurations END) = SUM(r.planned)
            THEN COALESCE(SUM(CASE WHEN r.planned THEN r.reconfigurations END), 0) END AS reconfigurations,
       CASE WHEN COUNT(CASE WHEN r.planned THEN r.joint_travel END) = SUM(r.planned)
            THEN COALESCE(SUM(CASE WHEN r.planned THEN r.joint_travel END), 0.0) END AS joint_travel,
       COUNT(r.executed_seconds) AS executed,
       COALESCE(SUM(r.executed_seconds), 0.0) AS executed_seconds,
       COALESCE(SUM(r.verified), 0) AS verified
FROM runs r JOIN experiments e ON r.experimentid = e.id
GROUP BY e.name, r.strategy
ORDER BY e.name, MIN(r.id)";

/// One run (of a whole suite, a shard or a merge) to append.
#[derive(Debug)]
pub struct Experiment<'a> {
    /// The suite's result (a single-path scenario adds no rows and is skipped).
    pub result: &'a ScenarioResult,
    /// The scenario file's text.
    pub setup: String,
    /// The shard it is, for `ikpath run --shard`.
    pub shard: Option<Shard>,
    /// Whether the suite was cut to its `quick_count`.
    pub quick: bool,
}

/// `--db` inside the output folder would be deleted with the folder on the next run.
fn check_outside(db: &Path, out: &Path) -> Result<()> {
    let abs = |p: &Path| std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf());
    let (d, o) = (abs(db), abs(out));
    let canon = |p: &Path| std::fs::canonicalize(p).ok();
    let inside = d.starts_with(&o)
        || match (d.parent().and_then(canon), canon(&o)) {
            (Some(dp), Some(oc)) => dp.starts_with(oc),
            _ => false,
        };
    if inside {
        return Err(Error::invalid_setting(
            "--db",
            db.display(),
            format!(
                "is inside the output folder {}, which every run replaces; put the database elsewhere",
                out.display()
            ),
        ));
    }
    Ok(())
}

fn seed_i64(db: &Path, seed: u64) -> Result<i64> {
    i64::try_from(seed).map_err(|_| {
        Error::invalid_setting(
            "--db",
            db.display(),
            format!("seed {seed} exceeds SQLite's INTEGER range (at most 2^63 - 1)"),
        )
    })
}

/// Refuses, before anything is computed, a database that the runs `planned` (suite name, first
/// and last seed) cannot be appended to: inside the output folder `out`, not an ikpath results
/// database, or holding some of their seeds already.
///
/// # Errors
/// [`Error::InvalidSetting`] naming `--db`; [`Error::InputFile`] naming the file for a file that is
/// not an SQLite database or not ikpath's.
///
/// # Example
/// ```
/// let dir = std::env::temp_dir().join(format!("ikpath-doc-dbcheck-{}", std::process::id()));
/// let db = dir.join("results.sqlite");
/// // a database in the folder a run replaces is refused
/// assert!(ikpath::report::db::check(&db, &dir, &[]).is_err());
/// // a new database is fine
/// assert!(ikpath::report::db::check(&db, &dir.join("report"), &[("s".into(), 1, 9)]).is_ok());
/// ```
pub fn check(db: &Path, out: &Path, planned: &[(String, u64, u64)]) -> Result<()> {
    check_outside(db, out)?;
    for (_, first, last) in planned {
        seed_i64(db, *first)?;
        seed_i64(db, *last)?;
        if last < first {
            return Err(Error::invalid_setting(
                "--db",
                db.display(),
                format!("the seeds {first}..{last} wrap past 2^64"),
            ));
        }
    }
    imp::check(db, planned)
}

/// Appends the rows of `experiments` to the database `db` (created with [`SCHEMA`] when absent),
/// in one transaction; returns the number of rows (runs) written.
///
/// # Errors
/// As [`check`] (checked again inside the transaction); [`Error::InputFile`] naming the file when
/// SQLite fails (a full disk, a locked or read-only file).
///
/// # Example
/// ```
/// use ikpath::report::{db, rows, run_scenario, Environment, Scenario};
/// let s = Scenario::from_toml_str("name = \"s\"\nlimits = \"survey\"\n[path]\nrandom_availability = { seed = 1, count = 3, points = 30 }\n", "s.toml".as_ref()).unwrap();
/// let r = run_scenario(&s, &Default::default()).unwrap();
/// let file = std::env::temp_dir().join(format!("ikpath-doc-db-{}.sqlite", std::process::id()));
/// let env = Environment { version: "0".into(), commit: None, cpus: 1, os: "doc".into(), total_s: 0.0 };
/// let e = db::Experiment { result: &r, setup: String::new(), shard: None, quick: false };
/// assert_eq!(db::append(&file, &[e], &env).unwrap(), 3 * 4);
/// let back = db::read_rows(&file).unwrap();
/// assert!(back.iter().zip(rows(&r)).all(|(a, b)| a.same_result(&b)));
/// // the same seeds again are refused
/// let e = db::Experiment { result: &r, setup: String::new(), shard: None, quick: false };
/// assert!(db::append(&file, &[e], &env).is_err());
/// # std::fs::remove_file(&file).unwrap();
/// ```
pub fn append(db: &Path, experiments: &[Experiment<'_>], env: &Environment) -> Result<usize> {
    imp::append(db, experiments, env)
}

/// Every row of the database, suite by suite, in seed order (the plans of a path in the order they
/// were written), with its timings.
///
/// # Errors
/// [`Error::InputFile`] naming the file when it cannot be read as an ikpath results database.
///
/// # Example
/// See [`append`].
pub fn read_rows(db: &Path) -> Result<Vec<SuiteRow>> {
    imp::read_rows(db)
}

/// The result of [`TOTALS_QUERY`] over the database.
///
/// # Errors
/// As [`read_rows`].
///
/// # Example
/// ```
/// use ikpath::report::{db, rows, run_scenario, Environment, Scenario};
/// let s = Scenario::from_toml_str("name = \"s\"\nlimits = \"survey\"\n[path]\nrandom_availability = { seed = 1, count = 3, points = 30 }\n", "s.toml".as_ref()).unwrap();
/// let r = run_scenario(&s, &Default::default()).unwrap();
/// let file = std::env::temp_dir().join(format!("ikpath-doc-dbq-{}.sqlite", std::process::id()));
/// let env = Environment { version: "0".into(), commit: None, cpus: 1, os: "doc".into(), total_s: 0.0 };
/// db::append(&file, &[db::Experiment { result: &r, setup: String::new(), shard: None, quick: false }], &env).unwrap();
/// assert_eq!(db::query_totals(&file).unwrap(), ikpath::report::totals(&rows(&r)));
/// # std::fs::remove_file(&file).unwrap();
/// ```
pub fn query_totals(db: &Path) -> Result<Vec<RowTotals>> {
    imp::query_totals(db)
}

/// The machine's name, where the system tells it.
#[cfg(feature = "db")]
fn hostname() -> String {
    std::fs::read_to_string("/proc/sys/kernel/hostname")
        .ok()
        .or_else(|| std::env::var("HOSTNAME").ok())
        .or_else(|| std::env::var("COMPUTERNAME").ok())
        .map(|s| s.trim().to_string())
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "unknown".into())
}

/// Now, UTC, as `YYYY-MM-DD HH:MM:SS` (days to civil date: Howard Hinnant's algorithm).
#[cfg(feature = "db")]
fn utc_now() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs()) as i64;
    let (days, rest) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!(
        "{y:04}-{m:02}-{d:02} {:02}:{:02}:{:02}",
        rest / 3600,
        rest % 3600 / 60,
        rest % 60
    )
}

#[cfg(feature = "db")]
mod imp {
    use std::path::Path;

    use rusqlite::{params, Connection, OptionalExtension, Transaction};

    use super::super::rows::{rows, RowTotals, SuiteRow};
    use super::super::run::Outcome;
    use super::super::write::Environment;
    use super::{hostname, seed_i64, utc_now, Experiment, SCHEMA, SCHEMA_VERSION, TOTALS_QUERY};
    use crate::error::{Error, Result};

    fn sql_error(db: &Path, e: rusqlite::Error) -> Error {
        Error::InputFile {
            path: db.display().to_string(),
            message: format!("SQLite: {}", e.to_string().replace('\n', " ")),
        }
    }

    fn not_ours(db: &Path, why: &str) -> Error {
        Error::InputFile {
            path: db.display().to_string(),
            message: format!("{why}; give a new file or one ikpath's --db wrote"),
        }
    }

    /// Opens (creating when absent) the database, refusing a file that is not ikpath's.
    fn open(db: &Path, create: bool) -> Result<Connection> {
        if !create && !db.is_file() {
            return Err(Error::InputFile {
                path: db.display().to_string(),
                message: "no such database file".into(),
            });
        }
        let c = Connection::open(db).map_err(|e| sql_error(db, e))?;
        c.busy_timeout(std::time::Duration::from_secs(30))
            .map_err(|e| sql_error(db, e))?;
        c.execute_batch("PRAGMA foreign_keys = ON")
            .map_err(|e| sql_error(db, e))?;
        let tables: i64 = c
            .query_row("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table'", [], |r| {
                r.get(0)
            })
            .map_err(|e| match e {
                rusqlite::Error::SqliteFailure(f, _) if f.code == rusqlite::ErrorCode::NotADatabase => {
                    not_ours(db, "not an SQLite database")
                }
                e => sql_error(db, e),
            })?;
        if tables > 0 {
            let version: Option<i64> = c
                .query_row("SELECT version FROM ikpath_schema LIMIT 1", [], |r| r.get(0))
                .optional()
                .map_err(|_| not_ours(db, "an SQLite database without ikpath's tables (no ikpath_schema)"))?;
            match version {
                Some(SCHEMA_VERSION) => {}
                Some(v) => {
                    return Err(not_ours(
                        db,
                        &format!(
                            "an ikpath results database of schema {v}, this ikpath writes schema {SCHEMA_VERSION}"
                        ),
                    ))
                }
                None => return Err(not_ours(db, "an SQLite database without ikpath's schema version")),
            }
        }
        Ok(c)
    }

    fn overlap(db: &Path, c: &Connection, name: &str, first: u64, last: u64) -> Result<()> {
        let exists: bool = c
            .query_row(
                "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = 'experiments'",
                [],
                |r| r.get::<_, i64>(0),
            )
            .map_err(|e| sql_error(db, e))?
            > 0;
        if !exists {
            return Ok(());
        }
        let hit: Option<(i64, i64, i64)> = c
            .query_row(
                "SELECT id, seed_first, seed_last FROM experiments WHERE name = ?1 AND seed_first <= ?3 AND seed_last >= ?2 ORDER BY id LIMIT 1",
                params![name, seed_i64(db, first)?, seed_i64(db, last)?],
                |r| Ok((r.get(0)?, r.get(1)?, r.get(2)?)),
            )
            .optional()
            .map_err(|e| sql_error(db, e))?;
        if let Some((id, a, b)) = hit {
            return Err(Error::invalid_setting(
                "--db",
                db.display(),
                format!(
                    "already holds seeds {a}..={b} of suite {name} (experiment {id}), which this run's {first}..={last} overlap; use another database"
                ),
            ));
        }
        Ok(())
    }

    pub(super) fn check(db: &Path, planned: &[(String, u64, u64)]) -> Result<()> {
        if !db.exists() {
            return Ok(());
        }
        let c = open(db, false)?;
        for (name, first, last) in planned {
            overlap(db, &c, name, *first, *last)?;
        }
        Ok(())
    }

    fn planner_id(db: &Path, tx: &Transaction<'_>, name: &str, criterion: &str) -> Result<i64> {
        let settings = format!("{{\"criterion\": \"{criterion}\"}}");
        let found: Option<i64> = tx
            .query_row(
                "SELECT id FROM plannerConfigs WHERE name = ?1 AND settings = ?2",
                params![name, settings],
                |r| r.get(0),
            )
            .optional()
            .map_err(|e| sql_error(db, e))?;
        match found {
            Some(id) => Ok(id),
            None => {
                tx.execute(
                    "INSERT INTO plannerConfigs (name, settings) VALUES (?1, ?2)",
                    params![name, settings],
                )
                .map_err(|e| sql_error(db, e))?;
                Ok(tx.last_insert_rowid())
            }
        }
    }

    fn int(v: Option<usize>) -> Option<i64> {
        v.map(|v| v as i64)
    }

    pub(super) fn append(db: &Path, experiments: &[Experiment<'_>], env: &Environment) -> Result<usize> {
        let mut c = open(db, true)?;
        let tx = c.transaction().map_err(|e| sql_error(db, e))?;
        tx.execute_batch(SCHEMA).map_err(|e| sql_error(db, e))?;
        let has_version: i64 = tx
            .query_row("SELECT COUNT(*) FROM ikpath_schema", [], |r| r.get(0))
            .map_err(|e| sql_error(db, e))?;
        if has_version == 0 {
            tx.execute(
                "INSERT INTO ikpath_schema (version) VALUES (?1)",
                params![SCHEMA_VERSION],
            )
            .map_err(|e| sql_error(db, e))?;
        }
        let (host, date) = (hostname(), utc_now());
        let mut written = 0;
        for x in experiments {
            let r = x.result;
            let Outcome::Suite(suite) = &r.outcome else { continue };
            let (Some(first), Some(last)) = (suite.entries.first(), suite.entries.last()) else {
                continue;
            };
            let sc = &r.scenario;
            overlap(db, &tx, &sc.name, first.seed, last.seed)?;
            tx.execute(
                "INSERT INTO experiments (name, totaltime, timelimit, memorylimit, runcount, version, hostname, \
                 cpuinfo, date, seed, setup, scenario_file, seed_first, seed_last, shard, quick, robot, limits, \
                 candidates, criterion, executed) \
                 VALUES (?1, ?2, 0, 0, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?8, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18)",
                params![
                    sc.name,
                    suite.time_s,
                    suite.entries.len() as i64,
                    format!("ikpath {}", env.version),
                    host,
                    format!("{} CPUs, {}", env.cpus, env.os),
                    date,
                    seed_i64(db, first.seed)?,
                    x.setup,
                    sc.file.display().to_string(),
                    seed_i64(db, last.seed)?,
                    x.shard.map(|s| s.to_string()),
                    x.quick,
                    sc.robot.name(),
                    sc.limits.name(),
                    sc.candidates.size() as i64,
                    sc.criterion.name(),
                    sc.smoothing.enabled,
                ],
            )
            .map_err(|e| sql_error(db, e))?;
            let experiment = tx.last_insert_rowid();
            let mut planners: Vec<((String, String), i64)> = Vec::new();
            let mut insert = tx
                .prepare(
                    "INSERT INTO runs (experimentid, plannerid, time, solved, seed, robot, strategy, criterion, points, \
                     uncoverable, planned, error, uncovered, label_switches, jumps, reconfigurations, primary_count, \
                     joint_travel, model_seconds, executed_seconds, verified, execution_time) \
                     VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18, ?19, ?20, ?21, ?22)",
                )
                .map_err(|e| sql_error(db, e))?;
            for row in rows(r) {
                let key = (row.strategy.clone(), row.criterion.clone());
                let planner = match planners.iter().find(|(k, _)| *k == key) {
                    Some((_, id)) => *id,
                    None => {
                        let id = planner_id(db, &tx, &row.strategy, &row.criterion)?;
                        planners.push((key, id));
                        id
                    }
                };
                insert
                    .execute(params![
                        experiment,
                        planner,
                        row.plan_time_s,
                        row.solved,
                        seed_i64(db, row.seed)?,
                        row.robot,
                        row.strategy,
                        row.criterion,
                        row.points as i64,
                        row.uncoverable as i64,
                        row.planned,
                        row.error,
                        int(row.uncovered),
                        int(row.label_switches),
                        int(row.jumps),
                        int(row.reconfigurations),
                        int(row.primary_count),
                        row.joint_travel,
                        row.model_seconds,
                        row.executed_seconds,
                        row.verified,
                        row.execute_time_s,
                    ])
                    .map_err(|e| sql_error(db, e))?;
                written += 1;
            }
        }
        tx.commit().map_err(|e| sql_error(db, e))?;
        Ok(written)
    }

    fn count(v: Option<i64>) -> Option<usize> {
        v.map(|v| v.max(0) as usize)
    }

    pub(super) fn read_rows(db: &Path) -> Result<Vec<SuiteRow>> {
        let c = open(db, false)?;
        let mut q = c
            .prepare(
                "SELECT e.name, r.seed, r.robot, r.strategy, r.criterion, r.points, r.uncoverable, r.planned, r.error, \
                 r.solved, r.uncovered, r.label_switches, r.jumps, r.reconfigurations, r.primary_count, r.joint_travel, \
                 r.model_seconds, r.executed_seconds, r.verified, r.time, r.execution_time \
                 FROM runs r JOIN experiments e ON r.experimentid = e.id ORDER BY e.name, r.seed, r.id",
            )
            .map_err(|e| sql_error(db, e))?;
        let rows = q
            .query_map([], |r| {
                Ok(SuiteRow {
                    suite: r.get(0)?,
                    seed: r.get::<_, i64>(1)? as u64,
                    robot: r.get(2)?,
                    strategy: r.get(3)?,
                    criterion: r.get(4)?,
                    points: r.get::<_, i64>(5)?.max(0) as usize,
                    uncoverable: r.get::<_, i64>(6)?.max(0) as usize,
                    planned: r.get(7)?,
                    error: r.get(8)?,
                    solved: r.get(9)?,
                    uncovered: count(r.get(10)?),
                    label_switches: count(r.get(11)?),
                    jumps: count(r.get(12)?),
                    reconfigurations: count(r.get(13)?),
                    primary_count: count(r.get(14)?),
                    joint_travel: r.get(15)?,
                    model_seconds: r.get(16)?,
                    executed_seconds: r.get(17)?,
                    verified: r.get(18)?,
                    plan_time_s: r.get(19)?,
                    execute_time_s: r.get(20)?,
                })
            })
            .map_err(|e| sql_error(db, e))?;
        rows.collect::<rusqlite::Result<Vec<_>>>().map_err(|e| sql_error(db, e))
    }

    pub(super) fn query_totals(db: &Path) -> Result<Vec<RowTotals>> {
        let c = open(db, false)?;
        let mut q = c.prepare(TOTALS_QUERY).map_err(|e| sql_error(db, e))?;
        let rows = q
            .query_map([], |r| {
                Ok(RowTotals {
                    suite: r.get(0)?,
                    strategy: r.get(1)?,
                    paths: r.get::<_, i64>(2)?.max(0) as usize,
                    planned: r.get::<_, i64>(3)?.max(0) as usize,
                    uncovered: r.get::<_, i64>(4)?.max(0) as usize,
                    label_switches: r.get::<_, i64>(5)?.max(0) as usize,
                    reconfigurations: count(r.get(6)?),
                    joint_travel: r.get(7)?,
                    executed: r.get::<_, i64>(8)?.max(0) as usize,
                    executed_seconds: r.get(9)?,
                    verified: r.get::<_, i64>(10)?.max(0) as usize,
                })
            })
            .map_err(|e| sql_error(db, e))?;
        rows.collect::<rusqlite::Result<Vec<_>>>().map_err(|e| sql_error(db, e))
    }
}

#[cfg(not(feature = "db"))]
mod imp {
    use std::path::Path;

    use super::super::rows::{RowTotals, SuiteRow};
    use super::super::write::Environment;
    use super::Experiment;
    use crate::error::{Error, Result};

    fn missing(db: &Path) -> Error {
        Error::invalid_setting(
            "--db",
            db.display(),
            "this ikpath was built without the results database (the crate feature `db`)",
        )
    }

    pub(super) fn check(db: &Path, _: &[(String, u64, u64)]) -> Result<()> {
        Err(missing(db))
    }

    pub(super) fn append(db: &Path, _: &[Experiment<'_>], _: &Environment) -> Result<usize> {
        Err(missing(db))
    }

    pub(super) fn read_rows(db: &Path) -> Result<Vec<SuiteRow>> {
        Err(missing(db))
    }

    pub(super) fn query_totals(db: &Path) -> Result<Vec<RowTotals>> {
        Err(missing(db))
    }
}
