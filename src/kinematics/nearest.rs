//! The IK solution nearest to a joint vector: what a controller continuing from its current joint
//! position wants out of the eight branches.
//!
//! Joint values are angles, so "nearest" is measured the way the joints can move. On a joint without
//! limits (a continuous joint) a solution value `v` and `v + 2 k pi` are the same position, and the
//! nearest copy is the one within `pi` of the reference. On a limited joint only the copies inside
//! the limits exist ([`super::expand_copies`]), and the distance is the plain difference.

use super::ik::{expand_copies, IkSolution, IkSolutions};
use crate::robot::{wrap, Joints, LimitSet, Robot};

/// Euclidean distance, radians, between a reference and a candidate, and the candidate as the joints
/// reach it: on wrap-aware joints the copy within `pi` of the reference.
fn measured(reference: &Joints, candidate: &Joints, wraps: &[bool; 6]) -> (f64, Joints) {
    let mut q = *candidate;
    let mut sum = 0.0;
    for i in 0..6 {
        let d = if wraps[i] {
            wrap(candidate[i] - reference[i])
        } else {
            candidate[i] - reference[i]
        };
        if wraps[i] {
            q[i] = reference[i] + d;
        }
        sum += d * d;
    }
    (sum.sqrt(), q)
}

impl IkSolutions {
    /// The solution nearest to the joint vector `q` (radians), every joint treated as continuous:
    /// each joint of each solution is taken at its copy `v + 2 k pi` nearest `q` (within `pi` of it),
    /// and the branch with the least Euclidean distance `sqrt(sum_i (v_i - q_i)^2)` wins; ties go to
    /// the lower branch index ([`crate::kinematics::Branch::index`]). The returned joint values are those copies,
    /// so they may lie outside `(-pi, pi]`: the motion from `q` to them is the shortest a continuous
    /// joint can make, and FK gives the same pose. Limits are not applied: see
    /// [`IkSolutions::nearest_within`].
    ///
    /// Returns `None` when no branch has a solution. A non-finite `q` gives a non-finite distance
    /// for every branch, and then `None` as well.
    ///
    /// # Complexity
    /// Constant: 8 branches x 6 joints.
    ///
    /// # Example
    /// ```
    /// use ikpath::{kinematics::{fk, ik}, robot::Robot};
    /// let robot = Robot::akb_irv1();
    /// let q = [0.2, 0.3, -0.4, 0.5, 0.6, 3.1];
    /// let sols = ik(&robot, &fk(&robot, &q).unwrap()).unwrap();
    /// // The controller sits one turn further on joint 6: the same pose, 2 pi away.
    /// let here = [0.2, 0.3, -0.4, 0.5, 0.6, 3.1 + 2.0 * std::f64::consts::PI];
    /// let near = sols.nearest(&here).unwrap();
    /// assert_eq!(near.branch.label(), "1");
    /// assert!((near.q[5] - here[5]).abs() < 1e-9); // joint 6 taken at the copy the controller is at
    /// ```
    pub fn nearest(&self, q: &Joints) -> Option<IkSolution> {
        let mut best: Option<(f64, IkSolution)> = None;
        for s in self.solutions.iter().flatten() {
            let (d, reached) = measured(q, &s.q, &[true; 6]);
            if d.is_finite() && best.map_or(true, |(b, _)| d < b) {
                best = Some((d, IkSolution { q: reached, ..*s }));
            }
        }
        best.map(|(_, s)| s)
    }

    /// The solution nearest to the joint vector `q` (radians) among those the robot can take under
    /// the limit set `set`: every branch's solution and its `2pi` copies inside the limits
    /// ([`super::expand_copies`]). The distance is Euclidean over the joints, the plain difference on
    /// limited joints and the short way round on unlimited ones (whose returned value is then the copy
    /// within `pi` of `q`, as in [`IkSolutions::nearest`]). Ties go to the lower branch index, then to
    /// the copy listed first by [`super::expand_copies`].
    ///
    /// Returns `None` when no branch has a solution inside the limits.
    ///
    /// # Complexity
    /// `O(8 * 3^k)` for `k` joints whose range is wider than `2pi` (in practice `k <= 2`).
    ///
    /// # Example
    /// ```
    /// use ikpath::{kinematics::{fk, ik}, robot::{LimitSet, Robot}};
    /// let robot = Robot::akb_irv1();
    /// let q = [0.2, 0.3, -0.4, 0.5, 0.6, 0.7];
    /// let sols = ik(&robot, &fk(&robot, &q).unwrap()).unwrap();
    /// let near = sols.nearest_within(&robot, LimitSet::Table1, &q).unwrap();
    /// assert_eq!(near.branch.label(), "1");
    /// assert!(near.q.iter().zip(q).all(|(a, b)| (a - b).abs() < 1e-9));
    /// assert!(robot.within_limits(&near.q, LimitSet::Table1));
    /// ```
    pub fn nearest_within(&self, robot: &Robot, set: LimitSet, q: &Joints) -> Option<IkSolution> {
        let wraps = robot.limits_for(set).map(|l| l.is_unbounded());
        let mut best: Option<(f64, IkSolution)> = None;
        for s in self.solutions.iter().flatten() {
            for copy in expand_copies(robot, set, &s.q) {
                let (d, reached) = measured(q, &copy, &wraps);
                if d.is_finite() && best.map_or(true, |(b, _)| d < b) {
                    best = Some((d, IkSolution { q: reached, ..*s }));
                }
            }
        }
        best.map(|(_, s)| s)
    }
}

#[cfg(test)]
mod tests {
    use std::f64::consts::PI;

    use super::*;
    use crate::kinematics::{fk, ik, Branch};
    use crate::robot::JointLimit;

    /// A small deterministic generator (xorshift), so the test needs no dependency.
    fn joints(seed: &mut u64, span: f64) -> Joints {
        std::array::from_fn(|_| {
            *seed ^= *seed << 13;
            *seed ^= *seed >> 7;
            *seed ^= *seed << 17;
            (*seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 * span - span
        })
    }

    fn wrapped_distance(a: &Joints, b: &Joints) -> f64 {
        (0..6).map(|i| wrap(b[i] - a[i]).powi(2)).sum::<f64>().sqrt()
    }

    #[test]
    fn nearest_is_the_minimum_over_branches_and_keeps_the_pose() {
        let robot = Robot::akb_irv1();
        let mut seed = 0x9e37_79b9_7f4a_7c15;
        for _ in 0..500 {
            let pose = fk(&robot, &joints(&mut seed, PI)).unwrap();
            let sols = ik(&robot, &pose).unwrap();
            let reference = joints(&mut seed, 3.0 * PI);
            let near = sols.nearest(&reference).unwrap();
            let best = wrapped_distance(&reference, &near.q);
            for s in sols.solutions.iter().flatten() {
                assert!(best <= wrapped_distance(&reference, &s.q) + 1e-12);
            }
            for (i, (v, r)) in near.q.iter().zip(reference).enumerate() {
                assert!((v - r).abs() <= PI + 1e-12, "joint {i} not the nearest copy");
            }
            let (dp, dr) = fk(&robot, &near.q).unwrap().distance(&pose);
            assert!(dp < 1e-9 && dr < 1e-9);
        }
    }

    #[test]
    fn a_solution_is_its_own_nearest_on_every_branch() {
        let robot = Robot::akb_irv1();
        let sols = ik(&robot, &fk(&robot, &[0.3, 1.9, -0.2, 0.4, 0.9, -0.6]).unwrap()).unwrap();
        assert_eq!(sols.count(), 8);
        for b in Branch::ALL {
            let s = sols.get(b).unwrap();
            let mut shifted = s.q;
            shifted[3] += 2.0 * PI;
            shifted[0] -= 4.0 * PI;
            let near = sols.nearest(&shifted).unwrap();
            assert_eq!(near.branch, b);
            assert!(near.q.iter().zip(shifted).all(|(a, c)| (a - c).abs() < 1e-9));
        }
    }

    #[test]
    fn within_limits_uses_only_reachable_copies() {
        let akb = Robot::akb_irv1();
        let mut limits = *akb.limits();
        limits[5] = JointLimit {
            min: -2.0 * PI,
            max: 2.0 * PI,
        };
        let robot = Robot::new("wide", "test", *akb.dh().unwrap(), limits, Default::default()).unwrap();
        let q = [0.2, 0.3, -0.4, 0.5, 0.6, 1.0];
        let sols = ik(&robot, &fk(&robot, &q).unwrap()).unwrap();
        // The controller at q6 = 1 - 2pi: the copy inside the wide limit is the answer.
        let here = [0.2, 0.3, -0.4, 0.5, 0.6, 1.0 - 2.0 * PI];
        let near = sols.nearest_within(&robot, LimitSet::Table1, &here).unwrap();
        assert_eq!(near.branch, Branch::ALL[0]);
        assert!((near.q[5] - here[5]).abs() < 1e-9);
        // Under Table 1's limits of the preset (q6 in [-pi, pi]) that copy does not exist.
        let near = sols.nearest_within(&akb, LimitSet::Table1, &here).unwrap();
        assert!(akb.within_limits(&near.q, LimitSet::Table1));
        // Without any solution inside the limits, there is nothing to return.
        let outside =
            crate::kinematics::Pose::from_xyz_rpy([0.12, -0.24, 0.82], [PI / 3.0, PI / 5.0, PI / 4.0]).unwrap();
        let none = ik(&akb, &outside).unwrap();
        assert_eq!(none.count(), 8);
        assert_eq!(none.within_limits(&akb, LimitSet::Table1), [false; 8]);
        assert!(none.nearest_within(&akb, LimitSet::Table1, &here).is_none());
        assert!(none.nearest(&here).is_some());
        assert!(none.nearest(&[f64::NAN; 6]).is_none());
    }
}
