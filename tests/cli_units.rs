//! `--degrees`: the same answers as in radians, converted on input and output, and the unit named in
//! the text and in the JSON (`angle_unit`).

use std::process::Command;

use serde_json::Value;

fn run(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_ikpath")).args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

fn json(args: &[&str]) -> Value {
    serde_json::from_str(&run(args)).unwrap()
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

#[test]
fn fk_in_degrees_is_fk_in_radians_converted() {
    let deg = [0.0, 30.0, -20.0, 10.0, 25.0, -40.0];
    let d: Vec<String> = deg.iter().map(|v| v.to_string()).collect();
    let r: Vec<String> = deg.iter().map(|v: &f64| v.to_radians().to_string()).collect();
    let mut a = vec!["fk", "--json", "--degrees", "--joints"];
    a.extend(d.iter().map(String::as_str));
    let mut b = vec!["fk", "--json", "--joints"];
    b.extend(r.iter().map(String::as_str));
    let (vd, vr) = (json(&a), json(&b));
    assert_eq!(vd["angle_unit"], "degrees");
    assert_eq!(vr["angle_unit"], "radians");
    assert!(close(&floats(&vd["position"]), &floats(&vr["position"]), 1e-12));
    let rpy_r: Vec<f64> = floats(&vr["rpy"]).iter().map(|v| v.to_degrees()).collect();
    assert!(close(&floats(&vd["rpy"]), &rpy_r, 1e-9));
    let text = |args: &[&str]| run(&args.iter().copied().filter(|x| *x != "--json").collect::<Vec<_>>());
    assert!(text(&a).contains("(deg)"));
    assert!(text(&b).contains("(rad)"));
}

#[test]
fn ik_in_degrees_is_ik_in_radians_converted() {
    let (x, y, z) = ("0.55", "0.14", "0.44");
    let rpy = [-2.0f64, -1.1, -1.1];
    let r: Vec<String> = rpy.iter().map(|v| v.to_string()).collect();
    let d: Vec<String> = rpy.iter().map(|v| v.to_degrees().to_string()).collect();
    let vr = json(&["ik", "--json", "--pose", x, y, z, &r[0], &r[1], &r[2]]);
    let vd = json(&["ik", "--json", "--degrees", "--pose", x, y, z, &d[0], &d[1], &d[2]]);
    assert_eq!(vr["angle_unit"], "radians");
    assert_eq!(vd["angle_unit"], "degrees");
    let (sr, sd) = (vr["solutions"].as_array().unwrap(), vd["solutions"].as_array().unwrap());
    assert_eq!(sr.len(), 8);
    let mut inside = 0;
    for (a, b) in sr.iter().zip(sd) {
        assert_eq!(a["label"], b["label"]);
        assert_eq!(a["within_limits"], b["within_limits"]);
        inside += usize::from(a["within_limits"] == true);
        if a["q"].is_null() {
            assert!(b["q"].is_null());
            continue;
        }
        let qr: Vec<f64> = floats(&a["q"]).iter().map(|v| v.to_degrees()).collect();
        assert!(close(&floats(&b["q"]), &qr, 1e-8), "{} {}", a["q"], b["q"]);
    }
    assert!(
        inside >= 1,
        "the README's pose is inside the default limits on some branch"
    );
    let text = run(&["ik", "--degrees", "--pose", x, y, z, &d[0], &d[1], &d[2]]);
    assert!(text.contains("q1..q6 (deg)"), "{text}");
}

#[test]
fn plan_home_and_travel_follow_the_unit() {
    let common = [
        "plan",
        "--experiment",
        "1",
        "--points",
        "20",
        "--limits",
        "survey",
        "--strategy",
        "nearest",
        "--json",
    ];
    let mut r = common.to_vec();
    r.extend(["--home", "0.5", "0", "0", "0", "0", "0"]);
    let d_home = 0.5f64.to_degrees().to_string();
    let mut d = common.to_vec();
    d.extend(["--degrees", "--home", &d_home, "0", "0", "0", "0", "0"]);
    let (vr, vd) = (json(&r), json(&d));
    assert_eq!(vr["blocks"], vd["blocks"]);
    let (tr, td) = (
        vr["joint_travel"].as_f64().unwrap(),
        vd["joint_travel"].as_f64().unwrap(),
    );
    assert!(
        (td - tr.to_degrees()).abs() < 1e-9 * td.abs().max(1.0),
        "{tr} rad vs {td} deg"
    );
    assert_eq!(vd["angle_unit"], "degrees");
}

#[test]
fn survey_orientation_in_degrees_gives_the_same_counts() {
    let grid = [
        "--x", "0.2", "0.6", "4", "--y", "-0.3", "0.3", "3", "--z", "0.2", "0.8", "4", "--json",
    ];
    let mut r = vec!["survey", "position", "--orientation", "0.5", "-0.4", "1.2"];
    r.extend(grid);
    let (a, b, c) = (
        0.5f64.to_degrees().to_string(),
        (-0.4f64).to_degrees().to_string(),
        1.2f64.to_degrees().to_string(),
    );
    let mut d = vec!["survey", "position", "--degrees", "--orientation", &a, &b, &c];
    d.extend(grid);
    let (vr, vd) = (json(&r), json(&d));
    assert_eq!(vr["counts"], vd["counts"]);
    assert_eq!(vd["angle_unit"], "degrees");
    assert!(close(
        &floats(&vd["grid"]["orientation"]),
        &[a, b, c].map(|s| s.parse().unwrap()),
        1e-9
    ));
}
