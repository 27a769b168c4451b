//! The geometric joint path of a tracking segment: a C2 cubic spline `q(s)` through the segment's
//! joint vectors, refined until the tool follows the Cartesian path.
//!
//! **Parameter.** `s` is the chord length in joint space: `s_{k+1} - s_k = |q_{k+1} - q_k|` (Euclidean
//! norm over the six joints, radians). Unlike the tool point's arc length it is defined for a pure
//! reorientation (the tool point fixed, the wrist turning), and unlike the waypoint index it follows
//! the waypoints' spacing, so `|dq/ds|` is close to 1 everywhere: the time parameterisation's
//! `sdot^2` is then on the scale of a joint speed squared, and no stretch of the path is singular in
//! `s` (near a kinematic singularity the joints move fast while the tool barely moves, which an
//! arc-length parameter would turn into huge `dq/ds`). Consecutive identical joint vectors (repeated
//! waypoints, a zero-length stretch) are one knot; a segment whose joint vectors are all identical
//! is a single point with `s_end = 0`.
//!
//! **Spline.** Not-a-knot C2 cubic ([`spline`]): `q'` and `q''` are continuous, `q'''` is piecewise
//! constant. That is what the time parameterisation needs: joint acceleration
//! `q' sddot + q'' sdot^2` is continuous when `sddot` is, and joint jerk
//! `q' sdddot + 3 q'' sdot sddot + q''' sdot^3` is bounded (it jumps at knots, like the jerk of any
//! jerk-limited motion). Being a polynomial per knot interval, every derivative is exact and can be
//! bounded in closed form between samples.
//!
//! **Deviation.** Between consecutive poses the Cartesian path is linear in position and slerp in
//! orientation ([`segment_deviation`]). The spline's tool pose is checked by true FK at
//! [`tol::DEVIATION_SAMPLES`] interior points of every knot interval; where it deviates by more than
//! `(1 - tol::DEVIATION_SAMPLING_MARGIN)` of the [`DeviationBound`], the IK solution of the pose half
//! way along that piece of the Cartesian path is inserted (the branch of the neighbours, each joint
//! the `2 pi` copy nearest to them) and the spline is refitted, until every interval passes or the
//! caps [`tol::PATH_MAX_BISECTIONS`] / [`tol::PATH_MAX_INSERTIONS`] are reached. Not converging is a
//! status ([`DeviationReport::within_bound`]), not an error.

mod deviation;
pub(crate) mod spline;

use std::sync::Arc;

pub(crate) use deviation::deviation_at;
pub use deviation::{interpolate_pose, segment_deviation};
use spline::{eval_poly, Piece};

use crate::error::{check_finite, Error, Result};
use crate::kinematics::{fk, ik, Branch, Pose};
use crate::robot::{Joints, Robot};
use crate::tol;

/// How far the tool may leave the Cartesian path between waypoints.
///
/// # Example
/// ```
/// let d = ikpath::trajectory::DeviationBound::default();
/// assert_eq!((d.position, d.orientation), (1e-3, 5e-3));
/// assert!(d.validate().is_ok());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeviationBound {
    /// Distance of the tool point from the path, metres (> 0).
    pub position: f64,
    /// Rotation angle of the tool from the path's orientation, radians (> 0).
    pub orientation: f64,
}

impl Default for DeviationBound {
    /// 1 mm and 5 mrad.
    fn default() -> Self {
        DeviationBound {
            position: 1e-3,
            orientation: 5e-3,
        }
    }
}

impl DeviationBound {
    /// Checks both fields.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming `deviation.position` or `deviation.orientation` when it is not
    /// a positive finite number.
    ///
    /// # Example
    /// ```
    /// use ikpath::trajectory::DeviationBound;
    /// let e = DeviationBound { position: 0.0, orientation: 1e-3 }.validate().unwrap_err();
    /// assert!(e.to_string().contains("deviation.position"));
    /// ```
    pub fn validate(&self) -> Result<()> {
        for (field, v) in [
            ("deviation.position", self.position),
            ("deviation.orientation", self.orientation),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::invalid_setting(field, v, "must be a positive finite number"));
            }
        }
        Ok(())
    }
}

/// The joint path and its derivatives with respect to `s` at one parameter value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathPoint {
    /// `q(s)`, radians.
    pub q: Joints,
    /// `dq/ds` (radians per unit of `s`; `s` is itself in radians of joint-space chord).
    pub dq: Joints,
    /// `d2q/ds2`.
    pub ddq: Joints,
    /// `d3q/ds3` (piecewise constant; at a knot, the value of the interval that starts there).
    pub dddq: Joints,
}

/// What the deviation check found on the final joint path (sampled by FK, see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeviationReport {
    /// Largest sampled distance of the tool point from the Cartesian path, metres.
    pub max_position: f64,
    /// Largest sampled rotation angle from the Cartesian path's orientation, radians.
    pub max_orientation: f64,
    /// IK solutions inserted between the input waypoints.
    pub inserted: usize,
    /// Whether every knot interval passed the check (false: an insertion cap was reached).
    pub within_bound: bool,
}

/// A C2 geometric joint path `q(s)`, `s` in `[0, s_end]`, through the joint vectors of one tracking
/// segment (see the module docs for the parameter, the spline and the deviation refinement). Cheap
/// to clone (shared data).
#[derive(Debug, Clone)]
pub struct JointPath {
    data: Arc<Data>,
}

#[derive(Debug)]
struct Data {
    /// Knot parameters, strictly increasing, `knots[0] = 0`.
    knots: Vec<f64>,
    /// One cubic per knot interval (empty for a single point).
    pieces: Vec<Piece>,
    /// `q` at `s = 0`.
    start: Joints,
    waypoint_s: Vec<f64>,
    report: DeviationReport,
}

/// A knot under construction: its joint vector, where it sits on the Cartesian path (`g = j + lambda`
/// on the piece from pose `j` to pose `j + 1`; a merged run of identical waypoints enters at its
/// first index and leaves at its last), the branches it lies on and its bisection depth.
#[derive(Debug, Clone, Copy)]
struct Knot {
    q: Joints,
    g_in: f64,
    g_out: f64,
    branches: u8,
    depth: u32,
}

impl JointPath {
    /// The joint path through `joints[i]` (the IK solutions of `poses[i]` on one branch, in order),
    /// refined until the tool stays within `deviation` of the Cartesian path (see the module docs).
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] when `poses` and `joints` differ in length or are empty (field
    /// `joints`), when FK of `joints[i]` is not `poses[i]` (field `joints[i]`, beyond
    /// [`tol::PATH_WAYPOINT_POSITION`] / [`tol::PATH_WAYPOINT_ROTATION`]), or for a bad
    /// `deviation`; [`Error::NonFinite`] for a NaN joint value.
    ///
    /// # Complexity
    /// `O(n)` spline fits and `O(n * DEVIATION_SAMPLES)` FK evaluations per refinement pass; a pass is
    /// repeated while it inserts points (usually once or twice).
    ///
    /// # Example
    /// ```
    /// use ikpath::{robot::Robot, kinematics::fk};
    /// use ikpath::trajectory::{DeviationBound, JointPath};
    /// let robot = Robot::akb_irv1();
    /// let joints = [[0.0, 0.1, -0.2, 0.3, 0.5, 0.0], [0.02, 0.1, -0.2, 0.3, 0.5, 0.01]];
    /// let poses: Vec<_> = joints.iter().map(|q| fk(&robot, q).unwrap()).collect();
    /// let path = JointPath::through(&robot, &poses, &joints, &DeviationBound::default()).unwrap();
    /// assert!((path.s_end() - 0.02f64.hypot(0.01)).abs() < 1e-12 || path.deviation().inserted > 0);
    /// assert!(path.deviation().within_bound);
    /// assert_eq!(path.waypoint_s().len(), 2);
    /// ```
    pub fn through(robot: &Robot, poses: &[Pose], joints: &[Joints], deviation: &DeviationBound) -> Result<JointPath> {
        deviation.validate()?;
        if joints.is_empty() || joints.len() != poses.len() {
            return Err(Error::invalid_setting(
                "joints",
                format!("{} joint vectors for {} poses", joints.len(), poses.len()),
                "need one joint vector per pose, at least one",
            ));
        }
        for (i, (q, pose)) in joints.iter().zip(poses).enumerate() {
            check_finite(&format!("joints[{i}]"), q)?;
            let (dp, dr) = fk(robot, q)?.distance(pose);
            if !(dp <= tol::PATH_WAYPOINT_POSITION && dr <= tol::PATH_WAYPOINT_ROTATION) {
                return Err(Error::invalid_setting(
                    format!("joints[{i}]"),
                    format!("{q:?}"),
                    format!("FK is {dp:.3e} m and {dr:.3e} rad from pose {i}"),
                ));
            }
        }
        let mut knots: Vec<Knot> = Vec::with_capacity(joints.len());
        let mut knot_of_waypoint = Vec::with_capacity(joints.len());
        for (i, q) in joints.iter().enumerate() {
            match knots.last_mut() {
                Some(k) if max_abs_diff(&k.q, q) <= tol::PATH_SAME_POINT => k.g_out = i as f64,
                _ => knots.push(Knot {
                    q: *q,
                    g_in: i as f64,
                    g_out: i as f64,
                    branches: branches_of(robot, q)?,
                    depth: 0,
                }),
            }
            knot_of_waypoint.push(knots.len() - 1);
        }
        let mut inserted = 0;
        let (knot_s, pieces, report) = loop {
            let s = chord_lengths(&knots);
            if knots.len() == 1 {
                let report = DeviationReport {
                    max_position: 0.0,
                    max_orientation: 0.0,
                    inserted,
                    within_bound: true,
                };
                break (s, Vec::new(), report);
            }
            let q: Vec<Joints> = knots.iter().map(|k| k.q).collect();
            let pieces = spline::fit(&s, &q);
            let check = check_deviation(robot, poses, &knots, &s, &pieces, deviation)?;
            let mut new_knots = Vec::with_capacity(knots.len() + check.failing.len());
            let mut added = 0;
            let mut next_failing = check.failing.iter().peekable();
            for k in 0..knots.len() {
                new_knots.push(knots[k]);
                if next_failing.next_if_eq(&&k).is_some() && inserted + added < tol::PATH_MAX_INSERTIONS {
                    let (a, b) = (&knots[k], &knots[k + 1]);
                    if a.depth.max(b.depth) < tol::PATH_MAX_BISECTIONS {
                        if let Some(knot) = midpoint_knot(robot, poses, a, b)? {
                            new_knots.push(knot);
                            added += 1;
                        }
                    }
                }
            }
            if added == 0 {
                let report = DeviationReport {
                    max_position: check.max_position,
                    max_orientation: check.max_orientation,
                    inserted,
                    within_bound: check.failing.is_empty(),
                };
                break (s, pieces, report);
            }
            inserted += added;
            knots = new_knots;
            knot_of_waypoint.clear();
            for (k, knot) in knots.iter().enumerate() {
                if knot.depth == 0 {
                    for _ in knot.g_in as usize..=knot.g_out as usize {
                        knot_of_waypoint.push(k);
                    }
                }
            }
        };
        let waypoint_s = knot_of_waypoint.iter().map(|&k| knot_s[k]).collect();
        Ok(JointPath {
            data: Arc::new(Data {
                start: knots[0].q,
                knots: knot_s,
                pieces,
                waypoint_s,
                report,
            }),
        })
    }

    /// The parameter at the end, `s_end >= 0` (0 for a single point).
    pub fn s_end(&self) -> f64 {
        *self.data.knots.last().expect("a joint path has at least one knot")
    }

    /// `q` and its first three derivatives at `s`, clamped to `[0, s_end]`.
    ///
    /// # Complexity
    /// `O(log n)` (binary search of the knot interval).
    ///
    /// # Example
    /// ```
    /// use ikpath::{robot::Robot, kinematics::fk};
    /// use ikpath::trajectory::{DeviationBound, JointPath};
    /// let robot = Robot::akb_irv1();
    /// let joints = [[0.0, 0.1, -0.2, 0.3, 0.5, 0.0], [0.01, 0.1, -0.2, 0.3, 0.5, 0.0]];
    /// let poses: Vec<_> = joints.iter().map(|q| fk(&robot, q).unwrap()).collect();
    /// let path = JointPath::through(&robot, &poses, &joints, &Default::default()).unwrap();
    /// let end = path.eval(path.s_end());
    /// assert!((end.q[0] - 0.01).abs() < 1e-12);
    /// assert!((end.dq[0] - 1.0).abs() < 1e-6); // the chord parameter: |dq/ds| = 1 on a straight path
    /// ```
    pub fn eval(&self, s: f64) -> PathPoint {
        match self.piece_at(s) {
            None => PathPoint {
                q: self.data.start,
                dq: [0.0; 6],
                ddq: [0.0; 6],
                dddq: [0.0; 6],
            },
            Some((k, t)) => {
                let mut p = PathPoint {
                    q: [0.0; 6],
                    dq: [0.0; 6],
                    ddq: [0.0; 6],
                    dddq: [0.0; 6],
                };
                for j in 0..6 {
                    let [a, b, c, d] = eval_poly(&self.data.pieces[k][j], t);
                    (p.q[j], p.dq[j], p.ddq[j], p.dddq[j]) = (a, b, c, d);
                }
                p
            }
        }
    }

    /// The parameter of each input waypoint (`len == joints.len()`, non-decreasing; repeated
    /// waypoints share one value).
    pub fn waypoint_s(&self) -> &[f64] {
        &self.data.waypoint_s
    }

    /// What the deviation refinement found.
    pub fn deviation(&self) -> &DeviationReport {
        &self.data.report
    }

    /// The knot parameters (strictly increasing, the first 0, the last `s_end`).
    pub fn knots(&self) -> &[f64] {
        &self.data.knots
    }

    /// Knot interval `k`'s cubic, per joint, in the offset `t = s - knots[k]`.
    pub(crate) fn piece(&self, k: usize) -> &Piece {
        &self.data.pieces[k]
    }

    /// The knot interval holding `s` (clamped) and the offset into it; `None` for a single point.
    /// At an interior knot, the interval that starts there.
    pub(crate) fn piece_at(&self, s: f64) -> Option<(usize, f64)> {
        let d = &self.data;
        if d.pieces.is_empty() {
            return None;
        }
        let s = s.clamp(0.0, self.s_end());
        let k = d
            .knots
            .partition_point(|&x| x <= s)
            .saturating_sub(1)
            .min(d.pieces.len() - 1);
        Some((k, s - d.knots[k]))
    }
}

fn max_abs_diff(a: &Joints, b: &Joints) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

fn chord_lengths(knots: &[Knot]) -> Vec<f64> {
    let mut s = Vec::with_capacity(knots.len());
    let mut acc = 0.0;
    s.push(0.0);
    for w in knots.windows(2) {
        acc += w[0]
            .q
            .iter()
            .zip(&w[1].q)
            .map(|(a, b)| (a - b) * (a - b))
            .sum::<f64>()
            .sqrt();
        s.push(acc);
    }
    s
}

/// The joint vector `q` shifted joint by joint by the multiple of `2 pi` that brings it nearest `reference`.
fn unwrap_near(q: &Joints, reference: &Joints) -> Joints {
    let tau = 2.0 * std::f64::consts::PI;
    std::array::from_fn(|j| q[j] + tau * ((reference[j] - q[j]) / tau).round())
}

/// Bit mask of the branches whose IK solution at FK(q) is `q` modulo `2 pi`.
fn branches_of(robot: &Robot, q: &Joints) -> Result<u8> {
    let sols = ik(robot, &fk(robot, q)?)?;
    let mut mask = 0;
    for b in Branch::ALL {
        if let Some(sol) = sols.get(b) {
            if max_abs_diff(&unwrap_near(&sol.q, q), q) <= tol::PATH_BRANCH_MATCH {
                mask |= 1 << b.index();
            }
        }
    }
    Ok(mask)
}

/// The IK solution of the Cartesian path's pose half way between knots `a` and `b`, on their branch,
/// nearest to them; `None` when no branch of theirs reaches that pose.
fn midpoint_knot(robot: &Robot, poses: &[Pose], a: &Knot, b: &Knot) -> Result<Option<Knot>> {
    let g = 0.5 * (a.g_out + b.g_in);
    let j = (a.g_out as usize).min(poses.len() - 2);
    let pose = interpolate_pose(&poses[j], &poses[j + 1], g - j as f64);
    let reference: Joints = std::array::from_fn(|i| 0.5 * (a.q[i] + b.q[i]));
    let mut mask = a.branches & b.branches;
    if mask == 0 {
        mask = a.branches | b.branches;
    }
    if mask == 0 {
        mask = u8::MAX;
    }
    let sols = ik(robot, &pose)?;
    let mut best: Option<(f64, Joints)> = None;
    for br in Branch::ALL {
        if mask & (1 << br.index()) == 0 {
            continue;
        }
        if let Some(sol) = sols.get(br) {
            let q = unwrap_near(&sol.q, &reference);
            let d = max_abs_diff(&q, &reference);
            match best {
                Some((bd, _)) if bd <= d => {}
                _ => best = Some((d, q)),
            }
        }
    }
    let Some((_, q)) = best else { return Ok(None) };
    let mut branches = 0;
    for br in Branch::ALL {
        if let Some(sol) = sols.get(br) {
            if max_abs_diff(&unwrap_near(&sol.q, &q), &q) <= tol::PATH_BRANCH_MATCH {
                branches |= 1 << br.index();
            }
        }
    }
    Ok(Some(Knot {
        q,
        g_in: g,
        g_out: g,
        branches,
        depth: a.depth.max(b.depth) + 1,
    }))
}

struct DeviationCheck {
    max_position: f64,
    max_orientation: f64,
    /// Knot intervals (by left knot) that fail, increasing.
    failing: Vec<usize>,
}

fn check_deviation(
    robot: &Robot,
    poses: &[Pose],
    knots: &[Knot],
    s: &[f64],
    pieces: &[Piece],
    bound: &DeviationBound,
) -> Result<DeviationCheck> {
    let (pos_ok, rot_ok) = (
        bound.position * (1.0 - tol::DEVIATION_SAMPLING_MARGIN),
        bound.orientation * (1.0 - tol::DEVIATION_SAMPLING_MARGIN),
    );
    let mut out = DeviationCheck {
        max_position: 0.0,
        max_orientation: 0.0,
        failing: Vec::new(),
    };
    for (k, piece) in pieces.iter().enumerate() {
        let j = (knots[k].g_out as usize).min(poses.len() - 2);
        let h = s[k + 1] - s[k];
        let mut fails = false;
        for m in 1..=tol::DEVIATION_SAMPLES {
            let t = h * m as f64 / (tol::DEVIATION_SAMPLES + 1) as f64;
            let q: Joints = std::array::from_fn(|i| eval_poly(&piece[i], t)[0]);
            let (dp, dr) = segment_deviation(&poses[j], &poses[j + 1], &fk(robot, &q)?);
            out.max_position = out.max_position.max(dp);
            out.max_orientation = out.max_orientation.max(dr);
            fails |= dp > pos_ok || dr > rot_ok;
        }
        if fails {
            out.failing.push(k);
        }
    }
    Ok(out)
}
