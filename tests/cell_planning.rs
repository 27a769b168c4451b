//! Collision-aware planning and execution in a cell: the exact planner with lazy edge checks
//! equals enumeration of every clear plan; a constructed cell where every waypoint is clear but a
//! motion between two is not (the vertex-only optimum collides, the cell's plan does not); the
//! exact plan in a scene is never worse than the paper's rule on the same clear candidates (when the
//! rule's plan is clear) and never better than the empty-world optimum; the IRB 2400 seam cell,
//! whose clamp blocks the empty-world optimum and changes the plan; the certified trajectory
//! re-sampled at ten times its rate, clear by the checker and by a brute-force triangle test of
//! its own (no parry).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use ikpath::candidates::{Availability, Candidate, CandidateSet};
use ikpath::cell::{Cell, CellFiles};
use ikpath::collision::Checker;
use ikpath::execute::{execute, ExecuteProblem, ExecuteSettings, Execution, Source};
use ikpath::geometry::{RobotGeometry, Shape};
use ikpath::kinematics::Branch;
use ikpath::plan::{plan, Cost, Criterion, Exact, Plan, PlanSettings, Problem, StrategyKind};
use ikpath::robot::{Joints, LimitSet, Robot};
use ikpath::scene::Scene;
use ikpath::trajectory::{self, SharedChecker, Trajectory};
use nalgebra::{Point3, Vector3};

fn repo(p: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(p)
}

struct Rng(u64);
impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn below(&mut self, n: usize) -> usize {
        ((self.unit() * n as f64) as usize).min(n - 1)
    }
}

fn cases(default: usize) -> usize {
    std::env::var("IKPATH_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// The AKB-IRV1's capsules with two posts in front of it.
fn posts() -> Checker {
    let scene = Scene::from_toml_str(
        "clearance = 0.01\n[[object]]\nname = \"post\"\ncylinder = { radius = 0.05, length = 1.0 }\n\
         pose = [0.45, 0, 0.5, 0, 0, 0]\n[[object]]\nname = \"pillar\"\ncylinder = { radius = 0.04, length = 1.0 }\n\
         pose = [0.0, -0.45, 0.5, 0, 0, 0]\n",
        "posts.toml".as_ref(),
    )
    .unwrap();
    Checker::new(&RobotGeometry::approximate(&Robot::akb_irv1()), &scene).unwrap()
}

/// Every plan of a small availability whose motions are all certified clear, by enumeration: the
/// lexicographically least cost (summed left to right, as the planner sums) with the lowest choice.
fn brute_force(
    av: &Availability,
    s: &PlanSettings,
    clear: &dyn Fn(usize, usize, usize) -> bool,
) -> Option<(Cost, Vec<usize>)> {
    let pts = av.points();
    let n = pts.len();
    let mut best: Option<(Cost, Vec<usize>)> = None;
    let mut choice = vec![0usize; n];
    loop {
        let ok = (0..n - 1).all(|i| clear(i, choice[i], choice[i + 1]));
        if ok {
            let mut c = Cost::ZERO;
            for i in 0..n - 1 {
                c = c + Cost::transition(s, &pts[i][choice[i]], &pts[i + 1][choice[i + 1]]);
            }
            if best.as_ref().map_or(true, |(b, _)| c.lex_cmp(b).is_lt()) {
                best = Some((c, choice.clone()));
            }
        }
        // next choice (odometer)
        let mut i = n;
        loop {
            if i == 0 {
                return best;
            }
            i -= 1;
            choice[i] += 1;
            if choice[i] < pts[i].len() {
                break;
            }
            choice[i] = 0;
        }
    }
}

/// The lazy edge checks over the exact programme find the optimum among clear plans: the same cost
/// as enumerating every plan whose motions are all certified clear, on random small layered graphs
/// of the AKB-IRV1 between two posts (joint 1 swings across them), under both count criteria.
#[test]
fn lazy_edge_checks_equal_enumeration_of_clear_plans() {
    let checker = posts();
    let mut rng = Rng(0x5eed_ce11);
    let (mut blocked_seen, mut removed_seen) = (0, 0);
    for case in 0..cases(60) {
        let n = 3 + rng.below(3);
        let points: Vec<Vec<Candidate>> = (0..n)
            .map(|_| {
                let k = 1 + rng.below(4);
                let mut p: Vec<Candidate> = (0..k)
                    .map(|_| {
                        let q: Joints = std::array::from_fn(|j| {
                            if j == 0 {
                                -2.5 + 5.0 * rng.unit()
                            } else {
                                -0.4 + 0.8 * rng.unit()
                            }
                        });
                        Candidate::new(Branch::PAPER[rng.below(3)], q)
                    })
                    .collect();
                p.sort_by_key(|c| c.branch);
                p
            })
            .collect();
        let av = Availability::new(CandidateSet::Paper4, points).unwrap();
        for criterion in [Criterion::Label, Criterion::Reconfiguration] {
            let s = PlanSettings {
                criterion,
                continuity: Some([0.6; 6]),
                ..PlanSettings::default()
            };
            // the edge relation, computed once, independently of the planner
            let pts = av.points();
            let clear = |i: usize, j: usize, k: usize| {
                checker
                    .certify_straight(&pts[i][j].q.unwrap(), &pts[i + 1][k].q.unwrap())
                    .is_clear()
            };
            let p = Exact::default()
                .solve(&Problem::new(&av, &s).with_checker(Some(&checker)))
                .unwrap();
            let cert = p.certificate.as_ref().unwrap();
            removed_seen += cert.motions.unwrap().colliding;
            match brute_force(&av, &s, &clear) {
                Some((cost, _)) => {
                    assert!(
                        cert.blocked.is_empty(),
                        "case {case}: a clear plan exists, nothing is blocked"
                    );
                    assert_eq!(cert.cost.primary, cost.primary, "case {case} {criterion:?}");
                    assert_eq!(cert.cost.secondary, cost.secondary, "case {case} {criterion:?}");
                    let c = p.choice();
                    for i in 0..n - 1 {
                        assert!(
                            clear(i, c[i].unwrap(), c[i + 1].unwrap()),
                            "case {case}: the plan's motion {i} is clear"
                        );
                    }
                }
                None => {
                    blocked_seen += 1;
                    assert!(
                        !cert.blocked.is_empty(),
                        "case {case}: no clear plan: some point is blocked"
                    );
                    // every blocked point is one that no clear motion reaches from its stretch start
                    // through the plan's own prefix: the motion into it is not clear
                    for &at in &cert.blocked {
                        let c = p.choice();
                        if clear(at - 2, c[at - 2].unwrap(), c[at - 1].unwrap()) {
                            eprintln!(
                                "case {case} {criterion:?} blocked {:?} choice {c:?} sizes {:?}",
                                cert.blocked,
                                pts.iter().map(Vec::len).collect::<Vec<_>>()
                            );
                            for i in 0..n - 1 {
                                for j in 0..pts[i].len() {
                                    for k in 0..pts[i + 1].len() {
                                        eprintln!("  {i}: {j}->{k} {}", clear(i, j, k));
                                    }
                                }
                            }
                        }
                        assert!(!clear(at - 2, c[at - 2].unwrap(), c[at - 1].unwrap()));
                    }
                }
            }
        }
    }
    assert!(
        removed_seen > 0 && blocked_seen > 0,
        "the cases exercise removed edges ({removed_seen}) and blocked steps ({blocked_seen})"
    );
}

/// Three points, every candidate clear, joint 1 swinging across the post between some of them:
/// the collision-blind optimum (no label switch) swings through the post; the cell's plan switches
/// once and goes round.
#[test]
fn clear_waypoints_but_a_colliding_motion() {
    let checker = posts();
    let c = |label: usize, q1: f64| Candidate::new(Branch::PAPER[label], [q1, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let av = Availability::new(
        CandidateSet::Paper4,
        vec![
            vec![c(0, 1.2)],
            vec![c(0, -1.2), c(1, 1.3)],
            vec![c(0, -1.3), c(1, 1.4)],
        ],
    )
    .unwrap();
    assert!(
        av.points().iter().flatten().all(|k| checker.is_clear(&k.q.unwrap())),
        "every waypoint is clear"
    );
    let s = PlanSettings {
        criterion: Criterion::Label,
        ..PlanSettings::default()
    };
    let blind = Exact::default().solve(&Problem::new(&av, &s)).unwrap();
    assert_eq!(blind.certificate.as_ref().unwrap().cost.primary, 0.0);
    assert!(!checker
        .certify_straight(&blind.joints(0).unwrap(), &blind.joints(1).unwrap())
        .is_clear());
    let cell = Exact::default()
        .solve(&Problem::new(&av, &s).with_checker(Some(&checker)))
        .unwrap();
    let cert = cell.certificate.as_ref().unwrap();
    assert_eq!(cert.cost.primary, 1.0);
    assert_eq!(cell.choice(), vec![Some(0), Some(1), Some(1)]);
    for i in 0..2 {
        assert!(checker
            .certify_straight(&cell.joints(i).unwrap(), &cell.joints(i + 1).unwrap())
            .is_clear());
    }
    let m = cert.motions.unwrap();
    assert!(m.colliding >= 1 && m.rounds >= 2, "{m:?}");
}

/// On the paper's experiments with the AKB-IRV1 between the posts, and beside a ball: the exact
/// plan on the clear candidates is never better than the optimum of the vertex filter alone (the
/// same candidates, no motion checked), and never worse than the
/// paper's rule on the same clear candidates whenever the rule's plan is clear (stretch by stretch
/// where the scene leaves points uncovered: both plan every covered stretch).
#[test]
fn exact_in_a_scene_between_the_vertex_filter_and_the_paper_rule() {
    let ball = Scene::from_toml_str(
        "clearance = 0.01\n[[object]]\nname = \"ball\"\nsphere = { radius = 0.06 }\npose = [0.35, 0.1, 0.75, 0, 0, 0]\n",
        "ball.toml".as_ref(),
    )
    .unwrap();
    let robot = Robot::akb_irv1();
    let scenes = [
        posts(),
        Checker::new(&RobotGeometry::approximate(&robot), &ball).unwrap(),
    ];
    let (mut against_empty, mut against_paper) = (0, 0);
    for checker in &scenes {
        for e in 1..=4 {
            let path = ikpath::path::experiments::experiment(e, 60).unwrap();
            let full = Availability::compute(&robot, &path, LimitSet::Survey, CandidateSet::Paper4).unwrap();
            let (av, _) = full.without_collisions(checker).unwrap();
            let s =
                PlanSettings::for_path(&robot, LimitSet::Survey, Criterion::Label, &path, &Default::default()).unwrap();
            // the vertex filter alone: the same candidates, every motion taken as clear
            let vertex = Exact::default().solve(&Problem::new(&av, &s)).unwrap();
            let cell = Exact::default()
                .solve(&Problem::new(&av, &s).with_checker(Some(checker)))
                .unwrap();
            let paper = plan(
                &*ikpath::execute::strategy(StrategyKind::Paper, &Default::default()),
                &Problem::new(&av, &s),
            )
            .unwrap();
            let (cv, cc) = (vertex.certificate.unwrap().cost, cell.certificate.clone().unwrap());
            if cc.blocked.is_empty() {
                against_empty += 1;
                assert!(
                    cc.cost.lex_cmp(&cv).is_ge(),
                    "experiment {e}: removing motions cannot make the optimum better"
                );
            }
            let paper_clear = (0..path.len() - 1).all(|i| match (paper.joints(i), paper.joints(i + 1)) {
                (Some(a), Some(b)) => checker.certify_straight(&a, &b).is_clear(),
                _ => true,
            });
            if paper_clear && paper.metrics.uncovered == av.uncovered() && cc.blocked.is_empty() {
                against_paper += 1;
                assert!(
                    cell.metrics.label_switches <= paper.metrics.label_switches,
                    "experiment {e}: exact {} > paper {}",
                    cell.metrics.label_switches,
                    paper.metrics.label_switches
                );
            }
        }
    }
    assert!(
        against_empty > 0 && against_paper > 0,
        "{against_empty} {against_paper}"
    );
}

fn irb2400_cell() -> Cell {
    let files = CellFiles {
        srdf: Some(repo(
            "robots/abb_irb2400/abb_irb2400_moveit_config/config/abb_irb2400.srdf",
        )),
        joint_limits: Some(repo(
            "robots/abb_irb2400/abb_irb2400_moveit_config/config/joint_limits.yaml",
        )),
        scene: Some(repo("experiments/cells/irb2400-seam.toml")),
        ..Default::default()
    };
    let urdf = repo("robots/abb_irb2400/abb_irb2400_support/urdf/irb2400.urdf");
    Cell::load(urdf.to_str().unwrap(), &files).unwrap()
}

/// The seam cell: the clamp blocks the empty-world optimum (label 1 from end to end) at points
/// 25-30, and the cell's plan (flipped wrist) is clear at every candidate and motion.
#[test]
fn the_clamp_changes_the_irb2400_plan() {
    let cell = irb2400_cell();
    let (robot, checker) = (cell.robot(), cell.checker().unwrap());
    assert!(!cell.geometry().unwrap().is_approximate());
    let path = ikpath::path::io::read(repo("experiments/paths/irb2400-seam.csv")).unwrap();
    let full = Availability::compute(robot, &path, LimitSet::Table1, CandidateSet::All8).unwrap();
    let (av, removed) = full.without_collisions(checker).unwrap();
    assert!(!removed.is_empty());
    let s = PlanSettings::for_path(
        robot,
        LimitSet::Table1,
        Criterion::Reconfiguration,
        &path,
        &Default::default(),
    )
    .unwrap();
    let empty = Exact::default().solve(&Problem::new(&full, &s)).unwrap();
    let blocked: Vec<usize> = (0..path.len())
        .filter(|&i| !checker.is_clear(&empty.joints(i).unwrap()))
        .collect();
    assert!(
        !blocked.is_empty(),
        "the empty-world optimum drives the arm into the clamp"
    );
    let p = Exact::default()
        .solve(&Problem::new(&av, &s).with_checker(Some(checker)))
        .unwrap();
    assert!(p.metrics.feasible && p.certificate.as_ref().unwrap().blocked.is_empty());
    assert_ne!(p.labels(), empty.labels(), "the scene changes the plan");
    for i in 0..path.len() {
        assert!(checker.is_clear(&p.joints(i).unwrap()));
        if i + 1 < path.len() {
            assert!(checker
                .certify_straight(&p.joints(i).unwrap(), &p.joints(i + 1).unwrap())
                .is_clear());
        }
    }
}

/// The cell's plan of the seam, executed in the cell: verified against the scene; then re-sampled
/// at ten times its rate, every sample is clear by the checker's pose query, and near the closest
/// approach the arm's meshes miss every box object inflated by the clearance, by a triangle test
/// of this file's own.
#[test]
fn certified_trajectory_resampled_densely_is_clear() {
    let cell = irb2400_cell();
    let robot = cell.robot().clone();
    let checker: Arc<Checker> = cell.shared_checker().unwrap();
    let path = ikpath::path::io::read(repo("experiments/paths/irb2400-seam.csv")).unwrap();
    let full = Availability::compute(&robot, &path, LimitSet::Table1, CandidateSet::All8).unwrap();
    let (av, _) = full.without_collisions(&checker).unwrap();
    let s = PlanSettings::for_path(
        &robot,
        LimitSet::Table1,
        Criterion::Reconfiguration,
        &path,
        &Default::default(),
    )
    .unwrap();
    let problem = ExecuteProblem::new(
        &robot,
        LimitSet::Table1,
        Some(&path),
        &av,
        &s,
        vec![Source::strategy(StrategyKind::Exact)],
    )
    .with_checker(Some(SharedChecker(checker.clone())));
    let settings = ExecuteSettings {
        execution: Execution::Joined,
        ..Default::default()
    };
    let run = execute(&problem, &settings).unwrap().plans.remove(0);
    let t: Trajectory = run.joined.unwrap().unwrap();
    let v = &t.summary().verified;
    assert!(v.ok && v.collision_ok == Some(true), "{:?}", v.failures);
    let (dmin, tmin) = (v.min_clearance.unwrap(), v.min_clearance_time.unwrap());
    assert!(dmin >= 0.005);
    let rate = 10.0 * t.summary().rate;
    let n = (t.duration() * rate).ceil() as usize;
    let g = cell.geometry().unwrap();
    let scene = cell.scene().unwrap();
    let mut near = 0;
    for k in 0..=n {
        let time = (k as f64 / rate).min(t.duration());
        let q = t.sample(time).0;
        let c = checker.clearance(&q);
        assert!(c.clear, "t = {time}: {c:?}");
        if (time - tmin).abs() <= 0.25 {
            near += 1;
            for link in g.links().iter().filter(|l| !l.collision.is_empty()) {
                for o in &scene.objects {
                    let Shape::Box { size } = o.placed.shape else { continue };
                    let inflated = size.map(|h| h / 2.0 + scene.clearance);
                    assert!(
                        !mesh_meets_box(g, &link.name, &q, &o.placed.origin, inflated),
                        "t = {time}: {} within {} m of {}",
                        link.name,
                        scene.clearance,
                        o.name
                    );
                }
            }
        }
    }
    assert!(near > 100);
}

/// A URDF robot is timed with MoveIt's joint_limits.yaml (it has no acceleration limits of its own),
/// and the rates are the file's.
#[test]
fn urdf_robot_with_joint_limits_is_timed() {
    let urdf = repo("robots/abb_irb2400/abb_irb2400_support/urdf/irb2400.urdf");
    let bare = Robot::from_file(&urdf).unwrap();
    assert!(bare.max_acceleration().is_none());
    let path = ikpath::path::io::read(repo("experiments/paths/irb2400-seam.csv")).unwrap();
    let timed = |robot: &Robot| -> ikpath::Result<f64> {
        let av = Availability::compute(robot, &path, LimitSet::Table1, CandidateSet::All8)?;
        let s = PlanSettings::for_path(
            robot,
            LimitSet::Table1,
            Criterion::Reconfiguration,
            &path,
            &Default::default(),
        )?;
        let p: Plan = Exact::default().solve(&Problem::new(&av, &s))?;
        Ok(trajectory::from_plan(robot, LimitSet::Table1, &path, &p, &s, &Default::default())?.duration())
    };
    assert!(timed(&bare).unwrap_err().to_string().contains("--joint-limits"));
    let files = CellFiles {
        joint_limits: Some(repo(
            "robots/abb_irb2400/abb_irb2400_moveit_config/config/joint_limits.yaml",
        )),
        ..Default::default()
    };
    let cell = Cell::load(urdf.to_str().unwrap(), &files).unwrap();
    let r = cell.robot();
    assert_eq!(r.max_acceleration(), Some(&[1.0; 6]));
    assert_eq!(r.max_velocity().unwrap()[5], 7.854);
    assert!(r
        .provenance()
        .acceleration
        .as_deref()
        .unwrap()
        .contains("joint_limits.yaml"));
    assert!(timed(r).unwrap() > 0.0);
}

/// Whether a link's mesh at `q` meets a box (centre pose, half extents): an edge of one piercing a
/// triangle of the other, or a vertex of the mesh inside the box.
fn mesh_meets_box(g: &RobotGeometry, link: &str, q: &Joints, pose: &nalgebra::Isometry3<f64>, half: [f64; 3]) -> bool {
    let i = g.link_index(link).unwrap();
    let frame = g.link_frames(q)[i];
    let mut tris = Vec::new();
    for p in &g.links()[i].collision {
        let Shape::Mesh(m) = &p.shape else { continue };
        let f = frame * p.origin;
        tris.extend(
            m.triangles()
                .iter()
                .map(|t| t.map(|k| f * Point3::from(m.vertices()[k as usize]))),
        );
    }
    let inv = pose.inverse();
    let inside = |p: &Point3<f64>| {
        let l = inv * p;
        (0..3).all(|a| l[a].abs() <= half[a])
    };
    // cheap rejection: the mesh's bounding box against the box's
    let corners: Vec<Point3<f64>> = (0..8)
        .map(|c| {
            pose * Point3::new(
                if c & 1 == 0 { -half[0] } else { half[0] },
                if c & 2 == 0 { -half[1] } else { half[1] },
                if c & 4 == 0 { -half[2] } else { half[2] },
            )
        })
        .collect();
    let (lo, hi) = tris
        .iter()
        .flatten()
        .fold(([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]), |(lo, hi), p| {
            (
                std::array::from_fn(|a| lo[a].min(p[a])),
                std::array::from_fn(|a| hi[a].max(p[a])),
            )
        });
    let (blo, bhi) = corners
        .iter()
        .fold(([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]), |(lo, hi), p| {
            (
                std::array::from_fn(|a| lo[a].min(p[a])),
                std::array::from_fn(|a| hi[a].max(p[a])),
            )
        });
    if (0..3).any(|a| hi[a] < blo[a] || bhi[a] < lo[a]) {
        return false;
    }
    if tris.iter().flatten().any(inside) {
        return true;
    }
    // the box as 12 triangles
    let faces = [
        [0, 1, 3, 2],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 3, 7, 6],
        [0, 2, 6, 4],
        [1, 3, 7, 5],
    ];
    let boxes: Vec<[Point3<f64>; 3]> = faces
        .iter()
        .flat_map(|f| {
            [
                [corners[f[0]], corners[f[1]], corners[f[2]]],
                [corners[f[0]], corners[f[2]], corners[f[3]]],
            ]
        })
        .collect();
    let hit = |x: &[[Point3<f64>; 3]], y: &[[Point3<f64>; 3]]| {
        x.iter()
            .any(|t| (0..3).any(|e| y.iter().any(|u| pierces(t[e], t[(e + 1) % 3], u))))
    };
    hit(&tris, &boxes) || hit(&boxes, &tris)
}

/// Whether segment `p q` crosses triangle `t` (Moller-Trumbore on the segment's parameter).
fn pierces(p: Point3<f64>, q: Point3<f64>, t: &[Point3<f64>; 3]) -> bool {
    let d: Vector3<f64> = q - p;
    let (e1, e2) = (t[1] - t[0], t[2] - t[0]);
    let h = d.cross(&e2);
    let a = e1.dot(&h);
    if a.abs() < 1e-15 {
        return false;
    }
    let f = 1.0 / a;
    let s = p - t[0];
    let u = f * s.dot(&h);
    if !(0.0..=1.0).contains(&u) {
        return false;
    }
    let qv = s.cross(&e1);
    let v = f * d.dot(&qv);
    if v < 0.0 || u + v > 1.0 {
        return false;
    }
    let k = f * e2.dot(&qv);
    (0.0..=1.0).contains(&k)
}
