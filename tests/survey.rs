//! Workspace surveys: the fast path (culling, early exit, lazy IK, killer ordering) against a direct
//! per-point, per-orientation IK loop; shard/merge equality; JSON and CSV round trips; bad input;
//! structural properties (limit-set inclusion, configurations 2 and 3 never inside Table 1).

use std::f64::consts::PI;

use ikpath::kinematics::{expand_copies, ik, Branch, Pose};
use ikpath::robot::{DhRow, JointLimit, LimitSet, Robot};
use ikpath::survey::{
    merge, read_csv, survey, survey_full, survey_position, Axis, Shard, SurveyKind, SurveyResult, SurveySettings,
};
use proptest::prelude::*;

mod common;
use common::runner;

/// The unoptimised survey: every grid point, every orientation, plain `ik` and `expand_copies`.
fn reference(kind: SurveyKind, robot: &Robot, s: &SurveySettings) -> Vec<(u64, u32)> {
    let orientations: Vec<[f64; 3]> = match kind {
        SurveyKind::Position => vec![s.orientation],
        SurveyKind::Full => {
            let mut v = Vec::new();
            for k in 0..s.yaw.samples {
                for j in 0..s.pitch.samples {
                    for i in 0..s.roll.samples {
                        v.push([s.roll.value(i), s.pitch.value(j), s.yaw.value(k)]);
                    }
                }
            }
            v
        }
    };
    let mut out = Vec::new();
    for p in (0..s.grid_points()).filter(|p| s.shard.contains(*p)) {
        let mut bits = 0u32;
        for set in &s.limit_sets {
            for b in Branch::ALL {
                let ok = orientations.iter().all(|rpy| {
                    let sols = ik(robot, &Pose::from_xyz_rpy(s.position(p), *rpy).unwrap()).unwrap();
                    sols.get(b)
                        .is_some_and(|sol| !expand_copies(robot, *set, &sol.q).is_empty())
                });
                if ok {
                    bits |= code(*set, b);
                }
            }
        }
        if bits != 0 {
            out.push((p, bits));
        }
    }
    out
}

/// This test's own code for (limit set, branch), independent of the crate's bit layout.
fn code(set: LimitSet, b: Branch) -> u32 {
    let slot = LimitSet::ALL.iter().position(|s| *s == set).unwrap();
    1 << (8 * slot + b.index())
}

/// The result's points in this test's code, read through [`ikpath::survey::PointBits::has`].
fn fast(r: &SurveyResult) -> Vec<(u64, u32)> {
    r.points
        .iter()
        .map(|p| {
            let mut bits = 0;
            for set in LimitSet::ALL {
                for b in Branch::ALL {
                    if p.has(set, b) {
                        bits |= code(set, b);
                    }
                }
            }
            (p.index, bits)
        })
        .collect()
}

fn small() -> SurveySettings {
    let a = Axis::new(-PI / 2.0, PI / 2.0, 4);
    SurveySettings {
        x: Axis::new(-0.9, 0.9, 9),
        y: Axis::new(-0.7, 0.7, 6),
        z: Axis::new(0.0, 1.2, 7),
        roll: a,
        pitch: a,
        yaw: a,
        ..SurveySettings::default()
    }
}

/// A robot that exercises what the AKB preset does not: joint offsets, a joint range wider than 2pi
/// (copies), and a restrictive joint 6.
fn odd_robot() -> Robot {
    let akb = Robot::akb_irv1();
    let mut dh: [DhRow; 6] = *akb.dh().unwrap();
    dh[1].offset = PI / 2.0;
    dh[2].offset = -0.4;
    dh[4].offset = 0.3;
    let mut limits = *akb.limits();
    limits[0] = JointLimit {
        min: -1.5 * PI,
        max: 1.5 * PI,
    };
    limits[2] = JointLimit { min: -2.5, max: 2.0 };
    limits[5] = JointLimit { min: -1.0, max: 2.0 };
    Robot::new("odd", "test", dh, limits, Default::default()).unwrap()
}

#[test]
fn fast_path_equals_direct_loop_on_small_grid() {
    for robot in [Robot::akb_irv1(), odd_robot()] {
        let s = small();
        for kind in [SurveyKind::Position, SurveyKind::Full] {
            let r = survey(kind, &robot, &s).unwrap();
            assert_eq!(
                fast(&r),
                reference(kind, &robot, &s),
                "{} {}",
                robot.name(),
                kind.name()
            );
            assert_eq!(r.computed, s.grid_points());
        }
    }
}

#[test]
fn fast_path_equals_direct_loop_on_random_grids() {
    let robot = Robot::akb_irv1();
    let odd = odd_robot();
    let axis = |lo: f64, hi: f64| (lo..hi, 0.05f64..1.0, 1usize..5).prop_map(|(a, w, n)| Axis::new(a, a + w, n.max(2)));
    let strategy = (
        axis(-1.0, 0.5),
        axis(-1.0, 0.5),
        axis(-0.2, 0.9),
        prop::array::uniform3(-PI..PI),
        axis(-PI, 2.0),
        axis(-PI, 2.0),
        prop::bool::ANY,
    );
    runner(24)
        .run(&strategy, |(x, y, z, rpy, roll, pitch, use_odd)| {
            let mut s = SurveySettings::default();
            (s.x, s.y, s.z, s.orientation) = (x, y, z, rpy);
            (s.roll, s.pitch, s.yaw) = (roll, pitch, Axis::new(rpy[2], rpy[2] + 0.5, 2));
            let r = if use_odd { &odd } else { &robot };
            for kind in [SurveyKind::Position, SurveyKind::Full] {
                let got = survey(kind, r, &s).unwrap();
                prop_assert_eq!(fast(&got), reference(kind, r, &s));
            }
            Ok(())
        })
        .unwrap();
}

#[test]
fn full_survey_with_one_orientation_is_the_position_survey() {
    let robot = Robot::akb_irv1();
    let mut s = small();
    let [r, p, y] = s.orientation;
    (s.roll, s.pitch, s.yaw) = (Axis::new(r, r, 1), Axis::new(p, p, 1), Axis::new(y, y, 1));
    let a = survey_position(&robot, &s).unwrap();
    let b = survey_full(&robot, &s).unwrap();
    assert_eq!(a.points, b.points);
    assert_eq!(a.counts, b.counts);
}

#[test]
fn limit_sets_are_nested_and_counts_match_bits() {
    // For the AKB-IRV1, Table 1's limits lie inside the survey limits, which lie inside "none".
    let robot = Robot::akb_irv1();
    for kind in [SurveyKind::Position, SurveyKind::Full] {
        let r = survey(kind, &robot, &small()).unwrap();
        for p in &r.points {
            let [n, s, t] = [0, 8, 16].map(|sh| (p.bits >> sh) & 0xff);
            assert_eq!(t & !s, 0, "table1 outside survey at {}", p.index);
            assert_eq!(s & !n, 0, "survey outside none at {}", p.index);
        }
        for c in &r.counts {
            for b in Branch::ALL {
                let direct = r.points.iter().filter(|p| r.available(p.index, c.set, b)).count() as u64;
                assert_eq!(c.branches.get(b), Some(direct));
            }
            assert!(c.any_paper4 <= c.any_all8);
            assert!(c.exactly_one_paper4() <= c.any_paper4);
        }
    }
}

#[test]
fn configurations_2_and_3_never_satisfy_table1() {
    // theta3 = beta + atan2(d4, a3) with beta >= 0 for front-below and rear-above: theta3 >= 69.6 deg.
    let robot = Robot::akb_irv1();
    let r = survey_position(&robot, &SurveySettings::default()).unwrap();
    let f = survey_full(&robot, &small()).unwrap();
    for res in [&r, &f] {
        let c = res.set_counts(LimitSet::Table1).unwrap();
        for label in ["2", "3", "2f", "3f"] {
            assert_eq!(c.branches.label(label), Some(0), "{label}");
        }
    }
    // Second route: the same fact from IK directly. Table 2 gives theta3 = beta + atan2(d4, a3) with
    // beta in [0, pi] for these two, so q3 (wrapped) lies in [69.6 deg, 249.6 deg] mod 2pi, an arc
    // that misses Table 1's [-90 deg, 60 deg].
    let s = SurveySettings::default();
    let bound = robot.dh().unwrap()[3].d.atan2(robot.dh().unwrap()[2].a);
    let lim = robot.limits()[2];
    assert!(bound > lim.max && bound + PI - 2.0 * PI < lim.min);
    let mut seen = 0;
    for p in (0..s.grid_points()).step_by(7) {
        let sols = ik(&robot, &Pose::from_xyz_rpy(s.position(p), s.orientation).unwrap()).unwrap();
        for l in ["2", "3", "2f", "3f"] {
            if let Some(x) = sols.get(Branch::from_label(l).unwrap()) {
                let arc = (x.q[2] - bound).rem_euclid(2.0 * PI);
                assert!(arc <= PI + 1e-9, "{l}: q3 = {}", x.q[2]);
                assert!(!lim.contains(x.q[2]));
                seen += 1;
            }
        }
    }
    assert!(seen > 1000);
}

#[test]
fn merge_of_shards_equals_whole() {
    let robot = Robot::akb_irv1();
    for kind in [SurveyKind::Position, SurveyKind::Full] {
        let s = small();
        let whole = survey(kind, &robot, &s).unwrap();
        // Up to one shard per grid point (more would leave shards empty: refused).
        for n in [1u64, 2, 3, 7, s.grid_points()] {
            let parts: Vec<SurveyResult> = (1..=n)
                .map(|k| survey(kind, &robot, &s.with_shard(Shard { index: k, count: n })).unwrap())
                .collect();
            assert_eq!(parts.iter().map(|p| p.computed).sum::<u64>(), s.grid_points());
            let mut reversed = parts.clone();
            reversed.reverse();
            assert_eq!(merge(&parts).unwrap(), whole, "{} shards", n);
            assert_eq!(merge(&reversed).unwrap(), whole, "{} shards reversed", n);
        }
        // Missing, duplicated, mismatched shards are refused.
        let part = |k, n| survey(kind, &robot, &s.with_shard(Shard { index: k, count: n })).unwrap();
        assert!(merge(&[part(1, 2)]).unwrap_err().to_string().contains("missing"));
        assert!(merge(&[part(1, 2), part(1, 2)])
            .unwrap_err()
            .to_string()
            .contains("twice"));
        assert!(merge(&[part(1, 2), part(2, 3)]).is_err());
        let mut other = s.with_shard(Shard { index: 2, count: 2 });
        other.orientation[0] += 0.1;
        other.roll.max += 0.1;
        assert!(merge(&[part(1, 2), survey(kind, &robot, &other).unwrap()]).is_err());
        assert!(merge(&[]).is_err());
        let too_many = s.with_shard(Shard {
            index: 1,
            count: s.grid_points() + 1,
        });
        assert!(survey(kind, &robot, &too_many)
            .unwrap_err()
            .to_string()
            .contains("shard"));
    }
}

#[test]
fn json_and_csv_round_trip() {
    let robot = Robot::akb_irv1();
    for kind in [SurveyKind::Position, SurveyKind::Full] {
        let mut s = small();
        s.shard = Shard { index: 2, count: 3 };
        let r = survey(kind, &robot, &s).unwrap();
        let text = serde_json::to_string(&r).unwrap();
        let back = SurveyResult::from_json_str(&text, "mem.json").unwrap();
        assert_eq!(back, r);
        assert_eq!(serde_json::to_string(&back).unwrap(), text, "same bytes");
        let mut csv = Vec::new();
        r.write_csv(&mut csv).unwrap();
        assert_eq!(read_csv(csv.as_slice(), "mem.csv").unwrap(), r.points);
        // Tampered counts are caught.
        let bad = text.replacen("\"any_all8\":", "\"any_all8\":1", 1);
        assert!(SurveyResult::from_json_str(&bad, "bad.json").is_err());
    }
    // Paper defaults survive a JSON round trip exactly (pi/3, -pi/2, ...).
    let d = SurveySettings::default();
    let back: SurveySettings = serde_json::from_str(&serde_json::to_string(&d).unwrap()).unwrap();
    assert_eq!(back, d);
}

#[test]
fn bad_settings_are_refused_with_the_field_named() {
    let robot = Robot::akb_irv1();
    type Edit = Box<dyn Fn(&mut SurveySettings)>;
    let cases: Vec<(&str, Edit)> = vec![
        ("x.max", Box::new(|s| s.x = Axis::new(1.0, -1.0, 5))),
        ("y.max", Box::new(|s| s.y = Axis::new(0.5, 0.5, 5))),
        ("z.samples", Box::new(|s| s.z.samples = 0)),
        ("x.min", Box::new(|s| s.x.min = f64::NAN)),
        ("roll.max", Box::new(|s| s.roll.max = f64::INFINITY)),
        ("pitch.samples", Box::new(|s| s.pitch = Axis::new(0.0, 1.0, 1))),
        ("orientation[1]", Box::new(|s| s.orientation[1] = f64::NAN)),
        ("limit_sets", Box::new(|s| s.limit_sets.clear())),
        (
            "limit_sets",
            Box::new(|s| s.limit_sets = vec![LimitSet::None, LimitSet::None]),
        ),
        ("shard", Box::new(|s| s.shard = Shard { index: 3, count: 2 })),
        ("shard", Box::new(|s| s.shard = Shard { index: 0, count: 2 })),
    ];
    for (field, f) in cases {
        let mut s = SurveySettings::default();
        f(&mut s);
        let e = survey_position(&robot, &s).unwrap_err().to_string();
        assert!(e.contains(field), "{field}: {e}");
        assert!(survey_full(&robot, &s).is_err());
    }
    for bad in ["", "1", "1/0", "0/1", "a/b", "3/2", "-1/2"] {
        assert!(bad.parse::<Shard>().is_err(), "{bad}");
    }
}

#[test]
fn cli_json_has_stable_fields_and_bad_input_fails_in_one_line() {
    let exe = env!("CARGO_BIN_EXE_ikpath");
    let out = std::process::Command::new(exe)
        .args([
            "survey", "position", "--json", "--x", "0.2", "0.6", "3", "--y", "-0.2", "0.2", "3",
        ])
        .args(["--z", "0.2", "0.6", "3", "--limits", "survey"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let counts = v["counts"].as_object().unwrap();
    assert_eq!(counts.keys().collect::<Vec<_>>(), vec!["survey"]);
    assert_eq!(counts["survey"].as_object().unwrap().len(), 8);
    assert_eq!(v["grid"]["x"]["samples"], 3);
    assert!(out.stderr.is_empty(), "no progress bar when stderr is not a terminal");
    // One line naming the field (clap adds a "--help" hint line after its own parse errors).
    for (field, args) in [
        ("x.max", vec!["survey", "position", "--x", "1", "0", "3"]),
        ("z.samples", vec!["survey", "full", "--z", "0", "1", "0"]),
        ("roll.min", vec!["survey", "full", "--roll", "NaN", "1", "3"]),
        ("shard", vec!["survey", "position", "--shard", "4/3"]),
        ("y.samples", vec!["survey", "position", "--y", "0", "1", "2.5"]),
    ] {
        let out = std::process::Command::new(exe).args(&args).output().unwrap();
        assert!(!out.status.success(), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.lines().next().unwrap_or("").contains(field), "{args:?}: {err}");
    }
}

#[test]
fn cli_shards_merge_to_the_whole_run() {
    let exe = env!("CARGO_BIN_EXE_ikpath");
    let dir = std::env::temp_dir().join(format!("ikpath-survey-merge-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let grid = [
        "--x", "-0.6", "0.6", "5", "--y", "-0.6", "0.6", "4", "--z", "0.1", "0.9", "4",
    ];
    let run = |extra: &[&str], out: &std::path::Path| {
        let st = std::process::Command::new(exe)
            .args([
                "survey", "full", "--roll", "-1", "1", "3", "--pitch", "-1", "1", "3", "--yaw", "-1", "1", "3",
            ])
            .args(grid)
            .args(extra)
            .arg("--out")
            .arg(out)
            .output()
            .unwrap();
        assert!(st.status.success(), "{}", String::from_utf8_lossy(&st.stderr));
    };
    let whole = dir.join("whole.json");
    run(&[], &whole);
    let mut parts = Vec::new();
    for k in 1..=3 {
        let p = dir.join(format!("part{k}.json"));
        run(&["--shard", &format!("{k}/3")], &p);
        parts.push(p);
    }
    let merged = dir.join("merged.json");
    let st = std::process::Command::new(exe)
        .args(["survey", "merge", "--json", "--out"])
        .arg(&merged)
        .args(&parts)
        .output()
        .unwrap();
    assert!(st.status.success(), "{}", String::from_utf8_lossy(&st.stderr));
    assert_eq!(
        std::fs::read(&merged).unwrap(),
        std::fs::read(&whole).unwrap(),
        "same bytes"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn svgs_show_every_projected_cell_and_are_deterministic() {
    let robot = Robot::akb_irv1();
    let r = survey_full(&robot, &small()).unwrap();
    let base = std::env::temp_dir().join(format!("ikpath-survey-svg-{}", std::process::id()));
    let (a, b) = (base.join("a"), base.join("b"));
    let fa = ikpath::survey::write_svgs(&r, &a).unwrap();
    let fb = ikpath::survey::write_svgs(&r, &b).unwrap();
    assert_eq!(fa.len(), 3 * 8);
    assert!(fa[0].ends_with("full-none-1.svg") && fa[23].ends_with("full-table1-4f.svg"));
    let s = &r.settings;
    for (pa, pb) in fa.iter().zip(&fb) {
        let text = std::fs::read_to_string(pa).unwrap();
        assert_eq!(text, std::fs::read_to_string(pb).unwrap(), "same bytes");
        let name = pa.file_stem().unwrap().to_str().unwrap();
        let mut parts = name.split('-').skip(1);
        let set: LimitSet = parts.next().unwrap().parse().unwrap();
        let branch = Branch::from_label(parts.next().unwrap()).unwrap();
        let mut cells = [
            std::collections::BTreeSet::new(),
            Default::default(),
            Default::default(),
        ];
        for p in r.points.iter().filter(|p| r.available(p.index, set, branch)) {
            let [i, j, k] = s.grid_index(p.index);
            cells[0].insert((i, j));
            cells[1].insert((i, k));
            cells[2].insert((j, k));
        }
        // minus the background and the colour bar's five swatches (each filled, then outlined)
        assert!(
            text.contains("colour: share of the grid points"),
            "{name}: no colour bar"
        );
        let drawn = text.matches("<rect").count() - 1 - 2 * 5;
        assert_eq!(drawn, cells.iter().map(|c| c.len()).sum::<usize>(), "{name}");
    }
    std::fs::remove_dir_all(&base).ok();
}
