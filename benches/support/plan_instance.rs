//! The planner instances shared by `benches/plan.rs` and `examples/plan_rss.rs` (included with
//! `#[path]`): a synthetic one, 8 branches per point with smooth joint values and a seeded ripple, so
//! that some steps exceed the continuity bound of [`settings`]; and a free-axis one, 288 candidates
//! per point on the paper's Experiment 4 ([`free_axis_instance`]); [`time_settings`] times the
//! synthetic one.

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
        time: None,
        ..PlanSettings::default()
    }
}

/// [`settings`] under the time criterion for `n` points: the AKB-IRV1's rates (jerk-limited
/// rest-to-rest reconfigurations) and 10 ms per path step.
#[allow(dead_code)] // not every includer uses it
pub fn time_settings(n: usize) -> PlanSettings {
    let rates =
        ikpath::trajectory::RateLimits::of_robot(&ikpath::robot::Robot::akb_irv1()).expect("the preset has rates");
    PlanSettings {
        criterion: Criterion::Time,
        time: Some(ikpath::plan::TimeModel {
            rates,
            step_time: vec![0.01; n.saturating_sub(1)],
        }),
        ..settings()
    }
}

/// The paper's Experiment 4 at `n` points with the tool axis free (10 degree step: 36 angles), all 8
/// branches, no joint limits: exactly 8 x 36 = 288 candidates at every point (no limit removes any,
/// and unbounded joints have no `2pi` copies). Settings as `plan_path` makes them (reconfiguration
/// criterion, continuity bound from the default tool speed).
#[allow(dead_code)] // not every includer uses both instances
pub fn free_axis_instance(n: usize) -> (Availability, PlanSettings) {
    let robot = ikpath::robot::Robot::akb_irv1();
    let path = ikpath::path::experiments::experiment(4, n).expect("a valid experiment");
    let options = ikpath::plan::PlanOptions {
        limits: ikpath::robot::LimitSet::None,
        tool_axis: Some(ikpath::path::ToolAxis {
            step_deg: 10.0,
            range_deg: None,
        }),
        ..ikpath::plan::PlanOptions::default()
    };
    let a = options.availability(&robot, &path).expect("valid options");
    assert!(
        a.points().iter().all(|p| p.len() == 288),
        "288 candidates at every point"
    );
    (a, options.settings(&robot, &path).expect("valid options"))
}
