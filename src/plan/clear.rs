//! The exact planner in a cell: lazy edge checking over the layered graph, so that the plan is
//! optimal among the plans whose every motion is clear.
//!
//! # The problem
//! With a collision checker ([`crate::collision::Checker`], [`crate::plan::Problem::checker`]) the candidates
//! are already clear (the vertex filter, [`crate::candidates::Availability::without_collisions`]);
//! an edge of the layered graph, candidate `j` at point `i` to candidate `k` at point `i + 1`, is
//! an edge only when the straight joint motion between them is certified clear
//! ([`Checker::certify_straight`]: conservative advancement, so clear at every point of the motion,
//! not at samples; on wrap-aware joints the short way round, as the trajectory moves). That motion
//! is the planner's model of both kinds of step: the along-path motion between consecutive points
//! and a reconfiguration's rest-to-rest move. The exact planner then minimises its criterion
//! (module [`crate::plan::exact`]) over the plans whose every motion is an edge.
//!
//! # The algorithm: lazy edge evaluation
//! Certifying all `sum_i |C_i| |C_{i+1}|` edges up front would cost a certificate each, and almost
//! none of them is ever on an optimum. Per covered stretch:
//! 1. solve the dynamic programme on the graph without the edges known to collide (a removed edge
//!    costs `+inf`);
//! 2. certify the plan's motions not certified before (in parallel; every certificate is kept, by
//!    step and candidate pair, for the rounds that follow);
//! 3. if every motion of the plan is clear, stop: it is the optimum among clear plans. Otherwise
//!    remove the motions that collide (or that the certificate could not prove clear) and go to 1.
//!    Before going back, where a motion collides, the motions of the same kind (the same labels,
//!    tool angles and `2 pi` copies at both ends) at the steps on either side are certified too,
//!    over windows that double while they hold colliding motions: a motion that sweeps through an
//!    obstacle usually does so at the neighbouring points as well, and the programme would find
//!    them one per round. (With detours the windows are not opened: a colliding reconfiguration
//!    may stay an edge, and each neighbour would cost a detour search the plan may never need.)
//!
//! **Why it is exact.** Every removed edge collides, so every clear plan is a plan of the reduced
//! graph, and the programme returns the reduced graph's optimum exactly (with its tie-break rule);
//! the plan it stops at is clear, hence optimal among clear plans. Each round removes at least one
//! edge, so it stops. The tests compare it with enumeration of every clear plan.
//!
//! **Which colliding edges were found does not change the plan.** With `G` the graph of clear
//! edges and `G'` any graph between it and the full graph (the rounds' reduced graphs), every
//! cost-to-come in `G'` is at most `G`'s. At the stop the plan is clear and optimal in `G'`, so
//! its end candidate and, step by step back, each predecessor it keeps reach `G'`'s minima with
//! clear motions, hence `G`'s equal minima; and of the candidates minimal in `G'`, those minimal in
//! `G` are a subset holding it. The lowest index among them is then the same in both, so the plan
//! is the programme's on `G` alone, tie-break included, however many colliding edges the windows
//! above removed beforehand.
//!
//! # Blocked steps
//! Where no candidate of a point can be reached from the start of its stretch by clear motions
//! (every cost-to-come there is `+inf` while only motions known to collide are removed, so also
//! when every collision is known), no clear plan crosses the step into that point. The stretch is
//! then planned in pieces, left to right: a piece runs from its start up to the first point its
//! clear motions cannot reach (solved as above), the next piece starts at that point, which is
//! listed in [`crate::plan::Certificate::blocked`]: the plan's motion into it is not clear, and the
//! trajectory's collision check says so. (What an edge is, is decided in one place, the verdicts
//! of [`EdgeCheck`].)
//!
//! # Detours
//! With detour settings, a reconfiguration (a change of label, or a joint jump) whose straight
//! motion is not clear is searched for a clear joint-space path ([`crate::detour`]). Found, it stays
//! an edge: under the count criteria at its cost as before (one reconfiguration), under the time
//! criterion charged the seconds its detour's rest-to-rest legs take beyond the direct motion.
//! Not found, it is removed like any colliding motion. The charge only raises an edge's cost, so
//! the reduced graphs of the rounds stay relaxations of the graph of clear motions and their
//! detours, and the argument above holds with "clear" read as "clear or detoured".

use std::collections::HashMap;

use rayon::prelude::*;

use super::cost::Cost;
use super::dp::{solve_stretch_blocked, Solved};
use super::kernel::{Chunk, EdgeModel, GroupLanes, Target, LANES};
use super::lanes::Lanes;
use super::result::{MotionChecks, StretchOptimum};
use super::settings::Criterion;
use super::settings::PlanSettings;
use crate::candidates::{runs_of, Availability, Candidate};
use crate::collision::Checker;
use crate::detour::{plan_detour_checked, DetourOptions, DetourProblem};
use crate::kinematics::Branch;
use crate::motion_time::{rest_to_rest_duration, RateLimits};
use crate::robot::{wrap, Joints};

/// The motions the planner asks about, and what it is told: per motion (from, to, radians) whether
/// it is an edge. The straight joint motion certified by the checker; with detours, a
/// reconfiguration whose straight motion is not clear is an edge where a detour is found, charged
/// under the time criterion the seconds its detour takes beyond the direct motion.
struct EdgeCheck<'a> {
    checker: &'a Checker,
    wrap: [bool; 6],
    detours: Option<&'a DetourOptions>,
    /// The rates of the time criterion (a detour's extra seconds are charged under it only).
    rates: Option<RateLimits>,
}

/// What the planner is told about one motion.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Verdict {
    /// Certified clear.
    Clear,
    /// Not clear, but a reconfiguration with a detour: an edge costing this much more (seconds
    /// under the time criterion, else 0).
    Detour(f64),
    /// Not an edge.
    Refused,
}

impl EdgeCheck<'_> {
    /// The motion the trajectory makes from `a` to `b`: straight in joint space, the short way round
    /// on wrap-aware joints.
    fn motion(&self, a: &Joints, b: &Joints) -> (Joints, Joints) {
        let to = std::array::from_fn(|j| {
            let d = b[j] - a[j];
            a[j] + if self.wrap[j] { wrap(d) } else { d }
        });
        (*a, to)
    }

    /// Per motion, whether it is an edge (certified clear).
    fn verdicts(&self, motions: &[(Joints, Joints)]) -> Vec<bool> {
        let straight: Vec<(Joints, Joints)> = motions.iter().map(|(a, b)| self.motion(a, b)).collect();
        self.checker
            .certify_all(&straight)
            .iter()
            .map(|m| m.is_clear())
            .collect()
    }

    /// Per motion (from, to, whether it is a reconfiguration), its [`Verdict`]: the certificate,
    /// then for a reconfiguration that is not clear the detour search (in parallel; deterministic
    /// for the detour settings' seed).
    fn verdicts_with_detours(&self, motions: &[(Joints, Joints, bool)]) -> Vec<Verdict> {
        let pairs: Vec<(Joints, Joints)> = motions.iter().map(|m| (m.0, m.1)).collect();
        let clear = self.verdicts(&pairs);
        motions
            .par_iter()
            .zip(clear)
            .map(|(&(a, b, reconf), clear)| {
                if clear {
                    return Verdict::Clear;
                }
                let Some(options) = self.detours.filter(|_| reconf) else {
                    return Verdict::Refused;
                };
                let (from, to) = self.motion(&a, &b);
                let problem = DetourProblem::new(from, to, options.limits);
                match plan_detour_checked(&problem, &options.settings, self.checker) {
                    Ok(d) => match d.waypoints() {
                        Some(w) => Verdict::Detour(self.rates.map_or(0.0, |r| {
                            let legs: f64 = w.windows(2).map(|e| rest_to_rest_duration(&r, &e[0], &e[1])).sum();
                            (legs - rest_to_rest_duration(&r, &from, &to)).max(0.0)
                        })),
                        None => Verdict::Refused,
                    },
                    Err(_) => Verdict::Refused,
                }
            })
            .collect()
    }
}

/// A model with some edges removed: `forbidden[s]` lists the (predecessor, target) index pairs
/// removed from path step `base + s`.
struct Forbidding<'m, M> {
    inner: &'m M,
    base: usize,
    forbidden: &'m [Vec<(u32, u32)>],
    /// Per path step `base + s`, edges (predecessor, target, extra cost) kept by a detour.
    charged: &'m [Vec<(u32, u32, f64)>],
}

impl<M: EdgeModel> Forbidding<'_, M> {
    fn at(&self, t: &Target) -> &[(u32, u32)] {
        t.step
            .checked_sub(self.base)
            .and_then(|s| self.forbidden.get(s))
            .map_or(&[], Vec::as_slice)
    }

    fn charged_at(&self, t: &Target) -> &[(u32, u32, f64)] {
        t.step
            .checked_sub(self.base)
            .and_then(|s| self.charged.get(s))
            .map_or(&[], Vec::as_slice)
    }
}

impl<M: EdgeModel> EdgeModel for Forbidding<'_, M> {
    // No cutoff: the inner model's seed could come from a removed edge.
    const PRUNES: bool = false;

    #[inline(always)]
    fn chunk<V: Lanes>(&self, c: &Chunk, t: &Target, _cutoff: f64) -> (V, V) {
        let (p, s) = self.inner.chunk::<V>(c, t, f64::INFINITY);
        let removed = self.at(t);
        let charged = self.charged_at(t);
        if removed.is_empty() && charged.is_empty() {
            return (p, s);
        }
        let mut lanes = [0.0; LANES];
        p.store(&mut lanes);
        for &(j, k, extra) in charged {
            if k as usize == t.idx {
                for (l, p) in lanes.iter_mut().enumerate() {
                    if c.idx[l] == f64::from(j) {
                        *p += extra;
                    }
                }
            }
        }
        for &(j, k) in removed {
            if k as usize == t.idx {
                for (l, p) in lanes.iter_mut().enumerate() {
                    if c.idx[l] == f64::from(j) {
                        *p = f64::INFINITY;
                    }
                }
            }
        }
        (V::load(&lanes), s)
    }

    #[inline(always)]
    fn bound<V: Lanes>(&self, g: &GroupLanes, t: &Target) -> (V, V) {
        // removing edges and charging detours only raise costs: the inner bound stays a lower bound
        self.inner.bound::<V>(g, t)
    }

    fn sort_joint(&self, lo: &[f64; 6], hi: &[f64; 6]) -> usize {
        self.inner.sort_joint(lo, hi)
    }

    fn group_by_primary(&self) -> bool {
        self.inner.group_by_primary()
    }

    fn start_cost(&self, point: usize, k: usize) -> f64 {
        self.inner.start_cost(point, k)
    }

    fn end_cost(&self, point: usize, k: usize) -> f64 {
        self.inner.end_cost(point, k)
    }
}

/// A motion of the layered graph: from candidate `j` of layer `i` to candidate `k` of layer `i + 1`.
type Motion = (usize, u32, u32);

/// A kind of motion: the label and tool angle (its bits) of the candidate at each end, and which
/// `2 pi` copy (its joint values' turns, `round(q / 2 pi)` per joint) each is.
type Kind = (Branch, u64, [i8; 6], Branch, u64, [i8; 6]);

/// The joint values of candidate `c` of layer `layer`.
fn q(layers: &[Vec<Candidate>], layer: usize, c: u32) -> Joints {
    layers[layer][c as usize].q.unwrap_or_default()
}

/// The kind of motion `j -> k` from layer `i`.
fn kind(layers: &[Vec<Candidate>], i: usize, j: u32, k: u32) -> Kind {
    let (a, b) = (&layers[i][j as usize], &layers[i + 1][k as usize]);
    let turns = |c: &Candidate| {
        c.q.unwrap_or_default()
            .map(|x| (x / std::f64::consts::TAU).round() as i8)
    };
    (
        a.branch,
        a.tool_angle.to_bits(),
        turns(a),
        b.branch,
        b.tool_angle.to_bits(),
        turns(b),
    )
}

/// The motions of the same kind as `(i, j, k)` (motion `j -> k` from layer `i`) from the layers
/// `steps`: between the candidates of the same labels and tool angles, of their `2 pi` copies
/// the nearest in joint space to `j` and `k` (where both ends have one).
fn same_kind(
    layers: &[Vec<Candidate>],
    (i, j, k): (usize, u32, u32),
    steps: std::ops::Range<usize>,
) -> Vec<(usize, u32, u32)> {
    let (a, b) = (&layers[i][j as usize], &layers[i + 1][k as usize]);
    let find = |layer: usize, c: &Candidate| {
        let q0 = c.q.unwrap_or_default();
        let far = |x: &Candidate| {
            let q = x.q.unwrap_or_default();
            (0..6).map(|m| (q[m] - q0[m]).abs()).fold(0.0, f64::max)
        };
        layers[layer]
            .iter()
            .enumerate()
            .filter(|(_, x)| x.branch == c.branch && x.tool_angle.to_bits() == c.tool_angle.to_bits())
            .min_by(|x, y| far(x.1).total_cmp(&far(y.1)))
            .map(|(p, _)| p as u32)
    };
    let last = layers.len().saturating_sub(1);
    (steps.start.min(last)..steps.end.min(last))
        .filter_map(|s| Some((s, find(s, a)?, find(s + 1, b)?)))
        .collect()
}

/// One covered stretch solved among clear plans: its pieces (0-based first point, choice, cost),
/// the blocked points (1-based), and the checks.
struct StretchClear {
    pieces: Vec<(usize, Vec<usize>, Cost)>,
    blocked: Vec<usize>,
    checks: MotionChecks,
}

/// Every covered stretch of `availability`, solved among clear plans (module docs), stretches in
/// parallel.
pub(crate) fn solve_clear<M: EdgeModel>(
    model: &M,
    availability: &Availability,
    settings: &PlanSettings,
    checker: &Checker,
    detours: Option<&DetourOptions>,
) -> Solved {
    let edges = EdgeCheck {
        checker,
        wrap: settings.wrap,
        detours,
        rates: match settings.criterion {
            Criterion::Time => settings.time.as_ref().map(|t| t.rates),
            _ => None,
        },
    };
    let pts = availability.points();
    let covered: Vec<bool> = pts.iter().map(|p| !p.is_empty()).collect();
    let runs = runs_of(&covered);
    let solved: Vec<StretchClear> = runs
        .par_iter()
        .map(|r| solve_stretch_clear(model, &edges, settings, r.first - 1, &pts[r.first - 1..r.last]))
        .collect();
    let mut choice = vec![None; pts.len()];
    let mut stretches = Vec::with_capacity(runs.len());
    let mut blocked = Vec::new();
    let mut checks = MotionChecks::default();
    for (run, s) in runs.iter().zip(solved) {
        let mut cost = Cost::ZERO;
        for (first, local, c) in s.pieces {
            for (slot, k) in choice[first..first + local.len()].iter_mut().zip(local) {
                *slot = Some(k);
            }
            cost = cost + c;
        }
        stretches.push(StretchOptimum { run: *run, cost });
        blocked.extend(s.blocked);
        checks.certified += s.checks.certified;
        checks.colliding += s.checks.colliding;
        checks.rounds += s.checks.rounds;
        checks.detours_found += s.checks.detours_found;
        checks.detours += s.checks.detours;
    }
    Solved {
        choice,
        stretches,
        blocked,
        motions: Some(checks),
    }
}

/// The motions of a piece's `choice` (its layers from `start` on) kept by a detour.
fn count_detours(choice: &[usize], start: usize, detoured: &HashMap<(usize, u32, u32), ()>) -> usize {
    choice
        .windows(2)
        .enumerate()
        .filter(|(i, w)| detoured.contains_key(&(start + i, w[0] as u32, w[1] as u32)))
        .count()
}

/// One covered stretch (0-based first point `first`, its layers): lazy edge evaluation on each
/// piece, from the stretch's start, a piece ending before the first layer that no clear motion
/// reaches from its start, the next piece starting there.
fn solve_stretch_clear<M: EdgeModel>(
    model: &M,
    edges: &EdgeCheck<'_>,
    settings: &PlanSettings,
    first: usize,
    layers: &[Vec<Candidate>],
) -> StretchClear {
    let mut forbidden: Vec<Vec<(u32, u32)>> = vec![Vec::new(); layers.len().saturating_sub(1)];
    let mut charged: Vec<Vec<(u32, u32, f64)>> = vec![Vec::new(); layers.len().saturating_sub(1)];
    let mut known: HashMap<(usize, u32, u32), bool> = HashMap::new();
    let mut detoured: HashMap<(usize, u32, u32), ()> = HashMap::new();
    let mut checks = MotionChecks::default();
    let mut pieces = Vec::new();
    let mut blocked = Vec::new();
    // pieces left to right: each from `start` up to the first point no clear motion reaches
    let mut start = 0;
    while start < layers.len() {
        let mut end = layers.len();
        loop {
            checks.rounds += 1;
            let model = Forbidding {
                inner: model,
                base: first + start,
                forbidden: &forbidden[start..end.saturating_sub(1).max(start)],
                charged: &charged[start..end.saturating_sub(1).max(start)],
            };
            let (choice, cost, cut) = solve_stretch_blocked(&model, first + start, &layers[start..end]);
            if let Some(b) = cut {
                // nothing reaches layer start + b along motions not known to collide: nor along
                // clear ones (the known collisions only grow), so the piece ends before it
                end = start + b;
                continue;
            }
            let unknown: Vec<(usize, u32, u32)> = (0..choice.len().saturating_sub(1))
                .map(|i| (start + i, choice[i] as u32, choice[i + 1] as u32))
                .filter(|key| !known.contains_key(key))
                .collect();
            if unknown.is_empty() {
                checks.detours += count_detours(&choice, start, &detoured);
                pieces.push((first + start, choice, cost));
                break;
            }
            // the plan's motions not certified before; without detours, where some collide, the
            // motions of the same kind (labels and tool angles) on either side of them, over
            // windows that double until no motion of the window collides (a colliding motion's
            // neighbours along the path usually collide too, and the programme would otherwise
            // find them one per round). With detours a colliding motion may stay an edge, and its
            // neighbours' detour searches are left until a plan asks for them.
            let mut asked = unknown;
            let mut changed = false;
            let mut w = 1usize;
            loop {
                let motions: Vec<(Joints, Joints, bool)> = asked
                    .iter()
                    .map(|&(i, j, k)| {
                        let (a, b) = (&layers[i][j as usize], &layers[i + 1][k as usize]);
                        let (qa, qb) = (q(layers, i, j), q(layers, i + 1, k));
                        (qa, qb, a.branch != b.branch || settings.is_jump(&qa, &qb))
                    })
                    .collect();
                let verdicts = edges.verdicts_with_detours(&motions);
                checks.certified += asked.len();
                // per kind, the first and last colliding motion of this batch
                let mut ends: HashMap<Kind, (Motion, Motion)> = HashMap::new();
                for (&(i, j, k), verdict) in asked.iter().zip(verdicts) {
                    known.insert((i, j, k), verdict != Verdict::Refused);
                    match verdict {
                        Verdict::Clear => continue,
                        Verdict::Detour(extra) => {
                            checks.colliding += 1;
                            checks.detours_found += 1;
                            detoured.insert((i, j, k), ());
                            if extra > 0.0 {
                                // the plan's cost changes: solve again with the charge
                                charged[i].push((j, k, extra));
                                changed = true;
                            }
                        }
                        Verdict::Refused => {
                            checks.colliding += 1;
                            forbidden[i].push((j, k));
                            changed = true;
                        }
                    }
                    let e = ends.entry(kind(layers, i, j, k)).or_insert(((i, j, k), (i, j, k)));
                    if i < e.0 .0 {
                        e.0 = (i, j, k);
                    }
                    if i > e.1 .0 {
                        e.1 = (i, j, k);
                    }
                }
                if edges.detours.is_some() {
                    break;
                }
                let mut around: Vec<(usize, u32, u32)> = ends
                    .values()
                    .flat_map(|&(lo, hi)| {
                        let before = lo.0.saturating_sub(w)..lo.0;
                        let after = hi.0 + 1..hi.0 + 1 + w;
                        same_kind(layers, lo, before)
                            .into_iter()
                            .chain(same_kind(layers, hi, after))
                    })
                    .filter(|key| !known.contains_key(key))
                    .collect();
                around.sort_unstable();
                around.dedup();
                if around.is_empty() {
                    break;
                }
                asked = around;
                w = w.saturating_mul(2);
            }
            let all_clear = !changed;
            if all_clear {
                checks.detours += count_detours(&choice, start, &detoured);
                pieces.push((first + start, choice, cost));
                break;
            }
        }
        if end < layers.len() {
            blocked.push(first + end + 1);
        }
        start = end;
    }
    pieces.sort_by_key(|p| p.0);
    blocked.sort_unstable();
    StretchClear {
        pieces,
        blocked,
        checks,
    }
}
