//! The cell on the command line: `--package-path`, `--srdf`, `--joint-limits` beside `--robot`,
//! `--scene` on availability, plan and smooth. Availability says why each candidate is missing
//! (limits, reach, the colliding pair and its distance); the plan in the scene avoids what the
//! empty-world plan hits; smooth verifies against the scene (JSON `verified.collision_ok`,
//! `min_clearance*`), exits 3 when the scene check fails, joins covered stretches by transits;
//! hostile flags are refused with one line naming the flag or file.

#[path = "common/cli.rs"]
mod cli;

use cli::{ikpath, json, tmp};

const URDF: &str = "robots/abb_irb2400/abb_irb2400_support/urdf/irb2400.urdf";
const SRDF: &str = "robots/abb_irb2400/abb_irb2400_moveit_config/config/abb_irb2400.srdf";
const LIMITS: &str = "robots/abb_irb2400/abb_irb2400_moveit_config/config/joint_limits.yaml";
const SCENE: &str = "experiments/cells/irb2400-seam.toml";
const SEAM: &str = "experiments/paths/irb2400-seam.csv";

fn repo(p: &str) -> String {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(p)
        .display()
        .to_string()
}

fn cell_args(files: &[String; 5]) -> Vec<&str> {
    vec![
        "--robot",
        &files[0],
        "--srdf",
        &files[1],
        "--joint-limits",
        &files[2],
        "--scene",
        &files[3],
        "--path",
        &files[4],
    ]
}

fn files() -> [String; 5] {
    [repo(URDF), repo(SRDF), repo(LIMITS), repo(SCENE), repo(SEAM)]
}

#[test]
fn availability_says_why_candidates_are_missing() {
    let f = files();
    let mut args = vec!["availability", "--json"];
    args.extend(cell_args(&f));
    let v = json(&args);
    let why = v["unavailable"].as_array().unwrap();
    let collisions: Vec<&serde_json::Value> = why.iter().filter(|u| u["reason"] == "collision").collect();
    assert!(!collisions.is_empty());
    for c in &collisions {
        assert_eq!(c["pair"][1], "clamp", "{c}");
        let (d, r) = (c["distance"].as_f64().unwrap(), c["required"].as_f64().unwrap());
        assert!(d < r && r == 0.005, "{c}");
        assert_eq!(c["joints"].as_array().unwrap().len(), 6);
    }
    // every missing branch of the 8 at every point has its reason
    let runs = v["runs"].as_object().unwrap();
    let points = v["points"].as_u64().unwrap() as usize;
    for (label, r) in runs {
        let covered: Vec<usize> = r
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|run| run[0].as_u64().unwrap() as usize..=run[1].as_u64().unwrap() as usize)
            .collect();
        for p in 1..=points {
            if !covered.contains(&p) {
                assert!(
                    why.iter().any(|u| u["point"] == p && u["label"] == label.as_str()),
                    "point {p} label {label}: no reason"
                );
            }
        }
    }
    assert_eq!(v["cell"]["approximate"], false);
    // without the scene no candidate collides, and the output has no cell
    let v = json(&["availability", "--json", "--robot", &f[0], "--path", &f[4]]);
    assert!(v["unavailable"]
        .as_array()
        .unwrap()
        .iter()
        .all(|u| u["reason"] != "collision"));
    assert!(v.get("cell").is_none());
}

#[test]
fn plan_in_the_scene_avoids_the_clamp() {
    let f = files();
    let blind = json(&["plan", "--json", "--robot", &f[0], "--path", &f[4]]);
    let mut args = vec!["plan", "--json"];
    args.extend(cell_args(&f));
    let cell = json(&args);
    assert_ne!(blind["blocks"], cell["blocks"]);
    assert_eq!(cell["feasible"], true);
    let m = &cell["motions"];
    assert!(m["certified"].as_u64().unwrap() >= 40, "{m}");
    assert!(cell.get("blocked").is_none());
    // the cell's plan, read back by smooth --plan, executes as the same choice and clears the clamp
    let file = tmp("cell-plan.json");
    std::fs::write(&file, serde_json::to_string(&cell).unwrap()).unwrap();
    let plan_file = file.display().to_string();
    let mut args = vec!["smooth", "--json", "--plan", &plan_file];
    args.extend(cell_args(&f));
    let v = json(&args);
    assert_eq!(v["verified"]["collision_ok"], true, "{}", v["verified"]);
    assert_eq!(v["label_switches"], cell["label_switches"]);
}

#[test]
fn smooth_verifies_against_the_scene() {
    let f = files();
    let mut args = vec!["smooth", "--json"];
    args.extend(cell_args(&f));
    let v = json(&args);
    let ver = &v["verified"];
    assert_eq!(ver["collision_ok"], true);
    assert_eq!(ver["ok"], true);
    let d = ver["min_clearance"].as_f64().unwrap();
    assert!(d >= 0.005, "{ver}");
    assert_eq!(ver["min_clearance_pair"].as_array().unwrap().len(), 2);
    let t = ver["min_clearance_time"].as_f64().unwrap();
    assert!(t >= 0.0 && t <= v["duration"].as_f64().unwrap());
    // without a scene there is no scene check in the JSON
    let v = json(&[
        "smooth",
        "--json",
        "--robot",
        &f[0],
        "--joint-limits",
        &f[2],
        "--path",
        &f[4],
    ]);
    assert!(v["verified"].get("collision_ok").is_none());
}

#[test]
fn uncovered_points_are_crossed_by_a_transit_checked_against_the_scene() {
    let f = files();
    // label 1 only: the clamp takes points 25-30 away; the direct transit across them hits it, and
    // a detour around the clamp is found: the trajectory verifies
    let out = tmp("fixed1-detour.csv");
    let o = out.display().to_string();
    let mut args = vec!["smooth", "--json", "--strategy", "fixed", "--fixed", "1", "--out", &o];
    args.extend(cell_args(&f));
    let (code, stdout, stderr) = ikpath(&args);
    assert_eq!(code, 0, "{stderr}");
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let t = &v["transits"][0];
    assert_eq!(
        (t["name"].as_str(), t["method"].as_str()),
        (Some("transit1"), Some("detour"))
    );
    assert_eq!(t["detour"]["found"], true);
    assert!(t["detour"]["waypoints"].as_array().unwrap().len() >= 3);
    assert_eq!(v["verified"]["collision_ok"], true);
    assert_eq!(v["detours"], 1);
    let csv = std::fs::read_to_string(&out).unwrap();
    assert!(csv.lines().any(|l| l.ends_with(",transit1")));
    // with no time to search (a detour budget of a microsecond) the direct transit is kept: it
    // hits the clamp, the search's failure is named in one line, exit 3
    let out = tmp("fixed1.csv");
    let o = out.display().to_string();
    let mut args = vec![
        "smooth",
        "--json",
        "--strategy",
        "fixed",
        "--fixed",
        "1",
        "--out",
        &o,
        "--detour-budget",
        "0.001",
    ];
    args.extend(cell_args(&f));
    let (code, stdout, stderr) = ikpath(&args);
    assert_eq!(code, 3, "{stderr}");
    assert!(
        stderr
            .lines()
            .any(|l| l.contains("transit1: no detour found") && l.contains("time budget")),
        "{stderr}"
    );
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(v["uncovered"], serde_json::json!([[25, 30]]));
    assert_eq!(v["transits"][0]["name"], "transit1");
    assert_eq!(
        (
            v["transits"][0]["from_point"].as_u64(),
            v["transits"][0]["to_point"].as_u64()
        ),
        (Some(24), Some(31))
    );
    assert_eq!(v["verified"]["collision_ok"], false);
    assert!(
        stderr.contains("25-30") && stderr.contains("collision") && stderr.contains("transit1"),
        "{stderr}"
    );
    let csv = std::fs::read_to_string(&out).unwrap();
    assert!(csv.lines().any(|l| l.ends_with(",transit1")));
    // two points out of reach in the middle of the seam: a transit across them that verifies
    // exits 0, the untracked points named on stderr
    let seam = std::fs::read_to_string(&f[4]).unwrap();
    let mut lines: Vec<String> = seam.lines().map(str::to_string).collect();
    for k in [21, 22] {
        let mut cols: Vec<String> = lines[k].split(',').map(str::to_string).collect();
        cols[0] = "3.0".into();
        lines[k] = cols.join(",");
    }
    let gap = tmp("gap.csv");
    std::fs::write(&gap, lines.join("\n") + "\n").unwrap();
    let g = gap.display().to_string();
    let mut args = vec!["smooth", "--json"];
    let mut cell = cell_args(&f);
    cell[9] = &g;
    args.extend(cell);
    let (code, stdout, stderr) = ikpath(&args);
    assert_eq!(code, 0, "{stderr}");
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(v["uncovered"], serde_json::json!([[21, 22]]));
    assert_eq!(v["verified"]["collision_ok"], true);
    assert!(stderr.contains("21-22"), "{stderr}");
}

#[test]
fn a_urdf_robot_needs_joint_limits_to_be_timed() {
    let f = files();
    let (code, _, stderr) = ikpath(&["smooth", "--robot", &f[0], "--path", &f[4]]);
    assert_eq!(code, 2);
    assert!(
        stderr.contains("max_acceleration") && stderr.contains("--joint-limits"),
        "{stderr}"
    );
    assert_eq!(stderr.trim().lines().count(), 1);
    let (code, _, stderr) = ikpath(&["smooth", "--robot", &f[0], "--joint-limits", &f[2], "--path", &f[4]]);
    assert_eq!(code, 0, "{stderr}");
}

#[test]
fn hostile_cell_flags_are_refused_in_one_line() {
    let f = files();
    let write = |name: &str, text: &str| {
        let p = tmp(name);
        std::fs::write(&p, text).unwrap();
        p.display().to_string()
    };
    let bad_srdf = write(
        "bad.srdf",
        "<robot name=\"r\"><disable_collisions link1=\"base_link\"/></robot>",
    );
    let wrong_link = write(
        "wrong.srdf",
        "<robot name=\"r\"><disable_collisions link1=\"base_link\" link2=\"nope\"/></robot>",
    );
    let bad_limits = write(
        "bad_limits.yaml",
        "joint_limits:\n  joint_9: {has_velocity_limits: true, max_velocity: 1.0}\n",
    );
    let nan_limits = write(
        "nan_limits.yaml",
        "joint_limits:\n  joint_1: {has_velocity_limits: true, max_velocity: .nan}\n",
    );
    let bad_scene = write("bad_scene.toml", "clearence = 0.01\n");
    let link_name = write(
        "link_scene.toml",
        "[[object]]\nname = \"link_3\"\nsphere = { radius = 0.1 }\npose = [2, 0, 0, 0, 0, 0]\n",
    );
    let allow = write("allow_scene.toml", "allow = [[\"torch\", \"table\"]]\n");
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["--package-path", "/no/such/dir"], "--package-path"),
        (vec!["--srdf", "/no/such.srdf"], "--srdf"),
        (vec!["--srdf", &bad_srdf], "link2"),
        (vec!["--srdf", &wrong_link, "--scene", &f[3]], "nope"),
        (vec!["--joint-limits", "/no/such.yaml"], "--joint-limits"),
        (vec!["--joint-limits", &bad_limits], "joint_9"),
        (vec!["--joint-limits", &nan_limits], "joint_1"),
        (vec!["--scene", "/no/such.toml"], "--scene"),
        (vec!["--scene", &bad_scene], "clearence"),
        (vec!["--scene", &link_name], "link_3"),
        (vec!["--scene", &allow], "allow"),
    ];
    for (extra, needle) in cases {
        let mut args = vec!["plan", "--robot", &f[0], "--path", &f[4]];
        args.extend(extra.iter().copied());
        let (code, _, stderr) = ikpath(&args);
        assert_eq!(code, 2, "{extra:?}: {stderr}");
        assert!(stderr.contains(needle), "{extra:?}: {stderr}");
        assert_eq!(stderr.trim().lines().count(), 1, "{extra:?}: {stderr}");
    }
    // package paths resolve a URDF's meshes: refused for a preset
    let (code, _, stderr) = ikpath(&[
        "fk",
        "--joints",
        "0",
        "0",
        "0",
        "0",
        "0",
        "0",
        "--package-path",
        "robots",
    ]);
    assert_eq!(code, 2);
    assert!(stderr.contains("--package-path") && stderr.contains("URDF"), "{stderr}");
    // a scene on published availability has no joint values to check
    let (code, _, stderr) = ikpath(&["plan", "--availability", "table5", "--scene", &f[3]]);
    assert_eq!(code, 2);
    assert!(stderr.contains("--scene"), "{stderr}");
    // --out may not overwrite the scene
    let (code, _, stderr) = ikpath(&[
        "smooth",
        "--robot",
        &f[0],
        "--joint-limits",
        &f[2],
        "--path",
        &f[4],
        "--scene",
        &f[3],
        "--out",
        &f[3],
    ]);
    assert_eq!(code, 2, "{stderr}");
}
