//! The exact planner: a shortest path over the layered (point x candidate) graph, by a dynamic
//! programme in layer order.
//!
//! # The problem
//! Points `i = 1..n`, each with its available candidates `C_i` (branches, their `2pi` copies and,
//! with a free tool axis, the sampled tool angles; docs/conventions.md section 5). For a stretch of consecutive covered points
//! `[f, l]` the planner solves
//!
//! ```text
//! minimise_lex  ( sum_{i=f}^{l-1} primary(c_i, c_{i+1}),  sum_{i=f}^{l-1} secondary(c_i, c_{i+1}) )
//! over          c_i in C_i
//! ```
//!
//! where `primary` is the chosen criterion ([`Criterion::Label`](crate::plan::Criterion::Label): a change of branch label;
//! [`Criterion::Reconfiguration`](crate::plan::Criterion::Reconfiguration): a label change or a jump beyond the continuity bound;
//! [`Criterion::Time`](crate::plan::Criterion::Time): the step's duration under the timing model of [`crate::plan::time`]) and
//! `secondary` is weighted joint travel ([`PlanSettings::secondary`](crate::plan::PlanSettings::secondary)); an edge's cost is
//! [`Cost::edge`]. The comparison is lexicographic ([`Cost::lex_cmp`]). Uncovered points (no
//! candidate) split the path into independent stretches; each stretch is solved optimally and the
//! [`ExactStatus`] says whether the path as a whole is feasible. An uncoverable path is a status,
//! never an `Err`, never a panic, never a silent drop.
//!
//! # The algorithm and why it is exact
//! This is the shortest source-to-sink path in the layered graph of [`crate::plan::graph`]: every
//! edge joins consecutive layers, so the graph is a DAG whose topological order is the layer order,
//! and a single forward pass (`cost_i(k) = min_j cost_{i-1}(j) + edge(j, k)`) followed by a backtrack
//! along stored predecessors is exact. It is exact for the floating-point sums too, not only up to
//! rounding: the primary counts are integers, which `f64` adds exactly, and `x -> fl(x + e)` is
//! monotone, so the minimum of the rounded left-to-right sums over all paths equals the DP's value,
//! bit for bit. Under the time criterion the primary is a sum of durations; the same monotonicity
//! makes the DP's primary the least rounded left-to-right sum over all plans, bit for bit. The
//! secondary then breaks ties among the plans with that primary, exactly except where two
//! different partial sums of durations round to the same value at a later step (the DP has kept
//! only the smaller one): the plan is still a least-duration plan. Each layer's minimum is found by the kernel of `plan/kernel.rs`: lanes of four
//! predecessors, and on wide layers a branch and bound over groups of predecessors whose lower
//! bounds never exceed a member's computed cost, so it returns exactly the brute-force minimum
//! (ties included). The tests check the planner against brute-force enumeration and against
//! petgraph's Dijkstra on the same graph, bit for bit, with and without a free tool axis.
//!
//! # Tie-break rule (deterministic)
//! - Forward pass: at each candidate `k` of point `i`, the predecessor is the **lowest-indexed**
//!   candidate `j` of point `i - 1` among those reaching the lexicographic minimum.
//! - End of a stretch: the **lowest-indexed** candidate among the minimal ones at its last point.
//! - Backtrack: follows the stored predecessors, so the plan is a function of the input alone.
//!
//! Candidate indices are positions in [`Availability::points`](crate::candidates::Availability::points), which orders candidates by branch
//! index, then tool angle, then copy order; the same input always gives the same plan.
//!
//! # Speed and memory
//! Flat arrays only: one predecessor index per candidate (a byte up to 256 candidates per point, two
//! bytes up to 65536), two rolling cost rows, the previous layer in structure-of-arrays form.
//! Independent stretches (between uncovered points) are solved in parallel (rayon). Measured
//! figures are in `benches/plan.rs` and the README; petgraph's Dijkstra on the same graph is an order
//! of magnitude slower and needs `O(n c^2)` memory for the edges.

use super::clear::solve_clear;
use super::cost::Cost;
use super::dp::{solve_stretches, Solved};
use super::kernel::{CountModel, EdgeModel};
use super::result::{Certificate, ExactStatus, Plan};
use super::settings::Criterion;
use super::strategy::{Problem, Strategy};
use super::time::check_time;
use super::time_kernel::TimeEdges;
use crate::error::{Error, Result};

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
    /// [`Error::InvalidSetting`] for invalid settings ([`PlanSettings::validate`](crate::plan::PlanSettings::validate)) or an
    /// availability too large to index (more than `u32::MAX` candidates at one point); under
    /// [`Criterion::Time`], an availability without joint values or a time model of another
    /// length ([`TimeModel::validate_for`](crate::plan::TimeModel::validate_for)). An uncovered point is not an error: see
    /// [`ExactStatus::Infeasible`].
    ///
    /// # Complexity
    /// Time `O(sum_i |C_i| |C_{i+1}|)` in the worst case (64 transitions per point at 8 candidates);
    /// on wide layers the branch and bound evaluates only the groups of predecessors whose bound
    /// does not exceed the best found (typically a few per candidate). Under the time criterion a
    /// reconfiguration's rest-to-rest closed form is evaluated only where its velocity bound does not
    /// already exceed the best continuous step into the candidate. Memory `O(sum_i |C_i|)`: one
    /// predecessor index per candidate (1, 2 or 4 bytes by the widest point) plus two cost rows.
    pub fn solve(&self, problem: &Problem<'_>) -> Result<Plan> {
        problem.settings.validate()?;
        let availability = problem.availability;
        let width = availability.points().iter().map(Vec::len).max().unwrap_or(0);
        if u32::try_from(width).is_err() {
            return Err(Error::invalid_setting(
                "availability",
                width,
                "more than u32::MAX candidates at one point",
            ));
        }
        if problem.checker.is_some() && !availability.has_joints() {
            return Err(Error::invalid_setting(
                "availability",
                "labels only",
                "motions are checked for collisions on joint values, which published availability does not have",
            ));
        }
        let solved = match (problem.settings.criterion, &problem.settings.time) {
            (Criterion::Time, Some(time)) => {
                check_time(availability, time)?;
                solve_all(&TimeEdges::new(problem.settings, time, availability), problem)
            }
            _ => solve_all(&CountModel::new(problem.settings), problem),
        };
        let plan = Plan::from_choice(self.name(), availability, problem.settings, solved.choice.clone())?;
        let status = if plan.metrics.feasible {
            ExactStatus::Optimal
        } else {
            ExactStatus::Infeasible {
                uncovered: plan.metrics.uncovered.clone(),
            }
        };
        let cost = solved.stretches.iter().fold(Cost::ZERO, |acc, s| acc + s.cost);
        Ok(plan.with_certificate(Certificate {
            status,
            cost,
            stretches: solved.stretches,
            blocked: solved.blocked,
            motions: solved.motions,
        }))
    }
}

/// Every stretch, with the lazy edge checks where the problem has a checker.
fn solve_all<M: EdgeModel>(model: &M, problem: &Problem<'_>) -> Solved {
    match problem.checker {
        Some(checker) => solve_clear(model, problem.availability, problem.settings, checker, problem.detours),
        None => {
            let (choice, stretches) = solve_stretches(model, problem.availability);
            Solved {
                choice,
                stretches,
                blocked: Vec::new(),
                motions: None,
            }
        }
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
