//! One set of defaults: the table of docs/conventions.md section 7.5 against the library's
//! `Default`s, the command line's `--help` (`[default: ...]`) and what the command line resolves
//! when a flag is left out (its JSON). `python/tests/test_defaults.py` checks Python against the
//! same table.

#[path = "common/cli.rs"]
mod cli;

use std::collections::BTreeMap;

use serde_json::Value;

use cli::{ikpath, json};
use ikpath::path::experiments::DEFAULT_POINTS;
use ikpath::{plan::PlanOptions, trajectory};

/// The rows of the defaults table: setting -> default (backticks removed).
fn table() -> BTreeMap<String, String> {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/conventions.md")).unwrap();
    let section = text
        .split("\n### 7.5 Defaults\n")
        .nth(1)
        .expect("conventions section 7.5")
        .split("\n## ")
        .next()
        .unwrap();
    let mut rows = BTreeMap::new();
    for line in section.lines().filter(|l| l.starts_with("| ")) {
        let cells: Vec<&str> = line.trim_matches('|').split(" | ").map(str::trim).collect();
        if cells[0] == "setting" || cells[0].starts_with("---") {
            continue;
        }
        rows.insert(cells[0].to_string(), cells[1].trim_matches('`').to_string());
    }
    rows
}

/// Whether a table entry means the JSON value `v` (names as strings, numbers by value, arrays
/// elementwise; `"8"`, the candidate set's JSON name, equals the entry `8`).
fn same(entry: &str, v: &Value) -> bool {
    match (serde_json::from_str::<Value>(entry), v) {
        (_, Value::String(s)) => s == entry,
        (Ok(Value::Number(a)), Value::Number(b)) => a.as_f64() == b.as_f64(),
        (Ok(Value::Array(a)), Value::Array(b)) => {
            a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.as_f64() == y.as_f64())
        }
        (Ok(a), b) => a == *b,
        _ => false,
    }
}

/// The library's default of every setting, as JSON.
fn library() -> BTreeMap<&'static str, Value> {
    let o = serde_json::to_value(PlanOptions::default()).unwrap();
    let t = trajectory::Settings::default();
    BTreeMap::from([
        ("strategy", o["strategy"].clone()),
        ("criterion", o["criterion"].clone()),
        ("limits", o["limits"].clone()),
        ("candidates", o["candidates"].clone()),
        ("fixed", o["strategy_options"]["fixed"].clone()),
        ("home", o["strategy_options"]["home"].clone()),
        ("weights", o["weights"].clone()),
        ("tool_speed", o["timing"]["tool_speed"].clone()),
        ("speed", Value::from(t.speed)),
        ("rate", Value::from(t.rate)),
        ("blend", Value::from(t.blend.enabled)),
        ("points", Value::from(DEFAULT_POINTS)),
    ])
}

#[test]
fn the_table_is_the_library_s_defaults() {
    let table = table();
    let lib = library();
    assert_eq!(
        table.keys().collect::<Vec<_>>(),
        lib.keys().collect::<Vec<_>>(),
        "the table's settings are the library's"
    );
    for (k, v) in &lib {
        assert!(
            same(&table[*k], v),
            "{k}: the table says {}, the library {v}",
            table[*k]
        );
    }
    // what the issue that unified them asked for, in the library's own types
    let o = PlanOptions::default();
    assert_eq!(o.limits, ikpath::robot::LimitSet::Table1);
    assert_eq!(o.candidates, ikpath::candidates::CandidateSet::All8);
    assert_eq!(o.criterion, ikpath::plan::Criterion::Reconfiguration);
}

/// `[default: X]` of `--flag` in `ikpath SUBCOMMAND --help`.
fn help_default(sub: &str, flag: &str) -> Option<String> {
    let (code, text, err) = ikpath(&[sub, "--help"]);
    assert_eq!(code, 0, "{err}");
    let start = text.find(&format!("      {flag} "))?;
    let rest = &text[start..];
    // the flag's own block ends where the next flag begins
    let end = rest[flag.len() + 6..]
        .find("\n      --")
        .map_or(rest.len(), |i| i + flag.len() + 6);
    let block = &rest[..end];
    let d = block.find("[default: ")?;
    Some(block[d + 10..].split(']').next().unwrap().to_string())
}

#[test]
fn the_command_line_shows_the_table_s_defaults() {
    let table = table();
    let flags: [(&str, &[&str], &str); 8] = [
        ("strategy", &["plan", "smooth"], "--strategy"),
        ("criterion", &["plan", "smooth"], "--criterion"),
        ("limits", &["availability", "plan", "smooth", "ik"], "--limits"),
        ("candidates", &["availability", "plan", "smooth"], "--candidates"),
        ("fixed", &["plan", "smooth"], "--fixed"),
        ("speed", &["smooth"], "--speed"),
        ("rate", &["smooth"], "--rate"),
        ("points", &["availability", "plan", "smooth"], "--points"),
    ];
    for (setting, subs, flag) in flags {
        for sub in subs {
            let shown = help_default(sub, flag).unwrap_or_else(|| panic!("ikpath {sub} --help: no default for {flag}"));
            assert!(
                same(
                    &table[setting],
                    &serde_json::from_str(&shown).unwrap_or(Value::String(shown.clone()))
                ),
                "ikpath {sub} {flag}: [default: {shown}], the table says {}",
                table[setting]
            );
        }
    }
    // blends are on unless --no-blend; --home and the weights have no shown default (zeros, ones)
    let (_, smooth_help, _) = ikpath(&["smooth", "--help"]);
    assert!(smooth_help.contains("--no-blend") && table["blend"] == "true");
    assert!(help_default("plan", "--home").is_none());
}

#[test]
fn what_the_command_line_resolves_without_flags_is_the_table() {
    let table = table();
    let path = ["--robot", "abb-irb2400-10", "--experiment", "3", "--points", "60"];
    let plan = json(&[&["plan"][..], &path, &["--json"]].concat());
    for k in ["strategy", "criterion"] {
        assert!(
            same(&table[k], &plan[k]),
            "plan {k}: {} vs the table's {}",
            plan[k],
            table[k]
        );
    }
    let av = json(&[&["availability"][..], &path, &["--json"]].concat());
    for k in ["limits", "candidates"] {
        assert!(
            same(&table[k], &av[k]),
            "availability {k}: {} vs the table's {}",
            av[k],
            table[k]
        );
    }
    let smooth = json(&[&["smooth"][..], &path, &["--json"]].concat());
    assert!(same(&table["limits"], &smooth["limit_set"]));
    assert!(same(&table["strategy"], &smooth["strategy"]));
    assert!(same(&table["speed"], &smooth["speed"]));
    assert!(same(&table["rate"], &smooth["rate"]));
    // the same trajectory as the one with every default spelt out
    let spelt = json(
        &[
            &["smooth"][..],
            &path,
            &[
                "--strategy",
                &table["strategy"],
                "--criterion",
                &table["criterion"],
                "--limits",
                &table["limits"],
                "--candidates",
                &table["candidates"],
                "--speed",
                &table["speed"],
                "--rate",
                &table["rate"],
                "--json",
            ],
        ]
        .concat(),
    );
    assert_eq!(smooth, spelt);
    let exp = json(&[
        "availability",
        "--robot",
        "abb-irb2400-10",
        "--experiment",
        "1",
        "--json",
    ]);
    assert!(same(&table["points"], &exp["points"]));
}

#[test]
fn smooth_executes_what_plan_plans_with_the_defaults() {
    // the same robot and path: plan's reconfigurations are smooth's, and both are feasible
    let path = ["--robot", "abb-irb2400-10", "--experiment", "4", "--points", "120"];
    let plan = json(&[&["plan"][..], &path, &["--json"]].concat());
    assert_eq!(plan["feasible"], true);
    let smooth = json(&[&["smooth"][..], &path, &["--json"]].concat());
    assert_eq!(smooth["verified"]["ok"], true);
    assert_eq!(
        smooth["reconfigurations"].as_array().unwrap().len() as u64,
        plan["reconfigurations"].as_u64().unwrap()
    );
    assert_eq!(smooth["label_switches"], plan["label_switches"]);
}

#[test]
fn an_uncovered_default_plan_names_what_would_cover_it() {
    // the default robot is the paper's, whose Table 1 limits no point of Experiment 1 satisfies
    let args = ["plan", "--experiment", "1", "--points", "20", "--json"];
    let (code, out, err) = ikpath(&args);
    assert_eq!(code, 0, "an infeasible plan is an answer: {err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["feasible"], false);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("--limits survey") && err.contains("akb-irv1"), "{err}");
    // and what it suggests does cover the path
    let survey = json(&[
        "plan",
        "--experiment",
        "1",
        "--points",
        "20",
        "--limits",
        "survey",
        "--json",
    ]);
    assert_eq!(survey["feasible"], true);
    // a covered plan says nothing on stderr
    let (_, _, quiet) = ikpath(&[
        "plan",
        "--robot",
        "abb-irb2400-10",
        "--experiment",
        "1",
        "--points",
        "20",
        "--json",
    ]);
    assert!(quiet.is_empty(), "{quiet}");
}
