//! Exact elimination of the variables no constraint touches (condensing).
//!
//! In a working-set relaxation ([`super::solve_window`]) most tracking samples far from the
//! reconfiguration carry no constraint at all: only the objective's banded jerk and deviation
//! terms. Such a variable can be minimised out in closed form. With `R` a run of consecutive
//! unconstrained position variables of one joint and `N` the variables `P` couples to it (at most 3
//! on each side), minimising `1/2 x'Px + c'x` over `x_R` gives
//! `x_R = -P_RR^-1 (P_RN x_N + c_R)` and leaves on `N` the Schur complement
//! `P_NN - P_NR P_RR^-1 P_RN` and `c_N - P_NR P_RR^-1 c_R` (plus a constant). `P` is block diagonal
//! per joint and banded, so `P_RR` is a banded SPD matrix (bandwidth 3, factored in `O(|R|)`) and
//! the update touches one small dense block per run. The reduced program has the same optimum on
//! the kept variables, and the eliminated ones are recovered exactly.
//!
//! This is the "condensing" of model-predictive control, applied only where it cannot change the
//! answer: to variables that appear in no row Clarabel is given.

// The banded factorisation indexes its band by offset, as the formulas are written.
#![allow(clippy::needless_range_loop)]

use clarabel::algebra::CscMatrix;

/// Bandwidth of `P` inside one joint's block of positions (third differences couple samples up to
/// three apart).
const BAND: usize = 3;

/// A program with some variables minimised out, and how to recover them.
#[derive(Debug, Clone)]
pub struct Condensed {
    /// Reduced upper-triangular `P` over the kept variables.
    pub p: CscMatrix<f64>,
    /// Reduced linear term.
    pub c: Vec<f64>,
    /// Constraint matrix restricted to the kept variables (its other columns were empty).
    pub a: CscMatrix<f64>,
    /// Original index of each kept variable.
    pub kept: Vec<usize>,
    /// The eliminated runs, for [`Condensed::expand`].
    runs: Vec<Run>,
    /// Number of variables of the original program.
    n: usize,
}

/// One eliminated run: its variables, its neighbours and the solved systems
/// `Y = P_RR^-1 [P_RN, c_R]`. Crate-visible, like [`eliminate`], for `benches/condense.rs`, which
/// compiles this file and measures the factorisation against faer's.
#[derive(Debug, Clone)]
pub(crate) struct Run {
    pub(crate) vars: std::ops::Range<usize>,
    pub(crate) neighbours: Vec<usize>,
    /// `|R| x (|N| + 1)`, row-major: the columns for `P_RN`, then the one for `c_R`.
    pub(crate) y: Vec<f64>,
}

impl Condensed {
    /// The full variable vector from a solution `xk` of the reduced program.
    pub fn expand(&self, xk: &[f64]) -> Vec<f64> {
        let mut x = vec![0.0; self.n];
        for (&j, &v) in self.kept.iter().zip(xk) {
            x[j] = v;
        }
        for run in &self.runs {
            let w = run.neighbours.len() + 1;
            for (r, var) in run.vars.clone().enumerate() {
                let row = &run.y[r * w..(r + 1) * w];
                let coupled: f64 = run.neighbours.iter().zip(row).map(|(&j, &y)| y * x[j]).sum();
                x[var] = -(coupled + row[w - 1]);
            }
        }
        x
    }
}

/// `1/2 x'Px + c'x` with `P` upper triangular.
pub fn objective(p: &CscMatrix<f64>, c: &[f64], x: &[f64]) -> f64 {
    let mut quad = 0.0;
    for j in 0..p.n {
        for k in p.colptr[j]..p.colptr[j + 1] {
            let (i, v) = (p.rowval[k], p.nzval[k]);
            quad += if i == j { 0.5 * v * x[i] * x[i] } else { v * x[i] * x[j] };
        }
    }
    quad + c.iter().zip(x).map(|(a, b)| a * b).sum::<f64>()
}

/// Minimises out every variable in `candidates` that no column of `a` uses, run by run, where a
/// run is a maximal set of consecutive candidate indices that `P` couples only within bandwidth
/// [`BAND`] (true of each joint's position block). Returns `None` when nothing can be eliminated.
///
/// # Complexity
/// `O(nnz(P) + nnz(A))` plus `O(|R| BAND^2)` per run.
pub fn condense(
    p: &CscMatrix<f64>,
    c: &[f64],
    a: &CscMatrix<f64>,
    candidates: &[std::ops::Range<usize>],
) -> Option<Condensed> {
    let n = p.n;
    let used: Vec<bool> = (0..n).map(|j| a.colptr[j + 1] > a.colptr[j]).collect();
    // Symmetric adjacency of P: for each variable, its (other, value) entries.
    let mut adj: Vec<Vec<(usize, f64)>> = vec![Vec::new(); n];
    let mut diag = vec![0.0; n];
    for j in 0..n {
        for k in p.colptr[j]..p.colptr[j + 1] {
            let (i, v) = (p.rowval[k], p.nzval[k]);
            if i == j {
                diag[j] += v;
            } else {
                adj[i].push((j, v));
                adj[j].push((i, v));
            }
        }
    }
    let mut eliminated = vec![false; n];
    let mut runs = Vec::new();
    for block in candidates {
        let mut next = block.start;
        // A run must not be coupled to another eliminated run (each is minimised out against kept
        // neighbours only): it starts at least BAND past the previous eliminated run's end.
        let mut free_from = block.start;
        while next < block.end {
            if used[next] {
                next += 1;
                continue;
            }
            let mut end = next;
            while end < block.end && !used[end] {
                end += 1;
            }
            let start = next.max(free_from);
            if start >= end {
                next = end;
                continue;
            }
            // Only a run P couples within the band can use the banded factorisation.
            let banded = (start..end).all(|i| {
                adj[i]
                    .iter()
                    .all(|&(j, _)| !(start..end).contains(&j) || i.abs_diff(j) <= BAND)
            });
            let positive = (start..end).all(|i| diag[i] > 0.0);
            if banded && positive {
                if let Some(run) = eliminate(start..end, &adj, &diag, c) {
                    for e in &mut eliminated[start..end] {
                        *e = true;
                    }
                    runs.push(run);
                    free_from = end + BAND;
                }
            }
            next = end;
        }
    }
    if runs.is_empty() {
        return None;
    }
    // Reduced P: entries among kept variables, plus each run's dense Schur update.
    let kept: Vec<usize> = (0..n).filter(|&j| !eliminated[j]).collect();
    let mut index = vec![usize::MAX; n];
    for (k, &j) in kept.iter().enumerate() {
        index[j] = k;
    }
    let mut triplets: Vec<(usize, usize, f64)> = Vec::with_capacity(p.nzval.len());
    for j in 0..n {
        for k in p.colptr[j]..p.colptr[j + 1] {
            let i = p.rowval[k];
            if !eliminated[i] && !eliminated[j] {
                triplets.push((index[i], index[j], p.nzval[k]));
            }
        }
    }
    let mut ck: Vec<f64> = kept.iter().map(|&j| c[j]).collect();
    for run in &runs {
        let w = run.neighbours.len() + 1;
        // B = P_RN (|R| x |N|), from the adjacency.
        let len = run.vars.len();
        let mut b = vec![0.0; len * (w - 1)];
        for (r, var) in run.vars.clone().enumerate() {
            for &(j, v) in &adj[var] {
                if let Some(col) = run.neighbours.iter().position(|&m| m == j) {
                    b[r * (w - 1) + col] += v;
                }
            }
        }
        for (u, &nu) in run.neighbours.iter().enumerate() {
            for (v, &nv) in run.neighbours.iter().enumerate() {
                if index[nu] > index[nv] {
                    continue;
                }
                // (B' Y)_{uv} = sum_r B[r][u] Y[r][v]
                let s: f64 = (0..len).map(|r| b[r * (w - 1) + u] * run.y[r * w + v]).sum();
                triplets.push((index[nu], index[nv], -s));
            }
            let s: f64 = (0..len).map(|r| b[r * (w - 1) + u] * run.y[r * w + w - 1]).sum();
            ck[index[nu]] -= s;
        }
    }
    let pk = csc_upper(kept.len(), triplets);
    // A restricted to kept columns (the eliminated ones are empty).
    let mut colptr = vec![0usize];
    let mut rowval = Vec::with_capacity(a.rowval.len());
    let mut nzval = Vec::with_capacity(a.nzval.len());
    for &j in &kept {
        rowval.extend_from_slice(&a.rowval[a.colptr[j]..a.colptr[j + 1]]);
        nzval.extend_from_slice(&a.nzval[a.colptr[j]..a.colptr[j + 1]]);
        colptr.push(rowval.len());
    }
    let ak = CscMatrix::new(a.m, kept.len(), colptr, rowval, nzval);
    Some(Condensed {
        p: pk,
        c: ck,
        a: ak,
        kept,
        runs,
        n,
    })
}

/// Factors the run's banded `P_RR` (Cholesky, bandwidth [`BAND`]) and solves it for `[P_RN, c_R]`.
/// `None` if it is not positive definite to working precision.
pub(crate) fn eliminate(
    vars: std::ops::Range<usize>,
    adj: &[Vec<(usize, f64)>],
    diag: &[f64],
    c: &[f64],
) -> Option<Run> {
    let len = vars.len();
    // Banded lower factor: l[i][d] = L[i][i - d], d = 0..=BAND.
    let mut m = vec![[0.0f64; BAND + 1]; len];
    let mut neighbours: Vec<usize> = Vec::new();
    for (r, var) in vars.clone().enumerate() {
        m[r][0] = diag[var];
        for &(j, v) in &adj[var] {
            if vars.contains(&j) {
                if j < var {
                    m[r][var - j] += v;
                }
            } else if !neighbours.contains(&j) {
                neighbours.push(j);
            }
        }
    }
    neighbours.sort_unstable();
    // In-place banded Cholesky.
    for i in 0..len {
        for d in (1..=BAND.min(i)).rev() {
            let k = i - d;
            let mut sum = m[i][d];
            for e in 1..=BAND {
                if d + e <= BAND && e <= k {
                    sum -= m[i][d + e] * m[k][e];
                }
            }
            m[i][d] = sum / m[k][0];
        }
        let mut sum = m[i][0];
        for d in 1..=BAND.min(i) {
            sum -= m[i][d] * m[i][d];
        }
        if !(sum > 0.0 && sum.is_finite()) {
            return None;
        }
        m[i][0] = sum.sqrt();
    }
    // Right-hand sides [P_RN, c_R], row-major, then L L' y = rhs.
    let w = neighbours.len() + 1;
    let mut y = vec![0.0; len * w];
    for (r, var) in vars.clone().enumerate() {
        for &(j, v) in &adj[var] {
            if let Some(col) = neighbours.iter().position(|&m| m == j) {
                y[r * w + col] += v;
            }
        }
        y[r * w + w - 1] = c[var];
    }
    for col in 0..w {
        for i in 0..len {
            let mut sum = y[i * w + col];
            for d in 1..=BAND.min(i) {
                sum -= m[i][d] * y[(i - d) * w + col];
            }
            y[i * w + col] = sum / m[i][0];
        }
        for i in (0..len).rev() {
            let mut sum = y[i * w + col];
            for d in 1..=BAND.min(len - 1 - i) {
                sum -= m[i + d][d] * y[(i + d) * w + col];
            }
            y[i * w + col] = sum / m[i][0];
        }
    }
    Some(Run { vars, neighbours, y })
}

/// Upper-triangular CSC from `(row, col, value)` triplets with `row <= col`, duplicates summed.
fn csc_upper(n: usize, mut t: Vec<(usize, usize, f64)>) -> CscMatrix<f64> {
    t.sort_unstable_by_key(|&(r, c, _)| (c, r));
    let mut colptr = vec![0usize; n + 1];
    let mut rowval = Vec::with_capacity(t.len());
    let mut nzval: Vec<f64> = Vec::with_capacity(t.len());
    let mut last = (usize::MAX, usize::MAX);
    for (r, c, v) in t {
        if (r, c) == last {
            *nzval.last_mut().expect("a previous entry") += v;
        } else {
            rowval.push(r);
            nzval.push(v);
            colptr[c + 1] = rowval.len();
            last = (r, c);
        }
    }
    for j in 0..n {
        colptr[j + 1] = colptr[j + 1].max(colptr[j]);
    }
    CscMatrix::new(n, n, colptr, rowval, nzval)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A random banded SPD `P` with two blocks, a few used columns: the reduced program's minimiser,
    /// expanded, equals the full minimiser (both by dense solves), and objectives agree.
    #[test]
    fn condensed_minimiser_is_the_full_minimiser() {
        let n = 30;
        let mut state = 0x1234_5678_9abc_def1u64;
        let mut rnd = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        // Two joint blocks of 15 with a third-difference-like band, diagonally dominant.
        let mut dense = vec![vec![0.0; n]; n];
        for blk in [0..15, 15..30] {
            for i in blk.clone() {
                dense[i][i] = 8.0 + rnd();
                for d in 1..=BAND {
                    if i + d < blk.end {
                        let v = rnd();
                        dense[i][i + d] = v;
                        dense[i + d][i] = v;
                    }
                }
            }
        }
        let mut triplets = Vec::new();
        for j in 0..n {
            for i in 0..=j {
                if dense[i][j] != 0.0 {
                    triplets.push((i, j, dense[i][j]));
                }
            }
        }
        let p = csc_upper(n, triplets);
        let c: Vec<f64> = (0..n).map(|_| rnd()).collect();
        // A uses columns 6, 7, 20 only.
        let a = CscMatrix::new(
            1,
            n,
            (0..=n).map(|j| [6, 7, 20].iter().filter(|&&u| u < j).count()).collect(),
            vec![0, 0, 0],
            vec![1.0, 1.0, 1.0],
        );
        let cond = condense(&p, &c, &a, &[0..15, 15..30]).unwrap();
        // The runs 0..6 and 15..20 go; 8..15 and 23..30 start BAND past them (so that no two
        // eliminated runs are coupled), which keeps 8 and 21, 22.
        assert_eq!(cond.kept, vec![6, 7, 8, 20, 21, 22]);
        // Unconstrained minimisers: dense solve of P x = -c, and of the reduced P_k x_k = -c_k.
        let full = nalgebra::DMatrix::from_fn(n, n, |i, j| dense[i][j]);
        let x = full
            .clone()
            .cholesky()
            .unwrap()
            .solve(&nalgebra::DVector::from_iterator(n, c.iter().map(|v| -v)));
        let k = cond.kept.len();
        let mut pk = nalgebra::DMatrix::zeros(k, k);
        for j in 0..k {
            for q in cond.p.colptr[j]..cond.p.colptr[j + 1] {
                let i = cond.p.rowval[q];
                pk[(i, j)] = cond.p.nzval[q];
                pk[(j, i)] = cond.p.nzval[q];
            }
        }
        let xk = pk
            .cholesky()
            .unwrap()
            .solve(&nalgebra::DVector::from_iterator(k, cond.c.iter().map(|v| -v)));
        let back = cond.expand(xk.as_slice());
        for j in 0..n {
            assert!((back[j] - x[j]).abs() < 1e-12, "x[{j}]: {} vs {}", back[j], x[j]);
        }
        let (f1, f2) = (objective(&p, &c, x.as_slice()), objective(&p, &c, &back));
        assert!((f1 - f2).abs() < 1e-12);
    }
}
