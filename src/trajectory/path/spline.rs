//! The not-a-knot C2 cubic spline through joint vectors at given parameters.
//!
//! On knot interval `k`, `q(s) = c0 + c1 t + c2 t^2 + c3 t^3` with `t = s - s_k`. Not-a-knot end
//! conditions (the third derivative is continuous at the second and the last-but-one knot) keep the
//! spline's fourth-order accuracy up to the ends without inventing end slopes or curvatures (a
//! natural spline forces `q'' = 0` at the ends, which bends the path away from the Cartesian path
//! there). With two knots the spline is the straight line, with three the parabola.

// The loops run over the joint index `j` of several arrays at once; indexing reads clearer here.
#![allow(clippy::needless_range_loop)]

use crate::robot::Joints;

/// Cubic coefficients of one knot interval, per joint: `[c0, c1, c2, c3]`.
pub(crate) type Piece = [[f64; 4]; 6];

/// Fits the not-a-knot spline through `(s[k], q[k])`. `s` strictly increasing, `s.len() == q.len() >= 2`.
/// Returns one [`Piece`] per knot interval.
///
/// # Complexity
/// `O(n)`: one tridiagonal solve shared by the six joints.
pub(crate) fn fit(s: &[f64], q: &[Joints]) -> Vec<Piece> {
    let n = s.len();
    debug_assert!(n >= 2 && q.len() == n);
    let h: Vec<f64> = s.windows(2).map(|w| w[1] - w[0]).collect();
    let slope = |k: usize, j: usize| (q[k + 1][j] - q[k][j]) / h[k];
    // Second derivatives at the knots.
    let mut m = vec![[0.0; 6]; n];
    if n == 3 {
        // One parabola through three points: q'' = 2 * second divided difference, the same at every knot.
        for j in 0..6 {
            let c = 2.0 * (slope(1, j) - slope(0, j)) / (h[0] + h[1]);
            for mk in m.iter_mut() {
                mk[j] = c;
            }
        }
    } else if n >= 4 {
        // Unknowns m[1..n-1]; rows k = 1..n-2 of h[k-1] m[k-1] + 2 (h[k-1] + h[k]) m[k] + h[k] m[k+1] = rhs,
        // with m[0] and m[n-1] eliminated through the not-a-knot conditions.
        let r = n - 2; // >= 2, so the two eliminations below land on different rows
        let (mut sub, mut diag, mut sup) = (vec![0.0; r], vec![0.0; r], vec![0.0; r]);
        let mut rhs = vec![[0.0; 6]; r];
        for k in 1..n - 1 {
            let i = k - 1;
            sub[i] = h[k - 1];
            diag[i] = 2.0 * (h[k - 1] + h[k]);
            sup[i] = h[k];
            for j in 0..6 {
                rhs[i][j] = 6.0 * (slope(k, j) - slope(k - 1, j));
            }
        }
        // m0 = m1 (1 + h0/h1) - m2 h0/h1 ; m[n-1] = m[n-2] (1 + h[n-2]/h[n-3]) - m[n-3] h[n-2]/h[n-3].
        let (h0, h1) = (h[0], h[1]);
        diag[0] += h0 * (1.0 + h0 / h1);
        sup[0] -= h0 * h0 / h1;
        let (ha, hb) = (h[n - 3], h[n - 2]);
        diag[r - 1] += hb * (1.0 + hb / ha);
        sub[r - 1] -= hb * hb / ha;
        // Thomas algorithm.
        for i in 1..r {
            let w = sub[i] / diag[i - 1];
            diag[i] -= w * sup[i - 1];
            let prev = rhs[i - 1];
            for j in 0..6 {
                rhs[i][j] -= w * prev[j];
            }
        }
        let mut x = vec![[0.0; 6]; r];
        for j in 0..6 {
            x[r - 1][j] = rhs[r - 1][j] / diag[r - 1];
        }
        for i in (0..r - 1).rev() {
            for j in 0..6 {
                x[i][j] = (rhs[i][j] - sup[i] * x[i + 1][j]) / diag[i];
            }
        }
        m[1..n - 1].copy_from_slice(&x);
        for j in 0..6 {
            m[0][j] = m[1][j] * (1.0 + h0 / h1) - m[2][j] * h0 / h1;
            m[n - 1][j] = m[n - 2][j] * (1.0 + hb / ha) - m[n - 3][j] * hb / ha;
        }
    }
    (0..n - 1)
        .map(|k| {
            let mut p = [[0.0; 4]; 6];
            for j in 0..6 {
                let hk = h[k];
                p[j] = [
                    q[k][j],
                    slope(k, j) - hk * (2.0 * m[k][j] + m[k + 1][j]) / 6.0,
                    m[k][j] / 2.0,
                    (m[k + 1][j] - m[k][j]) / (6.0 * hk),
                ];
            }
            p
        })
        .collect()
}

/// `(q, q', q'', q''')` of joint polynomial `c` at offset `t` from its knot.
#[inline]
pub(crate) fn eval_poly(c: &[f64; 4], t: f64) -> [f64; 4] {
    [
        c[0] + t * (c[1] + t * (c[2] + t * c[3])),
        c[1] + t * (2.0 * c[2] + 3.0 * t * c[3]),
        2.0 * c[2] + 6.0 * t * c[3],
        6.0 * c[3],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A cubic is reproduced exactly by the not-a-knot spline (any knot spacing), and the fit
    /// interpolates and is C2 at every knot.
    #[test]
    fn reproduces_cubics_and_is_c2() {
        let s = [0.0, 0.3, 0.35, 1.0, 1.7, 2.0];
        let f = |x: f64, j: usize| 0.2 * j as f64 + x - 0.7 * x * x + (0.3 - 0.1 * j as f64) * x * x * x;
        let q: Vec<Joints> = s.iter().map(|&x| std::array::from_fn(|j| f(x, j))).collect();
        let pieces = fit(&s, &q);
        for (k, p) in pieces.iter().enumerate() {
            for j in 0..6 {
                for w in [0.0, 0.25, 0.5, 1.0] {
                    let t = w * (s[k + 1] - s[k]);
                    assert!((eval_poly(&p[j], t)[0] - f(s[k] + t, j)).abs() < 1e-12);
                }
            }
        }
        let q: Vec<Joints> = s
            .iter()
            .map(|&x| std::array::from_fn(|j| (x * (1.0 + j as f64)).sin()))
            .collect();
        let pieces = fit(&s, &q);
        for k in 0..pieces.len() - 1 {
            let h = s[k + 1] - s[k];
            for j in 0..6 {
                let a = eval_poly(&pieces[k][j], h);
                let b = eval_poly(&pieces[k + 1][j], 0.0);
                for d in 0..3 {
                    assert!((a[d] - b[d]).abs() < 1e-9, "knot {k} joint {j} derivative {d}");
                }
                assert!((a[0] - q[k + 1][j]).abs() < 1e-12);
            }
        }
    }

    /// Two knots: the line; three knots: the parabola through them.
    #[test]
    fn short_fits() {
        let q2 = vec![[0.0; 6], [1.0; 6]];
        let p = fit(&[0.0, 2.0], &q2);
        assert_eq!(p.len(), 1);
        assert!((p[0][3][1] - 0.5).abs() < 1e-15 && p[0][3][2] == 0.0 && p[0][3][3] == 0.0);
        let q3 = vec![[0.0; 6], [1.0; 6], [4.0; 6]];
        let p = fit(&[0.0, 1.0, 2.0], &q3); // q = s^2
        assert!((p[1][0][0] - 1.0).abs() < 1e-15 && (p[1][0][1] - 2.0).abs() < 1e-12 && p[1][0][3].abs() < 1e-12);
    }
}
