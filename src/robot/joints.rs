//! Joint vectors and joint angles: the six joint values of a configuration (radians) and the wrap
//! of an angle to `(-pi, pi]`, the interval every IK answer and every DH offset is reduced to.

use std::f64::consts::PI;

/// A joint vector: six joint values, radians.
pub type Joints = [f64; 6];

/// Wraps an angle to `(-pi, pi]`.
///
/// # Example
/// ```
/// use std::f64::consts::PI;
/// assert_eq!(ikpath::robot::wrap(PI), PI);
/// assert_eq!(ikpath::robot::wrap(-PI), PI);
/// assert!((ikpath::robot::wrap(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-15);
/// ```
pub fn wrap(angle: f64) -> f64 {
    if angle > -PI && angle <= PI {
        return angle;
    }
    // One period away: the subtraction is exact (Sterbenz), so this equals the general path below.
    if angle > PI && angle <= 3.0 * PI {
        return angle - 2.0 * PI;
    }
    if angle <= -PI && angle > -3.0 * PI {
        return angle + 2.0 * PI;
    }
    let mut a = angle.rem_euclid(2.0 * PI); // [0, 2pi)
    if a > PI {
        a -= 2.0 * PI;
    }
    if a <= -PI {
        a += 2.0 * PI;
    }
    a
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_stays_in_half_open_interval() {
        for k in -1000..1000 {
            let a = k as f64 * 0.0137;
            let w = wrap(a);
            assert!(w > -PI && w <= PI, "{a} -> {w}");
            assert!(((a - w) / (2.0 * PI)).fract().abs() < 1e-9 || ((a - w) / (2.0 * PI)).fract().abs() > 1.0 - 1e-9);
        }
    }
}
