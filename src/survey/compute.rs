//! The survey engine: one pass over the grid points of a shard, in parallel.

use std::f64::consts::PI;

use nalgebra::{Rotation3, Vector3};
use rayon::prelude::*;

use super::bits::{set_mask, set_slot};
use super::reach::{full_cull, full_safe, position_cull, ReachBound};
use super::result::{PointBits, SurveyResult};
use super::settings::{SurveyKind, SurveySettings};
use crate::error::Result;
use crate::kinematics::{ik_unchecked, Branch};
use crate::pose::Pose;
use crate::robot::{JointLimit, LimitSet, Robot};

/// The position survey (the paper's Table 3) of `robot` over `settings`' grid at its fixed orientation.
///
/// # Errors
/// The errors of [`SurveySettings::validate`].
///
/// # Complexity
/// One IK solve per grid point of the shard (fewer with culling), spread over the rayon pool.
///
/// # Example
/// ```
/// use ikpath::survey::{survey_position, Axis, SurveySettings};
/// let mut s = SurveySettings::default();
/// (s.x, s.y, s.z) = (Axis::new(0.3, 0.6, 4), Axis::new(-0.2, 0.2, 3), Axis::new(0.2, 0.6, 3));
/// let r = survey_position(&ikpath::robot::Robot::akb_irv1(), &s).unwrap();
/// assert_eq!(r.computed, 36);
/// ```
pub fn survey_position(robot: &Robot, settings: &SurveySettings) -> Result<SurveyResult> {
    survey(SurveyKind::Position, robot, settings)
}

/// The full survey (the paper's Table 4): a branch counts at a grid point only if it is available at
/// every orientation of `settings`' orientation grid.
///
/// # Errors
/// The errors of [`SurveySettings::validate`].
///
/// # Complexity
/// At most one IK solve per (grid point, orientation) of the shard; a point's orientation loop stops
/// when no branch is left alive, so the cost is dominated by the points that stay fully available.
///
/// # Example
/// ```
/// use ikpath::survey::{survey_full, Axis, SurveySettings};
/// let mut s = SurveySettings::default();
/// (s.x, s.y, s.z) = (Axis::new(0.3, 0.6, 2), Axis::new(0.0, 0.0, 1), Axis::new(0.4, 0.4, 1));
/// (s.roll, s.pitch, s.yaw) = (Axis::new(-0.5, 0.5, 3), Axis::new(-0.5, 0.5, 3), Axis::new(-0.5, 0.5, 3));
/// let r = survey_full(&ikpath::robot::Robot::akb_irv1(), &s).unwrap();
/// assert_eq!(r.computed, 2);
/// ```
pub fn survey_full(robot: &Robot, settings: &SurveySettings) -> Result<SurveyResult> {
    survey(SurveyKind::Full, robot, settings)
}

/// Either survey, by kind. See [`survey_position`] and [`survey_full`].
///
/// # Errors
/// The errors of [`SurveySettings::validate`].
pub fn survey(kind: SurveyKind, robot: &Robot, settings: &SurveySettings) -> Result<SurveyResult> {
    survey_with_progress(kind, robot, settings, &|_| {})
}

/// Either survey, calling `progress(n)` from the worker threads after each batch of `n` finished grid
/// points (the CLI drives a progress bar with it). The answer does not depend on `progress`.
///
/// # Errors
/// The errors of [`SurveySettings::validate`].
///
/// # Example
/// ```
/// use std::sync::atomic::{AtomicU64, Ordering};
/// use ikpath::survey::{survey_with_progress, Axis, SurveyKind, SurveySettings};
/// let mut s = SurveySettings::default();
/// (s.x, s.y, s.z) = (Axis::new(0.3, 0.6, 4), Axis::new(-0.2, 0.2, 3), Axis::new(0.2, 0.6, 3));
/// let done = AtomicU64::new(0);
/// let r = survey_with_progress(SurveyKind::Position, &ikpath::robot::Robot::akb_irv1(), &s, &|n| {
///     done.fetch_add(n, Ordering::Relaxed);
/// }).unwrap();
/// assert_eq!(done.load(Ordering::Relaxed), r.computed);
/// ```
pub fn survey_with_progress(
    kind: SurveyKind,
    robot: &Robot,
    settings: &SurveySettings,
    progress: &(dyn Fn(u64) + Sync),
) -> Result<SurveyResult> {
    settings.validate()?;
    let engine = Engine::new(kind, robot, settings);
    let shard = settings.shard;
    let first = shard.index - 1;
    let in_shard = settings.shard_points();
    const BATCH: u64 = 64;
    let batches = in_shard.div_ceil(BATCH);
    let per_batch: Vec<(Vec<PointBits>, u64)> = (0..batches)
        .into_par_iter()
        .map_init(Killers::default, |killers, b| {
            let mut points = Vec::new();
            let mut culled = 0;
            let lo = b * BATCH;
            let hi = (lo + BATCH).min(in_shard);
            for j in lo..hi {
                let p = first + j * shard.count;
                match engine.point(p, killers) {
                    None => culled += 1,
                    Some(0) => {}
                    Some(bits) => points.push(PointBits { index: p, bits }),
                }
            }
            progress(hi - lo);
            (points, culled)
        })
        .collect();
    let culled = per_batch.iter().map(|(_, c)| c).sum();
    let points = per_batch.into_iter().flat_map(|(p, _)| p).collect();
    Ok(SurveyResult::new(
        kind,
        robot.name(),
        settings.clone(),
        in_shard,
        culled,
        points,
    ))
}

/// A worker's most recent killing orientations, most recent first (`usize::MAX`: none yet).
#[derive(Clone, Copy)]
struct Killers([usize; 4]);

impl Default for Killers {
    fn default() -> Self {
        Killers([usize::MAX; 4])
    }
}

impl Killers {
    /// Moves `k` to the front.
    fn promote(&mut self, k: usize) {
        let at = self.0.iter().position(|&x| x == k).unwrap_or(self.0.len() - 1);
        self.0.copy_within(0..at, 1);
        self.0[0] = k;
    }
}

struct LimitCheck {
    slot: usize,
    limits: [JointLimit; 6],
    /// Joints that can fail: those whose range does not hold all of `[-pi, pi]` (joint values are
    /// wrapped to `(-pi, pi]`, so the others always pass).
    needs: [bool; 6],
}

impl LimitCheck {
    /// Whether joint `i` at `q` (wrapped), or one of its `2pi` copies, is inside the limits
    /// ([`JointLimit::contains_copy`]): joint by joint, the test of
    /// [`crate::kinematics::expand_copies`] returning a non-empty list.
    #[inline]
    fn joint_ok(&self, i: usize, q: f64) -> bool {
        !self.needs[i] || self.limits[i].contains_copy(q)
    }
}

struct Engine<'a> {
    kind: SurveyKind,
    robot: &'a Robot,
    settings: &'a SurveySettings,
    bound: ReachBound,
    rotations: Vec<Rotation3<f64>>,
    requested: u32,
    limited: Vec<LimitCheck>,
    limited_mask: u32,
}

impl<'a> Engine<'a> {
    fn new(kind: SurveyKind, robot: &'a Robot, settings: &'a SurveySettings) -> Engine<'a> {
        // Rotations exactly as `Pose::from_xyz_rpy` builds them, computed once for all points.
        let rotation = |rpy: [f64; 3]| Rotation3::from_euler_angles(rpy[0], rpy[1], rpy[2]);
        let rotations = match kind {
            SurveyKind::Position => vec![rotation(settings.orientation)],
            SurveyKind::Full => {
                let (r, p, y) = (settings.roll, settings.pitch, settings.yaw);
                let mut v = Vec::with_capacity(r.samples * p.samples * y.samples);
                for k in 0..y.samples {
                    for j in 0..p.samples {
                        for i in 0..r.samples {
                            v.push(rotation([r.value(i), p.value(j), y.value(k)]));
                        }
                    }
                }
                v
            }
        };
        let sets = settings.sets_in_order();
        let requested = sets.iter().fold(0, |m, s| m | set_mask(*s));
        let limited: Vec<LimitCheck> = sets
            .iter()
            .filter(|s| **s != LimitSet::None)
            .map(|s| {
                let limits = robot.limits_for(*s);
                LimitCheck {
                    slot: set_slot(*s),
                    limits,
                    needs: limits.map(|l| !(l.contains(-PI) && l.contains(PI))),
                }
            })
            .collect();
        let limited_mask = limited.iter().fold(0, |m, c| m | (0xff << (8 * c.slot)));
        Engine {
            kind,
            robot,
            settings,
            bound: ReachBound::of(robot),
            rotations,
            requested,
            limited,
            limited_mask,
        }
    }

    /// The availability bits of grid point `p`, or `None` when it is culled (no branch can reach it).
    /// `killers` holds the orientations that most recently ended a group of bits (all bits, or all
    /// limited bits) on this worker, most recent first; they are tried first. The answer is a
    /// conjunction over all orientations, so the order changes only the time.
    fn point(&self, p: u64, killers: &mut Killers) -> Option<u32> {
        let e = self.settings.position(p);
        let culled = match self.kind {
            SurveyKind::Position => {
                let pose = Pose {
                    position: Vector3::from(e),
                    rotation: self.rotations[0],
                };
                let c = self.robot.wrist_centre(&pose);
                position_cull(&self.bound, [c.x, c.y, c.z])
            }
            SurveyKind::Full => {
                let em = match self.robot.base_frame() {
                    Some(b) => b.rotation.inverse() * (Vector3::from(e) - b.position),
                    None => Vector3::from(e),
                };
                full_cull(&self.bound, [em.x, em.y, em.z])
            }
        };
        if culled {
            return None;
        }
        let position = Vector3::from(e);
        let n = self.rotations.len();
        let tried = killers.0;
        // No-limit bits of an arm that reaches C for every orientation need no test (see `full_safe`).
        let proven = match self.kind {
            SurveyKind::Full if self.robot.base_frame().is_none() => {
                full_safe(&self.bound, e) & self.requested & set_mask(LimitSet::None)
            }
            SurveyKind::Full => 0,
            SurveyKind::Position => 0,
        };
        let mut alive = self.requested & !proven;
        if alive == 0 {
            return Some(proven);
        }
        let order = tried
            .iter()
            .copied()
            .filter(|&k| k < n)
            .chain((0..n).filter(|k| !tried.contains(k)));
        for k in order {
            let before = alive;
            alive = self.step(&position, k, alive);
            let limited_died = before & self.limited_mask != 0 && alive & self.limited_mask == 0;
            if alive == 0 || limited_died {
                killers.promote(k);
            }
            if alive == 0 {
                return Some(proven);
            }
        }
        Some(alive | proven)
    }

    /// The bits of `alive` that survive orientation `k` at tool point `position`: a branch's bits
    /// die where [`crate::kinematics::ik`] has no solution on it, and a limited bit where the
    /// solution (or each of its `2pi` copies) leaves the set's limits. The one IK solver answers, so
    /// the survey agrees with `ik` + [`crate::kinematics::expand_copies`] by construction (the unit
    /// test below checks it on 20,000 random poses).
    fn step(&self, position: &Vector3<f64>, k: usize, mut alive: u32) -> u32 {
        let pose = Pose {
            position: *position,
            rotation: self.rotations[k],
        };
        let sols = ik_unchecked(self.robot, &pose);
        for b in Branch::ALL {
            let bits = 0x010101u32 << b.index();
            if alive & bits == 0 {
                continue;
            }
            match sols.get(b) {
                None => alive &= !bits,
                Some(s) => {
                    for ch in &self.limited {
                        let bit = 1u32 << (8 * ch.slot + b.index());
                        if alive & bit != 0 && !(0..6).all(|i| ch.joint_ok(i, s.q[i])) {
                            alive &= !bit;
                        }
                    }
                }
            }
        }
        alive
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::ik;

    /// The lazy step agrees with `ik` + `expand_copies` on random poses, for every set and branch.
    #[test]
    fn step_matches_ik_on_random_poses() {
        let robot = Robot::akb_irv1();
        let mut settings = SurveySettings::default();
        settings.roll = super::super::Axis::new(0.0, 0.0, 1);
        settings.pitch = settings.roll;
        settings.yaw = settings.roll;
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..20000 {
            let xyz = [1.6 * next() - 0.8, 1.6 * next() - 0.8, 1.2 * next() - 0.1];
            let rpy = [2.0 * PI * next() - PI, PI * next() - PI / 2.0, 2.0 * PI * next() - PI];
            settings.orientation = rpy;
            let engine = Engine::new(SurveyKind::Position, &robot, &settings);
            let pose = Pose::from_xyz_rpy(xyz, rpy).unwrap();
            let got = engine.step(&pose.position, 0, engine.requested);
            let sols = ik(&robot, &pose).unwrap();
            let mut want = 0;
            for set in LimitSet::ALL {
                for b in Branch::ALL {
                    if let Some(s) = sols.get(b) {
                        if !crate::kinematics::expand_copies(&robot, set, &s.q).is_empty() {
                            want |= super::super::bits::bit(set, b);
                        }
                    }
                }
            }
            assert_eq!(got, want, "pose {xyz:?} {rpy:?}");
        }
    }
}
