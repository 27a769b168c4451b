//! The geometry model: the chain's tool frame against `fk` (the IRB 2400's URDF and every preset),
//! the IRB 2400's links and meshes as shipped, mesh references resolved (package paths,
//! `ROS_PACKAGE_PATH`, the URDF's ancestors) and refused (the URI and the places searched named),
//! meshes in three formats read to the same triangles, caps checked before reading.

use std::path::{Path, PathBuf};

use ikpath::geometry::{Mesh, PackageResolver, RobotGeometry, Shape};
use ikpath::kinematics::fk;
use ikpath::robot::{Robot, PRESETS};

fn repo(p: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(p)
}

const IRB2400: &str = "robots/abb_irb2400/abb_irb2400_support/urdf/irb2400.urdf";

/// xorshift64*, seeded: joint vectors in `(-pi, pi)^6`.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn joints(&mut self) -> [f64; 6] {
        std::array::from_fn(|_| (self.next() * 2.0 - 1.0) * std::f64::consts::PI)
    }
}

fn seed() -> u64 {
    std::env::var("IKPATH_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0x5eed_c011)
}

fn assert_chain_is_fk(robot: &Robot, g: &RobotGeometry, cases: usize) {
    let mut rng = Rng(seed());
    for _ in 0..cases {
        let q = rng.joints();
        let want = fk(robot, &q).unwrap();
        let got = g.chain().tool(&q);
        let dp = (got.translation.vector - want.position).norm();
        let dr = (got.rotation.to_rotation_matrix().matrix() - want.rotation.matrix())
            .abs()
            .max();
        assert!(
            dp <= 1e-9 && dr <= 1e-9,
            "{}: chain tool frame off fk by {dp:e} m / {dr:e} at {q:?}",
            robot.name()
        );
    }
}

fn irb2400() -> (Robot, RobotGeometry) {
    let robot = Robot::from_file(repo(IRB2400)).unwrap();
    let g = RobotGeometry::from_urdf_file(&robot, &repo(IRB2400), &[]).unwrap();
    (robot, g)
}

#[test]
fn irb2400_chain_tool_frame_is_fk() {
    let (robot, g) = irb2400();
    assert!(!g.is_approximate());
    assert_eq!(g.tool_link(), Some("tool0"));
    assert_chain_is_fk(&robot, &g, 2000);
    // the URDF's tool link's own frame, through link_frames, is the same frame
    let tool = g.link_index("tool0").unwrap();
    let q = [0.3, -0.4, 0.5, 1.0, -0.7, 2.0];
    let f = g.link_frames(&q)[tool];
    assert!((f.translation.vector - fk(&robot, &q).unwrap().position).norm() <= 1e-9);
}

#[test]
fn every_preset_chain_tool_frame_is_fk() {
    for name in PRESETS {
        let robot = Robot::preset(name).unwrap();
        let g = RobotGeometry::approximate(&robot);
        assert!(g.is_approximate() && g.source().starts_with("approximate"));
        assert_chain_is_fk(&robot, &g, 300);
    }
}

#[test]
fn preset_with_base_and_tool_frames_chain_is_fk() {
    use ikpath::kinematics::Pose;
    let base = Pose::from_xyz_rpy([0.5, -0.2, 0.8], [0.3, -0.2, 1.0]).unwrap();
    let tool = Pose::from_xyz_rpy([0.01, 0.02, 0.15], [0.0, 0.4, -0.3]).unwrap();
    let robot = Robot::preset("kuka-kr6-r700-sixx")
        .unwrap()
        .with_frames(Some(base), Some(tool))
        .unwrap();
    assert_chain_is_fk(&robot, &RobotGeometry::approximate(&robot), 500);
}

#[test]
fn irb2400_links_bodies_and_meshes() {
    let (_, g) = irb2400();
    let body = |n: &str| g.links()[g.link_index(n).unwrap()].body;
    assert_eq!(
        [
            "base_link",
            "base",
            "link_1",
            "link_2",
            "link_3",
            "link_4",
            "link_5",
            "link_6",
            "tool0"
        ]
        .map(body),
        [0, 0, 1, 2, 3, 4, 5, 6, 6]
    );
    // every arm link has one collision mesh and one visual mesh, resolved inside the repository
    for n in ["base_link", "link_1", "link_2", "link_3", "link_4", "link_5", "link_6"] {
        let l = &g.links()[g.link_index(n).unwrap()];
        assert_eq!((l.collision.len(), l.visual.len()), (1, 1), "{n}");
        let Shape::Mesh(m) = &l.collision[0].shape else {
            panic!("{n}: not a mesh")
        };
        assert!(
            m.name().contains("collision") && m.triangles().len() > 50,
            "{n}: {}",
            m.name()
        );
        match &l.visual[0].geometry {
            ikpath::geometry::VisualGeometry::File { source, scale } => {
                assert!(source.uri.starts_with("package://abb_irb2400_support/"));
                assert!(source.file.is_file() && source.file.extension().unwrap() == "dae");
                assert_eq!(*scale, [1.0; 3]);
            }
            other => panic!("{n}: {other:?}"),
        }
        assert!(l.visual[0].color.is_some());
    }
    // link_2 takes link_2_whole.stl, as the URDF says
    let l2 = &g.links()[g.link_index("link_2").unwrap()];
    assert!(l2.collision[0]
        .shape
        .mesh()
        .unwrap()
        .name()
        .ends_with("link_2_whole.stl"));
}

#[test]
fn srdf_pairs_and_adjacency() {
    let (_, g) = irb2400();
    let srdf = ikpath::moveit::Srdf::from_file(repo(
        "robots/abb_irb2400/abb_irb2400_moveit_config/config/abb_irb2400.srdf",
    ))
    .unwrap();
    assert_eq!(srdf.disabled.len(), 15);
    let g = g.with_disabled_pairs(&srdf.disabled_pairs()).unwrap();
    let names: Vec<(String, String)> = g
        .self_pairs()
        .iter()
        .map(|&(i, j)| (g.links()[i].name.clone(), g.links()[j].name.clone()))
        .collect();
    // of the 21 pairs of the 7 arm links, 6 are adjacent and 15 disabled by the SRDF, some of them
    // the same: what is left is checked
    for (a, b) in &names {
        assert!(!srdf
            .disabled_pairs()
            .iter()
            .any(|(x, y)| (x == a && y == b) || (x == b && y == a)));
    }
    let expected: Vec<(String, String)> = [
        ("base_link", "link_4"),
        ("base_link", "link_5"),
        ("base_link", "link_6"),
        ("link_1", "link_4"),
        ("link_1", "link_5"),
        ("link_1", "link_6"),
    ]
    .iter()
    .map(|(a, b)| (a.to_string(), b.to_string()))
    .collect();
    assert_eq!(names, expected);
}

#[test]
fn resolver_order_and_package_named_dirs() {
    let r = PackageResolver::new(Path::new("/w/robots/pkg/urdf"), &[PathBuf::from("/explicit")])
        .with_ros_package_path(Some("/ros/a:/ros/pkg"));
    let c = r.candidates("package://pkg/meshes/m.stl").unwrap();
    let s: Vec<String> = c.iter().map(|p| p.display().to_string()).collect();
    assert_eq!(s[0], "/explicit/pkg/meshes/m.stl");
    assert_eq!(s[1], "/ros/a/pkg/meshes/m.stl");
    assert_eq!(s[2], "/ros/pkg/pkg/meshes/m.stl");
    assert_eq!(s[3], "/ros/pkg/meshes/m.stl"); // a ROS_PACKAGE_PATH entry that is the package
    assert_eq!(s[4], "/w/robots/pkg/urdf/pkg/meshes/m.stl");
    assert!(s.contains(&"/w/robots/pkg/meshes/m.stl".to_string())); // the URDF's package itself
    assert_eq!(
        r.candidates("file:///abs/m.stl").unwrap(),
        vec![PathBuf::from("/abs/m.stl")]
    );
    assert_eq!(
        r.candidates("file://rel/m.stl").unwrap(),
        vec![PathBuf::from("/w/robots/pkg/urdf/rel/m.stl")]
    );
    assert_eq!(
        r.candidates("m.stl").unwrap(),
        vec![PathBuf::from("/w/robots/pkg/urdf/m.stl")]
    );
    assert!(r
        .candidates("package://pkg")
        .unwrap_err()
        .contains("package://PACKAGE/PATH"));
    assert!(r.candidates("http://x/m.stl").unwrap_err().contains("'http'"));
}

/// A copy of the IRB 2400 URDF whose meshes point into another package, in a temporary folder.
fn urdf_elsewhere(dir: &Path, package: &str) -> PathBuf {
    let text = std::fs::read_to_string(repo(IRB2400)).unwrap();
    let text = text.replace("package://abb_irb2400_support/", &format!("package://{package}/"));
    let p = dir.join("robot.urdf");
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn package_path_finds_meshes_and_a_missing_mesh_names_uri_and_places() {
    let tmp = tempfile::tempdir().unwrap();
    let urdf = urdf_elsewhere(tmp.path(), "abb_irb2400_support");
    let robot = Robot::from_file(&urdf).unwrap();
    // not found: the URI and every place searched, in one line
    let e = RobotGeometry::from_urdf_str(
        &robot,
        &std::fs::read_to_string(&urdf).unwrap(),
        &urdf,
        &PackageResolver::new(tmp.path(), &[PathBuf::from("/nowhere")]).with_ros_package_path(None),
    )
    .unwrap_err()
    .to_string();
    assert!(!e.contains('\n'));
    assert_eq!(
        e,
        format!(
            "{}: link 'base_link' collision 1: mesh 'package://abb_irb2400_support/meshes/irb2400/collision/base_link.stl' not found; \
             looked in --package-path (/nowhere), ROS_PACKAGE_PATH (unset), {} and its ancestors",
            urdf.display(),
            tmp.path().display()
        )
    );
    // found through an explicit package path (the folder that holds the package)
    let g = RobotGeometry::from_urdf_str(
        &robot,
        &std::fs::read_to_string(&urdf).unwrap(),
        &urdf,
        &PackageResolver::new(tmp.path(), &[repo("robots/abb_irb2400")]).with_ros_package_path(None),
    )
    .unwrap();
    assert_eq!(g.links().iter().filter(|l| !l.collision.is_empty()).count(), 7);
    // and through ROS_PACKAGE_PATH
    let rpp = format!("/nowhere:{}", repo("robots/abb_irb2400").display());
    let g2 = RobotGeometry::from_urdf_str(
        &robot,
        &std::fs::read_to_string(&urdf).unwrap(),
        &urdf,
        &PackageResolver::new(tmp.path(), &[]).with_ros_package_path(Some(&rpp)),
    )
    .unwrap();
    assert_eq!(g, g2);
}

#[test]
fn the_geometry_of_another_robot_is_refused() {
    let (_, _) = irb2400();
    let other = Robot::preset("kuka-kr6-r700-sixx").unwrap();
    let e = RobotGeometry::from_urdf_file(&other, &repo(IRB2400), &[])
        .unwrap_err()
        .to_string();
    assert!(e.contains("not this robot's"), "{e}");
}

#[test]
fn stl_binary_ascii_and_obj_read_the_same_cube() {
    let d = repo("tests/data/meshes");
    let key = |m: &Mesh| {
        let mut t: Vec<[[i64; 3]; 3]> = m
            .triangles()
            .iter()
            .map(|t| {
                let mut v = t.map(|k| m.vertices()[k as usize].map(|c| (c * 1e6).round() as i64));
                // the same triangle from any starting vertex
                let r = (0..3).min_by_key(|&i| v[i]).unwrap();
                v.rotate_left(r);
                v
            })
            .collect();
        t.sort();
        t
    };
    let bin = Mesh::load(&d.join("cube.stl"), [1.0; 3]).unwrap();
    let ascii = Mesh::load(&d.join("cube_ascii.stl"), [1.0; 3]).unwrap();
    let obj = Mesh::load(&d.join("cube.obj"), [1.0; 3]).unwrap();
    assert_eq!(bin.triangles().len(), 12);
    assert_eq!(bin.vertices().len(), 8);
    assert_eq!(key(&bin), key(&ascii));
    // the OBJ's quads triangulate along another diagonal: compare the faces' vertex sets
    assert_eq!(obj.triangles().len(), 12);
    let corners = |m: &Mesh| {
        let mut v: Vec<[i64; 3]> = m
            .vertices()
            .iter()
            .map(|c| c.map(|x| (x * 1e6).round() as i64))
            .collect();
        v.sort();
        v.dedup();
        v
    };
    assert_eq!(corners(&obj), corners(&bin));
    // scale per axis
    let s = Mesh::load(&d.join("cube.stl"), [2.0, 1.0, 0.5]).unwrap();
    let max = |m: &Mesh, i: usize| m.vertices().iter().map(|v| v[i]).fold(f64::MIN, f64::max);
    assert_eq!((max(&s, 0), max(&s, 1), max(&s, 2)), (1.0, 0.5, 0.25));
}

#[test]
fn a_mesh_over_the_byte_cap_is_refused_before_it_is_read() {
    // a sparse file: its size says more than the cap, and no byte of it is ever read
    let tmp = tempfile::tempdir().unwrap();
    let p = tmp.path().join("huge.stl");
    let f = std::fs::File::create(&p).unwrap();
    f.set_len(ikpath::tol::MAX_MESH_BYTES + 1).unwrap();
    let e = Mesh::load(&p, [1.0; 3]).unwrap_err().to_string();
    assert_eq!(
        e,
        format!(
            "{}: {} bytes: larger than the {} bytes a mesh file may have (tol::MAX_MESH_BYTES)",
            p.display(),
            ikpath::tol::MAX_MESH_BYTES + 1,
            ikpath::tol::MAX_MESH_BYTES
        )
    );
}

#[test]
fn a_binary_stl_over_the_triangle_cap_is_refused_from_its_header() {
    // a sparse file whose size agrees with a header of 10^6 + 1 triangles: refused before a
    // triangle is read
    let tmp = tempfile::tempdir().unwrap();
    let p = tmp.path().join("over_cap.stl");
    let n = ikpath::tol::MAX_MESH_TRIANGLES as u64 + 1;
    let mut header = vec![0u8; 80];
    header.extend_from_slice(&(n as u32).to_le_bytes());
    std::fs::write(&p, &header).unwrap();
    std::fs::OpenOptions::new()
        .write(true)
        .open(&p)
        .unwrap()
        .set_len(84 + 50 * n)
        .unwrap();
    let e = Mesh::load(&p, [1.0; 3]).unwrap_err().to_string();
    assert_eq!(
        e,
        format!(
            "{}: binary STL of {n} triangles (its header): more than the {} a mesh may have (tol::MAX_MESH_TRIANGLES)",
            p.display(),
            ikpath::tol::MAX_MESH_TRIANGLES
        )
    );
}

#[test]
fn every_irb2400_mesh_is_finite_and_in_metres() {
    let (_, g) = irb2400();
    for l in g.links() {
        for p in &l.collision {
            let m = p.shape.mesh().unwrap();
            let r = m
                .vertices()
                .iter()
                .map(|v| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt())
                .fold(0.0, f64::max);
            // metres: a link of an arm of 1.5 m reach is well under 1.5 m from its frame
            assert!(r > 0.05 && r < 1.5, "{}: {r}", l.name);
        }
    }
}
