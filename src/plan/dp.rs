//! The exact planner's dynamic programme over one covered stretch: the forward pass in layer order
//! (each layer's minima by the kernel of `kernel.rs`) and the backtrack along stored predecessors,
//! with the tie-break rule of [`crate::plan::exact`]; and every stretch of an availability solved
//! and joined.

use rayon::prelude::*;

use super::cost::Cost;
use super::kernel::{relax, EdgeModel, PrevLayer, Scratch};
use super::result::{MotionChecks, StretchOptimum};
use crate::candidates::{runs_of, Availability, Candidate};

/// What the forward passes found: per point the chosen candidate, per covered stretch its optimum,
/// and in a cell the blocked points and the motion checks.
pub(crate) struct Solved {
    pub(crate) choice: Vec<Option<usize>>,
    pub(crate) stretches: Vec<StretchOptimum>,
    pub(crate) blocked: Vec<usize>,
    pub(crate) motions: Option<MotionChecks>,
}

/// Solves every covered stretch (in parallel when there are several) and joins their choices.
pub(crate) fn solve_stretches<M: EdgeModel>(
    model: &M,
    availability: &Availability,
) -> (Vec<Option<usize>>, Vec<StretchOptimum>) {
    let pts = availability.points();
    let covered: Vec<bool> = pts.iter().map(|p| !p.is_empty()).collect();
    let runs = runs_of(&covered);
    let solved: Vec<(Vec<usize>, Cost)> = if runs.len() > 1 {
        runs.par_iter()
            .map(|r| solve_stretch(model, r.first - 1, &pts[r.first - 1..r.last]))
            .collect()
    } else {
        runs.iter()
            .map(|r| solve_stretch(model, r.first - 1, &pts[r.first - 1..r.last]))
            .collect()
    };
    let mut choice = vec![None; pts.len()];
    let mut stretches = Vec::with_capacity(runs.len());
    for (run, (local, cost)) in runs.iter().zip(solved) {
        for (slot, k) in choice[run.first - 1..run.last].iter_mut().zip(local) {
            *slot = Some(k);
        }
        stretches.push(StretchOptimum { run: *run, cost });
    }
    (choice, stretches)
}

/// The optimum of one covered stretch (every layer non-empty; `first` is the 0-based index of its
/// first point along the path): per point the chosen candidate, and the optimal cost.
fn solve_stretch<M: EdgeModel>(model: &M, first: usize, layers: &[Vec<Candidate>]) -> (Vec<usize>, Cost) {
    let (choice, cost, _) = solve_stretch_blocked(model, first, layers);
    (choice, cost)
}

/// [`solve_stretch`], and the first layer (0-based in `layers`) none of whose candidates has a
/// finite primary cost-to-come, if any: a model that removes edges (infinite primary) can cut a
/// stretch there, and the choice is then meaningless from that layer on.
pub(crate) fn solve_stretch_blocked<M: EdgeModel>(
    model: &M,
    first: usize,
    layers: &[Vec<Candidate>],
) -> (Vec<usize>, Cost, Option<usize>) {
    let width = layers.iter().map(Vec::len).max().unwrap_or(0);
    if width <= 1 << 8 {
        forward_backtrack::<M, u8>(model, first, layers, width)
    } else if width <= 1 << 16 {
        forward_backtrack::<M, u16>(model, first, layers, width)
    } else {
        forward_backtrack::<M, u32>(model, first, layers, width)
    }
}

/// A compact predecessor index (local candidate index at the previous point).
trait Pred: Copy + Default + Send {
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

impl Pred for u16 {
    #[inline]
    fn from_index(k: usize) -> u16 {
        k as u16 // width <= 65536 checked by the caller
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

/// Forward pass over the layers of one stretch, then the backtrack.
fn forward_backtrack<M: EdgeModel, P: Pred>(
    model: &M,
    first: usize,
    layers: &[Vec<Candidate>],
    width: usize,
) -> (Vec<usize>, Cost, Option<usize>) {
    let n = layers.len();
    let mut offsets = Vec::with_capacity(n + 1);
    let mut total = 0usize;
    for l in layers {
        offsets.push(total);
        total += l.len();
    }
    offsets.push(total);
    let mut pred: Vec<P> = vec![P::default(); total];
    let mut prev_costs = vec![Cost::ZERO; width];
    let mut cur_costs = vec![Cost::ZERO; width];
    let mut local = vec![0usize; width];
    let mut scratch = Scratch::default();
    let mut prev = PrevLayer::default();
    let mut blocked = None;
    for (k, c) in prev_costs[..layers[0].len()].iter_mut().enumerate() {
        c.primary = model.start_cost(first, k);
    }
    prev.load(model, &layers[0], &prev_costs[..layers[0].len()]);
    for i in 1..n {
        let layer = &layers[i];
        let m = layer.len();
        // The step into point `first + i` is step `first + i - 1` of the path.
        relax(
            model,
            &prev,
            first + i - 1,
            layer,
            &mut cur_costs[..m],
            &mut local[..m],
            &mut scratch,
        );
        for (slot, &j) in pred[offsets[i]..offsets[i + 1]].iter_mut().zip(&local[..m]) {
            *slot = P::from_index(j);
        }
        if blocked.is_none() && cur_costs[..m].iter().all(|c| c.primary == f64::INFINITY) {
            blocked = Some(i);
        }
        debug_assert!(prev.len() == layers[i - 1].len());
        prev.load(model, layer, &cur_costs[..m]);
        std::mem::swap(&mut prev_costs, &mut cur_costs);
    }
    // Lowest index among the minima at the last point: strict < while scanning in index order.
    let end = first + n - 1;
    let last: Vec<Cost> = prev_costs[..layers[n - 1].len()]
        .iter()
        .enumerate()
        .map(|(k, c)| {
            *c + Cost {
                primary: model.end_cost(end, k),
                secondary: 0.0,
            }
        })
        .collect();
    let mut k = 0;
    for j in 1..last.len() {
        if last[j] < last[k] {
            k = j;
        }
    }
    let optimum = last[k];
    let mut choice = vec![0usize; n];
    for i in (0..n).rev() {
        choice[i] = k;
        if i > 0 {
            k = pred[offsets[i] + k].index();
        }
    }
    (choice, optimum, blocked)
}
