//! `ikpath smooth --format ros` against the ROS 2 message definitions: the JSON and YAML documents
//! are checked by a small validator over the `.msg` files in `tests/data/ros/` (every field of
//! every message present with its type, no unknown field, integers in their type's range,
//! `nanosec` in `[0, 1e9)`, floats written as floats, as ROS's Python message types require), and
//! read back against the CSV of the same trajectory: the same samples, positions to 1e-12, times
//! to the nearest nanosecond.

#[path = "common/cli.rs"]
mod cli;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde_json::Value;

use cli::{ikpath, tmp};

// ---------------------------------------------------------------------------------------------
// The message definitions and the validator

/// One field of a `.msg` file: `TYPE NAME`.
#[derive(Debug, Clone)]
struct Field {
    ty: String,
    name: String,
}

fn msg_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/ros")
}

/// The fields of `pkg/msg/Name.msg`, in order (comments, blank lines and constants skipped).
fn fields(pkg: &str, name: &str) -> Vec<Field> {
    let file = msg_dir().join(pkg).join("msg").join(format!("{name}.msg"));
    let text = std::fs::read_to_string(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
    text.lines()
        .map(|l| l.split('#').next().unwrap().trim())
        .filter(|l| !l.is_empty() && !l.contains('='))
        .map(|l| {
            let mut w = l.split_whitespace();
            Field {
                ty: w.next().unwrap().to_string(),
                name: w
                    .next()
                    .unwrap_or_else(|| panic!("{}: {l}", file.display()))
                    .to_string(),
            }
        })
        .collect()
}

/// The array part of a type: `T[]` any length, `T[N]` exactly N, `T[<=N]` at most N.
enum Len {
    Scalar,
    Any,
    Exactly(usize),
    AtMost(usize),
}

fn split_array(ty: &str) -> (&str, Len) {
    match ty.find('[') {
        None => (ty, Len::Scalar),
        Some(i) => {
            let inner = &ty[i + 1..ty.len() - 1];
            let len = if inner.is_empty() {
                Len::Any
            } else if let Some(n) = inner.strip_prefix("<=") {
                Len::AtMost(n.parse().unwrap())
            } else {
                Len::Exactly(inner.parse().unwrap())
            };
            (&ty[..i], len)
        }
    }
}

/// The range of an integer type, `None` for other types.
fn int_range(ty: &str) -> Option<(i128, i128)> {
    let bits = |s: &str| s.parse::<u32>().ok();
    if let Some(b) = ty.strip_prefix("uint").and_then(bits) {
        return Some((0, (1i128 << b) - 1));
    }
    if let Some(b) = ty.strip_prefix("int").and_then(bits) {
        return Some((-(1i128 << (b - 1)), (1i128 << (b - 1)) - 1));
    }
    match ty {
        "byte" | "char" => Some((0, 255)),
        _ => None,
    }
}

/// Checks `v` against the type `ty` (`pkg` resolves unqualified message names); `at` names the
/// place in errors.
fn check(v: &Value, ty: &str, pkg: &str, at: &str) -> Result<(), String> {
    let (base, len) = split_array(ty);
    match len {
        Len::Scalar => check_scalar(v, base, pkg, at),
        len => {
            let items = v
                .as_array()
                .ok_or_else(|| format!("{at}: expected an array of {base}, got {v}"))?;
            match len {
                Len::Exactly(n) if items.len() != n => {
                    return Err(format!("{at}: {} items, the type wants {n}", items.len()))
                }
                Len::AtMost(n) if items.len() > n => {
                    return Err(format!("{at}: {} items, the type allows {n}", items.len()))
                }
                _ => {}
            }
            for (i, item) in items.iter().enumerate() {
                check_scalar(item, base, pkg, &format!("{at}[{i}]"))?;
            }
            Ok(())
        }
    }
}

fn check_scalar(v: &Value, ty: &str, pkg: &str, at: &str) -> Result<(), String> {
    if let Some((lo, hi)) = int_range(ty) {
        let n = match v {
            Value::Number(n) if !n.is_f64() => n.as_i64().map(i128::from).or(n.as_u64().map(i128::from)),
            _ => None,
        }
        .ok_or_else(|| format!("{at}: expected an integer ({ty}), got {v}"))?;
        if n < lo || n > hi {
            return Err(format!("{at}: {n} is outside {ty}'s range [{lo}, {hi}]"));
        }
        return Ok(());
    }
    match ty {
        "float32" | "float64" => match v {
            // ROS's Python message types take floats only: `1` for a float64 is refused
            Value::Number(n) if n.is_f64() => Ok(()),
            _ => Err(format!("{at}: expected a float ({ty}), got {v}")),
        },
        "bool" => v
            .as_bool()
            .map(|_| ())
            .ok_or_else(|| format!("{at}: expected a bool, got {v}")),
        "string" | "wstring" => v
            .as_str()
            .map(|_| ())
            .ok_or_else(|| format!("{at}: expected a string, got {v}")),
        _ => {
            let (p, name) = ty.split_once('/').unwrap_or((pkg, ty));
            check_message(v, p, name, at)
        }
    }
}

fn check_message(v: &Value, pkg: &str, name: &str, at: &str) -> Result<(), String> {
    let obj = v
        .as_object()
        .ok_or_else(|| format!("{at}: expected a {pkg}/{name} object, got {v}"))?;
    let fs = fields(pkg, name);
    for key in obj.keys() {
        if !fs.iter().any(|f| &f.name == key) {
            return Err(format!("{at}: unknown field {key} in {pkg}/{name}"));
        }
    }
    for f in &fs {
        let sub = if at.is_empty() {
            f.name.clone()
        } else {
            format!("{at}.{}", f.name)
        };
        let value = obj
            .get(&f.name)
            .ok_or_else(|| format!("{sub}: missing ({pkg}/{name} field {} {})", f.ty, f.name))?;
        check(value, &f.ty, pkg, &sub)?;
    }
    // the ranges the definitions state in words
    if pkg == "builtin_interfaces" && (name == "Time" || name == "Duration") {
        let ns = obj["nanosec"].as_u64().unwrap();
        if ns >= 1_000_000_000 {
            return Err(format!("{at}.nanosec: {ns} is outside [0, 1e9)"));
        }
    }
    Ok(())
}

/// A whole document: the schema, then what a trajectory controller needs of its content.
fn check_trajectory(doc: &Value) -> Result<(), String> {
    check_message(doc, "trajectory_msgs", "JointTrajectory", "")?;
    let joints = doc["joint_names"].as_array().unwrap().len();
    let mut last: Option<i128> = None;
    for (k, p) in doc["points"].as_array().unwrap().iter().enumerate() {
        for f in ["positions", "velocities", "accelerations"] {
            let n = p[f].as_array().unwrap().len();
            if n != joints {
                return Err(format!("points[{k}].{f}: {n} values for {joints} joints"));
            }
        }
        let t = nanos(&p["time_from_start"]);
        if last.is_some_and(|l| t <= l) {
            return Err(format!("points[{k}].time_from_start: not after the previous point's"));
        }
        last = Some(t);
    }
    Ok(())
}

fn nanos(d: &Value) -> i128 {
    i128::from(d["sec"].as_i64().unwrap()) * 1_000_000_000 + i128::from(d["nanosec"].as_u64().unwrap())
}

// ---------------------------------------------------------------------------------------------
// The documents of the command line

/// The flags of one trajectory: a preset on its own limits, a path with a reconfiguration.
const FLAGS: [&str; 8] = [
    "smooth",
    "--robot",
    "abb-irb2400-10",
    "--experiment",
    "3",
    "--points",
    "200",
    "--json",
];

fn smooth_to(out: &Path, format: &str) {
    let mut args: Vec<String> = FLAGS.iter().map(|s| s.to_string()).collect();
    args.extend([
        "--format".into(),
        format.into(),
        "--out".into(),
        out.to_string_lossy().into_owned(),
    ]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let (code, _, err) = ikpath(&args);
    assert_eq!(code, 0, "{args:?}: {err}");
}

fn read_doc(file: &Path) -> Value {
    let text = std::fs::read_to_string(file).unwrap();
    match file.extension().and_then(|e| e.to_str()) {
        Some("yaml") | Some("yml") => serde_norway::from_str(&text).unwrap(),
        _ => serde_json::from_str(&text).unwrap(),
    }
}

/// The CSV rows: time, then 18 numbers (q, qd, qdd).
fn read_csv(file: &Path) -> Vec<(f64, Vec<f64>)> {
    let text = std::fs::read_to_string(file).unwrap();
    let mut lines = text.lines();
    assert!(lines.next().unwrap().starts_with("time,q1,"));
    lines
        .map(|l| {
            let cells: Vec<&str> = l.split(',').collect();
            let nums: Vec<f64> = cells[..19].iter().map(|c| c.parse().unwrap()).collect();
            (nums[0], nums[1..].to_vec())
        })
        .collect()
}

#[test]
fn json_and_yaml_documents_satisfy_the_message_definitions() {
    for name in ["traj.json", "traj.yaml", "traj.yml", "traj.ros"] {
        let file = tmp(name);
        smooth_to(&file, "ros");
        let doc = read_doc(&file);
        if let Err(e) = check_trajectory(&doc) {
            panic!("{name}: {e}");
        }
        let names: Vec<&str> = doc["joint_names"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_str().unwrap())
            .collect();
        assert_eq!(
            names,
            ["joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6"],
            "{name}: a preset names no joints"
        );
        assert_eq!(doc["header"]["frame_id"], "", "{name}");
        assert_eq!(
            nanos(&doc["header"]["stamp"]),
            0,
            "{name}: stamp zero, start on receipt"
        );
        let first = &doc["points"][0];
        assert_eq!(
            nanos(&first["time_from_start"]),
            0,
            "{name}: the first point is the start, at 0"
        );
        for f in ["velocities", "accelerations"] {
            assert!(
                first[f].as_array().unwrap().iter().all(|v| v.as_f64().unwrap() == 0.0),
                "{name}: at rest at the start"
            );
        }
    }
}

#[test]
fn documents_read_back_to_the_csv_of_the_same_trajectory() {
    let csv = tmp("same.csv");
    smooth_to(&csv, "csv");
    let rows = read_csv(&csv);
    assert!(rows.len() > 100, "{} samples", rows.len());
    for name in ["same.json", "same.yaml"] {
        let file = tmp(name);
        smooth_to(&file, "ros");
        let doc = read_doc(&file);
        let points = doc["points"].as_array().unwrap();
        assert_eq!(points.len(), rows.len(), "{name}: one point per CSV sample");
        for (k, (p, (t, values))) in points.iter().zip(&rows).enumerate() {
            let got: Vec<f64> = ["positions", "velocities", "accelerations"]
                .iter()
                .flat_map(|f| p[*f].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()))
                .collect();
            for (j, (a, b)) in got.iter().zip(values).enumerate() {
                assert!(
                    (a - b).abs() <= 1e-12,
                    "{name}: point {k} value {j}: {a} vs the CSV's {b}"
                );
            }
            // the nearest nanosecond: within half a nanosecond of the CSV's time (and so within 1)
            let ns = nanos(&p["time_from_start"]) as f64;
            assert!(
                (ns - t * 1e9).abs() <= 0.5 + 1e-6,
                "{name}: point {k}: {ns} ns for {t} s"
            );
        }
    }
}

#[test]
fn yaml_numbers_are_read_as_numbers_by_yaml_1_1_readers() {
    // PyYAML (YAML 1.1, what ros2 and rosidl_runtime_py read with) takes `1e-5` or `1` for a
    // string or an int; a float needs a point and, with an exponent, its sign
    let file = tmp("yaml11.yaml");
    smooth_to(&file, "ros");
    let text = std::fs::read_to_string(&file).unwrap();
    let yaml11_float = |s: &str| {
        let s = s.strip_prefix('-').unwrap_or(s);
        let (mantissa, exponent) = match s.split_once(['e', 'E']) {
            Some((m, e)) => (m, Some(e)),
            None => (s, None),
        };
        let digits = |x: &str| !x.is_empty() && x.chars().all(|c| c.is_ascii_digit());
        let mantissa_ok = mantissa
            .split_once('.')
            .is_some_and(|(a, b)| digits(a) && (b.is_empty() || digits(b)));
        let exponent_ok = exponent.map_or(true, |e| e.len() > 1 && e.starts_with(['-', '+']) && digits(&e[1..]));
        mantissa_ok && exponent_ok
    };
    let mut floats = 0;
    for line in text.lines() {
        if let Some((_, list)) = line.split_once(": [") {
            for item in list.trim_end_matches(']').split(", ").filter(|s| !s.is_empty()) {
                assert!(yaml11_float(item), "{item:?} is not a YAML 1.1 float: {line}");
                floats += 1;
            }
        }
    }
    assert!(floats > 1000, "{floats} floats checked");
}

#[test]
fn the_validator_refuses_what_ros_would_refuse() {
    let file = tmp("valid.json");
    smooth_to(&file, "ros");
    let good = read_doc(&file);
    check_trajectory(&good).unwrap();
    let broken = |f: &dyn Fn(&mut Value)| {
        let mut d = good.clone();
        f(&mut d);
        check_trajectory(&d)
    };
    type Breakage = Box<dyn Fn(&mut Value)>;
    let cases: Vec<(&str, Breakage)> = vec![
        (
            "unknown field",
            Box::new(|d| d["points"][3]["jerks"] = Value::from(vec![0.0; 6])),
        ),
        (
            "missing",
            Box::new(|d| {
                d["header"].as_object_mut().unwrap().remove("frame_id");
            }),
        ),
        (
            "expected a float",
            Box::new(|d| d["points"][0]["positions"][2] = Value::from(1)),
        ),
        (
            "expected a float",
            Box::new(|d| d["points"][0]["velocities"][2] = Value::from("0.0")),
        ),
        (
            "outside [0, 1e9)",
            Box::new(|d| d["points"][1]["time_from_start"]["nanosec"] = Value::from(1_000_000_000u64)),
        ),
        (
            "outside int32",
            Box::new(|d| d["points"][1]["time_from_start"]["sec"] = Value::from(1u64 << 31)),
        ),
        (
            "outside uint32",
            Box::new(|d| d["header"]["stamp"]["nanosec"] = Value::from(-1)),
        ),
        (
            "values for 6 joints",
            Box::new(|d| {
                d["points"][5]["accelerations"].as_array_mut().unwrap().pop();
            }),
        ),
        (
            "not after",
            Box::new(|d| d["points"][7]["time_from_start"] = d["points"][6]["time_from_start"].clone()),
        ),
        ("expected a string", Box::new(|d| d["joint_names"][0] = Value::from(1))),
    ];
    for (want, f) in &cases {
        match broken(f.as_ref()) {
            Ok(()) => panic!("a document with {want} passed"),
            Err(e) => assert!(e.contains(want.trim_start_matches("outside ")), "{want}: {e}"),
        }
    }
}

#[test]
fn the_message_definitions_are_read_as_ros_writes_them() {
    let point: BTreeMap<String, String> = fields("trajectory_msgs", "JointTrajectoryPoint")
        .into_iter()
        .map(|f| (f.name, f.ty))
        .collect();
    assert_eq!(point.len(), 5, "{point:?}");
    assert_eq!(point["positions"], "float64[]");
    assert_eq!(point["time_from_start"], "builtin_interfaces/Duration");
    assert_eq!(int_range("uint32"), Some((0, u32::MAX as i128)));
    assert_eq!(int_range("int32"), Some((i32::MIN as i128, i32::MAX as i128)));
    assert!(matches!(split_array("float64[6]"), ("float64", Len::Exactly(6))));
}

#[test]
fn ros_format_needs_an_output_file_of_its_own_kind() {
    let (code, _, err) = ikpath(&[
        "smooth",
        "--robot",
        "abb-irb2400-10",
        "--experiment",
        "1",
        "--points",
        "20",
        "--format",
        "ros",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--out"), "{err}");
    let csv = tmp("wrong.csv");
    let (code, _, err) = ikpath(&[
        "smooth",
        "--robot",
        "abb-irb2400-10",
        "--experiment",
        "1",
        "--points",
        "20",
        "--format",
        "ros",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--out") && err.contains(".yaml") && err.lines().count() == 1,
        "{err}"
    );
    assert!(!csv.exists(), "nothing written");
}

#[test]
fn a_urdf_robot_names_the_joints_of_its_document() {
    use ikpath::ros::JointTrajectory;
    use ikpath::trajectory::{Sample, SegmentId};
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/urdf/kuka-kr6-r700-sixx.urdf");
    let robot = ikpath::robot::Robot::load(file.to_str().unwrap()).unwrap();
    // the URDF's revolute joints, read here from the XML text, in the order of the chain
    let text = std::fs::read_to_string(&file).unwrap();
    let urdf_names: Vec<&str> = text
        .split("<joint name=\"")
        .skip(1)
        .filter(|s| s.contains("type=\"revolute\"") && s.find("type=\"revolute\"") < s.find('>'))
        .map(|s| &s[..s.find('"').unwrap()])
        .collect();
    assert_eq!(urdf_names.len(), 6, "{urdf_names:?}");
    assert_eq!(robot.joint_names().to_vec(), urdf_names);
    let at = |time: f64| Sample {
        time,
        q: [0.0; 6],
        qd: [0.0; 6],
        qdd: [0.0; 6],
        segment: SegmentId::Track(1),
    };
    let doc = JointTrajectory::from_samples(robot.joint_names(), &[at(0.0), at(0.5)]).unwrap();
    let v = serde_json::to_value(&doc).unwrap();
    check_trajectory(&v).unwrap();
    assert_eq!(v["joint_names"][0], urdf_names[0]);
}
