//! A free tool axis: paths whose tool is symmetric about its own z axis (welding, gluing, deburring,
//! spraying, drilling), so that the rotation about tool z is the planner's to choose.
//!
//! A path that declares its tool axis free ([`ToolAxis`]) is sampled at the angles
//! `theta_k = k * step` (`k` an integer) inside the declared range (the whole turn `(-180, 180]`
//! degrees by default). Point `i` then has candidates for every branch at every sampled pose
//! `pose_i * Rz(theta_k)` (the pose turned about its own z axis, [`rotated`]), and the `2pi` copies of
//! each. Angle 0 (the path's own orientation) is sampled whenever the range contains it, so the
//! fixed-orientation candidates are a subset of the free ones and a free-axis optimum is never worse.
//!
//! A change of tool angle between consecutive points is joint motion like any other: the planner's
//! costs (joint travel, the continuity bound, reconfigurations) apply unchanged.

use nalgebra::{Rotation3, Vector3};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::pose::Pose;

/// Largest number of angle samples a free tool axis may ask for (a step of 0.1 degree over the whole
/// turn); a resource bound, not a tolerance.
pub const MAX_SAMPLES: usize = 3600;

/// A declared free rotation about the tool z axis: its sampling step and range, degrees (the unit
/// of the `--tool-axis-free STEP_DEG` flag and of the `tool_axis_free` field in path and scenario
/// files). Plain data with [`ToolAxis::validate`].
///
/// # Example
/// ```
/// use ikpath::path::ToolAxis;
/// let t = ToolAxis { step_deg: 10.0, range_deg: None };
/// let a = t.samples().unwrap();
/// assert_eq!(a.len(), 36);
/// assert!(a.contains(&0.0));
/// let partial = ToolAxis { step_deg: 15.0, range_deg: Some([-45.0, 45.0]) };
/// assert_eq!(partial.samples().unwrap().len(), 7);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ToolAxis {
    /// Sampling step, degrees, in `(0, 360]`.
    pub step_deg: f64,
    /// The admitted range `[min, max]` of the rotation, degrees, inside `[-180, 180]`, for tools that
    /// are only partly symmetric; `None`: the whole turn `(-180, 180]`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub range_deg: Option<[f64; 2]>,
}

impl ToolAxis {
    /// Checks the fields and that at least one angle is sampled.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming `tool_axis_free.step_deg` (not finite, not in `(0, 360]`, or
    /// more than [`MAX_SAMPLES`] samples) or `tool_axis_free.range_deg` (not finite, outside
    /// `[-180, 180]`, min above max, or no multiple of the step inside it).
    ///
    /// # Example
    /// ```
    /// use ikpath::path::ToolAxis;
    /// assert!(ToolAxis { step_deg: 0.0, range_deg: None }.validate().is_err());
    /// assert!(ToolAxis { step_deg: 50.0, range_deg: Some([10.0, 40.0]) }.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        self.sample_degrees().map(|_| ())
    }

    /// The sampled angles, radians, ascending: `k * step` for every integer `k` inside the range.
    ///
    /// # Errors
    /// As [`ToolAxis::validate`].
    pub fn samples(&self) -> Result<Vec<f64>> {
        Ok(self.sample_degrees()?.into_iter().map(f64::to_radians).collect())
    }

    fn sample_degrees(&self) -> Result<Vec<f64>> {
        let step = self.step_deg;
        if !(step.is_finite() && step > 0.0 && step <= 360.0) {
            return Err(Error::invalid_setting(
                "tool_axis_free.step_deg",
                step,
                "the sampling step must be a number of degrees in (0, 360]",
            ));
        }
        let (lo, hi, open_low) = match self.range_deg {
            None => (-180.0, 180.0, true),
            Some([lo, hi]) => {
                if !(lo.is_finite()
                    && hi.is_finite()
                    && (-180.0..=180.0).contains(&lo)
                    && (-180.0..=180.0).contains(&hi))
                    || lo > hi
                {
                    return Err(Error::invalid_setting(
                        "tool_axis_free.range_deg",
                        format!("[{lo}, {hi}]"),
                        "the range must be [min, max] in degrees with -180 <= min <= max <= 180",
                    ));
                }
                (lo, hi, false)
            }
        };
        let mut k_min = (lo / step).ceil();
        if open_low && k_min * step <= lo {
            k_min += 1.0;
        }
        let k_max = (hi / step).floor();
        if k_max < k_min {
            return Err(Error::invalid_setting(
                "tool_axis_free.range_deg",
                format!("[{lo}, {hi}]"),
                format!("no multiple of the step {step} degrees lies in the range"),
            ));
        }
        let count = (k_max - k_min) as usize + 1;
        if count > MAX_SAMPLES {
            return Err(Error::invalid_setting(
                "tool_axis_free.step_deg",
                step,
                format!("{count} angle samples; at most {MAX_SAMPLES} (tool_axis::MAX_SAMPLES)"),
            ));
        }
        Ok((0..count).map(|j| (k_min + j as f64) * step).collect())
    }
}

/// `pose * Rz(angle)`: the pose turned by `angle` radians about its own tool z axis (the position
/// and the tool z axis are unchanged). Angle 0 returns the pose bit for bit.
///
/// # Example
/// ```
/// use ikpath::{kinematics::Pose, path::rotated};
/// let p = Pose::from_xyz_rpy([0.5, 0.0, 0.6], [0.3, 0.2, 0.1]).unwrap();
/// let r = rotated(&p, 0.7);
/// assert_eq!(r.position, p.position);
/// assert!((r.rotation.matrix().column(2) - p.rotation.matrix().column(2)).norm() < 1e-15);
/// assert_eq!(rotated(&p, 0.0), p);
/// ```
pub fn rotated(pose: &Pose, angle: f64) -> Pose {
    if angle == 0.0 {
        return *pose;
    }
    Pose {
        position: pose.position,
        rotation: pose.rotation * Rotation3::from_axis_angle(&Vector3::z_axis(), angle),
    }
}

/// The rotation about the tool z axis that takes `reference` to `reached`, radians in `(-pi, pi]`,
/// assuming their z axes agree: `atan2` of the reached x axis in the reference frame's y and x.
///
/// # Example
/// ```
/// use ikpath::{kinematics::Pose, path::{angle_about_z, rotated}};
/// let p = Pose::from_xyz_rpy([0.5, 0.0, 0.6], [0.3, 0.2, 0.1]).unwrap();
/// assert!((angle_about_z(&p, &rotated(&p, -1.2)) + 1.2).abs() < 1e-12);
/// ```
pub fn angle_about_z(reference: &Pose, reached: &Pose) -> f64 {
    let rel = reference.rotation.inverse() * reached.rotation;
    let m = rel.matrix();
    m[(1, 0)].atan2(m[(0, 0)])
}
