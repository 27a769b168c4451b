//! A URDF's geometry: the chain from the root link to the tool link, and every link's
//! `<collision>` and `<visual>` elements, each on the body that carries it.
//!
//! The tool link is found as the robot loader finds it (`tool0`, else `flange`, else the one leaf).
//! Links hang on the body of their parent through fixed joints (with the fixed offset), on a new
//! body through the chain's six revolute joints. A link with geometry behind a movable joint that
//! is not one of the six (a gripper's finger) cannot be placed from the arm's joint vector and is
//! refused, naming it.

use std::collections::{BTreeMap, HashMap};
use std::path::Path;
use std::sync::Arc;

use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};

use super::chain::{Chain, ChainJoint};
use super::link::Link;
use super::mesh::{Mesh, MeshSource};
use super::shape::{Placed, Shape, Visual, VisualGeometry};
use super::uri::PackageResolver;
use crate::error::{Error, Result};

/// The parts of a URDF that [`super::RobotGeometry`] keeps.
pub(super) struct UrdfGeometry {
    pub name: String,
    pub chain: Chain,
    pub links: Vec<Link>,
    pub tool_link: String,
}

fn iso(o: &urdf_rs::Pose) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(o.xyz[0], o.xyz[1], o.xyz[2]),
        UnitQuaternion::from_euler_angles(o.rpy[0], o.rpy[1], o.rpy[2]),
    )
}

/// Reads the geometry of a URDF's text; `origin` is the file (for messages), the resolver finds its
/// meshes, `meshes` caches meshes by file and scale.
pub(super) fn parse(text: &str, origin: &Path, resolver: &PackageResolver) -> Result<UrdfGeometry> {
    let err = |message: String| Error::RobotFile {
        path: origin.display().to_string(),
        message,
    };
    let urdf = urdf_rs::read_from_string(crate::fsio::strip_bom(text))
        .map_err(|e| err(format!("not a readable URDF: {e}")))?;
    let by_child: HashMap<&str, &urdf_rs::Joint> = urdf.joints.iter().map(|j| (j.child.link.as_str(), j)).collect();
    let names: Vec<&str> = urdf.links.iter().map(|l| l.name.as_str()).collect();
    let roots: Vec<&str> = names.iter().copied().filter(|l| !by_child.contains_key(l)).collect();
    let [root] = roots.as_slice() else {
        return Err(err(format!(
            "{} root links ({}): a robot has one",
            roots.len(),
            roots.join(", ")
        )));
    };
    let parents: std::collections::HashSet<&str> = urdf.joints.iter().map(|j| j.parent.link.as_str()).collect();
    let tool = if names.contains(&"tool0") {
        "tool0"
    } else if names.contains(&"flange") {
        "flange"
    } else {
        let leaves: Vec<&str> = names.iter().copied().filter(|l| !parents.contains(l)).collect();
        match leaves.as_slice() {
            [l] => *l,
            _ => {
                return Err(err(
                    "no link named tool0 or flange, and not one leaf link: name the tool link tool0".into(),
                ))
            }
        }
    };
    // the chain's movable joints, root to tool
    let mut path = Vec::new();
    let mut at = tool;
    while let Some(j) = by_child.get(at) {
        if path.len() > urdf.joints.len() {
            return Err(err(format!("the joints above link '{tool}' form a cycle")));
        }
        path.push(*j);
        at = j.parent.link.as_str();
    }
    path.reverse();
    let movable = |j: &urdf_rs::Joint| {
        matches!(
            j.joint_type,
            urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous
        )
    };
    let chain_joints: Vec<&urdf_rs::Joint> = path.iter().copied().filter(|j| movable(j)).collect();
    if chain_joints.len() != 6
        || path
            .iter()
            .any(|j| !movable(j) && j.joint_type != urdf_rs::JointType::Fixed)
    {
        return Err(err(format!(
            "the chain from '{root}' to '{tool}' is not six revolute joints and fixed ones: not a six-axis arm"
        )));
    }
    let chain_index: HashMap<&str, usize> = chain_joints
        .iter()
        .enumerate()
        .map(|(i, j)| (j.name.as_str(), i))
        .collect();
    // place every link: body and offset, walking down from the root
    let mut children: BTreeMap<&str, Vec<&urdf_rs::Joint>> = BTreeMap::new();
    for j in &urdf.joints {
        children.entry(j.parent.link.as_str()).or_default().push(j);
    }
    let mut place: HashMap<&str, Option<(usize, Isometry3<f64>)>> = HashMap::new();
    let mut origins = [Isometry3::identity(); 6];
    let mut stack = vec![(*root, Some((0usize, Isometry3::identity())))];
    while let Some((link, at)) = stack.pop() {
        if place.insert(link, at).is_some() {
            return Err(err(format!("link '{link}' is reached twice from the root")));
        }
        for j in children.get(link).map(Vec::as_slice).unwrap_or(&[]) {
            let child = j.child.link.as_str();
            let next = match (at, chain_index.get(j.name.as_str())) {
                (Some((body, off)), None) if j.joint_type == urdf_rs::JointType::Fixed => {
                    Some((body, off * iso(&j.origin)))
                }
                (Some((body, off)), Some(&k)) if body == k => {
                    origins[k] = off * iso(&j.origin);
                    Some((k + 1, Isometry3::identity()))
                }
                _ => None,
            };
            stack.push((child, next));
        }
    }
    let joints: [ChainJoint; 6] = std::array::from_fn(|i| {
        let j = chain_joints[i];
        let a = Vector3::new(j.axis.xyz[0], j.axis.xyz[1], j.axis.xyz[2]);
        ChainJoint {
            name: j.name.clone(),
            origin: origins[i],
            axis: Unit::try_new(a, 1e-12).unwrap_or(Vector3::z_axis()),
            sign: 1.0,
            offset: 0.0,
        }
    });
    if let Some(j) = chain_joints.iter().find(|j| {
        let a = &j.axis.xyz;
        let n = a[0].hypot(a[1]).hypot(a[2]);
        n.is_nan() || n <= 1e-12
    }) {
        return Err(err(format!("joint '{}': its axis has no direction", j.name)));
    }
    let tool_offset = match place.get(tool) {
        Some(Some((6, off))) => *off,
        _ => return Err(err(format!("link '{tool}' is not carried by the sixth joint"))),
    };
    let materials: HashMap<&str, [f64; 4]> = urdf
        .materials
        .iter()
        .filter_map(|m| m.color.as_ref().map(|c| (m.name.as_str(), c.rgba.0)))
        .collect();
    let mut cache: HashMap<(std::path::PathBuf, [u64; 3]), Arc<Mesh>> = HashMap::new();
    let mut links = Vec::new();
    for l in &urdf.links {
        let Some(&at) = place.get(l.name.as_str()) else {
            continue;
        };
        let has_geometry = !l.collision.is_empty() || !l.visual.is_empty();
        let Some((body, offset)) = at else {
            if has_geometry {
                return Err(err(format!(
                    "link '{}' has geometry but hangs on a movable joint that is not one of the arm's six: it cannot be placed",
                    l.name
                )));
            }
            continue;
        };
        let mut collision = Vec::new();
        for (k, c) in l.collision.iter().enumerate() {
            let what = format!("link '{}' collision {}", l.name, k + 1);
            let shape = shape_of(&c.geometry, &what, origin, resolver, &mut cache)?;
            collision.push(Placed::new(shape, iso(&c.origin)));
        }
        let mut visual = Vec::new();
        for (k, v) in l.visual.iter().enumerate() {
            let what = format!("link '{}' visual {}", l.name, k + 1);
            let geometry = match &v.geometry {
                urdf_rs::Geometry::Mesh { filename, scale } => VisualGeometry::File {
                    source: MeshSource {
                        uri: filename.clone(),
                        file: match find(filename, &what, origin, resolver) {
                            Ok(f) => f,
                            // compiled-in robot files carry no visual meshes: the checks do not use them
                            Err(_) if resolver.is_embedded() => continue,
                            Err(e) => return Err(e),
                        },
                    },
                    scale: scale.map_or([1.0; 3], |s| s.0),
                },
                g => VisualGeometry::Primitive(shape_of(g, &what, origin, resolver, &mut cache)?),
            };
            let color = v.material.as_ref().and_then(|m| {
                m.color
                    .as_ref()
                    .map(|c| c.rgba.0)
                    .or_else(|| materials.get(m.name.as_str()).copied())
            });
            visual.push(Visual {
                geometry,
                origin: iso(&v.origin),
                color,
            });
        }
        links.push(Link {
            name: l.name.clone(),
            body,
            offset,
            collision,
            visual,
        });
    }
    Ok(UrdfGeometry {
        name: urdf.name.clone(),
        chain: Chain {
            joints,
            tool: tool_offset,
        },
        links,
        tool_link: tool.to_string(),
    })
}

/// The file a mesh reference names, or the error naming the reference and the places searched.
fn find(uri: &str, what: &str, origin: &Path, resolver: &PackageResolver) -> Result<std::path::PathBuf> {
    let err = |message: String| Error::RobotFile {
        path: origin.display().to_string(),
        message,
    };
    resolver.candidates(uri).map_err(|m| err(format!("{what}: {m}")))?;
    resolver.resolve(uri).map_err(|_| Error::MeshNotFound {
        file: origin.display().to_string(),
        element: what.to_string(),
        uri: uri.to_string(),
        searched: resolver.searched(uri),
    })
}

/// A URDF geometry element as a shape; meshes are read (once per file and scale).
fn shape_of(
    g: &urdf_rs::Geometry,
    what: &str,
    origin: &Path,
    resolver: &PackageResolver,
    cache: &mut HashMap<(std::path::PathBuf, [u64; 3]), Arc<Mesh>>,
) -> Result<Shape> {
    let err = |message: String| Error::RobotFile {
        path: origin.display().to_string(),
        message,
    };
    let shape = match g {
        urdf_rs::Geometry::Box { size } => Shape::Box { size: size.0 },
        urdf_rs::Geometry::Cylinder { radius, length } => Shape::Cylinder {
            radius: *radius,
            length: *length,
        },
        urdf_rs::Geometry::Capsule { radius, length } => Shape::Capsule {
            radius: *radius,
            length: *length,
        },
        urdf_rs::Geometry::Sphere { radius } => Shape::Sphere { radius: *radius },
        urdf_rs::Geometry::Mesh { filename, scale } => {
            let file = find(filename, what, origin, resolver)?;
            let scale = scale.map_or([1.0; 3], |s| s.0);
            let key = (file.clone(), scale.map(f64::to_bits));
            if let Some(m) = cache.get(&key) {
                return Ok(Shape::Mesh(m.clone()));
            }
            let loaded = match resolver.embedded_bytes(&file) {
                Some(bytes) => Mesh::from_bytes(&file, bytes, scale),
                None => Mesh::load(&file, scale),
            };
            let mesh = Arc::new(loaded.map_err(|e| err(format!("{what}: {e}")))?);
            cache.insert(key, mesh.clone());
            Shape::Mesh(mesh)
        }
    };
    shape.validate(what).map_err(|e| err(e.to_string()))?;
    Ok(shape)
}
