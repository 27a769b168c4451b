//! A mesh's convex hull as the broad phase's bounding volume: a support function for parry3d's
//! GJK that climbs the hull's edges instead of scanning every vertex.
//!
//! For a linear function over a convex polytope, a vertex no neighbour of which is higher is a
//! highest vertex (the simplex method's optimality rule), so the climb from any start ends at the
//! support point. The hull is parry3d's (triangulated; the climb follows its triangles' edges);
//! it is used with climbing only after two checks at build time: every hull vertex lies on the
//! inner side of every triangle's plane (convex to `1e-9` of its size), and the climb agrees with
//! the full scan in a spread of directions; a distance proven on a climbing hull is counted only
//! beyond a small allowance ([`Hull::pad`]).
//! Otherwise (and for hulls of at most [`SCAN_BELOW`] vertices, where the scan is as fast) the
//! support function scans every vertex, exactly. GJK's bounds on the hull are then bounds on the
//! mesh inside it.

use parry3d_f64::math::Vector;
use parry3d_f64::shape::SupportMap;

/// Hulls with at most this many vertices are scanned.
const SCAN_BELOW: usize = 32;

/// A climbing hull's allowance, relative to its size: GJK on it proves a distance above `t` only
/// when it proves one above `t` plus this much (a climb on a hull convex to 1e-9 of its size can
/// stop short of the support point by no more than rounding of that order; the allowance is a
/// hundred times more).
const PAD: f64 = 1e-7;

/// The convex hull of a mesh's vertices, in the mesh's frame.
#[derive(Debug, Clone)]
pub(super) struct Hull {
    points: Vec<Vector>,
    /// The neighbours of vertex `i` are `adjacent[first[i]..first[i + 1]]`.
    first: Vec<u32>,
    adjacent: Vec<u32>,
    /// Where a climb starts, per cell of a cube map of directions ([`cell`]): the support
    /// vertex of the cell's central direction.
    seeds: Vec<u32>,
    climb: bool,
    /// [`PAD`] times the hull's size (metres).
    pad: f64,
}

impl Hull {
    /// The hull of `vertices` (metres, in the mesh's frame), or `None` when parry3d cannot build
    /// one (fewer than four points not on one plane).
    pub(super) fn new(vertices: &[Vector]) -> Option<Hull> {
        let (points, triangles) = parry3d_f64::transformation::try_convex_hull(vertices).ok()?;
        let n = points.len();
        if n < 4 || triangles.is_empty() {
            return None;
        }
        // the triangulated hull's edges, each once per direction
        let mut pairs: Vec<(u32, u32)> = triangles
            .iter()
            .flat_map(|t| [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])])
            .flat_map(|(a, b)| [(a, b), (b, a)])
            .collect();
        pairs.sort_unstable();
        pairs.dedup();
        let mut first = vec![0u32; n + 1];
        for &(a, _) in &pairs {
            first[a as usize + 1] += 1;
        }
        for i in 0..n {
            first[i + 1] += first[i];
        }
        let adjacent = pairs.iter().map(|&(_, b)| b).collect();
        let seeds = (0..6 * CELLS * CELLS)
            .map(|k| scan(&points, cell_centre(k)) as u32)
            .collect();
        let size = points.iter().map(|p| p.abs().max_element()).fold(0.0, f64::max);
        let mut hull = Hull {
            points,
            first,
            adjacent,
            seeds,
            climb: false,
            pad: PAD * size.max(1e-3),
        };
        hull.climb = n > SCAN_BELOW && hull.is_convex(&triangles) && hull.climb_agrees();
        Some(hull)
    }

    /// What GJK on this hull must add to a distance it proves: the climb's allowance, 0 for a
    /// scanned hull (metres).
    pub(super) fn pad(&self) -> f64 {
        if self.climb {
            self.pad
        } else {
            0.0
        }
    }

    /// Bytes held: vertices, adjacency, seeds.
    pub(super) fn bytes(&self) -> usize {
        self.points.len() * std::mem::size_of::<Vector>()
            + (self.first.len() + self.adjacent.len() + self.seeds.len()) * 4
    }

    /// Every vertex on the inner side of every hull triangle's plane, to `1e-9` of the hull's size.
    fn is_convex(&self, triangles: &[[u32; 3]]) -> bool {
        let centre = self.points.iter().fold(Vector::ZERO, |a, p| a + *p) / self.points.len() as f64;
        let tol = self.pad / PAD * 1e-9;
        triangles.iter().all(|t| {
            let [a, b, c] = t.map(|i| self.points[i as usize]);
            let Some(mut normal) = (b - a).cross(c - a).try_normalize() else {
                return true; // a sliver: its edges still join its vertices
            };
            if (centre - a).dot(normal) > 0.0 {
                normal = -normal;
            }
            self.points.iter().all(|p| (*p - a).dot(normal) <= tol)
        })
    }

    /// The climb and the scan find the same support value in a spread of directions.
    fn climb_agrees(&self) -> bool {
        directions(2000).iter().all(|&d| {
            let (c, s) = (self.climb_from_seeds(d), scan(&self.points, d));
            self.points[c].dot(d) >= self.points[s].dot(d)
        })
    }

    fn climb_from_seeds(&self, dir: Vector) -> usize {
        let mut best = self.seeds[cell(dir)] as usize;
        let mut best_dot = self.points[best].dot(dir);
        loop {
            let mut moved = false;
            for &j in &self.adjacent[self.first[best] as usize..self.first[best + 1] as usize] {
                let d = self.points[j as usize].dot(dir);
                if d > best_dot {
                    best = j as usize;
                    best_dot = d;
                    moved = true;
                }
            }
            if !moved {
                return best;
            }
        }
    }
}

impl SupportMap for Hull {
    fn local_support_point(&self, dir: Vector) -> Vector {
        if self.climb {
            self.points[self.climb_from_seeds(dir)]
        } else {
            self.points[scan(&self.points, dir)]
        }
    }
}

/// Cells per side of each face of the seeds' cube map.
const CELLS: usize = 4;

/// The cube-map cell of a direction: the face of its largest component, then a `CELLS x CELLS`
/// grid over the other two divided by it.
fn cell(d: Vector) -> usize {
    let a = d.abs();
    let (face, u, v, m) = if a.x >= a.y && a.x >= a.z {
        (usize::from(d.x < 0.0), d.y, d.z, a.x)
    } else if a.y >= a.z {
        (2 + usize::from(d.y < 0.0), d.z, d.x, a.y)
    } else {
        (4 + usize::from(d.z < 0.0), d.x, d.y, a.z)
    };
    if m <= 0.0 || !m.is_finite() {
        return 0;
    }
    let grid = |x: f64| (((x / m + 1.0) * 0.5 * CELLS as f64) as usize).min(CELLS - 1);
    (face * CELLS + grid(u)) * CELLS + grid(v)
}

/// The central direction of cube-map cell `k` (inverse of [`cell`]).
fn cell_centre(k: usize) -> Vector {
    let (face, i, j) = (k / (CELLS * CELLS), (k / CELLS) % CELLS, k % CELLS);
    let at = |i: usize| (i as f64 + 0.5) / CELLS as f64 * 2.0 - 1.0;
    let (u, v) = (at(i), at(j));
    let s = if face % 2 == 0 { 1.0 } else { -1.0 };
    match face / 2 {
        0 => Vector::new(s, u, v),
        1 => Vector::new(v, s, u),
        _ => Vector::new(u, v, s),
    }
}

/// The index of the point farthest along `dir` (the first of equals).
fn scan(points: &[Vector], dir: Vector) -> usize {
    let mut best = 0;
    let mut best_dot = points[0].dot(dir);
    for (i, p) in points.iter().enumerate().skip(1) {
        let d = p.dot(dir);
        if d > best_dot {
            best = i;
            best_dot = d;
        }
    }
    best
}

/// `n` unit directions spread over the sphere (a Fibonacci lattice).
fn directions(n: usize) -> Vec<Vector> {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..n)
        .map(|i| {
            let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
            let r = (1.0 - z * z).sqrt();
            let a = golden * i as f64;
            Vector::new(r * a.cos(), r * a.sin(), z)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sphere_points(n: usize, r: f64) -> Vec<Vector> {
        directions(n)
            .into_iter()
            .map(|d| d * r + Vector::new(0.3, -0.1, 0.2))
            .collect()
    }

    #[test]
    fn the_climb_is_the_scan_on_a_round_hull() {
        let pts = sphere_points(400, 0.25);
        let h = Hull::new(&pts).unwrap();
        assert!(h.climb, "a hull of 400 points on a sphere climbs");
        // directions the build did not check
        let mut state = 0x2545_f491_4f6c_dd1du64;
        for _ in 0..20_000 {
            let mut u = || {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
            };
            let d = Vector::new(u(), u(), u());
            let climbed = h.local_support_point(d).dot(d);
            let scanned = pts.iter().map(|p| p.dot(d)).fold(f64::NEG_INFINITY, f64::max);
            assert_eq!(climbed, scanned, "direction {d:?}");
        }
    }

    #[test]
    fn every_cell_centre_falls_in_its_cell() {
        for k in 0..6 * CELLS * CELLS {
            assert_eq!(cell(cell_centre(k)), k);
        }
    }

    #[test]
    fn small_hulls_scan() {
        let cube: Vec<Vector> = (0..8)
            .map(|i| Vector::new((i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64))
            .collect();
        let h = Hull::new(&cube).unwrap();
        assert!(!h.climb);
        assert_eq!(
            h.local_support_point(Vector::new(1.0, 1.0, 1.0)),
            Vector::new(1.0, 1.0, 1.0)
        );
    }
}
