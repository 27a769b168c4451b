//! The ends of a trajectory on the command line: `smooth --start`, `--approach`, `--retreat`,
//! `--home` (joint values or an SRDF group_state), `--detour-budget`.
//!
//! - On the IRB 2400 seam cell: the CSV begins at the start configuration, passes `approach`,
//!   the tracks, `retreat`, `home`, in that order, and ends at home; the approach line ends on the
//!   path's first point and begins the given distance back along the tool's -z; the JSON lists the
//!   ends with their methods; everything verifies against the scene.
//! - On a constructed cell (a sphere in the way of the move from the start): the move is a
//!   detour exactly when the library's checker refuses the direct motion, and the trajectory is
//!   clear at every CSV sample by the checker's distance query.
//! - Bad values are refused in one line naming the flag.

#[path = "common/cli.rs"]
mod cli;

use cli::{ikpath, json, tmp};
use ikpath::kinematics::fk;
use ikpath::robot::{Joints, Robot};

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

/// The CSV's rows: time, q (6), segment.
fn rows(file: &std::path::Path) -> Vec<(f64, Joints, String)> {
    let text = std::fs::read_to_string(file).unwrap();
    text.lines()
        .skip(1)
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            let q: Joints = std::array::from_fn(|j| f[1 + j].parse().unwrap());
            (f[0].parse().unwrap(), q, f[19].to_string())
        })
        .collect()
}

fn close(a: &Joints, b: &Joints, tol: f64) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

#[test]
fn smooth_starts_at_start_approaches_tracks_retreats_and_goes_home() {
    let (urdf, srdf, limits, scene, seam) = (repo(URDF), repo(SRDF), repo(LIMITS), repo(SCENE), repo(SEAM));
    let out = tmp("ends.csv");
    let o = out.display().to_string();
    let home_deg = ["10", "-5", "5", "0", "20", "0"];
    let mut args = vec![
        "smooth",
        "--json",
        "--robot",
        &urdf,
        "--srdf",
        &srdf,
        "--joint-limits",
        &limits,
        "--scene",
        &scene,
        "--path",
        &seam,
        "--start",
        "all-zeros",
        "--approach",
        "0.05",
        "--retreat",
        "0.04",
        "--degrees",
        "--out",
        &o,
        "--home",
    ];
    args.extend(home_deg);
    let v = json(&args);
    assert_eq!(v["verified"]["ok"], true, "{}", v["verified"]);
    assert_eq!(v["verified"]["collision_ok"], true);
    let ends = v["ends"].as_array().unwrap();
    let names: Vec<(&str, &str)> = ends
        .iter()
        .map(|m| (m["name"].as_str().unwrap(), m["method"].as_str().unwrap()))
        .collect();
    assert_eq!(names.len(), 4, "{names:?}");
    assert_eq!(names[1], ("approach", "line"));
    assert_eq!(names[2], ("retreat", "line"));
    assert_eq!((names[0].0, names[3].0), ("approach", "home"));
    assert!(["direct", "detour"].contains(&names[0].1) && ["direct", "detour"].contains(&names[3].1));
    assert_eq!(ends[1]["distance_m"], 0.05);
    assert_eq!(ends[2]["distance_m"], 0.04);
    // the CSV: at the start first, at home last, the segments in order
    let r = rows(&out);
    let home: Joints = std::array::from_fn(|j| home_deg[j].parse::<f64>().unwrap().to_radians());
    assert!(close(&r[0].1, &[0.0; 6], 1e-12), "{:?}", r[0]);
    assert!(close(&r[r.len() - 1].1, &home, 1e-9), "{:?}", r[r.len() - 1]);
    let mut order: Vec<&str> = Vec::new();
    for (_, _, s) in &r {
        if order.last() != Some(&s.as_str()) {
            order.push(s);
        }
    }
    assert_eq!(order.first(), Some(&"approach"));
    assert_eq!(&order[order.len() - 2..], ["retreat", "home"]);
    assert!(order[1..order.len() - 2]
        .iter()
        .all(|s| s.starts_with("track") || s.starts_with("reconf") || s.starts_with("transit")));
    // the approach line: onto the path's first point from 5 cm back along the tool's -z
    let robot = Robot::from_file(&urdf).unwrap();
    let line_to: Joints = serde_json::from_value(ends[1]["to"].clone()).unwrap();
    let on = fk(&robot, &line_to).unwrap();
    let path = ikpath::path::io::read(&seam).unwrap();
    assert!((on.position - path.poses()[0].position).norm() < 1e-6);
    let line_from: Joints = serde_json::from_value(ends[1]["from"].clone()).unwrap();
    let back = fk(&robot, &line_from).unwrap();
    let axis = on.rotation * nalgebra::Vector3::z();
    assert!((back.position - (on.position - axis * 0.05)).norm() < 1e-6);
    // times: the path's tracks start after the approach
    let t1 = v["segments"][0]["start"].as_f64().unwrap();
    assert!((t1 - ends[1]["end"].as_f64().unwrap()).abs() < 1e-9);
}

#[test]
fn the_move_from_the_start_detours_around_an_obstacle() {
    use ikpath::collision::Checker;
    use ikpath::geometry::RobotGeometry;
    use ikpath::scene::Scene;
    let robot = Robot::preset("kuka-kr6-r700-sixx").unwrap();
    let start: Joints = [-0.8, -1.1, 1.5, 0.0, 0.7, 0.0];
    let mut goal = start;
    goal[0] = 0.8;
    // a sphere on the forearm half-way along the base rotation
    let g = RobotGeometry::approximate(&robot);
    let mid: Joints = std::array::from_fn(|j| 0.5 * (start[j] + goal[j]));
    let frames = g.link_frames(&mid);
    let origin = |body: usize| {
        frames[g.links().iter().position(|l| l.body == body).unwrap()]
            .translation
            .vector
    };
    let m = (origin(3) + origin(4)) * 0.5;
    let scene_text = format!(
        "clearance = 0.005\n[[object]]\nname = \"ball\"\nsphere = {{ radius = 0.06 }}\npose = [{}, {}, {}, 0, 0, 0]\n",
        m.x, m.y, m.z
    );
    let scene_file = tmp("ball.toml");
    std::fs::write(&scene_file, &scene_text).unwrap();
    // a short path at the goal configuration's pose
    let mut csv = String::from("x,y,z,roll,pitch,yaw\n");
    for dz in [0.0, 0.002, 0.004] {
        let p = fk(&robot, &goal).unwrap();
        let rpy = p.rotation.euler_angles();
        csv.push_str(&format!(
            "{},{},{},{},{},{}\n",
            p.position.x,
            p.position.y,
            p.position.z + dz,
            rpy.0,
            rpy.1,
            rpy.2
        ));
    }
    let path_file = tmp("short.csv");
    std::fs::write(&path_file, csv).unwrap();
    let out = tmp("detour.csv");
    let (s, p, o) = (
        scene_file.display().to_string(),
        path_file.display().to_string(),
        out.display().to_string(),
    );
    let q: Vec<String> = start.iter().map(|v| v.to_string()).collect();
    // the goal's own branch (the fixed strategy): the plan starts at the goal configuration
    let sols = ikpath::kinematics::ik(&robot, &fk(&robot, &goal).unwrap()).unwrap();
    let label = ikpath::kinematics::Branch::ALL
        .into_iter()
        .find(|&b| {
            sols.get(b)
                .is_some_and(|x| x.q.iter().zip(&goal).all(|(a, b)| (a - b).abs() < 1e-6))
        })
        .unwrap()
        .label();
    let mut args = vec![
        "smooth",
        "--json",
        "--robot",
        "kuka-kr6-r700-sixx",
        "--scene",
        &s,
        "--path",
        &p,
        "--strategy",
        "fixed",
        "--fixed",
        &label,
        "--out",
        &o,
        "--detour-budget",
        "5000",
        "--start",
    ];
    args.extend(q.iter().map(String::as_str));
    let v = json(&args);
    assert_eq!(v["verified"]["ok"], true, "{}", v["verified"]);
    let first = &v["ends"][0];
    let (from, to): (Joints, Joints) = (
        serde_json::from_value(first["from"].clone()).unwrap(),
        serde_json::from_value(first["to"].clone()).unwrap(),
    );
    assert_eq!(from, start);
    let c = Checker::new(
        &g,
        &Scene::from_toml_str(&scene_text, std::path::Path::new("ball.toml")).unwrap(),
    )
    .unwrap();
    let direct_clear = c.certify_straight(&from, &to).is_clear();
    assert!(
        !direct_clear,
        "the construction puts the sphere in the way of the move from the start"
    );
    assert_eq!(first["method"], "detour", "{first}");
    assert_eq!(first["detour"]["found"], true);
    assert_eq!(v["detours"], 1);
    // every CSV sample clear by the distance query
    for (t, q, _) in rows(&out) {
        let cl = c.clearance(&q);
        assert!(cl.clear, "t = {t}: {:?}", cl.closest);
    }
}

#[test]
fn bad_ends_are_refused_in_one_line_naming_the_flag() {
    let (urdf, srdf, limits, seam) = (repo(URDF), repo(SRDF), repo(LIMITS), repo(SEAM));
    let base = ["smooth", "--robot", &urdf, "--joint-limits", &limits, "--path", &seam];
    let cases: [(&[&str], &[&str]); 6] = [
        (
            &["--srdf", &srdf, "--start", "nowhere"],
            &["--start", "nowhere", "all-zeros"],
        ),
        (&["--start", "all-zeros"], &["--start", "--srdf"]),
        (&["--start", "1", "2", "3"], &["--start", "six joint values"]),
        (&["--home", "1", "2", "x", "4", "5", "6"], &["--home", "x"]),
        (&["--approach", "-0.1"], &["--approach", "positive"]),
        (&["--detour-budget", "0"], &["--detour-budget"]),
    ];
    for (extra, needles) in cases {
        let mut args: Vec<&str> = base.to_vec();
        args.extend(extra);
        let (code, _, err) = ikpath(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        for n in needles {
            assert!(err.contains(n), "{extra:?}: {err} lacks {n}");
        }
    }
}
