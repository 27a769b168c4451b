//! The ABB IRB 2400 cell of the collision and detour benches, and the same robot in
//! rs-opw-kinematics 3.0 (its meshes moved into the frames it places them by, primitives
//! tessellated), so both libraries answer the same queries; and [`window_wall`], the narrow passage
//! of the detour bench and of `tests/detour_cells.rs` (which includes this file), built from any
//! robot's geometry.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::sync::Arc;

use ikpath::collision::Checker;
use ikpath::geometry::{Mesh, Placed, RobotGeometry, Shape};
use ikpath::moveit::Srdf;
use ikpath::robot::{Joints, Robot};
use ikpath::scene::{Scene, SceneObject};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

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

/// Points whose convex hull, widened by the returned radius, holds `p`'s shape when `p` is placed
/// in `frame`.
pub fn hull(p: &Placed, frame: &Isometry3<f64>) -> (Vec<Point3<f64>>, f64) {
    let at = |v: [f64; 3]| frame * (p.origin * Point3::from(v));
    let corners = |h: [f64; 3]| -> Vec<Point3<f64>> {
        (0..8)
            .map(|i| {
                let s = |bit: usize, x: f64| if i & bit == 0 { -x } else { x };
                at([s(1, h[0]), s(2, h[1]), s(4, h[2])])
            })
            .collect()
    };
    match &p.shape {
        Shape::Box { size } => (corners(size.map(|x| x / 2.0)), 0.0),
        Shape::Cylinder { radius, length } => (corners([*radius, *radius, length / 2.0]), 0.0),
        Shape::Sphere { radius } => (vec![at([0.0; 3])], *radius),
        Shape::Capsule { radius, length } => (
            vec![at([0.0, 0.0, -length / 2.0]), at([0.0, 0.0, length / 2.0])],
            *radius,
        ),
        Shape::Mesh(m) => (m.vertices().iter().map(|v| at(*v)).collect(), 0.0),
    }
}

/// Every collision shape of the robot at `q`, the links' and the tool's (which rides on body 6),
/// as its body and [`hull`].
pub fn robot_parts(g: &RobotGeometry, tool: Option<&Placed>, q: &Joints) -> Vec<(usize, Vec<Point3<f64>>, f64)> {
    let frames = g.link_frames(q);
    let mut out = Vec::new();
    for (l, f) in g.links().iter().zip(&frames) {
        for p in &l.collision {
            let (points, radius) = hull(p, f);
            out.push((l.body, points, radius));
        }
    }
    if let Some(t) = tool {
        let (points, radius) = hull(t, &g.chain().tool(q));
        out.push((6, points, radius));
    }
    out
}

/// A rectangle in the wall's plane: `x` along the wall from the base axis, `z` up (metres).
#[derive(Debug, Clone, Copy)]
pub struct Rect {
    pub x: (f64, f64),
    pub z: (f64, f64),
}

impl Rect {
    pub const EMPTY: Rect = Rect {
        x: (f64::INFINITY, f64::NEG_INFINITY),
        z: (f64::INFINITY, f64::NEG_INFINITY),
    };

    pub fn holds(&self, x: f64, z: f64) -> bool {
        (self.x.0..=self.x.1).contains(&x) && (self.z.0..=self.z.1).contains(&z)
    }

    pub fn widened(self, x: f64, z: f64, by: f64) -> Rect {
        Rect {
            x: (self.x.0.min(x - by), self.x.1.max(x + by)),
            z: (self.z.0.min(z - by), self.z.1.max(z + by)),
        }
    }
}

/// A wall of thin boxes with one window, built by [`window_wall`].
pub struct WindowWall {
    /// The wall's boxes (the window open).
    pub wall: Vec<SceneObject>,
    /// The boxes that close the window.
    pub panes: Vec<SceneObject>,
    /// The wall's plane: its direction along the wall from the base axis (horizontal).
    pub along: Vector3<f64>,
    /// The opening around the base and turret (their radius about the axis, both sides), the
    /// upper arm and the elbow.
    pub around_base: Vec<Rect>,
    /// The window: around the forearm, the wrist and the flange with the tool.
    pub window: Vec<Rect>,
}

/// The wall through the base axis in the plane of the arm at `pass`, which every base rotation
/// from one side of that plane to the other must cross (the arm's chain, `b = 0`, lies in a plane
/// of the base axis at every configuration, so at the wall's base angle the whole chain from
/// shoulder to wrist lies in the wall's middle plane). The wall reaches beyond anything the robot
/// can reach, on both sides of the base, above and below: a bound from the robot's own geometry,
/// the distances between consecutive joint origins (fixed) plus each body's extent from its
/// joint. It is open, with `spare` metres to spare around the robot's parts in the wall's plane,
/// in one rectangle per body: around the base and turret at every base angle (their radius about
/// the axis), and around the upper arm and the elbow; and the window, around the forearm, the
/// wrist and the flange with the tool. The rectangle of a body holds its points at `pass` and where
/// they cross the wall's plane when the arm turns in that posture (each at its distance from the
/// base axis, on the side it faces: a wide upper arm crosses wider than it stands). Everything
/// else is boxes `thickness` thick: the cells of the grid of the rectangles' edges, merged.
pub fn window_wall(g: &RobotGeometry, tool: Option<&Placed>, pass: &Joints, spare: f64, thickness: f64) -> WindowWall {
    let bodies = g.chain().frames(pass);
    let wrist = bodies[5].translation.vector;
    let along = Vector3::new(wrist.x, wrist.y, 0.0).normalize();
    let parts = robot_parts(g, tool, pass);
    let of_body = |k: usize| parts.iter().filter(move |(b, _, _)| *b == k);
    // where each point of body k is at `pass` and where it crosses the wall's plane when the arm
    // turns about the base axis in that posture (at its distance from the axis, on the side it
    // faces)
    let bound = |k: usize| {
        of_body(k).fold(Rect::EMPTY, |r, (_, points, radius)| {
            points.iter().fold(r, |r, p| {
                let x = p.coords.dot(&along);
                let crossing = p.x.hypot(p.y).copysign(x);
                r.widened(x, p.z, radius + spare).widened(crossing, p.z, radius + spare)
            })
        })
    };
    let turret_radius = parts
        .iter()
        .filter(|(b, _, _)| *b <= 1)
        .flat_map(|(_, points, radius)| points.iter().map(move |p| p.x.hypot(p.y) + radius))
        .fold(0.0, f64::max);
    let turret = Rect {
        x: (-turret_radius - spare, turret_radius + spare),
        z: (bound(0).z.0.min(bound(1).z.0), bound(0).z.1.max(bound(1).z.1)),
    };
    let around_base = vec![turret, bound(2), bound(3)];
    let window: Vec<Rect> = (4..7).map(bound).collect();
    // the reach: a point of body k is within the joint distances up to joint k plus its distance
    // from joint k, at every configuration
    let (mut chain, mut reach) = (0.0, 0.0_f64);
    for (k, frame) in bodies.iter().enumerate() {
        let joint = Point3::from(frame.translation.vector);
        let extent = of_body(k)
            .flat_map(|(_, points, radius)| points.iter().map(move |p| (p - joint).norm() + radius))
            .fold(0.0, f64::max);
        reach = reach.max(chain + extent);
        if let Some(next) = bodies.get(k + 1) {
            chain += (next.translation.vector - frame.translation.vector).norm();
        }
    }
    let outer = reach + spare;
    let opening: Vec<Rect> = around_base.iter().chain(&window).copied().collect();
    let edges = |f: &dyn Fn(&Rect) -> [f64; 2]| {
        let mut e: Vec<f64> = opening.iter().flat_map(f).chain([-outer, outer]).collect();
        e.sort_by(f64::total_cmp);
        // edges that differ by rounding only (the same joint's offset reached two ways) are one
        e.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
        e
    };
    let xs = edges(&|r| [r.x.0, r.x.1]);
    let zs = edges(&|r| [r.z.0, r.z.1]);
    let slab = |name: String, x: (f64, f64), z: (f64, f64)| SceneObject {
        name,
        placed: Placed::new(
            Shape::Box {
                size: [x.1 - x.0, thickness, z.1 - z.0],
            },
            Isometry3::from_parts(
                Translation3::from(along * ((x.0 + x.1) / 2.0) + Vector3::z() * ((z.0 + z.1) / 2.0)),
                UnitQuaternion::from_euler_angles(0.0, 0.0, along.y.atan2(along.x)),
            ),
        ),
        file: None,
    };
    // the grid's cells for which `solid` holds (at their centres): runs along x, then runs of the
    // same extent in consecutive rows, merged
    let boxes = |solid: &dyn Fn(f64, f64) -> bool, name: &str| {
        let mut runs: Vec<((f64, f64), (f64, f64))> = Vec::new();
        for z in zs.windows(2) {
            let mut run: Option<(f64, f64)> = None;
            for x in xs.windows(2) {
                if solid((x[0] + x[1]) / 2.0, (z[0] + z[1]) / 2.0) {
                    run = Some((run.map_or(x[0], |r| r.0), x[1]));
                } else if let Some(r) = run.take() {
                    runs.push((r, (z[0], z[1])));
                }
            }
            runs.extend(run.map(|r| (r, (z[0], z[1]))));
        }
        let mut merged: Vec<((f64, f64), (f64, f64))> = Vec::new();
        for (x, z) in runs {
            match merged.iter_mut().find(|(mx, mz)| *mx == x && mz.1 == z.0) {
                Some(m) => m.1 .1 = z.1,
                None => merged.push((x, z)),
            }
        }
        merged
            .into_iter()
            .enumerate()
            .map(|(i, (x, z))| slab(format!("{name} {i}"), x, z))
            .collect::<Vec<_>>()
    };
    let inside = |rs: &[Rect], x: f64, z: f64| rs.iter().any(|r| r.holds(x, z));
    WindowWall {
        wall: boxes(&|x, z| !inside(&opening, x, z), "wall"),
        panes: boxes(&|x, z| inside(&window, x, z) && !inside(&around_base, x, z), "pane"),
        along,
        around_base,
        window,
    }
}

fn at_fraction(a: &Joints, b: &Joints, s: f64) -> Joints {
    std::array::from_fn(|j| a[j] + s * (b[j] - a[j]))
}

/// `q` with joint 1 at `base`.
pub fn turned(q: &Joints, base: f64) -> Joints {
    let mut out = *q;
    out[0] = base;
    out
}

/// A base rotation through a [`window_wall`]: the scenes with the window open and closed, their
/// checkers, the ends and the pass posture.
pub struct WindowPassage {
    pub open: Scene,
    pub closed: Scene,
    pub open_checker: Checker,
    pub closed_checker: Checker,
    pub start: Joints,
    pub goal: Joints,
    pub pass: Joints,
}

/// The rotation of `posture` from `pass`'s base angle `- half_turn` to `+ half_turn` through a
/// [`window_wall`] for `pass` (upper arm upright, forearm level) in `base` (its clearance and tool;
/// its objects replaced by the wall), with what makes it a narrow passage asserted: the arm's chain
/// lies in the wall's plane at `pass`; the ends are clear with the window open and closed (the base
/// is off the wall) and the direct motion collides where it crosses the wall; a way through the
/// window is clear (into the pass posture, the rotation in it, out of it: re-sampled at 2000
/// points per edge); the window is narrow (the forearm tilted so that the wrist centre moves by
/// twice `spare`, up or down, hits the wall at the wall's base angle); and the arm in the pass
/// posture is clear in the window and blocked by the panes that close it.
pub fn window_passage(
    g: &RobotGeometry,
    base: &Scene,
    pass: &Joints,
    posture: &Joints,
    half_turn: f64,
    spare: f64,
    thickness: f64,
) -> WindowPassage {
    let bodies = g.chain().frames(pass);
    let at = |k: usize| bodies[k].translation.vector;
    let upper = at(3) - at(2);
    assert!(upper.x.hypot(upper.y) < 1e-12, "the upper arm is upright at the pass");
    assert!((at(5).z - at(4).z).abs() < 1e-12, "the forearm is level at the pass");
    let w = window_wall(g, base.tool.as_ref().map(|t| &t.placed), pass, spare, thickness);
    let normal = Vector3::z().cross(&w.along);
    assert!(
        (1..7).all(|k| at(k).dot(&normal).abs() < 1e-12),
        "the chain lies in the wall's plane at the pass"
    );
    let reach = |rs: &[Rect]| rs.iter().map(|r| r.x.1).fold(f64::NEG_INFINITY, f64::max);
    assert!(
        reach(&w.window) > reach(&w.around_base) + 0.1,
        "the window reaches out of the opening around the base"
    );
    let scene = |objects: Vec<SceneObject>| Scene {
        objects,
        ..base.clone()
    };
    let open = scene(w.wall.clone());
    let closed = scene([w.wall.clone(), w.panes.clone()].concat());
    let (open_checker, closed_checker) = (Checker::new(g, &open).unwrap(), Checker::new(g, &closed).unwrap());
    let (start, goal) = (
        turned(posture, pass[0] - half_turn),
        turned(posture, pass[0] + half_turn),
    );
    for c in [&open_checker, &closed_checker] {
        assert!(
            c.is_clear(&start) && c.is_clear(&goal),
            "the ends are clear (the base is off the wall)"
        );
        assert!(
            !c.is_clear(&at_fraction(&start, &goal, 0.5)),
            "the direct motion collides where it crosses the wall"
        );
    }
    let way = [start, turned(pass, start[0]), turned(pass, goal[0]), goal];
    for (k, e) in way.windows(2).enumerate() {
        for i in 0..=2000 {
            let q = at_fraction(&e[0], &e[1], i as f64 / 2000.0);
            assert!(
                open_checker.is_clear(&q),
                "the way through the window, edge {k}, collides at {q:?}"
            );
        }
    }
    let tilt = 2.0 * spare / (at(5) - at(3)).norm();
    for sign in [-1.0, 1.0] {
        let mut q = *pass;
        q[2] += sign * tilt;
        assert!(
            !open_checker.is_clear(&q),
            "the forearm tilted by {:.3} rad passes the window",
            sign * tilt
        );
    }
    assert!(
        open_checker.is_clear(pass) && !closed_checker.is_clear(pass),
        "the arm in the pass posture passes through the window"
    );
    WindowPassage {
        open,
        closed,
        open_checker,
        closed_checker,
        start,
        goal,
        pass: *pass,
    }
}
