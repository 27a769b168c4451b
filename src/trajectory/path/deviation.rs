//! The Cartesian path between two consecutive poses, and a pose's deviation from it.
//!
//! Between poses `a` and `b` the tool point moves on the straight segment `p_a -> p_b` and the tool
//! orientation on the shortest rotation from `R_a` to `R_b` (slerp). The deviation of a pose `x`
//! from that piece is the pair (distance of `x`'s tool point to the segment, smallest rotation angle
//! between `R_x` and any orientation on the slerp arc), each minimised on its own: it measures how
//! far the tool is from the path as a set of positions and a set of orientations, independently of
//! timing.

use nalgebra::{Rotation3, UnitQuaternion, Vector3, Vector4};

use crate::kinematics::Pose;

/// The pose at fraction `lambda` in `[0, 1]` of the way from `a` to `b`: position linear, orientation
/// slerp along the shorter arc.
///
/// # Example
/// ```
/// use ikpath::kinematics::Pose;
/// use ikpath::trajectory::interpolate_pose;
/// let a = Pose::from_xyz_rpy([0.5, 0.0, 0.5], [0.0, 0.0, 0.0]).unwrap();
/// let b = Pose::from_xyz_rpy([0.5, 0.2, 0.5], [0.0, 0.0, 0.4]).unwrap();
/// let m = interpolate_pose(&a, &b, 0.5);
/// assert!((m.position.y - 0.1).abs() < 1e-15);
/// assert!((m.rpy()[2] - 0.2).abs() < 1e-12);
/// ```
pub fn interpolate_pose(a: &Pose, b: &Pose, lambda: f64) -> Pose {
    let position = a.position + (b.position - a.position) * lambda;
    let (qa, mut qb) = (quat(&a.rotation), quat(&b.rotation));
    if qa.dot(&qb) < 0.0 {
        qb = -qb;
    }
    let c = qa.dot(&qb).min(1.0);
    let e = qb - qa * c;
    let ne = e.norm();
    let q = if ne < 1e-300 {
        qa
    } else {
        let theta = ne.atan2(c);
        let (sn, cs) = (lambda * theta).sin_cos();
        qa * cs + e * (sn / ne)
    };
    Pose {
        position,
        rotation: UnitQuaternion::from_quaternion(nalgebra::Quaternion::from(q)).to_rotation_matrix(),
    }
}

/// Deviation of pose `x` from the Cartesian path piece between `a` and `b`: (distance of the tool
/// point from the segment `p_a p_b`, metres; smallest angle between `R_x` and the slerp arc from
/// `R_a` to `R_b`, radians).
///
/// # Complexity
/// Constant time (closed forms: the projection on the segment, and the nearest point of the arc,
/// which is a great-circle arc of unit quaternions).
///
/// # Example
/// ```
/// use ikpath::kinematics::Pose;
/// use ikpath::trajectory::segment_deviation;
/// let a = Pose::from_xyz_rpy([0.5, 0.0, 0.5], [0.0, 0.0, 0.0]).unwrap();
/// let b = Pose::from_xyz_rpy([0.5, 0.2, 0.5], [0.0, 0.0, 0.4]).unwrap();
/// let x = Pose::from_xyz_rpy([0.501, 0.1, 0.5], [0.0, 0.003, 0.3]).unwrap();
/// let (dp, dr) = segment_deviation(&a, &b, &x);
/// assert!((dp - 0.001).abs() < 1e-12);
/// assert!((dr - 0.003).abs() < 1e-6);
/// ```
pub fn segment_deviation(a: &Pose, b: &Pose, x: &Pose) -> (f64, f64) {
    (
        point_segment_distance(&a.position, &b.position, &x.position),
        arc_angle(a, b, x),
    )
}

fn point_segment_distance(a: &Vector3<f64>, b: &Vector3<f64>, x: &Vector3<f64>) -> f64 {
    let d = b - a;
    let len2 = d.norm_squared();
    let lambda = if len2 > 0.0 {
        ((x - a).dot(&d) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (x - (a + d * lambda)).norm()
}

fn quat(r: &Rotation3<f64>) -> Vector4<f64> {
    UnitQuaternion::from_rotation_matrix(r).into_inner().coords
}

/// Rotation angle `2 atan2(|x - d p|, |d|)` between unit quaternions `x` and `p`, `d = <x, p>`:
/// accurate near 0, where `2 acos(|d|)` loses half the digits.
fn angle_between(x: &Vector4<f64>, p: &Vector4<f64>) -> f64 {
    let d = x.dot(p);
    2.0 * (x - p * d).norm().atan2(d.abs())
}

fn arc_angle(a: &Pose, b: &Pose, x: &Pose) -> f64 {
    let (qa, mut qb, qx) = (quat(&a.rotation), quat(&b.rotation), quat(&x.rotation));
    if qa.dot(&qb) < 0.0 {
        qb = -qb;
    }
    let c = qa.dot(&qb).min(1.0);
    let e = qb - qa * c;
    let ne = e.norm();
    if ne < 1e-300 {
        return angle_between(&qx, &qa);
    }
    let e = e / ne;
    let theta = ne.atan2(c); // half the rotation angle from a to b, in [0, pi/2]
                             // On the arc p(phi) = cos(phi) qa + sin(phi) e, phi in [0, theta]; |<qx, p(phi)>| = r |cos(phi - phi0)|.
    let (ca, cb) = (qx.dot(&qa), qx.dot(&e));
    let phi0 = cb.atan2(ca);
    let mut best = (0.0_f64, ca.abs());
    for phi in [theta, phi0, phi0 + std::f64::consts::PI, phi0 - std::f64::consts::PI] {
        if (0.0..=theta).contains(&phi) {
            let v = (ca * phi.cos() + cb * phi.sin()).abs();
            if v > best.1 {
                best = (phi, v);
            }
        }
    }
    let p = qa * best.0.cos() + e * best.0.sin();
    angle_between(&qx, &p)
}

/// Deviation (metres, radians) of `pose` from a tracking segment's Cartesian path (`poses`, with
/// the joint path's parameter of each, `waypoint_s`) where the path parameter is `s`: the smallest
/// [`segment_deviation`] over the waypoint interval containing `s` and its two neighbours,
/// each component minimised on its own.
pub(crate) fn deviation_at(poses: &[Pose], waypoint_s: &[f64], s: f64, pose: &Pose) -> (f64, f64) {
    if poses.len() < 2 {
        return poses.first().map_or((0.0, 0.0), |p| p.distance(pose));
    }
    let i = waypoint_s
        .partition_point(|&w| w <= s)
        .saturating_sub(1)
        .min(poses.len() - 2);
    let mut best = (f64::INFINITY, f64::INFINITY);
    for j in i.saturating_sub(1)..=(i + 1).min(poses.len() - 2) {
        let (dp, dr) = segment_deviation(&poses[j], &poses[j + 1], pose);
        best = (best.0.min(dp), best.1.min(dr));
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed forms against a brute-force minimum over 20001 interpolated poses.
    #[test]
    fn deviation_matches_brute_force() {
        let a = Pose::from_xyz_rpy([0.4, -0.1, 0.5], [0.3, -0.2, 0.1]).unwrap();
        let b = Pose::from_xyz_rpy([0.5, 0.1, 0.45], [0.9, 0.4, -0.6]).unwrap();
        for x in [
            Pose::from_xyz_rpy([0.45, 0.02, 0.47], [0.5, 0.1, -0.2]).unwrap(),
            Pose::from_xyz_rpy([0.3, -0.2, 0.6], [0.0, 0.0, 0.0]).unwrap(),
            Pose::from_xyz_rpy([0.6, 0.2, 0.4], [1.2, 0.7, -1.0]).unwrap(),
        ] {
            let (dp, dr) = segment_deviation(&a, &b, &x);
            let (mut bp, mut br) = (f64::INFINITY, f64::INFINITY);
            for k in 0..=20000 {
                let m = interpolate_pose(&a, &b, k as f64 / 20000.0);
                let (p, r) = x.distance(&m);
                bp = bp.min(p);
                br = br.min(r);
            }
            assert!(dp <= bp + 1e-12 && dp > bp - 1e-7, "{dp} vs {bp}");
            assert!(dr <= br + 1e-12 && dr > br - 1e-6, "{dr} vs {br}");
        }
    }

    #[test]
    fn endpoints_and_identical_poses() {
        let a = Pose::from_xyz_rpy([0.4, -0.1, 0.5], [0.3, -0.2, 0.1]).unwrap();
        let b = Pose::from_xyz_rpy([0.5, 0.1, 0.45], [0.9, 0.4, -0.6]).unwrap();
        let (p, r) = interpolate_pose(&a, &b, 1.0).distance(&b);
        assert!(p < 1e-15 && r < 1e-12);
        let (p, r) = segment_deviation(&a, &a, &a);
        assert!(p == 0.0 && r < 1e-12);
    }
}
