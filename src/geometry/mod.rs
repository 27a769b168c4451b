//! The robot's geometry model: its links' shapes on the bodies of a serial chain, immutable, built
//! once (Pinocchio's `GeometryModel`; the checks that use it live in [`crate::collision`]).
//!
//! A [`RobotGeometry`] holds
//! - the [`Chain`]: six revolute joints giving every body's frame at a joint vector `q`, consistent
//!   with [`crate::kinematics::fk`] (the tool frame from the chain equals `fk` to 1e-9);
//! - its [`Link`]s: each on one body (0 = the base, `i` = what joint `i` moves) at a fixed offset
//!   (links attached by fixed joints ride on their moving parent), with collision shapes
//!   ([`Placed`] [`Shape`]s: box, cylinder, sphere, capsule, triangle [`Mesh`]) and, for a
//!   viewer, visual elements (mesh files resolved, origin, scale, colour);
//! - which link pairs are never checked against each other: adjacent links (on the same body or
//!   on consecutive bodies of the chain) and the pairs a MoveIt SRDF disables
//!   ([`RobotGeometry::with_disabled_pairs`]).
//!
//! Two loaders build it: [`RobotGeometry::from_urdf_file`] from a URDF's `<collision>` and
//! `<visual>` elements (meshes through [`PackageResolver`]), and [`RobotGeometry::approximate`],
//! capsules from the OPW parameters for robots without meshes (flagged
//! [`RobotGeometry::is_approximate`], see the `approx` rule in its docs).
//!
//! Frames: every frame is in the robot's base frame (a URDF's root link), metres.

mod approx;
mod chain;
mod link;
mod mesh;
mod shape;
mod urdf;
mod uri;

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use nalgebra::Isometry3;

pub use chain::{Chain, ChainJoint};
pub use link::Link;
pub use mesh::{Mesh, MeshFormat, MeshSource};
pub use shape::{Placed, Shape, Visual, VisualGeometry};
pub use uri::{Embedded, PackageResolver};

use crate::error::{Error, Result};
use crate::robot::{Joints, Robot};
use crate::tol::MAX_MODEL_TRIANGLES;

/// The immutable geometry model of one robot.
///
/// # Example
/// ```
/// use ikpath::{geometry::RobotGeometry, robot::Robot};
/// let g = RobotGeometry::approximate(&Robot::akb_irv1());
/// assert!(g.is_approximate());
/// let frames = g.link_frames(&[0.0; 6]);
/// assert_eq!(frames.len(), g.links().len());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct RobotGeometry {
    name: String,
    source: String,
    approximate: bool,
    chain: Chain,
    links: Vec<Link>,
    tool_link: Option<String>,
    disabled: BTreeSet<(String, String)>,
}

/// A link pair in a fixed order (the smaller name first), so that `(a, b)` and `(b, a)` are one pair.
pub(crate) fn ordered(a: &str, b: &str) -> (String, String) {
    if a <= b {
        (a.to_string(), b.to_string())
    } else {
        (b.to_string(), a.to_string())
    }
}

impl RobotGeometry {
    /// Reads a URDF's geometry for `robot` (loaded from the same file): the chain, every link's
    /// collision and visual elements, meshes resolved by `package_paths` as [`PackageResolver`]
    /// says. Checks that the chain's tool frame equals [`crate::kinematics::fk`] of `robot`.
    ///
    /// # Errors
    /// [`Error::Io`] / [`Error::InputFile`] for an unreadable URDF; [`Error::RobotFile`] naming the
    /// URDF and the link for a mesh that cannot be found (the message names the URI and the
    /// places searched), cannot be read or is over the caps ([`crate::tol::MAX_MESH_BYTES`],
    /// [`crate::tol::MAX_MESH_TRIANGLES`], [`crate::tol::MAX_MODEL_TRIANGLES`]), a size
    /// that is not finite and positive, a link with geometry that hangs on a joint outside the
    /// arm, and a chain that disagrees with `robot` (not the robot of this file).
    ///
    /// # Complexity
    /// Linear in the URDF and its meshes' sizes.
    ///
    /// # Example
    /// ```no_run
    /// use ikpath::{geometry::RobotGeometry, robot::Robot};
    /// let file = "robots/abb_irb2400/abb_irb2400_support/urdf/irb2400.urdf";
    /// let robot = Robot::from_file(file).unwrap();
    /// let g = RobotGeometry::from_urdf_file(&robot, file.as_ref(), &[]).unwrap();
    /// assert!(!g.is_approximate());
    /// ```
    pub fn from_urdf_file(robot: &Robot, path: &Path, package_paths: &[PathBuf]) -> Result<RobotGeometry> {
        let text = crate::fsio::read_text(path)?;
        let base = path.parent().unwrap_or(Path::new("."));
        RobotGeometry::from_urdf_str(robot, &text, path, &PackageResolver::new(base, package_paths))
    }

    /// [`RobotGeometry::from_urdf_file`] on text already read; `path` names the file in messages and
    /// `resolver` finds its meshes.
    ///
    /// # Errors
    /// As [`RobotGeometry::from_urdf_file`].
    ///
    /// # Example
    /// ```
    /// use ikpath::{geometry::{PackageResolver, RobotGeometry}, robot::Robot};
    /// // the KUKA KR 6 R700 sixx's chain with a box on its forearm
    /// let joint = |n: usize, xyz: &str, axis: &str| format!(
    ///     r#"<joint name="a{n}" type="revolute"><origin xyz="{xyz}"/><parent link="l{}"/><child link="l{n}"/>
    ///        <axis xyz="{axis}"/><limit lower="-3" upper="3" effort="0" velocity="6"/></joint>"#, n - 1);
    /// let mut links: String = (0..7).filter(|&i| i != 4).map(|i| format!(r#"<link name="l{i}"/>"#)).collect();
    /// links += r#"<link name="l4"><collision><geometry><box size="0.3 0.1 0.1"/></geometry></collision></link>"#;
    /// let urdf = format!(r#"<robot name="kr6">{links}{}{}{}{}{}{}</robot>"#,
    ///     joint(1, "0 0 0.4", "0 0 -1"), joint(2, "0.025 0 0", "0 1 0"), joint(3, "0.315 0 0", "0 1 0"),
    ///     joint(4, "0 0 0.035", "-1 0 0"), joint(5, "0.365 0 0", "0 1 0"), joint(6, "0.08 0 0", "-1 0 0"));
    /// let robot = Robot::from_urdf_str(&urdf, "kr6.urdf").unwrap();
    /// let g = RobotGeometry::from_urdf_str(&robot, &urdf, "kr6.urdf".as_ref(),
    ///     &PackageResolver::new(".".as_ref(), &[])).unwrap();
    /// assert_eq!(g.links().iter().find(|l| l.name == "l4").unwrap().body, 4);
    /// ```
    pub fn from_urdf_str(robot: &Robot, text: &str, path: &Path, resolver: &PackageResolver) -> Result<RobotGeometry> {
        let u = urdf::parse(text, path, resolver)?;
        let g = RobotGeometry {
            name: if u.name.is_empty() {
                robot.name().to_string()
            } else {
                u.name
            },
            source: format!("{} (URDF collision elements)", path.display()),
            approximate: false,
            chain: u.chain,
            links: u.links,
            tool_link: Some(u.tool_link),
            disabled: BTreeSet::new(),
        };
        g.check_triangles(&path.display().to_string())?;
        g.check_against(robot).map_err(|message| Error::RobotFile {
            path: path.display().to_string(),
            message,
        })?;
        Ok(g)
    }

    /// The approximate capsule model of any robot from its OPW parameters (the rule is in the
    /// docs of this module's `approx` part, repeated in docs/conventions.md section 12), flagged
    /// approximate. Link pairs whose capsules touch at the zero joint vector are never checked.
    ///
    /// # Complexity
    /// Constant.
    ///
    /// # Example
    /// ```
    /// let g = ikpath::geometry::RobotGeometry::approximate(&ikpath::robot::Robot::akb_irv1());
    /// assert_eq!(g.links().len(), 7);
    /// assert!(g.source().contains("approximate"));
    /// ```
    pub fn approximate(robot: &Robot) -> RobotGeometry {
        let mut g = RobotGeometry {
            name: robot.name().to_string(),
            source: format!(
                "approximate: capsules from the OPW parameters of {} (radius = reach / 15)",
                robot.name()
            ),
            approximate: true,
            chain: Chain::from_robot(robot),
            links: approx::links(robot),
            tool_link: None,
            disabled: BTreeSet::new(),
        };
        let frames = g.link_frames(&[0.0; 6]);
        let mut touching = BTreeSet::new();
        for (i, j) in g.self_pairs() {
            let d = approx_distance(&g.links[i], &frames[i], &g.links[j], &frames[j]);
            if d <= 0.0 {
                touching.insert(ordered(&g.links[i].name, &g.links[j].name));
            }
        }
        g.disabled = touching;
        g
    }

    /// The same model with more link pairs that are never checked (a MoveIt SRDF's
    /// `disable_collisions`, see [`crate::moveit::Srdf`]).
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (field `disable_collisions`) naming a link the model does not have.
    ///
    /// # Example
    /// ```
    /// let g = ikpath::geometry::RobotGeometry::approximate(&ikpath::robot::Robot::akb_irv1());
    /// let g = g.with_disabled_pairs(&[("base_link".into(), "link_3".into())]).unwrap();
    /// assert!(g.is_disabled("link_3", "base_link"));
    /// assert!(g.with_disabled_pairs(&[("base_link".into(), "nope".into())]).is_err());
    /// ```
    pub fn with_disabled_pairs(mut self, pairs: &[(String, String)]) -> Result<RobotGeometry> {
        for (a, b) in pairs {
            for n in [a, b] {
                if !self.links.iter().any(|l| &l.name == n) {
                    return Err(Error::invalid_setting(
                        "disable_collisions",
                        format!("{a} {b}"),
                        format!(
                            "robot {} has no link '{n}' (links: {})",
                            self.name,
                            self.links
                                .iter()
                                .map(|l| l.name.as_str())
                                .collect::<Vec<_>>()
                                .join(", ")
                        ),
                    ));
                }
            }
            self.disabled.insert(ordered(a, b));
        }
        Ok(self)
    }

    /// The same model without visual elements (drawn by its collision shapes): what a page made
    /// from a compiled-in robot and one made from the robot's files have in common.
    ///
    /// # Example
    /// ```
    /// let g = ikpath::geometry::RobotGeometry::approximate(&ikpath::robot::Robot::akb_irv1()).without_visuals();
    /// assert!(g.links().iter().all(|l| l.visual.is_empty()));
    /// ```
    pub fn without_visuals(mut self) -> RobotGeometry {
        for l in &mut self.links {
            l.visual.clear();
        }
        self
    }

    /// The robot's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Where the shapes come from, in one line (starts with `approximate` for the capsule model).
    pub fn source(&self) -> &str {
        &self.source
    }

    /// Whether the shapes are the approximate capsule model rather than the robot's own.
    pub fn is_approximate(&self) -> bool {
        self.approximate
    }

    /// The serial chain.
    pub fn chain(&self) -> &Chain {
        &self.chain
    }

    /// Every link that has a place on the chain (with or without shapes).
    pub fn links(&self) -> &[Link] {
        &self.links
    }

    /// The URDF's tool link (`tool0`, `flange`, ...), if the model came from a URDF.
    pub fn tool_link(&self) -> Option<&str> {
        self.tool_link.as_deref()
    }

    /// The index of the link named `name`.
    pub fn link_index(&self, name: &str) -> Option<usize> {
        self.links.iter().position(|l| l.name == name)
    }

    /// Every link's frame in the base frame at joint vector `q` (radians), in the order of
    /// [`RobotGeometry::links`]: what a viewer poses its meshes by.
    ///
    /// # Complexity
    /// The chain's six products, then one product per link.
    ///
    /// # Example
    /// ```
    /// let g = ikpath::geometry::RobotGeometry::approximate(&ikpath::robot::Robot::akb_irv1());
    /// let f = g.link_frames(&[0.0; 6]);
    /// assert_eq!(f[0], nalgebra::Isometry3::identity()); // the base link
    /// ```
    pub fn link_frames(&self, q: &Joints) -> Vec<Isometry3<f64>> {
        let bodies = self.chain.frames(q);
        self.links.iter().map(|l| bodies[l.body] * l.offset).collect()
    }

    /// Whether two links are adjacent: on the same body, or on consecutive bodies of the chain.
    pub fn adjacent(&self, a: usize, b: usize) -> bool {
        self.links[a].body.abs_diff(self.links[b].body) <= 1
    }

    /// Whether the pair is disabled (an SRDF's `disable_collisions`, or touching at zero in the
    /// approximate model).
    pub fn is_disabled(&self, a: &str, b: &str) -> bool {
        self.disabled.contains(&ordered(a, b))
    }

    /// The disabled pairs, each with the smaller name first.
    pub fn disabled_pairs(&self) -> impl Iterator<Item = &(String, String)> {
        self.disabled.iter()
    }

    /// The link pairs (indices into [`RobotGeometry::links`], `i < j`) checked against each other:
    /// both have collision shapes, not adjacent, not disabled.
    ///
    /// # Complexity
    /// Quadratic in the links.
    ///
    /// # Example
    /// ```
    /// let g = ikpath::geometry::RobotGeometry::approximate(&ikpath::robot::Robot::akb_irv1());
    /// assert!(g.self_pairs().iter().all(|&(i, j)| !g.adjacent(i, j)));
    /// ```
    pub fn self_pairs(&self) -> Vec<(usize, usize)> {
        let mut out = Vec::new();
        for i in 0..self.links.len() {
            for j in i + 1..self.links.len() {
                let (a, b) = (&self.links[i], &self.links[j]);
                if a.collision.is_empty() || b.collision.is_empty() || self.adjacent(i, j) {
                    continue;
                }
                if !self.is_disabled(&a.name, &b.name) {
                    out.push((i, j));
                }
            }
        }
        out
    }

    fn check_triangles(&self, what: &str) -> Result<()> {
        let mut seen = std::collections::HashSet::new();
        let mut total = 0usize;
        for p in self.links.iter().flat_map(|l| &l.collision) {
            if let Shape::Mesh(m) = &p.shape {
                if seen.insert(std::sync::Arc::as_ptr(m)) {
                    total += m.triangles().len();
                }
            }
        }
        if total > MAX_MODEL_TRIANGLES {
            return Err(Error::RobotFile {
                path: what.to_string(),
                message: format!(
                    "{total} collision triangles: more than the {MAX_MODEL_TRIANGLES} a robot model may have (tol::MAX_MODEL_TRIANGLES)"
                ),
            });
        }
        Ok(())
    }

    /// The chain against the robot's FK on a spread of joint vectors.
    fn check_against(&self, robot: &Robot) -> std::result::Result<(), String> {
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let scale = robot.opw().lengths().iter().map(|(_, v)| v.abs()).sum::<f64>().max(1.0);
        let bound = 1e-6 * scale;
        for k in 0..8 {
            let q: Joints = std::array::from_fn(|_| {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                if k == 0 {
                    0.0
                } else {
                    ((state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0) * std::f64::consts::PI
                }
            });
            let want = crate::kinematics::fk(robot, &q).map_err(|e| e.to_string())?;
            let got = self.chain.tool(&q);
            let dp = (got.translation.vector - want.position).norm();
            let dr = (got.rotation.to_rotation_matrix().matrix() - want.rotation.matrix())
                .abs()
                .max();
            if dp > bound || dr > bound {
                return Err(format!(
                    "its chain misses robot {}'s tool frame by {dp:.3e} m / {dr:.3e} at q = {q:?}: the geometry is not this robot's",
                    robot.name()
                ));
            }
        }
        Ok(())
    }
}

/// The distance between two links' capsules (the approximate model only has capsules and one
/// cylinder, bounded here by its circumscribing capsule: a smaller distance, so more pairs count as
/// touching, which only disables more pairs).
fn approx_distance(a: &Link, fa: &Isometry3<f64>, b: &Link, fb: &Isometry3<f64>) -> f64 {
    let seg = |p: &Placed, f: &Isometry3<f64>| {
        let (r, h) = match p.shape {
            Shape::Capsule { radius, length } => (radius, length / 2.0),
            Shape::Cylinder { radius, length } => (radius.hypot(length / 2.0), 0.0),
            Shape::Sphere { radius } => (radius, 0.0),
            _ => (0.0, 0.0),
        };
        let t = f * p.origin;
        (
            t * nalgebra::Point3::new(0.0, 0.0, -h),
            t * nalgebra::Point3::new(0.0, 0.0, h),
            r,
        )
    };
    let mut best = f64::INFINITY;
    for pa in &a.collision {
        for pb in &b.collision {
            let (a0, a1, ra) = seg(pa, fa);
            let (b0, b1, rb) = seg(pb, fb);
            best = best.min(segment_distance(a0, a1, b0, b1) - ra - rb);
        }
    }
    best
}

/// The distance between segments `[p0, p1]` and `[q0, q1]` (Ericson, Real-Time Collision
/// Detection, 5.1.9), metres.
///
/// # Example
/// ```
/// use nalgebra::Point3;
/// let d = ikpath::geometry::segment_distance(Point3::origin(), Point3::new(1.0, 0.0, 0.0),
///     Point3::new(0.5, 1.0, -1.0), Point3::new(0.5, 1.0, 1.0));
/// assert!((d - 1.0).abs() < 1e-15);
/// ```
pub fn segment_distance(
    p0: nalgebra::Point3<f64>,
    p1: nalgebra::Point3<f64>,
    q0: nalgebra::Point3<f64>,
    q1: nalgebra::Point3<f64>,
) -> f64 {
    let d1 = p1 - p0;
    let d2 = q1 - q0;
    let r = p0 - q0;
    let (a, e, f) = (d1.norm_squared(), d2.norm_squared(), d2.dot(&r));
    let eps = 1e-300;
    let (s, t) = if a <= eps && e <= eps {
        (0.0, 0.0)
    } else if a <= eps {
        (0.0, (f / e).clamp(0.0, 1.0))
    } else {
        let c = d1.dot(&r);
        if e <= eps {
            ((-c / a).clamp(0.0, 1.0), 0.0)
        } else {
            let b = d1.dot(&d2);
            let denom = a * e - b * b;
            let mut s = if denom > 0.0 {
                ((b * f - c * e) / denom).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let mut t = (b * s + f) / e;
            if t < 0.0 {
                t = 0.0;
                s = (-c / a).clamp(0.0, 1.0);
            } else if t > 1.0 {
                t = 1.0;
                s = ((b - c) / a).clamp(0.0, 1.0);
            }
            (s, t)
        }
    };
    ((p0 + d1 * s) - (q0 + d2 * t)).norm()
}
