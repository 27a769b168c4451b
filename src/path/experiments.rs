//! The paper's Experiments 1-4 (Section 4; docs/conventions.md section 4).
//!
//! Each experiment gives position functions `x(t), y(t), z(t)` (metres) over its own t-interval and
//! orientation functions `phi(t), theta(t), psi(t)` (radians) over `0..2pi`. Both are sampled at `n`
//! equally spaced parameter values with both ends included (the paper writes open intervals, yet
//! numbers its points `1..n` and reports point 1 and point 1000), and point `i` pairs the `i`-th
//! position sample with the `i`-th orientation sample.
//!
//! Orientation: the paper writes `(phi, theta, psi)` with `R = Rz(phi) Ry(theta) Rx(psi)` (its Eq. 8
//! and nomenclature), so `yaw = phi(t)`, `pitch = theta(t)`, `roll = psi(t)` in
//! [`Pose::from_xyz_rpy`]'s `(roll, pitch, yaw)` order.

use std::f64::consts::PI;

use crate::error::{Error, Result};
use crate::path::ToolPath;
use crate::pose::Pose;

/// Default number of points (the paper's n = 1000; it also uses n = 20).
pub const DEFAULT_POINTS: usize = 1000;

/// The experiment numbers, `1..=4`.
pub const NUMBERS: [u8; 4] = [1, 2, 3, 4];

/// Position `(x, y, z)` at parameter `t` and its interval, per experiment.
type PositionFn = fn(f64) -> [f64; 3];
/// Orientation `(phi, theta, psi)` = (yaw, pitch, roll) at parameter `t` in `0..2pi`.
type OrientationFn = fn(f64) -> [f64; 3];

/// Experiment 1, paper Eq. 19, `pi/10 < t < pi/4`:
/// `x = 0.4 sin(t) sin(5t)`, `y = 0.4 sin(t) cos(4t)`, `z = 0.4 cos(t) + 0.5`.
fn position_1(t: f64) -> [f64; 3] {
    [
        0.4 * t.sin() * (5.0 * t).sin(),
        0.4 * t.sin() * (4.0 * t).cos(),
        0.4 * t.cos() + 0.5,
    ]
}

/// Experiment 1, paper Eq. 20, `0 < t < 2pi`:
/// `phi = 0.1 sin(t) cos(0.1t)`, `theta = 0.1 sin(t) cos(0.2t)`, `psi = 0.1 sin(t) cos(0.2t)`.
fn orientation_1(t: f64) -> [f64; 3] {
    [
        0.1 * t.sin() * (0.1 * t).cos(),
        0.1 * t.sin() * (0.2 * t).cos(),
        0.1 * t.sin() * (0.2 * t).cos(),
    ]
}

/// Experiment 2 (the paper's "Experimental 2" block), `pi/10 < t < pi/4`:
/// `x = 0.4 sin(t) sin(6t)`, `y = 0.4 sin(t) cos(6t)`, `z = 0.4 cos(t) + 0.4`.
fn position_2(t: f64) -> [f64; 3] {
    [
        0.4 * t.sin() * (6.0 * t).sin(),
        0.4 * t.sin() * (6.0 * t).cos(),
        0.4 * t.cos() + 0.4,
    ]
}

/// Experiment 2, `0 < t < 2pi`:
/// `phi = 0.2 sin(t) cos(0.2t)`, `theta = 0.2 sin(t) cos(0.2t)`, `psi = 0.4 sin(t) cos(0.2t)`.
fn orientation_2(t: f64) -> [f64; 3] {
    [
        0.2 * t.sin() * (0.2 * t).cos(),
        0.2 * t.sin() * (0.2 * t).cos(),
        0.4 * t.sin() * (0.2 * t).cos(),
    ]
}

/// Experiment 3 ("Experimental 3"), `-pi/2 < t < pi/2`:
/// `x = 0.4 sin(t)`, `y = 0.5 x(t)`, `z = 0.4 cos(t) + 0.48`.
fn position_3(t: f64) -> [f64; 3] {
    let x = 0.4 * t.sin();
    [x, 0.5 * x, 0.4 * t.cos() + 0.48]
}

/// Experiments 3 and 4 ("Experimental 3/4"), `0 < t < 2pi`:
/// `phi = 0.1 sin(t) cos(0.1t)`, `theta = -0.1 sin(t) cos(0.2t)`, `psi = -0.2 sin(t) cos(0.2t)`.
fn orientation_34(t: f64) -> [f64; 3] {
    [
        0.1 * t.sin() * (0.1 * t).cos(),
        -0.1 * t.sin() * (0.2 * t).cos(),
        -0.2 * t.sin() * (0.2 * t).cos(),
    ]
}

/// Experiment 4 ("Experimental 4"), `0 < t < pi/2`:
/// `x = 0.4 sin(t) sin(10t)`, `y = 0.4 sin(t) cos(10t)`, `z = 0.4 cos(t) + 0.5`.
fn position_4(t: f64) -> [f64; 3] {
    [
        0.4 * t.sin() * (10.0 * t).sin(),
        0.4 * t.sin() * (10.0 * t).cos(),
        0.4 * t.cos() + 0.5,
    ]
}

/// The functions and position interval of one experiment.
fn definition(number: u8) -> Option<(PositionFn, (f64, f64), OrientationFn)> {
    match number {
        1 => Some((position_1, (PI / 10.0, PI / 4.0), orientation_1)),
        2 => Some((position_2, (PI / 10.0, PI / 4.0), orientation_2)),
        3 => Some((position_3, (-PI / 2.0, PI / 2.0), orientation_34)),
        4 => Some((position_4, (0.0, PI / 2.0), orientation_34)),
        _ => None,
    }
}

/// The `i`-th of `n` equally spaced values from `a` to `b`, both ends included (`i` 0-based).
fn sample(a: f64, b: f64, i: usize, n: usize) -> f64 {
    if i + 1 == n {
        b
    } else {
        a + (b - a) * i as f64 / (n - 1) as f64
    }
}

/// The position (metres) and `(roll, pitch, yaw)` (radians) of 1-based point `point` of `n` of
/// experiment `number`, before building a [`Pose`]: the raw functions, for hand checks.
///
/// # Errors
/// [`Error::InvalidSetting`] for an experiment other than 1-4, `n < 2`, or a point outside `1..=n`.
///
/// # Example
/// ```
/// let (xyz, rpy) = ikpath::path::experiments::sample_point(3, 3, 2).unwrap();
/// // Experiment 3, middle point: t = 0 for the position, t = pi for the orientation.
/// assert!(xyz[0].abs() < 1e-15 && (xyz[2] - 0.88).abs() < 1e-15);
/// assert!(rpy.iter().all(|v| v.abs() < 1e-15));
/// ```
pub fn sample_point(number: u8, n: usize, point: usize) -> Result<([f64; 3], [f64; 3])> {
    let (pos, (a, b), ori) = definition(number)
        .ok_or_else(|| Error::invalid_setting("experiment", number, "the paper's experiments are numbered 1 to 4"))?;
    check_points(n)?;
    if point == 0 || point > n {
        return Err(Error::invalid_setting(
            "point",
            point,
            format!("points are 1-based within 1..={n}"),
        ));
    }
    let xyz = pos(sample(a, b, point - 1, n));
    let [phi, theta, psi] = ori(sample(0.0, 2.0 * PI, point - 1, n));
    Ok((xyz, [psi, theta, phi]))
}

fn check_points(n: usize) -> Result<()> {
    if n < 2 {
        return Err(Error::invalid_setting(
            "points",
            n,
            "an experiment path needs at least 2 points",
        ));
    }
    if n > crate::tol::MAX_POINTS {
        return Err(Error::invalid_setting(
            "points",
            n,
            format!("at most {} points (tol::MAX_POINTS)", crate::tol::MAX_POINTS),
        ));
    }
    Ok(())
}

/// The paper's Experiment `number` (1-4) sampled at `n` points, named `experiment-<number>`.
///
/// # Errors
/// [`Error::InvalidSetting`] for an experiment other than 1-4 or `n < 2`.
///
/// # Complexity
/// `O(n)`.
///
/// # Example
/// ```
/// let p = ikpath::path::experiments::experiment(1, 20).unwrap();
/// assert_eq!(p.len(), 20);
/// // Point 1: t = pi/10 for the position, so z = 0.4 cos(pi/10) + 0.5.
/// let z = 0.4 * (std::f64::consts::PI / 10.0).cos() + 0.5;
/// assert!((p.poses()[0].position.z - z).abs() < 1e-12);
/// ```
pub fn experiment(number: u8, n: usize) -> Result<ToolPath> {
    check_points(n)?;
    let mut poses = Vec::with_capacity(n);
    for point in 1..=n {
        let (xyz, rpy) = sample_point(number, n, point)?;
        poses.push(Pose::from_xyz_rpy(xyz, rpy)?);
    }
    ToolPath::new(&format!("experiment-{number}"), poses)
}
