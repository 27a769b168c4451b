//! Cartesian tool paths: a validated sequence of tool poses (base frame, metres, radians).
//!
//! Sources: the paper's Experiments 1-4 ([`experiments`]), CSV and JSON files ([`io`]) and a seeded
//! generator of random smooth paths ([`random`]).

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::pose::{Pose, PoseRecord};
pub use crate::tool_axis::{angle_about_z, rotated, ToolAxis};

/// A tool path: at least two poses, all finite. Points are 1-based in everything a user sees.
#[derive(Debug, Clone, PartialEq)]
pub struct ToolPath {
    name: String,
    poses: Vec<Pose>,
    tool_axis: Option<ToolAxis>,
}

impl ToolPath {
    /// A path from poses.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] when fewer than two poses are given. (A [`Pose`] built through its
    /// constructors is always finite.)
    ///
    /// # Example
    /// ```
    /// use ikpath::{path::ToolPath, kinematics::Pose};
    /// let a = Pose::from_xyz_rpy([0.5, 0.0, 0.6], [0.0; 3]).unwrap();
    /// let b = Pose::from_xyz_rpy([0.5, 0.1, 0.6], [0.0; 3]).unwrap();
    /// assert_eq!(ToolPath::new("two", vec![a, b]).unwrap().len(), 2);
    /// assert!(ToolPath::new("one", vec![a]).is_err());
    /// ```
    pub fn new(name: &str, poses: Vec<Pose>) -> Result<ToolPath> {
        if poses.len() < 2 {
            return Err(Error::invalid_setting(
                "path",
                format!("{} point(s)", poses.len()),
                "a path needs at least 2 points",
            ));
        }
        Ok(ToolPath {
            name: name.to_string(),
            poses,
            tool_axis: None,
        })
    }

    /// The same path declaring its rotation about the tool z axis free (or fixed again with `None`);
    /// see [`crate::tool_axis`].
    ///
    /// # Errors
    /// As [`ToolAxis::validate`].
    ///
    /// # Example
    /// ```
    /// use ikpath::path::ToolAxis;
    /// let p = ikpath::path::experiments::experiment(1, 20).unwrap();
    /// let axis = ToolAxis { step_deg: 10.0, range_deg: None };
    /// assert_eq!(p.with_tool_axis(Some(axis)).unwrap().tool_axis(), Some(axis));
    /// ```
    pub fn with_tool_axis(mut self, tool_axis: Option<ToolAxis>) -> Result<ToolPath> {
        if let Some(t) = &tool_axis {
            t.validate()?;
        }
        self.tool_axis = tool_axis;
        Ok(self)
    }

    /// The declared free rotation about the tool z axis; `None`: the orientation is fixed.
    pub fn tool_axis(&self) -> Option<ToolAxis> {
        self.tool_axis
    }

    /// A name for reports (experiment name or file name).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The poses, in order.
    pub fn poses(&self) -> &[Pose] {
        &self.poses
    }

    /// Number of points (at least 2).
    pub fn len(&self) -> usize {
        self.poses.len()
    }

    /// Always false: a path has at least two points.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Total length of the tool point's polyline, metres.
    pub fn length(&self) -> f64 {
        self.poses
            .windows(2)
            .map(|w| (w[1].position - w[0].position).norm())
            .sum()
    }

    /// Serde records, one per point.
    pub fn records(&self) -> Vec<PoseRecord> {
        self.poses
            .iter()
            .map(|p| PoseRecord {
                position: p.position.into(),
                rpy: p.rpy(),
            })
            .collect()
    }
}

/// JSON form of a path: `{ "name": ..., "points": [ { "position": [..], "rpy": [..] }, ... ] }`,
/// optionally `"tool_axis_free": { "step_deg": 10, "range_deg": [-45, 45] }` ([`ToolAxis`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PathRecord {
    /// Name.
    #[serde(default)]
    pub name: String,
    /// A free rotation about the tool z axis ([`ToolPath::tool_axis`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tool_axis_free: Option<ToolAxis>,
    /// Points in order (at most [`crate::tol::MAX_POINTS`] on reading).
    #[serde(deserialize_with = "capped_points")]
    pub points: Vec<PoseRecord>,
}

/// Reads the `points` list, refusing it as soon as it holds more than [`crate::tol::MAX_POINTS`]
/// records (so a huge file is refused before its records are all allocated).
fn capped_points<'de, D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Vec<PoseRecord>, D::Error> {
    capped_points_at(d, crate::tol::MAX_POINTS)
}

fn capped_points_at<'de, D: serde::Deserializer<'de>>(
    d: D,
    cap: usize,
) -> std::result::Result<Vec<PoseRecord>, D::Error> {
    struct Capped(usize);
    impl<'de> serde::de::Visitor<'de> for Capped {
        type Value = Vec<PoseRecord>;
        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            f.write_str("a list of pose records")
        }
        fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> std::result::Result<Self::Value, A::Error> {
            let cap = self.0;
            let mut v = Vec::with_capacity(seq.size_hint().unwrap_or(0).min(1 << 16));
            while let Some(p) = seq.next_element()? {
                if v.len() == cap {
                    return Err(serde::de::Error::custom(format!(
                        "points: more than {cap} points (tol::MAX_POINTS)"
                    )));
                }
                v.push(p);
            }
            Ok(v)
        }
    }
    d.deserialize_seq(Capped(cap))
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_point_cap_refuses_the_record_after_it() {
        let rec = r#"{"position": [0, 0, 0], "rpy": [0, 0, 0]}"#;
        let list = |n: usize| format!("[{}]", vec![rec; n].join(","));
        let read = |n: usize| super::capped_points_at(&mut serde_json::Deserializer::from_str(&list(n)), 3);
        assert_eq!(read(3).unwrap().len(), 3);
        let e = read(4).unwrap_err().to_string();
        assert!(e.contains("more than 3 points"), "{e}");
    }
}

pub mod experiments;
pub mod io;
pub mod random;
