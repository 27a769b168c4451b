//! The viewer page (`ikpath::viewer`) in a real headless Chromium.
//!
//! Each page is loaded at `?t=SECONDS` (SPEC 8.4) and its state document is compared with ikpath:
//! the tool position with `ikpath::kinematics::fk` of the trajectory's joints at that time, every link's
//! world transform with a second route to the same frames (the OPW adapter's chain checked against
//! `fk_frames` in the library's tests; for the URDF, the URDF's own joint chain composed here from
//! urdf-rs), all within 1e-6. A screenshot must show the arm where its projection says; a hostile
//! robot name must run nothing; a page of 10^5 samples must load within the virtual-time budget.
//!
//! The same pages load in headless Firefox (`viewer_support::firefox`, over WebDriver BiDi): the
//! IRB 2400's state and picture, the strategy switch and its errors, the hostile names.
//!
//! Without Chromium or Firefox the tests fail and say how to install them (`apt-get install -y
//! chromium firefox-esr`).
//! Page loads run in parallel threads; set `IKPATH_VIEWER_SCREENSHOT=FILE.png` to keep the IRB 2400
//! screenshot (the README's `docs/viewer.png`).

#[path = "viewer_support/mod.rs"]
mod viewer_support;

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use ikpath::collision::Checker;
use ikpath::geometry::RobotGeometry;
use ikpath::moveit::Srdf;
use ikpath::path::experiments::experiment;
use ikpath::path::random::{random_path, RandomPathSettings};
use ikpath::plan::StrategyKind;
use ikpath::robot::Joints;
use ikpath::scene::Scene;
use ikpath::trajectory::{self, Trajectory};
use ikpath::viewer::{
    to_html, Geometry, MeshFormat, SceneObject, StrategyData, Transform, ViewerData, ViewerInput, ViewerPath,
    ViewerRobot,
};
use ikpath::{
    execute::plan_path,
    kinematics::fk,
    path::ToolPath,
    plan::PlanOptions,
    robot::{LimitSet, Robot},
};
use nalgebra::{Matrix4, Vector4};
use serde_json::Value;
use viewer_support::firefox::Firefox;
use viewer_support::{urdf, Browser};

/// Every position the page reports agrees with ikpath to this, metres (and rotation entries).
const AGREE: f64 = 1e-6;

fn browser() -> &'static Browser {
    static B: OnceLock<Browser> = OnceLock::new();
    B.get_or_init(Browser::find)
}

fn out_dir(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("viewer_browser").join(name);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn write_page(name: &str, data: &ViewerData) -> (PathBuf, usize) {
    let page = to_html(data).unwrap();
    let file = out_dir(name).join("page.html");
    std::fs::write(&file, &page).unwrap();
    (file, page.len())
}

/// The joint vector the page shows at `t`: the sample at a sample time, else the linear
/// interpolation of the two around it (the page's documented rule).
fn joints_at(s: &StrategyData, t: f64) -> Joints {
    let i = s.times.partition_point(|&x| x <= t).saturating_sub(1);
    if i + 1 >= s.times.len() || t <= s.times[i] {
        return s.joints[i];
    }
    let w = (t - s.times[i]) / (s.times[i + 1] - s.times[i]);
    std::array::from_fn(|k| s.joints[i][k] + (s.joints[i + 1][k] - s.joints[i][k]) * w)
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn column_major(m: &Matrix4<f64>) -> Vec<f64> {
    m.as_slice().to_vec() // nalgebra stores column-major
}

/// Checks one state document against ikpath: time, duration, strategy, joints, tool position
/// (`fk(robot, q(t))`) and every link frame (`frames(q(t))`, by link name).
fn check_state(
    state: &Value,
    robot: &Robot,
    strategy: &StrategyData,
    t: f64,
    frames: &dyn Fn(&Joints) -> HashMap<String, Matrix4<f64>>,
) {
    assert_eq!(state["ready"], Value::Bool(true), "{state}");
    assert_eq!(state["strategy"].as_str(), Some(strategy.name.as_str()));
    assert!(
        (state["time"].as_f64().unwrap() - t).abs() < 1e-12,
        "time {} != {t}",
        state["time"]
    );
    assert!((state["duration"].as_f64().unwrap() - strategy.duration).abs() < 1e-12);
    let q = joints_at(strategy, t);
    let shown = numbers(&state["joints"]);
    for k in 0..6 {
        assert!(
            (shown[k] - q[k]).abs() < 1e-12,
            "joint {k} at t = {t}: {} vs {}",
            shown[k],
            q[k]
        );
    }
    let tool = fk(robot, &q).unwrap().position;
    let p = numbers(&state["tool_position"]);
    let err = ((p[0] - tool.x).powi(2) + (p[1] - tool.y).powi(2) + (p[2] - tool.z).powi(2)).sqrt();
    assert!(
        err <= AGREE,
        "tool position at t = {t}: {p:?} vs ikpath's FK {tool:?} ({err:e} m)"
    );
    let want = frames(&q);
    let links = state["links"].as_object().unwrap();
    assert_eq!(links.len(), want.len(), "the state has every link once");
    for (name, m) in &want {
        let got = numbers(links.get(name).unwrap_or_else(|| panic!("link {name} in the state")));
        let w = column_major(m);
        let worst = got.iter().zip(&w).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(
            worst <= AGREE,
            "link {name} at t = {t}: off by {worst:e}\n page {got:?}\n want {w:?}"
        );
    }
}

/// Loads every query in parallel: the states in query order.
fn states(page: &Path, queries: &[String]) -> Vec<Value> {
    std::thread::scope(|s| {
        let handles: Vec<_> = queries
            .iter()
            .map(|q| s.spawn(move || browser().state(page, q)))
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    })
}

/// Three sample times (at a fifth, half and four fifths of the samples) and one time between two
/// samples.
fn test_times(s: &StrategyData) -> Vec<f64> {
    let n = s.times.len();
    let mut t: Vec<f64> = [n / 5, n / 2, 4 * n / 5].iter().map(|&k| s.times[k]).collect();
    let k = n / 3;
    t.push(0.5 * (s.times[k] + s.times[k + 1]));
    t
}

// ---- data --------------------------------------------------------------------------------------

struct Executed {
    robot: Robot,
    path: ToolPath,
    trajectories: Vec<(String, Trajectory)>,
}

fn execute(robot: &Robot, path: &ToolPath, limits: LimitSet, kind: StrategyKind) -> ikpath::Result<Trajectory> {
    let options = PlanOptions {
        strategy: kind,
        limits,
        ..PlanOptions::default()
    };
    let plan = plan_path(robot, path, &options)?;
    let settings = options.settings(robot, path)?;
    trajectory::from_plan(robot, limits, path, &plan, &settings, &trajectory::Settings::default())
}

/// A paper experiment (1000 points) on the AKB-IRV1 without joint limits (where every point is
/// covered), executed by each of `strategies`.
fn executed(number: u8, strategies: &[(&str, StrategyKind)]) -> Executed {
    let robot = Robot::akb_irv1();
    let path = experiment(number, 1000).unwrap();
    let trajectories = strategies
        .iter()
        .map(|(name, kind)| {
            let t = execute(&robot, &path, LimitSet::None, *kind)
                .unwrap_or_else(|e| panic!("Experiment {number} executes with {name}: {e}"));
            (name.to_string(), t)
        })
        .collect();
    Executed {
        robot,
        path,
        trajectories,
    }
}

fn strategy_of(name: &str, t: &Trajectory) -> StrategyData {
    StrategyData::from_samples(name, &t.samples().unwrap(), None).unwrap()
}

fn preset_data(e: &Executed, title: &str) -> ViewerData {
    let mut data = ViewerData::new(title, ViewerRobot::from_robot(&e.robot));
    data.path = Some(ViewerPath::from_path(&e.path));
    for (name, t) in &e.trajectories {
        data.strategies.push(strategy_of(name, t));
    }
    data
}

/// The ABB IRB 2400's URDF, read as ikpath reads it, with the rates of the preset of the same arm
/// (the URDF has no accelerations): the same kinematics, so the same FK.
struct Irb2400 {
    urdf_text: String,
    urdf_dir: PathBuf,
    packages: PathBuf,
    robot: Robot,
    path: ToolPath,
    trajectory: Trajectory,
}

fn irb2400() -> &'static Irb2400 {
    static I: OnceLock<Irb2400> = OnceLock::new();
    I.get_or_init(|| {
        let packages = Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/abb_irb2400");
        let urdf_dir = packages.join("abb_irb2400_support/urdf");
        let file = urdf_dir.join("irb2400.urdf");
        let urdf_text = std::fs::read_to_string(&file).unwrap();
        let from_urdf = Robot::from_file(&file).unwrap();
        let rates = *Robot::preset("abb-irb2400-10").unwrap().rates();
        let robot = Robot::from_opw(
            "abb_irb2400",
            "urdf + preset rates",
            *from_urdf.opw(),
            *from_urdf.limits(),
            rates,
        )
        .unwrap()
        .with_frames(from_urdf.base_frame().copied(), from_urdf.tool_frame().copied())
        .unwrap();
        // the first seeded random path it executes with a reconfiguration (for its ghosts), else
        // the first it executes
        let mut first = None;
        for seed in 0..12 {
            let settings = RandomPathSettings {
                seed,
                points: 80,
                position_amplitude: 0.5,
                orientation_amplitude: 1.5,
                ..RandomPathSettings::default()
            };
            let Ok(path) = random_path(&robot, &settings) else {
                continue;
            };
            let Ok(t) = execute(&robot, &path, LimitSet::Table1, StrategyKind::Exact) else {
                continue;
            };
            let reconfigures = !t.summary().reconfigurations.is_empty();
            if reconfigures || first.is_none() {
                first = Some((path, t));
            }
            if reconfigures {
                break;
            }
        }
        let (path, trajectory) = first.expect("a random path the IRB 2400 executes");
        Irb2400 {
            urdf_text,
            urdf_dir,
            packages,
            robot,
            path,
            trajectory,
        }
    })
}

fn irb_data(i: &Irb2400, urdf_text: &str) -> ViewerData {
    let mut data = urdf::viewer_data(urdf_text, &i.urdf_dir, &i.packages, "tool0", false);
    data.title = "random path, exact planner".into();
    data.path = Some(ViewerPath::from_path(&i.path));
    data.strategies.push(strategy_of("exact", &i.trajectory));
    // a plate under the path, as a workpiece
    let points = &data.path.as_ref().unwrap().points;
    let n = points.len() as f64;
    let centre = |k: usize| points.iter().map(|p| p[k]).sum::<f64>() / n;
    let low = points.iter().map(|p| p[2]).fold(f64::INFINITY, f64::min);
    data.scene.objects.push(SceneObject {
        name: "workpiece".into(),
        geometry: Geometry::Box { size: [0.6, 0.6, 0.03] },
        pose: Transform::translation([centre(0), centre(1), low - 0.1]),
        colour: None,
    });
    data
}

// ---- tests -------------------------------------------------------------------------------------

/// A preset without meshes, drawn as capsules: the page's FK equals ikpath's at sample times
/// (where its joints are the trajectory's own) and between samples; the Experiment 4 page (1000
/// points, 42 s) stays under 5 MB.
#[test]
fn preset_page_poses_the_arm_as_ikpath_does() {
    let e = &executed(4, &[("exact", StrategyKind::Exact)]);
    let mut data = preset_data(e, "Experiment 4, 1000 points, no joint limits");
    // an OBJ tool and an STL fixture (used twice, embedded once), so that every mesh loader runs
    let obj = b"o torch\nv 0 0 0\nv 0.02 0 0\nv 0 0.02 0\nv 0 0 0.1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";
    let tool = data.add_mesh(MeshFormat::Obj, obj.to_vec());
    data.scene.tool = Some(SceneObject {
        name: "torch".into(),
        geometry: Geometry::Mesh {
            mesh: tool,
            scale: [1.0; 3],
        },
        pose: Transform::IDENTITY,
        colour: Some([0.8, 0.8, 0.85, 1.0]),
    });
    let stl = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("robots/abb_irb2400/abb_irb2400_support/meshes/irb2400/collision/link_1.stl");
    for (k, y) in [-0.5, 0.5].into_iter().enumerate() {
        let mesh = data.add_mesh(MeshFormat::Stl, std::fs::read(&stl).unwrap());
        assert_eq!(mesh, 1, "the same file twice is one mesh");
        data.scene.objects.push(SceneObject {
            name: format!("fixture {k}"),
            geometry: Geometry::Mesh { mesh, scale: [0.3; 3] },
            pose: Transform::translation([0.6, y, 0.0]),
            colour: None,
        });
    }
    let (page, bytes) = write_page("preset", &data);
    assert!(bytes < 5_000_000, "the Experiment 4 viewer is {bytes} bytes");
    println!(
        "Experiment 4 viewer: {bytes} bytes, {} samples",
        data.strategies[0].times.len()
    );
    let s = &data.strategies[0];
    let (_, traj) = &e.trajectories[0];
    let times = test_times(s);
    // at sample times the page's joints are the trajectory's own samples
    for &t in &times[..3] {
        let (q, _, _) = traj.sample(t);
        let shown = joints_at(s, t);
        assert!(q.iter().zip(&shown).all(|(a, b)| (a - b).abs() < 1e-12), "t = {t}");
    }
    let vr = &data.robot;
    let frames = |q: &Joints| -> HashMap<String, Matrix4<f64>> {
        let f = vr.link_frames(q).unwrap();
        vr.links.iter().zip(f).map(|(l, m)| (l.name.clone(), m)).collect()
    };
    let queries: Vec<String> = times.iter().map(|t| format!("t={t:?}")).collect();
    for (state, &t) in states(&page, &queries).iter().zip(&times) {
        check_state(state, &e.robot, s, t, &frames);
    }
}

/// The IRB 2400 from its URDF with its COLLADA meshes: the page's link frames equal the URDF's own
/// joint chain and its tool position ikpath's FK; the page is under 10 MB; a screenshot shows the
/// orange arm where the state's camera projects its links.
#[test]
fn urdf_page_with_meshes_poses_and_draws_the_arm() {
    let i = irb2400();
    let data = irb_data(i, &i.urdf_text);
    assert_eq!(data.meshes.len(), 7, "the seven visual DAE files, each once");
    let (page, bytes) = write_page("irb2400", &data);
    assert!(bytes < 10_000_000, "the IRB 2400 viewer is {bytes} bytes");
    println!("IRB 2400 viewer: {bytes} bytes");
    let s = &data.strategies[0];
    let frames = |q: &Joints| urdf::link_frames(&i.urdf_text, "tool0", q);
    // the URDF's chain and ikpath's URDF robot agree on the tool: the joint vectors mean the same
    for t in test_times(s) {
        let q = joints_at(s, t);
        let tool = frames(&q)["tool0"];
        let p = fk(&i.robot, &q).unwrap().position;
        assert!((tool.fixed_view::<3, 1>(0, 3) - p).norm() < 1e-9);
    }
    let times = test_times(s);
    let queries: Vec<String> = times.iter().map(|t| format!("t={t:?}")).collect();
    let mid = s.times[s.times.len() / 2];
    // The state's camera is the screenshot's when the page has the same inner size: the DOM is
    // dumped in a window of 1280 x 800 (whose inner size headless Chromium makes smaller), then
    // the screenshot is taken at exactly that inner size.
    // without the ghosts, which may be drawn over the arm
    let query = format!("t={mid:?}&ghosts=off");
    let (shot, sized) = std::thread::scope(|sc| {
        let pictured = sc.spawn(|| {
            let (dom, _) = browser().dump_dom_sized(&page, &query, 1280, 800);
            let sized = viewer_support::state_of(&dom).unwrap();
            let inner = numbers(&sized["camera"]["window"]);
            let shot = browser().screenshot(&page, &query, inner[0] as u32, inner[1] as u32);
            (shot, sized)
        });
        let loaded = states(&page, &queries);
        for (state, &t) in loaded.iter().zip(&times) {
            check_state(state, &i.robot, s, t, &frames);
        }
        pictured.join().unwrap()
    });
    check_state(&sized, &i.robot, s, mid, &frames);
    if let Some(f) = std::env::var_os("IKPATH_VIEWER_SCREENSHOT") {
        shot.write(Path::new(&f));
    }
    check_picture(&shot, &sized, "Chromium");
}

/// A screenshot of the IRB 2400 page (at `ghosts=off`) against its state: WebGL rendered, the
/// picture the state's camera size, the arm's orange where the camera projects its links, the
/// dark background in the canvas' corner.
fn check_picture(shot: &viewer_support::Image, sized: &Value, browser: &str) {
    assert_eq!(sized["webgl"], Value::Bool(true), "WebGL renders in headless {browser}");
    assert_eq!(sized["ghosts"], Value::from("off"));
    let inner = numbers(&sized["camera"]["window"]);
    assert_eq!((f64::from(shot.width), f64::from(shot.height)), (inner[0], inner[1]));
    let colours = shot.distinct_colours();
    assert!(colours > 1000, "a blank-looking screenshot: {colours} colours");
    // the arm's pixels where the camera projects the middle of the upper arm and of the forearm
    let vp = Matrix4::from_column_slice(&numbers(&sized["camera"]["view_projection"]));
    let viewport = numbers(&sized["camera"]["viewport"]);
    let origin = |name: &str| {
        let m = numbers(&sized["links"][name]);
        Vector4::new(m[12], m[13], m[14], 1.0)
    };
    let mut orange = 0;
    let probes = [("link_2", "link_3"), ("link_4", "link_5"), ("link_3", "link_4")];
    for (a, b) in probes {
        let world = (origin(a) + origin(b)) / 2.0;
        let clip = vp * world;
        let (nx, ny) = (clip.x / clip.w, clip.y / clip.w);
        assert!(nx.abs() < 1.0 && ny.abs() < 1.0, "{a}-{b} is in view");
        let x = viewport[0] + (nx + 1.0) / 2.0 * viewport[2];
        let y = viewport[1] + (1.0 - ny) / 2.0 * viewport[3];
        let [r, g, bl] = shot.at(x.round() as u32, y.round() as u32);
        let is_orange = r > 90 && i32::from(r) > i32::from(g) + 30 && g >= bl;
        println!("{browser}: {a}-{b} at ({x:.0}, {y:.0}): rgb({r}, {g}, {bl})");
        if is_orange {
            orange += 1;
        }
    }
    assert_eq!(
        orange,
        probes.len(),
        "the arm's colour where its links project in {browser}"
    );
    // and the background where nothing is (the top left corner of the canvas, above the floor)
    let [r, g, b] = shot.at(viewport[0] as u32 + 12, viewport[1] as u32 + 12);
    assert!(
        r < 60 && g < 60 && b < 60,
        "background at the corner in {browser}: rgb({r}, {g}, {b})"
    );
}

/// The library's page builder ([`ViewerData::build`], what `smooth --view`, `reproduce` and Python
/// call) on the IRB 2400's geometry model (its URDF's COLLADA visuals, the SRDF's disabled pairs)
/// in a cell (tests/data/cells/irb2400_cell.toml): the page's link frames are the model's own
/// (`RobotGeometry::link_frames`, its chain), its tool ikpath's FK, its clearance at a sample the
/// checker's; the cell's objects and the torch are in the page and draw without a warning.
#[test]
fn the_page_builder_draws_the_urdf_model_in_its_cell() {
    let i = irb2400();
    let geometry = RobotGeometry::from_urdf_file(&i.robot, &i.urdf_dir.join("irb2400.urdf"), &[])
        .unwrap()
        .with_disabled_pairs(
            &Srdf::from_file(i.packages.join("abb_irb2400_moveit_config/config/abb_irb2400.srdf"))
                .unwrap()
                .disabled_pairs(),
        )
        .unwrap();
    let scene =
        Scene::from_file(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/cells/irb2400_cell.toml")).unwrap();
    let checker = Checker::new(&geometry, &scene).unwrap();
    let mut input = ViewerInput::new("random path in the cell", &i.robot);
    input.geometry = Some(&geometry);
    input.scene = Some(&scene);
    input.checker = Some(&checker);
    input.path = Some(&i.path);
    input.strategies.push(("exact".into(), &i.trajectory));
    let data = ViewerData::build(&input).unwrap();
    let formats: Vec<MeshFormat> = data.meshes.iter().map(|m| m.format).collect();
    assert_eq!(
        formats.iter().filter(|f| **f == MeshFormat::Dae).count(),
        7,
        "the seven visual meshes"
    );
    assert_eq!(
        formats.iter().filter(|f| **f == MeshFormat::Stl).count(),
        1,
        "the fixture's mesh"
    );
    let names: Vec<&str> = data.scene.objects.iter().map(|o| o.name.as_str()).collect();
    assert_eq!(names, ["table", "post", "fixture"]);
    assert_eq!(data.scene.tool.as_ref().map(|t| t.name.as_str()), Some("torch"));
    let (page, bytes) = write_page("builder", &data);
    assert!(bytes < 10_000_000, "the IRB 2400 cell viewer is {bytes} bytes");
    println!("IRB 2400 cell viewer: {bytes} bytes");
    let s = &data.strategies[0];
    let frames = |q: &Joints| -> HashMap<String, Matrix4<f64>> {
        geometry
            .links()
            .iter()
            .zip(geometry.link_frames(q))
            .map(|(l, f)| (l.name.clone(), f.to_homogeneous()))
            .collect()
    };
    let times = test_times(s);
    let queries: Vec<String> = times.iter().map(|t| format!("t={t:?}")).collect();
    for (state, &t) in states(&page, &queries).iter().zip(&times) {
        check_state(state, &i.robot, s, t, &frames);
        if s.times.contains(&t) {
            let want = checker.clearance(&joints_at(s, t)).closest.unwrap().distance;
            let shown = state["clearance"].as_f64().unwrap();
            assert!((shown - want).abs() < 1e-12, "clearance at {t}: {shown} vs {want}");
        }
    }
}

/// Two strategies on one path (the exact planner without reconfiguration, the nearest-neighbour
/// baseline with several): `&strategy=NAME` switches, each with its own duration and joints, the
/// other drawn as the overlay unless `&overlay=none`; an unknown strategy or overlay, or a time that
/// is not a number, is an error state, not a silent default.
#[test]
fn two_strategies_switch_by_name() {
    let e = &executed(1, &[("exact", StrategyKind::Exact), ("nearest", StrategyKind::Nearest)]);
    let data = preset_data(e, "Experiment 1, 1000 points, no joint limits");
    assert!(
        data.strategies[1].ghosts.len() >= 2,
        "the nearest strategy reconfigures"
    );
    assert_ne!(
        data.strategies[0].duration, data.strategies[1].duration,
        "the strategies differ"
    );
    let (page, _) = write_page("two", &data);
    let vr = &data.robot;
    let frames = |q: &Joints| -> HashMap<String, Matrix4<f64>> {
        let f = vr.link_frames(q).unwrap();
        vr.links.iter().zip(f).map(|(l, m)| (l.name.clone(), m)).collect()
    };
    // (query, the strategy and time it poses, the overlay it must report)
    type Case<'a> = (String, Option<(&'a StrategyData, f64)>, Value);
    let mut cases: Vec<Case> = Vec::new();
    for (k, s) in data.strategies.iter().enumerate() {
        let other = &data.strategies[1 - k].name;
        let t = test_times(s);
        // by default the other strategy is the overlay; `overlay=none` removes it
        if k == 0 {
            cases.push((
                format!("t={:?}&strategy={}", t[1], s.name),
                Some((s, t[1])),
                Value::from(other.as_str()),
            ));
        } else {
            cases.push((
                format!("t={:?}&strategy={}&overlay=none", t[3], s.name),
                Some((s, t[3])),
                Value::Null,
            ));
        }
    }
    // without `t` the page plays: its state moves on and stays the arm's at the time it reports
    cases.push(("strategy=nearest".to_string(), None, Value::from("exact")));
    for bad in ["t=1&strategy=nope", "t=abc", "t=1&overlay=nope"] {
        cases.push((bad.to_string(), None, Value::Null));
    }
    let queries: Vec<String> = cases.iter().map(|(q, _, _)| q.clone()).collect();
    for (state, (query, case, overlay)) in states(&page, &queries).iter().zip(&cases) {
        match case {
            Some((s, t)) => {
                check_state(state, &e.robot, s, *t, &frames);
                assert_eq!(&state["overlay"], overlay, "{query}");
            }
            None if query == "strategy=nearest" => {
                let t = state["time"].as_f64().unwrap();
                assert!(t > 0.0, "playing: {state}");
                check_state(state, &e.robot, &data.strategies[1], t, &frames);
                assert_eq!(&state["overlay"], overlay, "{query}");
            }
            None => {
                assert_eq!(state["ready"], Value::Bool(false), "{query}: {state}");
                let error = state["error"].as_str().unwrap();
                assert!(error.contains("nope") || error.contains("abc"), "{query}: {error}");
            }
        }
    }
}

/// A URDF whose robot and link names are markup: the page shows them as text, runs no script and
/// creates no element from them, and its state names the link exactly.
#[test]
fn hostile_names_run_no_script() {
    let (page, t) = hostile_page("hostile");
    let (dom, _) = browser().dump_dom(&page, &format!("t={t:?}"), 3000);
    check_hostile_dom(&dom);
}

/// The IRB 2400 page with markup in its robot, link, object, strategy names and title, written
/// as `name`; and a time to load it at.
fn hostile_page(name: &str) -> (PathBuf, f64) {
    let i = irb2400();
    let (hostile, link) = (HOSTILE, HOSTILE_LINK);
    let xml = |s: &str| {
        s.replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;")
            .replace('"', "&quot;")
    };
    let text = i
        .urdf_text
        .replace("name=\"abb_irb2400\"", &format!("name=\"{}\"", xml(hostile)))
        .replace("\"link_6\"", &format!("\"{}\"", xml(link)));
    assert!(text.contains("&lt;/script&gt;"));
    let mut data = irb_data(i, &text);
    assert_eq!(data.robot.name, hostile);
    data.scene.objects[0].name = hostile.into();
    data.strategies[0].name = "<i id=\"pwned-strategy\">exact</i>".into();
    data.title = hostile.into();
    let (page, _) = write_page(name, &data);
    let s = &data.strategies[0];
    (page, s.times[s.times.len() / 2])
}

/// The hostile page's robot, link, object and strategy names.
const HOSTILE: &str = "</script><img src=x onerror=\"document.documentElement.setAttribute('data-pwned','1')\">";
const HOSTILE_LINK: &str = "<b id=\"pwned-link\">link_6</b>";

/// The DOM of the hostile page once ready: the names are text, never markup, and the state
/// names the link exactly.
fn check_hostile_dom(dom: &str) {
    let link = HOSTILE_LINK;
    let state = viewer_support::state_of(dom).unwrap();
    assert_eq!(state["ready"], Value::Bool(true));
    assert!(state["links"].get(link).is_some(), "the state names the link exactly");
    for injected in ["<img", "data-pwned=\"1\"", "<b id=", "<i id="] {
        assert!(
            !dom.contains(injected),
            "the DOM holds '{injected}': a name became markup"
        );
    }
    // shown as text, escaped by the DOM serializer
    let shown = "&lt;/script&gt;&lt;img src=x onerror=\"document.documentElement.setAttribute('data-pwned','1')\"&gt;";
    assert!(
        dom.contains(&format!("<h1 id=\"robot-name\">{shown}</h1>")),
        "the robot's name as text"
    );
    assert!(
        dom.contains("&lt;b id=\"pwned-link\"&gt;link_6&lt;/b&gt;"),
        "the link's name as text"
    );
    assert!(
        dom.contains("&lt;i id=\"pwned-strategy\"&gt;exact&lt;/i&gt;"),
        "the strategy's name as text"
    );
}

/// 10^5 samples in one strategy (over 2000 s at 50 Hz): the page is ready within the budget and
/// still poses the arm exactly.
#[test]
fn a_page_of_1e5_samples_loads_within_the_budget() {
    let robot = Robot::akb_irv1();
    let n = 100_000;
    let times: Vec<f64> = (0..n).map(|k| k as f64 / 50.0).collect();
    let joints: Vec<Joints> = times
        .iter()
        .map(|t| std::array::from_fn(|j| 0.8 * (0.01 * t * (j + 1) as f64).sin()))
        .collect();
    let names: Vec<String> = (0..n).map(|k| format!("track{}", 1 + k / 5000)).collect();
    let mut data = ViewerData::new("10^5 samples", ViewerRobot::from_robot(&robot));
    // 50 Hz data at the display rate: nothing is dropped
    let s = StrategyData::from_columns("long", &times, &joints, &names, None, 50.0).unwrap();
    assert_eq!(s.times.len(), n);
    data.strategies.push(s);
    let (page, bytes) = write_page("long", &data);
    println!("10^5-sample viewer: {bytes} bytes");
    let t = 1234.567;
    let (dom, wall) = browser().dump_dom(&page, &format!("t={t:?}"), 3000);
    println!("loaded in {wall:?} of wall time");
    let state = viewer_support::state_of(&dom).unwrap();
    let vr = &data.robot;
    let frames = |q: &Joints| -> HashMap<String, Matrix4<f64>> {
        let f = vr.link_frames(q).unwrap();
        vr.links.iter().zip(f).map(|(l, m)| (l.name.clone(), m)).collect()
    };
    check_state(&state, &robot, &data.strategies[0], t, &frames);
}

// ---- the same pages in Firefox ------------------------------------------------------------------

/// The IRB 2400 page in headless Firefox: its state equals ikpath's at the test times (the
/// URDF's own chain, ikpath's FK), and its picture shows the arm where the camera projects it.
#[test]
fn firefox_poses_and_draws_the_urdf_arm() {
    let i = irb2400();
    let data = irb_data(i, &i.urdf_text);
    let (page, _) = write_page("irb2400-firefox", &data);
    let s = &data.strategies[0];
    let frames = |q: &Joints| urdf::link_frames(&i.urdf_text, "tool0", q);
    let firefox = Firefox::start();
    for t in test_times(s) {
        let state = firefox.state(&page, &format!("t={t:?}"));
        check_state(&state, &i.robot, s, t, &frames);
    }
    let mid = s.times[s.times.len() / 2];
    let (sized, shot) = firefox.state_and_screenshot(&page, &format!("t={mid:?}&ghosts=off"), 1200, 760);
    check_state(&sized, &i.robot, s, mid, &frames);
    check_picture(&shot, &sized, "Firefox");
}

/// Two strategies on one page in Firefox: `&strategy=NAME` switches, and a bad query is an
/// error state.
#[test]
fn firefox_switches_strategies_and_refuses_bad_queries() {
    let e = &executed(1, &[("exact", StrategyKind::Exact), ("nearest", StrategyKind::Nearest)]);
    let data = preset_data(e, "Experiment 1, 1000 points, no joint limits");
    let (page, _) = write_page("two-firefox", &data);
    let vr = &data.robot;
    let frames = |q: &Joints| -> HashMap<String, Matrix4<f64>> {
        let f = vr.link_frames(q).unwrap();
        vr.links.iter().zip(f).map(|(l, m)| (l.name.clone(), m)).collect()
    };
    let firefox = Firefox::start();
    for s in &data.strategies {
        let t = test_times(s)[3];
        let state = firefox.state(&page, &format!("t={t:?}&strategy={}", s.name));
        check_state(&state, &e.robot, s, t, &frames);
    }
    for bad in ["t=1&strategy=nope", "t=abc"] {
        let state = firefox.state(&page, bad);
        assert_eq!(state["ready"], Value::Bool(false), "{bad}: {state}");
        assert!(state["error"]
            .as_str()
            .is_some_and(|e| e.contains("nope") || e.contains("abc")));
    }
}

/// The hostile page in Firefox: no name becomes markup or runs.
#[test]
fn firefox_runs_no_script_from_hostile_names() {
    let (page, t) = hostile_page("hostile-firefox");
    let dom = Firefox::start().dom(&page, &format!("t={t:?}"));
    check_hostile_dom(&dom);
}
