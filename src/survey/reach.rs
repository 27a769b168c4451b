//! Reach bounds used to cull grid points that no branch can reach, before any IK is solved.
//!
//! In the OPW model's base frame, joint 2's axis passes through a point `A` of the circle of radius
//! `sqrt(a1^2 + b^2)` at height `c1` around `z0`. The wrist centre `C` lies at distance `|AC|` in
//! `[|c2 - k|, c2 + k]` from the `A` of its shoulder (`k = sqrt(a2^2 + c3^2)`, the virtual forearm),
//! in the arm plane at `b` from the base axis, and the tool point `E` lies at the fixed distance
//! `w` from `C` (`w = c4` for a robot whose tool frame is the flange). Hence:
//! - for a fixed orientation (position survey) `C` is known and the test is the exact annulus: with
//!   `ell = sqrt(rho^2 - b^2)` (`rho` the distance of `C` from `z0`), the front arm needs
//!   `|(ell - a1, z - c1)|` and the rear arm `|(ell + a1, z - c1)|` inside `[|c2 - k|, c2 + k]`, and
//!   no arm reaches `C` with `rho < |b|`;
//! - over all orientations (full survey) `E` farther than `c2 + k + w` from the circle is out of
//!   reach whatever the orientation.
//!
//! Both tests keep a margin of [`tol::SURVEY_CULL_MARGIN`] on the safe side, so a point IK would
//! accept (with its own slacks [`tol::ELBOW_REACH`], [`tol::SHOULDER_REACH`]) is never culled.

use nalgebra::Vector3;

use crate::robot::Robot;
use crate::tol;

/// The arm's reach numbers, metres, in the OPW model's base frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReachBound {
    /// `a1`, signed.
    pub a1: f64,
    /// `b`, the arm plane's lateral offset, signed.
    pub b: f64,
    /// `c1`: height of the joint-2 circle.
    pub c1: f64,
    /// `|c2 - k|`: the closest `C` can come to `A`.
    pub inner: f64,
    /// `c2 + k`: the farthest `C` can be from `A`.
    pub outer: f64,
    /// Distance from `C` to the tool point `E` (`c4` when the tool frame is the flange).
    pub wrist: f64,
}

impl ReachBound {
    /// The bound of a robot.
    pub fn of(robot: &Robot) -> ReachBound {
        let p = robot.opw();
        let k = p.a2.hypot(p.c3);
        let wrist = match robot.tool_frame() {
            // C = E - R_flange (p_t + c4 z) with p_t the tool origin in the flange frame
            Some(t) => (t.position + Vector3::new(0.0, 0.0, p.c4)).norm(),
            None => p.c4.abs(),
        };
        ReachBound {
            a1: p.a1,
            b: p.b,
            c1: p.c1,
            inner: (p.c2 - k).abs(),
            outer: p.c2 + k,
            wrist,
        }
    }
}

/// Whether the wrist centre `c` (metres, OPW model base frame) is out of reach of both shoulders
/// (exact annulus test with a safe margin): a grid point of the position survey whose `C` this
/// rejects has no IK solution on any branch.
pub fn position_cull(b: &ReachBound, c: [f64; 3]) -> bool {
    let m = tol::SURVEY_CULL_MARGIN;
    let rho2 = c[0] * c[0] + c[1] * c[1];
    if rho2 - b.b * b.b < -tol::SHOULDER_REACH * (b.b * b.b) && rho2.sqrt() + m < b.b.abs() {
        return true; // inside the cylinder the arm plane cannot reach
    }
    let ell = (rho2 - b.b * b.b).max(0.0).sqrt();
    let s = c[2] - b.c1;
    let ok = |r: f64| {
        let d = r.hypot(s);
        d >= b.inner - m && d <= b.outer + m
    };
    !ok(ell - b.a1) && !ok(ell + b.a1)
}

/// Whether the tool point `e` (metres, OPW model base frame) is farther than `c2 + k + w` (plus a
/// safe margin) from the circle of joint-2 points: then no orientation has an IK solution on any
/// branch.
pub fn full_cull(b: &ReachBound, e: [f64; 3]) -> bool {
    let rho = e[0].hypot(e[1]);
    let d = (rho - b.a1.hypot(b.b)).hypot(e[2] - b.c1);
    d > b.outer + b.wrist + tol::SURVEY_CULL_MARGIN
}

/// The branch bits (all limit sets, in the layout of [`super::PointBits`]) of the shoulders that
/// reach the wrist centre for *every* orientation when the tool point is `e` (model base frame):
/// `FRONT` bits when `|(rho_E - a1, z_E - c1)|` lies in `[inner + w, outer - w]` with a safe margin,
/// `REAR` bits likewise with `rho_E + a1`. The map `C -> (rho, z)` is 1-Lipschitz and `|C - E| = w`,
/// so the arm distance of `C` is within `w` of that of `E`: such an arm's law of cosines always
/// holds. For an arm plane off the base axis (`b != 0`) the map `C -> sqrt(rho^2 - b^2)` is not
/// Lipschitz near the cylinder, and no bits are proven. The full survey uses it to skip the
/// per-orientation test of no-limit bits; limits still need IK.
pub fn full_safe(b: &ReachBound, e: [f64; 3]) -> u32 {
    if b.b != 0.0 {
        return 0;
    }
    let rho = e[0].hypot(e[1]);
    let s = e[2] - b.c1;
    let m = tol::SURVEY_CULL_MARGIN;
    let safe = |r: f64| {
        let d = r.hypot(s);
        d - b.wrist >= b.inner + m && d + b.wrist <= b.outer - m
    };
    let front = if safe(rho - b.a1) { 0x33 * 0x010101 } else { 0 };
    let rear = if safe(rho + b.a1) { 0xcc * 0x010101 } else { 0 };
    front | rear
}

#[cfg(test)]
mod doc_examples {
    #[allow(unused_imports)]
    use super::*;

    #[test]
    fn of_44() {
        let b = super::ReachBound::of(&crate::robot::Robot::akb_irv1());
        assert!((b.outer - (0.3 + 0.11136f64.hypot(0.3))).abs() < 1e-15);
    }
    #[test]
    fn position_cull_72() {
        let b = super::ReachBound::of(&crate::robot::Robot::akb_irv1());
        assert!(super::position_cull(&b, [2.0, 0.0, 0.4]));
        assert!(!super::position_cull(&b, [0.5, 0.0, 0.4]));
    }
    #[test]
    fn full_cull_97() {
        let b = super::ReachBound::of(&crate::robot::Robot::akb_irv1());
        assert!(super::full_cull(&b, [1.2, 1.2, 1.2]));
        assert!(!super::full_cull(&b, [0.5, 0.0, 0.4]));
    }
    #[test]
    fn full_safe_118() {
        let b = super::ReachBound::of(&crate::robot::Robot::akb_irv1());
        assert_ne!(super::full_safe(&b, [0.5, 0.0, 0.4]), 0);
        assert_eq!(super::full_safe(&b, [1.0, 0.0, 0.4]), 0);
    }
}
