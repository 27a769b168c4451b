//! URDF import: the serial chain from the root link to the tool link, fitted to the OPW class.
//!
//! The chain's joints are composed at the zero joint vector, giving each movable joint's axis line
//! in the root frame; the fit then reads the OPW parameters off the geometry:
//! - the model base frame has `z` along joint 1's axis (pointing up in the root frame, so "above"
//!   keeps its meaning) with its origin on that axis; it is the root frame itself when joint 1 turns
//!   about the root's `z` axis, else a base frame is set;
//! - joint 2's axis must be perpendicular to joint 1's; `x1` is the horizontal direction across it
//!   that puts the shoulder offset ahead (`a1 >= 0`; for `a1 = 0`, the wrist centre ahead at zero);
//!   `a1`, `c1` are joint 2's axis line in those coordinates;
//! - the axes of joints 4, 5, 6 must meet in one point, the wrist centre `C` (`b` is its distance
//!   along joint 2's axis); joint 3's axis must be parallel to joint 2's (`c2` between them), joint
//!   4's perpendicular to joint 3's, 5's to 4's, 6's to 5's; `a2`, `c3` are `C` from joint 3 along
//!   and across the forearm (`c3 >= 0`), `c4` the tool frame's origin beyond `C` along joint 6's
//!   axis (`c4 >= 0`);
//! - sign corrections say whether each joint turns with or against the model's axis, offsets are
//!   the model angles at the URDF's zero; what is left of the tool link's frame (a rotation about,
//!   or an offset off, joint 6's axis) becomes the tool frame.
//!
//! The fitted model is then checked against the URDF chain by FK on a spread of joint vectors; a
//! failure names the first joint whose axis the model misplaces.

use std::collections::HashMap;

use nalgebra::{Matrix3, Rotation3, Unit, Vector3};

use super::{JointLimit, OpwParameters, Provenance, Rates, Robot};
use crate::error::{Error, Result};
use crate::pose::Pose;
use crate::tol;

impl Robot {
    /// Parses a URDF: the serial chain from the root link to the tool link (`tool0` if the file has
    /// it, else `flange`, else the chain's one leaf) must have six revolute joints forming an OPW arm;
    /// the OPW parameters are extracted from the joint origins and axes, the tool link becomes the
    /// tool frame (FK reports its pose in the root link's frame), and the `<limit>`s become joint
    /// limits and velocity limits.
    ///
    /// # Errors
    /// [`Error::RobotFile`] with a one-line message naming the joint that puts the arm outside the
    /// class (a prismatic joint, a seventh axis, wrist axes that do not intersect, non-parallel or
    /// non-perpendicular axes, ...) or the XML error; then the errors of [`Robot::from_opw`].
    ///
    /// # Example
    /// ```
    /// // the KUKA KR 6 R700 sixx's chain, joint by joint: origin (metres) and axis
    /// let joint = |n: usize, xyz: &str, axis: &str| format!(
    ///     r#"<joint name="a{n}" type="revolute"><origin xyz="{xyz}"/><parent link="l{}"/><child link="l{n}"/>
    ///        <axis xyz="{axis}"/><limit lower="-3" upper="3" effort="0" velocity="6"/></joint>"#, n - 1);
    /// let links: String = (0..7).map(|i| format!(r#"<link name="l{i}"/>"#)).collect();
    /// let urdf = format!(r#"<robot name="kr6">{links}{}{}{}{}{}{}</robot>"#,
    ///     joint(1, "0 0 0.4", "0 0 -1"), joint(2, "0.025 0 0", "0 1 0"), joint(3, "0.315 0 0", "0 1 0"),
    ///     joint(4, "0 0 0.035", "-1 0 0"), joint(5, "0.365 0 0", "0 1 0"), joint(6, "0.08 0 0", "-1 0 0"));
    /// let r = ikpath::robot::Robot::from_urdf_str(&urdf, "kr6.urdf").unwrap();
    /// assert!((r.opw().c2 - 0.315).abs() < 1e-12);
    /// ```
    pub fn from_urdf_str(text: &str, origin: &str) -> Result<Robot> {
        parse(text, origin)
    }
}

/// A rigid transform (rotation, translation).
#[derive(Debug, Clone, Copy)]
struct Frame {
    r: Matrix3<f64>,
    p: Vector3<f64>,
}

impl Frame {
    const IDENTITY: Frame = Frame {
        r: Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        p: Vector3::new(0.0, 0.0, 0.0),
    };

    fn then(&self, o: &Frame) -> Frame {
        Frame {
            r: self.r * o.r,
            p: self.p + self.r * o.p,
        }
    }

    fn inverse(&self) -> Frame {
        let rt = self.r.transpose();
        Frame {
            r: rt,
            p: -(rt * self.p),
        }
    }

    fn of_origin(o: &urdf_rs::Pose) -> Frame {
        Frame {
            r: *Rotation3::from_euler_angles(o.rpy[0], o.rpy[1], o.rpy[2]).matrix(),
            p: Vector3::new(o.xyz[0], o.xyz[1], o.xyz[2]),
        }
    }
}

/// One movable joint of the chain, at the zero joint vector.
struct Axis {
    name: String,
    /// Unit axis direction and a point on it, root frame.
    dir: Vector3<f64>,
    point: Vector3<f64>,
}

/// The chain from the root to the tool link: per joint its fixed origin, then its motion.
struct Chain {
    /// Joint 1's parent link's frame in the root frame (the arm's own base link).
    mount: Frame,
    root: String,
    tool: String,
    /// Fixed transform before each movable joint (from the previous movable joint's frame, or the root).
    before: Vec<Frame>,
    /// Each movable joint's unit axis in its own frame.
    local_axes: Vec<Vector3<f64>>,
    /// Fixed transform from the last movable joint's frame to the tool link.
    after: Frame,
    names: Vec<String>,
    limits: Vec<JointLimit>,
    velocities: Vec<f64>,
}

impl Chain {
    /// The tool link's frame in the root frame at joint vector `q`.
    fn fk(&self, q: &[f64; 6]) -> Frame {
        let mut t = Frame::IDENTITY;
        for (i, qi) in q.iter().enumerate() {
            t = t.then(&self.before[i]);
            let rot = Rotation3::from_axis_angle(&Unit::new_unchecked(self.local_axes[i]), *qi);
            t = t.then(&Frame {
                r: *rot.matrix(),
                p: Vector3::zeros(),
            });
        }
        t.then(&self.after)
    }

    /// The joints' axis lines (root frame) at joint vector `q`.
    fn axes(&self, q: &[f64; 6]) -> Vec<Axis> {
        let mut t = Frame::IDENTITY;
        let mut out = Vec::with_capacity(6);
        for (i, qi) in q.iter().enumerate() {
            t = t.then(&self.before[i]);
            out.push(Axis {
                name: self.names[i].clone(),
                dir: t.r * self.local_axes[i],
                point: t.p,
            });
            let rot = Rotation3::from_axis_angle(&Unit::new_unchecked(self.local_axes[i]), *qi);
            t = t.then(&Frame {
                r: *rot.matrix(),
                p: Vector3::zeros(),
            });
        }
        out
    }
}

/// See [`Robot::from_urdf_str`].
fn parse(text: &str, origin: &str) -> Result<Robot> {
    let text = crate::fsio::strip_bom(text);
    let err = |message: String| Error::RobotFile {
        path: origin.to_string(),
        message,
    };
    let urdf = urdf_rs::read_from_string(text).map_err(|e| err(format!("not a readable URDF: {e}")))?;
    let chain = chain(&urdf).map_err(&err)?;
    let (opw, base, tool) = fit(&chain).map_err(&err)?;
    let limits: [JointLimit; 6] = std::array::from_fn(|i| chain.limits[i]);
    let velocity = if chain.velocities.iter().all(|v| v.is_finite() && *v > 0.0) {
        Some(std::array::from_fn(|i| chain.velocities[i]))
    } else {
        None
    };
    let rates = Rates {
        velocity,
        ..Default::default()
    };
    let name = if urdf.name.is_empty() {
        origin.to_string()
    } else {
        urdf.name.clone()
    };
    let source = format!("{origin} (URDF, chain '{}' -> '{}')", chain.root, chain.tool);
    let robot = Robot::from_opw(&name, &source, opw, limits, rates)
        .and_then(|r| r.with_frames(base, tool))
        .map_err(|e| err(e.to_string()))?;
    verify(&robot, &chain).map_err(&err)?;
    let provenance = Provenance {
        geometry: Some(source.clone()),
        limits: Some(format!("{origin}: <limit lower upper>")),
        velocity: velocity.map(|_| format!("{origin}: <limit velocity>")),
        ..Default::default()
    };
    let names: [String; 6] = std::array::from_fn(|i| chain.names[i].clone());
    robot
        .with_provenance(&name, provenance)
        .with_joint_names(names)
        .map_err(|e| err(e.to_string()))
}

/// The serial chain from the root link to the tool link (`tool0`, else `flange`, else the one leaf).
fn chain(urdf: &urdf_rs::Robot) -> std::result::Result<Chain, String> {
    let by_child: HashMap<&str, &urdf_rs::Joint> = urdf.joints.iter().map(|j| (j.child.link.as_str(), j)).collect();
    let parents: std::collections::HashSet<&str> = urdf.joints.iter().map(|j| j.parent.link.as_str()).collect();
    let links: Vec<&str> = urdf.links.iter().map(|l| l.name.as_str()).collect();
    let roots: Vec<&str> = links.iter().copied().filter(|l| !by_child.contains_key(l)).collect();
    let root = match roots.as_slice() {
        [r] => r.to_string(),
        [] => return Err("no root link (every link is some joint's child)".into()),
        many => {
            return Err(format!(
                "{} root links ({}): a robot has one",
                many.len(),
                many.join(", ")
            ))
        }
    };
    let leaves: Vec<&str> = links.iter().copied().filter(|l| !parents.contains(l)).collect();
    let tool = if links.contains(&"tool0") {
        "tool0".to_string()
    } else if links.contains(&"flange") {
        "flange".to_string()
    } else {
        match leaves.as_slice() {
            [l] => l.to_string(),
            _ => {
                return Err(format!(
                    "no link named tool0 or flange, and {} leaf links ({}): name the tool link tool0",
                    leaves.len(),
                    leaves.join(", ")
                ))
            }
        }
    };
    // walk up from the tool to the root
    let mut path = Vec::new();
    let mut at = tool.as_str();
    while let Some(j) = by_child.get(at) {
        if path.len() > urdf.joints.len() {
            return Err(format!("the joints above link '{tool}' form a cycle"));
        }
        path.push(*j);
        at = j.parent.link.as_str();
    }
    path.reverse();
    let mut before = Vec::new();
    let mut local_axes = Vec::new();
    let mut names = Vec::new();
    let mut limits = Vec::new();
    let mut velocities = Vec::new();
    let mut fixed = Frame::IDENTITY;
    let mut mount = None;
    for j in &path {
        let parent_frame = fixed;
        fixed = fixed.then(&Frame::of_origin(&j.origin));
        let movable = match j.joint_type {
            urdf_rs::JointType::Fixed => false,
            urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => true,
            urdf_rs::JointType::Prismatic => {
                return Err(format!(
                    "joint '{}' is prismatic: ikpath solves arms of six revolute joints (the OPW class)",
                    j.name
                ))
            }
            ref other => {
                return Err(format!(
                    "joint '{}' is {}: ikpath solves arms of six revolute joints (the OPW class)",
                    j.name,
                    format!("{other:?}").to_lowercase()
                ))
            }
        };
        if !movable {
            continue;
        }
        if let Some(m) = &j.mimic {
            return Err(format!(
                "joint '{}' mimics joint '{}': ikpath solves arms of six independent joints",
                j.name, m.joint
            ));
        }
        if names.len() == 6 {
            return Err(format!(
                "joint '{}' is a seventh movable joint between '{root}' and '{tool}': ikpath solves six-axis arms (the OPW class)",
                j.name
            ));
        }
        let a = Vector3::new(j.axis.xyz[0], j.axis.xyz[1], j.axis.xyz[2]);
        let n = a.norm();
        if !(n.is_finite() && n > 1e-12) {
            return Err(format!(
                "joint '{}': its axis {:?} has no direction",
                j.name, j.axis.xyz.0
            ));
        }
        if mount.is_none() {
            mount = Some(parent_frame);
        }
        before.push(fixed);
        fixed = Frame::IDENTITY;
        local_axes.push(a / n);
        names.push(j.name.clone());
        let l = &j.limit;
        limits.push(match j.joint_type {
            urdf_rs::JointType::Revolute if l.lower < l.upper => JointLimit {
                min: l.lower,
                max: l.upper,
            },
            _ => JointLimit::NONE,
        });
        velocities.push(l.velocity);
    }
    if names.len() < 6 {
        return Err(format!(
            "only {} movable joints between '{root}' and '{tool}' ({}): ikpath solves six-axis arms (the OPW class)",
            names.len(),
            names.join(", ")
        ));
    }
    Ok(Chain {
        mount: mount.unwrap_or(Frame::IDENTITY),
        root,
        tool,
        before,
        local_axes,
        after: fixed,
        names,
        limits,
        velocities,
    })
}

/// The closest points of two lines `p + s u`, `q + t v` (unit, not parallel).
fn closest(p: Vector3<f64>, u: Vector3<f64>, q: Vector3<f64>, v: Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let w = p - q;
    let (b, d, e) = (u.dot(&v), u.dot(&w), v.dot(&w));
    let den = 1.0 - b * b;
    let s = (b * e - d) / den;
    let t = (e - b * d) / den;
    (p + s * u, q + t * v)
}

/// Distance of point `x` from the line `p + t u` (unit `u`).
fn off_line(x: Vector3<f64>, p: Vector3<f64>, u: Vector3<f64>) -> f64 {
    let d = x - p;
    (d - d.dot(&u) * u).norm()
}

/// The angle, degrees, by which two unit vectors miss being perpendicular (or parallel).
fn deg_off_perpendicular(a: Vector3<f64>, b: Vector3<f64>) -> f64 {
    a.dot(&b).clamp(-1.0, 1.0).asin().abs().to_degrees()
}

/// An angle in degrees for a message: four decimals, or three significant digits when smaller.
fn show_deg(d: f64) -> String {
    if d >= 1e-3 {
        format!("{d:.4} deg")
    } else {
        format!("{d:.2e} deg")
    }
}

/// A length in metres for a message.
fn show_m(m: f64) -> String {
    if m >= 1e-3 {
        format!("{m:.4} m")
    } else {
        format!("{m:.2e} m")
    }
}

/// Round-off of the fit removed: lengths to the picometre, offsets within 1e-12 rad of a multiple
/// of `pi/2` to that multiple (URDF files state them in decimals and right angles). The fitted robot
/// is checked against the URDF chain afterwards, rounding included.
fn tidy_length(x: f64) -> f64 {
    let r = (x * 1e12).round() / 1e12;
    if r == 0.0 {
        0.0
    } else {
        r
    }
}

fn tidy_angle(x: f64) -> f64 {
    let k = (x / std::f64::consts::FRAC_PI_2).round();
    if (x - k * std::f64::consts::FRAC_PI_2).abs() <= 1e-12 {
        let v = k * std::f64::consts::FRAC_PI_2;
        if v == 0.0 {
            0.0
        } else {
            v
        }
    } else {
        x
    }
}

fn deg_off_parallel(a: Vector3<f64>, b: Vector3<f64>) -> f64 {
    a.cross(&b).norm().clamp(0.0, 1.0).asin().to_degrees()
}

/// The OPW parameters, base frame and tool frame of the chain.
fn fit(chain: &Chain) -> std::result::Result<(OpwParameters, Option<Pose>, Option<Pose>), String> {
    let ang = tol::URDF_ANGLE;
    let len = tol::URDF_LENGTH;
    let ax = chain.axes(&[0.0; 6]);
    let n = |i: usize| format!("'{}'", ax[i].name);
    // base frame: z along joint 1's axis, pointing up as the base link's z does; the base link's
    // frame itself when joint 1 turns about its z axis, else the axis point closest to its origin
    let mount = chain.mount;
    let up = mount.r.column(2).into_owned();
    let s1 = if ax[0].dir.dot(&up) >= 0.0 { 1.0 } else { -1.0 };
    let z0 = s1 * ax[0].dir;
    let on_mount_z = z0.cross(&up).norm() <= ang && off_line(mount.p, ax[0].point, z0) <= len;
    let base = if on_mount_z {
        mount
    } else {
        let o = ax[0].point + (mount.p - ax[0].point).dot(&z0) * z0;
        let mx = mount.r.column(0).into_owned();
        let mut x = mx - mx.dot(&z0) * z0;
        if x.norm() < 0.5 {
            let my = mount.r.column(1).into_owned();
            x = my - my.dot(&z0) * z0;
        }
        let x = x.normalize();
        let y = z0.cross(&x);
        Frame {
            r: Matrix3::from_columns(&[x, y, z0]),
            p: o,
        }
    };
    let to_model = base.inverse();
    let d: Vec<Vector3<f64>> = ax.iter().map(|a| to_model.r * a.dir).collect();
    let pt: Vec<Vector3<f64>> = ax.iter().map(|a| to_model.r * a.point + to_model.p).collect();
    let z = Vector3::z();
    // joint 2 perpendicular to joint 1
    if d[1].dot(&z).abs() > ang {
        return Err(format!(
            "joint {}: its axis is {} off perpendicular to the axis of joint {}: not an OPW arm",
            n(1),
            show_deg(deg_off_perpendicular(d[1], z)),
            n(0)
        ));
    }
    // the spherical wrist
    for (i, j) in [(4, 3), (5, 4)] {
        if d[i].dot(&d[j]).abs() > ang {
            return Err(format!(
                "joint {}: its axis is {} off perpendicular to the axis of joint {}: not a spherical wrist of the OPW class",
                n(i),
                show_deg(deg_off_perpendicular(d[i], d[j])),
                n(j)
            ));
        }
    }
    let (c45a, c45b) = closest(pt[3], d[3], pt[4], d[4]);
    let miss45 = (c45a - c45b).norm();
    if miss45 > len {
        return Err(format!(
            "joint {}: the wrist axes do not intersect: its axis passes {} from the axis of joint {} (not a spherical wrist)",
            n(4),
            show_m(miss45),
            n(3)
        ));
    }
    let c = 0.5 * (c45a + c45b);
    let miss6 = off_line(c, pt[5], d[5]);
    if miss6 > len {
        return Err(format!(
            "joint {}: the wrist axes do not intersect: its axis passes {} from where the axes of joints {} and {} meet (not a spherical wrist)",
            n(5),
            show_m(miss6),
            n(3),
            n(4)
        ));
    }
    // joint 3 parallel to joint 2, joint 4 perpendicular to joint 3
    if d[2].cross(&d[1]).norm() > ang {
        return Err(format!(
            "joint {}: its axis is {} off parallel to the axis of joint {}: not an OPW arm",
            n(2),
            show_deg(deg_off_parallel(d[2], d[1])),
            n(1)
        ));
    }
    if d[3].dot(&d[2]).abs() > ang {
        return Err(format!(
            "joint {}: its axis is {} off perpendicular to the axis of joint {}: not an OPW arm",
            n(3),
            show_deg(deg_off_perpendicular(d[3], d[2])),
            n(2)
        ));
    }
    // x1 across joint 2's axis, the shoulder offset ahead
    let horizontal = |v: Vector3<f64>| (v - v.dot(&z) * z).normalize();
    let mut y1 = horizontal(d[1]);
    let mut x1 = y1.cross(&z);
    let mut a1 = pt[1].dot(&x1);
    if a1 < -len || (a1.abs() <= len && c.dot(&x1) < -len) {
        y1 = -y1;
        x1 = -x1;
        a1 = -a1;
    }
    let s2 = if d[1].dot(&y1) > 0.0 { 1.0 } else { -1.0 };
    let s3 = if d[2].dot(&y1) > 0.0 { 1.0 } else { -1.0 };
    let c1 = pt[1].dot(&z);
    let b = c.dot(&y1);
    // the arm plane: (x1, z) coordinates
    let (ax2, az2) = (a1, c1);
    let (bx, bz) = (pt[2].dot(&x1), pt[2].dot(&z));
    let c2 = (bx - ax2).hypot(bz - az2);
    if c2 <= len {
        return Err(format!(
            "joint {}: its axis coincides with the axis of joint {} (no upper arm)",
            n(2),
            n(1)
        ));
    }
    let m2 = (bx - ax2).atan2(bz - az2);
    // the forearm: z_c along joint 4's axis with the wrist centre ahead (c3 >= 0)
    let (dx, dz) = (c.dot(&x1) - bx, c.dot(&z) - bz);
    let mut zc = (d[3].dot(&x1), d[3].dot(&z));
    let n4 = zc.0.hypot(zc.1);
    zc = (zc.0 / n4, zc.1 / n4);
    if dx * zc.0 + dz * zc.1 < -len {
        zc = (-zc.0, -zc.1);
    }
    let g = zc.0.atan2(zc.1); // z_c = (sin g, cos g) in (x1, z)
    let (sg, cg) = g.sin_cos();
    let c3 = dx * sg + dz * cg;
    let a2 = dx * cg - dz * sg; // x_c = (cos g, -sin g)
    if a2.hypot(c3) <= len {
        return Err(format!(
            "joint {}: the wrist centre sits on the axis of joint {} (no forearm)",
            n(3),
            n(2)
        ));
    }
    let zc3 = sg * x1 + cg * z;
    let xc3 = cg * x1 - sg * z;
    let s4 = if d[3].dot(&zc3) > 0.0 { 1.0 } else { -1.0 };
    // joint 5: y4 along its axis (s5 = +1)
    let y4 = d[4];
    let m4 = (-y4.dot(&xc3)).atan2(y4.dot(&y1));
    let (s4m, c4m) = m4.sin_cos();
    let x4 = c4m * xc3 + s4m * y1;
    // joint 6 and the tool link
    let tool_root = chain.fk(&[0.0; 6]);
    let tool = to_model.then(&tool_root);
    let mut ze = d[5];
    let mut c4 = (tool.p - c).dot(&ze);
    if c4 < -len {
        ze = -ze;
        c4 = -c4;
    }
    let s6 = if d[5].dot(&ze) > 0.0 { 1.0 } else { -1.0 };
    let m5 = ze.dot(&x4).atan2(ze.dot(&zc3));
    let (s5m, c5m) = m5.sin_cos();
    let x5 = c5m * x4 - s5m * zc3;
    let r5 = Matrix3::from_columns(&[x5, y4, ze]);
    let m = r5.transpose() * tool.r;
    let m6 = (m[(1, 0)] - m[(0, 1)]).atan2(m[(0, 0)] + m[(1, 1)]);
    let (s6m, c6m) = m6.sin_cos();
    let re = r5 * Matrix3::new(c6m, -s6m, 0.0, s6m, c6m, 0.0, 0.0, 0.0, 1.0);
    let flange = c + c4 * ze;
    let tool_r = re.transpose() * tool.r;
    let tool_p = re.transpose() * (tool.p - flange);
    let sign = |s: f64| if s > 0.0 { 1i8 } else { -1i8 };
    let t = tidy_length;
    let opw = OpwParameters {
        a1: t(a1),
        a2: t(a2),
        b: t(b),
        c1: t(c1),
        c2: t(c2),
        c3: t(c3),
        c4: t(c4),
        // m = s q - o with q = 0 at the URDF's zero: o = -m(0); m1(0) is x1's angle from the
        // model base frame's x axis
        offsets: [-(x1.y.atan2(x1.x)), -m2, -(g - m2), -m4, -m5, -m6].map(tidy_angle),
        sign_corrections: [sign(s1), sign(s2), sign(s3), sign(s4), 1, sign(s6)],
    };
    let is_identity =
        |r: &Matrix3<f64>, p: &Vector3<f64>| (r - Matrix3::identity()).abs().max() <= 1e-12 && p.norm() <= 1e-12;
    let base = (!is_identity(&base.r, &base.p)).then(|| Pose {
        position: base.p,
        rotation: Rotation3::from_matrix_unchecked(base.r),
    });
    let tool = (!is_identity(&tool_r, &tool_p)).then(|| Pose {
        position: tool_p,
        rotation: Rotation3::from_matrix_unchecked(tool_r),
    });
    Ok((opw, base, tool))
}

/// The fitted robot against the URDF chain, by the model's own FK on a spread of joint vectors; on
/// a mismatch, the first joint whose axis line the model misplaces is named.
fn verify(robot: &Robot, chain: &Chain) -> std::result::Result<(), String> {
    let scale = robot.opw().lengths().iter().map(|(_, v)| v.abs()).sum::<f64>().max(1.0);
    let bound = 10.0 * tol::URDF_LENGTH.max(tol::URDF_ANGLE * scale);
    let mut state = 0x2545_f491_4f6c_dd1du64;
    for k in 0..16 {
        let q: [f64; 6] = std::array::from_fn(|_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            if k == 0 {
                0.0
            } else {
                ((state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0) * std::f64::consts::PI
            }
        });
        let want = chain.fk(&q);
        let got = robot.model().tool_pose(&q);
        let dp = (got.position - want.p).norm();
        let dr = (got.rotation.matrix() - want.r).abs().max();
        if dp > bound || dr > bound {
            let frames = robot.model().frames(&q);
            let model_axes = [(0, 2), (1, 1), (2, 1), (3, 2), (4, 1), (5, 2)];
            let urdf_axes = chain.axes(&q);
            for (i, (f, col)) in model_axes.into_iter().enumerate() {
                let dir = frames[f].rotation.matrix().column(col).into_owned();
                let u = &urdf_axes[i];
                if dir.cross(&u.dir).norm() > bound || off_line(frames[f].position, u.point, u.dir) > bound {
                    return Err(format!(
                        "joint '{}': its axis does not follow the OPW arm's (at q = {:?}): not an OPW arm",
                        u.name, q
                    ));
                }
            }
            return Err(format!(
                "link '{}': the fitted OPW arm misses the URDF's tool frame by {dp:.3e} m / {dr:.3e} at q = {q:?}",
                chain.tool
            ));
        }
    }
    Ok(())
}
