//! The previous IK solver (DH-only, the AKB-IRV1's class), frozen as it was before the solver
//! covered the OPW class: `benches/ik.rs` times it beside the current solver in the same run (the
//! AKB-IRV1 must not get slower) and `tests/presets.rs` checks that the current solver gives the
//! AKB-IRV1 the same joint values under the same labels. Included with `#[path]`; not ikpath's API.
//! It takes the DH rows and the two derived constants the old `Robot` stored.

#![allow(dead_code, clippy::all)]

use ikpath::kinematics::{Branch, IkSolution, IkSolutions, Pose, Singularity};
use ikpath::robot::{wrap, DhRow};
use ikpath::tol;

/// The old solver's view of a robot.
pub struct DhRobot {
    pub dh: [DhRow; 6],
    pub forearm: f64,
    pub forearm_angle: f64,
}

impl DhRobot {
    pub fn new(dh: &[DhRow; 6]) -> DhRobot {
        DhRobot {
            dh: *dh,
            forearm: dh[2].a.hypot(dh[3].d),
            forearm_angle: dh[3].d.atan2(dh[2].a),
        }
    }
}

/// The old `ik`: the pose checks of the public entry point (the same arithmetic as ikpath's
/// `check_pose`; its errors are built out of line there, here they are one fixed error), then
/// [`ik_reference`]. This is what
/// the previous solver's callers paid per pose, so `benches/ik.rs` times it against `ikpath::kinematics::ik`.
pub fn ik_reference_checked(robot: &DhRobot, pose: &Pose) -> ikpath::Result<IkSolutions> {
    let (p, m) = (pose.position.as_slice(), pose.rotation.matrix());
    let r = m.as_slice();
    let mut probe = 0.0;
    for v in [p[0], p[1], p[2], r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8]] {
        probe += v - v;
    }
    if probe != 0.0 {
        return Err(refused());
    }
    let c = [m.column(0), m.column(1), m.column(2)];
    let mut worst = 0.0f64;
    for i in 0..3 {
        for j in i..3 {
            let want = if i == j { 1.0 } else { 0.0 };
            worst = worst.max((c[i].dot(&c[j]) - want).abs());
        }
    }
    let det = m.determinant();
    let orthonormal = worst <= tol::ROTATION_ORTHONORMAL;
    if !orthonormal | (det < 0.0) {
        return Err(refused());
    }
    Ok(ik_reference(robot, pose))
}

#[cold]
#[inline(never)]
fn refused() -> ikpath::Error {
    ikpath::Error::InvalidSetting {
        field: "pose".into(),
        value: String::new(),
        reason: "not finite or not a rotation".into(),
    }
}

/// All eight branches, as the old `ik_unchecked` computed them (AVX2 copy where available).
pub fn ik_reference(robot: &DhRobot, pose: &Pose) -> IkSolutions {
    #[cfg(target_arch = "x86_64")]
    if wide::available() {
        // SAFETY: the CPU has AVX2.
        return unsafe { wide::solve_wide(robot, pose) };
    }
    solve(robot, pose)
}

#[cfg(target_arch = "x86_64")]
mod wide {
    use super::*;

    /// Whether this CPU can run [`solve_wide`] (`is_x86_feature_detected!` caches its CPUID query
    /// in a static, so this is a relaxed load and a bit test).
    #[inline]
    pub fn available() -> bool {
        std::arch::is_x86_feature_detected!("avx2")
    }

    /// [`super::solve`] for CPUs with AVX2.
    ///
    /// # Safety
    /// Only on a CPU where [`available`] is true.
    #[target_feature(enable = "avx2")]
    pub unsafe fn solve_wide(robot: &DhRobot, pose: &Pose) -> IkSolutions {
        solve(robot, pose)
    }
}

/// The body of [`ik_unchecked`], inlined into each of its compiled copies.
#[inline(always)]
fn solve(robot: &DhRobot, pose: &Pose) -> IkSolutions {
    use std::f64::consts::PI;
    let dh = &robot.dh;
    let geo = robot;
    let m = pose.rotation.matrix();
    // columns of R06 (base frame): x6 and the approach axis z6
    let x6 = [m[(0, 0)], m[(1, 0)], m[(2, 0)]];
    let z6 = [m[(0, 2)], m[(1, 2)], m[(2, 2)]];
    let d6 = dh[5].d;
    let (cx, cy, cz) = (
        pose.position.x - d6 * z6[0],
        pose.position.y - d6 * z6[1],
        pose.position.z - d6 * z6[2],
    );
    // sqrt of the sum of squares instead of hypot (3x slower here): an overflow gives inf, which the
    // reach test below rejects; an underflow gives 0, which is the shoulder singularity anyway.
    let rho = (cx * cx + cy * cy).sqrt();
    let shoulder_singular = rho < tol::SHOULDER_SINGULAR;
    let (a1, d1, a2, l) = (dh[0].a, dh[0].d, dh[1].a, geo.forearm);
    // cos / sin of atan2(d4, a3), the angle of the virtual forearm against link 3's x axis
    let (cphi, sphi) = (dh[2].a / l, dh[3].d / l);
    let s = cz - d1;

    // Stage 1: geometry. Pair k holds (y, x) of an output angle: 0 = q1 (front), 1..3 = |beta| per
    // shoulder, then per arm a: 3 + 4a + (0: theta2, 1: theta4, 2: theta5, 3: theta6).
    // Lanes that stay unused (the padding lane, an unreachable shoulder's) hold (1, 1), an ordinary
    // argument, so that they do not send the whole batch through the per-lane fix-up of `atan2_batch`.
    let mut ys = [1.0f64; ANGLES];
    let mut xs = [1.0f64; ANGLES];
    ys[0] = cy;
    xs[0] = cx;
    // (sin, cos) of q1 (front), from the vector itself; at the axis, q1 = atan2(cy, cx) still holds
    // for the values (0 or denormal) that reach it, and the libm sine and cosine of it are exact.
    let (sb1, cb1) = if rho > 1e-150 && rho.is_finite() {
        (cy / rho, cx / rho)
    } else {
        atan2(cy, cx).sin_cos()
    };
    // |z6|: 1 for a rotation, and the length of R36's third column below up to the common scale.
    let zn = (z6[0] * z6[0] + z6[1] * z6[1] + z6[2] * z6[2]).sqrt();
    let mut reach = [false; 2];
    let mut elbow_singular = [false; 2];
    let mut wrist_singular = [false; 4];
    for sh in 0..2 {
        let (r, s1, c1) = if sh == 0 {
            (rho - a1, sb1, cb1)
        } else {
            (-rho - a1, -sb1, -cb1)
        };
        let dist2 = r * r + s * s;
        let cos_beta_raw = (dist2 - a2 * a2 - l * l) / (2.0 * a2 * l);
        if !cos_beta_raw.is_finite() || cos_beta_raw.abs() > 1.0 + tol::ELBOW_REACH {
            continue;
        }
        reach[sh] = true;
        let cos_beta = cos_beta_raw.clamp(-1.0, 1.0);
        let sin_beta_abs = ((1.0 - cos_beta) * (1.0 + cos_beta)).sqrt();
        ys[1 + sh] = sin_beta_abs;
        xs[1 + sh] = cos_beta;
        elbow_singular[sh] = sin_beta_abs < tol::ELBOW_SINGULAR;
        // The parts of R36 = R03^T R06 that depend on the shoulder only: with R03 = Rz(theta1) Rx(pi/2)
        // Rz(theta2 + theta3) Rx(pi/2), its columns are x3 = (c1 c23, s1 c23, s23), y3 = (s1, -c1, 0),
        // z3 = (c1 s23, s1 s23, -c23), so x3.w = c23 (c1 wx + s1 wy) + s23 wz and y3.w = s1 wx - c1 wy.
        let (hx, hz) = (c1 * x6[0] + s1 * x6[1], c1 * z6[0] + s1 * z6[1]);
        let (r21, r23) = (s1 * x6[0] - c1 * x6[1], s1 * z6[0] - c1 * z6[1]);
        // theta2 = atan2(s, r) - atan2(L sin(beta), a2 + L cos(beta)) is the angle of the complex
        // product (r + i s)(X - i Y), whose length |r + i s| |X + i Y| is the same for both elbows.
        let (bx, by_abs) = (a2 + l * cos_beta, l * sin_beta_abs);
        let shoulder_norm = (dist2 * (bx * bx + by_abs * by_abs)).sqrt();
        for el in 0..2 {
            let arm = sh * 2 + el;
            let sign = Branch::PAPER[arm].elbow_sign();
            let (sb, cb) = (sign * sin_beta_abs, cos_beta);
            let by = sign * by_abs;
            let (u, v) = (r * bx + s * by, s * bx - r * by);
            // (u, v) = norm (cos theta2, sin theta2) is not normalised: R03's columns x3, z3 are built
            // from it and y3 is scaled by `norm` too, so every entry of R36 below is `norm` times its
            // value, and every (y, x) pair taken from it has a positive common factor, which atan2
            // ignores. `norm` is bounded by the reach test (|r + i s| |X + i Y| <= (a2 + L)^2); outside
            // a range where the products below (up to norm^3) neither overflow nor underflow, as at the
            // folded elbow of a robot with a2 = L (norm = 0), the pair is normalised first.
            let (u, v, norm) = if shoulder_norm > 1e-50 && shoulder_norm < 1e50 {
                (u, v, shoulder_norm)
            } else {
                let n = (u * u + v * v).sqrt();
                if n > 1e-150 && n.is_finite() {
                    (u / n, v / n, 1.0)
                } else {
                    (1.0, 0.0, 1.0) // theta2 = 0, as atan2(0, 0)
                }
            };
            let k = 3 + 4 * arm;
            ys[k] = v;
            xs[k] = u;
            let (s3, c3) = (sb * cphi + cb * sphi, cb * cphi - sb * sphi);
            // norm times (sin, cos) of theta2 + theta3
            let (s23, c23) = (v * c3 + u * s3, u * c3 - v * s3);
            // R36 = R03^T R06, times norm: its first and third columns.
            let (r11, r21, r31) = (c23 * hx + s23 * x6[2], norm * r21, s23 * hx - c23 * x6[2]);
            let (r13, r23, r33) = (c23 * hz + s23 * z6[2], norm * r23, s23 * hz - c23 * z6[2]);
            let s5_sq = r13 * r13 + r23 * r23;
            let s5 = s5_sq.sqrt(); // norm sin(theta5), as R36 is scaled by norm
            let n5 = norm * zn; // |(s5, r33)|: norm (cos, sin) of theta5 scaled by |z6|
            let singular = s5 < tol::WRIST_SINGULAR * norm;
            wrist_singular[arm] = singular;
            // theta4 = atan2(r23, r13), or 0 when pinned.
            (ys[k + 1], xs[k + 1]) = if singular { (0.0, 1.0) } else { (r23, r13) };
            ys[k + 2] = s5;
            xs[k + 2] = r33;
            // theta6 from what joints 4 and 5 leave: R56 = (R34 R45)^T R36 = Rz(theta6), with
            // R35 = Rz(theta4) Ry(theta5): first column (c4 c5, s4 c5, -s5), second (-s4, c4, 0), so
            // theta6 = atan2(c4 r21 - s4 r11, c5 (c4 r11 + s4 r21) - s5 r31). With (c4, s4) = (r13, r23)
            // / s5 and (c5, s5) = (r33, s5) / n5 (pinned: (1, 0)), both components times s5 n5
            // (pinned: n5) need no division.
            (ys[k + 3], xs[k + 3]) = if singular {
                (n5 * r21, r33 * r11 - s5 * r31)
            } else {
                (
                    n5 * (r13 * r21 - r23 * r11),
                    r33 * (r13 * r11 + r23 * r21) - s5_sq * r31,
                )
            };
        }
    }

    // Stage 2: angles.
    let mut angle = [0.0f64; ANGLES];
    atan2_batch(&ys, &xs, &mut angle);

    // Stage 3: assembly. Per arm nine joint values (its six, then its flip's wrist: q1..q3 are
    // shared), all 36 wrapped in one branch-free pass.
    let mut raw = [0.0f64; 36];
    for arm in 0..4 {
        let sh = arm / 2;
        let k = 3 + 4 * arm;
        let theta1 = if sh == 0 { angle[0] } else { angle[0] + PI };
        let theta3 = Branch::PAPER[arm].elbow_sign() * angle[1 + sh] + geo.forearm_angle;
        let (theta2, theta4, theta5, theta6) = (angle[k], angle[k + 1], angle[k + 2], angle[k + 3]);
        raw[9 * arm..9 * arm + 9].copy_from_slice(&[
            theta1 - dh[0].offset,
            theta2 - dh[1].offset,
            theta3 - dh[2].offset,
            theta4 - dh[3].offset,
            theta5 - dh[4].offset,
            theta6 - dh[5].offset,
            theta4 + PI - dh[3].offset,
            -theta5 - dh[4].offset,
            theta6 + PI - dh[5].offset,
        ]);
    }
    wrap_batch(&mut raw);
    let q = &raw;
    let mut sols = IkSolutions { solutions: [None; 8] };
    for arm in 0..4 {
        let sh = arm / 2;
        if !reach[sh] {
            continue;
        }
        let singularity = Singularity {
            wrist: wrist_singular[arm],
            shoulder: shoulder_singular,
            elbow: elbow_singular[sh],
        };
        let j = &q[9 * arm..9 * arm + 9];
        sols.solutions[arm] = Some(IkSolution {
            branch: Branch::ALL[arm],
            q: [j[0], j[1], j[2], j[3], j[4], j[5]],
            singularity,
        });
        sols.solutions[arm + 4] = Some(IkSolution {
            branch: Branch::ALL[arm + 4],
            q: [j[0], j[1], j[2], j[6], j[7], j[8]],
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

/// Number of angles one IK call computes (19), padded to an even count for two-lane SIMD.
const ANGLES: usize = 20;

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
pub fn atan2(y: f64, x: f64) -> f64 {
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
    // Above 0.66 (as Cephes) reduce to pi/4 + atan((num - den) / (num + den)): no extra division.
    let reduced = num > 0.66 * den;
    let t = if reduced { (num - den) / (num + den) } else { num / den };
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
