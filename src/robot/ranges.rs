//! Scale and range checks of a robot's numbers, run before anything uses them: the lengths of an
//! arm lie in a sensible range, no angle is written with whole turns added, and the joint limits
//! neither leave one side open nor hold more `2pi` copies than a path point may have candidates.
//!
//! [`check_ranges`] runs for every robot ([`super::Robot::from_opw`], which every loader calls);
//! [`check_dh_ranges`] runs first for DH rows, so that a DH file's error names its own fields.

use super::{DhRow, JointLimit, OpwParameters};
use crate::error::{Error, Result};
use crate::limits::{
    check_candidates_per_point, MAX_ARM_SCALE, MAX_CANDIDATES_PER_POINT, MAX_DH_ANGLE, MAX_LIMIT_ANGLE, MIN_ARM_SCALE,
    MIN_LENGTH_RATIO,
};

fn bad(field: String, value: f64, reason: String) -> Error {
    // shortest form: 1e100, not a hundred digits
    Error::invalid_setting(field, format!("{value:?}"), reason)
}

/// The largest length in `[MIN_ARM_SCALE, MAX_ARM_SCALE]`, every non-zero one at least
/// `MIN_LENGTH_RATIO` times it. `lengths` are `(field, signed value)` in the order errors prefer.
fn check_lengths(lengths: &[(String, f64)]) -> Result<()> {
    let Some((lf, largest)) = lengths
        .iter()
        .map(|(f, v)| (f, v.abs()))
        .max_by(|x, y| x.1.total_cmp(&y.1))
    else {
        return Ok(());
    };
    let signed = |field: &String| lengths.iter().find(|(f, _)| f == field).map_or(0.0, |(_, v)| *v);
    if largest > MAX_ARM_SCALE {
        return Err(bad(
            lf.clone(),
            signed(lf),
            format!("the largest length of an arm may be at most {MAX_ARM_SCALE} m (tol::MAX_ARM_SCALE)"),
        ));
    }
    if largest < MIN_ARM_SCALE {
        return Err(bad(
            lf.clone(),
            largest,
            format!("the largest length of an arm must be at least {MIN_ARM_SCALE} m (limits::MIN_ARM_SCALE)"),
        ));
    }
    for (f, v) in lengths {
        if *v != 0.0 && v.abs() < largest * MIN_LENGTH_RATIO {
            return Err(bad(
                f.clone(),
                *v,
                format!(
                    "below {MIN_LENGTH_RATIO:?} x the largest length ({lf} = {largest:?} m): badly scaled; write 0 for a length that vanishes"
                ),
            ));
        }
    }
    Ok(())
}

/// Every angle within one turn.
fn check_angles(angles: &[(String, f64)]) -> Result<()> {
    for (f, v) in angles {
        if v.abs() > MAX_DH_ANGLE {
            return Err(bad(f.clone(), *v, "beyond one turn (2pi rad): a unit mistake?".into()));
        }
    }
    Ok(())
}

/// Limits on both sides or neither, finite ones within `MAX_LIMIT_ANGLE`, and the 8 branches times
/// the joints' `2pi` copies within `MAX_CANDIDATES_PER_POINT`.
fn check_limit_ranges(limits: &[JointLimit; 6]) -> Result<()> {
    for (i, l) in limits.iter().enumerate() {
        if l.min.is_infinite() != l.max.is_infinite() && !l.min.is_nan() && !l.max.is_nan() {
            let (f, v) = if l.min.is_infinite() {
                ("min", l.min)
            } else {
                ("max", l.max)
            };
            return Err(bad(
                format!("joint {} {f}", i + 1),
                v,
                "a joint is limited on both sides or on neither (an endless joint)".into(),
            ));
        }
        for (f, v) in [("min", l.min), ("max", l.max)] {
            if v.is_finite() && v.abs() > MAX_LIMIT_ANGLE {
                return Err(bad(
                    format!("joint {} {f}", i + 1),
                    v,
                    "beyond 32 turns (tol::MAX_LIMIT_ANGLE); give an endless joint no limits".into(),
                ));
            }
        }
    }
    let copies: [u64; 6] = limits.map(|l| l.most_copies());
    let mut factors = vec![8u64];
    factors.extend(&copies);
    if let Err(e) = check_candidates_per_point(&factors, "8 branches x each joint's 2pi copies") {
        let (i, n) = copies
            .iter()
            .enumerate()
            .max_by_key(|(i, n)| (**n, std::cmp::Reverse(*i)))
            .map(|(i, n)| (i, *n))
            .expect("six joints");
        let l = limits[i];
        return Err(Error::invalid_setting(format!("joint {} limits", i + 1), format!("[{:.4}, {:.4}] rad", l.min, l.max), format!(
                "{n} copies 2pi apart fit; 8 branches x copies ({}) = {} per point > tol::MAX_CANDIDATES_PER_POINT = {}",
                copies.map(|c| c.to_string()).join(" x "),
                match e {
                    Error::InvalidSetting { value, .. } => value,
                    other => other.to_string(),
                },
                MAX_CANDIDATES_PER_POINT
            )));
    }
    Ok(())
}

/// Checks that a robot's numbers are sensibly scaled, naming the field at fault (called by
/// [`super::Robot::from_opw`], so every way of loading a robot runs it):
///
/// - the largest of the seven OPW lengths lies in [`MIN_ARM_SCALE`]..=[`MAX_ARM_SCALE`] metres and
///   every non-zero length is at least [`MIN_LENGTH_RATIO`] times it;
/// - every joint offset is at most [`MAX_DH_ANGLE`] (one turn) in magnitude;
/// - each joint is limited on both sides or on neither, finite limits within
///   `+-`[`MAX_LIMIT_ANGLE`];
/// - the 8 branches times every joint's `2pi` copies inside its limits stay within
///   [`MAX_CANDIDATES_PER_POINT`] (`+-1000` degrees on every joint would give 373 248 candidates
///   per point); the refusal names the joint with the most copies.
///
/// The parameters must be finite ([`OpwParameters::validate`]).
///
/// # Errors
/// [`Error::InvalidSetting`] naming the field (`opw.c2`, `opw.offsets[3]`, `joint 1 limits`, ...).
///
/// # Example
/// ```
/// use ikpath::robot::{check_ranges, Robot};
/// let r = Robot::preset("kuka-kr6-r700-sixx").unwrap();
/// assert!(check_ranges(r.opw(), r.limits()).is_ok());
/// let mut p = *r.opw();
/// p.c2 = 1e100;
/// assert!(check_ranges(&p, r.limits()).unwrap_err().to_string().contains("opw.c2 = 1e100"));
/// ```
pub fn check_ranges(opw: &OpwParameters, limits: &[JointLimit; 6]) -> Result<()> {
    let lengths: Vec<(String, f64)> = opw.lengths().iter().map(|(n, v)| (format!("opw.{n}"), *v)).collect();
    check_lengths(&lengths)?;
    let offsets: Vec<(String, f64)> = (0..6).map(|i| (format!("opw.offsets[{i}]"), opw.offsets[i])).collect();
    check_angles(&offsets)?;
    check_limit_ranges(limits)
}

/// The DH form of [`check_ranges`]' length and angle checks, naming DH fields (`joint 2 a`): the
/// largest `|a_i|`, `|d_i|` in [`MIN_ARM_SCALE`]..=[`MAX_ARM_SCALE`] metres, every non-zero one at
/// least [`MIN_LENGTH_RATIO`] times it, and `|offset_i|`, `|alpha_i|` at most [`MAX_DH_ANGLE`].
/// The rows must be finite. [`super::Robot::new`] runs it before the class check.
///
/// # Errors
/// [`Error::InvalidSetting`] naming the joint and field (for example `joint 2 a`).
///
/// # Example
/// ```
/// use ikpath::robot::{check_dh_ranges, Robot};
/// let mut dh = *Robot::akb_irv1().dh().unwrap();
/// assert!(check_dh_ranges(&dh).is_ok());
/// dh[1].a = 1e100;
/// assert!(check_dh_ranges(&dh).unwrap_err().to_string().contains("joint 2 a = 1e100"));
/// ```
pub fn check_dh_ranges(dh: &[DhRow; 6]) -> Result<()> {
    let lengths: Vec<(String, f64)> = dh
        .iter()
        .enumerate()
        .flat_map(|(i, r)| [(format!("joint {} a", i + 1), r.a), (format!("joint {} d", i + 1), r.d)])
        .collect();
    check_lengths(&lengths)?;
    let angles: Vec<(String, f64)> = dh
        .iter()
        .enumerate()
        .flat_map(|(i, r)| {
            [
                (format!("joint {} offset", i + 1), r.offset),
                (format!("joint {} alpha", i + 1), r.alpha),
            ]
        })
        .collect();
    check_angles(&angles)
}
