//! The time criterion's edges for the planner's kernel: the durations of
//! [`TimeModel::charged_step`] with the availability's [`StopCharges`], lane-wise and bit for bit,
//! and their lower bounds over groups of predecessors.
//!
//! A continuous step is lane-wise arithmetic (`max(step time, dq_j * (1 / v_j))`). A
//! reconfiguration's duration is the stop charge of its predecessor, the rest-to-rest closed form
//! ([`ReconfigurationTimer::time`]) and the resume charge of its target, per lane; it is computed
//! only for the lanes that can still be the minimum: the velocity bound `max_j dq_j / v_j` never
//! exceeds it (a motion from rest to rest is never faster than its peak velocity, and the charges
//! are not negative), so a lane whose cost-to-come plus that bound already exceeds the best cost
//! found for the target cannot win, and keeps the bound instead (the kernel's cutoff contract,
//! [`EdgeModel::chunk`]). A stretch starts with its first candidate's resume charge and ends with
//! its last candidate's stop charge ([`EdgeModel::start_cost`], [`EdgeModel::end_cost`]).

#![allow(clippy::needless_range_loop)]

use super::cost::Cost;
use super::joint_step::JointStep;
use super::kernel::{box_step, Chunk, EdgeModel, GroupLanes, Target, LANES};
use super::lanes::Lanes;
use super::settings::PlanSettings;
use super::time::{ReconfigurationTimer, StopCharges, TimeModel};
use crate::candidates::{Availability, Candidate};
use crate::motion_time::RestToRest;
use crate::robot::Joints;

/// Relative margin taken off a group's lower bound on an edge's duration: the bound and the edge
/// are computed by different formulas (the velocity bound and the rest-to-rest closed form, the
/// least jump and the actual one), each rounded, so the bound is kept this far below the
/// mathematical one to stay below every computed duration.
const TIME_BOUND_MARGIN: f64 = 1e-9;

/// The time criterion's [`EdgeModel`].
#[derive(Debug, Clone)]
pub(crate) struct TimeEdges {
    settings: PlanSettings,
    /// The settings' joint step (a step beyond its continuity bound in some joint is a jump).
    joints: JointStep,
    model: TimeModel,
    timer: ReconfigurationTimer,
    inv_v: [f64; 6],
    /// The least duration of any jump: `min_j T(c_j e_j)` (a jump moves some joint beyond its bound).
    jump_floor: f64,
    /// The stop and resume charges of the availability's candidates.
    charges: StopCharges,
    /// The move from the settings' start to each candidate of the first covered point: (point,
    /// per candidate seconds).
    from_start: Option<(usize, Vec<f64>)>,
    /// The move from each candidate of the last covered point to the settings' home.
    to_home: Option<(usize, Vec<f64>)>,
}

/// Per candidate of the `first` (or last) covered point of `availability`, the rest-to-rest
/// seconds between it and `q` (a candidate without joint values: 0).
fn end_moves(
    model: &TimeModel,
    availability: &Availability,
    q: Option<&Joints>,
    last: bool,
) -> Option<(usize, Vec<f64>)> {
    let q = q?;
    let pts = availability.points();
    let i = if last {
        pts.iter().rposition(|p| !p.is_empty())?
    } else {
        pts.iter().position(|p| !p.is_empty())?
    };
    let timer = RestToRest::new(&model.rates);
    Some((
        i,
        pts[i]
            .iter()
            .map(|c| c.q.map_or(0.0, |qc| timer.duration(q, &qc)))
            .collect(),
    ))
}

impl TimeEdges {
    /// The edges of `settings` with its time model, on `availability` (for the stop charges).
    pub(crate) fn new(settings: &PlanSettings, model: &TimeModel, availability: &Availability) -> TimeEdges {
        let timer = ReconfigurationTimer::new(&model.rates);
        let joints = settings.joint_step();
        let jump_floor = joints.continuity.map_or(f64::INFINITY, |c| {
            (0..6)
                .map(|j| {
                    let mut dq = [0.0; 6];
                    dq[j] = c[j];
                    timer.time(&dq)
                })
                .fold(f64::INFINITY, f64::min)
        });
        TimeEdges {
            settings: settings.clone(),
            joints,
            model: model.clone(),
            timer,
            inv_v: model.inverse_velocity(),
            jump_floor,
            charges: StopCharges::of(&joints, model, availability),
            from_start: end_moves(model, availability, settings.start.as_ref(), false),
            to_home: end_moves(model, availability, settings.home.as_ref(), true),
        }
    }

    /// The edges through [`TimeModel::step`] itself, lane by lane (joint steps more than one period
    /// away, which only hand-made joint values have).
    #[cold]
    fn chunk_scalar<V: Lanes>(&self, c: &Chunk, t: &Target) -> (V, V) {
        let mut primary = [0.0f64; LANES];
        let mut travel = [0.0f64; LANES];
        let b = Candidate {
            branch: crate::kinematics::Branch::ALL[usize::from(t.label as u8)],
            q: Some(t.q),
            tool_angle: 0.0,
        };
        for l in 0..LANES {
            if !c.p[l].is_finite() {
                continue; // padding
            }
            let a = Candidate {
                branch: crate::kinematics::Branch::ALL[usize::from(c.label[l] as u8)],
                q: Some(std::array::from_fn(|i| c.q[i][l])),
                tool_angle: 0.0,
            };
            let stop = self.charges.stop(t.step, c.idx[l] as usize);
            let resume = self.charges.resume(t.step + 1, t.idx);
            let e = Cost::charged_edge(&self.settings, t.step, &a, &b, stop, resume);
            primary[l] = e.primary;
            travel[l] = e.secondary;
        }
        (V::load(&primary), V::load(&travel))
    }
}

impl EdgeModel for TimeEdges {
    const PRUNES: bool = true;

    #[inline(always)]
    fn chunk<V: Lanes>(&self, c: &Chunk, t: &Target, cutoff: f64) -> (V, V) {
        let zero = V::splat(0.0);
        let step = self.joints.lanes::<V>(&t.q, &c.q);
        if step.far {
            return self.chunk_scalar::<V>(c, t);
        }
        let travel = self.joints.lane_travel(&step.dq);
        let jump = self.joints.lane_exceeds(&step.dq);
        let mut vmax = zero;
        for i in 0..6 {
            vmax = vmax.max(step.dq[i].mul(V::splat(self.inv_v[i])));
        }
        let continuous = V::splat(self.model.step_time[t.step]).max(vmax);
        let reconf = V::or(V::load(&c.label).ne(V::splat(t.label)), jump);
        // Lanes whose rest-to-rest time is needed: reconfigurations that, at their velocity bound,
        // do not already exceed the cutoff.
        let exact = V::and(reconf, V::load(&c.p).add(vmax).le(V::splat(cutoff)));
        let mut r = [0.0f64; LANES];
        vmax.store(&mut r);
        if V::any(exact) {
            let mut steps = [[0.0f64; LANES]; 6];
            for i in 0..6 {
                step.dq[i].store(&mut steps[i]);
            }
            let mut flags = [0.0f64; LANES];
            V::select(exact, V::splat(1.0), zero).store(&mut flags);
            let resume = self.charges.resume(t.step + 1, t.idx);
            for l in 0..LANES {
                if flags[l] != 0.0 {
                    // As TimeModel::charged_step: (stop + T) + resume.
                    let stop = self.charges.stop(t.step, c.idx[l] as usize);
                    r[l] = stop + self.timer.time(&std::array::from_fn(|i| steps[i][l])) + resume;
                }
            }
        }
        (V::select(reconf, V::load(&r), continuous), travel)
    }

    /// The least cost-to-come plus duration over the continuous steps (same label, no jump) into
    /// `t`: the same arithmetic as [`EdgeModel::chunk`] on those lanes, so a value some predecessor
    /// reaches exactly. Reconfigurations are left out (their rest-to-rest time is what the cutoff
    /// spares).
    #[inline(always)]
    fn seed<V: Lanes>(&self, chunks: &[Chunk], t: &Target) -> f64 {
        let zero = V::splat(0.0);
        let inf = V::splat(f64::INFINITY);
        let st = V::splat(self.model.step_time[t.step]);
        let mut best = inf;
        for c in chunks {
            let step = self.joints.lanes::<V>(&t.q, &c.q);
            if step.far {
                continue; // only a seed: leave such chunks to the exact pass
            }
            let jump = self.joints.lane_exceeds(&step.dq);
            let mut vmax = zero;
            for i in 0..6 {
                vmax = vmax.max(step.dq[i].mul(V::splat(self.inv_v[i])));
            }
            let reconf = V::or(V::load(&c.label).ne(V::splat(t.label)), jump);
            let cost = V::load(&c.p).add(st.max(vmax));
            best = best.min(V::select(reconf, inf, cost));
        }
        let mut b = [0.0; LANES];
        best.store(&mut b);
        b.iter().fold(f64::INFINITY, |m, &x| m.min(x))
    }

    #[inline(always)]
    fn bound<V: Lanes>(&self, g: &GroupLanes, t: &Target) -> (V, V) {
        let zero = V::splat(0.0);
        let d = box_step::<V>(&self.joints, g, t);
        let travel = self.joints.lane_travel(&d);
        let mut vmax = zero;
        for i in 0..6 {
            vmax = vmax.max(d[i].mul(V::splat(self.inv_v[i])));
        }
        // Same label: a continuous step (at least the path's time) or a jump (at least the least
        // jump); another label: a reconfiguration. Each at least the velocity bound.
        let st = self.model.step_time[t.step];
        let same = vmax.max(V::splat(st.min(self.jump_floor)));
        let edge = V::select(V::load(&g.label).ne(V::splat(t.label)), vmax, same);
        let edge = edge.mul(V::splat(1.0 - TIME_BOUND_MARGIN));
        (V::load(&g.p).add(edge), V::load(&g.s).add(travel))
    }

    fn sort_joint(&self, lo: &[f64; 6], hi: &[f64; 6]) -> usize {
        (0..6)
            .max_by(|&a, &b| ((hi[a] - lo[a]) * self.inv_v[a]).total_cmp(&((hi[b] - lo[b]) * self.inv_v[b])))
            .unwrap_or(0)
    }

    fn group_by_primary(&self) -> bool {
        false
    }

    #[inline]
    fn start_cost(&self, point: usize, k: usize) -> f64 {
        let start = match &self.from_start {
            Some((i, t)) if *i == point => t.get(k).copied().unwrap_or(0.0),
            _ => 0.0,
        };
        self.charges.resume(point, k) + start
    }

    #[inline]
    fn end_cost(&self, point: usize, k: usize) -> f64 {
        let home = match &self.to_home {
            Some((i, t)) if *i == point => t.get(k).copied().unwrap_or(0.0),
            _ => 0.0,
        };
        self.charges.stop(point, k) + home
    }
}
