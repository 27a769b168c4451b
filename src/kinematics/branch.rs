//! Stable identities of the eight IK branches (docs/conventions.md section 3).
//!
//! A [`Branch`] is a shoulder (front / rear), an elbow (above / below) and a wrist (noflip / flip),
//! each defined by the arm's geometry, for every robot of the OPW class (see [`Shoulder`], [`Elbow`],
//! [`Wrist`]); for the paper's AKB-IRV1 they are its Table 2 configurations.
//! Its index `0..8` is fixed: `1, 2, 3, 4, 1f, 2f, 3f, 4f`, so index `k < 4` is the paper's
//! configuration `k + 1` and index `k + 4` its wrist-flipped partner.

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::error::Error;

/// Front shoulder: the wrist centre `C` lies ahead of the base axis along the arm plane's `x1` (the
/// direction of the shoulder offset `a1`; for an arm plane on the base axis, `b = 0`, this is
/// `q1 = atan2(Cy, Cx)` in model angle); rear shoulder: behind it (`atan2(Cy, Cx) + pi`). With a
/// lateral offset `b` the two differ by `pi - 2 atan2(b, sqrt(rho^2 - b^2))`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Shoulder {
    /// The arm reaches towards the wrist centre.
    Front,
    /// The arm reaches back over the base axis.
    Rear,
}

/// Elbow above or below the line from the shoulder (joint 2's axis) to the wrist centre: seen in the
/// arm plane with the wrist centre's horizontal direction to the right and the base `z` axis up, the
/// arm turns clockwise at the elbow (above) or anticlockwise (below) going shoulder -> elbow (joint
/// 3's axis) -> wrist centre (the paper's Table 2 naming).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Elbow {
    /// Elbow above.
    Above,
    /// Elbow below.
    Below,
}

/// The wrist branch. NoFlip: joint 5's bend from the straight wrist (joint 4's and 6's axes
/// aligned), measured about joint 5's axis in the direction in which its joint value increases, lies
/// in `[0, pi]` (the paper's `theta5` in `[0, pi]`); Flip: its partner, `(m4 + pi, -m5, m6 + pi)` in
/// OPW model angles (`(theta4 + pi, -theta5, theta6 + pi)` in the paper's DH angles).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Wrist {
    /// The paper's branch.
    NoFlip,
    /// The flipped wrist.
    Flip,
}

/// One of the eight IK branches, with a stable index `0..8`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Branch(u8);

const LABELS: [&str; 8] = ["1", "2", "3", "4", "1f", "2f", "3f", "4f"];

impl Branch {
    /// All eight, in index order `1, 2, 3, 4, 1f, 2f, 3f, 4f`.
    pub const ALL: [Branch; 8] = [
        Branch(0),
        Branch(1),
        Branch(2),
        Branch(3),
        Branch(4),
        Branch(5),
        Branch(6),
        Branch(7),
    ];

    /// The paper's four configurations (noflip wrist), in order 1..4.
    pub const PAPER: [Branch; 4] = [Branch(0), Branch(1), Branch(2), Branch(3)];

    /// The branch with these labels.
    ///
    /// # Example
    /// ```
    /// use ikpath::kinematics::{Branch, Shoulder, Elbow, Wrist};
    /// let b = Branch::new(Shoulder::Rear, Elbow::Below, Wrist::Flip);
    /// assert_eq!(b.label(), "4f");
    /// assert_eq!(b.index(), 7);
    /// ```
    pub const fn new(shoulder: Shoulder, elbow: Elbow, wrist: Wrist) -> Branch {
        let arm = match (shoulder, elbow) {
            (Shoulder::Front, Elbow::Above) => 0,
            (Shoulder::Front, Elbow::Below) => 1,
            (Shoulder::Rear, Elbow::Above) => 2,
            (Shoulder::Rear, Elbow::Below) => 3,
        };
        let flip = match wrist {
            Wrist::NoFlip => 0,
            Wrist::Flip => 4,
        };
        Branch(arm + flip)
    }

    /// The branch with index `0..8`, or `None`.
    ///
    /// # Example
    /// ```
    /// assert_eq!(ikpath::kinematics::Branch::from_index(4).unwrap().label(), "1f");
    /// assert!(ikpath::kinematics::Branch::from_index(8).is_none());
    /// ```
    pub const fn from_index(index: usize) -> Option<Branch> {
        if index < 8 {
            Some(Branch(index as u8))
        } else {
            None
        }
    }

    /// The branch with a short label (`"1"`..`"4"`, `"1f"`..`"4f"`), or `None`.
    ///
    /// # Example
    /// ```
    /// assert_eq!(ikpath::kinematics::Branch::from_label("3f").unwrap().index(), 6);
    /// ```
    pub fn from_label(label: &str) -> Option<Branch> {
        LABELS.iter().position(|l| *l == label).map(|i| Branch(i as u8))
    }

    /// Index `0..8`.
    pub const fn index(self) -> usize {
        self.0 as usize
    }

    /// Short label: `"1"`..`"4"` for the paper's configurations, `"1f"`..`"4f"` for their flips.
    pub const fn label(self) -> &'static str {
        LABELS[self.0 as usize]
    }

    /// The paper's arm configuration number 1..4 (front-above, front-below, rear-above, rear-below),
    /// shared by a branch and its wrist flip.
    pub const fn config(self) -> u8 {
        self.0 % 4 + 1
    }

    /// Whether the wrist is flipped.
    pub const fn is_flip(self) -> bool {
        self.0 >= 4
    }

    /// Whether this is one of the paper's four configurations (noflip wrist).
    pub const fn is_paper(self) -> bool {
        self.0 < 4
    }

    /// Shoulder label.
    pub const fn shoulder(self) -> Shoulder {
        if self.0 % 4 < 2 {
            Shoulder::Front
        } else {
            Shoulder::Rear
        }
    }

    /// Elbow label.
    pub const fn elbow(self) -> Elbow {
        if self.0 % 2 == 0 {
            Elbow::Above
        } else {
            Elbow::Below
        }
    }

    /// Wrist label.
    pub const fn wrist(self) -> Wrist {
        if self.0 >= 4 {
            Wrist::Flip
        } else {
            Wrist::NoFlip
        }
    }

    /// The same arm configuration with the other wrist.
    pub const fn flipped(self) -> Branch {
        Branch((self.0 + 4) % 8)
    }

    /// Sign of the elbow bend `beta` on this branch, the angle from the upper arm's direction to the
    /// virtual forearm's (joint 3 -> wrist centre), counter-clockwise in the arm plane seen with `x1`
    /// to the right and `z0` up (for the paper's DH robot `beta = theta3 - atan2(d4, a3)`): front-above
    /// and rear-below have `beta <= 0` (`-1.0`), front-below and rear-above `beta >= 0` (`+1.0`).
    pub const fn elbow_sign(self) -> f64 {
        match self.0 % 4 {
            0 | 3 => -1.0,
            _ => 1.0,
        }
    }

    /// A human-readable name, e.g. `"front-above"` or `"rear-below, flip"`.
    pub fn describe(self) -> String {
        let s = match self.shoulder() {
            Shoulder::Front => "front",
            Shoulder::Rear => "rear",
        };
        let e = match self.elbow() {
            Elbow::Above => "above",
            Elbow::Below => "below",
        };
        if self.is_flip() {
            format!("{s}-{e}, flip")
        } else {
            format!("{s}-{e}")
        }
    }
}

impl std::fmt::Display for Branch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.label())
    }
}

impl std::str::FromStr for Branch {
    type Err = Error;

    /// The branch with a short label ([`Branch::from_label`]).
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (field `label`) for anything but `1`..`4`, `1f`..`4f`.
    ///
    /// # Example
    /// ```
    /// use ikpath::kinematics::Branch;
    /// assert_eq!("2f".parse::<Branch>().unwrap().label(), "2f");
    /// assert!("5".parse::<Branch>().unwrap_err().to_string().contains("expected a branch label"));
    /// ```
    fn from_str(s: &str) -> Result<Branch, Error> {
        Branch::from_label(s)
            .ok_or_else(|| Error::invalid_setting("label", s, "expected a branch label 1..4 or 1f..4f"))
    }
}

impl Serialize for Branch {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.label())
    }
}

impl<'de> Deserialize<'de> for Branch {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Branch, D::Error> {
        let s = String::deserialize(d)?;
        Branch::from_label(&s).ok_or_else(|| {
            serde::de::Error::custom(format!(
                "unknown branch label '{s}' (expected one of {})",
                LABELS.join(", ")
            ))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_round_trip_and_agree_with_parts() {
        for b in Branch::ALL {
            assert_eq!(Branch::from_label(b.label()), Some(b));
            assert_eq!(Branch::new(b.shoulder(), b.elbow(), b.wrist()), b);
            assert_eq!(b.flipped().flipped(), b);
            assert_eq!(b.config(), b.flipped().config());
        }
        assert_eq!(
            Branch::PAPER.map(|b| b.describe()),
            ["front-above", "front-below", "rear-above", "rear-below"]
        );
    }
}
