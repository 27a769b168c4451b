//! Paths: the paper's Experiments 1-4 against hand-computed values, CSV/JSON round trips, every bad
//! input, and the seeded random generator's determinism and reachability.

use std::f64::consts::PI;

use ikpath::kinematics::ik;
use ikpath::path::experiments::{experiment, sample_point};
use ikpath::path::io::{parse_csv, parse_json, read, to_csv, to_json, write};
use ikpath::path::random::{random_path, RandomPathSettings};
use ikpath::robot::Robot;
use ikpath::Error;

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-12
}

/// Hand-computed: experiment 1, n = 1000. Point 1: t = pi/10 (position), t = 0 (orientation).
#[test]
fn experiment_1_first_and_last_points_by_hand() {
    let p = experiment(1, 1000).unwrap();
    assert_eq!(p.len(), 1000);
    let t = PI / 10.0;
    let x = 0.4 * t.sin() * (5.0 * t).sin(); // sin(pi/2) = 1: x = 0.4 sin(pi/10) = 0.123607
    assert!(close(x, 0.4 * (PI / 10.0).sin()));
    let first = p.poses()[0];
    assert!(close(first.position.x, x));
    assert!(close(first.position.y, 0.4 * t.sin() * (4.0 * t).cos()));
    assert!(close(first.position.z, 0.4 * t.cos() + 0.5));
    // Orientation at t = 0: all zero.
    assert!(first.rpy().iter().all(|v| v.abs() < 1e-15));
    // Last point: t = pi/4 for the position: x = 0.4 sin(pi/4) sin(5pi/4) = -0.2, y = 0.4 sin(pi/4) cos(pi) = -0.2 sqrt2.
    let last = p.poses()[999];
    assert!(close(last.position.x, -0.2));
    assert!(close(last.position.y, -0.4 * (PI / 4.0).sin()));
    assert!(close(last.position.z, 0.4 * (PI / 4.0).cos() + 0.5));
    // Orientation at t = 2pi: sin(2pi) = 0, so again (almost) zero.
    assert!(last.rpy().iter().all(|v| v.abs() < 1e-15));
}

/// A middle point with non-trivial orientation, checking the (phi, theta, psi) = (yaw, pitch, roll)
/// mapping: n = 5, point 2: orientation t = pi/2, so sin t = 1.
#[test]
fn orientation_mapping_yaw_pitch_roll() {
    // Experiment 2: phi = 0.2 cos(0.1 pi), theta = 0.2 cos(0.1 pi), psi = 0.4 cos(0.1 pi).
    let (_, rpy) = sample_point(2, 5, 2).unwrap();
    let c = (0.2 * PI / 2.0).cos();
    assert!(close(rpy[0], 0.4 * c), "roll = psi");
    assert!(close(rpy[1], 0.2 * c), "pitch = theta");
    assert!(close(rpy[2], 0.2 * c), "yaw = phi");
    let p = experiment(2, 5).unwrap();
    let got = p.poses()[1].rpy();
    for k in 0..3 {
        assert!((got[k] - rpy[k]).abs() < 1e-12);
    }
    // Experiment 3/4 share an orientation with signs: theta = -0.1 cos(0.1 pi), psi = -0.2 cos(0.1 pi), phi = 0.1 cos(0.05 pi).
    let (_, rpy3) = sample_point(3, 5, 2).unwrap();
    let (_, rpy4) = sample_point(4, 5, 2).unwrap();
    assert_eq!(rpy3, rpy4);
    assert!(close(rpy3[0], -0.2 * c) && close(rpy3[1], -0.1 * c) && close(rpy3[2], 0.1 * (0.1 * PI / 2.0).cos()));
}

#[test]
fn experiments_3_and_4_positions_by_hand() {
    // Experiment 3, n = 3: t = -pi/2, 0, pi/2 -> x = -0.4, 0, 0.4; y = x/2; z = 0.48, 0.88, 0.48.
    for (k, x) in [(1, -0.4), (2, 0.0), (3, 0.4)] {
        let (xyz, _) = sample_point(3, 3, k).unwrap();
        assert!(close(xyz[0], x) && close(xyz[1], x / 2.0));
    }
    assert!(close(sample_point(3, 3, 1).unwrap().0[2], 0.48));
    // Experiment 4, n = 2: t = 0 -> (0, 0, 0.9); t = pi/2 -> x = 0.4 sin(5 pi) = 0, y = 0.4 cos(5 pi) = -0.4, z = 0.5.
    let (a, _) = sample_point(4, 2, 1).unwrap();
    assert!(close(a[0], 0.0) && close(a[1], 0.0) && close(a[2], 0.9));
    let (b, _) = sample_point(4, 2, 2).unwrap();
    assert!(b[0].abs() < 1e-12 && close(b[1], -0.4) && close(b[2], 0.5));
    // Experiment 2, point 1: t = pi/10: x = 0.4 sin(pi/10) sin(0.6 pi), z = 0.4 cos(pi/10) + 0.4.
    let (c, _) = sample_point(2, 20, 1).unwrap();
    assert!(close(c[0], 0.4 * (PI / 10.0).sin() * (0.6 * PI).sin()));
    assert!(close(c[2], 0.4 * (PI / 10.0).cos() + 0.4));
}

#[test]
fn experiment_bad_arguments() {
    assert!(matches!(experiment(5, 10), Err(Error::InvalidSetting { .. })));
    assert!(matches!(experiment(1, 1), Err(Error::InvalidSetting { .. })));
    assert!(sample_point(1, 10, 0).is_err() && sample_point(1, 10, 11).is_err());
}

fn assert_same_path(a: &ikpath::path::ToolPath, b: &ikpath::path::ToolPath) {
    assert_eq!(a.len(), b.len());
    for (p, q) in a.poses().iter().zip(b.poses()) {
        let (dp, dr) = p.distance(q);
        assert!(dp < 1e-15 && dr < 1e-12, "{dp} {dr}");
    }
}

#[test]
fn csv_and_json_round_trip_through_files() {
    let dir = std::env::temp_dir().join(format!("ikpath-paths-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let robot = Robot::akb_irv1();
    for p in [
        experiment(4, 20).unwrap(),
        random_path(
            &robot,
            &RandomPathSettings {
                seed: 9,
                points: 30,
                ..Default::default()
            },
        )
        .unwrap(),
    ] {
        for name in ["p.csv", "p.json"] {
            let f = dir.join(name);
            write(&p, &f).unwrap();
            let q = read(&f).unwrap();
            assert_same_path(&p, &q);
            // And the parsers agree with the writers on the in-memory text.
            assert_same_path(&p, &parse_csv(&to_csv(&p), "x.csv").unwrap());
            assert_same_path(&p, &parse_json(&to_json(&p), "x.json").unwrap());
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}

fn csv_err(text: &str) -> (usize, usize, String) {
    match parse_csv(text, "bad.csv") {
        Err(Error::PathFile {
            path,
            line,
            column,
            message,
        }) => {
            assert_eq!(path, "bad.csv");
            (line, column, message)
        }
        other => panic!("expected a PathFile error, got {other:?}"),
    }
}

const H: &str = "x,y,z,roll,pitch,yaw\n";

#[test]
fn csv_bad_inputs_name_line_and_column() {
    let ok = "0.5,0,0.6,0,0,0\n";
    // Wrong column count.
    let (l, c, m) = csv_err(&format!("{H}{ok}0.5,0,0.6,0,0\n"));
    assert_eq!((l, c), (3, 6));
    assert!(m.contains("expected 6 columns"), "{m}");
    let (l, _, _) = csv_err(&format!("{H}{ok}0.5,0,0.6,0,0,0,7\n"));
    assert_eq!(l, 3);
    // Non-numeric.
    let (l, c, m) = csv_err(&format!("{H}{ok}{ok}0.5,0,0.6,x,0,0\n"));
    assert_eq!((l, c), (4, 4));
    assert!(m.contains("roll"), "{m}");
    // Non-finite (NaN, inf).
    for bad in ["NaN", "inf", "-inf", "1e999"] {
        let (l, c, m) = csv_err(&format!("{H}{ok}0.5,0,{bad},0,0,0\n"));
        assert_eq!((l, c), (3, 3), "{bad}");
        assert!(m.contains("not finite"), "{bad}: {m}");
    }
    // Fewer than 2 points.
    let (l, _, m) = csv_err(&format!("{H}{ok}"));
    assert_eq!(l, 2);
    assert!(m.contains("at least 2"), "{m}");
    csv_err(H);
    // Duplicate header.
    let (l, c, m) = csv_err(&format!("{H}{ok}{H}{ok}"));
    assert_eq!((l, c), (3, 1));
    assert!(m.contains("duplicate header"), "{m}");
    // Missing header.
    let (l, _, _) = csv_err(&format!("{ok}{ok}{ok}"));
    assert_eq!(l, 1);
    // Empty line in the middle: not skipped.
    let (l, _, m) = csv_err(&format!("{H}{ok}\n{ok}"));
    assert_eq!(l, 3);
    assert!(m.contains("empty"), "{m}");
    // The message is one line naming file:line:column.
    let e = parse_csv(&format!("{H}{ok}0.5,0,0.6,x,0,0\n"), "bad.csv")
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("bad.csv:3:4: ") && !e.contains('\n'), "{e}");
    // CRLF line ends are accepted.
    assert_eq!(
        parse_csv(&format!("{H}{ok}{ok}").replace('\n', "\r\n"), "crlf.csv")
            .unwrap()
            .len(),
        2
    );
}

#[test]
fn json_bad_inputs_name_line_and_column() {
    let pt = r#"{"position": [0.5, 0, 0.6], "rpy": [0, 0, 0]}"#;
    let check = |text: &str, want_line: usize| match parse_json(text, "bad.json") {
        Err(Error::PathFile { line, message, .. }) => {
            assert_eq!(line, want_line, "{message}");
            message
        }
        other => panic!("expected a PathFile error, got {other:?}"),
    };
    // Wrong arity of a position, non-numeric, out-of-range (non-finite) number, unknown field.
    check(
        &format!("{{\"points\": [\n{pt},\n{{\"position\": [0.5, 0], \"rpy\": [0, 0, 0]}}]}}"),
        3,
    );
    check(
        &format!("{{\"points\": [\n{pt},\n{{\"position\": [0.5, \"a\", 0], \"rpy\": [0, 0, 0]}}]}}"),
        3,
    );
    check(
        &format!("{{\"points\": [\n{pt},\n{{\"position\": [0.5, 1e999, 0], \"rpy\": [0, 0, 0]}}]}}"),
        3,
    );
    check(&format!("{{\"points\": [{pt}, {pt}],\n\"extra\": 1}}"), 2);
    // Fewer than 2 points: a well-formed document, not tied to a line.
    let m = check(&format!("{{\"points\": [{pt}]}}"), 0);
    assert!(m.contains("at least 2"));
}

#[test]
fn random_paths_are_deterministic_reachable_and_seed_dependent() {
    let robot = Robot::akb_irv1();
    let s = RandomPathSettings {
        seed: 42,
        points: 200,
        ..Default::default()
    };
    let a = random_path(&robot, &s).unwrap();
    let b = random_path(&robot, &s).unwrap();
    assert_eq!(a, b);
    assert_eq!(a.len(), 200);
    let c = random_path(&robot, &RandomPathSettings { seed: 43, ..s }).unwrap();
    assert_ne!(a, c);
    for p in a.poses().iter().chain(c.poses()) {
        assert!(
            ik(&robot, p).unwrap().count() > 0,
            "every pose inside the reachable workspace"
        );
    }
    // Smooth: consecutive points are close (the sinusoids have at most 1.5 cycles per path).
    let max_step = a
        .poses()
        .windows(2)
        .map(|w| (w[1].position - w[0].position).norm())
        .fold(0.0, f64::max);
    let bound = 2.0 * PI * 1.5 * s.position_amplitude * 3f64.sqrt() / (s.points - 1) as f64;
    assert!(max_step <= bound + 1e-12, "{max_step} > {bound}");
    assert!(random_path(&robot, &RandomPathSettings { points: 1, ..s }).is_err());
    assert!(random_path(
        &robot,
        &RandomPathSettings {
            centre_fraction: 0.0,
            ..s
        }
    )
    .is_err());
}
