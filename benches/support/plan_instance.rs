//! The synthetic planner instance shared by `benches/plan.rs` and `examples/plan_rss.rs` (included
//! with `#[path]`): 8 branches per point, smooth joint values with a seeded ripple, so that some
//! steps exceed the continuity bound of [`settings`].

use ikpath::candidates::{Availability, Candidate, CandidateSet};
use ikpath::kinematics::Branch;
use ikpath::plan::{Criterion, PlanSettings};

/// `n` points x 8 candidates.
pub fn instance(n: usize) -> Availability {
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let points = (0..n)
        .map(|i| {
            let t = i as f64 * 1e-3;
            Branch::ALL
                .iter()
                .map(|&b| {
                    let k = b.index() as f64;
                    let q = std::array::from_fn(|j| (t * (1.0 + j as f64) + k).sin() * 2.0 + 0.01 * next());
                    Candidate {
                        branch: b,
                        q: Some(q),
                        tool_angle: 0.0,
                    }
                })
                .collect()
        })
        .collect();
    Availability::new(CandidateSet::All8, points).expect("valid synthetic availability")
}

/// Reconfiguration criterion, wrist-weighted travel, a 0.02 rad continuity bound.
pub fn settings() -> PlanSettings {
    PlanSettings {
        criterion: Criterion::Reconfiguration,
        weights: [1.0, 1.0, 1.0, 0.5, 0.5, 0.5],
        continuity: Some([0.02; 6]),
        wrap: [false, false, false, true, false, true],
    }
}
