//! Robot kinds other than ikpath's TOML: ROS-Industrial opw_kinematics YAML and URDF.
//!
//! Good files load into the same robot as the preset of the same arm (FK equal on random joints,
//! IK equal slot by slot, so the labels agree), and also agree with rs-opw-kinematics' `forward`
//! for that arm's constructor (an implementation independent of ikpath's loaders). A URDF's tool
//! link and base placement are respected (a cell URDF: FK = mount * preset FK * TCP). Every preset
//! survives the trip through a URDF written from its geometry. Bad files (`tests/data/bad_yaml/`,
//! `tests/data/bad_urdf/`) carry the exact one-line error they must produce (`# expect: ` first line
//! for YAML, `<!-- expect: ... -->` for URDF, `{path}` standing for the path), through the library
//! and through the command line (exit code 2). `IKPATH_PRINT_ERRORS=1` prints the messages.

use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use std::process::Command;

use ikpath::kinematics::{fk, fk_frames, ik, Pose};
use ikpath::robot::{wrap, Robot, PRESETS};
use ikpath::Error;
use proptest::prelude::*;
use rs_opw_kinematics::kinematic_traits::Kinematics;
use rs_opw_kinematics::kinematics_impl::OPWKinematics;

mod common;
use common::runner;

#[path = "common/opw.rs"]
mod opw;

fn data(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data").join(rel)
}

/// `loaded` is `preset`'s arm: same tool pose for every joint vector, same IK slot by slot.
fn same_arm(loaded: &Robot, preset: &Robot, label: &str) {
    let q_strategy = proptest::array::uniform6(-PI..=PI);
    runner(300)
        .run(&q_strategy, |q| {
            let (a, b) = (fk(loaded, &q).unwrap(), fk(preset, &q).unwrap());
            let (dp, dr) = a.distance(&b);
            prop_assert!(
                dp < 1e-12 && dr < 1e-12,
                "{} q = {:?}: {:e} m {:e} rad",
                label,
                q,
                dp,
                dr
            );
            let (sa, sb) = (ik(loaded, &a).unwrap(), ik(preset, &a).unwrap());
            for (x, y) in sa.solutions.iter().zip(&sb.solutions) {
                match (x, y) {
                    (Some(x), Some(y)) => {
                        let d = (0..6).map(|i| wrap(x.q[i] - y.q[i]).abs()).fold(0.0, f64::max);
                        let eps = if x.singularity.any() { 1e-6 } else { 1e-9 };
                        prop_assert!(d < eps, "{} {}: {:?} vs {:?}", label, x.branch, x.q, y.q);
                    }
                    (None, None) => {}
                    _ => prop_assert!(false, "{}: slot {:?} vs {:?}", label, x, y),
                }
            }
            Ok(())
        })
        .unwrap();
}

/// `robot`'s FK equals rs-opw-kinematics' `forward` for the named preset's constructor.
fn same_as_rs_opw(robot: &Robot, preset: &str) {
    let (_, params) = opw::rs_opw_presets().into_iter().find(|(n, _)| *n == preset).unwrap();
    let theirs = OPWKinematics::new(params);
    runner(200)
        .run(&proptest::array::uniform6(-PI..=PI), |q| {
            let (dp, dr) = fk(robot, &q).unwrap().distance(&opw::from_opw(&theirs.forward(&q)));
            prop_assert!(dp < 1e-12 && dr < 1e-12, "{} q = {:?}", preset, q);
            Ok(())
        })
        .unwrap();
}

#[test]
fn ros_industrial_yaml_files_are_their_presets() {
    for name in ["kuka-kr6-r900-2", "fanuc-m16ib20", "staubli-tx40", "igus-rebel"] {
        let r = Robot::from_file(data(&format!("yaml/{name}.yaml"))).unwrap();
        assert_eq!(r.name(), name);
        same_arm(&r, &Robot::preset(name).unwrap(), name);
        same_as_rs_opw(&r, name);
    }
    // rs-opw-kinematics' constraints are joint limits
    let rebel = Robot::from_file(data("yaml/igus-rebel.yaml")).unwrap();
    assert_eq!(rebel.limits(), Robot::preset("igus-rebel").unwrap().limits());
    assert!(Robot::from_file(data("yaml/kuka-kr6-r900-2.yaml")).unwrap().limits()[0].is_unbounded());
}

#[test]
fn ros_industrial_style_urdfs_are_their_presets() {
    for name in ["kuka-kr6-r700-sixx", "fanuc-m20ia", "abb-irb2400-10", "staubli-tx40"] {
        let r = Robot::from_file(data(&format!("urdf/{name}.urdf"))).unwrap();
        let preset = Robot::preset(name).unwrap();
        assert!(r.base_frame().is_none() && r.tool_frame().is_none(), "{name}");
        same_arm(&r, &preset, name);
        same_as_rs_opw(&r, name);
        // limits and velocities come from the <limit> elements
        for i in 0..6 {
            assert!(
                (r.limits()[i].min - preset.limits()[i].min).abs() < 1e-5,
                "{name} joint {i}"
            );
            assert!((r.max_velocity().unwrap()[i] - preset.max_velocity().unwrap()[i]).abs() < 1e-5);
        }
    }
}

/// A cell: the arm on a pedestal (translated, turned 135 deg) with a torch TCP 120 mm out and
/// tilted 30 deg; and a wall-mounted arm (joint 1 horizontal). The reported pose is the tool link's
/// in the root frame: the preset's flange pose wrapped in the fixed transforms of the file.
#[test]
fn urdf_base_placement_and_tool_link_are_respected() {
    let preset = Robot::preset("kuka-kr6-r700-sixx").unwrap();
    let cell = Robot::from_file(data("urdf/kr6-cell-torch.urdf")).unwrap();
    let wall = Robot::from_file(data("urdf/kr6-wall.urdf")).unwrap();
    let mount = Pose::from_xyz_rpy([1.2, -0.4, 0.5], [0.0, 0.0, 2.356194490192345]).unwrap();
    let tcp = Pose::from_xyz_rpy([0.0, 0.03, 0.12], [0.5235987755982988, 0.0, 0.0]).unwrap();
    let wall_mount = Pose::from_xyz_rpy([0.1, 0.2, 1.5], [std::f64::consts::FRAC_PI_2, 0.0, 0.3]).unwrap();
    let compose = |a: &Pose, b: &Pose| Pose {
        position: a.position + a.rotation * b.position,
        rotation: a.rotation * b.rotation,
    };
    runner(300)
        .run(&proptest::array::uniform6(-PI..=PI), |q| {
            let flange = fk(&preset, &q).unwrap();
            let want = compose(&compose(&mount, &flange), &tcp);
            let got = fk(&cell, &q).unwrap();
            let (dp, dr) = got.distance(&want);
            prop_assert!(dp < 1e-12 && dr < 1e-12, "cell q = {:?}: {:e} {:e}", q, dp, dr);
            // IK of the TCP pose gives back the preset's solutions (labels included)
            let (a, b) = (ik(&cell, &got).unwrap(), ik(&preset, &flange).unwrap());
            for (x, y) in a.solutions.iter().zip(&b.solutions) {
                prop_assert_eq!(x.is_some(), y.is_some());
                if let (Some(x), Some(y)) = (x, y) {
                    let d = (0..6).map(|i| wrap(x.q[i] - y.q[i]).abs()).fold(0.0, f64::max);
                    prop_assert!(d < 1e-8, "{} {:?} vs {:?}", x.branch, x.q, y.q);
                }
            }
            let (dp, dr) = fk(&wall, &q).unwrap().distance(&compose(&wall_mount, &flange));
            prop_assert!(dp < 1e-12 && dr < 1e-12, "wall q = {:?}", q);
            Ok(())
        })
        .unwrap();
    assert!(cell.base_frame().is_some() && cell.tool_frame().is_some());
}

/// A URDF in the ROS-Industrial layout written from a preset's geometry at its zero joint vector:
/// each joint frame at a point of its axis, aligned with the base, its axis the preset's (turning
/// with the joint value); a fixed `tool0` carries the flange's rotation.
fn urdf_of(robot: &Robot) -> String {
    let f = fk_frames(robot, &[0.0; 6]).unwrap();
    let s = robot.opw().sign_corrections;
    let axis_col = [2, 1, 1, 2, 1, 2];
    // points on the axes: base origin, A, B, the foot of joint 4's axis, C, the flange
    let p = robot.opw();
    let foot4 = f[2].position + f[3].rotation.matrix().column(0) * p.a2;
    let points = [
        f[0].position,
        f[1].position,
        f[2].position,
        foot4,
        f[3].position,
        f[6].position,
    ];
    let mut out = String::from("<?xml version=\"1.0\"?>\n<robot name=\"generated\">\n  <link name=\"base_link\"/>\n");
    for i in 1..=6 {
        out += &format!("  <link name=\"link_{i}\"/>\n");
    }
    out += "  <link name=\"tool0\"/>\n";
    let v = |x: nalgebra::Vector3<f64>| format!("{:?} {:?} {:?}", x.x, x.y, x.z);
    for i in 0..6 {
        let parent = if i == 0 {
            "base_link".to_string()
        } else {
            format!("link_{i}")
        };
        let origin = if i == 0 { points[0] } else { points[i] - points[i - 1] };
        let axis = f[i].rotation.matrix().column(axis_col[i]) * f64::from(s[i]);
        out += &format!(
            "  <joint name=\"joint_{}\" type=\"revolute\">\n    <origin xyz=\"{}\" rpy=\"0 0 0\"/>\n    <parent link=\"{parent}\"/>\n    <child link=\"link_{}\"/>\n    <axis xyz=\"{}\"/>\n    <limit lower=\"-3\" upper=\"3\" effort=\"0\" velocity=\"1\"/>\n  </joint>\n",
            i + 1,
            v(origin),
            i + 1,
            v(axis)
        );
    }
    let (r, pi, y) = f[6].rotation.euler_angles();
    out += &format!(
        "  <joint name=\"link_6-tool0\" type=\"fixed\">\n    <origin xyz=\"0 0 0\" rpy=\"{r:?} {pi:?} {y:?}\"/>\n    <parent link=\"link_6\"/>\n    <child link=\"tool0\"/>\n  </joint>\n</robot>\n"
    );
    out
}

#[test]
fn every_preset_survives_a_urdf_of_its_geometry() {
    for name in PRESETS {
        let preset = Robot::preset(name).unwrap();
        let text = urdf_of(&preset);
        let loaded = Robot::from_urdf_str(&text, &format!("{name}.urdf")).unwrap_or_else(|e| panic!("{e}\n{text}"));
        same_arm(&loaded, &preset, name);
    }
}

/// (path, expected message) for every bad file of a folder; `marker` opens the expectation line.
fn bad_cases(dir: &str, ext: &str, open: &str, close: &str) -> Vec<(PathBuf, String)> {
    let mut out: Vec<(PathBuf, String)> = std::fs::read_dir(data(dir))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == ext))
        .map(|p| {
            let text = std::fs::read_to_string(&p).unwrap();
            let line = text
                .lines()
                .find_map(|l| l.trim_start().strip_prefix(open))
                .unwrap_or_else(|| panic!("{}: no expectation line", p.display()));
            let expect = line.strip_suffix(close).unwrap_or(line).to_string();
            let expect = expect.replace("{path}", &p.display().to_string());
            (p, expect)
        })
        .collect();
    out.sort();
    out
}

fn check_bad(cases: &[(PathBuf, String)], min: usize) {
    assert!(cases.len() >= min, "only {} cases", cases.len());
    let print = std::env::var("IKPATH_PRINT_ERRORS").is_ok();
    let mut wrong = Vec::new();
    for (path, expect) in cases {
        match Robot::from_file(path) {
            Ok(_) => wrong.push(format!("{}: loaded", path.display())),
            Err(e) => {
                assert!(matches!(e, Error::RobotFile { .. }), "{}: {e:?}", path.display());
                let msg = e.to_string();
                if print {
                    eprintln!("{msg}");
                }
                assert!(!msg.contains('\n'), "multi-line message: {msg}");
                // a parser's own wording after our prefix is not ours to pin
                let ok = if expect.ends_with(": ") {
                    msg.starts_with(expect.as_str())
                } else {
                    msg == *expect
                };
                if !ok {
                    wrong.push(format!("{}:\n  got      {msg}\n  expected {expect}", path.display()));
                }
            }
        }
    }
    assert!(wrong.is_empty(), "\n{}", wrong.join("\n"));
}

#[test]
fn bad_yaml_files_give_their_exact_errors() {
    check_bad(&bad_cases("bad_yaml", "yaml", "# expect: ", ""), 8);
}

#[test]
fn bad_urdf_files_give_their_exact_errors() {
    check_bad(&bad_cases("bad_urdf", "urdf", "<!-- expect: ", " -->"), 6);
}

/// The command line takes the same files: a good URDF gives FK, a bad one a one-line error on
/// stderr and exit code 2.
#[test]
fn command_line_reads_yaml_and_urdf() {
    let bin = env!("CARGO_BIN_EXE_ikpath");
    let good = data("urdf/kuka-kr6-r700-sixx.urdf");
    let out = Command::new(bin)
        .args([
            "fk",
            "--joints",
            "0",
            "-1.5707963267948966",
            "1.5707963267948966",
            "0",
            "0",
            "0",
            "--json",
            "--robot",
        ])
        .arg(&good)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let x = v["position"][0].as_f64().unwrap();
    // home pose of the KR 6 R700: the flange 0.025 + 0.365 + 0.08 ahead, 0.4 + 0.315 + 0.035 up
    assert!((x - 0.47).abs() < 1e-9, "{v}");
    assert!((v["position"][2].as_f64().unwrap() - 0.75).abs() < 1e-9, "{v}");
    let yaml = data("yaml/fanuc-m16ib20.yaml");
    let out = Command::new(bin)
        .args([
            "ik",
            "--pose",
            "0.9",
            "0.1",
            "0.9",
            "0",
            "1.5707963267948966",
            "0",
            "--json",
            "--robot",
        ])
        .arg(&yaml)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    for (dir, ext, open, close) in [
        ("bad_urdf", "urdf", "<!-- expect: ", " -->"),
        ("bad_yaml", "yaml", "# expect: ", ""),
    ] {
        for (path, expect) in bad_cases(dir, ext, open, close) {
            let out = Command::new(bin)
                .args(["fk", "--joints", "0", "0", "0", "0", "0", "0", "--robot"])
                .arg(&path)
                .output()
                .unwrap();
            assert_eq!(out.status.code(), Some(2), "{}", path.display());
            let err = String::from_utf8_lossy(&out.stderr);
            assert_eq!(err.lines().count(), 1, "{err}");
            assert!(err.contains(expect.trim_end()), "{}: {err}", path.display());
        }
    }
}

/// `ikpath robots --json` lists every preset with its sources' status.
#[test]
fn robots_command_lists_every_preset() {
    let out = Command::new(env!("CARGO_BIN_EXE_ikpath"))
        .args(["robots", "--json"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let list = v.as_array().unwrap();
    assert_eq!(list.len(), PRESETS.len());
    for (entry, name) in list.iter().zip(PRESETS) {
        assert_eq!(entry["name"], name);
        for k in [
            "maker",
            "model",
            "source",
            "limits_assumed",
            "velocity_assumed",
            "acceleration_assumed",
            "jerk_assumed",
            "b",
        ] {
            assert!(entry.get(k).is_some(), "{name}: no {k}");
        }
    }
    let kr6 = list.iter().find(|e| e["name"] == "kuka-kr6-r700-sixx").unwrap();
    assert_eq!(kr6["limits_assumed"], false);
    assert_eq!(kr6["jerk_assumed"], true);
    let text = Command::new(env!("CARGO_BIN_EXE_ikpath"))
        .arg("robots")
        .output()
        .unwrap();
    assert!(String::from_utf8_lossy(&text.stdout).contains("staubli-tx40"));
}
