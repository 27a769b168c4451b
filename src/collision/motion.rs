//! The continuous motion certificate: conservative advancement over a joint-space motion.
//!
//! # The bound
//! A point `p` of a body carried by joints `1..=k` moves, when joint `j` turns by `dq_j`, by at
//! most `|dq_j| * dist(p, axis_j)`; over any motion in which joint `j` travels at most `delta_j`
//! (its total variation, counting back and forth), every point of the body moves at most
//!
//! `M = sum_{j <= k} delta_j * R_j`,
//!
//! where `R_j` is an upper bound, valid at every joint vector, on the distance from joint `j`'s
//! axis to any point of the body's shapes: exact for the body's own joint (the largest distance
//! of a vertex, box corner or sphere, computed once in the body's frame), and for an earlier
//! joint `j` the distance of joint `j + 1`'s origin from `j`'s axis plus the chain's lengths from
//! there to the body plus the body's extent about its frame. For two robot bodies on chain bodies
//! `ka < kb`, the joints `1..=ka` move both rigidly, so only joints `ka + 1 ..= kb` count, with the
//! reach of the body on `kb`. Scene objects do not move.
//!
//! A pair at distance at least `l` (metres, a lower bound: the bounding boxes' distance, or a
//! computed distance less its GJK slack `tol::DISTANCE_SLACK_ABS + tol::DISTANCE_SLACK_REL * d`,
//! since GJK may stop a little above the true distance; capsules and spheres have a closed form;
//! while the parts' convex hulls keep the clearance the computed distance is the hulls' (GJK on
//! the hulls, a lower bound on the meshes' distance and equal to it for convex meshes), and the
//! meshes' own narrow phase runs only where the hulls come within the clearance)
//! at parameter `s` therefore stays at distance at least
//! `l - M(s, s')` until `s'`; it keeps its clearance `c` while `M(s, s') <= l - c`. The
//! certificate evaluates the motion at `s = 0`, advances every pair to the largest `s'` its bound
//! allows, evaluates again at the smallest of them (only the pairs whose horizon it reached), and
//! so on to `s = 1`:
//! - [`MotionStatus::Clear`]: every point of the motion keeps every clearance, proven by the bound;
//! - [`MotionStatus::Collides`]: an evaluated joint vector violates a clearance (its `s`, pair and
//!   distance);
//! - [`MotionStatus::NotCertified`]: a step fell below [`crate::tol::MOTION_MIN_STEP`] or the steps
//!   exceeded [`crate::tol::MAX_MOTION_STEPS`] (the motion runs along a clearance, or the bound
//!   is too loose there) and no joint vector probed just beyond (`s + 1e-9` .. `s + 1e-2`)
//!   violates (one that does makes it `Collides` there: conservative advancement approaches a
//!   contact without passing it): not clear. Callers treat it as not clear; it is never "probably clear".
//!
//! For a straight joint motion `q(s) = qa + s (qb - qa)` the travel over `[s, s']` is
//! `|qb_j - qa_j| (s' - s)` ([`Straight`]); a trajectory supplies its own `q(s)` and travel bound
//! ([`JointMotion`]); between two samples `dt` apart, `|qd_j| dt + a_max_j dt^2 / 2` bounds joint
//! `j`'s travel whatever happens between them ([`Checker::certify_step`] needs only the two
//! samples and that bound).

use rayon::prelude::*;

use super::checker::{violates, Check, Checker, PairDistance, Placement};
use crate::robot::Joints;
use crate::tol::MAX_MOTION_STEPS;
use crate::tol::{DISTANCE_SLACK_ABS, DISTANCE_SLACK_REL, MOTION_MIN_STEP};

/// A joint-space motion over the parameter `s` in `[0, 1]` with a bound on each joint's travel.
///
/// # Example
/// ```
/// use ikpath::collision::{JointMotion, Straight};
/// let m = Straight { from: [0.0; 6], to: [1.0, -2.0, 0.0, 0.0, 0.0, 0.0] };
/// assert_eq!(m.at(0.5)[1], -1.0);
/// assert_eq!(m.travel(0.25, 0.75)[1], 1.0);
/// ```
pub trait JointMotion: Sync {
    /// The joint vector at `s` (radians).
    fn at(&self, s: f64) -> Joints;
    /// Upper bounds on each joint's total travel (radians, counting back and forth) over
    /// `[s0, s1]`; non-decreasing in `s1` and zero for `s0 = s1`.
    fn travel(&self, s0: f64, s1: f64) -> [f64; 6];
}

/// The straight joint motion `q(s) = from + s (to - from)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Straight {
    /// At `s = 0`, radians.
    pub from: Joints,
    /// At `s = 1`, radians.
    pub to: Joints,
}

impl JointMotion for Straight {
    fn at(&self, s: f64) -> Joints {
        if s >= 1.0 {
            return self.to;
        }
        std::array::from_fn(|j| self.from[j] + s * (self.to[j] - self.from[j]))
    }

    fn travel(&self, s0: f64, s1: f64) -> [f64; 6] {
        let ds = (s1 - s0).max(0.0);
        std::array::from_fn(|j| (self.to[j] - self.from[j]).abs() * ds)
    }
}

/// Why a motion is not certified.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NotCertified {
    /// The step fell below [`crate::tol::MOTION_MIN_STEP`].
    StepFloor,
    /// More than [`crate::tol::MAX_MOTION_STEPS`] evaluations.
    StepCap,
    /// Two samples whose distances do not cover the travel between them
    /// ([`Checker::certify_step`], which cannot evaluate in between).
    Samples,
}

/// The outcome of a motion certificate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MotionStatus {
    /// Every point of the motion keeps every clearance. `closest` is the smallest margin bound met
    /// at the evaluated joint vectors (the pair, and its distance or the lower bound the
    /// certificate used); the certified guarantee is `margin >= 0` everywhere.
    Clear {
        /// The smallest margin met at evaluated joint vectors, if any pair is checked.
        closest: Option<PairDistance>,
    },
    /// The joint vector at `s` violates a clearance.
    Collides {
        /// Where, in `[0, 1]`.
        s: f64,
        /// The violating pair and its distance.
        at: PairDistance,
    },
    /// Not proven clear (treat as not clear).
    NotCertified {
        /// Where the certificate stopped.
        s: f64,
        /// Why.
        reason: NotCertified,
        /// The pair that limited the step, with its distance bound there.
        at: Option<PairDistance>,
    },
}

/// A motion certificate: the status and what it cost.
///
/// # Example
/// ```
/// use ikpath::{collision::{Checker, MotionStatus}, geometry::RobotGeometry, robot::Robot, scene::Scene};
/// let c = Checker::new(&RobotGeometry::approximate(&Robot::akb_irv1()), &Scene::empty()).unwrap();
/// let m = c.certify_straight(&[0.0; 6], &[0.5, 0.2, 0.0, 0.0, 0.0, 0.0]);
/// assert!(m.is_clear() && m.points[0] == 0.0);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct MotionCertificate {
    /// The outcome.
    pub status: MotionStatus,
    /// The parameters `s` at which the motion was evaluated, increasing.
    pub points: Vec<f64>,
    /// How many narrow-phase distance queries it ran.
    pub exact_queries: usize,
}

impl MotionCertificate {
    /// Whether the motion is certified clear.
    pub fn is_clear(&self) -> bool {
        matches!(self.status, MotionStatus::Clear { .. })
    }
}

impl Checker {
    /// Certifies the straight joint motion from `from` to `to` (radians): [`Checker::certify`] on
    /// [`Straight`].
    ///
    /// # Example
    /// ```
    /// use ikpath::{collision::{Checker, MotionStatus}, geometry::RobotGeometry, robot::Robot, scene::Scene};
    /// let scene = Scene::from_toml_str("[[object]]\nname = \"post\"\ncylinder = { radius = 0.05, length = 1.0 }\n\
    ///     pose = [0.45, 0, 0.5, 0, 0, 0]\n", "cell.toml".as_ref()).unwrap();
    /// let c = Checker::new(&RobotGeometry::approximate(&Robot::akb_irv1()), &scene).unwrap();
    /// // both ends clear, the swing between them passes through the post
    /// let m = c.certify_straight(&[1.5, 0.0, 0.0, 0.0, 0.0, 0.0], &[-1.5, 0.0, 0.0, 0.0, 0.0, 0.0]);
    /// assert!(matches!(m.status, MotionStatus::Collides { .. }));
    /// ```
    pub fn certify_straight(&self, from: &Joints, to: &Joints) -> MotionCertificate {
        self.certify(&Straight { from: *from, to: *to })
    }

    /// Certifies a motion by conservative advancement (the bound is in this module's docs).
    ///
    /// # Complexity
    /// One evaluation per step; a step is as long as the closest pair's distance over its motion
    /// bound allows. Pairs far from everything are evaluated once.
    ///
    /// # Example
    /// ```
    /// use ikpath::{collision::{Checker, Straight}, geometry::RobotGeometry, robot::Robot, scene::Scene};
    /// let c = Checker::new(&RobotGeometry::approximate(&Robot::akb_irv1()), &Scene::empty()).unwrap();
    /// assert!(c.certify(&Straight { from: [0.0; 6], to: [0.0, 0.0, 0.0, 3.0, 0.0, 0.0] }).is_clear());
    /// ```
    pub fn certify(&self, motion: &impl JointMotion) -> MotionCertificate {
        let n = self.checks.len();
        // the parameter up to which each check is proven clear (NaN: not yet evaluated)
        let mut safe = vec![f64::NAN; n];
        let mut points = Vec::new();
        let mut exact = 0usize;
        let mut closest: Option<PairDistance> = None;
        let mut s = 0.0f64;
        loop {
            points.push(s);
            let placed = self.place(&motion.at(s));
            let rest = motion.travel(s, 1.0);
            for (k, c) in self.checks.iter().enumerate() {
                // a check proven clear to within the step floor of `s` is evaluated again here:
                // left alone, it would be the next step's limit, a step below the floor
                if safe[k] > s + MOTION_MIN_STEP {
                    continue;
                }
                let to_end = c.required + bound(c, &rest);
                let d = match self.motion_distance(&placed, c, to_end, &mut exact) {
                    Lower::Beyond => {
                        safe[k] = f64::INFINITY;
                        continue;
                    }
                    Lower::Exact(d) => d,
                };
                if violates(d, c.required) {
                    let at = PairDistance {
                        pair: c.pair,
                        distance: d,
                        required: c.required,
                    };
                    return MotionCertificate {
                        status: MotionStatus::Collides { s, at },
                        points,
                        exact_queries: exact,
                    };
                }
                let cand = PairDistance {
                    pair: c.pair,
                    distance: d,
                    required: c.required,
                };
                if closest.map_or(true, |b| cand.margin() < b.margin()) {
                    closest = Some(cand);
                }
                safe[k] = advance(motion, c, s, lower(d) - c.required);
            }
            if s >= 1.0 {
                break;
            }
            let (next, limiting) =
                safe.iter().enumerate().fold(
                    (f64::INFINITY, None),
                    |(m, who), (k, &v)| if v < m { (v, Some(k)) } else { (m, who) },
                );
            if next > 1.0 {
                break;
            }
            let stop = if next - s < MOTION_MIN_STEP {
                Some(NotCertified::StepFloor)
            } else if points.len() >= MAX_MOTION_STEPS {
                Some(NotCertified::StepCap)
            } else {
                None
            };
            if let Some(reason) = stop {
                // conservative advancement creeps up on a contact without passing it: look just
                // beyond for a joint vector that violates
                for probe in PROBES {
                    let t = s + probe;
                    if t > 1.0 {
                        break;
                    }
                    points.push(t);
                    if let Some(at) = self.first_violation(&self.place(&motion.at(t))) {
                        return MotionCertificate {
                            status: MotionStatus::Collides { s: t, at },
                            points,
                            exact_queries: exact,
                        };
                    }
                }
                let at = limiting.map(|k| {
                    let c = &self.checks[k];
                    PairDistance {
                        pair: c.pair,
                        distance: self.distance(&placed, c),
                        required: c.required,
                    }
                });
                return MotionCertificate {
                    status: MotionStatus::NotCertified { s, reason, at },
                    points,
                    exact_queries: exact,
                };
            }
            s = next.min(1.0);
        }
        MotionCertificate {
            status: MotionStatus::Clear { closest },
            points,
            exact_queries: exact,
        }
    }

    /// One check's distance at a placement: beyond `enough` (strictly), or a distance: the broad
    /// phase first; then, when the convex hulls keep the clearance, the hulls' distance (a lower
    /// bound on the meshes', equal to it for convex meshes), else the narrow phase's exact one.
    fn motion_distance(&self, at: &Placement, c: &Check, enough: f64, exact: &mut usize) -> Lower {
        // GJK may stop a little above the distance: "beyond" must hold with that slack
        let wide = enough + slack(enough);
        if self.beyond(at, c, wide) {
            return Lower::Beyond;
        }
        if let Some(h) = self.hull_distance(at, c) {
            if !violates(h, c.required) {
                return if h > wide { Lower::Beyond } else { Lower::Exact(h) };
            }
        }
        *exact += 1;
        match self.distance_within(at, c, wide) {
            Some(d) => Lower::Exact(d),
            None => Lower::Beyond,
        }
    }

    /// Certifies the motion between two joint vectors (samples of a trajectory) from the two ends
    /// alone, given an upper bound `travel` on each joint's travel between them (radians; for
    /// samples `dt` apart, `|qd_j| dt + a_max_j dt^2 / 2` from the first sample's velocity and the
    /// acceleration limit). With distance bounds `la`, `lb` at the two ends and the pair's motion
    /// bound `M` over the interval, every point between keeps at least `max((la + lb - M) / 2,
    /// la - M, lb - M)`; the motion is clear when that exceeds the clearance for every pair. It
    /// cannot evaluate in between: where the bound is too loose it answers `NotCertified`
    /// (`Samples`), and a caller that can evaluate its motion between the samples uses
    /// [`Checker::certify`] instead.
    ///
    /// # Example
    /// ```
    /// use ikpath::{collision::Checker, geometry::RobotGeometry, robot::Robot, scene::Scene};
    /// let c = Checker::new(&RobotGeometry::approximate(&Robot::akb_irv1()), &Scene::empty()).unwrap();
    /// let m = c.certify_step(&[0.0; 6], &[0.001, 0.0, 0.0, 0.0, 0.0, 0.0], &[0.002, 0.0, 0.0, 0.0, 0.0, 0.0]);
    /// assert!(m.is_clear());
    /// ```
    pub fn certify_step(&self, qa: &Joints, qb: &Joints, travel: &[f64; 6]) -> MotionCertificate {
        let (pa, pb) = (self.place(qa), self.place(qb));
        let mut exact = 0usize;
        let mut closest: Option<PairDistance> = None;
        for c in &self.checks {
            let m = bound(c, travel);
            let enough = c.required + m;
            let ends = [
                self.motion_distance(&pa, c, enough, &mut exact),
                self.motion_distance(&pb, c, enough, &mut exact),
            ];
            if ends.iter().any(|e| matches!(e, Lower::Beyond)) {
                // one end is farther than the clearance plus the whole motion bound
                continue;
            }
            let [da, db] = ends.map(|e| match e {
                Lower::Exact(d) => d,
                Lower::Beyond => f64::INFINITY,
            });
            for (s, l) in [(0.0, da), (1.0, db)] {
                if violates(l, c.required) {
                    return MotionCertificate {
                        status: MotionStatus::Collides {
                            s,
                            at: PairDistance {
                                pair: c.pair,
                                distance: l,
                                required: c.required,
                            },
                        },
                        points: vec![0.0, 1.0],
                        exact_queries: exact,
                    };
                }
            }
            let (la, lb) = (lower(da), lower(db));
            let between = ((la + lb - m) / 2.0).max(la - m).max(lb - m);
            let cand = PairDistance {
                pair: c.pair,
                distance: between,
                required: c.required,
            };
            if between.is_nan() || between <= c.required {
                return MotionCertificate {
                    status: MotionStatus::NotCertified {
                        s: 0.0,
                        reason: NotCertified::Samples,
                        at: Some(cand),
                    },
                    points: vec![0.0, 1.0],
                    exact_queries: exact,
                };
            }
            if closest.map_or(true, |b| cand.margin() < b.margin()) {
                closest = Some(cand);
            }
        }
        MotionCertificate {
            status: MotionStatus::Clear { closest },
            points: vec![0.0, 1.0],
            exact_queries: exact,
        }
    }

    /// [`Checker::certify_straight`] for many motions, in parallel (rayon).
    ///
    /// # Example
    /// ```
    /// use ikpath::{collision::Checker, geometry::RobotGeometry, robot::Robot, scene::Scene};
    /// let c = Checker::new(&RobotGeometry::approximate(&Robot::akb_irv1()), &Scene::empty()).unwrap();
    /// let m = c.certify_all(&[([0.0; 6], [0.1; 6]), ([0.1; 6], [0.2; 6])]);
    /// assert!(m.iter().all(|m| m.is_clear()));
    /// ```
    pub fn certify_all(&self, motions: &[(Joints, Joints)]) -> Vec<MotionCertificate> {
        motions
            .par_iter()
            .with_min_len(16)
            .map(|(a, b)| self.certify_straight(a, b))
            .collect()
    }
}

/// A distance as the certificate needs it.
enum Lower {
    /// Farther than asked (strictly).
    Beyond,
    /// Exactly this (metres).
    Exact(f64),
}

/// Where a stalled certificate looks for a violation beyond its last point (steps in `s`).
const PROBES: [f64; 8] = [1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2];

/// The GJK slack of a distance ([`crate::tol::DISTANCE_SLACK_ABS`]).
fn slack(d: f64) -> f64 {
    DISTANCE_SLACK_ABS + DISTANCE_SLACK_REL * d.abs()
}

/// A computed distance as a certain lower bound: less its GJK slack.
fn lower(d: f64) -> f64 {
    d - slack(d)
}

/// The motion bound of one check for per-joint travels, metres.
fn bound(c: &Check, travel: &[f64; 6]) -> f64 {
    (0..6).map(|j| travel[j] * c.weight[j]).sum()
}

/// The largest `s'` (possibly beyond 1) with `bound(travel(s, s')) <= margin`.
fn advance(motion: &impl JointMotion, c: &Check, s: f64, margin: f64) -> f64 {
    if margin <= 0.0 {
        return s;
    }
    // the bound's rate at the start, assuming a bound linear in s' - s (exact for Straight)
    let unit = bound(c, &motion.travel(s, 1.0));
    if unit <= 0.0 {
        return f64::INFINITY;
    }
    let guess = s + margin / unit * (1.0 - s);
    if guess >= 1.0 {
        // nothing between s and 1 exceeds the margin when the travel to 1 is within it
        return if unit <= margin { f64::INFINITY } else { 1.0 };
    }
    if bound(c, &motion.travel(s, guess)) <= margin {
        return guess;
    }
    // a travel bound growing faster than linearly: bisect for the largest s' within the margin
    let (mut lo, mut hi) = (s, guess);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if bound(c, &motion.travel(s, mid)) <= margin {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}
