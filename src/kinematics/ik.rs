//! Analytic inverse kinematics: all eight branches (SPEC section 3), each with its stable identity.
//!
//! The method is the paper's two-stage geometric solution: the wrist centre `C = E - d6 z6` fixes
//! `theta1` (front / rear, Eq. 6) and, through the law of cosines in the arm plane, `theta2, theta3`
//! (elbow above / below, Table 2); `R36 = R03^T R06` then gives `theta5 = atan2(sqrt(r13^2 + r23^2), r33)`
//! (Eq. 14), `theta4 = atan2(r23, r13)` and `theta6` from the remaining rotation, plus the wrist flip
//! `(theta4 + pi, -theta5, theta6 + pi)`.
//!
//! In the arm plane (axes `x1`, `z0` through joint 2) the wrist centre sits at
//! `r = a2 cos(theta2) + L cos(theta2 + beta)`, `s = a2 sin(theta2) + L sin(theta2 + beta)` where
//! `L = sqrt(a3^2 + d4^2)` is the virtual forearm and `beta = theta3 - atan2(d4, a3)` its bend, so
//! `cos(beta) = (r^2 + s^2 - a2^2 - L^2) / (2 a2 L)` and
//! `theta2 = atan2(s, r) - atan2(L sin(beta), a2 + L cos(beta))`.

use nalgebra::{Matrix3, Vector3};
use serde::Serialize;

use super::branch::Branch;
use super::pose::Pose;
use crate::error::{check_finite, Result};
use crate::robot::{wrap, Joints, LimitSet, Robot};
use crate::tol;

/// Which singularities an IK solution sits at (within the tolerances of [`crate::tol`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct Singularity {
    /// `sin(theta5) = 0`: joints 4 and 6 are aligned; ikpath pins `theta4 = 0` and lets theta6 carry
    /// the rotation (the flip partner then has `theta4 = pi`).
    pub wrist: bool,
    /// The wrist centre is on the base axis `z0`: `q1` is free; ikpath keeps `atan2(Cy, Cx)`.
    pub shoulder: bool,
    /// The elbow is fully stretched or fully folded: elbow-above and elbow-below coincide.
    pub elbow: bool,
}

impl Singularity {
    /// Whether any flag is set.
    pub fn any(&self) -> bool {
        self.wrist || self.shoulder || self.elbow
    }
}

/// One IK solution on a named branch.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct IkSolution {
    /// The branch it lies on.
    pub branch: Branch,
    /// Joint values, radians, each wrapped to `(-pi, pi]`.
    pub q: Joints,
    /// Singularity flags.
    pub singularity: Singularity,
}

/// The IK answer for one pose: one slot per branch, indexed by [`Branch::index`]. A slot is `None`
/// when the pose is out of that branch's reach (it is never removed, so an index always names the
/// same branch). Limits are not applied here: see [`IkSolutions::within_limits`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IkSolutions {
    /// `solutions[b.index()]` is the solution on branch `b`, if the pose is reachable on it.
    pub solutions: [Option<IkSolution>; 8],
}

impl IkSolutions {
    /// The solution on `branch`, if any.
    pub fn get(&self, branch: Branch) -> Option<&IkSolution> {
        self.solutions[branch.index()].as_ref()
    }

    /// The number of branches with a solution (0, 4 or 8 for a robot of the supported class; an
    /// unreachable front arm with a reachable rear arm gives 4).
    pub fn count(&self) -> usize {
        self.solutions.iter().flatten().count()
    }

    /// Per branch: whether it has a solution inside the given limits.
    ///
    /// # Example
    /// ```
    /// use ikpath::{robot::{Robot, LimitSet}, kinematics::{fk, ik}};
    /// let robot = Robot::akb_irv1();
    /// let q = [0.2, 0.3, -0.4, 0.5, 0.6, 0.7];
    /// let sols = ik(&robot, &fk(&robot, &q).unwrap()).unwrap();
    /// assert!(sols.within_limits(&robot, LimitSet::Table1)[0]); // front-above holds q
    /// ```
    pub fn within_limits(&self, robot: &Robot, set: LimitSet) -> [bool; 8] {
        self.solutions
            .map(|s| s.is_some_and(|s| robot.within_limits(&s.q, set)))
    }
}

/// All eight IK branches for the tool pose `pose` (base frame, metres).
///
/// Returns a fixed-size answer whose slot `b.index()` holds branch `b`'s solution, or `None` where the
/// pose is out of reach for that arm configuration. Every returned solution reproduces the pose under
/// [`super::fk`] to within [`tol::FK_POSITION`] and [`tol::FK_ROTATION`], singular poses included.
///
/// # Errors
/// [`crate::Error::NonFinite`] if the pose holds a NaN or infinite number. Unreachability is not an
/// error.
///
/// # Complexity
/// Constant time: four arm solutions, each with one 3x3 rotation product.
///
/// # Example
/// ```
/// use ikpath::{robot::Robot, kinematics::{fk, ik, Branch}};
/// let robot = Robot::akb_irv1();
/// let q = [0.2, 0.3, -0.4, 0.5, 0.6, 0.7];
/// let sols = ik(&robot, &fk(&robot, &q).unwrap()).unwrap();
/// let front_above = sols.get(Branch::from_label("1").unwrap()).unwrap();
/// assert!(front_above.q.iter().zip(q).all(|(a, b)| (a - b).abs() < 1e-9));
/// ```
pub fn ik(robot: &Robot, pose: &Pose) -> Result<IkSolutions> {
    check_finite("pose.position", pose.position.as_slice())?;
    check_finite("pose.rotation", pose.rotation.matrix().as_slice())?;
    Ok(ik_unchecked(robot, pose))
}

/// [`ik`] without the finiteness check, for callers that have validated their poses.
pub(crate) fn ik_unchecked(robot: &Robot, pose: &Pose) -> IkSolutions {
    let dh = robot.dh();
    let geo = robot.geometry();
    let rot = pose.rotation.matrix();
    let z6 = rot.column(2);
    let c: Vector3<f64> = pose.position - dh[5].d * z6;
    let rho = c.x.hypot(c.y);
    let shoulder_singular = rho < tol::SHOULDER_SINGULAR;
    let base_angle = c.y.atan2(c.x);
    let (a1, d1, a2, l) = (dh[0].a, dh[0].d, dh[1].a, geo.forearm);
    let mut out = [None; 8];

    for (shoulder_index, (theta1, r)) in [(base_angle, rho - a1), (base_angle + std::f64::consts::PI, -rho - a1)]
        .into_iter()
        .enumerate()
    {
        let s = c.z - d1;
        let cos_beta_raw = (r * r + s * s - a2 * a2 - l * l) / (2.0 * a2 * l);
        if !cos_beta_raw.is_finite() || cos_beta_raw.abs() > 1.0 + tol::ELBOW_REACH {
            continue;
        }
        let cos_beta = cos_beta_raw.clamp(-1.0, 1.0);
        let beta_abs = cos_beta.acos();
        let elbow_singular = beta_abs.sin() < tol::ELBOW_SINGULAR;
        let reach_angle = s.atan2(r);
        let (s1, c1) = theta1.sin_cos();
        for elbow_index in 0..2 {
            let arm = shoulder_index * 2 + elbow_index;
            let branch = Branch::PAPER[arm];
            let beta = branch.elbow_sign() * beta_abs;
            let (sb, cb) = beta.sin_cos();
            let theta2 = reach_angle - (l * sb).atan2(a2 + l * cb);
            let theta3 = beta + geo.forearm_angle;
            // R03 = R01 * Rz(theta2 + theta3) Rx(pi/2), with R01 = Rz(theta1) Rx(pi/2).
            let (s23, c23) = (theta2 + theta3).sin_cos();
            let r03 = Matrix3::new(
                c1 * c23, s1, c1 * s23,
                s1 * c23, -c1, s1 * s23,
                s23, 0.0, -c23,
            );
            let r36 = r03.transpose() * rot;
            let (r13, r23, r33) = (r36[(0, 2)], r36[(1, 2)], r36[(2, 2)]);
            let s5 = r13.hypot(r23);
            let wrist_singular = s5 < tol::WRIST_SINGULAR;
            let theta4 = if wrist_singular { 0.0 } else { r23.atan2(r13) };
            let theta5 = s5.atan2(r33);
            // theta6 from what is left once joints 4 and 5 are applied: R56 = (R34 R45)^T R36 = Rz(theta6).
            let (s4, c4) = theta4.sin_cos();
            let (s5v, c5v) = theta5.sin_cos();
            // R35 = Rz(t4) Rx(-pi/2) Rz(t5) Rx(pi/2)
            let r35 = Matrix3::new(
                c4 * c5v, -s4, c4 * s5v,
                s4 * c5v, c4, s4 * s5v,
                -s5v, 0.0, c5v,
            );
            let r56 = r35.transpose() * r36;
            let theta6 = r56[(1, 0)].atan2(r56[(0, 0)]);
            let singularity = Singularity {
                wrist: wrist_singular,
                shoulder: shoulder_singular,
                elbow: elbow_singular,
            };
            let theta = [theta1, theta2, theta3, theta4, theta5, theta6];
            let pi = std::f64::consts::PI;
            let flip = [theta1, theta2, theta3, theta4 + pi, -theta5, theta6 + pi];
            let to_q = |t: [f64; 6]| -> Joints {
                let mut q = [0.0; 6];
                for i in 0..6 {
                    q[i] = wrap(t[i] - dh[i].offset);
                }
                q
            };
            out[arm] = Some(IkSolution {
                branch,
                q: to_q(theta),
                singularity,
            });
            out[arm + 4] = Some(IkSolution {
                branch: branch.flipped(),
                q: to_q(flip),
                singularity,
            });
        }
    }
    IkSolutions { solutions: out }
}

/// The joint vector `q` and its copies at `+-2pi` in every joint whose limit range is wider than
/// `2pi`, keeping only combinations inside the limits (SPEC section 3). With [`LimitSet::None`] the
/// joints are continuous and no copies are made (joint travel is then wrap-aware instead). The
/// original comes first; the order is deterministic (joint 1's copies vary slowest, `-2pi` before `+2pi`).
/// The result is empty when `q` itself and all its copies are outside the limits.
///
/// # Complexity
/// At most `3^k` combinations for `k` joints wider than `2pi` (in practice `k <= 2`).
///
/// # Example
/// ```
/// use ikpath::{robot::{Robot, LimitSet, JointLimit, DhRow}, kinematics::expand_copies};
/// let akb = Robot::akb_irv1();
/// // Table 1's widest range is exactly 2pi: no copies.
/// assert_eq!(expand_copies(&akb, LimitSet::Table1, &[0.0; 6]).len(), 1);
/// let mut limits = *akb.limits();
/// limits[5] = JointLimit { min: -2.0 * std::f64::consts::PI, max: 2.0 * std::f64::consts::PI };
/// let wide = Robot::new("wide", "doc", *akb.dh(), limits, None, None).unwrap();
/// assert_eq!(expand_copies(&wide, LimitSet::Table1, &[0.0, 0.0, 0.0, 0.0, 0.0, 1.0]).len(), 2);
/// ```
pub fn expand_copies(robot: &Robot, set: LimitSet, q: &Joints) -> Vec<Joints> {
    let limits = robot.limits_for(set);
    let two_pi = 2.0 * std::f64::consts::PI;
    let mut options: [Vec<f64>; 6] = Default::default();
    for i in 0..6 {
        let l = limits[i];
        let mut v = Vec::with_capacity(3);
        if l.is_unbounded() || l.width() <= two_pi {
            if l.contains(q[i]) {
                v.push(q[i]);
            }
        } else {
            for k in [0.0, -1.0, 1.0, -2.0, 2.0] {
                let c = q[i] + k * two_pi;
                if l.contains(c) {
                    v.push(c);
                }
            }
        }
        if v.is_empty() {
            return Vec::new();
        }
        options[i] = v;
    }
    let mut out = vec![[0.0; 6]];
    for (i, opts) in options.iter().enumerate() {
        let mut next = Vec::with_capacity(out.len() * opts.len());
        for base in &out {
            for &v in opts {
                let mut c = *base;
                c[i] = v;
                next.push(c);
            }
        }
        out = next;
    }
    out
}
