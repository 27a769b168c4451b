//! Seeded random smooth paths inside the reachable workspace, for benchmarking strategies on paths
//! nobody tuned for, and the small PRNG they (and [`crate::candidates::Availability::random`]) use.
//!
//! # The generator
//! For a seed and a size `n`:
//! 1. a centre joint vector `q_c` is drawn uniformly from the middle
//!    [`RandomPathSettings::centre_fraction`] of each joint range of the robot's own limits (Table 1
//!    for the `akb-irv1` preset), with `q5 > 0` (the noflip wrist); the centre pose is `fk(q_c)`:
//!    position `p_c` (base frame, metres) and rotation `R_c`. So every centre is available on one of
//!    the paper's four configurations under Table 1, and since `q_c` ranges over the joint box
//!    (front and rear shoulder, both elbows), the paths sweep across the regions where each
//!    configuration is or is not available;
//! 2. each position coordinate is `p_c + sum_k A_k sin(2 pi f_k s + phi_k)` for `s` from 0 to 1
//!    (both ends included) with [`RandomPathSettings::components`] sinusoids, amplitudes `A_k`
//!    uniform in `[0, position_amplitude / components]`, frequencies `f_k` uniform in `[0.25, 1.5]`
//!    cycles per path and phases uniform in `[0, 2pi)`;
//! 3. the orientation is `R_c Rz(c) Ry(b) Rx(a)` with `(a, b, c)` built the same way with
//!    `orientation_amplitude`;
//! 4. the draw is accepted when every pose has at least one IK solution under no limits (the
//!    reachable workspace); otherwise the next draw of the same stream is tried, up to
//!    [`MAX_ATTEMPTS`] times.
//!
//! The same seed and settings always give the same path (bit for bit): the PRNG is SplitMix64, which
//! is specified by its few lines below, and no platform-dependent randomness is used.

use std::f64::consts::PI;

use nalgebra::Rotation3;

use crate::error::{Error, Result};
use crate::kinematics::{fk, ik};
use crate::path::ToolPath;
use crate::pose::Pose;
use crate::robot::Robot;

/// How many draws [`random_path`] tries before giving up.
pub const MAX_ATTEMPTS: usize = 1000;

/// SplitMix64 (Steele, Lea, Flood 2014; the seeding generator of xoshiro): a 64-bit state advanced
/// by the golden-ratio increment and a two-multiply finaliser. Small, fast, deterministic; not
/// cryptographic.
///
/// # Example
/// ```
/// use ikpath::path::random::SplitMix64;
/// let mut a = SplitMix64::new(7);
/// let mut b = SplitMix64::new(7);
/// assert_eq!(a.next_u64(), b.next_u64());
/// let u = a.next_f64();
/// assert!((0.0..1.0).contains(&u));
/// ```
#[derive(Debug, Clone)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator from a seed.
    pub fn new(seed: u64) -> SplitMix64 {
        SplitMix64 { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)` (53 random bits).
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }

    /// Uniform integer in `0..n` (`n >= 1`; `0` for `n = 0`).
    pub fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            0
        } else {
            (self.next_u64() % n as u64) as usize
        }
    }
}

/// Settings of [`random_path`]. Plain data with [`RandomPathSettings::validate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RandomPathSettings {
    /// The seed.
    pub seed: u64,
    /// Number of points, `>= 2`.
    pub points: usize,
    /// Sinusoids per coordinate, `1..=3`.
    pub components: usize,
    /// Largest total position excursion per coordinate from the centre, metres, `> 0`.
    pub position_amplitude: f64,
    /// Largest total orientation excursion per angle, radians, `>= 0`.
    pub orientation_amplitude: f64,
    /// Fraction of each joint's range, around its middle, from which the centre joint vector is
    /// drawn, in `(0, 1]`: below 1 keeps centres away from the limits, so most paths stay coverable.
    pub centre_fraction: f64,
}

impl Default for RandomPathSettings {
    /// Seed 0, 1000 points, 3 sinusoids, 0.25 m, 0.8 rad, centres from the middle 60% of each joint
    /// range. Measured on seeds 0..100 at 150 points (`akb-irv1`): under survey limits 65 paths have
    /// a label whose availability starts or ends inside the path, and all 100 are fully coverable;
    /// under Table 1 with 8 candidates 74 cross such a boundary and 18 are not fully coverable (34
    /// and 24 with the paper's 4 candidates).
    fn default() -> Self {
        RandomPathSettings {
            seed: 0,
            points: 1000,
            components: 3,
            position_amplitude: 0.25,
            orientation_amplitude: 0.8,
            centre_fraction: 0.6,
        }
    }
}

impl RandomPathSettings {
    /// Checks every field.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming the first bad field.
    ///
    /// # Example
    /// ```
    /// use ikpath::path::random::RandomPathSettings;
    /// assert!(RandomPathSettings::default().validate().is_ok());
    /// assert!(RandomPathSettings { points: 1, ..Default::default() }.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        let bad = |field: &str, value: String, reason: &str| Err(Error::invalid_setting(field, value, reason));
        if self.points < 2 {
            return bad("points", self.points.to_string(), "a path needs at least 2 points");
        }
        if !(1..=3).contains(&self.components) {
            return bad(
                "components",
                self.components.to_string(),
                "1 to 3 sinusoids per coordinate",
            );
        }
        if !(self.position_amplitude.is_finite() && self.position_amplitude > 0.0) {
            return bad(
                "position_amplitude",
                self.position_amplitude.to_string(),
                "must be finite and > 0 (metres)",
            );
        }
        if !(self.orientation_amplitude.is_finite() && self.orientation_amplitude >= 0.0) {
            return bad(
                "orientation_amplitude",
                self.orientation_amplitude.to_string(),
                "must be finite and >= 0 (radians)",
            );
        }
        if !(self.centre_fraction > 0.0 && self.centre_fraction <= 1.0) {
            return bad(
                "centre_fraction",
                self.centre_fraction.to_string(),
                "must lie in (0, 1]",
            );
        }
        Ok(())
    }
}

/// One coordinate's sum of sinusoids, as (amplitude, frequency, phase) triples.
fn sinusoids(rng: &mut SplitMix64, components: usize, amplitude: f64) -> Vec<(f64, f64, f64)> {
    (0..components)
        .map(|_| {
            (
                rng.uniform(0.0, amplitude / components as f64),
                rng.uniform(0.25, 1.5),
                rng.uniform(0.0, 2.0 * PI),
            )
        })
        .collect()
}

fn eval(terms: &[(f64, f64, f64)], s: f64) -> f64 {
    terms.iter().map(|(a, f, p)| a * (2.0 * PI * f * s + p).sin()).sum()
}

/// One draw of the generator (steps 1-3 of the module docs).
fn draw(robot: &Robot, s: &RandomPathSettings, rng: &mut SplitMix64) -> Result<Vec<Pose>> {
    let limits = robot.limits();
    let qc: [f64; 6] = std::array::from_fn(|i| {
        let l = limits[i];
        let (mut lo, hi) = if l.is_unbounded() {
            (-PI, PI)
        } else {
            (l.min.max(-4.0 * PI), l.max.min(4.0 * PI))
        };
        if i == 4 {
            // q5 > 0: the noflip wrist, so the centre is one of the paper's four configurations.
            lo = lo.max(0.0).min(hi);
        }
        let (mid, half) = (0.5 * (lo + hi), 0.5 * (hi - lo) * s.centre_fraction);
        rng.uniform(mid - half, mid + half)
    });
    let centre = fk(robot, &qc)?;
    let pos: Vec<_> = (0..3)
        .map(|_| sinusoids(rng, s.components, s.position_amplitude))
        .collect();
    let ori: Vec<_> = (0..3)
        .map(|_| sinusoids(rng, s.components, s.orientation_amplitude))
        .collect();
    let mut poses = Vec::with_capacity(s.points);
    for i in 0..s.points {
        let u = i as f64 / (s.points - 1) as f64;
        let p = centre.position + nalgebra::Vector3::new(eval(&pos[0], u), eval(&pos[1], u), eval(&pos[2], u));
        let r = centre.rotation * Rotation3::from_euler_angles(eval(&ori[0], u), eval(&ori[1], u), eval(&ori[2], u));
        poses.push(Pose::from_parts(p, *r.matrix())?);
    }
    Ok(poses)
}

/// A seeded random smooth path inside the reachable workspace (see the module docs), named
/// `random-<seed>`.
///
/// # Errors
/// [`Error::InvalidSetting`] for invalid settings, or when no draw out of [`MAX_ATTEMPTS`] stays
/// inside the reachable workspace (amplitudes far too large for the robot).
///
/// # Complexity
/// `O(n)` per draw (one IK per point).
///
/// # Example
/// ```
/// use ikpath::{robot::Robot, path::random::{random_path, RandomPathSettings}};
/// let r = Robot::akb_irv1();
/// let s = RandomPathSettings { seed: 3, points: 50, ..Default::default() };
/// let a = random_path(&r, &s).unwrap();
/// assert_eq!(a, random_path(&r, &s).unwrap());
/// assert_eq!(a.len(), 50);
/// ```
pub fn random_path(robot: &Robot, settings: &RandomPathSettings) -> Result<ToolPath> {
    settings.validate()?;
    let mut rng = SplitMix64::new(settings.seed);
    for _ in 0..MAX_ATTEMPTS {
        let poses = draw(robot, settings, &mut rng)?;
        let mut reachable = true;
        for p in &poses {
            if ik(robot, p)?.count() == 0 {
                reachable = false;
                break;
            }
        }
        if reachable {
            return ToolPath::new(&format!("random-{}", settings.seed), poses);
        }
    }
    Err(Error::invalid_setting(
        "position_amplitude",
        settings.position_amplitude,
        format!("no draw out of {MAX_ATTEMPTS} stayed inside the reachable workspace"),
    ))
}
