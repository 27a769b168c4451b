//! The condensing's banded Cholesky (`src/trajectory/blend/window/condense.rs`, compiled into this bench as it is)
//! against faer's Cholesky factorisations of the same systems, in the same run.
//!
//! Each instance is one eliminated run as the smoother produces it: `len` consecutive positions of
//! one joint, `P = D3' D3 + w I` (third differences: bandwidth 3, the jerk and deviation terms of
//! the smoothing objective), three kept neighbours on each side, and the right-hand sides
//! `[P_RN, c_R]` (7 columns). Groups, per `len` (20, 80, 200 samples):
//! - `condense/banded`: the hand-written banded factorisation and solve (`eliminate`);
//! - `condense/faer_sparse`: faer's sparse Cholesky (`SparseColMat::sp_cholesky`: symbolic and
//!   numeric factorisation) and its solve, from the run's triplets;
//! - `condense/faer_dense`: faer's dense Cholesky (`Mat::llt`) and its solve.
//!
//! Before timing, each faer solution is checked against the hand-written one (1e-9 relative).
//! Run with: `cargo bench --bench condense`.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use faer::linalg::solvers::Solve;
use faer::sparse::{SparseColMat, Triplet};
use faer::{Mat, Side};

#[allow(dead_code, unused_imports)] // only the factorisation is measured here (and its unit test is not run)
#[path = "../src/trajectory/blend/window/condense.rs"]
mod condense;

/// One run of `len` eliminated variables between three kept neighbours on each side.
struct Instance {
    adj: Vec<Vec<(usize, f64)>>,
    diag: Vec<f64>,
    c: Vec<f64>,
    vars: std::ops::Range<usize>,
}

fn instance(len: usize) -> Instance {
    let n = len + 6;
    // P = D3' D3 + w I over n positions, D3 the (n - 3) x n third-difference operator.
    let stencil = [-1.0, 3.0, -3.0, 1.0];
    let mut dense = vec![vec![0.0; n]; n];
    for t in 0..n - 3 {
        for a in 0..4 {
            for b in 0..4 {
                dense[t + a][t + b] += stencil[a] * stencil[b];
            }
        }
    }
    let mut diag = vec![0.0; n];
    let mut adj = vec![Vec::new(); n];
    for i in 0..n {
        diag[i] = dense[i][i] + 0.05;
        for (j, &v) in dense[i].iter().enumerate() {
            if j != i && v != 0.0 {
                adj[i].push((j, v));
            }
        }
    }
    let c = (0..n).map(|i| ((i as f64) * 0.37).sin()).collect();
    Instance {
        adj,
        diag,
        c,
        vars: 3..3 + len,
    }
}

/// The run's matrix `P_RR` (lower triangle, as triplets) and right-hand sides `[P_RN, c_R]`
/// (column-major `len x w`), with the neighbours in the order `eliminate` uses (sorted).
fn system(inst: &Instance) -> (Vec<Triplet<usize, usize, f64>>, Mat<f64>) {
    let vars = inst.vars.clone();
    let len = vars.len();
    let mut neighbours: Vec<usize> = Vec::new();
    let mut triplets = Vec::new();
    for (r, var) in vars.clone().enumerate() {
        triplets.push(Triplet::new(r, r, inst.diag[var]));
        for &(j, v) in &inst.adj[var] {
            if vars.contains(&j) {
                if j < var {
                    triplets.push(Triplet::new(r, j - vars.start, v));
                }
            } else if !neighbours.contains(&j) {
                neighbours.push(j);
            }
        }
    }
    neighbours.sort_unstable();
    let w = neighbours.len() + 1;
    let mut rhs = Mat::<f64>::zeros(len, w);
    for (r, var) in vars.enumerate() {
        for &(j, v) in &inst.adj[var] {
            if let Some(col) = neighbours.iter().position(|&m| m == j) {
                rhs[(r, col)] += v;
            }
        }
        rhs[(r, w - 1)] = inst.c[var];
    }
    (triplets, rhs)
}

fn faer_sparse(inst: &Instance) -> Mat<f64> {
    let (triplets, mut rhs) = system(inst);
    let len = inst.vars.len();
    let p = SparseColMat::<usize, f64>::try_new_from_triplets(len, len, &triplets).expect("valid triplets");
    let llt = p.sp_cholesky(Side::Lower).expect("P_RR is positive definite");
    llt.solve_in_place(rhs.as_mut());
    rhs
}

fn faer_dense(inst: &Instance) -> Mat<f64> {
    let (triplets, mut rhs) = system(inst);
    let len = inst.vars.len();
    let mut p = Mat::<f64>::zeros(len, len);
    for t in &triplets {
        p[(t.row, t.col)] = t.val;
        p[(t.col, t.row)] = t.val;
    }
    let llt = p.llt(Side::Lower).expect("P_RR is positive definite");
    llt.solve_in_place(rhs.as_mut());
    rhs
}

fn banded(inst: &Instance) -> condense::Run {
    condense::eliminate(inst.vars.clone(), &inst.adj, &inst.diag, &inst.c).expect("P_RR is positive definite")
}

/// Largest difference between the hand-written solution and faer's, relative to the largest entry.
fn difference(run: &condense::Run, y: &Mat<f64>) -> f64 {
    let w = run.neighbours.len() + 1;
    let scale = run.y.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    let mut worst = 0.0f64;
    for r in 0..run.vars.len() {
        for col in 0..w {
            worst = worst.max((run.y[r * w + col] - y[(r, col)]).abs() / scale);
        }
    }
    worst
}

fn bench(c: &mut Criterion) {
    for len in [20usize, 80, 200] {
        let inst = instance(len);
        let run = banded(&inst);
        let (ds, dd) = (
            difference(&run, &faer_sparse(&inst)),
            difference(&run, &faer_dense(&inst)),
        );
        assert!(
            ds < 1e-9 && dd < 1e-9,
            "len {len}: faer differs (sparse {ds:e}, dense {dd:e})"
        );
        eprintln!("len = {len}: faer sparse and dense agree with the banded solve ({ds:.1e}, {dd:.1e} relative)");
        let mut g = c.benchmark_group("condense");
        g.bench_with_input(BenchmarkId::new("banded", len), &inst, |b, i| {
            b.iter(|| black_box(banded(black_box(i))))
        });
        g.bench_with_input(BenchmarkId::new("faer_sparse", len), &inst, |b, i| {
            b.iter(|| black_box(faer_sparse(black_box(i))))
        });
        g.bench_with_input(BenchmarkId::new("faer_dense", len), &inst, |b, i| {
            b.iter(|| black_box(faer_dense(black_box(i))))
        });
        g.finish();
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(Duration::from_secs(1)).measurement_time(Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
