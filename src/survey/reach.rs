//! Reach bounds used to cull grid points that no branch can reach, before any IK is solved.
//!
//! Joint 2's axis passes through a point `A` of the circle of radius `|a1|` at height `d1` around
//! `z0`. The wrist centre `C` lies at distance `|AC|` in `[|a2 - L|, a2 + L]` from the `A` of its
//! shoulder (`L = sqrt(a3^2 + d4^2)`, the virtual forearm), and the tool point `E` lies `d6` beyond
//! `C`. Hence:
//! - for a fixed orientation (position survey) `C` is known and the test is the exact annulus: the
//!   front arm needs `|(rho - a1, z - d1)|` and the rear arm `|(rho + a1, z - d1)|` inside
//!   `[|a2 - L|, a2 + L]` (`rho` the distance of `C` from `z0`);
//! - over all orientations (full survey) `E` farther than `a2 + L + d6` from the circle is out of
//!   reach whatever the orientation.
//!
//! Both tests keep a margin of [`tol::SURVEY_CULL_MARGIN`] on the safe side, so a point IK would
//! accept (with its own slack [`tol::ELBOW_REACH`]) is never culled.

use crate::robot::Robot;
use crate::tol;

/// The arm's reach numbers, metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReachBound {
    /// `a1`, signed.
    pub a1: f64,
    /// `d1`: height of the joint-2 circle.
    pub d1: f64,
    /// `|a2 - L|`: the closest `C` can come to `A`.
    pub inner: f64,
    /// `a2 + L`: the farthest `C` can be from `A`.
    pub outer: f64,
    /// `d6`: distance from `C` to `E`.
    pub d6: f64,
}

impl ReachBound {
    /// The bound of a robot.
    ///
    /// # Example
    /// ```
    /// let b = ikpath::survey::ReachBound::of(&ikpath::Robot::akb_irv1());
    /// assert!((b.outer - (0.3 + 0.11136f64.hypot(0.3))).abs() < 1e-15);
    /// ```
    pub fn of(robot: &Robot) -> ReachBound {
        let dh = robot.dh();
        let l = dh[2].a.hypot(dh[3].d);
        ReachBound {
            a1: dh[0].a,
            d1: dh[0].d,
            inner: (dh[1].a.abs() - l).abs(),
            outer: dh[1].a.abs() + l,
            d6: dh[5].d.abs(),
        }
    }
}

/// Whether the wrist centre `c` (metres, base frame) is out of reach of both shoulders (exact annulus
/// test with a safe margin): a grid point of the position survey whose `C` this rejects has no IK
/// solution on any branch.
///
/// # Example
/// ```
/// let b = ikpath::survey::ReachBound::of(&ikpath::Robot::akb_irv1());
/// assert!(ikpath::survey::position_cull(&b, [2.0, 0.0, 0.4]));
/// assert!(!ikpath::survey::position_cull(&b, [0.5, 0.0, 0.4]));
/// ```
pub fn position_cull(b: &ReachBound, c: [f64; 3]) -> bool {
    let rho = c[0].hypot(c[1]);
    let s = c[2] - b.d1;
    let m = tol::SURVEY_CULL_MARGIN;
    let ok = |r: f64| {
        let d = r.hypot(s);
        d >= b.inner - m && d <= b.outer + m
    };
    !ok(rho - b.a1) && !ok(rho + b.a1)
}

/// Whether the tool point `e` (metres, base frame) is farther than `a2 + L + d6` (plus a safe margin)
/// from the circle of joint-2 axes: then no orientation has an IK solution on any branch.
///
/// # Example
/// ```
/// let b = ikpath::survey::ReachBound::of(&ikpath::Robot::akb_irv1());
/// assert!(ikpath::survey::full_cull(&b, [1.2, 1.2, 1.2]));
/// assert!(!ikpath::survey::full_cull(&b, [0.5, 0.0, 0.4]));
/// ```
pub fn full_cull(b: &ReachBound, e: [f64; 3]) -> bool {
    let rho = e[0].hypot(e[1]);
    let d = (rho - b.a1.abs()).hypot(e[2] - b.d1);
    d > b.outer + b.d6 + tol::SURVEY_CULL_MARGIN
}

/// The branch bits (all limit sets, in the layout of [`super::PointBits`]) of the shoulders that reach the wrist
/// centre for *every* orientation when the tool point is `e`: `FRONT` bits when
/// `|(rho_E - a1, z_E - d1)|` lies in `[inner + d6, outer - d6]` with a safe margin, `REAR` bits
/// likewise with `rho_E + a1`. The map `C -> (rho, z)` is 1-Lipschitz and `|C - E| = d6`, so the arm
/// distance of `C` is within `d6` of that of `E`: such an arm's law of cosines always holds. The
/// full survey uses it to skip the per-orientation test of no-limit bits; limits still need IK.
///
/// # Example
/// ```
/// let b = ikpath::survey::ReachBound::of(&ikpath::Robot::akb_irv1());
/// assert_ne!(ikpath::survey::full_safe(&b, [0.5, 0.0, 0.4]), 0);
/// assert_eq!(ikpath::survey::full_safe(&b, [1.0, 0.0, 0.4]), 0);
/// ```
pub fn full_safe(b: &ReachBound, e: [f64; 3]) -> u32 {
    let rho = e[0].hypot(e[1]);
    let s = e[2] - b.d1;
    let m = tol::SURVEY_CULL_MARGIN;
    let safe = |r: f64| {
        let d = r.hypot(s);
        d - b.d6 >= b.inner + m && d + b.d6 <= b.outer - m
    };
    let front = if safe(rho - b.a1) { 0x33 * 0x010101 } else { 0 };
    let rear = if safe(rho + b.a1) { 0xcc * 0x010101 } else { 0 };
    front | rear
}
