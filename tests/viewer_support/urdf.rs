//! A URDF drawn by the viewer, for the tests: every link of the file in tree order, its joint's
//! origin and axis, its `<visual>` shapes (else its `<collision>` shapes) with the mesh files read
//! from a ROS package path; and, as a second route to the same frames, the URDF's own forward
//! kinematics composed directly from urdf-rs's structures.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use ikpath::robot::Joints;
use ikpath::viewer::{
    Geometry, JointInfo, LinkJoint, MeshFormat, Transform, ViewerData, ViewerLink, ViewerRobot, Visual,
};
use nalgebra::{Matrix4, Rotation3, Translation3, Unit, UnitQuaternion, Vector3};

/// The movable joints of the chain from the root link to `tool`, in chain order (joint vector
/// order), and every link in parent-before-child order with the joint that ends in it.
struct Tree<'a> {
    root: &'a str,
    /// (link, the joint whose child it is)
    order: Vec<(&'a str, Option<&'a urdf_rs::Joint>)>,
    movable: Vec<&'a str>,
}

fn tree<'a>(robot: &'a urdf_rs::Robot, tool: &str) -> Tree<'a> {
    let child_of: HashMap<&str, &urdf_rs::Joint> = robot.joints.iter().map(|j| (j.child.link.as_str(), j)).collect();
    let root = robot
        .links
        .iter()
        .map(|l| l.name.as_str())
        .find(|n| !child_of.contains_key(n))
        .expect("a root link");
    let mut order = vec![(root, None)];
    let mut k = 0;
    while k < order.len() {
        let parent = order[k].0;
        for j in robot.joints.iter().filter(|j| j.parent.link == parent) {
            order.push((j.child.link.as_str(), Some(j)));
        }
        k += 1;
    }
    let mut movable = Vec::new();
    let mut at = tool;
    while let Some(j) = child_of.get(at) {
        if !matches!(j.joint_type, urdf_rs::JointType::Fixed) {
            movable.push(j.name.as_str());
        }
        at = j.parent.link.as_str();
    }
    movable.reverse();
    assert_eq!(movable.len(), 6, "a 6-axis chain to {tool}");
    Tree { root, order, movable }
}

fn transform_of(o: &urdf_rs::Pose) -> Transform {
    Transform::from_xyz_rpy([o.xyz[0], o.xyz[1], o.xyz[2]], [o.rpy[0], o.rpy[1], o.rpy[2]])
}

/// `package://PKG/REL` as `packages/PKG/REL`, `file://ABS` and relative names against the URDF's
/// folder.
fn resolve(uri: &str, urdf_dir: &Path, packages: &Path) -> PathBuf {
    if let Some(rest) = uri.strip_prefix("package://") {
        packages.join(rest)
    } else if let Some(rest) = uri.strip_prefix("file://") {
        PathBuf::from(rest)
    } else {
        urdf_dir.join(uri)
    }
}

/// The viewer data of a URDF file's robot (no trajectory yet): shapes from `<visual>` (or
/// `<collision>` when `collision` is set), meshes read from `packages` (a ROS package path).
pub fn viewer_data(urdf_text: &str, urdf_dir: &Path, packages: &Path, tool: &str, collision: bool) -> ViewerData {
    let robot = urdf_rs::read_from_string(urdf_text).expect("a URDF");
    let t = tree(&robot, tool);
    let index: HashMap<&str, usize> = t.order.iter().enumerate().map(|(i, (n, _))| (*n, i)).collect();
    let mut data = ViewerData::new("", ViewerRobot::from_robot(&ikpath::robot::Robot::akb_irv1()));
    let mut links = Vec::new();
    for (name, joint) in &t.order {
        let link = robot.links.iter().find(|l| l.name == *name).unwrap();
        let (parent, origin, lj) = match joint {
            None => (None, Transform::IDENTITY, None),
            Some(j) => {
                let lj = t.movable.iter().position(|m| *m == j.name).map(|index| {
                    let a = Vector3::new(j.axis.xyz[0], j.axis.xyz[1], j.axis.xyz[2]).normalize();
                    LinkJoint {
                        index,
                        axis: a.into(),
                        sign: 1.0,
                        offset: 0.0,
                    }
                });
                (Some(index[j.parent.link.as_str()]), transform_of(&j.origin), lj)
            }
        };
        let shapes: Vec<(&urdf_rs::Geometry, &urdf_rs::Pose, Option<[f64; 4]>)> = if collision || link.visual.is_empty()
        {
            link.collision.iter().map(|c| (&c.geometry, &c.origin, None)).collect()
        } else {
            link.visual
                .iter()
                .map(|v| {
                    let rgba = v.material.as_ref().and_then(|m| m.color.as_ref()).map(|c| c.rgba.0);
                    (&v.geometry, &v.origin, rgba)
                })
                .collect()
        };
        let mut visuals = Vec::new();
        for (g, o, rgba) in shapes {
            let geometry = match g {
                urdf_rs::Geometry::Box { size } => Geometry::Box { size: size.0 },
                urdf_rs::Geometry::Cylinder { radius, length } => Geometry::Cylinder {
                    radius: *radius,
                    length: *length,
                },
                urdf_rs::Geometry::Capsule { radius, length } => Geometry::Capsule {
                    radius: *radius,
                    length: *length,
                },
                urdf_rs::Geometry::Sphere { radius } => Geometry::Sphere { radius: *radius },
                urdf_rs::Geometry::Mesh { filename, scale } => {
                    let file = resolve(filename, urdf_dir, packages);
                    let format = MeshFormat::from_path(&file).expect("a mesh format");
                    let bytes = std::fs::read(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
                    Geometry::Mesh {
                        mesh: data.add_mesh(format, bytes),
                        scale: scale.map_or([1.0; 3], |s| s.0),
                    }
                }
            };
            visuals.push(Visual {
                geometry,
                origin: transform_of(o),
                colour: rgba,
            });
        }
        links.push(ViewerLink {
            name: name.to_string(),
            parent,
            origin,
            joint: lj,
            visuals,
        });
    }
    let joints = std::array::from_fn(|i| {
        let j = robot.joints.iter().find(|j| j.name == t.movable[i]).unwrap();
        JointInfo {
            name: j.name.clone(),
            limits: Some([j.limit.lower, j.limit.upper]),
        }
    });
    data.robot = ViewerRobot {
        name: robot.name.clone(),
        joints,
        links,
        tool_link: index[tool],
    };
    let _ = t.root;
    data
}

/// Every link's frame in the root link's frame at joint vector `q`, composed from the URDF:
/// `parent * Translation(xyz) * Rz(yaw) Ry(pitch) Rx(roll) * Rot(axis, q)`.
pub fn link_frames(urdf_text: &str, tool: &str, q: &Joints) -> HashMap<String, Matrix4<f64>> {
    let robot = urdf_rs::read_from_string(urdf_text).expect("a URDF");
    let t = tree(&robot, tool);
    let mut out: HashMap<String, Matrix4<f64>> = HashMap::new();
    for (name, joint) in &t.order {
        let m = match joint {
            None => Matrix4::identity(),
            Some(j) => {
                let o = &j.origin;
                let fixed = Translation3::new(o.xyz[0], o.xyz[1], o.xyz[2]).to_homogeneous()
                    * Rotation3::from_euler_angles(o.rpy[0], o.rpy[1], o.rpy[2]).to_homogeneous();
                let turn = match t.movable.iter().position(|m| *m == j.name) {
                    Some(i) => {
                        let axis = Unit::new_normalize(Vector3::new(j.axis.xyz[0], j.axis.xyz[1], j.axis.xyz[2]));
                        UnitQuaternion::from_axis_angle(&axis, q[i]).to_homogeneous()
                    }
                    None => Matrix4::identity(),
                };
                out[j.parent.link.as_str()] * fixed * turn
            }
        };
        out.insert(name.to_string(), m);
    }
    out
}
