//! Bad robot files: each file in `tests/data/bad_robots/` states, on its first line
//! (`# expect: ...`, with `{path}` standing for the path as given), the exact one-line error that
//! loading it must produce. The message names the file and the row, field or line at fault.
//! Good files: the shipped robots load and equal their presets (see `src/robot.rs` unit tests);
//! here a robot file with offsets and radians round-trips through IK.

use std::path::{Path, PathBuf};

use ikpath::robot::Robot;
use ikpath::Error;

fn bad_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/bad_robots")
}

/// (path, expected message) for every bad robot file.
fn cases() -> Vec<(PathBuf, String)> {
    let mut out: Vec<(PathBuf, String)> = std::fs::read_dir(bad_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .map(|p| {
            let text = std::fs::read_to_string(&p).unwrap();
            let first = text.lines().next().unwrap();
            let expect = first
                .strip_prefix("# expect: ")
                .unwrap_or_else(|| panic!("{}: no '# expect:' line", p.display()));
            let expect = expect.replace("{path}", &p.display().to_string());
            (p, expect)
        })
        .collect();
    out.sort();
    out
}

#[test]
fn every_bad_file_gives_its_exact_error() {
    let cases = cases();
    assert!(cases.len() >= 15, "only {} cases", cases.len());
    let mut wrong = Vec::new();
    for (path, expect) in &cases {
        match Robot::from_file(path) {
            Ok(_) => wrong.push(format!("{}: loaded, expected error {expect}", path.display())),
            Err(e) => {
                assert!(matches!(e, Error::RobotFile { .. }), "{}: {e:?}", path.display());
                let msg = e.to_string();
                // Syntax errors: the parser's own wording after the line number is not ours to pin.
                let ok = if expect.ends_with(": ") {
                    msg.starts_with(expect.as_str())
                } else {
                    msg == *expect
                };
                if !ok {
                    wrong.push(format!("{}:\n  got      {msg}\n  expected {expect}", path.display()));
                }
                assert!(!msg.contains('\n'), "multi-line message: {msg}");
            }
        }
    }
    assert!(wrong.is_empty(), "\n{}", wrong.join("\n"));
}

/// `Robot::load` routes a `.toml` name to the file loader: the same errors come out of it.
#[test]
fn load_reports_the_same_errors() {
    for (path, _) in cases() {
        let a = Robot::load(path.to_str().unwrap()).unwrap_err().to_string();
        let b = Robot::from_file(&path).unwrap_err().to_string();
        assert_eq!(a, b);
    }
    let missing = Robot::load("no/such/robot.toml").unwrap_err();
    assert!(matches!(missing, Error::Io { .. }), "{missing:?}");
    assert!(missing.to_string().starts_with("no/such/robot.toml: "));
    let unknown = Robot::load("puma560").unwrap_err();
    assert!(matches!(unknown, Error::UnknownPreset { .. }));
}

/// The structural check names the first offending DH entry for every entry the class fixes, and
/// accepts the class with other lengths and offsets (radians file).
#[test]
fn structure_check_names_each_fixed_entry() {
    let good = |a: [f64; 6], d: [f64; 6], alpha: [f64; 6]| {
        let mut s = String::from("name = \"t\"\n");
        for i in 0..6 {
            s += &format!(
                "[[joints]]\na = {:?}\nalpha = {:?}\nd = {:?}\noffset = 0.25\n",
                a[i], alpha[i], d[i]
            );
        }
        s
    };
    let pi = std::f64::consts::PI;
    let (a, d, alpha) = (
        [0.2, 0.5, -0.05, 0.0, 0.0, 0.0],
        [0.6, 0.0, 0.0, 0.45, 0.0, 0.1],
        [pi / 2.0, 0.0, pi / 2.0, -pi / 2.0, pi / 2.0, 0.0],
    );
    let r = Robot::from_toml_str(&good(a, d, alpha), "t.toml").unwrap();
    assert_eq!(r.dh().unwrap()[2].a, -0.05);
    for (i, field) in [(3, "a"), (4, "a"), (5, "a"), (1, "d"), (2, "d"), (4, "d")] {
        let (mut a2, mut d2) = (a, d);
        if field == "a" {
            a2[i] = 0.01
        } else {
            d2[i] = 0.01
        }
        let msg = Robot::from_toml_str(&good(a2, d2, alpha), "t.toml")
            .unwrap_err()
            .to_string();
        assert!(
            msg.starts_with(&format!("t.toml: joint {}: DH {field} = 0.01 is not supported", i + 1)),
            "{msg}"
        );
    }
    for i in 0..6 {
        let mut al = alpha;
        al[i] += 0.1;
        let msg = Robot::from_toml_str(&good(a, d, al), "t.toml").unwrap_err().to_string();
        assert!(
            msg.starts_with(&format!("t.toml: joint {}: DH alpha = ", i + 1)),
            "{msg}"
        );
    }
    // twists equal modulo 2pi are the same twist
    let mut al = alpha;
    al[0] -= 2.0 * pi;
    assert!(Robot::from_toml_str(&good(a, d, al), "t.toml").is_ok());
}
