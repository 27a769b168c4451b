//! The page's data model: what one viewer page embeds (robot, meshes, scene, path, the strategies'
//! trajectories), validated before it is written.

use nalgebra::{Matrix4, Quaternion, Translation3, Unit, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::limits;
use crate::pose::Pose;
use crate::robot::Joints;
use crate::tol;

/// The format name written into every page's data (`"format"`), and its version.
pub const FORMAT: &str = "ikpath-viewer";
/// The version of the data document's layout ([`ViewerData::version`]).
pub const FORMAT_VERSION: u32 = 1;

/// Everything one viewer page shows. Build it with [`ViewerData::new`], then push strategies, scene
/// objects and a path; [`ViewerData::validate`] (run by [`to_html`]) checks it.
///
/// # Example
/// See the [module docs](self).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ViewerData {
    /// Always [`FORMAT`].
    pub format: String,
    /// Always [`FORMAT_VERSION`].
    pub version: u32,
    /// A caption under the robot's name (scenario, path, command), shown as text.
    pub title: String,
    /// The robot.
    pub robot: ViewerRobot,
    /// The meshes the visuals and scene objects refer to by index, each once.
    pub meshes: Vec<MeshData>,
    /// The scene's objects and the tool.
    pub scene: ViewerScene,
    /// The Cartesian path, when there is one.
    pub path: Option<ViewerPath>,
    /// The executed trajectories, one per strategy; the first is shown first.
    pub strategies: Vec<StrategyData>,
}

/// A rigid transform: translation (metres) and unit quaternion `[x, y, z, w]`, applied as
/// `p -> R p + t`.
///
/// # Example
/// ```
/// use ikpath::viewer::Transform;
/// let t = Transform::from_xyz_rpy([0.0, 0.0, 0.1], [0.0, 0.0, std::f64::consts::FRAC_PI_2]);
/// let m = t.matrix();
/// assert!((m[(1, 0)] - 1.0).abs() < 1e-15 && m[(2, 3)] == 0.1);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Transform {
    /// Metres.
    pub translation: [f64; 3],
    /// Unit quaternion `[x, y, z, w]` (the order of three.js and ROS messages).
    pub quaternion: [f64; 4],
}

impl Transform {
    /// The identity.
    pub const IDENTITY: Transform = Transform {
        translation: [0.0; 3],
        quaternion: [0.0, 0.0, 0.0, 1.0],
    };

    /// A translation alone, metres.
    pub fn translation(xyz: [f64; 3]) -> Transform {
        Transform {
            translation: xyz,
            ..Transform::IDENTITY
        }
    }

    /// From a position and URDF roll-pitch-yaw angles (`R = Rz(yaw) Ry(pitch) Rx(roll)`, radians).
    pub fn from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Transform {
        Transform::from_parts(xyz, UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]))
    }

    /// From a position and a rotation.
    pub fn from_parts(xyz: [f64; 3], rotation: UnitQuaternion<f64>) -> Transform {
        let q = rotation.quaternion();
        Transform {
            translation: xyz,
            quaternion: [q.i, q.j, q.k, q.w],
        }
    }

    /// From an ikpath pose (base frame).
    pub fn from_pose(pose: &Pose) -> Transform {
        let p = pose.position;
        Transform::from_parts([p.x, p.y, p.z], UnitQuaternion::from_rotation_matrix(&pose.rotation))
    }

    /// The rotation (normalised).
    pub fn rotation(&self) -> UnitQuaternion<f64> {
        let [x, y, z, w] = self.quaternion;
        UnitQuaternion::from_quaternion(Quaternion::new(w, x, y, z))
    }

    /// The 4x4 homogeneous matrix.
    pub fn matrix(&self) -> Matrix4<f64> {
        let [x, y, z] = self.translation;
        Translation3::new(x, y, z).to_homogeneous() * self.rotation().to_homogeneous()
    }
}

/// The robot as the page draws it: a tree of links.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ViewerRobot {
    /// The robot's name (shown as text).
    pub name: String,
    /// The six joints of the joint vector, in its order: names and limits for the joint panel.
    pub joints: [JointInfo; 6],
    /// Every link, a parent before its children; the state document names them.
    pub links: Vec<ViewerLink>,
    /// Index of the link whose frame is ikpath's tool frame (its origin is the state's
    /// `tool_position`; the scene's tool is attached to it).
    pub tool_link: usize,
}

/// One joint of the joint vector, for the panel.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointInfo {
    /// Its name (URDF joint name, or `q1`..`q6`).
    pub name: String,
    /// `[min, max]`, radians, when limited.
    pub limits: Option<[f64; 2]>,
}

/// One link: its frame relative to its parent's and its shapes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ViewerLink {
    /// The link's name (unique within the robot).
    pub name: String,
    /// Index of the parent link (earlier in [`ViewerRobot::links`]); `None` for a root, whose frame
    /// is placed in the robot base frame by `origin`.
    pub parent: Option<usize>,
    /// The link's frame in its parent's frame at joint value zero (the joint's origin).
    pub origin: Transform,
    /// The movable joint that turns this link, or `None` for a fixed one.
    pub joint: Option<LinkJoint>,
    /// What to draw, in the link's frame.
    pub visuals: Vec<Visual>,
}

/// A revolute joint: the link's frame is `origin * Rot(axis, sign * q[index] + offset)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinkJoint {
    /// Which entry of the joint vector, 0..6.
    pub index: usize,
    /// Unit rotation axis in the joint's frame (after `origin`).
    pub axis: [f64; 3],
    /// Multiplies the joint value (`1` or `-1` for the joints ikpath makes; any finite number).
    pub sign: f64,
    /// Added to `sign * q`, radians.
    pub offset: f64,
}

/// One shape of a link.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Visual {
    /// The shape.
    pub geometry: Geometry,
    /// The shape's frame in the link's frame.
    pub origin: Transform,
    /// `[r, g, b, a]` in `0..=1` (sRGB, as URDF and RViz read them); `None`: the page's default,
    /// or the mesh file's own materials (COLLADA, OBJ with materials).
    pub colour: Option<[f64; 4]>,
}

/// A shape, in its own frame (cylinders and capsules along `z`, centred, as in URDF).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Geometry {
    /// An embedded mesh ([`ViewerData::meshes`]), scaled per axis.
    Mesh {
        /// Index into [`ViewerData::meshes`].
        mesh: usize,
        /// Scale per axis (URDF `scale`).
        scale: [f64; 3],
    },
    /// A box of full extents `size`, metres.
    Box {
        /// Full extents along x, y, z.
        size: [f64; 3],
    },
    /// A cylinder along z.
    Cylinder {
        /// Metres.
        radius: f64,
        /// Full length, metres.
        length: f64,
    },
    /// A sphere.
    Sphere {
        /// Metres.
        radius: f64,
    },
    /// A capsule along z: a cylinder of `length` with a hemisphere of `radius` at each end.
    Capsule {
        /// Metres.
        radius: f64,
        /// Distance between the two hemispheres' centres, metres.
        length: f64,
    },
}

/// The file format of an embedded mesh.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MeshFormat {
    /// STL, binary or ASCII.
    Stl,
    /// COLLADA (`.dae`); its `unit` scale and `up_axis` are honoured as RViz does.
    Dae,
    /// Wavefront OBJ (geometry; materials of a separate `.mtl` file are not embedded).
    Obj,
}

impl MeshFormat {
    /// The format of a mesh file by its extension (`.stl`, `.dae`, `.obj`, any case).
    ///
    /// # Example
    /// ```
    /// use ikpath::viewer::MeshFormat;
    /// assert_eq!(MeshFormat::from_path("meshes/link_1.DAE".as_ref()), Some(MeshFormat::Dae));
    /// assert_eq!(MeshFormat::from_path("a.ply".as_ref()), None);
    /// ```
    pub fn from_path(path: &std::path::Path) -> Option<MeshFormat> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "stl" => Some(MeshFormat::Stl),
            "dae" => Some(MeshFormat::Dae),
            "obj" => Some(MeshFormat::Obj),
            _ => None,
        }
    }
}

/// One embedded mesh file: its format and its bytes (base64 in the JSON).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshData {
    /// The file format.
    pub format: MeshFormat,
    /// The file's bytes.
    #[serde(with = "super::base64::base64_bytes")]
    pub data: Vec<u8>,
}

/// The scene: fixed objects in the base frame and the tool on the tool frame.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ViewerScene {
    /// Fixed objects, poses in the robot base frame.
    pub objects: Vec<SceneObject>,
    /// The tool, pose in the tool frame ([`ViewerRobot::tool_link`]).
    pub tool: Option<SceneObject>,
}

/// One object of the scene (or the tool).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneObject {
    /// Its name (shown as text).
    pub name: String,
    /// Its shape.
    pub geometry: Geometry,
    /// The shape's frame: robot base frame for objects, tool frame for the tool.
    pub pose: Transform,
    /// `[r, g, b, a]` in `0..=1`; `None` for the page's default.
    pub colour: Option<[f64; 4]>,
}

/// The Cartesian path: tool positions (base frame, metres) and the points no plan covers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ViewerPath {
    /// The path points' positions, in path order.
    pub points: Vec<[f64; 3]>,
    /// 0-based indices into `points` of the uncovered points (marked in red).
    pub uncovered: Vec<usize>,
}

impl ViewerPath {
    /// The positions of a tool path's poses, none uncovered.
    pub fn from_path(path: &crate::path::ToolPath) -> ViewerPath {
        ViewerPath {
            points: path.poses().iter().map(|p| p.position.into()).collect(),
            uncovered: Vec::new(),
        }
    }
}

/// One strategy's executed trajectory, as the page plays it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StrategyData {
    /// The strategy's name (unique within the page; `&strategy=NAME` selects it).
    pub name: String,
    /// The trajectory's duration, seconds.
    pub duration: f64,
    /// Sample times, seconds, non-decreasing, from 0.
    pub times: Vec<f64>,
    /// One joint vector per sample, radians.
    pub joints: Vec<Joints>,
    /// The named pieces of the trajectory in time order.
    pub segments: Vec<SegmentSpan>,
    /// The clearance per sample, metres, when the trajectory was checked against a scene.
    pub clearance: Option<Vec<f64>>,
    /// The arm before and after each reconfiguration, drawn as translucent copies.
    pub ghosts: Vec<Ghost>,
}

/// A named piece of a trajectory (`track1`, `reconf1`, `transit1`, `approach`, ...).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SegmentSpan {
    /// The name, as in the trajectory CSV's `segment` column.
    pub name: String,
    /// Its kind, from the name ([`SegmentKind::of_name`]): the timeline's colour.
    pub kind: SegmentKind,
    /// First time, seconds.
    pub start: f64,
    /// Last time (the next span's start), seconds.
    pub end: f64,
}

/// Whether a ghost shows the arm before or after its reconfiguration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GhostWhen {
    /// At the reconfiguration's start.
    Before,
    /// At its end.
    After,
}

/// A ghost of the arm: a configuration drawn translucent.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Ghost {
    /// The reconfiguration's segment name.
    pub segment: String,
    /// Before or after it.
    pub when: GhostWhen,
    /// The time of the configuration, seconds.
    pub time: f64,
    /// The configuration, radians.
    pub joints: Joints,
}

/// What a segment does, read from its name: the colour the page gives it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SegmentKind {
    /// `trackN`: the tool follows the path.
    Track,
    /// `reconfN`: the arm changes configuration off the path.
    Reconf,
    /// `transitN`: a free-space motion between covered stretches.
    Transit,
    /// `approach` or `retreat`: onto the path and off it.
    ApproachRetreat,
    /// `home`: back to the home configuration.
    Home,
    /// Any other name.
    Other,
}

impl SegmentKind {
    /// The kind of a segment name: `track*`, `reconf*`, `transit*`, `approach*` / `retreat*`,
    /// `home*`, else [`SegmentKind::Other`].
    ///
    /// # Example
    /// ```
    /// use ikpath::viewer::SegmentKind;
    /// assert_eq!(SegmentKind::of_name("reconf3"), SegmentKind::Reconf);
    /// assert_eq!(SegmentKind::of_name("retreat"), SegmentKind::ApproachRetreat);
    /// assert_eq!(SegmentKind::of_name("start"), SegmentKind::Other);
    /// ```
    pub fn of_name(name: &str) -> SegmentKind {
        let starts = |p: &str| name.starts_with(p);
        if starts("track") {
            SegmentKind::Track
        } else if starts("reconf") {
            SegmentKind::Reconf
        } else if starts("transit") {
            SegmentKind::Transit
        } else if starts("approach") || starts("retreat") {
            SegmentKind::ApproachRetreat
        } else if starts("home") {
            SegmentKind::Home
        } else {
            SegmentKind::Other
        }
    }
}

impl ViewerData {
    /// A page of `robot` with no meshes, scene, path or trajectory yet.
    pub fn new(title: &str, robot: ViewerRobot) -> ViewerData {
        ViewerData {
            format: FORMAT.to_string(),
            version: FORMAT_VERSION,
            title: title.to_string(),
            robot,
            meshes: Vec::new(),
            scene: ViewerScene::default(),
            path: None,
            strategies: Vec::new(),
        }
    }

    /// Adds a mesh file's bytes and returns its index for [`Geometry::Mesh`]; a mesh with the same
    /// format and bytes as one already added is not added again (its index is returned).
    ///
    /// # Complexity
    /// `O(meshes)` comparisons of lengths, a byte comparison only for equal lengths.
    ///
    /// # Example
    /// ```
    /// use ikpath::viewer::{MeshFormat, ViewerData, ViewerRobot};
    /// let mut d = ViewerData::new("t", ViewerRobot::from_robot(&ikpath::robot::Robot::akb_irv1()));
    /// let a = d.add_mesh(MeshFormat::Stl, b"solid a\nendsolid a\n".to_vec());
    /// let b = d.add_mesh(MeshFormat::Stl, b"solid a\nendsolid a\n".to_vec());
    /// assert_eq!((a, b, d.meshes.len()), (0, 0, 1));
    /// ```
    pub fn add_mesh(&mut self, format: MeshFormat, bytes: Vec<u8>) -> usize {
        if let Some(i) = self
            .meshes
            .iter()
            .position(|m| m.format == format && m.data.len() == bytes.len() && m.data == bytes)
        {
            return i;
        }
        self.meshes.push(MeshData { format, data: bytes });
        self.meshes.len() - 1
    }

    /// Checks everything the page relies on: finite numbers, unit quaternions and axes, indices in
    /// range, unique link and strategy names, sample times in order, the caps
    /// [`limits::VIEWER_MAX_SAMPLES`] and [`limits::VIEWER_MAX_MESH_BYTES`].
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming the field (`viewer.robot.links[2].joint.axis`,
    /// `viewer.strategies[0].times[17]`, ...) and what is wrong with it.
    ///
    /// # Complexity
    /// Linear in the data.
    ///
    /// # Example
    /// ```
    /// use ikpath::viewer::{ViewerData, ViewerRobot};
    /// let mut d = ViewerData::new("t", ViewerRobot::from_robot(&ikpath::robot::Robot::akb_irv1()));
    /// assert!(d.validate().is_ok());
    /// d.robot.tool_link = 99;
    /// assert!(d.validate().unwrap_err().to_string().contains("viewer.robot.tool_link"));
    /// ```
    pub fn validate(&self) -> Result<()> {
        if self.format != FORMAT || self.version != FORMAT_VERSION {
            return Err(bad(
                "viewer.format",
                format!("{} {}", self.format, self.version),
                format!("this writer writes {FORMAT} {FORMAT_VERSION}"),
            ));
        }
        self.robot.validate(self.meshes.len())?;
        let mesh_bytes: usize = self.meshes.iter().map(|m| m.data.len()).sum();
        if mesh_bytes > limits::VIEWER_MAX_MESH_BYTES {
            return Err(bad(
                "viewer.meshes",
                format!("{mesh_bytes} bytes"),
                format!(
                    "at most {} bytes of meshes in one page (limits::VIEWER_MAX_MESH_BYTES)",
                    limits::VIEWER_MAX_MESH_BYTES
                ),
            ));
        }
        for (i, o) in self.scene.objects.iter().enumerate() {
            o.validate(&format!("viewer.scene.objects[{i}]"), self.meshes.len())?;
        }
        if let Some(t) = &self.scene.tool {
            t.validate("viewer.scene.tool", self.meshes.len())?;
        }
        if let Some(p) = &self.path {
            for (i, x) in p.points.iter().enumerate() {
                finite(&format!("viewer.path.points[{i}]"), x)?;
            }
            if let Some((k, &i)) = p.uncovered.iter().enumerate().find(|(_, &i)| i >= p.points.len()) {
                return Err(bad(
                    format!("viewer.path.uncovered[{k}]"),
                    i,
                    format!("the path has {} points (indices are 0-based)", p.points.len()),
                ));
            }
        }
        let mut total = 0usize;
        for (i, s) in self.strategies.iter().enumerate() {
            s.validate(&format!("viewer.strategies[{i}]"))?;
            if let Some(j) = self.strategies[..i].iter().position(|o| o.name == s.name) {
                return Err(bad(
                    format!("viewer.strategies[{i}].name"),
                    &s.name,
                    format!("strategies[{j}] has the same name: the page selects strategies by name"),
                ));
            }
            total = total.saturating_add(s.times.len());
        }
        if total > limits::VIEWER_MAX_SAMPLES {
            return Err(bad(
                "viewer.strategies",
                format!("{total} samples"),
                format!(
                    "at most {} samples in one page (limits::VIEWER_MAX_SAMPLES): thin them (StrategyData::from_samples)",
                    limits::VIEWER_MAX_SAMPLES
                ),
            ));
        }
        Ok(())
    }
}

impl ViewerRobot {
    /// Every link's frame in the robot base frame at joint vector `q` (radians), in
    /// [`ViewerRobot::links`] order: the forward kinematics the page computes with its scene
    /// graph, `frame = parent_frame * origin * Rot(axis, sign * q[index] + offset)`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite joint value; [`Error::InvalidSetting`] for a
    /// robot that [`ViewerData::validate`] refuses.
    ///
    /// # Complexity
    /// One 4x4 product per link.
    ///
    /// # Example
    /// ```
    /// use ikpath::{kinematics::fk, robot::Robot, viewer::ViewerRobot};
    /// let robot = Robot::akb_irv1();
    /// let v = ViewerRobot::from_robot(&robot);
    /// let q = [0.3, -0.2, 0.4, 0.5, -0.6, 0.7];
    /// let frames = v.link_frames(&q).unwrap();
    /// let tool = frames[v.tool_link].fixed_view::<3, 1>(0, 3).into_owned();
    /// assert!((tool - fk(&robot, &q).unwrap().position).norm() < 1e-12);
    /// ```
    pub fn link_frames(&self, q: &Joints) -> Result<Vec<Matrix4<f64>>> {
        crate::error::check_finite("joints", q)?;
        self.validate(usize::MAX)?;
        let mut out: Vec<Matrix4<f64>> = Vec::with_capacity(self.links.len());
        for link in &self.links {
            let mut local = link.origin.matrix();
            if let Some(j) = &link.joint {
                let axis = Unit::new_normalize(Vector3::from(j.axis));
                let angle = j.sign * q[j.index] + j.offset;
                local *= UnitQuaternion::from_axis_angle(&axis, angle).to_homogeneous();
            }
            let frame = match link.parent {
                Some(p) => out[p] * local,
                None => local,
            };
            out.push(frame);
        }
        Ok(out)
    }

    pub(super) fn validate(&self, meshes: usize) -> Result<()> {
        if self.links.is_empty() {
            return Err(bad("viewer.robot.links", "[]", "a robot has at least one link"));
        }
        for (i, j) in self.joints.iter().enumerate() {
            if let Some(l) = j.limits {
                let field = format!("viewer.robot.joints[{i}].limits");
                finite(&field, &l)?;
                if l[0] > l[1] {
                    return Err(bad(field, format!("{l:?}"), "min is above max"));
                }
            }
        }
        for (i, link) in self.links.iter().enumerate() {
            let at = format!("viewer.robot.links[{i}]");
            if let Some(k) = self.links[..i].iter().position(|o| o.name == link.name) {
                return Err(bad(
                    format!("{at}.name"),
                    &link.name,
                    format!("links[{k}] has the same name: the state document names links"),
                ));
            }
            if let Some(p) = link.parent {
                if p >= i {
                    return Err(bad(
                        format!("{at}.parent"),
                        p,
                        "a parent comes before its children in the list",
                    ));
                }
            }
            transform(&format!("{at}.origin"), &link.origin)?;
            if let Some(j) = &link.joint {
                if j.index >= 6 {
                    return Err(bad(format!("{at}.joint.index"), j.index, "joint indices are 0..6"));
                }
                finite(&format!("{at}.joint.axis"), &j.axis)?;
                let n = Vector3::from(j.axis).norm();
                if (n - 1.0).abs() > tol::ROTATION_ORTHONORMAL {
                    return Err(bad(
                        format!("{at}.joint.axis"),
                        format!("{:?}", j.axis),
                        "not a unit vector",
                    ));
                }
                finite(&format!("{at}.joint.sign"), &[j.sign, j.offset])?;
            }
            for (k, v) in link.visuals.iter().enumerate() {
                let vat = format!("{at}.visuals[{k}]");
                v.geometry.validate(&format!("{vat}.geometry"), meshes)?;
                transform(&format!("{vat}.origin"), &v.origin)?;
                colour(&format!("{vat}.colour"), v.colour)?;
            }
        }
        if self.tool_link >= self.links.len() {
            return Err(bad(
                "viewer.robot.tool_link",
                self.tool_link,
                format!("the robot has {} links", self.links.len()),
            ));
        }
        Ok(())
    }
}

impl Geometry {
    fn validate(&self, at: &str, meshes: usize) -> Result<()> {
        let positive = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(bad(format!("{at}.{name}"), v, "must be a positive number of metres"))
            }
        };
        match self {
            Geometry::Mesh { mesh, scale } => {
                if *mesh >= meshes {
                    return Err(bad(format!("{at}.mesh"), mesh, format!("the page has {meshes} meshes")));
                }
                finite(&format!("{at}.scale"), scale)
            }
            Geometry::Box { size } => size.iter().try_for_each(|&v| positive("size", v)),
            Geometry::Cylinder { radius, length } | Geometry::Capsule { radius, length } => {
                positive("radius", *radius)?;
                if matches!(self, Geometry::Capsule { .. }) && *length == 0.0 {
                    return Ok(());
                }
                positive("length", *length)
            }
            Geometry::Sphere { radius } => positive("radius", *radius),
        }
    }
}

impl SceneObject {
    fn validate(&self, at: &str, meshes: usize) -> Result<()> {
        self.geometry.validate(&format!("{at}.geometry"), meshes)?;
        transform(&format!("{at}.pose"), &self.pose)?;
        colour(&format!("{at}.colour"), self.colour)
    }
}

impl StrategyData {
    fn validate(&self, at: &str) -> Result<()> {
        let n = self.times.len();
        if self.joints.len() != n {
            return Err(bad(
                format!("{at}.joints"),
                format!("{} vectors", self.joints.len()),
                format!("one per sample time ({n})"),
            ));
        }
        finite(&format!("{at}.duration"), &[self.duration])?;
        let mut last = 0.0;
        for (i, &t) in self.times.iter().enumerate() {
            if !(t.is_finite() && t >= last) {
                return Err(bad(
                    format!("{at}.times[{i}]"),
                    t,
                    "sample times are finite, from 0 and non-decreasing",
                ));
            }
            last = t;
        }
        if self.duration < last {
            return Err(bad(
                format!("{at}.duration"),
                self.duration,
                format!("the last sample is at {last} s"),
            ));
        }
        for (i, q) in self.joints.iter().enumerate() {
            finite(&format!("{at}.joints[{i}]"), q)?;
        }
        if let Some(c) = &self.clearance {
            if c.len() != n {
                return Err(bad(
                    format!("{at}.clearance"),
                    format!("{} values", c.len()),
                    format!("one per sample time ({n})"),
                ));
            }
            finite(&format!("{at}.clearance"), c)?;
        }
        for (i, s) in self.segments.iter().enumerate() {
            finite(&format!("{at}.segments[{i}]"), &[s.start, s.end])?;
            if s.start > s.end {
                return Err(bad(format!("{at}.segments[{i}].end"), s.end, "before the start"));
            }
        }
        for (i, g) in self.ghosts.iter().enumerate() {
            finite(&format!("{at}.ghosts[{i}].joints"), &g.joints)?;
            finite(&format!("{at}.ghosts[{i}].time"), &[g.time])?;
        }
        Ok(())
    }
}

fn bad(field: impl Into<String>, value: impl std::fmt::Display, reason: impl Into<String>) -> Error {
    Error::invalid_setting(field, value, reason)
}

fn finite(field: &str, values: &[f64]) -> Result<()> {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(i) => Err(bad(field, format!("{values:?}"), format!("entry {i} is not finite"))),
    }
}

fn transform(field: &str, t: &Transform) -> Result<()> {
    finite(&format!("{field}.translation"), &t.translation)?;
    finite(&format!("{field}.quaternion"), &t.quaternion)?;
    let n = t.quaternion.iter().map(|v| v * v).sum::<f64>().sqrt();
    if (n - 1.0).abs() > tol::ROTATION_ORTHONORMAL {
        return Err(bad(
            format!("{field}.quaternion"),
            format!("{:?}", t.quaternion),
            "not a unit quaternion [x, y, z, w]",
        ));
    }
    Ok(())
}

fn colour(field: &str, c: Option<[f64; 4]>) -> Result<()> {
    match c {
        Some(c) if c.iter().any(|v| !(0.0..=1.0).contains(v)) => {
            Err(bad(field, format!("{c:?}"), "each of r, g, b, a is in 0..=1"))
        }
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::viewer::to_html;

    #[test]
    fn transform_matrix_matches_nalgebra_isometry() {
        let t = Transform::from_xyz_rpy([0.1, -0.2, 0.3], [0.4, -0.5, 0.6]);
        let iso = nalgebra::Isometry3::from_parts(
            Translation3::new(0.1, -0.2, 0.3),
            UnitQuaternion::from_euler_angles(0.4, -0.5, 0.6),
        );
        assert!((t.matrix() - iso.to_homogeneous()).abs().max() < 1e-15);
    }

    #[test]
    fn validate_names_the_bad_field() {
        let robot = crate::robot::Robot::akb_irv1();
        let base = ViewerData::new("t", ViewerRobot::from_robot(&robot));
        type Edit = Box<dyn Fn(&mut ViewerData)>;
        let cases: Vec<(Edit, &str)> = vec![
            (
                Box::new(|d| d.robot.links[2].joint.as_mut().unwrap().axis = [0.0, 2.0, 0.0]),
                "links[2].joint.axis",
            ),
            (Box::new(|d| d.robot.links[1].parent = Some(3)), "links[1].parent"),
            (
                Box::new(|d| d.robot.links[3].name = d.robot.links[0].name.clone()),
                "links[3].name",
            ),
            (
                Box::new(|d| d.robot.links[0].origin.quaternion = [0.0, 0.0, 0.0, 2.0]),
                "links[0].origin.quaternion",
            ),
            (
                Box::new(|d| {
                    d.robot.links[0].visuals[0].geometry = Geometry::Mesh {
                        mesh: 0,
                        scale: [1.0; 3],
                    }
                }),
                "visuals[0].geometry.mesh",
            ),
            (
                Box::new(|d| {
                    d.path = Some(ViewerPath {
                        points: vec![[0.0; 3]],
                        uncovered: vec![1],
                    })
                }),
                "viewer.path.uncovered[0]",
            ),
            (
                Box::new(|d| {
                    let s = StrategyData::from_columns("a", &[0.0, 1.0], &[[0.0; 6]; 2], &["track1"; 2], None, 50.0)
                        .unwrap();
                    d.strategies = vec![s.clone(), s];
                }),
                "viewer.strategies[1].name",
            ),
            (
                Box::new(|d| {
                    let mut s =
                        StrategyData::from_columns("a", &[0.0, 1.0], &[[0.0; 6]; 2], &["track1"; 2], None, 50.0)
                            .unwrap();
                    s.times[1] = -1.0;
                    d.strategies = vec![s];
                }),
                "viewer.strategies[0].times[1]",
            ),
            (
                Box::new(|d| {
                    let mut s =
                        StrategyData::from_columns("a", &[0.0, 1.0], &[[0.0; 6]; 2], &["track1"; 2], None, 50.0)
                            .unwrap();
                    s.joints[0][3] = f64::NAN;
                    d.strategies = vec![s];
                }),
                "viewer.strategies[0].joints[0]",
            ),
        ];
        for (edit, field) in cases {
            let mut d = base.clone();
            edit(&mut d);
            let e = d.validate().unwrap_err().to_string();
            assert!(e.contains(field), "{e} should name {field}");
            assert!(to_html(&d).is_err());
        }
    }
}
