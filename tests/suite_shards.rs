//! Suites as data: a suite run whole, as shards merged and as any partition of its seed range
//! gives the same results; bad shards are refused by name; the results database holds the same
//! rows however they were appended, its schema has OMPL's tables, and its documented query gives
//! the report's suite totals.

#[path = "common/cli.rs"]
mod cli;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use cli::ikpath;
use ikpath::report::RunSettings;
use ikpath::report::Scenario;
use ikpath::report::{run_range, SuiteSpec};
use ikpath::report::{totals, RowTotals, SuiteRow};

/// A suite that executes its plans (so rows carry executed seconds and the time plan) and is
/// small enough for the dev profile: 7 random paths of 40 points.
const PATHS: &str = "name = \"shards-paths\"\ndescription = \"7 random paths\"\nlimits = \"survey\"\ncandidates = \"8\"\ncriterion = \"reconfiguration\"\nquick = true\n[path]\nrandom = { seed = 4242, count = 7, quick_count = 2, points = 40 }\n[smoothing]\nenabled = true\n";

/// Labels only (random availability tables): many paths, cheap.
const TABLES: &str = "name = \"shards-tables\"\ndescription = \"12 random tables\"\nlimits = \"table1\"\ncandidates = \"8\"\ncriterion = \"label\"\nstrategies = [\"paper\", \"exact\", \"fixed\"]\nquick = true\n[path]\nrandom_availability = { seed = 77, count = 12, points = 80 }\n[smoothing]\nenabled = false\n";

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ikpath-suite-shards-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn ok(args: &[&str]) {
    let (code, _, err) = ikpath(args);
    assert_eq!(code, 0, "ikpath {args:?}: {err}");
}

/// The one-line error of a failing command (exit 2), without its prefix.
fn error(args: &[&str]) -> String {
    let (code, _, err) = ikpath(args);
    assert_eq!(code, 2, "ikpath {args:?} should fail: {err}");
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 1, "{err}");
    lines[0].strip_prefix("ikpath: error: ").unwrap().to_string()
}

/// Every file of a folder (relative path -> bytes).
fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(root: &Path, dir: &Path, out: &mut BTreeMap<String, Vec<u8>>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(root, &p, out);
            } else {
                let rel = p.strip_prefix(root).unwrap().to_string_lossy().replace('\\', "/");
                out.insert(rel, std::fs::read(&p).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

/// The folder's files that are a function of the inputs: all but the timings and the manifest.
fn deterministic(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    let mut f = files(dir);
    f.retain(|k, _| !k.starts_with("timings.") && k != "ikpath-manifest.json");
    f
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn merged_shards_are_the_report_of_one_run_byte_for_byte() {
    let d = scratch("merge");
    for (file, text, n) in [("paths.toml", PATHS, 3u64), ("tables.toml", TABLES, 5)] {
        let scenario = write(&d, file, text);
        let whole = d.join(format!("{file}-whole"));
        ok(&["run", s(&scenario), "--out", s(&whole), "--quiet"]);
        let mut shards: Vec<PathBuf> = (1..=n)
            .map(|k| {
                let out = d.join(format!("{file}-shard{k}"));
                ok(&[
                    "run",
                    s(&scenario),
                    "--shard",
                    &format!("{k}/{n}"),
                    "--out",
                    s(&out),
                    "--quiet",
                ]);
                assert!(out.join("suite-part.json").is_file());
                out
            })
            .collect();
        shards.reverse(); // the order of the folders does not matter
        let merged = d.join(format!("{file}-merged"));
        let mut args = vec!["merge"];
        args.extend(shards.iter().map(|p| s(p)));
        args.extend(["--out", s(&merged), "--quiet"]);
        ok(&args);
        let (a, b) = (deterministic(&whole), deterministic(&merged));
        assert_eq!(
            a.keys().collect::<Vec<_>>(),
            b.keys().collect::<Vec<_>>(),
            "{file}: the same files"
        );
        for (k, v) in &a {
            assert!(v == &b[k], "{file}: {k} differs between the run and the merged shards");
        }
        // the per-path rows are there, one per path and plan
        let name = if file == "paths.toml" {
            "shards-paths"
        } else {
            "shards-tables"
        };
        let rows = String::from_utf8(a[&format!("data/{name}/rows.csv")].clone()).unwrap();
        let plans = if file == "paths.toml" { 5 } else { 3 };
        let count = if file == "paths.toml" { 7 } else { 12 };
        assert_eq!(rows.lines().count(), 1 + count * plans, "{file}");
        // the merged folder is marked as merge's: run does not replace it, nor merge a run's
        let e = error(&["run", s(&scenario), "--out", s(&merged)]);
        assert!(e.contains("holds the report of `ikpath merge`"), "{e}");
    }
}

#[test]
fn any_partition_of_the_seed_range_gives_the_same_entries_bit_for_bit() {
    let scenario = Scenario::from_toml_str(PATHS, "paths.toml".as_ref()).unwrap();
    let spec = SuiteSpec::of(&scenario, false).unwrap();
    let run = RunSettings::default();
    let whole = run_range(&scenario, &run, &spec, 0..spec.count).unwrap();
    // partitions chosen to cut everywhere: singletons, an uneven split, the whole in one piece
    for cuts in [vec![1, 2, 3, 4, 5, 6], vec![3], vec![2, 6], vec![]] {
        let mut bounds = vec![0];
        bounds.extend(cuts);
        bounds.push(spec.count);
        let mut entries = Vec::new();
        for w in bounds.windows(2) {
            entries.extend(run_range(&scenario, &run, &spec, w[0]..w[1]).unwrap().entries);
        }
        assert_eq!(entries.len(), whole.entries.len());
        for (a, b) in entries.iter().zip(&whole.entries) {
            // PartialEq on f64 would call two NaNs different and -0 equal to 0: compare the JSON,
            // which writes every float in its shortest round-trip form
            assert_eq!(
                serde_json::to_string(a).unwrap(),
                serde_json::to_string(b).unwrap(),
                "seed {}",
                a.seed
            );
        }
    }
    // a path's result is its seed's alone: path 3 of this suite is path 0 of a suite starting there
    let shifted = Scenario::from_toml_str(&PATHS.replace("seed = 4242", "seed = 4245"), "p.toml".as_ref()).unwrap();
    let one = run_range(&shifted, &run, &SuiteSpec::of(&shifted, false).unwrap(), 0..1).unwrap();
    assert_eq!(
        serde_json::to_string(&one.entries[0]).unwrap(),
        serde_json::to_string(&whole.entries[3]).unwrap()
    );
}

#[test]
fn bad_shards_are_refused_by_name() {
    let d = scratch("bad");
    let tables = write(&d, "tables.toml", TABLES);
    let other = write(&d, "other.toml", &TABLES.replace("shards-tables", "other-tables"));
    let shard = |file: &Path, k: u64, n: u64, tag: &str| {
        let out = d.join(format!("{tag}-{k}-{n}"));
        ok(&[
            "run",
            s(file),
            "--shard",
            &format!("{k}/{n}"),
            "--out",
            s(&out),
            "--quiet",
        ]);
        out
    };
    let (a1, a2, a3) = (
        shard(&tables, 1, 3, "a"),
        shard(&tables, 2, 3, "a"),
        shard(&tables, 3, 3, "a"),
    );
    let out = d.join("merged");
    let out_s = s(&out);

    let e = error(&["merge", s(&a1), s(&a3), "--out", out_s]);
    assert_eq!(
        e,
        format!(
            "{}: suite shards-tables: shard 2/3 missing (2 of 3 given)",
            a1.display()
        )
    );

    let e = error(&["merge", s(&a1), s(&a2), s(&a2), s(&a3), "--out", out_s]);
    assert_eq!(
        e,
        format!("{}: shard 2/3 is given twice (also by {})", a2.display(), a2.display())
    );

    let b2 = shard(&other, 2, 3, "b");
    let e = error(&["merge", s(&a1), s(&b2), s(&a3), "--out", out_s]);
    assert_eq!(
        e,
        format!(
            "{}: holds scenario other-tables, {} holds shards-tables: the parts come from different suites",
            b2.display(),
            a1.display()
        )
    );

    let c2 = shard(&tables, 2, 4, "c");
    let e = error(&["merge", s(&a1), s(&c2), s(&a3), "--out", out_s]);
    assert!(e.starts_with(&format!("{}: is shard 2/4, ", c2.display())), "{e}");

    // the same name, another text: the file changed between the shards
    let edited = d.join("edited");
    std::fs::create_dir_all(&edited).unwrap();
    let edited_file = write(&edited, "tables.toml", &TABLES.replace("points = 80", "points = 81"));
    let e2 = shard(&edited_file, 2, 3, "e");
    let e = error(&["merge", s(&a1), s(&e2), s(&a3), "--out", out_s]);
    assert!(
        e.starts_with(&format!(
            "{}: scenario shards-tables: its file's text differs",
            e2.display()
        )),
        "{e}"
    );

    // another version of ikpath
    let v2 = d.join("v-2-3");
    copy_dir(&a2, &v2);
    let part = v2.join("suite-part.json");
    let text = std::fs::read_to_string(&part).unwrap();
    let version = format!("\"version\": \"{}\"", env!("CARGO_PKG_VERSION"));
    assert!(text.contains(&version));
    std::fs::write(&part, text.replace(&version, "\"version\": \"0.0.1\"")).unwrap();
    let e = error(&["merge", s(&a1), s(&v2), s(&a3), "--out", out_s]);
    assert_eq!(
        e,
        format!(
            "{}: written by ikpath 0.0.1, this is ikpath {}: run the shard again with this version",
            v2.display(),
            env!("CARGO_PKG_VERSION")
        )
    );

    // a part whose entries do not match its shard
    let t2 = d.join("t-2-3");
    copy_dir(&a2, &t2);
    let part = t2.join("suite-part.json");
    let text = std::fs::read_to_string(&part).unwrap();
    std::fs::write(&part, text.replace("\"first\": 4", "\"first\": 5")).unwrap();
    let e = error(&["merge", s(&a1), s(&t2), s(&a3), "--out", out_s]);
    assert!(
        e.starts_with(&format!("{}: shard 2/3 holds paths 5..9", part.display())),
        "{e}"
    );

    // a folder that is no shard
    let whole = d.join("whole");
    ok(&["run", s(&tables), "--out", s(&whole), "--quiet"]);
    let e = error(&["merge", s(&a1), s(&whole), "--out", out_s]);
    assert_eq!(
        e,
        format!(
            "{}: no suite-part.json: not a folder of `ikpath run --shard K/N`",
            whole.display()
        )
    );

    // the output is never an input
    let e = error(&["merge", s(&a1), s(&a2), s(&a3), "--out", s(&a2)]);
    assert!(
        e.starts_with(&format!("invalid setting --out = {}: holds the input", a2.display())),
        "{e}"
    );
    assert!(a2.join("suite-part.json").is_file());

    // shards the suite cannot have, and a scenario of one path
    let e = error(&["run", s(&tables), "--shard", "13/13", "--out", s(&d.join("x"))]);
    assert_eq!(
        e,
        "invalid setting --shard = 13/13: the suite has 12 paths, so at most 12 shards"
    );
    let (code, _, err) = ikpath(&["run", s(&tables), "--shard", "4/3", "--out", s(&d.join("x"))]);
    assert_eq!(code, 2, "{err}");
    let single = write(
        &d,
        "single.toml",
        "name = \"single\"\nlimits = \"survey\"\n[path]\nexperiment = 1\npoints = 20\n",
    );
    let e = error(&["run", s(&single), "--shard", "1/2", "--out", s(&d.join("x"))]);
    assert!(
        e.starts_with(&format!(
            "{}: scenario single has one path, not a suite",
            single.display()
        )),
        "{e}"
    );
    assert!(
        !out.exists() && !d.join("x").exists(),
        "a refused command writes nothing"
    );
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for (rel, bytes) in files(from) {
        let p = to.join(rel);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(p, bytes).unwrap();
    }
}

/// The rows' results (timings aside), in the database's order: suite, seed, then plan order.
fn results(rows: &[SuiteRow]) -> Vec<String> {
    rows.iter()
        .map(|r| {
            let mut r = r.clone();
            (r.plan_time_s, r.execute_time_s) = (0.0, 0.0);
            serde_json::to_string(&r).unwrap()
        })
        .collect()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

fn same_totals(a: &[RowTotals], b: &[RowTotals]) {
    let key = |t: &RowTotals| (t.suite.clone(), t.strategy.clone());
    let (mut a, mut b) = (a.to_vec(), b.to_vec());
    a.sort_by_key(key);
    b.sort_by_key(key);
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(&b) {
        let counts = |t: &RowTotals| {
            (
                key(t),
                t.paths,
                t.planned,
                t.uncovered,
                t.label_switches,
                t.reconfigurations,
                t.executed,
                t.verified,
            )
        };
        assert_eq!(counts(x), counts(y));
        assert_eq!(x.joint_travel.is_some(), y.joint_travel.is_some(), "{:?}", key(x));
        assert!(
            close(x.joint_travel.unwrap_or(0.0), y.joint_travel.unwrap_or(0.0)),
            "{x:?} {y:?}"
        );
        assert!(close(x.executed_seconds, y.executed_seconds), "{x:?} {y:?}");
    }
}

/// OMPL's benchmark database tables with the columns its `ompl_benchmark_statistics.py` creates
/// (and Planner Arena reads).
const OMPL_COLUMNS: &[(&str, &[&str])] = &[
    (
        "experiments",
        &[
            "id",
            "name",
            "totaltime",
            "timelimit",
            "memorylimit",
            "runcount",
            "version",
            "hostname",
            "cpuinfo",
            "date",
            "seed",
            "setup",
        ],
    ),
    ("plannerConfigs", &["id", "name", "settings"]),
    ("enums", &["name", "value", "description"]),
    ("runs", &["id", "experimentid", "plannerid", "time", "solved"]),
    ("progress", &["runid", "time"]),
];

#[test]
fn the_database_holds_the_same_rows_however_appended_and_its_query_gives_the_report_totals() {
    let d = scratch("db");
    let scenario = write(&d, "paths.toml", PATHS);
    let (one, shards, merged) = (d.join("one.sqlite"), d.join("shards.sqlite"), d.join("merged.sqlite"));
    let whole = d.join("whole");
    ok(&["run", s(&scenario), "--out", s(&whole), "--db", s(&one), "--quiet"]);
    let parts: Vec<PathBuf> = (1..=3)
        .rev() // appended in any order
        .map(|k| {
            let out = d.join(format!("shard{k}"));
            ok(&[
                "run",
                s(&scenario),
                "--shard",
                &format!("{k}/3"),
                "--out",
                s(&out),
                "--db",
                s(&shards),
                "--quiet",
            ]);
            out
        })
        .collect();
    ok(&[
        "merge",
        s(&parts[0]),
        s(&parts[1]),
        s(&parts[2]),
        "--out",
        s(&d.join("merged")),
        "--db",
        s(&merged),
        "--quiet",
    ]);

    // the schema: OMPL's tables and columns, ikpath's beside them
    let c = rusqlite::Connection::open(&one).unwrap();
    for (table, columns) in OMPL_COLUMNS {
        let mut q = c.prepare(&format!("PRAGMA table_info({table})")).unwrap();
        let have: Vec<String> = q
            .query_map([], |r| r.get::<_, String>(1))
            .unwrap()
            .map(Result::unwrap)
            .collect();
        for col in *columns {
            assert!(have.iter().any(|h| h == col), "{table}.{col} missing: {have:?}");
        }
    }
    let runs: i64 = c.query_row("SELECT COUNT(*) FROM runs", [], |r| r.get(0)).unwrap();
    assert_eq!(runs, 7 * 5);
    let (name, runcount, first, last, setup): (String, i64, i64, i64, String) = c
        .query_row(
            "SELECT name, runcount, seed_first, seed_last, setup FROM experiments",
            [],
            |r| Ok((r.get(0)?, r.get(1)?, r.get(2)?, r.get(3)?, r.get(4)?)),
        )
        .unwrap();
    assert_eq!((name.as_str(), runcount, first, last), ("shards-paths", 7, 4242, 4248));
    assert_eq!(setup, PATHS);
    // every run points at its experiment and its planner configuration
    let orphans: i64 = c
        .query_row(
            "SELECT COUNT(*) FROM runs r LEFT JOIN plannerConfigs p ON r.plannerid = p.id WHERE p.id IS NULL OR p.name != r.strategy",
            [],
            |r| r.get(0),
        )
        .unwrap();
    assert_eq!(orphans, 0);
    let shard_rows: Vec<(String, i64, i64)> = rusqlite::Connection::open(&shards)
        .unwrap()
        .prepare("SELECT shard, seed_first, seed_last FROM experiments ORDER BY seed_first")
        .unwrap()
        .query_map([], |r| Ok((r.get(0)?, r.get(1)?, r.get(2)?)))
        .unwrap()
        .map(Result::unwrap)
        .collect();
    assert_eq!(
        shard_rows,
        vec![
            ("1/3".into(), 4242, 4243),
            ("2/3".into(), 4244, 4245),
            ("3/3".into(), 4246, 4248)
        ]
    );

    // the same rows, one run or shards appended or merged
    let rows = ikpath::report::db::read_rows(&one).unwrap();
    assert_eq!(
        results(&rows),
        results(&ikpath::report::db::read_rows(&shards).unwrap())
    );
    assert_eq!(
        results(&rows),
        results(&ikpath::report::db::read_rows(&merged).unwrap())
    );

    // the documented query: the rows' totals, and the report's suite totals table
    let queried = ikpath::report::db::query_totals(&shards).unwrap();
    same_totals(&queried, &totals(&rows));
    let table = std::fs::read_to_string(whole.join("data/shards-paths/totals.csv")).unwrap();
    let mut lines = table.lines();
    assert_eq!(
        lines.next().unwrap(),
        "strategy,paths planned,uncovered points,label switches,reconfigurations,joint travel (rad)"
    );
    let mut compared = 0;
    for line in lines {
        let f: Vec<&str> = line.split(',').collect();
        let q = queried.iter().find(|t| t.strategy == f[0]).unwrap();
        assert_eq!(f[1].parse::<usize>().unwrap(), q.planned, "{line}");
        assert_eq!(f[2].parse::<usize>().unwrap(), q.uncovered, "{line}");
        assert_eq!(f[3].parse::<usize>().unwrap(), q.label_switches, "{line}");
        assert_eq!(f[4].parse::<usize>().ok(), q.reconfigurations, "{line}");
        assert_eq!(f[5], format!("{:.3}", q.joint_travel.unwrap()), "{line}");
        compared += 1;
    }
    assert_eq!(compared, 4);
    // the report's rows section shows the same numbers
    let section = std::fs::read_to_string(whole.join("data/suite-rows-totals.csv")).unwrap();
    for q in &queried {
        let line = section
            .lines()
            .find(|l| l.starts_with(&format!("shards-paths,{},", q.strategy)))
            .unwrap();
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f[8].parse::<usize>().unwrap(), q.executed, "{line}");
        assert_eq!(f[9], format!("{:.3}", q.executed_seconds), "{line}");
    }

    // seeds a database holds already are refused before anything runs, naming the experiment
    let again = d.join("again");
    let e = error(&[
        "run",
        s(&scenario),
        "--shard",
        "2/3",
        "--out",
        s(&again),
        "--db",
        s(&shards),
    ]);
    assert_eq!(
        e,
        format!(
            "invalid setting --db = {}: already holds seeds 4244..=4245 of suite shards-paths (experiment 2), which this run's 4244..=4245 overlap; use another database",
            shards.display()
        )
    );
    assert!(!again.exists());
    let before = std::fs::read(&one).unwrap();
    let e = error(&["run", s(&scenario), "--out", s(&again), "--db", s(&one)]);
    assert!(
        e.contains("already holds seeds 4242..=4248 of suite shards-paths (experiment 1)"),
        "{e}"
    );
    assert_eq!(std::fs::read(&one).unwrap(), before, "the database is untouched");

    // files that are not ikpath's results databases are refused, and left as they were
    let text = write(&d, "notes.sqlite", "my notes\n");
    let e = error(&["run", s(&scenario), "--out", s(&again), "--db", s(&text)]);
    assert_eq!(
        e,
        format!(
            "{}: not an SQLite database; give a new file or one ikpath's --db wrote",
            text.display()
        )
    );
    assert_eq!(std::fs::read_to_string(&text).unwrap(), "my notes\n");
    let foreign = d.join("ompl.sqlite");
    rusqlite::Connection::open(&foreign)
        .unwrap()
        .execute_batch("CREATE TABLE experiments (id INTEGER PRIMARY KEY, name TEXT)")
        .unwrap();
    let e = error(&["run", s(&scenario), "--out", s(&again), "--db", s(&foreign)]);
    assert!(
        e.ends_with(
            "an SQLite database without ikpath's tables (no ikpath_schema); give a new file or one ikpath's --db wrote"
        ),
        "{e}"
    );
    // a database inside the folder a run replaces would be deleted by the next run
    let e = error(&[
        "run",
        s(&scenario),
        "--out",
        s(&whole),
        "--db",
        s(&whole.join("r.sqlite")),
    ]);
    assert!(e.contains("is inside the output folder"), "{e}");
    assert!(!again.exists());
}

#[test]
fn reproduce_appends_every_suite_and_its_rows_section_is_the_query() {
    let d = scratch("reproduce");
    let experiments = d.join("experiments");
    std::fs::create_dir_all(&experiments).unwrap();
    write(&experiments, "paths.toml", PATHS);
    write(&experiments, "tables.toml", TABLES);
    write(
        &experiments,
        "single.toml",
        "name = \"single\"\nlimits = \"survey\"\nquick = true\n[path]\nexperiment = 1\npoints = 20\n[smoothing]\nenabled = false\n",
    );
    let (out, db) = (d.join("report"), d.join("results.sqlite"));
    ok(&[
        "reproduce",
        "--experiments",
        s(&experiments),
        "--no-survey",
        "--quick",
        "--out",
        s(&out),
        "--db",
        s(&db),
        "--quiet",
    ]);
    let rows = ikpath::report::db::read_rows(&db).unwrap();
    // --quick: 2 paths of the path suite (5 plans each), 12 tables (no quick_count: min(count, 5) = 5) x 3
    assert_eq!(rows.len(), 2 * 5 + 5 * 3);
    let queried = ikpath::report::db::query_totals(&db).unwrap();
    same_totals(&queried, &totals(&rows));
    let section = std::fs::read_to_string(out.join("data/suite-rows-totals.csv")).unwrap();
    assert_eq!(section.lines().count(), 1 + queried.len());
    for q in &queried {
        let line = section
            .lines()
            .find(|l| l.starts_with(&format!("{},{},", q.suite, q.strategy)))
            .unwrap_or_else(|| panic!("{q:?}"));
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(
            f[2..9].iter().map(|x| x.to_string()).collect::<Vec<_>>(),
            vec![
                q.paths.to_string(),
                q.planned.to_string(),
                q.uncovered.to_string(),
                q.label_switches.to_string(),
                q.reconfigurations.map_or("".into(), |v| v.to_string()),
                q.joint_travel.map_or("".into(), |v| format!("{v:.3}")),
                q.executed.to_string(),
            ],
            "{line}"
        );
    }
    // the rows section is deterministic: a second reproduce gives the same bytes
    let out2 = d.join("report2");
    ok(&[
        "reproduce",
        "--experiments",
        s(&experiments),
        "--no-survey",
        "--quick",
        "--out",
        s(&out2),
        "--quiet",
    ]);
    assert_eq!(deterministic(&out), deterministic(&out2));
}
