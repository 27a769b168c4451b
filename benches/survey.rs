//! Survey speed at reduced grids: the position survey at the paper's grid (27000 points, one
//! orientation) and the full survey at 12^3 positions x 8^3 orientations, all three limit sets. Each
//! benchmark prints its counts once, as the correctness witness next to the timing. The full
//! paper-resolution run is timed with the release binary (`ikpath reproduce` writes it to `timings.md`;
//! docs/benchmarks.md has the figure).
use std::f64::consts::PI;

use criterion::{criterion_group, criterion_main, Criterion};
use ikpath::robot::{LimitSet, Robot};
use ikpath::survey::{survey_full, survey_position, Axis, SurveyResult, SurveySettings};

fn witness(name: &str, r: &SurveyResult) {
    for c in &r.counts {
        let labels: Vec<String> = c.branches.0.iter().map(|(b, n)| format!("{}={n}", b.label())).collect();
        eprintln!("{name} {:<6} {}  any8={}", c.set.name(), labels.join(" "), c.any_all8);
    }
}

fn bench(c: &mut Criterion) {
    let robot = Robot::akb_irv1();
    let paper = SurveySettings::default();
    witness("position(30^3)", &survey_position(&robot, &paper).unwrap());
    c.bench_function("survey_position_paper_grid_3_sets", |b| {
        b.iter(|| survey_position(&robot, std::hint::black_box(&paper)).unwrap())
    });

    let a = Axis::new(-PI / 2.0, PI / 2.0, 8);
    let reduced = SurveySettings {
        x: Axis::new(-1.2, 1.2, 12),
        y: Axis::new(-1.2, 1.2, 12),
        z: Axis::new(0.0, 1.2, 12),
        roll: a,
        pitch: a,
        yaw: a,
        ..SurveySettings::default()
    };
    witness("full(12^3 x 8^3)", &survey_full(&robot, &reduced).unwrap());
    c.bench_function("survey_full_12cubed_x_8cubed_3_sets", |b| {
        b.iter(|| survey_full(&robot, std::hint::black_box(&reduced)).unwrap())
    });
    let mut survey_only = reduced.clone();
    survey_only.limit_sets = vec![LimitSet::Survey];
    c.bench_function("survey_full_12cubed_x_8cubed_survey_limits", |b| {
        b.iter(|| survey_full(&robot, std::hint::black_box(&survey_only)).unwrap())
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
