//! The exact planner: a shortest path over the layered (point x candidate) graph.
//!
//! PLACEHOLDER: a correct but unoptimised dynamic programme, to be replaced by the petgraph-built
//! layered graph and the documented DP (issue 5).

use super::strategy::{Problem, Strategy};
use crate::error::Result;

/// The exact planner (lexicographic: primary criterion, then weighted joint travel).
#[derive(Debug, Clone, Default)]
pub struct Exact {}

impl Strategy for Exact {
    fn name(&self) -> String {
        "exact".into()
    }

    fn choose(&self, problem: &Problem<'_>) -> Result<Vec<Option<usize>>> {
        let pts = problem.availability.points();
        let s = problem.settings;
        let n = pts.len();
        // cost[i][k]: best (primary, secondary) of a plan for the stretch ending at point i in candidate k.
        let mut cost: Vec<Vec<(u64, f64)>> = Vec::with_capacity(n);
        let mut back: Vec<Vec<Option<usize>>> = Vec::with_capacity(n);
        for i in 0..n {
            let mut ci = Vec::with_capacity(pts[i].len());
            let mut bi = Vec::with_capacity(pts[i].len());
            for cand in &pts[i] {
                if i == 0 || pts[i - 1].is_empty() {
                    ci.push((0, 0.0));
                    bi.push(None);
                    continue;
                }
                let mut best: Option<((u64, f64), usize)> = None;
                for (j, prev) in pts[i - 1].iter().enumerate() {
                    let (p, q) = cost[i - 1][j];
                    let c = (p + s.primary(prev, cand), q + s.secondary(prev, cand));
                    if best.is_none_or(|(b, _)| c.0 < b.0 || (c.0 == b.0 && c.1 < b.1)) {
                        best = Some((c, j));
                    }
                }
                let (c, j) = best.expect("previous layer is non-empty");
                ci.push(c);
                bi.push(Some(j));
            }
            cost.push(ci);
            back.push(bi);
        }
        let mut choice = vec![None; n];
        let mut i = n;
        while i > 0 {
            i -= 1;
            if pts[i].is_empty() {
                continue;
            }
            // end of a stretch: pick the best candidate, then backtrack to the stretch start.
            let mut k = (0..pts[i].len())
                .min_by(|&a, &b| {
                    let (x, y) = (cost[i][a], cost[i][b]);
                    x.0.cmp(&y.0).then(x.1.total_cmp(&y.1))
                })
                .expect("non-empty");
            loop {
                choice[i] = Some(k);
                match back[i][k] {
                    Some(j) => {
                        i -= 1;
                        k = j;
                    }
                    None => break,
                }
            }
        }
        Ok(choice)
    }
}
