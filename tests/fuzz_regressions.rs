//! Every input a fuzz target (`fuzz/`) ever failed on, kept in `tests/data/fuzz_regressions/` as
//! `<target>-<hash>.<ext>` (the raw bytes libFuzzer saved), replayed here under the target's own
//! property so that stable CI guards each fix: no panic, and an error is one line starting with the
//! file name. `fuzz/README.md` lists the findings.

use std::path::{Path, PathBuf};

use ikpath::candidates::Availability;
use ikpath::path::io::{parse_csv, parse_json};
use ikpath::report::Scenario;

fn files(target: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/fuzz_regressions");
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with(&format!("{target}-")))
        })
        .collect();
    v.sort();
    v
}

/// The targets' shared property on an error: one line, starting with `origin`.
fn one_line_naming(msg: &str, origin: &str) {
    assert!(msg.starts_with(origin), "{msg}");
    assert!(!msg.contains('\n') && !msg.contains('\r'), "{msg:?}");
}

fn text(p: &Path) -> String {
    String::from_utf8_lossy(&std::fs::read(p).unwrap()).into_owned()
}

#[test]
fn availability_json_findings() {
    let f = files("availability_json");
    assert!(f.len() >= 2);
    for p in f {
        match Availability::parse_json(&text(&p), "fuzz.json") {
            Ok(a) => assert_eq!(Availability::parse_json(&a.to_json(), "back.json").unwrap(), a),
            Err(e) => one_line_naming(&e.to_string(), "fuzz.json: "),
        }
    }
}

#[test]
fn path_findings() {
    for p in files("path_csv") {
        if let Err(e) = parse_csv(&text(&p), "fuzz.csv") {
            one_line_naming(&e.to_string(), "fuzz.csv:");
        }
    }
    for p in files("path_json") {
        if let Err(e) = parse_json(&text(&p), "fuzz.json") {
            one_line_naming(&e.to_string(), "fuzz.json:");
        }
    }
}

#[test]
fn scenario_toml_findings() {
    for p in files("scenario_toml") {
        if let Err(e) = Scenario::from_toml_str(&text(&p), "no-such-dir/fuzz.toml".as_ref()) {
            one_line_naming(&e.to_string(), "no-such-dir/fuzz.toml: ");
        }
    }
}

/// The robot file the `robot_availability` target writes from its input bytes (the same
/// construction, kept in step with `fuzz/fuzz_targets/robot_availability.rs`), and the joint values
/// it makes its first pose from.
fn robot_availability_case(data: &[u8]) -> (String, [f64; 6]) {
    let byte = |i: usize| data.get(i).copied().unwrap_or(0);
    let base = [
        (0.100, 90.0, 0.370),
        (0.300, 0.0, 0.0),
        (0.11136, 90.0, 0.0),
        (0.0, -90.0, 0.300),
        (0.0, 90.0, 0.0),
        (0.0, 0.0, 0.105),
    ];
    let mut text = String::from("name = \"fuzz\"\nangle_unit = \"degrees\"\n");
    let mut q = [0.0f64; 6];
    for (j, (a, alpha, d)) in base.iter().enumerate() {
        let b = |k: usize| byte(6 * j + k);
        let scale = 10f64.powi(i32::from(b(0) % 25) - 12);
        let offset = (f64::from(b(1)) - 128.0) * 11.25;
        let width = f64::from(b(2)) / 255.0 * 2000.0;
        let centre = (f64::from(b(3)) - 128.0) * 4.0;
        text.push_str(&format!(
            "[[joints]]\na = {:e}\nalpha = {alpha}\nd = {:e}\noffset = {offset}\n",
            a * scale,
            d * scale
        ));
        match b(4) % 8 {
            0 => {}
            1 => text.push_str(&format!("max = {centre}\n")),
            _ => text.push_str(&format!(
                "min = {}\nmax = {}\n",
                centre - width / 2.0,
                centre + width / 2.0
            )),
        }
        q[j] = (centre + (f64::from(b(5)) / 255.0 - 0.5) * width).to_radians();
    }
    (text, q)
}

/// A pose made by FK from joint values inside the limits is available: limits that lie outside
/// `(-pi, pi]` (here joint 3 within [-387.8, -372.2] degrees) hold the wrapped IK value as a copy one
/// turn away. Found by `robot_availability`: the copy was looked for only in ranges wider than 2pi.
#[test]
fn robot_availability_findings() {
    use ikpath::candidates::CandidateSet;
    use ikpath::robot::{LimitSet, Robot};
    let f = files("robot_availability");
    assert!(!f.is_empty());
    for p in f {
        let (text, q) = robot_availability_case(&std::fs::read(&p).unwrap());
        let origin = p.display().to_string();
        match Robot::from_toml_str(&text, &origin) {
            Err(e) => one_line_naming(&e.to_string(), &origin),
            Ok(robot) => {
                assert!(
                    robot.within_limits(&q, LimitSet::Table1),
                    "{origin}: the case is in the limits"
                );
                let pose = ikpath::kinematics::fk(&robot, &q).unwrap();
                let path = ikpath::path::ToolPath::new("fuzz", vec![pose, pose]).unwrap();
                for set in [CandidateSet::Paper4, CandidateSet::All8] {
                    let av = Availability::compute(&robot, &path, LimitSet::Table1, set).unwrap();
                    let found = av.points()[0].iter().any(|c| {
                        let cq = c.q.unwrap();
                        cq.iter().zip(q).all(|(a, b)| (ikpath::robot::wrap(a - b)).abs() < 1e-9)
                            && robot.within_limits(&cq, LimitSet::Table1)
                    });
                    // With 4 candidates only the 4 noflip configurations count: the FK joints are
                    // one of them here (q5 > 0 after wrapping).
                    assert!(
                        found,
                        "{origin}: {set:?}: the FK joints are not among {:?}",
                        av.points()[0]
                    );
                }
            }
        }
    }
}
