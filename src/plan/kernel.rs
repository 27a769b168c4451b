//! The exact planner's layer kernel: for every candidate of a layer, its best predecessor in the
//! previous layer, exactly, and fast on wide layers.
//!
//! # What it computes
//! For each candidate `k` of layer `i`, the lexicographic minimum over the candidates `j` of layer
//! `i - 1` of `(P_j + p(j, k), S_j + s(j, k), j)`: cost-to-come `(P, S)` plus the edge cost of an
//! [`EdgeModel`], ties broken by the lowest predecessor index `j`. That is exactly the brute-force
//! minimum over all predecessors, whatever order they are visited in; the tests check it bit for bit
//! against the reference edge cost ([`Cost::transition`]) on petgraph's graph and against
//! enumeration.
//!
//! # How it is fast and stays exact
//! - **Structure of arrays and lanes.** The previous layer is stored in chunks of [`LANES`]
//!   candidates (joint values, label, cost-to-come and index as `f64` lanes), so the edge cost of a
//!   target against a chunk and the lane-wise lexicographic selection are straight-line vector code
//!   (an AVX2 copy is chosen at run time; the arithmetic is the same, so the bits are too).
//! - **Groups and lower bounds (branch and bound).** On wide layers (many candidates per point: the
//!   `2pi` copies, a free tool axis) the previous layer is sorted into groups of up to
//!   [`GROUP`] candidates of one label and one primary cost-to-come, neighbours along the joint in
//!   which the layer spreads most, and groups into supergroups of up to [`SUPER`] groups. Each
//!   group and supergroup keeps its box (per joint the interval of its members' values) and its
//!   least cost-to-come. [`EdgeModel::bound`] gives from a box a lower bound on
//!   `cost-to-come + edge` for every member at once. A target first evaluates, inside the
//!   supergroup with the least bound, the group with the least bound (its incumbent), then every
//!   group of every supergroup whose bound is not above the incumbent; a (super)group whose bound
//!   exceeds the incumbent cannot hold a minimiser, since the incumbent only decreases towards the
//!   optimum and every member's cost is at least the bound. Groups whose bound equals the
//!   incumbent are evaluated, so ties (broken by index) are never lost. The bound is computed in
//!   floating point with the same operations, in the same order, on values no larger than the
//!   members' (rounding is monotone), so it never exceeds a member's computed cost; on wrap-aware
//!   joints it subtracts a margin ([`WRAP_BOUND_MARGIN`]) that covers the rounding of the wrap.
//!
//! Padding lanes of a chunk hold an infinite cost-to-come, so they never win a comparison; they are
//! an implementation detail of the lanes and never leave this module.

// Lane loops index several arrays in lockstep (structure of arrays); index loops say so plainly and
// are what the vectoriser turns into straight-line vector code.
#![allow(clippy::needless_range_loop)]

use super::cost::Cost;
use super::joint_step::JointStep;
use super::settings::{Criterion, PlanSettings};
use crate::candidates::Candidate;

#[cfg(target_arch = "x86_64")]
use super::lanes::Avx;
pub(crate) use super::lanes::LANES;
use super::lanes::{Lanes, Portable};

/// Largest group of the branch and bound, in candidates (two chunks).
pub(crate) const GROUP: usize = 2 * LANES;

/// Layers with at most this many candidates are scanned whole, without bounds: the bounds would cost
/// more than they save.
const SCAN_WHOLE: usize = 3 * GROUP;

/// Margin (radians) subtracted from the box distance on wrap-aware joints before it is used as a lower
/// bound: it covers the rounding of the wrap (`d -/+ 2 pi` is rounded once, a few `1e-16`), so the
/// bound stays below the computed step.
const WRAP_BOUND_MARGIN: f64 = 1e-9;

const PI: f64 = std::f64::consts::PI;

/// One chunk of the previous layer, structure of arrays.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Chunk {
    /// `q[joint][lane]`, radians (0 where a candidate has no joint values).
    pub q: [[f64; LANES]; 6],
    /// Branch index per lane.
    pub label: [f64; LANES],
    /// Whether the candidate has joint values (1 or 0).
    pub has_q: [f64; LANES],
    /// Primary cost-to-come (`+inf` in padding lanes).
    pub p: [f64; LANES],
    /// Secondary cost-to-come.
    pub s: [f64; LANES],
    /// Index of the candidate in its point's list.
    pub idx: [f64; LANES],
}

impl Chunk {
    const PADDING: Chunk = Chunk {
        q: [[0.0; LANES]; 6],
        label: [0.0; LANES],
        has_q: [0.0; LANES],
        p: [f64::INFINITY; LANES],
        s: [f64::INFINITY; LANES],
        idx: [f64::INFINITY; LANES],
    };
}

/// Four groups' boxes, structure of arrays, for [`EdgeModel::bound`]. A joint on which a group's box
/// is no bound (a member without joint values; on a wrap-aware joint, a value outside `(-pi, pi]`)
/// holds the interval `(-inf, inf)`, whose distance is 0. Padding lanes have an infinite `p`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct GroupLanes {
    /// `lo[joint][lane]`.
    pub lo: [[f64; LANES]; 6],
    /// `hi[joint][lane]`.
    pub hi: [[f64; LANES]; 6],
    /// Branch index per lane.
    pub label: [f64; LANES],
    /// Least primary cost-to-come per lane.
    pub p: [f64; LANES],
    /// Least secondary cost-to-come per lane.
    pub s: [f64; LANES],
}

impl GroupLanes {
    const PADDING: GroupLanes = GroupLanes {
        lo: [[f64::NEG_INFINITY; LANES]; 6],
        hi: [[f64::INFINITY; LANES]; 6],
        label: [0.0; LANES],
        p: [f64::INFINITY; LANES],
        s: [f64::INFINITY; LANES],
    };
}

/// The candidate a best predecessor is sought for.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Target {
    /// Joint values (zeros without).
    pub q: [f64; 6],
    /// Whether it has joint values.
    pub has_q: bool,
    /// Branch index.
    pub label: f64,
    /// The path step this target ends (0-based index of the step from the previous point).
    pub step: usize,
    /// Index of the candidate in its point's list.
    pub idx: usize,
}

impl Target {
    pub(crate) fn of(c: &Candidate, step: usize, idx: usize) -> Target {
        Target {
            q: c.q.unwrap_or([0.0; 6]),
            has_q: c.q.is_some(),
            label: f64::from(c.branch.index() as u8),
            step,
            idx,
        }
    }
}

/// What the kernel needs from a criterion: the cost of every edge, lane-wise, and lower bounds over
/// groups. A criterion is data for the planner, not a branch inside it.
pub(crate) trait EdgeModel: Sync {
    /// Whether [`EdgeModel::chunk`] uses its `cutoff` (the kernel then keeps it up to date).
    const PRUNES: bool = false;

    /// Lane-wise `(primary, secondary)` edge costs from the candidates of `c` to `t`, with the
    /// arithmetic of the criterion's reference edge cost ([`Cost::edge`]), so bit for bit the same
    /// (padding lanes: anything). A lane whose cost-to-come plus edge primary, as the kernel adds
    /// them (`c.p + primary`), would exceed `cutoff` (a primary some predecessor already reaches)
    /// may instead return any primary for which that sum still exceeds `cutoff`: such a lane
    /// cannot be the minimum.
    fn chunk<V: Lanes>(&self, c: &Chunk, t: &Target, cutoff: f64) -> (V, V);

    /// A first cutoff for `t` over `chunks` (used when [`EdgeModel::PRUNES`]): a primary some
    /// predecessor in `chunks` reaches exactly (cost-to-come plus edge, as the kernel adds them),
    /// found cheaply; `+inf` when there is none.
    #[inline(always)]
    fn seed<V: Lanes>(&self, _chunks: &[Chunk], _t: &Target) -> f64 {
        f64::INFINITY
    }

    /// Lane-wise lower bounds `(primary, secondary)` on `cost-to-come + edge cost` over every member
    /// of each of the four groups of `g`, as the kernel computes them (see the module docs for why
    /// a bound never exceeds a member's computed value).
    fn bound<V: Lanes>(&self, g: &GroupLanes, t: &Target) -> (V, V);

    /// The joint the groups of a layer are sorted along, from the layer's per-joint value range:
    /// where candidates spread most, relative to what the model distinguishes.
    fn sort_joint(&self, lo: &[f64; 6], hi: &[f64; 6]) -> usize;

    /// Whether a group holds one primary cost-to-come only (true where primary costs are small
    /// integers, so that the bound's primary is tight).
    fn group_by_primary(&self) -> bool;

    /// The primary cost a covered stretch starts with at candidate `k` of 0-based point `point`
    /// (its first point): 0 unless the model charges the start (the time criterion's resume).
    #[inline]
    fn start_cost(&self, _point: usize, _k: usize) -> f64 {
        0.0
    }

    /// The primary cost added at the end of a covered stretch at candidate `k` of 0-based point
    /// `point` (its last point): 0 unless the model charges the end (the time criterion's stop).
    #[inline]
    fn end_cost(&self, _point: usize, _k: usize) -> f64 {
        0.0
    }
}

/// The count criteria ([`Criterion::Label`], [`Criterion::Reconfiguration`]): primary 1 for a label
/// switch or (reconfiguration criterion with a continuity bound) a jump, secondary weighted joint
/// travel; exactly [`Cost::transition`].
#[derive(Debug, Clone)]
pub(crate) struct CountModel {
    settings: PlanSettings,
    /// The settings' joint step, with the continuity bound only where a jump counts (the
    /// reconfiguration criterion).
    joints: JointStep,
}

impl CountModel {
    pub(crate) fn new(settings: &PlanSettings) -> CountModel {
        let mut joints = settings.joint_step();
        if settings.criterion != Criterion::Reconfiguration {
            joints.continuity = None;
        }
        CountModel {
            settings: settings.clone(),
            joints,
        }
    }
}

/// Lane-wise distance from `v` to each box interval `[lo, hi]` on one joint: `lo - v` below, `v - hi`
/// above, 0 inside, each rounded as a member's step is (so never above it); the short way round on
/// a wrap-aware joint, less [`WRAP_BOUND_MARGIN`] for the wrap's rounding (0 when `v` lies outside
/// `(-pi, pi]`).
#[inline(always)]
pub(crate) fn box_distance<V: Lanes>(v: f64, lo: &[f64; LANES], hi: &[f64; LANES], wrapped: bool) -> V {
    let (lo, hi, x) = (V::load(lo), V::load(hi), V::splat(v));
    let zero = V::splat(0.0);
    let d = lo.sub(x).max(x.sub(hi)).max(zero);
    if !wrapped {
        return d;
    }
    if v > -PI && v <= PI {
        let around = V::splat(2.0 * PI).sub(hi.sub(lo)).sub(d);
        around.min(d).sub(V::splat(WRAP_BOUND_MARGIN)).max(zero)
    } else {
        zero
    }
}

/// Per joint, the lane-wise distance from the target's joint values to a group's boxes
/// ([`box_distance`]): a lower bound on every member's joint step, which [`JointStep::lane_travel`]
/// and [`JointStep::lane_exceeds`] turn into lower bounds on its travel and its jump.
#[inline(always)]
pub(crate) fn box_step<V: Lanes>(joints: &JointStep, g: &GroupLanes, t: &Target) -> [V; 6] {
    std::array::from_fn(|i| box_distance(t.q[i], &g.lo[i], &g.hi[i], joints.wrap[i]))
}

impl CountModel {
    #[inline(always)]
    fn chunk_with<V: Lanes, const JUMP: bool>(&self, c: &Chunk, t: &Target) -> (V, V) {
        let zero = V::splat(0.0);
        let one = V::splat(1.0);
        let mut travel = zero;
        let mut jump = zero;
        if t.has_q {
            let step = self.joints.lanes::<V>(&t.q, &c.q);
            if step.far {
                return self.chunk_wrapped_far::<V>(c, t);
            }
            travel = self.joints.lane_travel(&step.dq);
            if JUMP {
                jump = V::select(self.joints.lane_exceeds(&step.dq), one, zero);
            }
            let has = V::load(&c.has_q).ne(zero);
            travel = V::select(has, travel, zero);
            jump = V::select(has, jump, zero);
        }
        let primary = V::select(V::load(&c.label).ne(V::splat(t.label)), one, jump);
        (primary, travel)
    }

    /// [`CountModel::chunk_with`] through [`crate::robot::wrap`] itself (joint steps more than one
    /// period away).
    #[cold]
    fn chunk_wrapped_far<V: Lanes>(&self, c: &Chunk, t: &Target) -> (V, V) {
        let s = &self.settings;
        let mut primary = [0.0f64; LANES];
        let mut travel = [0.0f64; LANES];
        for l in 0..LANES {
            let qa: [f64; 6] = std::array::from_fn(|i| c.q[i][l]);
            let a = Candidate {
                branch: crate::kinematics::Branch::ALL[0],
                q: (c.has_q[l] != 0.0).then_some(qa),
                tool_angle: 0.0,
            };
            let b = Candidate {
                branch: crate::kinematics::Branch::ALL[0],
                q: Some(t.q),
                tool_angle: 0.0,
            };
            let e = Cost::transition(s, &a, &b);
            travel[l] = e.secondary;
            primary[l] = if c.label[l] != t.label { 1.0 } else { e.primary };
        }
        (V::load(&primary), V::load(&travel))
    }

    #[inline(always)]
    fn bound_with<V: Lanes, const JUMP: bool>(&self, g: &GroupLanes, t: &Target) -> (V, V) {
        let zero = V::splat(0.0);
        let one = V::splat(1.0);
        let mut travel = zero;
        let mut jump = zero;
        if t.has_q {
            let d = box_step::<V>(&self.joints, g, t);
            travel = self.joints.lane_travel(&d);
            if JUMP {
                jump = V::select(self.joints.lane_exceeds(&d), one, zero);
            }
        }
        let edge = V::select(V::load(&g.label).ne(V::splat(t.label)), one, jump);
        (V::load(&g.p).add(edge), V::load(&g.s).add(travel))
    }
}

impl EdgeModel for CountModel {
    #[inline(always)]
    fn chunk<V: Lanes>(&self, c: &Chunk, t: &Target, _cutoff: f64) -> (V, V) {
        if self.joints.continuity.is_some() {
            self.chunk_with::<V, true>(c, t)
        } else {
            self.chunk_with::<V, false>(c, t)
        }
    }

    #[inline(always)]
    fn bound<V: Lanes>(&self, g: &GroupLanes, t: &Target) -> (V, V) {
        if self.joints.continuity.is_some() {
            self.bound_with::<V, true>(g, t)
        } else {
            self.bound_with::<V, false>(g, t)
        }
    }

    fn sort_joint(&self, lo: &[f64; 6], hi: &[f64; 6]) -> usize {
        let scale = |i: usize| match &self.joints.continuity {
            Some(b) => b[i],
            None => 1.0 / self.joints.weights[i].max(f64::MIN_POSITIVE),
        };
        (0..6)
            .max_by(|&a, &b| ((hi[a] - lo[a]) / scale(a)).total_cmp(&((hi[b] - lo[b]) / scale(b))))
            .unwrap_or(0)
    }

    fn group_by_primary(&self) -> bool {
        true
    }
}

/// The previous layer, ready for the kernel. Narrow layers: its chunks, scanned whole. Wide layers:
/// sorted into groups (each a run of chunks, at most [`GROUP`] candidates of one label and, for
/// integer primaries, one primary cost-to-come) and groups into supergroups (runs of at most
/// [`SUPER`] groups with the same label and primary), with boxes at both levels, four to a
/// [`GroupLanes`]. A supergroup's groups start on a [`GroupLanes`] boundary (the lanes left over are
/// padding), so the bounds of its groups are a few whole [`GroupLanes`].
#[derive(Debug, Default)]
pub(crate) struct PrevLayer {
    chunks: Vec<Chunk>,
    /// Per group, its chunk range (padding groups: empty).
    groups: Vec<(usize, usize)>,
    /// Group boxes, group `g` in lane `g % LANES` of `boxes[g / LANES]`.
    boxes: Vec<GroupLanes>,
    /// Per supergroup, its group range (a multiple of LANES wide).
    supers: Vec<(usize, usize)>,
    /// Supergroup boxes, four to a lane set.
    super_boxes: Vec<GroupLanes>,
    len: usize,
    keys: Vec<(u8, f64, f64, usize)>,
}

/// Largest supergroup, in groups.
const SUPER: usize = 2 * LANES;

/// Folds one box into another (the union of two groups' boxes, lane `from` into lane `to`).
#[inline]
fn merge_box(dst: &mut GroupLanes, to: usize, src: &GroupLanes, from: usize) {
    for i in 0..6 {
        dst.lo[i][to] = dst.lo[i][to].min(src.lo[i][from]);
        dst.hi[i][to] = dst.hi[i][to].max(src.hi[i][from]);
    }
    dst.label[to] = src.label[from];
    dst.p[to] = dst.p[to].min(src.p[from]);
    dst.s[to] = dst.s[to].min(src.s[from]);
}

impl PrevLayer {
    /// Loads a layer with its costs-to-come (`costs[k]` for candidate `k`).
    pub(crate) fn load<M: EdgeModel>(&mut self, model: &M, layer: &[Candidate], costs: &[Cost]) {
        self.len = layer.len();
        self.chunks.clear();
        self.groups.clear();
        self.boxes.clear();
        self.supers.clear();
        self.super_boxes.clear();
        if layer.len() <= SCAN_WHOLE {
            for (k, c) in layer.iter().enumerate() {
                if k % LANES == 0 {
                    self.chunks.push(Chunk::PADDING);
                }
                let ch = self.chunks.last_mut().expect("pushed above");
                put(ch, k % LANES, k, c, &costs[k]);
            }
            return;
        }
        // Sort: label, then (for integer-valued primaries) primary cost-to-come, then the value of
        // the joint the layer spreads most in, then the index (a total order: deterministic).
        let mut lo = [f64::INFINITY; 6];
        let mut hi = [f64::NEG_INFINITY; 6];
        for c in layer {
            if let Some(q) = &c.q {
                for i in 0..6 {
                    lo[i] = lo[i].min(q[i]);
                    hi[i] = hi[i].max(q[i]);
                }
            }
        }
        let d = model.sort_joint(&lo, &hi);
        let by_primary = model.group_by_primary();
        self.keys.clear();
        self.keys.extend(layer.iter().enumerate().map(|(k, c)| {
            (
                c.branch.index() as u8,
                if by_primary { costs[k].primary } else { 0.0 },
                c.q.map_or(0.0, |q| q[d]),
                k,
            )
        }));
        self.keys.sort_unstable_by(|x, y| {
            x.0.cmp(&y.0)
                .then(x.1.total_cmp(&y.1))
                .then(x.2.total_cmp(&y.2))
                .then(x.3.cmp(&y.3))
        });
        let keys = std::mem::take(&mut self.keys);
        let mut start = 0;
        while start < keys.len() {
            let (label, primary, _, _) = keys[start];
            let same = |e: usize| keys[e].0 == label && keys[e].1 == primary;
            // A supergroup starts on a lane-set boundary.
            while self.groups.len() % LANES != 0 {
                self.groups.push((0, 0));
            }
            let g_first = self.groups.len();
            let mut in_super = 0;
            while start < keys.len() && same(start) && in_super < SUPER {
                let mut end = start + 1;
                while end < keys.len() && end - start < GROUP && same(end) {
                    end += 1;
                }
                self.push_group(layer, costs, &keys[start..end], label);
                in_super += 1;
                start = end;
            }
            while self.groups.len() % LANES != 0 {
                self.groups.push((0, 0));
            }
            let sup = self.supers.len();
            if sup % LANES == 0 {
                self.super_boxes.push(GroupLanes::PADDING);
            }
            let mut sb = GroupLanes::PADDING;
            for g in g_first..self.groups.len() {
                if self.groups[g].0 != self.groups[g].1 {
                    merge_box(&mut sb, 0, &self.boxes[g / LANES], g % LANES);
                }
            }
            let dst = self.super_boxes.last_mut().expect("pushed above");
            for i in 0..6 {
                dst.lo[i][sup % LANES] = sb.lo[i][0];
                dst.hi[i][sup % LANES] = sb.hi[i][0];
            }
            dst.label[sup % LANES] = sb.label[0];
            dst.p[sup % LANES] = sb.p[0];
            dst.s[sup % LANES] = sb.s[0];
            self.supers.push((g_first, self.groups.len()));
        }
        self.keys = keys;
    }

    /// Appends the group of the candidates of `members` (sorted keys).
    fn push_group(&mut self, layer: &[Candidate], costs: &[Cost], members: &[(u8, f64, f64, usize)], label: u8) {
        let g = self.groups.len();
        if g % LANES == 0 {
            self.boxes.push(GroupLanes::PADDING);
        }
        let lane = g % LANES;
        let mut lo = [f64::INFINITY; 6];
        let mut hi = [f64::NEG_INFINITY; 6];
        let mut all_q = true;
        let mut inside = [true; 6];
        let (mut p, mut s) = (f64::INFINITY, f64::INFINITY);
        let chunk0 = self.chunks.len();
        for (m, &(_, _, _, k)) in members.iter().enumerate() {
            if m % LANES == 0 {
                self.chunks.push(Chunk::PADDING);
            }
            let c = &layer[k];
            let ch = self.chunks.last_mut().expect("pushed above");
            put(ch, m % LANES, k, c, &costs[k]);
            p = p.min(costs[k].primary);
            s = s.min(costs[k].secondary);
            match &c.q {
                Some(q) => {
                    for i in 0..6 {
                        lo[i] = lo[i].min(q[i]);
                        hi[i] = hi[i].max(q[i]);
                        inside[i] &= q[i] > -PI && q[i] <= PI;
                    }
                }
                None => all_q = false,
            }
        }
        let gl = self.boxes.last_mut().expect("pushed above");
        for i in 0..6 {
            // No bound from this joint: a member without joints, or a value outside (-pi, pi]
            // (on a wrap-aware joint the short-way distance to the box is no bound then; on the
            // others it still is, but such values only come from hand-made availability).
            let usable = all_q && inside[i];
            gl.lo[i][lane] = if usable { lo[i] } else { f64::NEG_INFINITY };
            gl.hi[i][lane] = if usable { hi[i] } else { f64::INFINITY };
        }
        gl.label[lane] = f64::from(label);
        gl.p[lane] = p;
        gl.s[lane] = s;
        self.groups.push((chunk0, self.chunks.len()));
    }

    /// Number of candidates.
    pub(crate) fn len(&self) -> usize {
        self.len
    }
}

/// Writes candidate `k` (with its cost-to-come) into lane `l` of `ch`.
#[inline]
fn put(ch: &mut Chunk, l: usize, k: usize, c: &Candidate, cost: &Cost) {
    ch.label[l] = f64::from(c.branch.index() as u8);
    ch.p[l] = cost.primary;
    ch.s[l] = cost.secondary;
    ch.idx[l] = k as f64;
    if let Some(q) = &c.q {
        ch.has_q[l] = 1.0;
        for i in 0..6 {
            ch.q[i][l] = q[i];
        }
    }
}

/// Lane-wise lexicographic best `(p, s, idx)`.
#[derive(Debug, Clone, Copy)]
struct Best<V: Lanes> {
    p: V,
    s: V,
    idx: V,
}

impl<V: Lanes> Best<V> {
    #[inline(always)]
    fn none() -> Best<V> {
        let inf = V::splat(f64::INFINITY);
        Best {
            p: inf,
            s: inf,
            idx: inf,
        }
    }

    /// The lexicographic minimum over the lanes, and its index.
    #[inline(always)]
    fn reduce(&self) -> (Cost, f64) {
        let (mut p, mut s, mut i) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
        self.p.store(&mut p);
        self.s.store(&mut s);
        self.idx.store(&mut i);
        let mut k = 0;
        for l in 1..LANES {
            let less = p[l] < p[k] || (p[l] == p[k] && (s[l] < s[k] || (s[l] == s[k] && i[l] < i[k])));
            if less {
                k = l;
            }
        }
        (
            Cost {
                primary: p[k],
                secondary: s[k],
            },
            i[k],
        )
    }
}

/// Evaluates `chunks` against `t`, folding into `best`. `ORDERED`: the chunks hold candidates in
/// index order (lane `l` of chunk `c` is candidate `c * LANES + l`), so within a lane a later
/// candidate has a higher index and a strict `<` on the cost alone keeps the lowest index.
#[inline(always)]
fn scan<M: EdgeModel, V: Lanes, const ORDERED: bool>(
    model: &M,
    chunks: &[Chunk],
    t: &Target,
    best: &mut Best<V>,
    mut cutoff: f64,
) {
    if M::PRUNES {
        cutoff = cutoff.min(model.seed::<V>(chunks, t));
    }
    for c in chunks {
        let (ep, es) = model.chunk::<V>(c, t, cutoff);
        let p = V::load(&c.p).add(ep);
        let s = V::load(&c.s).add(es);
        let idx = V::load(&c.idx);
        let tie_p = p.eq(best.p);
        let take = if ORDERED {
            V::or(p.lt(best.p), V::and(tie_p, s.lt(best.s)))
        } else {
            let tie_s = V::and(tie_p, s.eq(best.s));
            V::or(
                V::or(p.lt(best.p), V::and(tie_p, s.lt(best.s))),
                V::and(tie_s, idx.lt(best.idx)),
            )
        };
        best.p = V::select(take, p, best.p);
        best.s = V::select(take, s, best.s);
        best.idx = V::select(take, idx, best.idx);
        if M::PRUNES {
            let mut p = [0.0; LANES];
            best.p.store(&mut p);
            cutoff = p.iter().fold(cutoff, |m, &x| m.min(x));
        }
    }
}

/// Bounds of the kernel (scratch space, reused across targets).
#[derive(Debug, Default)]
pub(crate) struct Scratch {
    p: Vec<f64>,
    s: Vec<f64>,
    targets: Vec<Target>,
}

#[inline(always)]
fn above(p: f64, s: f64, incumbent: &Cost) -> bool {
    p > incumbent.primary || (p == incumbent.primary && s > incumbent.secondary)
}

/// Evaluates the groups of supergroup `sup` whose bound is not above the incumbent (the group with
/// the least bound first when there is no incumbent yet).
#[inline(always)]
fn visit_super<M: EdgeModel, V: Lanes>(
    model: &M,
    prev: &PrevLayer,
    sup: usize,
    t: &Target,
    best: &mut Best<V>,
    incumbent: &mut Option<Cost>,
    bounds: &mut ([f64; SUPER], [f64; SUPER]),
) {
    let (bp, bs) = bounds;
    let (g0, g1) = prev.supers[sup];
    for (k, gl) in prev.boxes[g0 / LANES..g1 / LANES].iter().enumerate() {
        let (p, s) = model.bound::<V>(gl, t);
        let (mut pa, mut sa) = ([0.0; LANES], [0.0; LANES]);
        p.store(&mut pa);
        s.store(&mut sa);
        bp[k * LANES..(k + 1) * LANES].copy_from_slice(&pa);
        bs[k * LANES..(k + 1) * LANES].copy_from_slice(&sa);
    }
    let n = g1 - g0;
    if incumbent.is_none() {
        let mut first = 0;
        for g in 1..n {
            if bp[g] < bp[first] || (bp[g] == bp[first] && bs[g] < bs[first]) {
                first = g;
            }
        }
        let (a, b) = prev.groups[g0 + first];
        scan::<M, V, false>(model, &prev.chunks[a..b], t, best, f64::INFINITY);
        *incumbent = Some(best.reduce().0);
        bp[first] = f64::INFINITY;
    }
    for g in 0..n {
        let inc = incumbent.expect("set above");
        if above(bp[g], bs[g], &inc) {
            continue;
        }
        let (a, b) = prev.groups[g0 + g];
        scan::<M, V, false>(model, &prev.chunks[a..b], t, best, inc.primary);
        *incumbent = Some(best.reduce().0);
    }
}

/// The best predecessor of `t` in `prev`: its cost-to-come plus edge cost, and its index.
#[inline(always)]
fn best_predecessor<M: EdgeModel, V: Lanes>(
    model: &M,
    prev: &PrevLayer,
    t: &Target,
    scratch: &mut Scratch,
) -> (Cost, usize) {
    let mut best = Best::<V>::none();
    if prev.supers.is_empty() {
        scan::<M, V, true>(model, &prev.chunks, t, &mut best, f64::INFINITY);
    } else {
        let supers = prev.supers.len();
        scratch.p.clear();
        scratch.s.clear();
        for sb in &prev.super_boxes {
            let (p, s) = model.bound::<V>(sb, t);
            let (mut pa, mut sa) = ([0.0; LANES], [0.0; LANES]);
            p.store(&mut pa);
            s.store(&mut sa);
            scratch.p.extend_from_slice(&pa);
            scratch.s.extend_from_slice(&sa);
        }
        let (sp, ss) = (&scratch.p[..supers], &scratch.s[..supers]);
        let mut first = 0;
        for u in 1..supers {
            if sp[u] < sp[first] || (sp[u] == sp[first] && ss[u] < ss[first]) {
                first = u;
            }
        }
        let mut incumbent = None;
        let mut bounds = ([0.0; SUPER], [0.0; SUPER]);
        visit_super::<M, V>(model, prev, first, t, &mut best, &mut incumbent, &mut bounds);
        for u in 0..supers {
            let inc = incumbent.expect("set by the first supergroup");
            if u == first || above(sp[u], ss[u], &inc) {
                continue;
            }
            visit_super::<M, V>(model, prev, u, t, &mut best, &mut incumbent, &mut bounds);
        }
    }
    let (cost, idx) = best.reduce();
    (cost, idx as usize)
}

/// Relaxes one layer: for each candidate of `layer`, its cost-to-come and best predecessor.
pub(crate) fn relax<M: EdgeModel>(
    model: &M,
    prev: &PrevLayer,
    step: usize,
    layer: &[Candidate],
    costs: &mut [Cost],
    preds: &mut [usize],
    scratch: &mut Scratch,
) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2, checked just above.
            unsafe { relax_avx2(model, prev, step, layer, costs, preds, scratch) };
            return;
        }
    }
    relax_with::<M, Portable>(model, prev, step, layer, costs, preds, scratch);
}

#[inline(always)]
fn relax_with<M: EdgeModel, V: Lanes>(
    model: &M,
    prev: &PrevLayer,
    step: usize,
    layer: &[Candidate],
    costs: &mut [Cost],
    preds: &mut [usize],
    scratch: &mut Scratch,
) {
    // The targets first, in their own pass: building one right before its use stalls on store
    // forwarding (its joint values are stored and reloaded at other widths).
    scratch.targets.clear();
    scratch
        .targets
        .extend(layer.iter().enumerate().map(|(k, c)| Target::of(c, step, k)));
    let targets = std::mem::take(&mut scratch.targets);
    for (k, t) in targets.iter().enumerate() {
        let (cost, j) = best_predecessor::<M, V>(model, prev, t, scratch);
        costs[k] = cost;
        preds[k] = j;
    }
    scratch.targets = targets;
}

/// [`relax_with`] on AVX2 registers: the same operations in the same order as the portable lanes
/// (no fused multiply-add is formed: Rust never contracts `a * b + c`), so the same bits.
///
/// # Safety
/// Only on a CPU with AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn relax_avx2<M: EdgeModel>(
    model: &M,
    prev: &PrevLayer,
    step: usize,
    layer: &[Candidate],
    costs: &mut [Cost],
    preds: &mut [usize],
    scratch: &mut Scratch,
) {
    relax_with::<M, Avx>(model, prev, step, layer, costs, preds, scratch);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::Branch;

    /// A layer of `n` candidates of a few labels with joint values on a coarse grid (ties) and some
    /// without joints.
    fn layer(seed: u64, n: usize) -> Vec<Candidate> {
        let mut state = seed | 1;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        (0..n)
            .map(|_| {
                let branch = Branch::ALL[(next() % 3) as usize];
                let q = std::array::from_fn(|_| (next() % 25) as f64 * 0.25 - 3.0);
                Candidate {
                    branch,
                    q: (next() % 10 != 0).then_some(q),
                    tool_angle: 0.0,
                }
            })
            .collect()
    }

    /// The portable lanes and the AVX2 lanes relax wide and narrow layers to the same bits and the
    /// same predecessors, under every criterion and wrap pattern.
    #[test]
    fn portable_and_avx2_paths_agree() {
        #[cfg(target_arch = "x86_64")]
        {
            if !std::arch::is_x86_feature_detected!("avx2") {
                return;
            }
            for seed in 0..40u64 {
                let n = [5usize, 20, 40, 120][seed as usize % 4];
                let (a, b) = (layer(seed * 2 + 1, n), layer(seed * 2 + 2, n + 3));
                let settings = PlanSettings {
                    criterion: if seed % 2 == 0 {
                        Criterion::Reconfiguration
                    } else {
                        Criterion::Label
                    },
                    weights: [1.0, 0.5, 0.0, 2.0, 1.0, 1.0],
                    continuity: Some([0.6; 6]),
                    wrap: std::array::from_fn(|i| (seed >> i) & 1 == 1),
                    time: None,
                    start: None,
                    home: None,
                };
                let model = CountModel::new(&settings);
                let costs: Vec<Cost> = (0..a.len())
                    .map(|k| Cost {
                        primary: (k % 3) as f64,
                        secondary: (k % 7) as f64 * 0.5,
                    })
                    .collect();
                let mut prev = PrevLayer::default();
                prev.load(&model, &a, &costs);
                let run = |avx: bool| {
                    let mut c = vec![Cost::ZERO; b.len()];
                    let mut p = vec![0usize; b.len()];
                    let mut scratch = Scratch::default();
                    if avx {
                        // SAFETY: AVX2 is present (checked above).
                        unsafe { relax_avx2(&model, &prev, 0, &b, &mut c, &mut p, &mut scratch) };
                    } else {
                        relax_with::<CountModel, Portable>(&model, &prev, 0, &b, &mut c, &mut p, &mut scratch);
                    }
                    let bits: Vec<(u64, u64)> =
                        c.iter().map(|c| (c.primary.to_bits(), c.secondary.to_bits())).collect();
                    (bits, p)
                };
                assert_eq!(run(true), run(false), "seed {seed}");
                // Both equal the plain minimum over the predecessors, lowest index on ties.
                let (bits, preds) = run(false);
                for (k, t) in b.iter().enumerate() {
                    let mut best = costs[0] + Cost::transition(&settings, &a[0], t);
                    let mut arg = 0;
                    for j in 1..a.len() {
                        let c = costs[j] + Cost::transition(&settings, &a[j], t);
                        if c < best {
                            best = c;
                            arg = j;
                        }
                    }
                    assert_eq!(
                        bits[k],
                        (best.primary.to_bits(), best.secondary.to_bits()),
                        "seed {seed} target {k}"
                    );
                    assert_eq!(preds[k], arg, "seed {seed} target {k}");
                }
            }
        }
    }
}
