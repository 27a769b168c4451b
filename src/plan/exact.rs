//! The exact planner: a shortest path over the layered (point x candidate) graph, by a dynamic
//! programme in layer order.
//!
//! # The problem
//! Points `i = 1..n`, each with its available candidates `C_i` (docs/conventions.md section 5). For a stretch of
//! consecutive covered points `[f, l]` the planner solves
//!
//! ```text
//! minimise_lex  ( sum_{i=f}^{l-1} primary(c_i, c_{i+1}),  sum_{i=f}^{l-1} secondary(c_i, c_{i+1}) )
//! over          c_i in C_i
//! ```
//!
//! where `primary` is the chosen criterion ([`Criterion::Label`]: a change of branch label;
//! [`Criterion::Reconfiguration`]: a label change or a jump beyond the continuity bound) and
//! `secondary` is weighted joint travel ([`PlanSettings::secondary`]). The comparison is
//! lexicographic: the integer primary cost exactly, then the secondary cost with
//! [`f64::total_cmp`]. Uncovered points (no candidate) split the path into independent stretches;
//! each stretch is solved optimally and the [`ExactStatus`] says whether the path as a whole is
//! feasible. An uncoverable path is a status, never an `Err`, never a panic, never a silent drop.
//!
//! # The algorithm and why it is exact
//! This is the shortest source-to-sink path in the layered graph of [`crate::plan::graph`]: every
//! edge joins consecutive layers, so the graph is a DAG whose topological order is the layer order,
//! and a single forward pass (`cost_i(k) = min_j cost_{i-1}(j) + edge(j, k)`) followed by a backtrack
//! along stored predecessors is exact. It is exact for the floating-point sums too, not only up to
//! rounding: `x -> fl(x + e)` is monotone, so the minimum of the rounded left-to-right sums over all
//! paths equals the DP's value, bit for bit. The tests check it against brute-force enumeration and
//! against petgraph's Dijkstra on the same graph.
//!
//! # Tie-break rule (deterministic)
//! - Forward pass: at each candidate `k` of point `i`, the predecessor is the **lowest-indexed**
//!   candidate `j` of point `i - 1` among those reaching the lexicographic minimum (candidates are
//!   scanned in index order and only a strictly smaller cost replaces the incumbent).
//! - End of a stretch: the **lowest-indexed** candidate among the minimal ones at its last point.
//! - Backtrack: follows the stored predecessors, so the plan is a function of the input alone.
//!
//! Candidate indices are positions in [`Availability::points`], which orders candidates by branch
//! index and then copy order; the same input always gives the same plan.
//!
//! # Speed
//! Flat arrays only: one predecessor index per candidate (a byte up to 256 candidates per point),
//! two rolling cost rows, and each previous layer in structure-of-arrays form so that the joint
//! steps of a candidate against all its predecessors vectorise. At 8 candidates per point (64
//! transitions) this plans 10^6 points in about 0.6-1 s on this (shared) machine (`benches/plan.rs`;
//! petgraph's Dijkstra on the same graph is an order of magnitude slower and needs `O(n c^2)`
//! memory for the edges).

use std::cmp::Ordering;

use super::cost::Cost;
use super::result::{Certificate, ExactStatus, Plan, StretchOptimum};
use super::settings::{Criterion, PlanSettings};
use super::strategy::{Problem, Strategy};
use crate::candidates::{Availability, Candidate, Run};
use crate::error::{Error, Result};
use crate::robot::wrap;

/// The exact planner (lexicographic: primary criterion, then weighted joint travel). Strategy name
/// `exact`. See the module docs for the problem, the proof sketch and the tie-break rule.
///
/// # Example
/// ```
/// use ikpath::candidates::{Availability, Candidate, CandidateSet};
/// use ikpath::kinematics::Branch;
/// use ikpath::plan::{Exact, ExactStatus, PlanSettings, Problem};
/// let c = |k: usize| Candidate::labelled(Branch::PAPER[k]);
/// // point 2 has both labels; the rule "keep 1 while available" would switch once, so does the optimum.
/// let a = Availability::new(CandidateSet::Paper4, vec![vec![c(0)], vec![c(0), c(1)], vec![c(1)], vec![c(0), c(1)]]).unwrap();
/// let p = Exact::default().solve(&Problem::new(&a, &PlanSettings::default())).unwrap();
/// let cert = p.certificate.as_ref().unwrap();
/// assert_eq!(cert.status, ExactStatus::Optimal);
/// assert_eq!(cert.cost.primary, 1.0);
/// assert_eq!(p.metrics.label_switches, 1);
/// assert_eq!(p.choice(), vec![Some(0), Some(0), Some(0), Some(1)]);
/// ```
#[derive(Debug, Clone, Default)]
pub struct Exact {}

impl Exact {
    /// Plans optimally and returns the plan with its [`Certificate`] (optimal cost per stretch and
    /// in total, status).
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] for invalid settings ([`PlanSettings::validate`]) or an
    /// availability too large to index (more than `u32::MAX` candidates at one point). An
    /// uncovered point is not an error: see [`ExactStatus::Infeasible`].
    ///
    /// # Complexity
    /// Time `O(sum_i |C_i| |C_{i+1}|)` (64 transitions per point at 8 candidates); memory
    /// `O(sum_i |C_i|)`: one predecessor byte per candidate (when no point has more than 256
    /// candidates; 4 bytes otherwise) plus two cost rows.
    pub fn solve(&self, problem: &Problem<'_>) -> Result<Plan> {
        problem.settings.validate()?;
        let availability = problem.availability;
        let width = availability.points().iter().map(Vec::len).max().unwrap_or(0);
        let (choice, stretches) = if width <= 1 << 8 {
            forward_backtrack::<u8>(availability, problem.settings, width)
        } else if u32::try_from(width).is_ok() {
            forward_backtrack::<u32>(availability, problem.settings, width)
        } else {
            return Err(Error::InvalidSetting {
                field: "availability".into(),
                value: width.to_string(),
                reason: "more than u32::MAX candidates at one point".into(),
            });
        };
        let plan = Plan::from_choice(self.name(), availability, problem.settings, choice)?;
        let status = if plan.metrics.feasible {
            ExactStatus::Optimal
        } else {
            ExactStatus::Infeasible {
                uncovered: plan.metrics.uncovered.clone(),
            }
        };
        let cost = stretches.iter().fold(Cost::ZERO, |acc, s| acc + s.cost);
        Ok(plan.with_certificate(Certificate {
            status,
            cost,
            stretches,
        }))
    }
}

impl Strategy for Exact {
    fn name(&self) -> String {
        "exact".into()
    }

    fn choose(&self, problem: &Problem<'_>) -> Result<Vec<Option<usize>>> {
        Ok(self.solve(problem)?.choice())
    }

    fn plan(&self, problem: &Problem<'_>) -> Result<Plan> {
        self.solve(problem)
    }
}

/// A compact predecessor index (local candidate index at the previous point).
trait Pred: Copy + Default {
    fn from_index(k: usize) -> Self;
    fn index(self) -> usize;
}

impl Pred for u8 {
    #[inline]
    fn from_index(k: usize) -> u8 {
        k as u8 // width <= 256 checked by the caller
    }
    #[inline]
    fn index(self) -> usize {
        usize::from(self)
    }
}

impl Pred for u32 {
    #[inline]
    fn from_index(k: usize) -> u32 {
        k as u32 // width <= u32::MAX checked by the caller
    }
    #[inline]
    fn index(self) -> usize {
        self as usize
    }
}

/// Lanes of the layer kernel: predecessors are processed in chunks of this many, in
/// structure-of-arrays form, so that the joint-step arithmetic vectorises.
const LANES: usize = 8;

/// One layer in structure-of-arrays form, padded to a multiple of [`LANES`] (padding lanes hold
/// zeros and are never read back as candidates).
#[derive(Debug, Default)]
struct SoaLayer {
    len: usize,
    /// `q[chunk * 6 + joint][lane]`.
    q: Vec<[f64; LANES]>,
    /// `label[chunk][lane]`: branch index.
    label: Vec<[u8; LANES]>,
    /// Whether every candidate of the layer has joint values.
    joints: bool,
}

impl SoaLayer {
    fn load(&mut self, layer: &[Candidate]) {
        let chunks = layer.len().div_ceil(LANES);
        self.len = layer.len();
        self.q.clear();
        self.q.resize(chunks * 6, [0.0; LANES]);
        self.label.clear();
        self.label.resize(chunks, [0; LANES]);
        self.joints = true;
        for (k, c) in layer.iter().enumerate() {
            let (chunk, lane) = (k / LANES, k % LANES);
            self.label[chunk][lane] = c.branch.index() as u8;
            match &c.q {
                Some(q) => {
                    for (i, v) in q.iter().enumerate() {
                        self.q[chunk * 6 + i][lane] = *v;
                    }
                }
                None => self.joints = false,
            }
        }
    }
}

/// The best predecessor of candidate `b` among the previous layer `prev` (costs `pv`): the
/// lexicographic minimum of `pv[j] + transition(prev[j], b)`, lowest `j` on ties. Both layers
/// carry joint values. `JUMP`: the reconfiguration criterion with a continuity bound.
///
/// The arithmetic is that of [`Cost::transition`] term by term (same step, same summation order),
/// so the result is bit-identical; the tests check the DP against the graph built with
/// [`Cost::transition`] bit for bit.
#[inline]
fn best_predecessor<const JUMP: bool>(
    settings: &PlanSettings,
    bound: &[f64; 6],
    prev: &SoaLayer,
    pv: &[Cost],
    qb: &[f64; 6],
    lb: u8,
) -> (Cost, usize) {
    let mut best = Cost::ZERO;
    let mut arg = 0; // set from lane 0 of chunk 0 (a layer has at least one candidate)
    for chunk in 0..prev.label.len() {
        let mut travel = [0.0f64; LANES];
        let mut jump = [false; LANES];
        for i in 0..6 {
            let qa = &prev.q[chunk * 6 + i];
            let mut d = [0.0f64; LANES];
            for l in 0..LANES {
                d[l] = qb[i] - qa[l];
            }
            if settings.wrap[i]
                && d.iter()
                    .any(|&x| !(x > -std::f64::consts::PI && x <= std::f64::consts::PI))
            {
                for x in &mut d {
                    *x = wrap(*x);
                }
            }
            let w = settings.weights[i];
            for l in 0..LANES {
                let step = d[l].abs();
                travel[l] = if i == 0 { w * step } else { travel[l] + w * step };
                if JUMP {
                    jump[l] |= step > bound[i];
                }
            }
        }
        let labels = &prev.label[chunk];
        let base = chunk * LANES;
        let live = LANES.min(prev.len - base);
        let mut primary = [0.0f64; LANES];
        let mut secondary = [0.0f64; LANES];
        for l in 0..live {
            primary[l] = pv[base + l].primary + f64::from(u8::from(labels[l] != lb || (JUMP && jump[l])));
            secondary[l] = pv[base + l].secondary + travel[l];
        }
        // The scan: strict `<` in index order keeps the lowest index among equal costs.
        let from = if chunk == 0 {
            best = Cost {
                primary: primary[0],
                secondary: secondary[0],
            };
            arg = 0;
            1
        } else {
            0
        };
        for l in from..live {
            let less = primary[l] < best.primary || (primary[l] == best.primary && secondary[l] < best.secondary);
            if less {
                best = Cost {
                    primary: primary[l],
                    secondary: secondary[l],
                };
                arg = base + l;
            }
        }
    }
    (best, arg)
}

/// Forward pass over the layers, then a backtrack per stretch. `width` is the largest layer.
fn forward_backtrack<P: Pred>(
    availability: &Availability,
    settings: &PlanSettings,
    width: usize,
) -> (Vec<Option<usize>>, Vec<StretchOptimum>) {
    let pts = availability.points();
    let n = pts.len();
    // offsets[i]: position of point i's first candidate in the flat predecessor array.
    let mut offsets = Vec::with_capacity(n + 1);
    let mut total = 0usize;
    for p in pts {
        offsets.push(total);
        total += p.len();
    }
    offsets.push(total);
    let mut pred: Vec<P> = vec![P::default(); total];
    let mut prev = vec![Cost::ZERO; width];
    let mut cur = vec![Cost::ZERO; width];
    // (first, last, best end candidate) per stretch, 0-based points.
    let mut ends: Vec<(usize, usize, usize)> = Vec::new();
    let mut stretches = Vec::new();
    let mut start: Option<usize> = None;
    let mut soa_prev = SoaLayer::default();
    let mut soa_cur = SoaLayer::default();
    let jump_bound = match (settings.criterion, settings.continuity) {
        (Criterion::Reconfiguration, Some(c)) => Some(c),
        _ => None,
    };

    let mut close = |first: usize, last: usize, costs: &[Cost], ends: &mut Vec<(usize, usize, usize)>| {
        // Lowest index among the minima: strict < while scanning in index order.
        let mut k = 0;
        for j in 1..costs.len() {
            if costs[j].lex_cmp(&costs[k]) == Ordering::Less {
                k = j;
            }
        }
        ends.push((first, last, k));
        stretches.push(StretchOptimum {
            run: Run {
                first: first + 1,
                last: last + 1,
            },
            cost: costs[k],
        });
    };

    // Forward pass.
    for i in 0..n {
        let layer = &pts[i];
        if layer.is_empty() {
            if let Some(first) = start.take() {
                close(first, i - 1, &prev[..pts[i - 1].len()], &mut ends);
            }
            continue;
        }
        if start.is_none() {
            start = Some(i);
            prev[..layer.len()].fill(Cost::ZERO);
            soa_prev.load(layer);
            continue;
        }
        let before = &pts[i - 1];
        let pv = &prev[..before.len()];
        let back = &mut pred[offsets[i]..offsets[i + 1]];
        soa_cur.load(layer);
        if soa_prev.joints && soa_cur.joints {
            // Fast path: the vectorised kernel.
            for (k, b) in layer.iter().enumerate() {
                let (qb, lb) = (b.q.unwrap_or_default(), b.branch.index() as u8);
                let (best, arg) = match &jump_bound {
                    Some(bound) => best_predecessor::<true>(settings, bound, &soa_prev, pv, &qb, lb),
                    None => best_predecessor::<false>(settings, &[0.0; 6], &soa_prev, pv, &qb, lb),
                };
                cur[k] = best;
                back[k] = P::from_index(arg);
            }
            std::mem::swap(&mut prev, &mut cur);
            std::mem::swap(&mut soa_prev, &mut soa_cur);
            continue;
        }
        for (k, b) in layer.iter().enumerate() {
            let mut best = pv[0] + Cost::transition(settings, &before[0], b);
            let mut arg = 0;
            for j in 1..before.len() {
                let c = pv[j] + Cost::transition(settings, &before[j], b);
                if c.lex_cmp(&best) == Ordering::Less {
                    best = c;
                    arg = j;
                }
            }
            cur[k] = best;
            back[k] = P::from_index(arg);
        }
        std::mem::swap(&mut prev, &mut cur);
        std::mem::swap(&mut soa_prev, &mut soa_cur);
    }
    if let Some(first) = start {
        close(first, n - 1, &prev[..pts[n - 1].len()], &mut ends);
    }

    // Backtrack.
    let mut choice = vec![None; n];
    for &(first, last, end) in &ends {
        let mut k = end;
        for i in (first..=last).rev() {
            choice[i] = Some(k);
            if i > first {
                k = pred[offsets[i] + k].index();
            }
        }
    }
    (choice, stretches)
}
