//! Convex polygons in the `(x, u)` plane for the jerk stage's controllable sets.
//!
//! A polygon is its vertices in counter-clockwise order; it is cut by half-planes `n . z <= c`
//! (Sutherland-Hodgman against one convex clipper edge at a time) and turned back into half-planes
//! (its edges) for the next stage. Simplification removes vertices, which only shrinks a convex
//! polygon: the controllable sets stay inner approximations, so every state they hold is still
//! controllable.

/// A point or direction `(x, u)`.
pub(crate) type P2 = [f64; 2];

/// A half-plane `n . z <= c`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Half {
    pub n: P2,
    pub c: f64,
}

impl Half {
    #[inline]
    pub fn excess(&self, z: P2) -> f64 {
        self.n[0] * z[0] + self.n[1] * z[1] - self.c
    }
}

/// A convex polygon, vertices counter-clockwise (possibly degenerate: fewer than three vertices).
#[derive(Debug, Clone, Default)]
pub(crate) struct Polygon {
    pub v: Vec<P2>,
    scratch: Vec<P2>,
}

impl Polygon {
    /// The axis-aligned box `[x0, x1] x [u0, u1]`.
    pub fn rect(x0: f64, x1: f64, u0: f64, u1: f64) -> Polygon {
        Polygon {
            v: vec![[x0, u0], [x1, u0], [x1, u1], [x0, u1]],
            scratch: Vec::with_capacity(32),
        }
    }

    /// The polygon with these vertices (counter-clockwise, convex).
    pub fn from_vertices(v: Vec<P2>) -> Polygon {
        Polygon {
            v,
            scratch: Vec::with_capacity(32),
        }
    }

    /// Keeps the part with `h.n . z <= h.c`, up to `1e-12` of the polygon's `scale` (a length per
    /// coordinate): a vertex that far outside stays, so that rounding does not empty a thin set.
    pub fn clip(&mut self, h: &Half, scale: [f64; 2]) {
        let m = self.v.len();
        if m == 0 {
            return;
        }
        let eps = 1e-12 * (h.n[0].abs() * scale[0] + h.n[1].abs() * scale[1]);
        let excess = |z: P2| {
            let e = h.excess(z);
            if e.abs() <= eps {
                0.0
            } else {
                e
            }
        };
        if self.v.iter().all(|&z| excess(z) <= 0.0) {
            return;
        }
        self.scratch.clear();
        for k in 0..m {
            let (a, b) = (self.v[k], self.v[(k + 1) % m]);
            let (ea, eb) = (excess(a), excess(b));
            if ea <= 0.0 {
                self.scratch.push(a);
            }
            if (ea < 0.0 && eb > 0.0) || (ea > 0.0 && eb < 0.0) {
                let t = ea / (ea - eb);
                self.scratch.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
            }
        }
        std::mem::swap(&mut self.v, &mut self.scratch);
    }

    /// Removes vertices that (nearly) repeat their predecessor or sit on the line through their
    /// neighbours, then, while there are more than `max_vertices`, the vertex whose removal loses
    /// the least area. `scale` is a length on the polygon's scale, for the tolerances.
    pub fn simplify(&mut self, max_vertices: usize, scale: [f64; 2]) {
        let area_tol = 1e-12 * scale[0] * scale[1];
        let tri = |a: P2, b: P2, c: P2| ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2.0;
        loop {
            let m = self.v.len();
            if m <= 3 {
                return;
            }
            let (mut best, mut k_best) = (f64::INFINITY, 0);
            for k in 0..m {
                let area = tri(self.v[(k + m - 1) % m], self.v[k], self.v[(k + 1) % m]);
                if area < best {
                    best = area;
                    k_best = k;
                }
            }
            if best <= area_tol || m > max_vertices {
                self.v.remove(k_best);
            } else {
                return;
            }
        }
    }

    /// The polygon as half-planes: its edges; for a segment the line both ways and the two end
    /// caps; for a point, a box of zero size; nothing for an empty polygon. Vertices closer than
    /// `1e-12` of `scale` count as one, and every half-plane is normalised so that
    /// `|n_x| scale_x + |n_u| scale_u = 1` (its `excess` is then a distance in units of the scale).
    pub fn halfplanes(&self, out: &mut Vec<Half>, scale: [f64; 2]) {
        out.clear();
        let close = |a: P2, b: P2| (a[0] - b[0]).abs() <= 1e-12 * scale[0] && (a[1] - b[1]).abs() <= 1e-12 * scale[1];
        let mut v: Vec<P2> = Vec::with_capacity(self.v.len());
        for &z in &self.v {
            match v.last() {
                Some(&p) if close(p, z) => {}
                _ => v.push(z),
            }
        }
        while v.len() > 1 && close(v[0], v[v.len() - 1]) {
            v.pop();
        }
        let push = |out: &mut Vec<Half>, n: P2, p: P2| {
            let size = n[0].abs() * scale[0] + n[1].abs() * scale[1];
            let n = [n[0] / size, n[1] / size];
            out.push(Half {
                n,
                c: n[0] * p[0] + n[1] * p[1],
            });
        };
        match v.len() {
            0 => {}
            1 => {
                let p = v[0];
                for n in [[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]] {
                    push(out, n, p);
                }
            }
            2 => {
                let (a, b) = (v[0], v[1]);
                let d = [b[0] - a[0], b[1] - a[1]];
                push(out, [d[1], -d[0]], a);
                push(out, [-d[1], d[0]], a);
                push(out, d, b);
                push(out, [-d[0], -d[1]], a);
            }
            m => {
                for k in 0..m {
                    let (a, b) = (v[k], v[(k + 1) % m]);
                    push(out, [b[1] - a[1], -(b[0] - a[0])], a);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clip_box_by_diagonal_and_back_to_halfplanes() {
        let mut p = Polygon::rect(0.0, 1.0, 0.0, 1.0);
        p.clip(&Half { n: [1.0, 1.0], c: 1.0 }, [1.0, 1.0]); // x + u <= 1: the lower-left triangle
        assert_eq!(p.v.len(), 3);
        let mut hs = Vec::new();
        p.halfplanes(&mut hs, [1.0, 1.0]);
        for z in [[0.1, 0.1], [0.5, 0.49], [0.0, 0.0]] {
            assert!(hs.iter().all(|h| h.excess(z) <= 1e-15), "{z:?} inside");
        }
        for z in [[0.6, 0.6], [-0.1, 0.5], [0.5, -0.1]] {
            assert!(hs.iter().any(|h| h.excess(z) > 0.0), "{z:?} outside");
        }
    }

    #[test]
    fn simplify_only_shrinks() {
        // A fine polygon approximating a disc; simplified to 8 vertices it stays inside.
        let v: Vec<P2> = (0..64)
            .map(|k| {
                let a = k as f64 * std::f64::consts::TAU / 64.0;
                [a.cos(), a.sin()]
            })
            .collect();
        let mut p = Polygon::from_vertices(v.clone());
        p.simplify(8, [1.0, 1.0]);
        assert_eq!(p.v.len(), 8);
        let mut hs = Vec::new();
        p.halfplanes(&mut hs, [1.0, 1.0]);
        assert!(p.v.iter().all(|z| v.contains(z)));
        assert!(hs.iter().all(|h| h.excess([0.0, 0.0]) < 0.0));
    }
}
