//! Survey settings: the position grid, the fixed orientation, the orientation grid, the limit sets and
//! the shard. `Default` is the paper's Section 3.2.

use std::f64::consts::PI;
use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::robot::LimitSet;

/// Which survey: the paper's Table 3 or Table 4.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SurveyKind {
    /// Table 3: one fixed orientation ([`SurveySettings::orientation`]) per grid point.
    Position,
    /// Table 4: every orientation of the orientation grid must be available at the grid point.
    Full,
}

impl SurveyKind {
    /// `"position"` or `"full"`.
    pub fn name(self) -> &'static str {
        match self {
            SurveyKind::Position => "position",
            SurveyKind::Full => "full",
        }
    }
}

/// One sampled axis: `samples` values from `min` to `max`, both ends included.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axis {
    /// First sample (metres for positions, radians for angles).
    pub min: f64,
    /// Last sample, `>= min`.
    pub max: f64,
    /// Number of samples, `>= 1`; with 1 sample `min` must equal `max`.
    pub samples: usize,
}

impl Axis {
    /// An axis from its ends and sample count (not validated: see [`Axis::validate`]).
    pub const fn new(min: f64, max: f64, samples: usize) -> Axis {
        Axis { min, max, samples }
    }

    /// Sample `i` (0-based): `min + i * (max - min) / (samples - 1)`; exactly `max` for the last one.
    ///
    /// # Example
    /// ```
    /// let a = ikpath::survey::Axis::new(-1.2, 1.2, 30);
    /// assert_eq!(a.value(0), -1.2);
    /// assert_eq!(a.value(29), 1.2);
    /// ```
    pub fn value(&self, i: usize) -> f64 {
        if self.samples <= 1 || i == 0 {
            self.min
        } else if i + 1 == self.samples {
            self.max
        } else {
            self.min + i as f64 * (self.max - self.min) / (self.samples - 1) as f64
        }
    }

    /// Checks the axis; `field` names it in the error (for example `"x"`).
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] for a non-finite end, zero samples, `min > max` (inverted),
    /// `min == max` with more than one sample (empty range), or one sample with `min != max`.
    ///
    /// # Example
    /// ```
    /// use ikpath::survey::Axis;
    /// assert!(Axis::new(0.0, 1.0, 3).validate("x").is_ok());
    /// assert!(Axis::new(1.0, 0.0, 3).validate("x").is_err());
    /// assert!(Axis::new(0.0, 1.0, 0).validate("x").is_err());
    /// ```
    pub fn validate(&self, field: &str) -> Result<()> {
        let bad =
            |what: &str, value: String, reason: &str| Error::invalid_setting(format!("{field}.{what}"), value, reason);
        for (what, v) in [("min", self.min), ("max", self.max)] {
            if !v.is_finite() {
                return Err(bad(what, v.to_string(), "must be a finite number"));
            }
        }
        if self.samples == 0 {
            return Err(bad("samples", "0".into(), "need at least one sample"));
        }
        if self.min > self.max {
            return Err(bad(
                "max",
                self.max.to_string(),
                &format!("inverted range: max is below min = {}", self.min),
            ));
        }
        if self.samples > 1 && self.min == self.max {
            return Err(bad(
                "max",
                self.max.to_string(),
                &format!(
                    "empty range (min = max) with {} samples; use 1 sample for a single value",
                    self.samples
                ),
            ));
        }
        if self.samples == 1 && self.min != self.max {
            return Err(bad(
                "samples",
                "1".into(),
                &format!("one sample needs min = max (got {} .. {})", self.min, self.max),
            ));
        }
        Ok(())
    }
}

/// A deterministic slice of the grid: shard `index` of `count` (1-based, `1 <= index <= count`) holds
/// the grid points whose index `p` satisfies `p % count == index - 1` (interleaved, so every shard gets
/// a similar mix of easy and hard points). `1/1` is the whole grid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Shard {
    /// 1-based shard number.
    pub index: u64,
    /// Number of shards.
    pub count: u64,
}

impl Shard {
    /// The whole grid, `1/1`.
    pub const WHOLE: Shard = Shard { index: 1, count: 1 };

    /// Whether grid point `p` (0-based) belongs to this shard.
    pub fn contains(&self, p: u64) -> bool {
        p % self.count == self.index - 1
    }

    /// Checks `1 <= index <= count`.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming `shard`.
    pub fn validate(&self) -> Result<()> {
        if self.count == 0 || self.index == 0 || self.index > self.count {
            return Err(Error::invalid_setting("shard", self, "expected K/N with 1 <= K <= N"));
        }
        Ok(())
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl FromStr for Shard {
    type Err = Error;
    /// Parses `K/N`.
    ///
    /// # Example
    /// ```
    /// let s: ikpath::survey::Shard = "2/5".parse().unwrap();
    /// assert_eq!((s.index, s.count), (2, 5));
    /// assert!("0/5".parse::<ikpath::survey::Shard>().is_err());
    /// ```
    fn from_str(s: &str) -> Result<Shard> {
        let bad = || Error::invalid_setting("shard", s, "expected K/N with 1 <= K <= N");
        let (k, n) = s.split_once('/').ok_or_else(bad)?;
        let shard = Shard {
            index: k.trim().parse().map_err(|_| bad())?,
            count: n.trim().parse().map_err(|_| bad())?,
        };
        shard.validate()?;
        Ok(shard)
    }
}

/// Everything a survey needs besides the robot. `Default` is the paper's Section 3.2: positions
/// `-1.2..1.2 x -1.2..1.2 x 0..1.2` m with 30 samples per axis, fixed orientation
/// `(roll, pitch, yaw) = (pi/3, -pi/3, pi/4)`, orientation grid of 30 samples per angle over
/// `-pi/2..pi/2`, all three limit sets, the whole grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SurveySettings {
    /// Tool-point x samples, metres, base frame.
    pub x: Axis,
    /// Tool-point y samples, metres, base frame.
    pub y: Axis,
    /// Tool-point z samples, metres, base frame.
    pub z: Axis,
    /// The position survey's fixed orientation (roll, pitch, yaw), radians.
    pub orientation: [f64; 3],
    /// The full survey's roll samples, radians.
    pub roll: Axis,
    /// The full survey's pitch samples, radians.
    pub pitch: Axis,
    /// The full survey's yaw samples, radians.
    pub yaw: Axis,
    /// Which limit sets to evaluate (each at most once; any order, reported in `none, survey,
    /// table1` order).
    pub limit_sets: Vec<LimitSet>,
    /// Which slice of the grid to compute.
    pub shard: Shard,
}

impl Default for SurveySettings {
    fn default() -> Self {
        let angle = Axis::new(-PI / 2.0, PI / 2.0, 30);
        SurveySettings {
            x: Axis::new(-1.2, 1.2, 30),
            y: Axis::new(-1.2, 1.2, 30),
            z: Axis::new(0.0, 1.2, 30),
            orientation: [PI / 3.0, -PI / 3.0, PI / 4.0],
            roll: angle,
            pitch: angle,
            yaw: angle,
            limit_sets: LimitSet::ALL.to_vec(),
            shard: Shard::WHOLE,
        }
    }
}

impl SurveySettings {
    /// Checks every field.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming the first bad field (`x.min`, `roll.samples`, `orientation`,
    /// `limit_sets`, `shard`, ...), as [`Axis::validate`] and [`Shard::validate`]; a grid with more
    /// than [`crate::tol::MAX_GRID_POINTS`] points (`grid`), an orientation grid with more than
    /// [`crate::tol::MAX_ORIENTATIONS`] (`orientations`), and more shards than grid points
    /// (`shard`: every shard holds at least one point) are refused; the products are computed with
    /// checked arithmetic.
    ///
    /// # Example
    /// ```
    /// let mut s = ikpath::survey::SurveySettings::default();
    /// assert!(s.validate().is_ok());
    /// s.z.min = f64::NAN;
    /// assert!(s.validate().unwrap_err().to_string().contains("z.min"));
    /// ```
    pub fn validate(&self) -> Result<()> {
        self.x.validate("x")?;
        self.y.validate("y")?;
        self.z.validate("z")?;
        self.roll.validate("roll")?;
        self.pitch.validate("pitch")?;
        self.yaw.validate("yaw")?;
        if let Some(i) = self.orientation.iter().position(|v| !v.is_finite()) {
            return Err(Error::invalid_setting(
                format!("orientation[{i}]"),
                self.orientation[i],
                "must be a finite angle (radians)",
            ));
        }
        if self.limit_sets.is_empty() {
            return Err(Error::invalid_setting(
                "limit_sets",
                "[]",
                "name at least one limit set",
            ));
        }
        for (i, s) in self.limit_sets.iter().enumerate() {
            if self.limit_sets[..i].contains(s) {
                return Err(Error::invalid_setting("limit_sets", s, "named twice"));
            }
        }
        self.shard.validate()?;
        let product = |a: &Axis, b: &Axis, c: &Axis| (a.samples as u128) * (b.samples as u128) * (c.samples as u128);
        let total = product(&self.x, &self.y, &self.z);
        if total > crate::tol::MAX_GRID_POINTS as u128 {
            return Err(Error::invalid_setting(
                "grid",
                total,
                format!(
                    "more than {} grid points (tol::MAX_GRID_POINTS)",
                    crate::tol::MAX_GRID_POINTS
                ),
            ));
        }
        let orientations = product(&self.roll, &self.pitch, &self.yaw);
        if orientations > crate::tol::MAX_ORIENTATIONS as u128 {
            return Err(Error::invalid_setting(
                "orientations",
                orientations,
                format!(
                    "more than {} orientations (tol::MAX_ORIENTATIONS)",
                    crate::tol::MAX_ORIENTATIONS
                ),
            ));
        }
        if self.shard.count as u128 > total {
            return Err(Error::invalid_setting(
                "shard",
                self.shard,
                format!("more shards than the {total} grid points (each shard holds at least one)"),
            ));
        }
        Ok(())
    }

    /// Number of grid points in this settings' shard: those `p < grid_points()` with
    /// `p % count == index - 1`.
    ///
    /// # Example
    /// ```
    /// use ikpath::survey::{Axis, Shard, SurveySettings};
    /// let mut s = SurveySettings::default();
    /// (s.x, s.y, s.z) = (Axis::new(0.0, 1.0, 10), Axis::new(0.0, 0.0, 1), Axis::new(0.0, 0.0, 1));
    /// assert_eq!(s.with_shard(Shard { index: 1, count: 3 }).shard_points(), 4); // 0, 3, 6, 9
    /// assert_eq!(s.with_shard(Shard { index: 3, count: 3 }).shard_points(), 3); // 2, 5, 8
    /// ```
    pub fn shard_points(&self) -> u64 {
        let first = self.shard.index - 1;
        let total = self.grid_points();
        if total > first {
            (total - first).div_ceil(self.shard.count)
        } else {
            0
        }
    }

    /// Number of grid points `nx * ny * nz` (all shards).
    pub fn grid_points(&self) -> u64 {
        (self.x.samples * self.y.samples * self.z.samples) as u64
    }

    /// Number of orientations of the full survey's grid.
    pub fn orientation_count(&self) -> u64 {
        (self.roll.samples * self.pitch.samples * self.yaw.samples) as u64
    }

    /// Grid indices `(ix, iy, iz)` of point `p` (x fastest).
    pub fn grid_index(&self, p: u64) -> [usize; 3] {
        let p = p as usize;
        let (nx, ny) = (self.x.samples, self.y.samples);
        [p % nx, (p / nx) % ny, p / (nx * ny)]
    }

    /// Tool-point position (metres, base frame) of grid point `p`.
    pub fn position(&self, p: u64) -> [f64; 3] {
        let [i, j, k] = self.grid_index(p);
        [self.x.value(i), self.y.value(j), self.z.value(k)]
    }

    /// The limit sets asked for, in the fixed report order `none, survey, table1`.
    pub fn sets_in_order(&self) -> Vec<LimitSet> {
        LimitSet::ALL
            .into_iter()
            .filter(|s| self.limit_sets.contains(s))
            .collect()
    }

    /// The settings with the same grid and orientations but a different shard (for merge checks).
    pub fn with_shard(&self, shard: Shard) -> SurveySettings {
        SurveySettings { shard, ..self.clone() }
    }
}
