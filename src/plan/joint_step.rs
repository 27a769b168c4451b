//! The joint step between consecutive path points, as every planner, edge cost and timing model
//! measures it: one definition, in scalar form and in the lane form of the planner's kernels.
//!
//! For joint vectors `a` (point `i`) and `b` (point `i + 1`):
//!
//! ```text
//!   dq_j   = |b_j - a_j|            (radians; |wrap(b_j - a_j)| on a wrap-aware joint: the short way round)
//!   travel = sum_j w_j dq_j          (weighted joint travel, radians, summed in joint order j = 1..6)
//!   jump   = exists j: dq_j > c_j    (beyond the continuity bound c; never without a bound)
//! ```
//!
//! [`JointStep`] holds what these depend on (weights, wrap-awareness, continuity bound); the plan
//! settings give it ([`crate::plan::PlanSettings::joint_step`]). The scalar methods
//! ([`JointStep::step`], [`JointStep::travel`], [`JointStep::is_jump`]) are what metrics, edge costs
//! and the timing model use; the lane methods (crate-internal) evaluate the same operations on four
//! predecessors at once, so the kernels' costs equal the scalar ones bit for bit (the kernels' tests
//! check it).

use super::lanes::{Lanes, LANES};
use crate::robot::{wrap, Joints};

const PI: f64 = std::f64::consts::PI;

/// What the joint step between two consecutive points depends on: per-joint weights of the joint
/// travel, wrap-awareness, and the continuity bound of a jump (see the module docs for the
/// formulas). Plain data, `Copy`.
///
/// # Example
/// ```
/// use ikpath::plan::JointStep;
/// let s = JointStep { weights: [1.0; 6], wrap: [true, false, false, false, false, false], continuity: Some([0.5; 6]) };
/// let (a, b) = ([3.0, 0.0, 0.0, 0.0, 0.0, 0.0], [-3.0, 0.2, 0.0, 0.0, 0.0, 0.0]);
/// let dq = s.step(&a, &b);
/// assert!((dq[0] - (2.0 * std::f64::consts::PI - 6.0)).abs() < 1e-12); // the short way round
/// assert!((s.travel(&a, &b) - (dq[0] + 0.2)).abs() < 1e-15);
/// assert!(!s.is_jump(&a, &b));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointStep {
    /// Per-joint weights of the joint travel (dimensionless, `>= 0`).
    pub weights: [f64; 6],
    /// Which joints are continuous (wrap-aware): their step is taken the short way round.
    pub wrap: [bool; 6],
    /// Per-joint continuity bound, radians per point step; `None`: no step is a jump.
    pub continuity: Option<[f64; 6]>,
}

/// The lane form of the joint step from four predecessors to one target: per joint the step
/// magnitudes, and whether some lane lies more than one period away on a wrap-aware joint (only
/// hand-made joint values do; the kernels recompute those lanes with the scalar form).
#[derive(Debug, Clone, Copy)]
pub(crate) struct LaneStep<V: Lanes> {
    /// `dq[joint]`, lane-wise, radians.
    pub dq: [V; 6],
    /// Some lane is more than one period away on a wrap-aware joint.
    pub far: bool,
}

impl JointStep {
    /// The step magnitude of joint `j` from `a` to `b` (radians): `|b - a|`, the short way round on a
    /// wrap-aware joint.
    ///
    /// # Complexity
    /// Constant.
    ///
    /// # Example
    /// ```
    /// let s = ikpath::plan::JointStep { weights: [1.0; 6], wrap: [false; 6], continuity: None };
    /// assert_eq!(s.joint(0, 0.25, -0.5), 0.75);
    /// ```
    #[inline(always)]
    pub fn joint(&self, j: usize, a: f64, b: f64) -> f64 {
        let d = b - a;
        if self.wrap[j] {
            wrap(d).abs()
        } else {
            d.abs()
        }
    }

    /// The step `dq` from `a` to `b`, per joint (radians; see the module docs).
    ///
    /// # Complexity
    /// Constant.
    ///
    /// # Example
    /// ```
    /// let s = ikpath::plan::JointStep { weights: [1.0; 6], wrap: [true; 6], continuity: None };
    /// assert!((s.step(&[3.0; 6], &[-3.0; 6])[5] - (2.0 * std::f64::consts::PI - 6.0)).abs() < 1e-12);
    /// ```
    #[inline(always)]
    pub fn step(&self, a: &Joints, b: &Joints) -> Joints {
        std::array::from_fn(|j| self.joint(j, a[j], b[j]))
    }

    /// The weighted joint travel of a step `dq`: `sum_j w_j dq_j`, summed in joint order (radians).
    ///
    /// # Complexity
    /// Constant.
    ///
    /// # Example
    /// ```
    /// let s = ikpath::plan::JointStep { weights: [2.0; 6], wrap: [false; 6], continuity: None };
    /// assert_eq!(s.travel_of(&[0.5; 6]), 6.0);
    /// ```
    #[inline(always)]
    pub fn travel_of(&self, dq: &Joints) -> f64 {
        (0..6).map(|j| self.weights[j] * dq[j]).sum()
    }

    /// The weighted joint travel from `a` to `b`, radians: [`JointStep::travel_of`] of
    /// [`JointStep::step`].
    ///
    /// # Complexity
    /// Constant.
    ///
    /// # Example
    /// ```
    /// let s = ikpath::plan::JointStep { weights: [1.0; 6], wrap: [false; 6], continuity: None };
    /// assert_eq!(s.travel(&[0.0; 6], &[0.5; 6]), 3.0);
    /// ```
    #[inline(always)]
    pub fn travel(&self, a: &Joints, b: &Joints) -> f64 {
        self.travel_of(&self.step(a, b))
    }

    /// Whether a step `dq` is a jump: beyond the continuity bound in some joint (never without a
    /// bound).
    ///
    /// # Complexity
    /// Constant.
    ///
    /// # Example
    /// ```
    /// let s = ikpath::plan::JointStep { weights: [1.0; 6], wrap: [false; 6], continuity: Some([0.1; 6]) };
    /// assert!(s.exceeds(&[0.0, 0.0, 0.0, 0.0, 0.0, 0.2]) && !s.exceeds(&[0.1; 6]));
    /// ```
    #[inline(always)]
    pub fn exceeds(&self, dq: &Joints) -> bool {
        match &self.continuity {
            None => false,
            Some(c) => (0..6).any(|j| dq[j] > c[j]),
        }
    }

    /// Whether the step from `a` to `b` is a jump ([`JointStep::exceeds`] of [`JointStep::step`]).
    ///
    /// # Complexity
    /// Constant.
    ///
    /// # Example
    /// ```
    /// let s = ikpath::plan::JointStep { weights: [1.0; 6], wrap: [false; 6], continuity: Some([0.1; 6]) };
    /// assert!(s.is_jump(&[0.0; 6], &[0.0, 0.0, 0.0, 0.0, 0.0, 0.2]));
    /// ```
    #[inline(always)]
    pub fn is_jump(&self, a: &Joints, b: &Joints) -> bool {
        self.exceeds(&self.step(a, b))
    }

    /// The steps from the four predecessors of `q` (`q[joint][lane]`) to `target`, lane-wise: the
    /// same operations as [`JointStep::step`] (on a wrap-aware joint one period away, `wrap` is one
    /// exact subtraction, and this is it; lanes further away set [`LaneStep::far`]).
    #[inline(always)]
    pub(crate) fn lanes<V: Lanes>(&self, target: &Joints, q: &[[f64; LANES]; 6]) -> LaneStep<V> {
        let mut far = false;
        let dq = std::array::from_fn(|j| {
            let mut d = V::splat(target[j]).sub(V::load(&q[j]));
            if self.wrap[j] {
                d = wrapped_step(d, &mut far);
            }
            d.abs()
        });
        LaneStep { dq, far }
    }

    /// The weighted travel of lane-wise steps `dq`: [`JointStep::travel_of`] lane by lane, with the
    /// same additions in the same order (the first term alone: `-0.0 + x == x` bit for bit, as in
    /// `Iterator::sum`).
    #[inline(always)]
    pub(crate) fn lane_travel<V: Lanes>(&self, dq: &[V; 6]) -> V {
        let mut travel = V::splat(self.weights[0]).mul(dq[0]);
        for (w, d) in self.weights.iter().zip(dq).skip(1) {
            travel = travel.add(V::splat(*w).mul(*d));
        }
        travel
    }

    /// Lane-wise [`JointStep::exceeds`]: the lanes whose step is beyond the continuity bound in some
    /// joint (none without a bound).
    #[inline(always)]
    pub(crate) fn lane_exceeds<V: Lanes>(&self, dq: &[V; 6]) -> V::Mask {
        let zero = V::splat(0.0);
        let mut jump = zero.gt(zero); // all false
        if let Some(c) = &self.continuity {
            for (d, c) in dq.iter().zip(c) {
                jump = V::or(jump, d.gt(V::splat(*c)));
            }
        }
        jump
    }
}

/// Lane-wise joint difference `d` taken the short way round on a wrap-aware joint: one period away,
/// `wrap` is one exact subtraction, and this is it; `far` collects lanes further away.
#[inline(always)]
fn wrapped_step<V: Lanes>(d: V, far: &mut bool) -> V {
    let two_pi = V::splat(2.0 * PI);
    let zero = V::splat(0.0);
    *far |= V::any(V::or(d.le(V::splat(-3.0 * PI)), d.gt(V::splat(3.0 * PI))));
    let up = V::select(d.gt(V::splat(PI)), two_pi, zero);
    let down = V::select(d.le(V::splat(-PI)), two_pi, zero);
    d.sub(up).add(down)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::lanes::Portable;

    /// The lane form equals the scalar form bit for bit, on and off wrap-aware joints, within and
    /// beyond one period.
    #[test]
    fn lanes_equal_the_scalar_step() {
        let s = JointStep {
            weights: [1.0, 0.5, 0.0, 2.0, 1.0, 3.0],
            wrap: [true, false, true, false, true, true],
            continuity: Some([0.4, 0.3, 0.2, 0.6, 0.5, 1.0]),
        };
        let target = [3.0, -0.2, -3.1, 1.0, 0.0, 2.5];
        let lanes = [
            [-3.0, 0.1, 3.1, 0.5, 0.2, -2.9],
            [2.9, -0.2, -3.0, 1.0, 0.1, 2.4],
            [0.0, 1.0, 0.0, -1.0, 0.0, 0.0],
            [-2.5, -0.4, 2.0, 1.3, -0.3, -3.125],
        ];
        let mut q = [[0.0; LANES]; 6];
        for (l, v) in lanes.iter().enumerate() {
            for j in 0..6 {
                q[j][l] = v[j];
            }
        }
        let st = s.lanes::<Portable>(&target, &q);
        assert!(!st.far);
        let mut travel = [0.0; LANES];
        s.lane_travel(&st.dq).store(&mut travel);
        let jump = s.lane_exceeds(&st.dq);
        for (l, v) in lanes.iter().enumerate() {
            let dq = s.step(v, &target);
            for (j, (lane, want)) in st.dq.iter().zip(dq).enumerate() {
                let mut got = [0.0; LANES];
                lane.store(&mut got);
                assert_eq!(got[l].to_bits(), want.to_bits(), "lane {l} joint {j}");
            }
            assert_eq!(travel[l].to_bits(), s.travel_of(&dq).to_bits(), "lane {l}");
            assert_eq!(jump[l], s.exceeds(&dq), "lane {l}");
        }
        // More than one period away on a wrap-aware joint: flagged for the scalar form.
        q[0][2] = 20.0;
        assert!(s.lanes::<Portable>(&target, &q).far);
    }
}
