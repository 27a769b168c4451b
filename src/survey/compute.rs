//! The survey engine: one pass over the grid points of a shard, in parallel.

use std::f64::consts::PI;

use nalgebra::{Matrix3, Rotation3, Vector3};
use rayon::prelude::*;

use super::reach::{full_cull, full_safe, position_cull, ReachBound};
use super::result::{PointBits, SurveyResult};
use super::settings::{SurveyKind, SurveySettings};
use super::{set_mask, set_slot};
use crate::error::Result;
use crate::kinematics::Branch;
use crate::robot::{wrap, JointLimit, Joints, LimitSet, Robot};
use crate::tol;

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
/// let r = survey_position(&ikpath::Robot::akb_irv1(), &s).unwrap();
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
/// let r = survey_full(&ikpath::Robot::akb_irv1(), &s).unwrap();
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
/// let r = survey_with_progress(SurveyKind::Position, &ikpath::Robot::akb_irv1(), &s, &|n| {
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

/// Bits of the front-shoulder branches (`1`, `2`, `1f`, `2f`) in every limit set.
const FRONT: u32 = 0x33 * 0x010101;
/// Bits of the rear-shoulder branches (`3`, `4`, `3f`, `4f`) in every limit set.
const REAR: u32 = 0xcc * 0x010101;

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
    /// Whether joint `i` at `q` (wrapped), or one of its `2pi` copies, is inside the limits: joint by
    /// joint, the test of [`crate::kinematics::expand_copies`] returning a non-empty list.
    fn joint_ok(&self, i: usize, q: f64) -> bool {
        let l = self.limits[i];
        if !self.needs[i] || l.contains(q) {
            return true;
        }
        // The smallest copy at or above `min` is `q + k0 2pi`; one turn less covers the slack.
        let k0 = ((l.min - q) / (2.0 * PI)).ceil();
        [k0 - 1.0, k0].iter().any(|k| l.contains(q + k * (2.0 * PI)))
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
    /// Whether any limit set can reject joint 6 (else theta6 is not computed).
    need6: bool,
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
        let need6 = limited.iter().any(|c| c.needs[5]);
        Engine {
            kind,
            robot,
            settings,
            bound: ReachBound::of(robot),
            rotations,
            requested,
            limited,
            limited_mask,
            need6,
        }
    }

    /// The availability bits of grid point `p`, or `None` when it is culled (no branch can reach it).
    /// `killers` holds the orientations that most recently ended a group of bits (all bits, or all
    /// limited bits) on this worker, most recent first; they are tried first. The answer is a
    /// conjunction over all orientations, so the order changes only the time.
    fn point(&self, p: u64, killers: &mut Killers) -> Option<u32> {
        let e = self.settings.position(p);
        let d6 = self.robot.dh()[5].d;
        let culled = match self.kind {
            SurveyKind::Position => {
                let z6 = self.rotations[0].matrix().column(2);
                position_cull(&self.bound, [e[0] - d6 * z6[0], e[1] - d6 * z6[1], e[2] - d6 * z6[2]])
            }
            SurveyKind::Full => full_cull(&self.bound, e),
        };
        if culled {
            return None;
        }
        let position = Vector3::from(e);
        let n = self.rotations.len();
        let tried = killers.0;
        // No-limit bits of an arm that reaches C for every orientation need no test (see `full_safe`).
        let proven = match self.kind {
            SurveyKind::Full => full_safe(&self.bound, e) & self.requested & set_mask(LimitSet::None),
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

    /// The bits of `alive` that survive orientation `k` at tool point `position`.
    ///
    /// This is [`crate::kinematics::ik`]'s method evaluated lazily: an arm's wrist is solved only
    /// while a limited bit of that arm is still alive, and joint 6 only if some limit set can reject
    /// it. The arithmetic is an older form of `ik`'s (libm `atan2`, `acos`, `sin_cos` and `hypot`
    /// and a normalised `R36`, where `ik` takes sines and cosines algebraically, leaves `R36` scaled
    /// and evaluates one batched `atan2`), so a joint value can differ from `ik`'s in its last bits,
    /// and so can the wrist centre's distance from the base axis that the reach test uses (`hypot`
    /// here, the square root of the sum of squares there): the two disagree only for a joint within
    /// such a difference of a limit, or a pose that close to the edge of reach. `tests/survey.rs`
    /// checks the whole survey against plain `ik` + [`crate::kinematics::expand_copies`], and the
    /// unit test below checks the availability bits against theirs on 20,000 random poses.
    fn step(&self, position: &Vector3<f64>, k: usize, mut alive: u32) -> u32 {
        let robot = self.robot;
        let dh = robot.dh();
        let geo = robot.geometry();
        let rot = self.rotations[k].matrix();
        let z6 = rot.column(2);
        let c: Vector3<f64> = position - dh[5].d * z6;
        let rho = c.x.hypot(c.y);
        let (a1, d1, a2, l) = (dh[0].a, dh[0].d, dh[1].a, geo.forearm);
        let s = c.z - d1;
        let mut base_angle = None;
        for (shoulder_index, r, bits) in [(0usize, rho - a1, FRONT), (1, -rho - a1, REAR)] {
            if alive & bits == 0 {
                continue;
            }
            let cos_beta_raw = (r * r + s * s - a2 * a2 - l * l) / (2.0 * a2 * l);
            if !cos_beta_raw.is_finite() || cos_beta_raw.abs() > 1.0 + tol::ELBOW_REACH {
                alive &= !bits;
                continue;
            }
            if alive & bits & self.limited_mask == 0 {
                continue;
            }
            let base = *base_angle.get_or_insert_with(|| c.y.atan2(c.x));
            let theta1 = if shoulder_index == 0 { base } else { base + PI };
            let cos_beta = cos_beta_raw.clamp(-1.0, 1.0);
            let beta_abs = cos_beta.acos();
            let reach_angle = s.atan2(r);
            let (s1, c1) = theta1.sin_cos();
            for elbow_index in 0..2 {
                let arm = shoulder_index * 2 + elbow_index;
                let pair = (0x010101u32 << arm) | (0x010101u32 << (arm + 4));
                if alive & pair & self.limited_mask == 0 {
                    continue;
                }
                let beta = Branch::PAPER[arm].elbow_sign() * beta_abs;
                let (sb, cb) = beta.sin_cos();
                let theta2 = reach_angle - (l * sb).atan2(a2 + l * cb);
                let theta3 = beta + geo.forearm_angle;
                let mut q = [[0.0; 6]; 2];
                for t in &mut q {
                    t[0] = wrap(theta1 - dh[0].offset);
                    t[1] = wrap(theta2 - dh[1].offset);
                    t[2] = wrap(theta3 - dh[2].offset);
                }
                self.reject(&mut alive, arm, &q, 0..3);
                if alive & pair & self.limited_mask == 0 {
                    continue;
                }
                // R03 = R01 * Rz(theta2 + theta3) Rx(pi/2), with R01 = Rz(theta1) Rx(pi/2).
                let (s23, c23) = (theta2 + theta3).sin_cos();
                #[rustfmt::skip]
                let r03 = Matrix3::new(
                    c1 * c23, s1, c1 * s23,
                    s1 * c23, -c1, s1 * s23,
                    s23, 0.0, -c23,
                );
                let r36 = r03.transpose() * rot;
                let (r13, r23, r33) = (r36[(0, 2)], r36[(1, 2)], r36[(2, 2)]);
                let s5 = r13.hypot(r23);
                let wrist_singular = s5 < tol::WRIST_SINGULAR;
                let theta4 = if wrist_singular { 0.0 } else { r23.atan2(r13) };
                let theta5 = s5.atan2(r33);
                let theta6 = if self.need6 {
                    let (s4, c4) = theta4.sin_cos();
                    let (s5v, c5v) = theta5.sin_cos();
                    // R35 = Rz(t4) Rx(-pi/2) Rz(t5) Rx(pi/2)
                    #[rustfmt::skip]
                    let r35 = Matrix3::new(
                        c4 * c5v, -s4, c4 * s5v,
                        s4 * c5v, c4, s4 * s5v,
                        -s5v, 0.0, c5v,
                    );
                    let r56 = r35.transpose() * r36;
                    r56[(1, 0)].atan2(r56[(0, 0)])
                } else {
                    0.0 // never tested: no limit set can reject joint 6
                };
                let wrist = [[theta4, theta5, theta6], [theta4 + PI, -theta5, theta6 + PI]];
                for w in 0..2 {
                    for i in 3..6 {
                        q[w][i] = wrap(wrist[w][i - 3] - dh[i].offset);
                    }
                }
                self.reject(&mut alive, arm, &q, 3..6);
            }
        }
        alive
    }

    /// Clears the limited bits of arm `arm` (noflip `q[0]`, flip `q[1]`) whose joints `joints` fail.
    fn reject(&self, alive: &mut u32, arm: usize, q: &[Joints; 2], joints: std::ops::Range<usize>) {
        for ch in &self.limited {
            for (w, b) in [arm, arm + 4].into_iter().enumerate() {
                let bit = 1u32 << (8 * ch.slot + b);
                if *alive & bit != 0 && !joints.clone().all(|i| ch.joint_ok(i, q[w][i])) {
                    *alive &= !bit;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{ik, Pose};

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
                            want |= super::super::bit(set, b);
                        }
                    }
                }
            }
            assert_eq!(got, want, "pose {xyz:?} {rpy:?}");
        }
    }
}
