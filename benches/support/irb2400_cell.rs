//! The ABB IRB 2400 cell of the collision and detour benches, and the same robot in
//! rs-opw-kinematics 3.0 (its meshes moved into the frames it places them by, primitives
//! tessellated), so both libraries answer the same queries.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::sync::Arc;

use ikpath::collision::Checker;
use ikpath::geometry::{Mesh, Placed, RobotGeometry, Shape};
use ikpath::moveit::Srdf;
use ikpath::robot::Robot;
use ikpath::scene::{Scene, SceneObject};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion};

pub fn repo(p: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(p)
}

/// A torus of `n x m` quads (2 n m triangles), major radius `big`, minor `small`, about local z.
pub fn torus(n: usize, m: usize, big: f64, small: f64) -> Mesh {
    let mut v = Vec::new();
    for i in 0..n {
        let u = i as f64 / n as f64 * std::f64::consts::TAU;
        for j in 0..m {
            let w = j as f64 / m as f64 * std::f64::consts::TAU;
            let r = big + small * w.cos();
            v.push([r * u.cos(), r * u.sin(), small * w.sin()]);
        }
    }
    let mut t = Vec::new();
    let id = |i: usize, j: usize| ((i % n) * m + (j % m)) as u32;
    for i in 0..n {
        for j in 0..m {
            t.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            t.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    Mesh::from_triangles("torus", v, t).unwrap()
}

pub fn iso(xyz: [f64; 3], rpy: [f64; 3]) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(xyz[0], xyz[1], xyz[2]),
        UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]),
    )
}

pub struct Cell {
    pub robot: Robot,
    pub geometry: RobotGeometry,
    pub scene: Scene,
    pub srdf: Srdf,
}

pub fn cell() -> Cell {
    let urdf = repo("robots/abb_irb2400/abb_irb2400_support/urdf/irb2400.urdf");
    let robot = Robot::from_file(&urdf).unwrap();
    let srdf = Srdf::from_file(repo(
        "robots/abb_irb2400/abb_irb2400_moveit_config/config/abb_irb2400.srdf",
    ))
    .unwrap();
    let geometry = RobotGeometry::from_urdf_file(&robot, &urdf, &[])
        .unwrap()
        .with_disabled_pairs(&srdf.disabled_pairs())
        .unwrap();
    let object = |name: &str, shape: Shape, pose: Isometry3<f64>| SceneObject {
        name: name.into(),
        placed: Placed::new(shape, pose),
        file: None,
    };
    let scene = Scene {
        source: "bench cell".into(),
        clearance: 0.0,
        self_clearance: 0.0,
        allow: vec![],
        objects: vec![
            object(
                "table",
                Shape::Box { size: [0.8, 1.6, 0.05] },
                iso([1.3, 0.0, 0.375], [0.0; 3]),
            ),
            object(
                "post",
                Shape::Cylinder {
                    radius: 0.08,
                    length: 1.6,
                },
                iso([0.9, 0.9, 0.8], [0.0; 3]),
            ),
            // a workpiece ring of 3000 triangles standing on the table
            object(
                "ring",
                Shape::Mesh(Arc::new(torus(60, 25, 0.2, 0.04))),
                iso([1.25, 0.0, 0.64], [std::f64::consts::FRAC_PI_2, 0.0, 0.0]),
            ),
        ],
        tool: Some(object(
            "torch",
            Shape::Cylinder {
                radius: 0.02,
                length: 0.12,
            },
            iso([0.0, 0.0, 0.06], [0.0; 3]),
        )),
    };
    Cell {
        robot,
        geometry,
        scene,
        srdf,
    }
}

/// A mesh of ikpath's in parry3d 0.27 (f32), its vertices mapped by `t`.
pub fn to_parry32(placed: &Placed, t: &Isometry3<f64>) -> parry3d::shape::TriMesh {
    use parry3d::math::Vector as V;
    let (vertices, triangles): (Vec<[f64; 3]>, Vec<[u32; 3]>) = match &placed.shape {
        Shape::Mesh(m) => (m.vertices().to_vec(), m.triangles().to_vec()),
        // rs-opw-kinematics checks triangle meshes only: primitives as a fine tessellation
        other => tessellate(other),
    };
    let v: Vec<V> = vertices
        .iter()
        .map(|p| {
            let x = t * (placed.origin * Point3::from(*p));
            V::new(x.x as f32, x.y as f32, x.z as f32)
        })
        .collect();
    parry3d::shape::TriMesh::new(v, triangles).unwrap()
}

/// Boxes as 12 triangles, cylinders as 64-sided prisms.
pub fn tessellate(s: &Shape) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    match s {
        Shape::Box { size } => {
            let h = size.map(|x| x / 2.0);
            let v: Vec<[f64; 3]> = (0..8)
                .map(|i| {
                    [
                        if i & 1 == 0 { -h[0] } else { h[0] },
                        if i & 2 == 0 { -h[1] } else { h[1] },
                        if i & 4 == 0 { -h[2] } else { h[2] },
                    ]
                })
                .collect();
            let q = [
                [0, 1, 3, 2],
                [4, 6, 7, 5],
                [0, 4, 5, 1],
                [2, 3, 7, 6],
                [0, 2, 6, 4],
                [1, 5, 7, 3],
            ];
            let t = q
                .iter()
                .flat_map(|f| [[f[0], f[1], f[2]], [f[0], f[2], f[3]]])
                .collect();
            (v, t)
        }
        Shape::Cylinder { radius, length } => {
            let n = 64u32;
            let mut v = Vec::new();
            for z in [-length / 2.0, length / 2.0] {
                for i in 0..n {
                    let a = i as f64 / n as f64 * std::f64::consts::TAU;
                    v.push([radius * a.cos(), radius * a.sin(), z]);
                }
            }
            v.push([0.0, 0.0, -length / 2.0]);
            v.push([0.0, 0.0, length / 2.0]);
            let mut t = Vec::new();
            for i in 0..n {
                let j = (i + 1) % n;
                t.push([i, j, n + j]);
                t.push([i, n + j, n + i]);
                t.push([2 * n, j, i]);
                t.push([2 * n + 1, n + i, n + j]);
            }
            (v, t)
        }
        _ => unreachable!("the bench cell has boxes, cylinders and meshes"),
    }
}

/// rs-opw-kinematics' robot with the same meshes: each link's mesh moved into the frame of the
/// joint pose rs-opw-kinematics places it by, the scene's primitives tessellated.
pub fn rs_opw(c: &Cell) -> (rs_opw_kinematics::kinematics_with_shape::KinematicsWithShape, Checker) {
    rs_opw_within(c, [-10.0; 6], [10.0; 6])
}

/// [`rs_opw`] with joint limits (radians) as its constraints.
pub fn rs_opw_within(
    c: &Cell,
    lower: [f64; 6],
    upper: [f64; 6],
) -> (rs_opw_kinematics::kinematics_with_shape::KinematicsWithShape, Checker) {
    use rs_opw_kinematics::collisions::{CheckMode, CollisionBody, SafetyDistances, NEVER_COLLIDES};
    use rs_opw_kinematics::kinematic_traits::{Kinematics, J_BASE};
    use rs_opw_kinematics::parameters::opw_kinematics::Parameters;
    let p = c.robot.opw();
    let params = Parameters {
        a1: p.a1,
        a2: p.a2,
        b: p.b,
        c1: p.c1,
        c2: p.c2,
        c3: p.c3,
        c4: p.c4,
        offsets: p.offsets,
        sign_corrections: p.sign_corrections,
        dof: 6,
    };
    let plain = rs_opw_kinematics::kinematics_impl::OPWKinematics::new(params);
    let q0 = [0.0; 6];
    let joint_poses = plain.forward_with_joint_poses(&q0);
    let to_iso = |pose: &rs_opw_kinematics::pose::Pose| {
        let (t, r) = (pose.translation, pose.rotation);
        Isometry3::from_parts(
            Translation3::new(t.x, t.y, t.z),
            UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(r.w, r.x, r.y, r.z)),
        )
    };
    let g = &c.geometry;
    let frames = g.link_frames(&q0);
    let link = |n: &str| g.link_index(n).unwrap();
    let mesh_in = |name: &str, frame: &Isometry3<f64>| {
        let i = link(name);
        to_parry32(&g.links()[i].collision[0], &(frame.inverse() * frames[i]))
    };
    let joint_meshes: [parry3d::shape::TriMesh; 6] =
        std::array::from_fn(|j| mesh_in(&format!("link_{}", j + 1), &to_iso(&joint_poses[j])));
    let base = mesh_in("base_link", &Isometry3::identity());
    // the tool's mesh rides on joint 6's pose
    let tool_frame = g.chain().tool(&q0);
    let torch = c.scene.tool.as_ref().unwrap();
    let tool = to_parry32(&torch.placed, &(to_iso(&joint_poses[5]).inverse() * tool_frame));
    let env: Vec<CollisionBody> = c
        .scene
        .objects
        .iter()
        .map(|o| CollisionBody {
            mesh: to_parry32(&o.placed, &Isometry3::identity()),
            pose: rs_opw_kinematics::pose::Pose32::IDENTITY,
        })
        .collect();
    // the SRDF's disabled pairs, in its joint numbering
    let index = |n: &str| match n {
        "base_link" => J_BASE,
        other => other.strip_prefix("link_").unwrap().parse::<usize>().unwrap() - 1,
    };
    let special: Vec<((usize, usize), f32)> = c
        .srdf
        .disabled_pairs()
        .iter()
        .map(|(a, b)| {
            let (i, j) = (index(a), index(b));
            // NEVER_COLLIDES (-1) itself is turned into "touch only" by rs-opw-kinematics 3.0's
            // validation (its range NEVER_COLLIDES..TOUCH_ONLY includes -1): any value below it skips
            ((i.min(j), i.max(j)), 2.0 * NEVER_COLLIDES)
        })
        .collect();
    let safety = SafetyDistances {
        to_environment: 0.0,
        to_robot_default: 0.0,
        special_distances: SafetyDistances::distances(&special),
        mode: CheckMode::FirstCollisionOnly,
    };
    let robot = rs_opw_kinematics::kinematics_with_shape::KinematicsWithShape::with_safety(
        params,
        rs_opw_kinematics::constraints::Constraints::new(lower, upper, 0.0),
        joint_meshes,
        base,
        rs_opw_kinematics::pose::Pose::IDENTITY,
        tool,
        rs_opw_kinematics::pose::Pose::IDENTITY,
        env,
        safety,
    );
    (robot, Checker::new(&c.geometry, &c.scene).unwrap())
}

pub struct Rng(pub u64);
impl Rng {
    pub fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn within(&mut self, robot: &Robot) -> [f64; 6] {
        let l = robot.limits();
        std::array::from_fn(|i| l[i].min + (l[i].max - l[i].min) * self.unit())
    }
}
