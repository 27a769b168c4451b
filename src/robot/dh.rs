//! Standard-DH descriptions of the paper's arm class and their conversion to OPW parameters.
//!
//! The class (the AKB-IRV1's): twists `(pi/2, 0, pi/2, -pi/2, pi/2, 0)`, `a4 = a5 = a6 = 0`,
//! `d2 = d3 = d5 = 0`, any other lengths and any offsets. Standard (Spong) DH,
//! `A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)`, joint value `q_i = theta_i - offset_i`.
//!
//! # The conversion, derived
//! Base frames coincide. DH frame 1 is `Rz(theta1) Rx(pi/2)`, so joint 2 turns the upper arm in
//! the plane of `x1` and `z0` by `theta2` from the horizontal; OPW measures `m2` from the vertical,
//! towards `x1`: `m2 = pi/2 - theta2`, and the upper arm is `c2 = a2(DH)`. The virtual forearm from
//! joint 3 to the wrist centre is `a3 x3 + d4 z3` in DH and `a2 x_c + c3 z_c` in OPW, with
//! `R03 = R0c Rz(pi)` (x and y flip, z agrees): `a2(OPW) = -a3`, `c3 = d4`, `m3 = pi/2 - theta3`.
//! The wrist `R36 = Rz(theta4) Rx(-pi/2) Rz(theta5) Rx(pi/2) Rz(theta6) = Rz(theta4) Ry(theta5)
//! Rz(theta6)` is OPW's ZYZ wrist after `Rz(pi)`: `m4 = theta4 - pi`, `m5 = theta5`, `m6 = theta6`,
//! and the flange frame is DH frame 6 (`c4 = d6`). A negative `a2(DH)` is a positive `c2` with `m2`
//! and `m3` shifted by `+pi` and `-pi` (same forearm direction). In `m = s q - o` form this gives
//! signs `(1, -1, -1, 1, 1, 1)` and the offsets of [`to_opw`]. Tests prove it by FK equality.

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use super::opw::OpwParameters;
use super::wrap;
use crate::error::{Error, Result};
use crate::tol;

/// One standard-DH row.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DhRow {
    /// Link length `a_i` along `x_i`, metres.
    pub a: f64,
    /// Link twist `alpha_i` about `x_i`, radians.
    pub alpha: f64,
    /// Link offset `d_i` along `z_{i-1}`, metres.
    pub d: f64,
    /// Joint offset, radians: `theta_i = q_i + offset_i`.
    pub offset: f64,
}

/// The twists of the supported DH class, radians.
pub const DH_TWISTS: [f64; 6] = [PI / 2.0, 0.0, PI / 2.0, -PI / 2.0, PI / 2.0, 0.0];

/// Checks that six DH rows are finite and of the supported class.
///
/// # Errors
/// [`Error::NonFinite`] for a NaN or infinite entry; [`Error::UnsupportedStructure`] naming the
/// first DH entry outside the class (a twist, a length that must vanish, a zero upper arm `a2` or
/// a zero forearm `a3 = d4 = 0`).
///
/// # Example
/// ```
/// use ikpath::robot::{check_dh_class, Robot};
/// let mut dh = *Robot::akb_irv1().dh().unwrap();
/// assert!(check_dh_class(&dh).is_ok());
/// dh[4].a = 0.01;
/// assert!(check_dh_class(&dh).unwrap_err().to_string().starts_with("joint 5: DH a = 0.01"));
/// ```
pub fn check_dh_class(dh: &[DhRow; 6]) -> Result<()> {
    check_dh_finite(dh)?;
    for (i, (row, want)) in dh.iter().zip(DH_TWISTS).enumerate() {
        if (wrap(row.alpha - want)).abs() > tol::STRUCTURE {
            return Err(Error::UnsupportedStructure {
                joint: i + 1,
                field: "alpha",
                value: row.alpha,
                expected: format!("{want} rad (twists pi/2, 0, pi/2, -pi/2, pi/2, 0)"),
            });
        }
    }
    for (i, field) in [(3, "a"), (4, "a"), (5, "a"), (1, "d"), (2, "d"), (4, "d")] {
        let value = if field == "a" { dh[i].a } else { dh[i].d };
        if value.abs() > tol::STRUCTURE {
            return Err(Error::UnsupportedStructure {
                joint: i + 1,
                field,
                value,
                expected: "0 m (a4 = a5 = a6 = 0, d2 = d3 = d5 = 0: spherical wrist, planar arm)".into(),
            });
        }
    }
    if dh[1].a.abs() <= tol::STRUCTURE {
        return Err(Error::UnsupportedStructure {
            joint: 2,
            field: "a",
            value: dh[1].a,
            expected: "a non-zero upper-arm length".into(),
        });
    }
    if dh[2].a.hypot(dh[3].d) <= tol::STRUCTURE {
        return Err(Error::UnsupportedStructure {
            joint: 4,
            field: "d",
            value: dh[3].d,
            expected: "a non-zero forearm (a3, d4 not both 0)".into(),
        });
    }
    Ok(())
}

/// The OPW parameters of six DH rows of the supported class (checked by [`check_dh_class`]): the
/// same arm, with the same joint values, base frame and tool frame (DH frame 6 = OPW flange).
///
/// # Example
/// ```
/// use ikpath::robot::{to_opw, Robot};
/// let p = to_opw(Robot::akb_irv1().dh().unwrap());
/// assert_eq!((p.a1, p.a2, p.b, p.c1, p.c2, p.c3, p.c4), (0.1, -0.11136, 0.0, 0.37, 0.3, 0.3, 0.105));
/// assert_eq!(p.sign_corrections, [1, -1, -1, 1, 1, 1]);
/// ```
pub fn to_opw(dh: &[DhRow; 6]) -> OpwParameters {
    let o: [f64; 6] = std::array::from_fn(|i| dh[i].offset);
    // a negative DH upper arm: m2 + pi, m3 - pi (the forearm keeps its direction)
    let fold = if dh[1].a < 0.0 { PI } else { 0.0 };
    OpwParameters {
        a1: dh[0].a,
        a2: -dh[2].a,
        b: 0.0,
        c1: dh[0].d,
        c2: dh[1].a.abs(),
        c3: dh[3].d,
        c4: dh[5].d,
        // m = s q - o with m1 = theta1, m2 = pi/2 - theta2 (+ fold), m3 = pi/2 - theta3 (- fold),
        // m4 = theta4 - pi, m5 = theta5, m6 = theta6, theta = q + offset; each wrapped to (-pi, pi]
        // (a whole turn in an offset turns no joint: FK reads model angles mod 2pi, IK wraps q).
        offsets: [
            -o[0],
            o[1] - PI / 2.0 - fold,
            o[2] - PI / 2.0 + fold,
            PI - o[3],
            -o[4],
            -o[5],
        ]
        .map(wrap),
        sign_corrections: [1, -1, -1, 1, 1, 1],
    }
}

/// Refuses a NaN or infinite DH entry, naming the joint and field.
pub(super) fn check_dh_finite(dh: &[DhRow; 6]) -> Result<()> {
    for (i, row) in dh.iter().enumerate() {
        check_finite_field(i, "a", row.a)?;
        check_finite_field(i, "alpha", row.alpha)?;
        check_finite_field(i, "d", row.d)?;
        check_finite_field(i, "offset", row.offset)?;
    }
    Ok(())
}

fn check_finite_field(row: usize, field: &str, value: f64) -> Result<()> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(Error::NonFinite {
            what: format!("joint {} {field}", row + 1),
            index: row,
            value,
        })
    }
}
