//! Proof obligations of the exact planner, as tests.
//!
//! - brute force: on random small instances (up to 8 points x 8 candidates, random availability,
//!   joint values and settings) the planner's cost equals the minimum over every sequence;
//! - two routes to one optimum: the DP equals petgraph's Dijkstra on the layered graph;
//! - the plan uses only available candidates and covers every coverable point; reordering the
//!   candidates changes no cost; the same input gives the same plan (documented tie-break rule);
//! - its primary cost is never above a simple local greedy strategy's (the real baselines are
//!   checked in `tests/exact_vs_baselines.rs` once they exist);
//! - on label-only availability, the optimum equals the fewest covering runs minus one per stretch
//!   (interval covering, an independent route);
//! - known-answer problems with their optimum worked out in the comment.
//!
//! Case count and seed come from the environment (`IKPATH_CASES`, `IKPATH_SEED`).

use std::collections::BTreeMap;

use ikpath::candidates::{Availability, Candidate, CandidateSet, Run};
use ikpath::kinematics::Branch;
use ikpath::plan::{plan, Criterion, Metrics, PlanSettings, Problem, Strategy as PlanStrategy};
use ikpath::plan::{Cost, Exact, ExactStatus};
use ikpath::plan::{LayeredGraph, Node};
use proptest::prelude::*;

mod common;
use common::{cert, runner};

/// Relative tolerance between two summation orders of one travel total (a few ulps per term).
const SUM_ORDER: f64 = 1e-9;

/// A random instance: availability plus settings.
#[derive(Debug, Clone)]
struct Instance {
    availability: Availability,
    settings: PlanSettings,
}

impl Instance {
    fn problem(&self) -> Problem<'_> {
        Problem::new(&self.availability, &self.settings)
    }
}

fn settings() -> impl Strategy<Value = PlanSettings> {
    (
        prop_oneof![Just(Criterion::Label), Just(Criterion::Reconfiguration)],
        prop::array::uniform6(prop_oneof![Just(0.0), Just(1.0), 0.0..2.0f64]),
        prop::option::of(prop::array::uniform6(0.05..2.0f64)),
        prop::array::uniform6(any::<bool>()),
    )
        .prop_map(|(criterion, weights, continuity, wrap)| PlanSettings {
            criterion,
            weights,
            continuity,
            wrap,
            time: None,
            ..PlanSettings::default()
        })
}

/// Per point a list of (branch index, joint vector) with at most `width` entries; branches may
/// repeat (2pi copies of one branch). Joint values are drawn from a small grid half the time so
/// that ties (equal travel, equal labels) are common and the tie-break rule is exercised.
fn instance(max_points: usize, width: usize, max_product: u64) -> impl Strategy<Value = Instance> {
    let joint = prop_oneof![(-8i32..=8).prop_map(|k| f64::from(k) * 0.5), -4.0..4.0f64];
    let cand = (0usize..8, prop::array::uniform6(joint));
    let point = prop::collection::vec(cand, 0..=width);
    (
        prop::collection::vec(point, 2..=max_points),
        any::<bool>(),
        any::<bool>(),
        settings(),
    )
        .prop_map(move |(mut pts, all8, joints, settings)| {
            // Keep the brute force affordable: shrink the widest point while the product is too big.
            loop {
                let product = pts.iter().fold(1u64, |a, p| a.saturating_mul(p.len().max(1) as u64));
                if product <= max_product {
                    break;
                }
                let widest = (0..pts.len()).max_by_key(|&i| (pts[i].len(), i)).unwrap_or(0);
                pts[widest].pop();
            }
            let set = if all8 { CandidateSet::All8 } else { CandidateSet::Paper4 };
            let points = pts
                .into_iter()
                .map(|p| {
                    let mut p: Vec<Candidate> = p
                        .into_iter()
                        .map(|(b, q)| Candidate {
                            branch: Branch::ALL[b % set.size()],
                            q: joints.then_some(q),
                            tool_angle: 0.0,
                        })
                        .collect();
                    p.sort_by_key(|c| c.branch);
                    p
                })
                .collect();
            Instance {
                availability: Availability::new(set, points).expect("valid random availability"),
                settings,
            }
        })
}

/// The primary count of evaluated metrics under a criterion.
fn primary_of(m: &Metrics, criterion: Criterion) -> f64 {
    match criterion {
        Criterion::Label => m.label_switches as f64,
        Criterion::Reconfiguration => m.reconfigurations.unwrap_or(m.label_switches) as f64,
        Criterion::Time => m.model_duration.expect("time instances have a model"),
    }
}

/// Lexicographic cost of a full choice from the definitions in `PlanSettings` (pairs touching an
/// uncovered point cost nothing), summed left to right.
fn cost_of(inst: &Instance, choice: &[Option<usize>]) -> Cost {
    let pts = inst.availability.points();
    let s = &inst.settings;
    let mut c = Cost::ZERO;
    for i in 1..pts.len() {
        if let (Some(a), Some(b)) = (choice[i - 1], choice[i]) {
            let (a, b) = (&pts[i - 1][a], &pts[i][b]);
            c = c + Cost {
                primary: s.primary(a, b) as f64,
                secondary: s.secondary(a, b),
            };
        }
    }
    c
}

/// Minimum cost over every sequence (each covered point takes each of its candidates).
fn brute_force(inst: &Instance) -> Cost {
    let pts = inst.availability.points();
    let n = pts.len();
    let mut choice: Vec<Option<usize>> = pts.iter().map(|p| (!p.is_empty()).then_some(0)).collect();
    let mut best: Option<Cost> = None;
    loop {
        let c = cost_of(inst, &choice);
        if best.map_or(true, |b| c < b) {
            best = Some(c);
        }
        // Odometer increment over the covered points.
        let mut i = 0;
        loop {
            if i == n {
                return best.unwrap_or_default();
            }
            if let Some(k) = choice[i] {
                if k + 1 < pts[i].len() {
                    choice[i] = Some(k + 1);
                    break;
                }
                choice[i] = Some(0);
            }
            i += 1;
        }
    }
}

/// Checks the invariants every exact solution satisfies; returns its cost.
fn check_solution(inst: &Instance) -> Cost {
    let sol = Exact::default().solve(&inst.problem()).expect("valid instance");
    let pts = inst.availability.points();
    // Only available candidates, every coverable point covered.
    for (i, c) in sol.choice().iter().enumerate() {
        match c {
            Some(k) => assert!(*k < pts[i].len(), "point {}: candidate {k} not available", i + 1),
            None => assert!(pts[i].is_empty(), "point {} coverable but left uncovered", i + 1),
        }
    }
    // Status and uncovered runs agree with the availability.
    let uncovered = inst.availability.uncovered();
    match &cert(&sol).status {
        ExactStatus::Optimal => assert!(uncovered.is_empty()),
        ExactStatus::Infeasible { uncovered: u } => assert_eq!(u, &uncovered[..]),
    }
    assert_eq!(sol.metrics.feasible, uncovered.is_empty());
    // Stretches are the maximal covered runs, in order.
    let mask: Vec<bool> = pts.iter().map(|p| !p.is_empty()).collect();
    let runs: Vec<Run> = cert(&sol).stretches.iter().map(|s| s.run).collect();
    assert_eq!(runs, ikpath::candidates::runs_of(&mask));
    // The returned plan achieves the reported optimum (evaluated by the shared evaluate()).
    let evaluated = cost_of(inst, &sol.choice());
    assert!(
        evaluated.approx_eq(&cert(&sol).cost, SUM_ORDER),
        "{evaluated:?} vs {:?}",
        cert(&sol).cost
    );
    assert_eq!(
        primary_of(&sol.metrics, inst.settings.criterion),
        cert(&sol).cost.primary
    );
    if let Some(t) = sol.metrics.joint_travel {
        assert!(Cost {
            primary: cert(&sol).cost.primary,
            secondary: t
        }
        .approx_eq(&cert(&sol).cost, SUM_ORDER));
    }
    cert(&sol).cost
}

#[test]
fn dp_equals_brute_force() {
    runner(2000)
        .run(&instance(8, 8, 4096), |inst| {
            let dp = check_solution(&inst);
            let bf = brute_force(&inst);
            prop_assert!(dp.approx_eq(&bf, SUM_ORDER), "dp {dp:?} vs brute force {bf:?}");
            Ok(())
        })
        .unwrap();
}

fn dp_matches_dijkstra(inst: &Instance) -> Result<(), TestCaseError> {
    dp_matches_reference(inst)?;
    let dp = check_solution(inst);
    let g = LayeredGraph::build(&inst.availability, &inst.settings).unwrap();
    let dj = g.shortest_cost();
    if inst.availability.uncovered().is_empty() {
        // One stretch: both sum the same edges left to right from 0, and x -> fl(x + e) is
        // monotone, so the two minima agree bit for bit.
        prop_assert_eq!(dp.primary, dj.primary);
        prop_assert_eq!(dp.secondary.to_bits(), dj.secondary.to_bits());
    } else {
        prop_assert!(dp.approx_eq(&dj, SUM_ORDER), "dp {dp:?} vs dijkstra {dj:?}");
    }
    Ok(())
}

/// Wide layers (many 2pi copies: several kernel chunks) and very wide ones (the 32-bit
/// predecessor path, more than 256 candidates at a point).
#[test]
fn dp_equals_dijkstra_wide_layers() {
    runner(300)
        .run(&instance(10, 20, u64::MAX), |inst| dp_matches_dijkstra(&inst))
        .unwrap();
    runner(3)
        .run(&instance(3, 300, u64::MAX), |inst| dp_matches_dijkstra(&inst))
        .unwrap();
    // Deterministically above 256 candidates per point.
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let points = (0..4)
        .map(|_| {
            let mut p: Vec<Candidate> = (0..300)
                .map(|_| {
                    let q = std::array::from_fn(|_| (next() % 1000) as f64 * 0.01 - 5.0);
                    cand((next() % 8) as usize, Some(q))
                })
                .collect();
            p.sort_by_key(|c| c.branch);
            p
        })
        .collect();
    let s = PlanSettings {
        criterion: Criterion::Reconfiguration,
        continuity: Some([0.5; 6]),
        wrap: [true; 6],
        ..PlanSettings::default()
    };
    dp_matches_dijkstra(&known(CandidateSet::All8, points, s)).unwrap();
}

/// The dynamic programme written plainly: per stretch, `cost(k) = min_j cost(j) + transition(j, k)`
/// scanning `j` in index order with a strict `<` (lowest index on ties), the lowest-indexed minimum
/// at the end, then the backtrack. The planner's kernel must give the same choice and the same
/// cost bits.
fn reference_dp(inst: &Instance) -> (Vec<Option<usize>>, Vec<Cost>) {
    let pts = inst.availability.points();
    let mut choice = vec![None; pts.len()];
    let mut optima = Vec::new();
    let mut i = 0;
    while i < pts.len() {
        if pts[i].is_empty() {
            i += 1;
            continue;
        }
        let first = i;
        let mut costs = vec![Cost::ZERO; pts[i].len()];
        let mut preds: Vec<Vec<usize>> = vec![vec![0; pts[i].len()]];
        i += 1;
        while i < pts.len() && !pts[i].is_empty() {
            let mut next = Vec::with_capacity(pts[i].len());
            let mut pred = Vec::with_capacity(pts[i].len());
            for b in &pts[i] {
                let mut best = costs[0] + Cost::transition(&inst.settings, &pts[i - 1][0], b);
                let mut arg = 0;
                for (j, a) in pts[i - 1].iter().enumerate().skip(1) {
                    let c = costs[j] + Cost::transition(&inst.settings, a, b);
                    if c < best {
                        best = c;
                        arg = j;
                    }
                }
                next.push(best);
                pred.push(arg);
            }
            costs = next;
            preds.push(pred);
            i += 1;
        }
        let mut k = 0;
        for j in 1..costs.len() {
            if costs[j] < costs[k] {
                k = j;
            }
        }
        optima.push(costs[k]);
        for p in (first..i).rev() {
            choice[p] = Some(k);
            k = preds[p - first][k];
        }
    }
    (choice, optima)
}

/// The planner equals [`reference_dp`]: the same choice (the tie-break rule) and the same stretch
/// optima, bit for bit.
fn dp_matches_reference(inst: &Instance) -> Result<(), TestCaseError> {
    let sol = Exact::default().solve(&inst.problem()).unwrap();
    let (choice, optima) = reference_dp(inst);
    prop_assert_eq!(sol.choice(), choice);
    let got: Vec<(u64, u64)> = cert(&sol)
        .stretches
        .iter()
        .map(|s| (s.cost.primary.to_bits(), s.cost.secondary.to_bits()))
        .collect();
    let want: Vec<(u64, u64)> = optima
        .iter()
        .map(|c| (c.primary.to_bits(), c.secondary.to_bits()))
        .collect();
    prop_assert_eq!(got, want);
    Ok(())
}

/// Wide layers shaped like a free tool axis: per point, tracks (branch, angle) whose joints move
/// smoothly along the path, the angle shifting joint 6; some tracks jump, some vanish for a while,
/// values repeat (ties), and every setting varies (wrap-aware joints, zero weights, continuity
/// bounds). These layers take the kernel's branch and bound; the optimum must equal Dijkstra's on
/// the same graph bit for bit (one stretch) or to summation order (several).
#[test]
fn dp_equals_dijkstra_on_wide_structured_layers() {
    let tracks = (
        2usize..30,
        1usize..=8,
        3usize..=40,
        any::<u64>(),
        0.0..0.3f64,
        settings(),
        any::<bool>(),
    )
        .prop_map(|(n, branches, angles, seed, noise, settings, gaps)| {
            let mut state = seed | 1;
            let mut next = move || {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                (state >> 11) as f64 / (1u64 << 53) as f64
            };
            let points = (0..n)
                .map(|i| {
                    let t = i as f64 * 0.05;
                    let mut p = Vec::new();
                    for b in 0..branches {
                        if gaps && next() < 0.1 {
                            continue;
                        }
                        for a in 0..angles {
                            if next() < 0.05 {
                                continue;
                            }
                            let angle = a as f64 * 2.0 * std::f64::consts::PI / angles as f64;
                            let mut q: [f64; 6] =
                                std::array::from_fn(|j| (t * (1.0 + j as f64) + b as f64).sin() * 2.0);
                            q[5] = ikpath::robot::wrap(q[5] + angle);
                            // A jump now and then; rounded values now and then (ties); near
                            // duplicates (1e-6 apart) now and then, which bounds must not cut off.
                            if next() < 0.02 {
                                q[3] += 1.0;
                            }
                            if next() < 0.3 {
                                q = q.map(|v| (v * 4.0).round() / 4.0);
                            } else {
                                q = q.map(|v| v + noise * (next() - 0.5));
                            }
                            p.push(cand(b, Some(q)));
                            if next() < 0.1 {
                                let mut r = q;
                                r[(next() * 6.0) as usize % 6] += 1e-6 * (next() - 0.5);
                                p.push(cand(b, Some(r)));
                            }
                        }
                    }
                    p
                })
                .collect();
            known(CandidateSet::All8, points, settings)
        });
    runner(150)
        .run(&tracks, |inst| {
            dp_matches_reference(&inst)?;
            dp_matches_dijkstra(&inst)
        })
        .unwrap();
}

#[test]
fn dp_equals_dijkstra() {
    runner(1000)
        .run(&instance(40, 8, u64::MAX), |inst| dp_matches_dijkstra(&inst))
        .unwrap();
}

#[test]
fn graph_shape() {
    runner(300)
        .run(&instance(20, 8, u64::MAX), |inst| {
            let g = LayeredGraph::build(&inst.availability, &inst.settings).unwrap();
            let pts = inst.availability.points();
            let cands: usize = pts.iter().map(Vec::len).sum();
            // A gap node per uncovered run that follows a covered point.
            let gaps = g.graph().node_weights().filter(|w| matches!(w, Node::Gap(_))).count();
            prop_assert_eq!(g.graph().node_count(), cands + gaps + 2);
            let inner: usize = pts.windows(2).map(|w| w[0].len() * w[1].len()).sum();
            let starts = (0..pts.len()).filter(|&i| !pts[i].is_empty() && (i == 0 || pts[i - 1].is_empty()));
            let ends = (0..pts.len()).filter(|&i| !pts[i].is_empty() && (i + 1 == pts.len() || pts[i + 1].is_empty()));
            let join: usize = starts.chain(ends).map(|i| pts[i].len()).sum();
            let extra = usize::from(pts.last().map_or(true, |p| p.is_empty()));
            prop_assert_eq!(g.graph().edge_count(), inner + join + extra);
            prop_assert_eq!(g.node(0, 0).is_some(), !pts[0].is_empty());
            for (i, p) in pts.iter().enumerate() {
                for k in 0..p.len() {
                    let v = g.node(i, k).unwrap();
                    prop_assert_eq!(g.graph()[v], Node::Candidate { point: i, index: k });
                }
                prop_assert!(g.node(i, p.len()).is_none());
            }
            Ok(())
        })
        .unwrap();
}

#[test]
fn reordering_candidates_changes_no_cost() {
    let strategy = (instance(12, 8, u64::MAX), any::<u64>());
    runner(1000)
        .run(&strategy, |(inst, seed)| {
            let base = check_solution(&inst);
            // Deterministic shuffle of each point's candidates from the seed.
            let mut state = seed | 1;
            let mut next = move || {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                state
            };
            let points: Vec<Vec<Candidate>> = inst
                .availability
                .points()
                .iter()
                .map(|p| {
                    let mut p = p.clone();
                    for i in (1..p.len()).rev() {
                        p.swap(i, (next() % (i as u64 + 1)) as usize);
                    }
                    p
                })
                .collect();
            let shuffled = Instance {
                availability: Availability::new(inst.availability.set(), points).unwrap(),
                settings: inst.settings.clone(),
            };
            let other = check_solution(&shuffled);
            // The set of path sums is the same, each summed in the same order: bit for bit.
            prop_assert_eq!(base.primary, other.primary);
            prop_assert_eq!(base.secondary.to_bits(), other.secondary.to_bits());
            Ok(())
        })
        .unwrap();
}

#[test]
fn same_input_same_plan() {
    runner(500)
        .run(&instance(20, 8, u64::MAX), |inst| {
            let a = Exact::default().solve(&inst.problem()).unwrap();
            let b = Exact::default().solve(&inst.problem()).unwrap();
            prop_assert_eq!(&a, &b);
            let p = plan(&Exact::default(), &inst.problem()).unwrap();
            prop_assert_eq!(p.strategy.as_str(), "exact");
            prop_assert_eq!(&p.choice(), &a.choice());
            prop_assert_eq!(&p.metrics, &a.metrics);
            Ok(())
        })
        .unwrap();
}

#[test]
fn transition_cost_matches_the_definitions() {
    let pair = (
        0usize..8,
        0usize..8,
        prop::array::uniform6(-7.0..7.0f64),
        prop::array::uniform6(-7.0..7.0f64),
    );
    runner(2000)
        .run(&(pair, settings(), any::<bool>()), |((ba, bb, qa, qb), s, joints)| {
            let a = Candidate {
                branch: Branch::ALL[ba],
                q: joints.then_some(qa),
                tool_angle: 0.0,
            };
            let b = Candidate {
                branch: Branch::ALL[bb],
                q: joints.then_some(qb),
                tool_angle: 0.0,
            };
            let c = Cost::transition(&s, &a, &b);
            prop_assert_eq!(c.primary, s.primary(&a, &b) as f64);
            prop_assert_eq!(c.secondary.to_bits(), s.secondary(&a, &b).to_bits());
            Ok(())
        })
        .unwrap();
}

/// A simple local greedy strategy: start with the first candidate; keep the current label while
/// it is available (its first candidate of that label), else take the first available candidate.
struct Greedy;

impl PlanStrategy for Greedy {
    fn name(&self) -> String {
        "greedy".into()
    }

    fn choose(&self, problem: &Problem<'_>) -> ikpath::Result<Vec<Option<usize>>> {
        let mut current: Option<Branch> = None;
        Ok(problem
            .availability
            .points()
            .iter()
            .map(|p| {
                let k = current
                    .and_then(|b| p.iter().position(|c| c.branch == b))
                    .or((!p.is_empty()).then_some(0));
                current = k.map(|k| p[k].branch).or(current);
                k
            })
            .collect())
    }
}

/// Random published-style availability: per label a few random runs over n points (no joints).
fn run_table() -> impl Strategy<Value = Instance> {
    (2usize..200, any::<bool>())
        .prop_flat_map(|(n, all8)| {
            let set = if all8 { CandidateSet::All8 } else { CandidateSet::Paper4 };
            let run = (1..=n, 0..n).prop_map(move |(f, len)| Run {
                first: f,
                last: (f + len / 3).min(n),
            });
            let runs = prop::collection::vec(prop::collection::vec(run, 0..4), set.size());
            (Just(n), Just(set), runs)
        })
        .prop_map(|(n, set, runs)| {
            let table: BTreeMap<Branch, Vec<Run>> = set.branches().iter().copied().zip(runs).collect();
            Instance {
                availability: Availability::from_runs(set, n, &table).unwrap(),
                settings: PlanSettings::default(),
            }
        })
}

#[test]
fn never_worse_than_greedy() {
    let check = |inst: &Instance| -> Result<(), TestCaseError> {
        let exact = check_solution(inst);
        let g = plan(&Greedy, &inst.problem()).unwrap();
        prop_assert!(g.metrics.uncovered == inst.availability.uncovered());
        let greedy = cost_of(inst, &g.choice());
        prop_assert!(exact.primary <= greedy.primary, "exact {exact:?} vs greedy {greedy:?}");
        prop_assert!(
            exact.primary < greedy.primary || exact.secondary <= greedy.secondary * (1.0 + SUM_ORDER) + SUM_ORDER
        );
        Ok(())
    };
    runner(1000).run(&run_table(), |inst| check(&inst)).unwrap();
    runner(1000)
        .run(&instance(60, 8, u64::MAX), |inst| check(&inst))
        .unwrap();
}

/// The fewest label-runs covering each covered stretch (the classic furthest-reach greedy for
/// interval covering, optimal there), minus one per stretch: the minimum number of label switches,
/// by a route that shares nothing with the DP. A plan with `s` switches splits a stretch into
/// `s + 1` one-label blocks, each inside one maximal run of its label, and conversely.
fn interval_cover_switches(a: &Availability) -> u64 {
    let runs: Vec<Run> = a.runs().into_values().flatten().collect();
    let mut total = 0;
    for stretch in ikpath::candidates::runs_of(&a.points().iter().map(|p| !p.is_empty()).collect::<Vec<_>>()) {
        let mut p = stretch.first;
        let mut used = 0u64;
        while p <= stretch.last {
            let reach = runs.iter().filter(|r| r.contains(p)).map(|r| r.last).max();
            let reach = reach.expect("a covered point lies in some run");
            used += 1;
            p = reach + 1;
        }
        total += used - 1;
    }
    total
}

#[test]
fn label_optimum_equals_interval_cover() {
    runner(1000)
        .run(&run_table(), |inst| {
            let exact = check_solution(&inst);
            prop_assert_eq!(exact.primary, interval_cover_switches(&inst.availability) as f64);
            Ok(())
        })
        .unwrap();
}

fn cand(branch: usize, q: Option<[f64; 6]>) -> Candidate {
    Candidate {
        branch: Branch::ALL[branch],
        q,
        tool_angle: 0.0,
    }
}

fn known(set: CandidateSet, points: Vec<Vec<Candidate>>, settings: PlanSettings) -> Instance {
    Instance {
        availability: Availability::new(set, points).unwrap(),
        settings,
    }
}

/// Labels {1, 2} available at p1, {2, 3} at p2, {3} at p3. Greedy keeps 1, is forced to 2 at p2
/// and to 3 at p3: 2 switches. The optimum is 1 switch (2, 2, 3 or 1, 3, 3 or 2, 3, 3), and 0 is
/// impossible (no label is available at both p1 and p3). Forward pass: p2's `2` (index 0) costs 0
/// via p1's `2` (index 1); p2's `3` costs 1 from either p1 candidate, the tie goes to index 0. At
/// p3, `3` costs 0 + 1 via p2's `2` and 1 + 0 via p2's `3`: a tie, index 0 (p2's `2`) wins. So
/// the plan is 2, 2, 3: indices 1, 0, 0.
#[test]
fn known_answer_greedy_trap() {
    let p = |b: &[usize]| b.iter().map(|&b| cand(b, None)).collect::<Vec<_>>();
    let inst = known(
        CandidateSet::Paper4,
        vec![p(&[0, 1]), p(&[1, 2]), p(&[2])],
        PlanSettings::default(),
    );
    let sol = Exact::default().solve(&inst.problem()).unwrap();
    assert_eq!(
        cert(&sol).cost,
        Cost {
            primary: 1.0,
            secondary: 0.0
        }
    );
    assert_eq!(sol.choice(), vec![Some(1), Some(0), Some(0)]);
    let g = plan(&Greedy, &inst.problem()).unwrap();
    assert_eq!(g.metrics.label_switches, 2);
}

/// One label at every point, two 2pi-style copies per point: q1 = 0 or 3 at p1, 3 or 0 at p2,
/// 0 or 3 at p3 (other joints 0, unit weights, no wrap). Travel 0 is reached by staying at 0
/// (indices 0, 1, 0); with a continuity bound of 1 rad the alternative 0 -> 3 would be a jump.
#[test]
fn known_answer_travel_and_jump() {
    let q = |v: f64| Some([v, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let pts = vec![
        vec![cand(0, q(0.0)), cand(0, q(3.0))],
        vec![cand(0, q(3.0)), cand(0, q(0.0))],
        vec![cand(0, q(0.0)), cand(0, q(3.0))],
    ];
    let s = PlanSettings {
        criterion: Criterion::Reconfiguration,
        continuity: Some([1.0; 6]),
        ..PlanSettings::default()
    };
    let inst = known(CandidateSet::Paper4, pts, s);
    let sol = Exact::default().solve(&inst.problem()).unwrap();
    assert_eq!(
        cert(&sol).cost,
        Cost {
            primary: 0.0,
            secondary: 0.0
        }
    );
    assert_eq!(sol.choice(), vec![Some(0), Some(1), Some(0)]);
    // Forced jumps: only q1 = 0, 3, 0. Reconfiguration counts the two same-label jumps; the label
    // criterion counts none; both pay the travel 6.
    let forced = vec![vec![cand(0, q(0.0))], vec![cand(0, q(3.0))], vec![cand(0, q(0.0))]];
    let inst = known(CandidateSet::Paper4, forced.clone(), inst.settings.clone());
    let sol = Exact::default().solve(&inst.problem()).unwrap();
    assert_eq!(
        cert(&sol).cost,
        Cost {
            primary: 2.0,
            secondary: 6.0
        }
    );
    let label = known(CandidateSet::Paper4, forced, PlanSettings::default());
    let sol = Exact::default().solve(&label.problem()).unwrap();
    assert_eq!(
        cert(&sol).cost,
        Cost {
            primary: 0.0,
            secondary: 6.0
        }
    );
}

/// Ties everywhere (one label, no joint values): the rule gives the lowest indices.
#[test]
fn known_answer_tie_break_lowest_index() {
    let pts = vec![vec![cand(1, None); 3]; 5];
    let inst = known(CandidateSet::Paper4, pts, PlanSettings::default());
    let sol = Exact::default().solve(&inst.problem()).unwrap();
    assert_eq!(sol.choice(), vec![Some(0); 5]);
}

/// Uncovered points at the start, the middle and the end; and a path with no covered point.
#[test]
fn uncovered_runs_are_reported_not_dropped() {
    let c = |b| cand(b, None);
    let pts = vec![
        vec![],
        vec![c(0)],
        vec![c(0), c(1)],
        vec![],
        vec![],
        vec![c(1)],
        vec![c(0)],
        vec![],
    ];
    let inst = known(CandidateSet::Paper4, pts, PlanSettings::default());
    let sol = Exact::default().solve(&inst.problem()).unwrap();
    let r = |first, last| Run { first, last };
    assert_eq!(
        cert(&sol).status,
        ExactStatus::Infeasible {
            uncovered: vec![r(1, 1), r(4, 5), r(8, 8)]
        }
    );
    assert_eq!(
        cert(&sol).stretches.iter().map(|s| s.run).collect::<Vec<_>>(),
        vec![r(2, 3), r(6, 7)]
    );
    assert_eq!(
        cert(&sol).stretches.iter().map(|s| s.cost.primary).collect::<Vec<_>>(),
        vec![0.0, 1.0]
    );
    assert_eq!(
        sol.choice(),
        vec![None, Some(0), Some(0), None, None, Some(0), Some(0), None]
    );
    assert_eq!(
        LayeredGraph::build(&inst.availability, &inst.settings)
            .unwrap()
            .shortest_cost()
            .primary,
        1.0
    );

    let none = known(CandidateSet::All8, vec![vec![]; 4], PlanSettings::default());
    let sol = Exact::default().solve(&none.problem()).unwrap();
    assert_eq!(
        cert(&sol).status,
        ExactStatus::Infeasible {
            uncovered: vec![r(1, 4)]
        }
    );
    assert!(cert(&sol).stretches.is_empty());
    assert_eq!(cert(&sol).cost, Cost::ZERO);
    assert_eq!(
        LayeredGraph::build(&none.availability, &none.settings)
            .unwrap()
            .shortest_cost(),
        Cost::ZERO
    );
}

#[test]
fn invalid_settings_are_an_error_not_a_panic() {
    let inst = known(
        CandidateSet::Paper4,
        vec![vec![cand(0, None)]; 2],
        PlanSettings {
            continuity: Some([0.0; 6]),
            ..PlanSettings::default()
        },
    );
    assert!(Exact::default().solve(&inst.problem()).is_err());
    assert!(LayeredGraph::build(&inst.availability, &inst.settings).is_err());
}
