//! Strict and bounded input: every reader accepts a byte-order mark, refuses repeated keys and
//! unknown fields, checks what it can recompute, and refuses numbers that would size an allocation
//! or a loop beyond the caps of `ikpath::limits` before allocating; every message is one line of at
//! most `tol::MAX_MESSAGE_CHARS` characters naming the file, line, field or flag.
//! (The bad-file corpus with exact messages is `bad_inputs.rs` / `robot_files.rs`.)

use std::path::{Path, PathBuf};
use std::process::Command;

use ikpath::candidates::Availability;
use ikpath::path::{experiments::experiment, io};
use ikpath::report::Scenario;
use ikpath::robot::{JointLimit, LimitSet, Robot};
use ikpath::survey::{survey_position, Axis, Shard, SurveyResult, SurveySettings};
use ikpath::tol::MAX_MESSAGE_CHARS;

const BOM: &str = "\u{feff}";

fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_ikpath"));
    c.current_dir(env!("CARGO_MANIFEST_DIR"));
    c
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ikpath-strict-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs the binary, expects exit 2 and a one-line message containing every needle.
fn fails_with(args: &[&str], needles: &[&str]) -> String {
    let o = bin().args(args).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    assert!(
        err.trim_end().chars().count() <= MAX_MESSAGE_CHARS,
        "{args:?}: {} chars",
        err.len()
    );
    for n in needles {
        assert!(err.contains(n), "{args:?}: '{n}' not in {err}");
    }
    err
}

fn small_grid() -> SurveySettings {
    let mut s = SurveySettings::default();
    (s.x, s.y, s.z) = (Axis::new(0.3, 0.6, 4), Axis::new(-0.2, 0.2, 3), Axis::new(0.2, 0.6, 3));
    s
}

#[test]
fn a_byte_order_mark_is_accepted_by_every_reader() {
    let p = experiment(1, 20).unwrap();
    let csv = io::to_csv(&p);
    assert_eq!(
        io::parse_csv(&format!("{BOM}{csv}"), "p.csv").unwrap(),
        io::parse_csv(&csv, "p.csv").unwrap()
    );
    let json = io::to_json(&p);
    assert_eq!(
        io::parse_json(&format!("{BOM}{json}"), "p.json").unwrap(),
        io::parse_json(&json, "p.json").unwrap()
    );
    let av = r#"{"points": 4, "runs": {"1": [[1, 2]]}}"#;
    assert_eq!(
        Availability::parse_json(&format!("{BOM}{av}"), "a.json").unwrap(),
        Availability::parse_json(av, "a.json").unwrap()
    );
    let sc = "name = \"x\"\n[path]\nexperiment = 1\npoints = 20\n";
    assert_eq!(
        Scenario::from_toml_str(&format!("{BOM}{sc}"), "s.toml".as_ref())
            .unwrap()
            .name,
        "x"
    );
    let robot = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/akb-irv1.toml")).unwrap();
    assert_eq!(
        Robot::from_toml_str(&format!("{BOM}{robot}"), "r.toml").unwrap().dh(),
        Robot::akb_irv1().dh()
    );
    let shard = serde_json::to_string(&survey_position(&Robot::akb_irv1(), &small_grid()).unwrap()).unwrap();
    assert!(SurveyResult::from_json_str(&format!("{BOM}{shard}"), "s.json").is_ok());
    // Through the files and the binary: a BOM CSV is not "a missing header".
    let d = scratch("bom");
    let f = d.join("bom.csv");
    std::fs::write(&f, format!("{BOM}{csv}")).unwrap();
    assert_eq!(io::read(&f).unwrap().len(), 20);
    let o = bin()
        .args(["availability", "--limits", "survey", "--path"])
        .arg(&f)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn unbounded_streams_are_refused_at_once() {
    #[cfg(target_os = "linux")]
    {
        fails_with(
            &["plan", "--strategy", "exact", "--path", "/dev/zero"],
            &["/dev/zero", "NUL"],
        );
        fails_with(
            &["plan", "--strategy", "exact", "--availability", "/dev/zero"],
            &["/dev/zero", "NUL"],
        );
        fails_with(&["run", "/dev/zero", "--out", "/nonexistent-dir/x"], &["/dev/zero"]);
        fails_with(
            &["fk", "--robot", "/dev/zero", "--joints", "0", "0", "0", "0", "0", "0"],
            &["/dev/zero"],
        );
        let e = io::read("/dev/urandom").unwrap_err().to_string();
        assert!(e.contains("/dev/urandom"), "{e}");
    }
}

#[test]
fn survey_shards_refuse_repeats_unknown_fields_and_tampering() {
    let r = survey_position(&Robot::akb_irv1(), &small_grid()).unwrap();
    let text = serde_json::to_string(&r).unwrap();
    assert_eq!(SurveyResult::from_json_str(&text, "s.json").unwrap(), r);
    let e = |t: &str| SurveyResult::from_json_str(t, "s.json").unwrap_err().to_string();
    // A label given twice in a counts map (serde keeps the last one of a map silently).
    let twice = text.replacen("\"branches\":{\"1\":", "\"branches\":{\"1\":0,\"1\":", 1);
    assert_ne!(twice, text);
    assert!(e(&twice).contains("given twice"), "{}", e(&twice));
    // A field given twice, and an unknown field.
    let dup = text.replacen("\"culled\":", "\"culled\":0,\"culled\":", 1);
    assert!(e(&dup).contains("duplicate field"), "{}", e(&dup));
    let unknown = text.replacen("{\"kind\":", "{\"colour\":1,\"kind\":", 1);
    assert!(e(&unknown).contains("unknown field"), "{}", e(&unknown));
    // A tampered `computed`, `culled`, or a point moved to another shard.
    let computed = text.replace(
        &format!("\"computed\":{}", r.computed),
        &format!("\"computed\":{}", r.computed + 1),
    );
    assert!(e(&computed).starts_with("s.json: computed = "), "{}", e(&computed));
    let culled = text.replace(
        &format!("\"culled\":{}", r.culled),
        &format!("\"culled\":{}", r.computed + 1),
    );
    assert!(e(&culled).contains("culled"), "{}", e(&culled));
    let half = survey_position(
        &Robot::akb_irv1(),
        &small_grid().with_shard(Shard { index: 1, count: 2 }),
    )
    .unwrap();
    let mut moved = half.clone();
    moved.points[0].index += 1;
    let moved = serde_json::to_string(&moved).unwrap();
    assert!(e(&moved).contains("not in shard 1/2"), "{}", e(&moved));
}

#[test]
fn merge_names_the_shard_file_and_the_differing_field() {
    let d = scratch("merge");
    let write = |name: &str, s: &SurveySettings| {
        let r = survey_position(&Robot::akb_irv1(), s).unwrap();
        let f = d.join(name);
        std::fs::write(&f, serde_json::to_string(&r).unwrap()).unwrap();
        f
    };
    let a = write("a.json", &small_grid().with_shard(Shard { index: 1, count: 2 }));
    let mut other = small_grid().with_shard(Shard { index: 2, count: 2 });
    other.z = Axis::new(0.2, 0.6, 4);
    let b = write("b.json", &other);
    let c = write("c.json", &small_grid().with_shard(Shard { index: 1, count: 3 }));
    let a2 = write("a2.json", &small_grid().with_shard(Shard { index: 1, count: 2 }));
    let s = |p: &Path| p.display().to_string();
    fails_with(
        &["survey", "merge", &s(&a), &s(&b)],
        &["b.json", "settings.z", "a.json"],
    );
    fails_with(&["survey", "merge", &s(&a), &s(&c)], &["c.json", "settings.shard"]);
    fails_with(
        &["survey", "merge", &s(&a), &s(&a2)],
        &["a2.json", "given twice", "a.json"],
    );
    fails_with(&["survey", "merge", &s(&a)], &["shard 2/2 is missing"]);
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn shard_counts_beyond_the_grid_are_refused_before_any_work() {
    let grid = [
        "--limits", "survey", "--x", "0.3", "0.6", "4", "--y", "-0.2", "0.2", "3", "--z", "0.2", "0.6", "3",
    ];
    for shard in ["1/18446744073709551615", "1/1099511627776", "1/37"] {
        let mut args = vec!["survey", "position", "--quiet", "--shard", shard];
        args.extend(grid);
        fails_with(&args, &["shard", shard]);
    }
    let mut args = vec!["survey", "position", "--quiet", "--shard", "36/36"];
    args.extend(grid);
    assert!(bin().args(&args).output().unwrap().status.success());
    // The full survey's orientation grid: a product beyond the cap is refused, not overflowed.
    fails_with(
        &[
            "survey", "full", "--quiet", "--roll", "0", "1", "4000000", "--pitch", "0", "1", "4000000",
        ],
        &["orientations"],
    );
}

#[test]
fn plan_files_are_read_strictly() {
    let d = scratch("plan-file");
    let plan = d.join("plan.json");
    let o = bin()
        .args([
            "plan",
            "--experiment",
            "1",
            "--points",
            "20",
            "--limits",
            "survey",
            "--strategy",
            "exact",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(o.status.success());
    let good = String::from_utf8(o.stdout).unwrap();
    let smooth = |text: &str| {
        std::fs::write(&plan, text).unwrap();
        let p = plan.display().to_string();
        vec![
            "smooth".to_string(),
            "--experiment".into(),
            "1".into(),
            "--points".into(),
            "20".into(),
            "--limits".into(),
            "survey".into(),
            "--plan".into(),
            p,
        ]
    };
    let run = |args: Vec<String>| bin().args(&args).output().unwrap();
    assert!(
        run(smooth(&format!("{BOM}{good}"))).status.success(),
        "a BOM plan file is read"
    );
    for (text, needle) in [
        (
            good.replacen("\"strategy\": \"exact\"", "\"strategy\": \"bogus\"", 1),
            "bogus",
        ),
        (good.replacen('{', "{\"colour\": 1,", 1), "colour"),
        (
            good.replacen("\"points\": 20", "\"points\": 20, \"points\": 20", 1),
            "duplicate field",
        ),
    ] {
        assert_ne!(text, good);
        let args = smooth(&text);
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        fails_with(&refs, &["plan.json", needle]);
    }
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn numbers_that_size_work_are_refused() {
    fails_with(
        &[
            "smooth",
            "--experiment",
            "1",
            "--points",
            "20",
            "--limits",
            "survey",
            "--rate",
            "1e300",
        ],
        &["rate", "samples"],
    );
    fails_with(
        &["availability", "--experiment", "1", "--points", "1000000000000"],
        &["points"],
    );
}

#[test]
fn nearest_on_published_availability_is_refused_before_reading() {
    // The file does not even exist: the refusal comes first, without reading (or allocating).
    fails_with(
        &["plan", "--availability", "/no/such/file.json", "--strategy", "nearest"],
        &["nearest", "joint values", "--availability"],
    );
}

#[test]
fn an_infinite_time_step_names_the_scenario_file_and_line() {
    let d = scratch("time-step");
    let f = d.join("slow.toml");
    std::fs::write(
        &f,
        "name = \"slow\"\nlimits = \"survey\"\n[path]\nexperiment = 1\npoints = 20\n[timing]\ntool_speed = 1e-310\n",
    )
    .unwrap();
    let out = d.join("out");
    fails_with(
        &["run", &f.display().to_string(), "--out", &out.display().to_string()],
        &["slow.toml", "line 6", "timing.tool_speed", "inf"],
    );
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn long_values_are_shortened_and_messages_stay_one_line() {
    let d = scratch("long");
    let label = "z".repeat(1_000_000);
    let f = d.join("long.json");
    std::fs::write(&f, format!("{{\"points\": 3, \"runs\": {{\"{label}\": [[1, 2]]}}}}")).unwrap();
    let e = Availability::read_json(&f).unwrap_err().to_string();
    assert!(
        e.chars().count() <= MAX_MESSAGE_CHARS && e.starts_with(&f.display().to_string()),
        "{e}"
    );
    fails_with(
        &[
            "plan",
            "--strategy",
            "paper",
            "--availability",
            &f.display().to_string(),
        ],
        &["long.json"],
    );
    let zeros = d.join("zeros.csv");
    std::fs::write(
        &zeros,
        format!("x,y,z,roll,pitch,yaw\n0,0,0,0,0,0\n0,0,{}x,0,0,0\n", "0".repeat(425)),
    )
    .unwrap();
    fails_with(
        &["availability", "--path", &zeros.display().to_string()],
        &["zeros.csv:3:3"],
    );
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn wide_limits_get_every_copy_inside_them() {
    let akb = Robot::akb_irv1();
    let mut limits = *akb.limits();
    limits[5] = JointLimit {
        min: (-1000f64).to_radians(),
        max: 1000f64.to_radians(),
    };
    let wide = Robot::new("wide", "test", *akb.dh().unwrap(), limits, Default::default()).unwrap();
    // q6 = 3.0: the copies 3 + 2pi k inside +-17.45 rad are k = -3..=2, six of them.
    let q = [0.1, 0.2, -0.3, 0.4, 0.5, 3.0];
    let copies = ikpath::kinematics::expand_copies(&wide, LimitSet::Table1, &q);
    assert_eq!(copies.len(), 6, "{copies:?}");
    for c in &copies {
        assert!(wide.within_limits(c, LimitSet::Table1));
        assert!((ikpath::robot::wrap(c[5]) - 3.0).abs() < 1e-12);
    }
    // Three such joints are refused at construction, naming the first of them.
    let mut three = limits;
    three[0] = limits[5];
    three[3] = limits[5];
    let e = Robot::new("wide3", "test", *akb.dh().unwrap(), three, Default::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("joint 1 limits") && e.contains("MAX_CANDIDATES_PER_POINT"),
        "{e}"
    );
}

#[test]
fn a_robot_with_a_badly_scaled_length_is_refused_not_silently_wrong() {
    let akb = Robot::akb_irv1();
    let mut dh = *akb.dh().unwrap();
    dh[1].a = 1e100;
    let e = Robot::new("big", "test", dh, *akb.limits(), Default::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("joint 2 a = 1e100"), "{e}");
    // A robot at the edge of the accepted scale still reproduces its poses.
    let mut dh = *akb.dh().unwrap();
    for r in &mut dh {
        r.a *= 1000.0;
        r.d *= 1000.0;
    }
    let big = Robot::new("big", "test", dh, *akb.limits(), Default::default()).unwrap();
    let q = [0.1, 0.2, -0.3, 0.4, 0.5, -0.6];
    let pose = ikpath::kinematics::fk(&big, &q).unwrap();
    let sols = ikpath::kinematics::ik(&big, &pose).unwrap();
    assert!(sols
        .solutions
        .iter()
        .flatten()
        .any(|s| s.q.iter().zip(q).all(|(a, b)| (a - b).abs() < 1e-9)));
}

#[test]
fn suite_sizes_are_refused_before_allocation() {
    for (src, needle) in [
        (
            "random_availability = { seed = 1, count = 1000000000, points = 10 }",
            "MAX_SUITE_COUNT",
        ),
        (
            "random = { seed = 1, count = 100000, quick_count = 1, points = 10000 }",
            "MAX_SUITE_POINTS",
        ),
        (
            "random_availability = { seed = 18446744073709551615, count = 3, points = 10 }",
            "",
        ),
    ] {
        let text = format!("name = \"x\"\n[path]\n{src}\n");
        match Scenario::from_toml_str(&text, "x.toml".as_ref()) {
            Err(e) => assert!(!needle.is_empty() && e.to_string().contains(needle), "{e}"),
            Ok(s) => {
                assert!(needle.is_empty(), "{src} accepted");
                // seed + k wraps instead of overflowing.
                let r = ikpath::report::run_scenario(&s, &Default::default()).unwrap();
                assert!(matches!(r.outcome, ikpath::report::Outcome::Suite(_)));
            }
        }
    }
}

#[test]
fn a_path_file_with_more_lines_than_points_is_refused_before_parsing() {
    let text = format!("x,y,z,roll,pitch,yaw\n{}", "\n".repeat(ikpath::tol::MAX_POINTS + 1));
    let e = io::parse_csv(&text, "many.csv").unwrap_err().to_string();
    assert!(e.starts_with("many.csv:") && e.contains("MAX_POINTS"), "{e}");
}
