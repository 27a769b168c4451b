//! The proptest twin of the parser fuzz targets (`fuzz/fuzz_targets/{path_csv, path_json,
//! availability_json, scenario_toml}.rs`), so that stable CI checks the same properties: real files
//! (the shipped availability table and scenarios, a path written by ikpath, the bad-input corpus)
//! mutated by random byte edits, fed to each parser. Properties: no panic; an error is one line
//! starting with the file name; accepted input round-trips (paths: same count, bit-identical
//! positions; availability: equal).
//!
//! Case count from `IKPATH_CASES` (default 2000 per parser), seed from `IKPATH_SEED`.

use std::path::Path as FsPath;

use ikpath::candidates::Availability;
use ikpath::path::{experiments, io};
use ikpath::report::Scenario;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

mod common;
use common::runner;

fn root() -> &'static FsPath {
    FsPath::new(env!("CARGO_MANIFEST_DIR"))
}

/// The contents of every file in `dir` (relative to the crate) with extension `ext`.
fn seeds_in(dir: &str, ext: &str) -> Vec<Vec<u8>> {
    let mut v: Vec<_> = std::fs::read_dir(root().join(dir))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == ext))
        .collect();
    v.sort();
    v.iter().map(|p| std::fs::read(p).unwrap()).collect()
}

/// One edit: at a position (a fraction of the length), delete, insert or overwrite a byte. The
/// inserted bytes favour the characters the formats are made of.
#[derive(Debug, Clone)]
enum Edit {
    Delete(f64),
    Insert(f64, u8),
    Replace(f64, u8),
}

fn byte() -> impl Strategy<Value = u8> {
    prop_oneof![
        3 => prop::sample::select(b"0123456789-+.eE,[]{}\"':=\n\r\t #nafiNI\\x".to_vec()),
        1 => any::<u8>(),
    ]
}

fn edits() -> impl Strategy<Value = Vec<Edit>> {
    prop::collection::vec(
        prop_oneof![
            (0.0..1.0f64).prop_map(Edit::Delete),
            (0.0..1.0f64, byte()).prop_map(|(p, b)| Edit::Insert(p, b)),
            (0.0..1.0f64, byte()).prop_map(|(p, b)| Edit::Replace(p, b)),
        ],
        1..6,
    )
}

fn apply(seed: &[u8], edits: &[Edit]) -> String {
    let mut v = seed.to_vec();
    for e in edits {
        let at = |p: f64, n: usize| ((p * n as f64) as usize).min(n);
        match *e {
            Edit::Delete(p) if !v.is_empty() => {
                let i = at(p, v.len() - 1);
                v.remove(i);
            }
            Edit::Delete(_) => {}
            Edit::Insert(p, b) => {
                let i = at(p, v.len());
                v.insert(i, b);
            }
            Edit::Replace(p, b) if !v.is_empty() => {
                let i = at(p, v.len() - 1);
                v[i] = b;
            }
            Edit::Replace(..) => {}
        }
    }
    String::from_utf8_lossy(&v).into_owned()
}

fn one_line(msg: &str, origin: &str) -> Result<(), TestCaseError> {
    prop_assert!(msg.starts_with(origin), "{}", msg);
    prop_assert!(!msg.contains('\n') && !msg.contains('\r'), "{:?}", msg);
    Ok(())
}

/// Runs `check` on mutations of `seeds`.
fn mutate(seeds: Vec<Vec<u8>>, check: impl Fn(&str) -> Result<(), TestCaseError>) {
    assert!(!seeds.is_empty());
    let n = seeds.len();
    runner(2000)
        .run(&(0..n, edits()), |(k, e)| check(&apply(&seeds[k], &e)))
        .unwrap();
}

#[test]
fn path_csv_mutations() {
    let mut seeds = seeds_in("tests/data/bad_paths", "csv");
    seeds.push(io::to_csv(&experiments::experiment(1, 12).unwrap()).into_bytes());
    mutate(seeds, |text| match io::parse_csv(text, "m.csv") {
        Ok(p) => {
            prop_assert!(p.len() >= 2);
            let back = io::parse_csv(&io::to_csv(&p), "b.csv").unwrap();
            prop_assert_eq!(back.len(), p.len());
            for (a, b) in p.poses().iter().zip(back.poses()) {
                prop_assert_eq!(a.position, b.position);
            }
            Ok(())
        }
        Err(e) => one_line(&e.to_string(), "m.csv:"),
    });
}

#[test]
fn path_json_mutations() {
    let mut seeds = seeds_in("tests/data/bad_paths", "json");
    seeds.push(io::to_json(&experiments::experiment(2, 4).unwrap()).into_bytes());
    mutate(seeds, |text| match io::parse_json(text, "m.json") {
        Ok(p) => {
            let back = io::parse_json(&io::to_json(&p), "b.json").unwrap();
            prop_assert_eq!(back.len(), p.len());
            for (a, b) in p.poses().iter().zip(back.poses()) {
                prop_assert_eq!(a.position, b.position);
            }
            Ok(())
        }
        Err(e) => one_line(&e.to_string(), "m.json:"),
    });
}

#[test]
fn availability_json_mutations() {
    let mut seeds = seeds_in("tests/data/bad_availability", "json");
    seeds.push(std::fs::read(root().join("baselines/data/table5.json")).unwrap());
    mutate(seeds, |text| match Availability::parse_json(text, "m.json") {
        Ok(a) => {
            prop_assert_eq!(Availability::parse_json(&a.to_json(), "b.json").unwrap(), a);
            Ok(())
        }
        Err(e) => one_line(&e.to_string(), "m.json: "),
    });
}

#[test]
fn scenario_toml_mutations() {
    let mut seeds = seeds_in("tests/data/bad_scenarios", "toml");
    seeds.extend(seeds_in("experiments", "toml"));
    mutate(seeds, |text| {
        match Scenario::from_toml_str(text, "no-such-dir/m.toml".as_ref()) {
            Ok(s) => {
                prop_assert!(!s.name.is_empty() && !s.strategies.is_empty());
                Ok(())
            }
            Err(e) => one_line(&e.to_string(), "no-such-dir/m.toml: "),
        }
    });
}
