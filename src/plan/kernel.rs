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
use super::settings::{Criterion, PlanSettings};
use crate::candidates::Candidate;

/// Candidates per chunk (one vector of four `f64` with AVX2, two with SSE2).
pub(crate) const LANES: usize = 4;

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
}

impl Target {
    pub(crate) fn of(c: &Candidate) -> Target {
        Target {
            q: c.q.unwrap_or([0.0; 6]),
            has_q: c.q.is_some(),
            label: f64::from(c.branch.index() as u8),
        }
    }
}

/// What the kernel needs from a criterion: the cost of every edge, lane-wise, and lower bounds over
/// groups. A criterion is data for the planner, not a branch inside it.
pub(crate) trait EdgeModel: Sync {
    /// Lane-wise `(primary, secondary)` edge costs from the candidates of `c` to `t`, with the
    /// arithmetic of the criterion's reference edge cost (for the count criteria
    /// [`Cost::transition`]), so bit for bit the same (padding lanes: anything).
    fn chunk(&self, c: &Chunk, t: &Target) -> ([f64; LANES], [f64; LANES]);

    /// Lane-wise lower bounds `(primary, secondary)` on `cost-to-come + edge cost` over every member
    /// of each of the four groups of `g`, as the kernel computes them (see the module docs for why
    /// a bound never exceeds a member's computed value).
    fn bound(&self, g: &GroupLanes, t: &Target) -> ([f64; LANES], [f64; LANES]);

    /// The joint the groups of a layer are sorted along, from the layer's per-joint value range:
    /// where candidates spread most, relative to what the model distinguishes.
    fn sort_joint(&self, lo: &[f64; 6], hi: &[f64; 6]) -> usize;

    /// Whether a group holds one primary cost-to-come only (true where primary costs are small
    /// integers, so that the bound's primary is tight).
    fn group_by_primary(&self) -> bool;
}

/// The count criteria ([`Criterion::Label`], [`Criterion::Reconfiguration`]): primary 1 for a label
/// switch or (reconfiguration criterion with a continuity bound) a jump, secondary weighted joint
/// travel; exactly [`Cost::transition`].
#[derive(Debug, Clone)]
pub(crate) struct CountModel {
    settings: PlanSettings,
    jump: Option<[f64; 6]>,
}

impl CountModel {
    pub(crate) fn new(settings: &PlanSettings) -> CountModel {
        let jump = match (settings.criterion, settings.continuity) {
            (Criterion::Reconfiguration, Some(c)) => Some(c),
            _ => None,
        };
        CountModel {
            settings: settings.clone(),
            jump,
        }
    }
}

/// Lane-wise distance from `v` to each box interval `[lo, hi]` on one joint: `lo - v` below, `v - hi`
/// above, 0 inside, each rounded as a member's step is (so never above it); the short way round on
/// a wrap-aware joint, less [`WRAP_BOUND_MARGIN`] for the wrap's rounding (0 when `v` lies outside
/// `(-pi, pi]`).
#[inline(always)]
pub(crate) fn box_distance(v: f64, lo: &[f64; LANES], hi: &[f64; LANES], wrapped: bool) -> [f64; LANES] {
    let mut d = [0.0f64; LANES];
    for l in 0..LANES {
        d[l] = (lo[l] - v).max(v - hi[l]).max(0.0);
    }
    if wrapped {
        if v > -PI && v <= PI {
            for l in 0..LANES {
                let around = 2.0 * PI - (hi[l] - lo[l]) - d[l];
                d[l] = (d[l].min(around) - WRAP_BOUND_MARGIN).max(0.0);
            }
        } else {
            d = [0.0; LANES];
        }
    }
    d
}

impl CountModel {
    #[inline(always)]
    fn chunk_with<const JUMP: bool>(&self, c: &Chunk, t: &Target) -> ([f64; LANES], [f64; LANES]) {
        let s = &self.settings;
        let bound = self.jump.unwrap_or([0.0; 6]);
        let mut travel = [0.0f64; LANES];
        let mut jump = [0.0f64; LANES];
        if t.has_q {
            let mut far = false;
            for i in 0..6 {
                let mut d = [0.0f64; LANES];
                for l in 0..LANES {
                    d[l] = t.q[i] - c.q[i][l];
                }
                if s.wrap[i] {
                    // One period away, `wrap` is one exact subtraction; further away (hand-made
                    // joint values only) the chunk is recomputed with `wrap` itself below.
                    for l in 0..LANES {
                        let x = d[l];
                        far |= (x <= -3.0 * PI) | (x > 3.0 * PI);
                        let up = if x > PI { 2.0 * PI } else { 0.0 };
                        let down = if x <= -PI { 2.0 * PI } else { 0.0 };
                        d[l] = (x - up) + down;
                    }
                }
                let w = s.weights[i];
                for l in 0..LANES {
                    let step = d[l].abs();
                    // The first term alone: `-0.0 + x == x` bit for bit, as in `Iterator::sum`.
                    travel[l] = if i == 0 { w * step } else { travel[l] + w * step };
                    if JUMP {
                        jump[l] = if step > bound[i] { 1.0 } else { jump[l] };
                    }
                }
            }
            if far {
                return self.chunk_wrapped_far::<JUMP>(c, t);
            }
            for l in 0..LANES {
                let has = c.has_q[l] != 0.0;
                travel[l] = if has { travel[l] } else { 0.0 };
                jump[l] = if has { jump[l] } else { 0.0 };
            }
        }
        let mut primary = [0.0f64; LANES];
        for l in 0..LANES {
            primary[l] = if c.label[l] != t.label { 1.0 } else { jump[l] };
        }
        (primary, travel)
    }

    /// [`CountModel::chunk_with`] through [`crate::robot::wrap`] itself (joint steps more than one period away).
    #[cold]
    fn chunk_wrapped_far<const JUMP: bool>(&self, c: &Chunk, t: &Target) -> ([f64; LANES], [f64; LANES]) {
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
        (primary, travel)
    }

    #[inline(always)]
    fn bound_with<const JUMP: bool>(&self, g: &GroupLanes, t: &Target) -> ([f64; LANES], [f64; LANES]) {
        let s = &self.settings;
        let bound = self.jump.unwrap_or([0.0; 6]);
        let mut travel = [0.0f64; LANES];
        let mut jump = [0.0f64; LANES];
        if t.has_q {
            for i in 0..6 {
                let d = box_distance(t.q[i], &g.lo[i], &g.hi[i], s.wrap[i]);
                let w = s.weights[i];
                for l in 0..LANES {
                    travel[l] = if i == 0 { w * d[l] } else { travel[l] + w * d[l] };
                    if JUMP {
                        jump[l] = if d[l] > bound[i] { 1.0 } else { jump[l] };
                    }
                }
            }
        }
        let mut p = [0.0f64; LANES];
        let mut sec = [0.0f64; LANES];
        for l in 0..LANES {
            p[l] = g.p[l] + if g.label[l] != t.label { 1.0 } else { jump[l] };
            sec[l] = g.s[l] + travel[l];
        }
        (p, sec)
    }
}

impl EdgeModel for CountModel {
    #[inline(always)]
    fn chunk(&self, c: &Chunk, t: &Target) -> ([f64; LANES], [f64; LANES]) {
        if self.jump.is_some() {
            self.chunk_with::<true>(c, t)
        } else {
            self.chunk_with::<false>(c, t)
        }
    }

    #[inline(always)]
    fn bound(&self, g: &GroupLanes, t: &Target) -> ([f64; LANES], [f64; LANES]) {
        if self.jump.is_some() {
            self.bound_with::<true>(g, t)
        } else {
            self.bound_with::<false>(g, t)
        }
    }

    fn sort_joint(&self, lo: &[f64; 6], hi: &[f64; 6]) -> usize {
        let scale = |i: usize| match &self.jump {
            Some(b) => b[i],
            None => 1.0 / self.settings.weights[i].max(f64::MIN_POSITIVE),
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
struct Best {
    p: [f64; LANES],
    s: [f64; LANES],
    idx: [f64; LANES],
}

impl Best {
    const NONE: Best = Best {
        p: [f64::INFINITY; LANES],
        s: [f64::INFINITY; LANES],
        idx: [f64::INFINITY; LANES],
    };

    /// The lexicographic minimum over the lanes.
    #[inline(always)]
    fn reduce(&self) -> (Cost, f64) {
        let mut k = 0;
        for l in 1..LANES {
            if less(self.p[l], self.s[l], self.idx[l], self.p[k], self.s[k], self.idx[k]) {
                k = l;
            }
        }
        (
            Cost {
                primary: self.p[k],
                secondary: self.s[k],
            },
            self.idx[k],
        )
    }
}

#[inline(always)]
fn less(p: f64, s: f64, i: f64, bp: f64, bs: f64, bi: f64) -> bool {
    // Non-short-circuit forms, so that lanes compile to masks.
    (p < bp) | ((p == bp) & ((s < bs) | ((s == bs) & (i < bi))))
}

/// Evaluates `chunks` against `t`, folding into `best`. `ORDERED`: the chunks hold candidates in
/// index order (lane `l` of chunk `c` is candidate `c * LANES + l`), so within a lane a later
/// candidate has a higher index and a strict `<` on the cost alone keeps the lowest index.
#[inline(always)]
fn scan<M: EdgeModel, const ORDERED: bool>(model: &M, chunks: &[Chunk], t: &Target, best: &mut Best) {
    for c in chunks {
        let (ep, es) = model.chunk(c, t);
        for l in 0..LANES {
            let p = c.p[l] + ep[l];
            let s = c.s[l] + es[l];
            let take = if ORDERED {
                (p < best.p[l]) | ((p == best.p[l]) & (s < best.s[l]))
            } else {
                less(p, s, c.idx[l], best.p[l], best.s[l], best.idx[l])
            };
            best.p[l] = if take { p } else { best.p[l] };
            best.s[l] = if take { s } else { best.s[l] };
            best.idx[l] = if take { c.idx[l] } else { best.idx[l] };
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
fn visit_super<M: EdgeModel>(
    model: &M,
    prev: &PrevLayer,
    sup: usize,
    t: &Target,
    best: &mut Best,
    incumbent: &mut Option<Cost>,
    bounds: &mut ([f64; SUPER], [f64; SUPER]),
) {
    let (bp, bs) = bounds;
    let (g0, g1) = prev.supers[sup];
    for (k, gl) in prev.boxes[g0 / LANES..g1 / LANES].iter().enumerate() {
        let (p, s) = model.bound(gl, t);
        bp[k * LANES..(k + 1) * LANES].copy_from_slice(&p);
        bs[k * LANES..(k + 1) * LANES].copy_from_slice(&s);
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
        scan::<M, false>(model, &prev.chunks[a..b], t, best);
        *incumbent = Some(best.reduce().0);
        bp[first] = f64::INFINITY;
    }
    for g in 0..n {
        let inc = incumbent.expect("set above");
        if above(bp[g], bs[g], &inc) {
            continue;
        }
        let (a, b) = prev.groups[g0 + g];
        scan::<M, false>(model, &prev.chunks[a..b], t, best);
        *incumbent = Some(best.reduce().0);
    }
}

/// The best predecessor of `t` in `prev`: its cost-to-come plus edge cost, and its index.
#[inline(always)]
fn best_predecessor<M: EdgeModel>(model: &M, prev: &PrevLayer, t: &Target, scratch: &mut Scratch) -> (Cost, usize) {
    let mut best = Best::NONE;
    if prev.supers.is_empty() {
        scan::<M, true>(model, &prev.chunks, t, &mut best);
    } else {
        let supers = prev.supers.len();
        scratch.p.clear();
        scratch.s.clear();
        for sb in &prev.super_boxes {
            let (p, s) = model.bound(sb, t);
            scratch.p.extend_from_slice(&p);
            scratch.s.extend_from_slice(&s);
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
        visit_super(model, prev, first, t, &mut best, &mut incumbent, &mut bounds);
        for u in 0..supers {
            let inc = incumbent.expect("set by the first supergroup");
            if u == first || above(sp[u], ss[u], &inc) {
                continue;
            }
            visit_super(model, prev, u, t, &mut best, &mut incumbent, &mut bounds);
        }
    }
    let (cost, idx) = best.reduce();
    (cost, idx as usize)
}

/// Relaxes one layer: for each candidate of `layer`, its cost-to-come and best predecessor.
pub(crate) fn relax<M: EdgeModel>(
    model: &M,
    prev: &PrevLayer,
    layer: &[Candidate],
    costs: &mut [Cost],
    preds: &mut [usize],
    scratch: &mut Scratch,
) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2, checked just above.
            unsafe { relax_avx2(model, prev, layer, costs, preds, scratch) };
            return;
        }
    }
    relax_portable(model, prev, layer, costs, preds, scratch);
}

#[inline(always)]
fn relax_portable<M: EdgeModel>(
    model: &M,
    prev: &PrevLayer,
    layer: &[Candidate],
    costs: &mut [Cost],
    preds: &mut [usize],
    scratch: &mut Scratch,
) {
    // The targets first, in their own pass: building one right before its use stalls on store
    // forwarding (its joint values are stored and reloaded at other widths).
    scratch.targets.clear();
    scratch.targets.extend(layer.iter().map(Target::of));
    let targets = std::mem::take(&mut scratch.targets);
    for (k, t) in targets.iter().enumerate() {
        let (cost, j) = best_predecessor(model, prev, t, scratch);
        costs[k] = cost;
        preds[k] = j;
    }
    scratch.targets = targets;
}

/// [`relax_portable`] compiled for AVX2: wider lanes, the same operations in the same order (no
/// fused multiply-add is formed: Rust never contracts `a * b + c`), so the same bits.
///
/// # Safety
/// Only on a CPU with AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn relax_avx2<M: EdgeModel>(
    model: &M,
    prev: &PrevLayer,
    layer: &[Candidate],
    costs: &mut [Cost],
    preds: &mut [usize],
    scratch: &mut Scratch,
) {
    relax_portable(model, prev, layer, costs, preds, scratch);
}
