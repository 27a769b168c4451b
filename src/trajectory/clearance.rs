//! Verification of a trajectory against the scene of a cell: on every output sample and between
//! every two consecutive samples, so that no collision hides between them.
//!
//! - **Samples**: the checker's pose query ([`Checker::clearance`]) at each sample gives the pair
//!   with the smallest margin (distance less its required clearance) and its exact distance; the
//!   sample whose margin is smallest gives `min_clearance` (that pair's distance, metres), its
//!   pair and its time. A sample that violates a clearance fails the check.
//! - **Between samples** `t_k` and `t_k+1 = t_k + dt`: joint `j` travels at most
//!   `|qd_j(t_k)| dt + a_j dt^2 / 2` in between, with `a_j` the acceleration limit scaled by the
//!   largest acceleration ratio the rate checks found (at least 1) and the rate slack
//!   [`crate::tol::TRAJECTORY_RATE_SLACK`]; the two-sample certificate ([`Checker::certify_step`])
//!   proves the interval clear from the two samples and that bound. Where it is too loose (close to
//!   an obstacle), the interval is certified on the trajectory itself by conservative advancement
//!   ([`Checker::certify`], evaluating the trajectory in between with the same bound from each
//!   evaluated state). An interval that collides, or cannot be certified, fails the check.
//!
//! Intervals are checked in parallel (rayon); the result is the same whatever the thread count.

use rayon::prelude::*;

use super::joint_trajectory::Trajectory;
use super::sample::Sample;
use super::summary::{Check, Failure};
use crate::collision::{Checker, JointMotion, MotionStatus, PairDistance};
use crate::robot::Joints;
use crate::tol;

/// What the scene check found.
#[derive(Debug, Clone, PartialEq)]
pub struct ClearanceCheck {
    /// Every sample and every interval keeps every clearance.
    pub ok: bool,
    /// The smallest-margin pair over the samples: its distance (metres), names and time (seconds);
    /// `None` when nothing is checked.
    pub min: Option<(f64, [String; 2], f64)>,
    /// The first failure (time order), if any.
    pub failure: Option<Failure>,
}

/// The trajectory between two samples, over `s` in `[0, 1]`, with the travel bound of the module
/// docs from each evaluated state.
struct Between<'a> {
    trajectory: &'a Trajectory,
    t0: f64,
    dt: f64,
    acceleration: [f64; 6],
}

impl JointMotion for Between<'_> {
    fn at(&self, s: f64) -> Joints {
        self.trajectory.sample(self.t0 + s * self.dt).0
    }

    fn travel(&self, s0: f64, s1: f64) -> [f64; 6] {
        let tau = (s1 - s0).max(0.0) * self.dt;
        let (_, qd, _) = self.trajectory.sample(self.t0 + s0 * self.dt);
        std::array::from_fn(|j| qd[j].abs() * tau + 0.5 * self.acceleration[j] * tau * tau)
    }
}

/// Checks `samples` of `trajectory` and the motion between them against `checker` (module docs);
/// `acceleration` is the bound on each joint's acceleration magnitude, rad/s^2.
///
/// # Complexity
/// One pose query per sample and one two-sample certificate per interval (a conservative
/// advancement where that is too loose), in parallel.
///
/// # Example
/// ```
/// use ikpath::{collision::Checker, execute::plan_path, geometry::RobotGeometry, path::experiments::experiment, scene::Scene};
/// use ikpath::{plan::PlanOptions, robot::{LimitSet, Robot}, trajectory};
/// let (robot, path) = (Robot::preset("abb-irb2400-10").unwrap(), experiment(3, 20).unwrap());
/// let o = PlanOptions { limits: LimitSet::Table1, ..Default::default() };
/// let p = plan_path(&robot, &path, &o).unwrap();
/// let t = trajectory::from_plan(&robot, LimitSet::Table1, &path, &p, &o.settings(&robot, &path).unwrap(),
///     &trajectory::Settings::default()).unwrap();
/// // a post standing where the tool starts: the trajectory begins inside it
/// let x = path.poses()[0].position;
/// let post = format!("[[object]]\nname = \"post\"\nbox = [0.05, 0.05, 0.05]\npose = [{}, {}, {}, 0, 0, 0]\n", x[0], x[1], x[2]);
/// let scene = Scene::from_toml_str(&post, "cell.toml".as_ref()).unwrap();
/// let c = Checker::new(&RobotGeometry::approximate(&robot), &scene).unwrap();
/// let check = trajectory::check_clearance(&t, &t.samples().unwrap(), &c, robot.max_acceleration().unwrap());
/// assert!(!check.ok);
/// assert_eq!(check.min.unwrap().0, 0.0);
/// assert!(check.failure.unwrap().message.starts_with("t = 0.000000 s"));
/// ```
pub fn check(
    trajectory: &Trajectory,
    samples: &[Sample],
    checker: &Checker,
    acceleration: &[f64; 6],
) -> ClearanceCheck {
    let ratio = trajectory.summary().verified.max_acceleration_ratio;
    let a: [f64; 6] = std::array::from_fn(|j| acceleration[j] * ratio[j].max(1.0) * (1.0 + tol::TRAJECTORY_RATE_SLACK));
    let poses: Vec<Option<PairDistance>> = samples
        .par_iter()
        .with_min_len(32)
        .map(|s| {
            let c = checker.clearance(&s.q);
            c.closest
        })
        .collect();
    // failures as (time, message); the earliest is reported
    let mut failures: Vec<(f64, String)> = Vec::new();
    let names = |p: &PairDistance| {
        let (x, y) = checker.pair_names(p.pair);
        [x.to_string(), y.to_string()]
    };
    let mut min: Option<(f64, f64, [String; 2], f64)> = None;
    for (s, c) in samples.iter().zip(&poses) {
        if let Some(c) = c {
            if c.violates() {
                let [x, y] = names(c);
                failures.push((
                    s.time,
                    format!(
                        "{x} and {y} at {:.6} m, less than their clearance {:.6} m",
                        c.distance, c.required
                    ),
                ));
            }
            if min.as_ref().map_or(true, |m| c.margin() < m.0) {
                min = Some((c.margin(), c.distance, names(c), s.time));
            }
        }
    }
    let intervals: Vec<Option<(f64, String)>> = samples
        .par_windows(2)
        .with_min_len(16)
        .map(|w| {
            let (sa, sb) = (&w[0], &w[1]);
            let dt = sb.time - sa.time;
            let travel = std::array::from_fn(|j| sa.qd[j].abs() * dt + 0.5 * a[j] * dt * dt);
            if checker.certify_step(&sa.q, &sb.q, &travel).is_clear() {
                return None;
            }
            let between = Between {
                trajectory,
                t0: sa.time,
                dt,
                acceleration: a,
            };
            let m = checker.certify(&between);
            let say = |p: &PairDistance| {
                let (x, y) = checker.pair_names(p.pair);
                format!("{x} and {y} at {:.6} m (clearance {:.6} m)", p.distance, p.required)
            };
            match m.status {
                MotionStatus::Clear { .. } => None,
                MotionStatus::Collides { s, at } => Some((sa.time + s * dt, format!("between samples: {}", say(&at)))),
                MotionStatus::NotCertified { s, at, .. } => Some((
                    sa.time + s * dt,
                    format!(
                        "between samples: not certified clear{}",
                        at.map_or(String::new(), |p| format!(" near {}", say(&p)))
                    ),
                )),
            }
        })
        .collect();
    failures.extend(intervals.into_iter().flatten());
    let failure = failures
        .into_iter()
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(t, message)| Failure {
            check: Check::Collision,
            message: format!("t = {t:.6} s ({}): {message}", trajectory.segment_at(t)),
        });
    ClearanceCheck {
        ok: failure.is_none(),
        min: min.map(|(_, d, pair, t)| (d, pair, t)),
        failure,
    }
}
