//! Analytic inverse kinematics of the OPW class: all eight branches (docs/conventions.md section 3),
//! each with its stable identity, defined by the geometry (see [`Branch`]).
//!
//! The method is the paper's two-stage geometric solution, in OPW model angles
//! ([`crate::robot::OpwParameters`], `m = s q - o`): the wrist centre `C = P - c4 z6` (of the flange
//! pose, after the robot's base and tool frames are taken off) fixes `m1` for the front and the rear
//! shoulder (with the arm plane at `b` from the base axis, `C` is at `ell = sqrt(rho^2 - b^2)` from the
//! plane's line through the axis: `x1 = (ell cx + b cy, ell cy - b cx) / rho^2` in front,
//! `(-ell cx + b cy, -ell cy - b cx) / rho^2` behind) and, through the law of cosines in the arm
//! plane, `m2, m3` (elbow above / below, Table 2); `Rce = R0c^T R06` with `R0c = Rz(m1) Ry(m2 + m3)`
//! then gives `m5 = atan2(sqrt(r13^2 + r23^2), r33)` (Eq. 14), `m4 = atan2(r23, r13)` and `m6` from
//! the remaining rotation, plus the wrist flip `(m4 + pi, -m5, m6 + pi)`. Every `atan2` here takes
//! a pair of entries of `Rce` (or of vectors in the arm plane), so the code computes `Rce` times a
//! positive factor and never normalises (see [`ik_unchecked`]).
//!
//! In the arm plane (axes `x1`, `z0` through joint 2) the wrist centre sits at
//! `r = c2 cos(phi2) + k cos(phi2 + beta)`, `s = c2 sin(phi2) + k sin(phi2 + beta)` where `phi2 = pi/2 -
//! m2` is the upper arm's angle from `x1`, `k = sqrt(a2^2 + c3^2)` the virtual forearm and `beta =
//! -(m3 + atan2(a2, c3))` its bend, so `cos(beta) = (r^2 + s^2 - c2^2 - k^2) / (2 c2 k)` and
//! `phi2 = atan2(s, r) - atan2(k sin(beta), c2 + k cos(beta))`. Joint values are `q = s m + s o`; the
//! noflip slot takes the wrist whose joint-5 bend is positive in the direction `q5` increases (the
//! model's `m5 >= 0` when `s5 = +1`, its flip when `s5 = -1`).

use serde::Serialize;

use super::branch::Branch;
use crate::error::{check_finite, Error, Result};
use crate::pose::Pose;
use crate::robot::{wrap, Joints, LimitSet, Robot};
use crate::tol;

/// Which singularities an IK solution sits at (within the tolerances of [`crate::tol`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct Singularity {
    /// `sin(m5) = 0`: joints 4 and 6 are aligned; ikpath pins the noflip solution's `q4 = 0` and lets
    /// joint 6 carry the rotation (the flip partner then has `q4 = pi`).
    pub wrist: bool,
    /// The wrist centre is on the base axis `z0` (`b = 0`: `q1` is free; ikpath keeps
    /// `atan2(Cy, Cx)`), or on the cylinder `rho = |b|` (`b != 0`: front and rear coincide).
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

    /// Per branch: whether it has a solution inside the given limits, itself or one of its `2pi`
    /// copies ([`expand_copies`] non-empty: a joint range such as `[-190, 45]` deg holds a wrapped
    /// `175` deg as `-185` deg).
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
            .map(|s| s.is_some_and(|s| has_copy_within(robot, set, &s.q)))
    }
}

/// All eight IK branches for the tool pose `pose` (base frame, metres).
///
/// Returns a fixed-size answer whose slot `b.index()` holds branch `b`'s solution, or `None` where the
/// pose is out of reach for that arm configuration. Every returned solution reproduces the pose under
/// [`super::fk`] to within [`tol::FK_POSITION`] and [`tol::FK_ROTATION`], singular poses included.
///
/// # Errors
/// [`crate::Error::NonFinite`] if the pose holds a NaN or infinite number;
/// [`crate::Error::InvalidSetting`] (field `pose.rotation`) if the rotation is not a rotation matrix
/// (`max |R^T R - I| > tol::ROTATION_ORTHONORMAL` or `det R < 0`), which a `Pose` built by hand
/// can hold. Unreachability is not an error.
///
/// # Complexity
/// Constant time: four arm solutions, each with a few dozen multiplications, one square root and
/// four `atan2` (no division; the 20 `atan2` of a pose are evaluated as one batch); the flips are
/// derived from them. About 160 ns per pose for all eight on the bench machine with AVX2
/// (`benches/ik.rs`: AKB-IRV1, Staubli TX40, KUKA KR 6 R700 sixx).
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
    #[cfg(target_arch = "x86_64")]
    if wide::available() {
        // SAFETY: the CPU has AVX2, the feature `ik_wide` is compiled for (checked at run time).
        return unsafe { wide::ik_wide(robot, pose) };
    }
    ik_portable(robot, pose)
}

/// [`ik`] on the portable path, out of line so that the dispatch in [`ik`] stays a few
/// instructions (its stack frame is this function's).
#[inline(never)]
fn ik_portable(robot: &Robot, pose: &Pose) -> Result<IkSolutions> {
    check_pose(pose)?;
    Ok(solve(robot, pose))
}

/// The solver compiled a second time with AVX2 enabled, chosen at run time by [`ik`] and
/// [`ik_unchecked`] (with the pose checks, for [`ik`]): the lane loops (`atan2_batch`, `wrap_batch`) then run four lanes wide instead of
/// SSE2's two (measured on the bench machine: about a sixth less time per pose; an AVX-512 copy was
/// slower than this one, its wider divisions being no faster per lane). The answers are
/// bit-identical to the portable path's: every operation is the same IEEE operation in wider
/// registers, FMA is not enabled, and rustc never contracts `a * b + c` by itself;
/// `wide_matches_portable` checks it.
#[cfg(target_arch = "x86_64")]
mod wide {
    use super::*;

    /// Whether this CPU can run [`solve_wide`] (`is_x86_feature_detected!` caches its CPUID query
    /// in a static, so this is a relaxed load and a bit test).
    #[inline]
    pub(super) fn available() -> bool {
        std::arch::is_x86_feature_detected!("avx2")
    }

    /// [`super::solve`] for CPUs with AVX2.
    ///
    /// # Safety
    /// Only on a CPU where [`available`] is true.
    #[target_feature(enable = "avx2")]
    pub(super) unsafe fn solve_wide(robot: &Robot, pose: &Pose) -> IkSolutions {
        solve(robot, pose)
    }

    /// [`super::ik`] for CPUs with AVX2: the pose checks and the solver in one function.
    ///
    /// # Safety
    /// Only on a CPU where [`available`] is true.
    #[target_feature(enable = "avx2")]
    pub(super) unsafe fn ik_wide(robot: &Robot, pose: &Pose) -> Result<IkSolutions> {
        check_pose(pose)?;
        Ok(solve(robot, pose))
    }
}

/// Refuses a pose with a NaN or infinite number, or whose matrix is not a rotation (found by
/// fuzzing: with entries near `f64::MAX` the products inside the solver overflow and `inf - inf`
/// reached a joint value as NaN; any non-orthonormal matrix also breaks the FK-exactness promise).
///
/// The accepting path is a handful of vector operations and two well-predicted branches; the errors
/// are built out of line, by the same tests that decide them.
#[inline]
fn check_pose(pose: &Pose) -> Result<()> {
    let (p, m) = (pose.position.as_slice(), pose.rotation.matrix());
    let r = m.as_slice();
    // One test for all twelve numbers: `v - v` is 0 for a finite `v` and NaN otherwise (twelve
    // `is_finite` calls compile to scalar integer tests, one branch each).
    let mut probe = 0.0;
    for v in [p[0], p[1], p[2], r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8]] {
        #[allow(clippy::eq_op)] // deliberate: NaN exactly for the non-finite
        {
            probe += v - v;
        }
    }
    if probe != 0.0 {
        name_non_finite(pose)?;
    }
    let c = [m.column(0), m.column(1), m.column(2)];
    let mut worst = 0.0f64;
    for i in 0..3 {
        for j in i..3 {
            let want = if i == j { 1.0 } else { 0.0 };
            worst = worst.max((c[i].dot(&c[j]) - want).abs());
        }
    }
    // `max` drops a NaN from overflowing products, but an entry large enough to overflow one makes
    // its column's squared length infinite, which fails the test anyway.
    let det = m.determinant();
    let orthonormal = worst <= tol::ROTATION_ORTHONORMAL; // false for a NaN
    if !orthonormal | (det < 0.0) {
        return Err(not_a_rotation(m, worst, det));
    }
    Ok(())
}

/// The error for a pose with a non-finite number: the first one, position before rotation.
#[cold]
#[inline(never)]
fn name_non_finite(pose: &Pose) -> Result<()> {
    check_finite("pose.position", pose.position.as_slice())?;
    check_finite("pose.rotation", pose.rotation.matrix().as_slice())
}

/// The error [`check_pose`] returns for a matrix that is not a rotation.
#[cold]
#[inline(never)]
fn not_a_rotation(m: &nalgebra::Matrix3<f64>, worst: f64, det: f64) -> Error {
    Error::invalid_setting(
        "pose.rotation",
        format!("{:?}", m.as_slice()),
        format!(
            "not a rotation matrix (max |R^T R - I| = {worst:e}, det = {det:e}; tolerance {:e})",
            tol::ROTATION_ORTHONORMAL
        ),
    )
}

/// [`ik`] without the finiteness and rotation checks, for callers that have validated their poses.
///
/// Written for speed (availability and path generation call [`ik`] once per pose, millions of
/// times in the experiments), in three stages:
/// 1. *geometry*: every sine and cosine is taken algebraically from the vector whose angle it is
///    (no trigonometric call) and, past `q1` and `beta`, left unnormalised: each arm's `R36` is
///    computed times one positive factor (the length of `theta2`'s vector, which the law of
///    cosines gives without a square root), which no `atan2` of a pair of its entries sees, so the
///    arm needs one square root (for `m5`) and no division. The two shoulders, and then the four
///    arms, are computed side by side as the lanes of small arrays, which the compiler keeps in
///    vector registers. This yields, for all four arms, the `(y, x)` pairs of the 20 output angles
///    (per shoulder `m1` and `|beta|`; per arm `m2`, `m4`, `m5`, `m6`), laid out joint-major (each
///    angle's four arms side by side);
/// 2. *angles*: one batched, branch-free [`atan2`] over the 20 pairs (the compiler vectorises it);
/// 3. *assembly*: the nine joint values of each arm (its six and its flip's wrist `m4 + pi`, `-m5`,
///    `m6 + pi`, with the robot's signs and offsets), four arms per vector operation, all 36 wrapped
///    to `(-pi, pi]` in one branch-free pass.
///
/// Where the CPU has AVX2 it runs a copy of the solver compiled for it (`mod wide`), with the same
/// results.
pub(crate) fn ik_unchecked(robot: &Robot, pose: &Pose) -> IkSolutions {
    #[cfg(target_arch = "x86_64")]
    if wide::available() {
        // SAFETY: the CPU has AVX2, the feature `solve_wide` is compiled for (checked at run time).
        return unsafe { wide::solve_wide(robot, pose) };
    }
    solve(robot, pose)
}

/// The body of [`ik_unchecked`], inlined into each of its compiled copies.
#[inline(always)]
fn solve(robot: &Robot, pose: &Pose) -> IkSolutions {
    use std::f64::consts::PI;
    let model = robot.model();
    let flange;
    let pose = if model.has_frames() {
        flange = model.flange_of(pose);
        &flange
    } else {
        pose
    };
    let p = &model.opw;
    let m = pose.rotation.matrix();
    // columns of the flange rotation (model base frame): x6 and the approach axis z6
    let x6 = [m[(0, 0)], m[(1, 0)], m[(2, 0)]];
    let z6 = [m[(0, 2)], m[(1, 2)], m[(2, 2)]];
    let (cx, cy, cz) = (
        pose.position.x - p.c4 * z6[0],
        pose.position.y - p.c4 * z6[1],
        pose.position.z - p.c4 * z6[2],
    );
    // The arm plane lies at `b` from the base axis, so the wrist centre is at `ell` from the plane's
    // line through the axis: ell^2 = rho^2 - b^2 (sum of squares, not hypot: an overflow gives inf,
    // which the reach test rejects). A small negative ell^2 from rounding is the cylinder itself.
    let rho2 = cx * cx + cy * cy;
    let b = p.b;
    let ell2 = rho2 - b * b;
    let on_plane = ell2 >= -tol::SHOULDER_REACH * (b * b); // false for NaN
                                                           // (b = 0: ell2 = rho2, and the square root comes one subtraction and one select sooner; only a
                                                           // NaN, which `on_plane` refuses, takes a different value)
    let ell = if b == 0.0 {
        rho2.sqrt()
    } else if ell2 > 0.0 {
        ell2.sqrt()
    } else {
        0.0
    };
    let shoulder_singular = ell < tol::SHOULDER_SINGULAR;
    let (a1, h, c2, k) = (p.a1, p.c1, p.c2, model.forearm);
    let (cpsi, spsi) = model.forearm_dir;
    let s = cz - h;

    // Stage 1: geometry. Pair k holds (y, x) of an output model angle, joint-major so that the
    // assembly below works on four arms at once: `M2 + a`, `M4 + a`, `M5 + a`, `M6 + a` per arm `a`,
    // `M1 + sh` (m1) and `BETA + sh` (|beta|) per shoulder. Lanes that stay unused (an unreachable
    // shoulder's) hold (1, 1), an ordinary argument, so that they do not send the whole batch through
    // the per-lane fix-up of `atan2_batch`.
    let mut ys = [1.0f64; ANGLES];
    let mut xs = [1.0f64; ANGLES];
    // (cos, sin) of m1 per shoulder, from the vectors themselves: the front arm's x1 satisfies
    // C = ell x1 + b y1 (horizontally), the rear arm's C = -ell x1 + b y1, so x1 is (ell cx + b cy,
    // ell cy - b cx) / rho^2 and (-ell cx + b cy, -ell cy - b cx) / rho^2. At the base axis (b = 0)
    // m1 = atan2(cy, cx) still holds for the values (0 or denormal) that reach it, and the libm
    // sine and cosine of it are exact.
    let (front, rear) = if b == 0.0 && ell > 1e-150 && ell.is_finite() {
        // the arm plane through the base axis (most arms): x1 = +-(cx, cy) / rho
        (ys[M1], xs[M1], ys[M1 + 1], xs[M1 + 1]) = (cy, cx, -cy, -cx);
        let (c, sn) = (cx / ell, cy / ell);
        ((c, sn), (-c, -sn))
    } else if b != 0.0 && rho2 > 1e-300 && rho2.is_finite() {
        let inv = 1.0 / rho2;
        let (fc, fs) = (ell * cx + b * cy, ell * cy - b * cx);
        let (rc, rs) = (-ell * cx + b * cy, -ell * cy - b * cx);
        (ys[M1], xs[M1], ys[M1 + 1], xs[M1 + 1]) = (fs, fc, rs, rc);
        ((fc * inv, fs * inv), (rc * inv, rs * inv))
    } else {
        (ys[M1], xs[M1], ys[M1 + 1], xs[M1 + 1]) = (cy, cx, -cy, -cx);
        let (sn, cs) = atan2(cy, cx).sin_cos();
        ((cs, sn), (-cs, -sn))
    };
    // |z6|: 1 for a rotation, and the length of Rce's third column below up to the common scale.
    let zn = (z6[0] * z6[0] + z6[1] * z6[1] + z6[2] * z6[2]).sqrt();
    // Both shoulders and all four arms are computed side by side, as lanes of small arrays
    // (`[front, rear]`, and per arm `[front-above, front-below, rear-above, rear-below]`, the arm's
    // shoulder being `arm / 2`), whether they reach or not: the compiler keeps each lane array in
    // one vector register, and the lanes of a shoulder out of reach are reset to (1, 1) when the
    // pairs are written.
    let r_sh = [ell - a1, -ell - a1]; // the wrist centre ahead of joint 2's axis along x1
    let (c1, s1) = ([front.0, rear.0], [front.1, rear.1]);
    let dist2 = r_sh.map(|r| r * r + s * s);
    // divided, as written (a reciprocal's last-bit rounding moves cos(beta) off -1 at the folded
    // elbow of an arm with c2 = k, and beta by 1.5e-8)
    let cos_beta_raw = dist2.map(|d| (d - c2 * c2 - k * k) / (2.0 * c2 * k));
    let reach = cos_beta_raw.map(|c| on_plane & c.is_finite() & (c.abs() <= 1.0 + tol::ELBOW_REACH));
    let cos_beta = cos_beta_raw.map(|c| c.clamp(-1.0, 1.0)); // NaN stays NaN (out of reach)
    let sin_beta_abs = cos_beta.map(|c| ((1.0 - c) * (1.0 + c)).sqrt());
    let elbow_singular = sin_beta_abs.map(|sb| sb < tol::ELBOW_SINGULAR);
    // The parts of Rce = R0c^T R06 that depend on the shoulder only: with R0c = Rz(m1) Ry(g), its
    // columns are x_c = (c1 cg, s1 cg, -sg), y_c = (-s1, c1, 0), z_c = (c1 sg, s1 sg, cg), so
    // x_c.w = cg (c1 wx + s1 wy) - sg wz, z_c.w = sg (c1 wx + s1 wy) + cg wz, y_c.w = c1 wy - s1 wx.
    let per_shoulder = |f: &dyn Fn(usize) -> f64| [f(0), f(1)];
    let hx = per_shoulder(&|sh| c1[sh] * x6[0] + s1[sh] * x6[1]);
    let hz = per_shoulder(&|sh| c1[sh] * z6[0] + s1[sh] * z6[1]);
    let y_x = per_shoulder(&|sh| c1[sh] * x6[1] - s1[sh] * x6[0]);
    let y_z = per_shoulder(&|sh| c1[sh] * z6[1] - s1[sh] * z6[0]);
    // The upper arm's angle from x1, phi2 = atan2(s, r) - atan2(k sin(beta), c2 + k cos(beta)), is the
    // angle of the complex product (r + i s)(X - i Y), whose length |r + i s| |X + i Y| is the same
    // for both elbows. By the law of cosines X^2 + Y^2 = c2^2 + 2 c2 k cos(beta) + k^2 = dist2, so
    // the length is dist2 itself, to a relative error of about eps (c2^2 + k^2) / dist2 (the
    // rounding of cos(beta)), which every entry of Rce but r21 and r23 carries. It is computed
    // directly where that bound is not small (near the fold of an arm with c2 close to k), and
    // where the reach slack clamped cos(beta).
    let bx = cos_beta.map(|cb| c2 + k * cb);
    let by_abs = sin_beta_abs.map(|sb| k * sb);
    let exact_below = tol::ELBOW_NORM_FLOOR * (c2 * c2 + k * k);
    let shoulder_norm = per_shoulder(&|sh| {
        if (cos_beta_raw[sh].abs() <= 1.0) & (dist2[sh] >= exact_below) {
            dist2[sh]
        } else {
            (dist2[sh] * (bx[sh] * bx[sh] + by_abs[sh] * by_abs[sh])).sqrt()
        }
    });

    // Per arm. `spread(v)` gives each arm its shoulder's value.
    let spread = |v: [f64; 2]| [v[0], v[0], v[1], v[1]];
    let per_arm = |f: &dyn Fn(usize) -> f64| [f(0), f(1), f(2), f(3)];
    let sign = per_arm(&|arm| Branch::PAPER[arm].elbow_sign());
    let (r, bx, cb) = (spread(r_sh), spread(bx), spread(cos_beta));
    let sb = per_arm(&|arm| sign[arm] * sin_beta_abs[arm / 2]);
    let by = per_arm(&|arm| sign[arm] * by_abs[arm / 2]);
    let mut u = per_arm(&|arm| r[arm] * bx[arm] + s * by[arm]);
    let mut v = per_arm(&|arm| s * bx[arm] - r[arm] * by[arm]);
    // (u, v) = norm (cos phi2, sin phi2) is not normalised: R0c's columns x_c, z_c are built from it
    // and y_c is scaled by `norm` too, so every entry of Rce below is `norm` times its value, and
    // every (y, x) pair taken from it has a positive common factor, which atan2 ignores. `norm` is
    // bounded by the reach test (|r + i s| |X + i Y| <= (c2 + k)^2); outside a range where the
    // products below (up to norm^3) neither overflow nor underflow, as at the folded elbow of a
    // robot with c2 = k (norm = 0), the pair is normalised first.
    let mut norm = spread(shoulder_norm);
    let in_range = |n: f64| (n > 1e-50) & (n < 1e50);
    if !((in_range(shoulder_norm[0]) | !reach[0]) & (in_range(shoulder_norm[1]) | !reach[1])) {
        for arm in 0..4 {
            if !in_range(norm[arm]) {
                let n = (u[arm] * u[arm] + v[arm] * v[arm]).sqrt();
                (u[arm], v[arm], norm[arm]) = if n > 1e-150 && n.is_finite() {
                    (u[arm] / n, v[arm] / n, 1.0)
                } else {
                    (1.0, 0.0, 1.0) // phi2 = 0, as atan2(0, 0)
                };
            }
        }
    }
    // (cos, sin) of beta + psi3, the forearm's angle past the upper arm's direction
    let c = per_arm(&|arm| cb[arm] * cpsi - sb[arm] * spsi);
    let sn = per_arm(&|arm| sb[arm] * cpsi + cb[arm] * spsi);
    // norm times (sin, cos) of g = m2 + m3 = pi/2 - (phi2 + beta + psi3)
    let sg = per_arm(&|arm| u[arm] * c[arm] - v[arm] * sn[arm]);
    let cg = per_arm(&|arm| v[arm] * c[arm] + u[arm] * sn[arm]);
    // Rce = R0c^T R06, times norm: its first and third columns.
    let (hx, hz, y_x, y_z) = (spread(hx), spread(hz), spread(y_x), spread(y_z));
    let r11 = per_arm(&|arm| cg[arm] * hx[arm] - sg[arm] * x6[2]);
    let r21 = per_arm(&|arm| norm[arm] * y_x[arm]);
    let r31 = per_arm(&|arm| sg[arm] * hx[arm] + cg[arm] * x6[2]);
    let r13 = per_arm(&|arm| cg[arm] * hz[arm] - sg[arm] * z6[2]);
    let r23 = per_arm(&|arm| norm[arm] * y_z[arm]);
    let r33 = per_arm(&|arm| sg[arm] * hz[arm] + cg[arm] * z6[2]);
    let s5_sq = per_arm(&|arm| r13[arm] * r13[arm] + r23[arm] * r23[arm]);
    let s5 = s5_sq.map(f64::sqrt); // norm sin(m5), as Rce is scaled by norm
    let n5 = norm.map(|n| n * zn); // |(s5, r33)|: norm (cos, sin) of m5 scaled by |z6|
    let wrist_singular: [bool; 4] =
        std::array::from_fn(|arm| reach[arm / 2] & (s5[arm] < tol::WRIST_SINGULAR * norm[arm]));
    // m2 = pi/2 - phi2 (measured from the vertical): the pair swapped; m4 = atan2(r23, r13); m5.
    // m6 from what joints 4 and 5 leave: R56 = (R_c4 R_45)^T Rce = Rz(m6), with Rz(m4) Ry(m5):
    // first column (c4 c5, s4 c5, -s5), second (-s4, c4, 0), so
    // m6 = atan2(c4 r21 - s4 r11, c5 (c4 r11 + s4 r21) - s5 r31). With (c4, s4) = (r13, r23) / s5 and
    // (c5, s5) = (r33, s5) / n5, both components times s5 n5 need no division.
    for arm in 0..4 {
        (ys[M2 + arm], xs[M2 + arm]) = (u[arm], v[arm]);
        (ys[M4 + arm], xs[M4 + arm]) = (r23[arm], r13[arm]);
        (ys[M5 + arm], xs[M5 + arm]) = (s5[arm], r33[arm]);
        ys[M6 + arm] = n5[arm] * (r13[arm] * r21[arm] - r23[arm] * r11[arm]);
        xs[M6 + arm] = r33[arm] * (r13[arm] * r11[arm] + r23[arm] * r21[arm]) - s5_sq[arm] * r31[arm];
    }
    if wrist_singular != [false; 4] {
        // m4 pinned where the noflip joint 4 reads 0, (c4, s4) the pin's: m6's components times n5.
        let (c4p, s4p) = model.pin4;
        for arm in (0..4).filter(|&arm| wrist_singular[arm]) {
            (ys[M4 + arm], xs[M4 + arm]) = (s4p, c4p);
            ys[M6 + arm] = n5[arm] * (c4p * r21[arm] - s4p * r11[arm]);
            xs[M6 + arm] = r33[arm] * (c4p * r11[arm] + s4p * r21[arm]) - s5[arm] * r31[arm];
        }
    }
    for sh in 0..2 {
        if reach[sh] {
            (ys[BETA + sh], xs[BETA + sh]) = (sin_beta_abs[sh], cos_beta[sh]);
        } else {
            // an unreachable shoulder's lanes hold (1, 1)
            for at in [M2, M4, M5, M6] {
                (ys[at + 2 * sh], ys[at + 2 * sh + 1]) = (1.0, 1.0);
                (xs[at + 2 * sh], xs[at + 2 * sh + 1]) = (1.0, 1.0);
            }
        }
    }

    // Stage 2: angles.
    let mut angle = [0.0f64; ANGLES];
    atan2_batch(&ys, &xs, &mut angle);

    // Stage 3: assembly. Nine joint values per arm (q1..q3, the noflip wrist, the flip wrist), each
    // `+-angle + add` with the robot's signs, offsets and wrist order folded into the constants
    // (`Model::negate`), joint-major (`raw[4 j + arm]`: each joint's four arms in one vector), all 36
    // wrapped in one branch-free pass.
    let (negate, add) = (&model.negate, &model.add);
    let four = |at: usize| [angle[at], angle[at + 1], angle[at + 2], angle[at + 3]];
    let m1 = [angle[M1], angle[M1], angle[M1 + 1], angle[M1 + 1]];
    let m3: [f64; 4] =
        std::array::from_fn(|arm| -(Branch::PAPER[arm].elbow_sign() * angle[BETA + arm / 2]) - model.psi3);
    let (m4, m5, m6) = (four(M4), four(M5), four(M6));
    let m = [m1, four(M2), m3, m4, m5, m6, m4, m5, m6];
    let mut raw = [0.0f64; 40]; // 36 and four lanes of padding: ten vectors of four, no scalar tail
    for j in 0..9 {
        for arm in 0..4 {
            raw[4 * j + arm] = f64::from_bits(m[j][arm].to_bits() ^ negate[j]) + add[j];
        }
    }
    wrap_batch(&mut raw);
    if wrist_singular != [false; 4] {
        for (arm, _) in wrist_singular.iter().enumerate().filter(|(_, &w)| w) {
            // pinned: exactly 0 and pi, not their images through the model's offset
            (raw[4 * 3 + arm], raw[4 * 6 + arm]) = (0.0, PI);
        }
    }
    let q = |j: usize, arm: usize| raw[4 * j + arm];
    let mut sols = IkSolutions { solutions: [None; 8] };
    for (arm, &wrist) in wrist_singular.iter().enumerate() {
        let sh = arm / 2;
        if !reach[sh] {
            continue;
        }
        let singularity = Singularity {
            wrist,
            shoulder: shoulder_singular,
            elbow: elbow_singular[sh],
        };
        let (n, f) = (
            [q(0, arm), q(1, arm), q(2, arm), q(3, arm), q(4, arm), q(5, arm)],
            [q(0, arm), q(1, arm), q(2, arm), q(6, arm), q(7, arm), q(8, arm)],
        );
        sols.solutions[arm] = Some(IkSolution {
            branch: Branch::ALL[arm],
            q: n,
            singularity,
        });
        sols.solutions[arm + 4] = Some(IkSolution {
            branch: Branch::ALL[arm + 4],
            q: f,
            singularity,
        });
    }
    sols
}

/// [`wrap`] of every lane, in place and branch-free so that it vectorises: on `(-3pi, 3pi]` one
/// period down or up is a select (exactly `wrap`'s own arithmetic there); lanes outside that range,
/// rare as angles from `atan2` minus a joint offset, are left as they are and then redone with
/// `wrap` (in place, because a copy of the input was kept as a memcpy call).
#[inline(always)]
fn wrap_batch<const N: usize>(v: &mut [f64; N]) {
    use std::f64::consts::PI;
    let near = |a: f64| (a > -3.0 * PI) & (a <= 3.0 * PI);
    let mut all_near = true;
    for x in v.iter_mut() {
        let a = *x;
        let (above, below) = (a > -3.0 * PI, a <= 3.0 * PI);
        all_near &= above & below;
        // `a - 0.0` is `a`, signed zeros included, and `a - (-2pi)` is `a + 2pi`.
        let down = if (a > PI) & below { 2.0 * PI } else { 0.0 };
        let up = if (a <= -PI) & above { -2.0 * PI } else { 0.0 };
        *x = (a - down) - up;
    }
    if !all_near {
        for x in v.iter_mut() {
            // the lanes left as they were: the others are now inside (-pi, pi]
            if !near(*x) {
                *x = wrap(*x);
            }
        }
    }
}

/// Number of angles one IK call computes (20: four per arm, then m1 and |beta| of each shoulder).
const ANGLES: usize = 20;
/// Lanes of the angle batch: `M2 + arm` holds arm `arm`'s `m2` (likewise `M4`, `M5`, `M6`),
/// `M1 + shoulder` the shoulder's `m1` and `BETA + shoulder` its `|beta|`.
const M2: usize = 0;
/// See [`M2`].
const M4: usize = 4;
/// See [`M2`].
const M5: usize = 8;
/// See [`M2`].
const M6: usize = 12;
/// See [`M2`].
const M1: usize = 16;
/// See [`M2`].
const BETA: usize = 18;

/// `out[i] = atan2(ys[i], xs[i])` for every lane, branch-free so that it vectorises; lanes with a
/// zero, infinite or NaN argument are redone with `f64::atan2`.
#[inline(always)]
fn atan2_batch(ys: &[f64; ANGLES], xs: &[f64; ANGLES], out: &mut [f64; ANGLES]) {
    // One vectorisable test over all lanes alongside the arithmetic, then the (rare) per-lane fix-up.
    let mut all_ordinary = true;
    for i in 0..ANGLES {
        out[i] = atan2_core(ys[i], xs[i]);
        all_ordinary &= ordinary_by_range(ys[i], xs[i]);
    }
    if !all_ordinary {
        for i in 0..ANGLES {
            if !ordinary(ys[i], xs[i]) {
                out[i] = ys[i].atan2(xs[i]);
            }
        }
    }
}

#[inline(always)]
fn ordinary(y: f64, x: f64) -> bool {
    let (ax, ay) = (x.abs(), y.abs());
    // Non-short-circuit `&`: four compares and no branch, so the lane loop vectorises (with `&&`
    // it compiled to a chain of branches that cost a fifth of the whole IK call).
    (ax > 0.0) & (ay > 0.0) & (ax < f64::INFINITY) & (ay < f64::INFINITY)
}

/// [`ordinary`] as the batch computes it: the smaller of `|x|, |y|` above 0 and the larger below
/// infinity, with the selects [`atan2_core`] makes anyway (a NaN falls through both: `ay > ax` is
/// false, so a NaN `y` is the smaller and a NaN `x` the larger). Written as [`ordinary`]'s four
/// compares, LLVM turned each lane into scalar bit tests on the float's integer image, about a
/// sixth of the whole IK call; this form stays in vector registers.
#[inline(always)]
fn ordinary_by_range(y: f64, x: f64) -> bool {
    let (ax, ay) = (x.abs(), y.abs());
    let swapped = ay > ax;
    let smaller = if swapped { ax } else { ay };
    let larger = if swapped { ay } else { ax };
    (smaller > 0.0) & (larger < f64::INFINITY)
}

/// `atan2(y, x)` in `(-pi, pi]`, a few ulps from the correctly rounded value: the Cephes `atan`
/// rational approximation (relative error below 2e-16 on its reduced range) applied to
/// `min(|x|, |y|) / max(|x|, |y|)`, with the octant fixed from the comparisons and signs.
/// Zero, infinite and NaN arguments go to `f64::atan2`. `fast_atan2_matches_libm` bounds the
/// difference from `f64::atan2`.
#[inline]
pub(crate) fn atan2(y: f64, x: f64) -> f64 {
    if ordinary(y, x) {
        atan2_core(y, x)
    } else {
        y.atan2(x)
    }
}

/// The arithmetic of [`atan2`] for finite, non-zero arguments (other inputs give garbage).
#[inline(always)]
#[allow(clippy::excessive_precision)] // Cephes' published coefficients, kept digit for digit
fn atan2_core(y: f64, x: f64) -> f64 {
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
    const P: [f64; 5] = [
        -8.750_608_600_031_904_122_785e-1,
        -1.615_753_718_733_365_076_637e1,
        -7.500_855_792_314_704_667_340e1,
        -1.228_866_684_490_136_173_410e2,
        -6.485_021_904_942_025_371_773e1,
    ];
    const Q: [f64; 5] = [
        2.485_846_490_142_306_297_962e1,
        1.650_270_098_316_988_542_046e2,
        4.328_810_604_912_902_668_951e2,
        4.853_903_996_359_136_964_868e2,
        1.945_506_571_482_613_964_425e2,
    ];
    const MOREBITS: f64 = 6.123_233_995_736_765_886_130e-17; // pi/2 - f64(pi/2)
    let (ax, ay) = (x.abs(), y.abs());
    let swapped = ay > ax;
    let num = if swapped { ax } else { ay };
    let den = if swapped { ay } else { ax };
    // Above 0.66 (as Cephes) reduce to pi/4 + atan((num - den) / (num + den)): no extra division
    // (the operands are selected, then divided once: selecting between two quotients had the
    // vectorised batch compute both).
    let reduced = num > 0.66 * den;
    let (n, d) = if reduced { (num - den, num + den) } else { (num, den) };
    let t = n / d;
    let z = t * t;
    let p = (((P[0] * z + P[1]) * z + P[2]) * z + P[3]) * z + P[4];
    let q = ((((z + Q[0]) * z + Q[1]) * z + Q[2]) * z + Q[3]) * z + Q[4];
    let w = t * z * p / q;
    let a = if reduced {
        FRAC_PI_4 + (t + (w + 0.5 * MOREBITS))
    } else {
        t + w
    };
    let a = if swapped { (FRAC_PI_2 - a) + MOREBITS } else { a };
    let a = if x < 0.0 { (PI - a) + 2.0 * MOREBITS } else { a };
    if y < 0.0 {
        -a
    } else {
        a
    }
}

/// Whether `expand_copies(robot, set, q)` is non-empty, without building the copies: every joint
/// has a copy `q_i + 2 pi k` inside its limit ([`JointLimit::contains_copy`](crate::robot::JointLimit::contains_copy)). Constant time, no
/// allocation (this is the per-branch check of [`IkSolutions::within_limits`]).
fn has_copy_within(robot: &Robot, set: LimitSet, q: &Joints) -> bool {
    let limits = robot.limits_for(set);
    (0..6).all(|i| limits[i].contains_copy(q[i]))
}

/// The joint vector `q` and its copies at whole turns (`+-2pi`, `+-4pi`, ...) in every joint whose
/// limit range is wider than `2pi`, keeping only combinations inside the limits
/// (docs/conventions.md section 3). A joint whose range is at most `2pi` wide gets the one copy
/// inside it, which is `q` itself unless the range reaches outside `(-pi, pi]` (KUKA's A2 range
/// `[-190, 45]` degrees holds a wrapped `175` degrees as `-185`; limits of `[190, 350]` degrees hold
/// `q = -90` degrees as 270). With [`LimitSet::None`] the
/// joints are continuous and no copies are made (joint travel is then wrap-aware instead). The
/// original comes first; the order is deterministic (joint 1's copies vary slowest, `-2pi` before `+2pi`).
/// The result is empty when `q` itself and all its copies are outside the limits.
///
/// # Complexity
/// The product over the joints of the copies inside each joint's limits, at most
/// [`crate::tol::MAX_CANDIDATES_PER_POINT`] / 8 for a robot that loaded (see
/// [`crate::robot::check_ranges`]).
///
/// # Example
/// ```
/// use ikpath::{robot::{Robot, LimitSet, JointLimit, DhRow}, kinematics::expand_copies};
/// let akb = Robot::akb_irv1();
/// // Table 1's widest range is exactly 2pi: no copies.
/// assert_eq!(expand_copies(&akb, LimitSet::Table1, &[0.0; 6]).len(), 1);
/// let mut limits = *akb.limits();
/// limits[5] = JointLimit { min: -2.0 * std::f64::consts::PI, max: 2.0 * std::f64::consts::PI };
/// let wide = Robot::new("wide", "doc", *akb.dh().unwrap(), limits, Default::default()).unwrap();
/// assert_eq!(expand_copies(&wide, LimitSet::Table1, &[0.0, 0.0, 0.0, 0.0, 0.0, 1.0]).len(), 2);
/// // KUKA KR 6 R700 sixx: A2 in [-190, 45] deg; a wrapped 175 deg is reachable as -185 deg
/// let kr6 = Robot::preset("kuka-kr6-r700-sixx").unwrap();
/// let q = [0.0, 175f64.to_radians(), 0.0, 0.0, 0.0, 0.0];
/// let c = expand_copies(&kr6, LimitSet::Table1, &q);
/// assert_eq!(c.len(), 1);
/// assert!((c[0][1] - (-185f64).to_radians()).abs() < 1e-12);
/// ```
pub fn expand_copies(robot: &Robot, set: LimitSet, q: &Joints) -> Vec<Joints> {
    let limits = robot.limits_for(set);
    let mut options: [Vec<f64>; 6] = Default::default();
    for i in 0..6 {
        // Each joint's copies inside its limits ([`JointLimit::copies`](crate::robot::JointLimit::copies)); `Robot::new` refuses
        // copies beyond `tol::MAX_CANDIDATES_PER_POINT`, so there are few.
        let v: Vec<f64> = limits[i].copies(q[i]).collect();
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

#[cfg(test)]
mod tests {
    use super::{atan2, expand_copies, has_copy_within, wrap_batch, IkSolutions, Pose, Robot};
    use crate::robot::{wrap, JointLimit, LimitSet};

    /// The allocation-free check agrees with building the copies, on limits narrower than, equal
    /// to and wider than a turn, on both sides of `(-pi, pi]`, at values on and near the bounds.
    #[test]
    fn has_copy_within_matches_expand_copies() {
        use std::f64::consts::PI;
        let akb = Robot::akb_irv1();
        let ranges = [
            (-PI, PI),
            (-2.0 * PI, 2.0 * PI),
            (190f64.to_radians(), 350f64.to_radians()),
            (-0.3, 0.2),
            (-7.0, 9.5),
        ];
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for &(min, max) in &ranges {
            let mut limits = *akb.limits();
            limits[5] = JointLimit { min, max };
            limits[0] = JointLimit { min, max };
            let robot = Robot::new("wide", "test", *akb.dh().unwrap(), limits, Default::default()).unwrap();
            for case in 0..2000 {
                let mut q = [0.0; 6];
                for v in &mut q {
                    *v = (next() * 2.0 - 1.0) * 4.0 * PI;
                }
                if case % 4 == 0 {
                    q[5] = if case % 8 == 0 { min } else { max };
                }
                for set in [LimitSet::None, LimitSet::Table1, LimitSet::Survey] {
                    assert_eq!(
                        has_copy_within(&robot, set, &q),
                        !expand_copies(&robot, set, &q).is_empty(),
                        "{set:?} {q:?} in [{min}, {max}]"
                    );
                }
            }
        }
    }

    /// The AVX2 copy of the solver gives the portable copy's answers bit for bit, on FK images of
    /// random joints (also at each singularity), on random poses that may be out of reach, for
    /// robots with joint offsets (the wrap fall-back), with `c2 = k` (the degenerate upper-arm
    /// angle), with a lateral offset `b`, with sign corrections and with base and tool frames.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn wide_matches_portable() {
        use crate::kinematics::fk;
        use crate::robot::DhRow;
        use std::f64::consts::PI;
        if !super::wide::available() {
            eprintln!("no AVX2 on this CPU: only the portable path runs here");
            return;
        }
        let akb = Robot::akb_irv1();
        let with = |edit: &dyn Fn(&mut [DhRow; 6])| {
            let mut dh = *akb.dh().unwrap();
            edit(&mut dh);
            Robot::new("test", "test", dh, *akb.limits(), Default::default()).unwrap()
        };
        let offsets = [3.0, -2.5, 1.0, 6.2, -6.2, 2.9]; // within the +-2pi robot::check_ranges allows
        let robots = [
            akb.clone(),
            with(&|dh| dh.iter_mut().zip(offsets).for_each(|(r, o)| r.offset = o)),
            with(&|dh| dh[1].a = dh[2].a.hypot(dh[3].d)),
            Robot::preset("staubli-tx40").unwrap(),
            Robot::preset("fanuc-m20ia").unwrap(),
            Robot::preset("kuka-kr6-r700-sixx").unwrap(),
            akb.clone()
                .with_frames(
                    Some(Pose::from_xyz_rpy([0.3, -0.2, 0.1], [0.1, -0.2, 0.7]).unwrap()),
                    Some(Pose::from_xyz_rpy([0.01, 0.02, 0.15], [0.3, 0.4, -0.5]).unwrap()),
                )
                .unwrap(),
        ];
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut unit = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let bits = |s: &IkSolutions| {
            s.solutions
                .map(|o| o.map(|s| (s.branch, s.q.map(f64::to_bits), s.singularity)))
        };
        let mut compared = 0;
        for robot in &robots {
            let p = *robot.opw();
            // beta = 0: m3 = -psi3
            let stretched = crate::robot::joint_from_model(&p, 2, -p.a2.atan2(p.c3));
            for i in 0..30_000 {
                let mut q: [f64; 6] = std::array::from_fn(|_| (2.0 * unit() - 1.0) * PI);
                match i % 6 {
                    1 => q[4] = 0.0,
                    2 => q[4] = 1e-11 * (2.0 * unit() - 1.0),
                    3 => q[2] = stretched + PI * (i % 2) as f64,
                    _ => {}
                }
                let pose = if i % 6 == 5 {
                    let xyz = [1.6 * unit() - 0.8, 1.6 * unit() - 0.8, 1.2 * unit() - 0.1];
                    Pose::from_xyz_rpy(xyz, [2.0 * PI * unit(), PI * unit(), 2.0 * PI * unit()]).unwrap()
                } else if i % 6 == 4 {
                    // the wrist centre on the base axis (b = 0) or the cylinder rho = |b|, in the
                    // model frame
                    let f = robot.model().flange_of(&fk(robot, &q).unwrap());
                    let z6 = f.rotation.matrix().column(2).into_owned();
                    let c = nalgebra::Vector3::new(0.0, p.b, 0.3 + 0.6 * unit());
                    robot.model().tool_of(&Pose {
                        position: c + p.c4 * z6,
                        ..f
                    })
                } else {
                    fk(robot, &q).unwrap()
                };
                let portable = super::solve(robot, &pose);
                // SAFETY: `available` said the CPU has AVX2.
                let wide = unsafe { super::wide::solve_wide(robot, &pose) };
                assert_eq!(bits(&portable), bits(&wide), "{pose:?}");
                compared += portable.count();
            }
        }
        assert!(compared > 500_000, "{compared} solutions compared");
    }

    /// The batched wrap equals `wrap` bit for bit, at the period boundaries, the ends of its
    /// select range, signed zeros and special values, and on a spread of magnitudes.
    #[test]
    fn wrap_batch_matches_wrap() {
        use std::f64::consts::PI;
        let mut v = vec![
            0.0,
            -0.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MAX,
            f64::MIN,
            5e-324,
            -5e-324,
        ];
        for c in [PI, -PI, 3.0 * PI, -3.0 * PI, 5.0 * PI, -5.0 * PI, 2.0 * PI, -2.0 * PI] {
            for k in -3i64..=3 {
                v.push(f64::from_bits((c.to_bits() as i64 + k) as u64));
            }
        }
        let mut state = 0x2545_f491_4f6c_dd1du64;
        for _ in 0..100_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let unit = (state >> 11) as f64 / (1u64 << 53) as f64;
            v.push((2.0 * unit - 1.0) * 10f64.powi((state % 7) as i32 - 1));
        }
        for chunk in v.chunks(36) {
            let mut lanes = [1.0f64; 36];
            lanes[..chunk.len()].copy_from_slice(chunk);
            let want = lanes.map(wrap);
            wrap_batch(&mut lanes);
            for (got, want) in lanes.iter().zip(want) {
                assert!(
                    got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()),
                    "{got:e} vs {want:e}"
                );
            }
        }
    }

    /// The fast atan2 against libm on a wide spread of arguments, signs and magnitudes, including
    /// the reduction boundaries and the special values that fall back to libm.
    #[test]
    fn fast_atan2_matches_libm() {
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut worst = 0.0f64;
        for _ in 0..2_000_000 {
            let a = (next() >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
            let b = (next() >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
            let e = ((next() % 40) as i32 - 20) as f64;
            let (y, x) = (a * 10f64.powf(e / 4.0), b);
            let (f, g) = (atan2(y, x), y.atan2(x));
            worst = worst.max((f - g).abs() / g.abs().max(1e-300));
            assert!(
                (f - g).abs() <= 4.0 * f64::EPSILON * g.abs().max(f64::MIN_POSITIVE),
                "atan2({y:e}, {x:e}) = {f:e} vs {g:e}"
            );
        }
        assert!(worst < 4.0 * f64::EPSILON, "worst relative difference {worst:e}");
        let t = (std::f64::consts::PI / 8.0).tan();
        for (y, x) in [
            (0.0, 1.0),
            (0.0, -1.0),
            (-0.0, -1.0),
            (1.0, 0.0),
            (-1.0, 0.0),
            (0.0, 0.0),
            (0.66, 1.0),
            (t, 1.0),
            (1.0, 1.0),
            (-1.0, -1.0),
            (f64::INFINITY, 1.0),
            (1.0, f64::NEG_INFINITY),
            (f64::NAN, 1.0),
            (5e-324, 1.0),
            (1.0, 5e-324),
            (f64::MAX, f64::MIN_POSITIVE),
        ] {
            let (f, g) = (atan2(y, x), y.atan2(x));
            assert!(
                f == g || (f - g).abs() <= 4.0 * f64::EPSILON * g.abs() || (f.is_nan() && g.is_nan()),
                "atan2({y:e}, {x:e}) = {f:e} vs {g:e}"
            );
        }
    }
}
