//! The page's robot and scene from ikpath's models: a robot's geometry model
//! ([`RobotGeometry`], read from its URDF) as a tree of links drawn by their visual elements (else
//! their collision shapes), and a [`Scene`]'s objects and tool.

use std::collections::{HashMap, HashSet};
use std::sync::Arc;

use nalgebra::Isometry3;

use super::data::{
    Geometry, JointInfo, LinkJoint, MeshFormat, SceneObject, Transform, ViewerData, ViewerLink, ViewerRobot, Visual,
};
use crate::error::{Error, Result};
use crate::geometry::{Mesh, RobotGeometry, Shape, VisualGeometry};
use crate::limits;
use crate::robot::Robot;
use crate::scene::Scene;

/// A link offset closer to the identity than this (metres, and radians of rotation) is the
/// identity: the link's frame is its body's frame.
const SAME_FRAME: f64 = 1e-12;

impl ViewerData {
    /// A page of `robot` drawn from its geometry model, with no scene, path or trajectory yet.
    ///
    /// - Without a model, or with the approximate capsule model
    ///   ([`RobotGeometry::is_approximate`]), the robot is drawn as capsules from its OPW
    ///   parameters ([`ViewerRobot::from_robot`]).
    /// - From a URDF's model: one page link per model link, each on the frame the model gives it
    ///   (the chain's six joints turn the links that start a body, every other link rides on its
    ///   body at its fixed offset), drawn by its `<visual>` elements (mesh files embedded as they
    ///   are, COLLADA, STL or OBJ, each file once; primitives as primitives) or, for a link without
    ///   visual elements, and for a link with a visual mesh in another format, by its collision
    ///   shapes (meshes embedded as binary STL). The tool link ([`RobotGeometry::tool_link`]) is
    ///   the page's tool frame when it sits where the robot's tool frame is; otherwise a link
    ///   named `tool` (made unique) is added there.
    ///
    /// # Errors
    /// [`Error::Io`] naming a visual mesh file that cannot be read; [`Error::InputFile`] for a
    /// mesh larger than [`limits::VIEWER_MAX_MESH_BYTES`].
    ///
    /// # Complexity
    /// Linear in the links and the meshes' bytes.
    ///
    /// # Example
    /// ```
    /// use ikpath::{geometry::RobotGeometry, robot::Robot, viewer::ViewerData};
    /// let robot = Robot::akb_irv1();
    /// let capsules = ViewerData::of_robot("demo", &robot, Some(&RobotGeometry::approximate(&robot))).unwrap();
    /// assert_eq!(capsules.robot, ikpath::viewer::ViewerRobot::from_robot(&robot));
    /// ```
    pub fn of_robot(title: &str, robot: &Robot, geometry: Option<&RobotGeometry>) -> Result<ViewerData> {
        let Some(g) = geometry.filter(|g| !g.is_approximate()) else {
            return Ok(ViewerData::new(title, ViewerRobot::from_robot(robot)));
        };
        let mut data = ViewerData::new(title, ViewerRobot::from_robot(robot));
        data.robot = robot_of_geometry(robot, g, &mut data)?;
        Ok(data)
    }

    /// Adds a scene's objects (base frame) and its tool (tool frame, drawn on
    /// [`ViewerRobot::tool_link`]), with the shapes the collision checker uses (a mesh object as its
    /// triangles, embedded as binary STL).
    ///
    /// # Errors
    /// [`Error::InputFile`] naming an object whose mesh is larger than
    /// [`limits::VIEWER_MAX_MESH_BYTES`] as binary STL.
    ///
    /// # Example
    /// ```
    /// use ikpath::{scene::Scene, viewer::{ViewerData, ViewerRobot}};
    /// let scene = Scene::from_toml_str("[[object]]\nname = \"table\"\nbox = [1, 1, 0.05]\npose = [1, 0, 0, 0, 0, 0]\n",
    ///     "cell.toml".as_ref()).unwrap();
    /// let mut d = ViewerData::new("t", ViewerRobot::from_robot(&ikpath::robot::Robot::akb_irv1()));
    /// d.add_scene(&scene).unwrap();
    /// assert_eq!(d.scene.objects[0].name, "table");
    /// ```
    pub fn add_scene(&mut self, scene: &Scene) -> Result<()> {
        let mut cache = MeshCache::default();
        for o in &scene.objects {
            let object = self.scene_object(o, &mut cache)?;
            self.scene.objects.push(object);
        }
        if let Some(t) = &scene.tool {
            self.scene.tool = Some(self.scene_object(t, &mut cache)?);
        }
        Ok(())
    }

    fn scene_object(&mut self, o: &crate::scene::SceneObject, cache: &mut MeshCache) -> Result<SceneObject> {
        Ok(SceneObject {
            name: o.name.clone(),
            geometry: self.shape_geometry(&o.placed.shape, &format!("object '{}'", o.name), cache)?,
            pose: transform_of(&o.placed.origin),
            colour: None,
        })
    }

    /// A model shape as a page shape; a mesh is embedded once as binary STL.
    fn shape_geometry(&mut self, shape: &Shape, what: &str, cache: &mut MeshCache) -> Result<Geometry> {
        Ok(match shape {
            Shape::Box { size } => Geometry::Box { size: *size },
            Shape::Cylinder { radius, length } => Geometry::Cylinder {
                radius: *radius,
                length: *length,
            },
            Shape::Sphere { radius } => Geometry::Sphere { radius: *radius },
            Shape::Capsule { radius, length } => Geometry::Capsule {
                radius: *radius,
                length: *length,
            },
            Shape::Mesh(m) => {
                let key = Arc::as_ptr(m);
                let mesh = match cache.0.get(&key) {
                    Some(&i) => i,
                    None => {
                        let i = self.add_mesh(MeshFormat::Stl, binary_stl(m, what)?);
                        cache.0.insert(key, i);
                        i
                    }
                };
                Geometry::Mesh { mesh, scale: [1.0; 3] }
            }
        })
    }
}

/// Meshes already embedded, by the model's shared mesh.
#[derive(Default)]
struct MeshCache(HashMap<*const Mesh, usize>);

fn transform_of(iso: &Isometry3<f64>) -> Transform {
    let t = iso.translation.vector;
    Transform::from_parts([t.x, t.y, t.z], iso.rotation)
}

fn is_identity(iso: &Isometry3<f64>) -> bool {
    iso.translation.vector.norm() <= SAME_FRAME && iso.rotation.angle() <= SAME_FRAME
}

fn close(a: &Isometry3<f64>, b: &Isometry3<f64>) -> bool {
    is_identity(&(a.inverse() * b))
}

/// `base`, or `base_2`, `base_3`, ... : the first that no link has.
fn unique(base: &str, taken: &HashSet<String>) -> String {
    if !taken.contains(base) {
        return base.to_string();
    }
    (2..)
        .map(|k| format!("{base}_{k}"))
        .find(|n| !taken.contains(n))
        .unwrap_or_default()
}

fn robot_of_geometry(robot: &Robot, g: &RobotGeometry, data: &mut ViewerData) -> Result<ViewerRobot> {
    let chain = g.chain();
    let model = g.links();
    let mut taken: HashSet<String> = model.iter().map(|l| l.name.clone()).collect();
    let mut cache = MeshCache::default();
    // the link that starts each body (its frame is the body's), a made-up one where none does
    let starts: Vec<Option<usize>> = (0..=6)
        .map(|b| model.iter().position(|l| l.body == b && is_identity(&l.offset)))
        .collect();
    let mut links: Vec<ViewerLink> = Vec::with_capacity(model.len() + 8);
    let mut index_of: HashMap<usize, usize> = HashMap::new();
    for (b, start) in starts.iter().enumerate() {
        let name = match start {
            Some(i) => model[*i].name.clone(),
            None => {
                let n = unique(&format!("body_{b}"), &taken);
                taken.insert(n.clone());
                n
            }
        };
        let (parent, origin, joint) = if b == 0 {
            (None, Transform::IDENTITY, None)
        } else {
            let j = &chain.joints[b - 1];
            (
                Some(b - 1),
                transform_of(&j.origin),
                Some(LinkJoint {
                    index: b - 1,
                    axis: [j.axis.x, j.axis.y, j.axis.z],
                    sign: j.sign,
                    offset: -j.offset,
                }),
            )
        };
        if let Some(i) = start {
            index_of.insert(*i, b);
        }
        links.push(ViewerLink {
            name,
            parent,
            origin,
            joint,
            visuals: Vec::new(),
        });
    }
    for (i, l) in model.iter().enumerate() {
        if index_of.contains_key(&i) {
            continue;
        }
        index_of.insert(i, links.len());
        links.push(ViewerLink {
            name: l.name.clone(),
            parent: Some(l.body),
            origin: transform_of(&l.offset),
            joint: None,
            visuals: Vec::new(),
        });
    }
    for (i, l) in model.iter().enumerate() {
        let visuals = link_visuals(l, data, &mut cache)?;
        links[index_of[&i]].visuals = visuals;
    }
    let tool_link = match g.tool_link().and_then(|n| g.link_index(n)) {
        Some(i) if model[i].body == 6 && close(&model[i].offset, &chain.tool) => index_of[&i],
        _ => {
            let name = unique("tool", &taken);
            links.push(ViewerLink {
                name,
                parent: Some(6),
                origin: transform_of(&chain.tool),
                joint: None,
                visuals: Vec::new(),
            });
            links.len() - 1
        }
    };
    let limits = robot.limits();
    let names = chain.joint_names();
    Ok(ViewerRobot {
        name: robot.name().to_string(),
        joints: std::array::from_fn(|i| JointInfo {
            name: names[i].to_string(),
            limits: (limits[i].min.is_finite() && limits[i].max.is_finite()).then_some([limits[i].min, limits[i].max]),
        }),
        links,
        tool_link,
    })
}

/// A model link's shapes for the page: its visual elements, else its collision shapes.
fn link_visuals(l: &crate::geometry::Link, data: &mut ViewerData, cache: &mut MeshCache) -> Result<Vec<Visual>> {
    let drawable = |v: &crate::geometry::Visual| match &v.geometry {
        VisualGeometry::File { source, .. } => MeshFormat::from_path(&source.file).is_some(),
        VisualGeometry::Primitive(_) => true,
    };
    let mut out = Vec::new();
    if !l.visual.is_empty() && l.visual.iter().all(drawable) {
        for (k, v) in l.visual.iter().enumerate() {
            let what = format!("link '{}' visual {}", l.name, k + 1);
            let geometry = match &v.geometry {
                VisualGeometry::File { source, scale } => {
                    let format = MeshFormat::from_path(&source.file).unwrap_or(MeshFormat::Stl);
                    let mesh = data.add_mesh(format, read_mesh(&source.file)?);
                    Geometry::Mesh { mesh, scale: *scale }
                }
                VisualGeometry::Primitive(s) => data.shape_geometry(s, &what, cache)?,
            };
            out.push(Visual {
                geometry,
                origin: transform_of(&v.origin),
                colour: v.color.map(|c| c.map(|x| x.clamp(0.0, 1.0))),
            });
        }
        return Ok(out);
    }
    for (k, p) in l.collision.iter().enumerate() {
        let what = format!("link '{}' collision {}", l.name, k + 1);
        out.push(Visual {
            geometry: data.shape_geometry(&p.shape, &what, cache)?,
            origin: transform_of(&p.origin),
            colour: None,
        });
    }
    Ok(out)
}

/// A visual mesh file's bytes, refused before reading when over the page's mesh cap.
fn read_mesh(file: &std::path::Path) -> Result<Vec<u8>> {
    let io = |cause| Error::Io {
        path: file.display().to_string(),
        cause,
    };
    let len = std::fs::metadata(file).map_err(io)?.len();
    if len > limits::VIEWER_MAX_MESH_BYTES as u64 {
        return Err(Error::InputFile {
            path: file.display().to_string(),
            message: format!(
                "{len} bytes: more than the {} bytes of meshes a viewer page may embed (limits::VIEWER_MAX_MESH_BYTES)",
                limits::VIEWER_MAX_MESH_BYTES
            ),
        });
    }
    std::fs::read(file).map_err(io)
}

/// A mesh as binary STL: an 80-byte header, the triangle count, then per triangle its unit normal
/// and its three vertices as little-endian 32-bit floats and a zero attribute word.
fn binary_stl(m: &Mesh, what: &str) -> Result<Vec<u8>> {
    let n = m.triangles().len();
    let bytes = 84 + 50 * n;
    if bytes > limits::VIEWER_MAX_MESH_BYTES {
        return Err(Error::InputFile {
            path: m.name().to_string(),
            message: format!(
                "{what}: {n} triangles, {bytes} bytes as binary STL: more than the {} bytes of meshes a viewer page may embed (limits::VIEWER_MAX_MESH_BYTES)",
                limits::VIEWER_MAX_MESH_BYTES
            ),
        });
    }
    let mut out = Vec::with_capacity(bytes);
    let mut header = [b' '; 80];
    header[..17].copy_from_slice(b"ikpath mesh (STL)");
    out.extend_from_slice(&header);
    out.extend_from_slice(&(n as u32).to_le_bytes());
    let v = m.vertices();
    for t in m.triangles() {
        let p = t.map(|i| nalgebra::Vector3::from(v[i as usize]));
        let normal = (p[1] - p[0]).cross(&(p[2] - p[0]));
        let normal = normal.try_normalize(0.0).unwrap_or_else(nalgebra::Vector3::zeros);
        for x in std::iter::once(normal).chain(p) {
            for c in [x.x, x.y, x.z] {
                out.extend_from_slice(&(c as f32).to_le_bytes());
            }
        }
        out.extend_from_slice(&[0, 0]);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::PackageResolver;

    /// The KUKA KR 6's chain with a box visual on link 4, a collision cylinder on link 2, a fixed
    /// sensor link with a sphere, and a tool link beyond the flange.
    fn kr6() -> (Robot, RobotGeometry) {
        let joint = |n: usize, xyz: &str, axis: &str| {
            format!(
                r#"<joint name="a{n}" type="revolute"><origin xyz="{xyz}"/><parent link="l{}"/><child link="l{n}"/>
                   <axis xyz="{axis}"/><limit lower="-3" upper="3" effort="0" velocity="6"/></joint>"#,
                n - 1
            )
        };
        let mut links: String = [0, 1, 3, 5, 6]
            .iter()
            .map(|i| format!(r#"<link name="l{i}"/>"#))
            .collect();
        links += r#"<link name="l2"><collision><origin xyz="0.1 0 0" rpy="0 1.25 0"/><geometry><cylinder radius="0.05" length="0.3"/></geometry></collision></link>"#;
        links += r#"<link name="l4"><visual><geometry><box size="0.3 0.1 0.1"/></geometry><material name="o"><color rgba="1 0.5 0 1"/></material></visual></link>"#;
        links += r#"<link name="sensor"><visual><geometry><sphere radius="0.02"/></geometry></visual></link>"#;
        links += r#"<link name="tool0"/>"#;
        let fixed = r#"<joint name="s" type="fixed"><origin xyz="0 0.1 0" rpy="0 0 0.3"/><parent link="l3"/><child link="sensor"/></joint>
            <joint name="t" type="fixed"><origin xyz="0 0 0.1"/><parent link="l6"/><child link="tool0"/></joint>"#;
        let urdf = format!(
            r#"<robot name="kr6">{links}{}{}{}{}{}{}{fixed}</robot>"#,
            joint(1, "0 0 0.4", "0 0 -1"),
            joint(2, "0.025 0 0", "0 1 0"),
            joint(3, "0.315 0 0", "0 1 0"),
            joint(4, "0 0 0.035", "-1 0 0"),
            joint(5, "0.365 0 0", "0 1 0"),
            joint(6, "0.08 0 0", "-1 0 0")
        );
        let robot = Robot::from_urdf_str(&urdf, "kr6.urdf").unwrap();
        let g = RobotGeometry::from_urdf_str(
            &robot,
            &urdf,
            "kr6.urdf".as_ref(),
            &PackageResolver::new(".".as_ref(), &[]),
        )
        .unwrap();
        (robot, g)
    }

    /// Two routes to every link frame: the page's tree ([`ViewerRobot::link_frames`]) against the
    /// geometry model's chain ([`RobotGeometry::link_frames`]), and the tool frame against
    /// ikpath's FK.
    #[test]
    fn geometry_links_sit_where_the_model_puts_them() {
        let (robot, g) = kr6();
        let d = ViewerData::of_robot("kr6", &robot, Some(&g)).unwrap();
        d.validate().unwrap();
        assert_eq!(d.robot.links[d.robot.tool_link].name, "tool0");
        let mut rng = crate::path::random::SplitMix64::new(3);
        for _ in 0..10 {
            let q: [f64; 6] = std::array::from_fn(|_| rng.uniform(-3.0, 3.0));
            let page = d.robot.link_frames(&q).unwrap();
            for (l, f) in g.links().iter().zip(g.link_frames(&q)) {
                let i = d.robot.links.iter().position(|x| x.name == l.name).unwrap();
                assert!((page[i] - f.to_homogeneous()).abs().max() < 1e-12, "{}", l.name);
            }
            let tool = crate::kinematics::fk(&robot, &q).unwrap();
            assert!((page[d.robot.tool_link] - tool.matrix()).abs().max() < 1e-9);
        }
        let by_name = |n: &str| d.robot.links.iter().find(|l| l.name == n).unwrap();
        // a visual element as drawn, its colour from the material
        assert_eq!(by_name("l4").visuals.len(), 1);
        assert_eq!(by_name("l4").visuals[0].colour, Some([1.0, 0.5, 0.0, 1.0]));
        assert!(matches!(by_name("l4").visuals[0].geometry, Geometry::Box { .. }));
        // no visual: the collision shape at its origin
        let l2 = &by_name("l2").visuals[0];
        assert!(matches!(l2.geometry, Geometry::Cylinder { radius, .. } if radius == 0.05));
        assert!((l2.origin.rotation().angle() - 1.25).abs() < 1e-12);
        assert_eq!(by_name("sensor").parent, Some(3));
    }

    #[test]
    fn meshes_become_binary_stl_once() {
        let m = Arc::new(
            Mesh::from_triangles(
                "tetra",
                vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
                vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
            )
            .unwrap(),
        );
        let mut scene = Scene::empty();
        for k in 0..2 {
            scene.objects.push(crate::scene::SceneObject {
                name: format!("part {k}"),
                placed: crate::geometry::Placed::new(
                    Shape::Mesh(m.clone()),
                    Isometry3::translation(k as f64, 0.0, 0.0),
                ),
                file: None,
            });
        }
        let mut d = ViewerData::new("t", ViewerRobot::from_robot(&Robot::akb_irv1()));
        d.add_scene(&scene).unwrap();
        assert_eq!(d.meshes.len(), 1);
        let stl = &d.meshes[0].data;
        assert_eq!(stl.len(), 84 + 4 * 50);
        assert_eq!(u32::from_le_bytes(stl[80..84].try_into().unwrap()), 4);
        // the first triangle (0, 2, 1) faces -z: its normal, then its vertices
        let f = |at: usize| f32::from_le_bytes(stl[at..at + 4].try_into().unwrap());
        assert_eq!([f(84), f(88), f(92)], [0.0, 0.0, -1.0]);
        assert_eq!([f(96 + 12), f(100 + 12), f(104 + 12)], [0.0, 1.0, 0.0]);
        assert_eq!(d.scene.objects[1].pose.translation, [1.0, 0.0, 0.0]);
        d.validate().unwrap();
    }
}
