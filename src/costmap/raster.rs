//! The plane view of a world's collision geometry: each part's triangles in the world
//! frame (made once per world value and part, on demand), rasterized top-down onto a
//! grid's lattice — the highest point above each lattice point, or the cells a part's
//! outline covers — and the erosion and dilation of cell masks by an object's footprint.

use std::sync::{Arc, OnceLock};

use super::grid::Grid;
use crate::physics::CollisionScene;
use crate::render::tessellate;
use crate::world::World;

/// A triangle in the world frame.
pub type Triangle = [[f64; 3]; 3];

/// The triangles of every collision part of one world value, tessellated on first use.
struct PartTriangles {
    parts: Vec<OnceLock<Arc<Vec<Triangle>>>>,
}

/// The world-frame triangles of collision part `p` of `world` (cylinders, spheres and
/// capsules tessellated with 32 segments, as the renderer draws them).
pub fn part_triangles(world: &World, p: usize) -> Arc<Vec<Triangle>> {
    let scene = CollisionScene::of(world);
    let cache = world.cached(|w| PartTriangles {
        parts: (0..CollisionScene::of(w).len())
            .map(|_| OnceLock::new())
            .collect(),
    });
    cache.parts[p]
        .get_or_init(|| {
            let mut out = Vec::new();
            for (shape, at) in &scene.parts[p].shapes {
                let (vs, ts) = tessellate(shape.0.as_ref());
                let world_vs: Vec<[f64; 3]> = vs
                    .iter()
                    .map(|v| {
                        let w = *at * *v;
                        [w.x as f64, w.y as f64, w.z as f64]
                    })
                    .collect();
                out.extend(ts.iter().map(|t| t.map(|k| world_vs[k as usize])));
            }
            Arc::new(out)
        })
        .clone()
}

/// Highest point of `parts` above each lattice point of `grid` (the cell corners,
/// `(nx+1) × (ny+1)`, row by row); `-inf` where nothing is above or below.
pub fn top_heights(world: &World, parts: &[usize], grid: &Grid) -> Vec<f64> {
    top_view(world, parts, grid).0
}

/// [`top_heights`] of what lies at or below `ceiling`: the highest point of `parts` under
/// it above each lattice point (a drawer's floor under its rim, a fridge's shelf under its
/// top).
pub fn top_heights_below(world: &World, parts: &[usize], grid: &Grid, ceiling: f64) -> Vec<f64> {
    top_view_below(world, parts, grid, ceiling).0
}

/// [`top_heights`] and, for each lattice point, which part is highest there (its index in
/// `parts` plus 1; 0 for none).
pub fn top_view(world: &World, parts: &[usize], grid: &Grid) -> (Vec<f64>, Vec<u32>) {
    top_view_below(world, parts, grid, f64::INFINITY)
}

fn top_view_below(
    world: &World,
    parts: &[usize],
    grid: &Grid,
    ceiling: f64,
) -> (Vec<f64>, Vec<u32>) {
    let (nx, ny) = (grid.nx() + 1, grid.ny() + 1);
    let mut h = vec![f64::NEG_INFINITY; nx * ny];
    let mut ids = vec![0u32; nx * ny];
    let r = grid.resolution();
    let (x0, y0) = grid.corner(0, 0);
    for (n, &p) in parts.iter().enumerate() {
        for t in part_triangles(world, p).iter() {
            let [a, b, c] = *t;
            let det = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
            // Faces seen edge-on from above add no height to any point inside them.
            if det.abs() < 1e-14 {
                continue;
            }
            let lo_x = a[0].min(b[0]).min(c[0]);
            let hi_x = a[0].max(b[0]).max(c[0]);
            let lo_y = a[1].min(b[1]).min(c[1]);
            let hi_y = a[1].max(b[1]).max(c[1]);
            let i0 = ((lo_x - x0) / r - 1e-9).ceil().max(0.0) as usize;
            let i1 = ((hi_x - x0) / r + 1e-9).floor().min(nx as f64 - 1.0);
            let j0 = ((lo_y - y0) / r - 1e-9).ceil().max(0.0) as usize;
            let j1 = ((hi_y - y0) / r + 1e-9).floor().min(ny as f64 - 1.0);
            if i1 < 0.0 || j1 < 0.0 {
                continue;
            }
            let eps = 1e-9;
            for j in j0..=j1 as usize {
                let y = y0 + j as f64 * r;
                for i in i0..=i1 as usize {
                    let x = x0 + i as f64 * r;
                    // Barycentric coordinates of (x, y).
                    let l1 = ((x - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (y - a[1])) / det;
                    let l2 = ((b[0] - a[0]) * (y - a[1]) - (x - a[0]) * (b[1] - a[1])) / det;
                    let l0 = 1.0 - l1 - l2;
                    if l0 < -eps || l1 < -eps || l2 < -eps {
                        continue;
                    }
                    let z = l0 * a[2] + l1 * b[2] + l2 * c[2];
                    let k = j * nx + i;
                    if z > h[k] && z <= ceiling {
                        h[k] = z;
                        ids[k] = n as u32 + 1;
                    }
                }
            }
        }
    }
    (h, ids)
}

/// Marks (sets to 1) the cells of `mask` that the outline of `parts` seen from above
/// covers, counting only triangles that reach into the height band `[z0, z1]`.
/// Conservative: a cell is marked when any triangle's projection touches it.
pub fn mark_covered(world: &World, parts: &[usize], z0: f64, z1: f64, mask: &mut Grid) {
    let r = mask.resolution();
    for &p in parts {
        for t in part_triangles(world, p).iter() {
            let zlo = t[0][2].min(t[1][2]).min(t[2][2]);
            let zhi = t[0][2].max(t[1][2]).max(t[2][2]);
            if zhi < z0 || zlo > z1 {
                continue;
            }
            let lo_x = t[0][0].min(t[1][0]).min(t[2][0]);
            let hi_x = t[0][0].max(t[1][0]).max(t[2][0]);
            let lo_y = t[0][1].min(t[1][1]).min(t[2][1]);
            let hi_y = t[0][1].max(t[1][1]).max(t[2][1]);
            for j in mask.j_range(lo_y, hi_y) {
                for i in mask.i_range(lo_x, hi_x) {
                    let (cx, cy) = mask.corner(i, j);
                    if triangle_touches_rect(t, cx, cy, cx + r, cy + r) {
                        mask.set(i, j, 1.0);
                    }
                }
            }
        }
    }
}

/// Does the projection of `t` on the plane touch the rectangle? (Separating axes: the
/// rectangle's two and the triangle's edge normals.)
fn triangle_touches_rect(t: &Triangle, x0: f64, y0: f64, x1: f64, y1: f64) -> bool {
    let corners = [(x0, y0), (x1, y0), (x0, y1), (x1, y1)];
    for e in 0..3 {
        let (a, b, c) = (t[e], t[(e + 1) % 3], t[(e + 2) % 3]);
        let n = (b[1] - a[1], a[0] - b[0]);
        if n.0.abs() + n.1.abs() < 1e-15 {
            continue;
        }
        let d = |x: f64, y: f64| n.0 * (x - a[0]) + n.1 * (y - a[1]);
        let side = d(c[0], c[1]);
        // The triangle lies on one side of the edge (or on it, when degenerate); the
        // rectangle is separated when it lies wholly, strictly on the other.
        let tol = 1e-12;
        if side >= 0.0 && corners.iter().all(|&(x, y)| d(x, y) < -tol) {
            return false;
        }
        if side <= 0.0 && corners.iter().all(|&(x, y)| d(x, y) > tol) {
            return false;
        }
    }
    true
}

/// The area an object takes on the plane around its origin, metres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Footprint {
    /// A circle of this radius (what an object turning about its origin sweeps).
    Disc(f64),
    /// `[x0, x1] × [y0, y1]` relative to the origin.
    Rect(f64, f64, f64, f64),
}

impl Footprint {
    /// Grown by `d` on every side.
    pub fn grown(self, d: f64) -> Footprint {
        match self {
            Footprint::Disc(r) => Footprint::Disc(r + d),
            Footprint::Rect(a, b, c, e) => Footprint::Rect(a - d, b + d, c - d, e + d),
        }
    }

    /// Cell offsets `(di, dj)` that the footprint of a point anywhere in a cell can reach
    /// into, at resolution `r`.
    pub fn offsets(self, r: f64) -> Vec<(isize, isize)> {
        match self {
            Footprint::Disc(rad) => {
                let k = (rad / r).ceil() as isize + 1;
                let mut out = Vec::new();
                for dj in -k..=k {
                    for di in -k..=k {
                        let gx = (di.abs() - 1).max(0) as f64 * r;
                        let gy = (dj.abs() - 1).max(0) as f64 * r;
                        if (gx * gx + gy * gy).sqrt() < rad || (di == 0 && dj == 0) {
                            out.push((di, dj));
                        }
                    }
                }
                out
            }
            Footprint::Rect(x0, x1, y0, y1) => {
                // A point in [0, r) of its cell reaches [x0, r + x1).
                let span = |lo: f64, hi: f64| {
                    let a = (lo / r).floor() as isize;
                    let b = ((r + hi) / r - 1e-9).ceil() as isize - 1;
                    a..=b.max(a)
                };
                let mut out = Vec::new();
                for dj in span(y0, y1) {
                    for di in span(x0, x1) {
                        out.push((di, dj));
                    }
                }
                out
            }
        }
    }
}

/// Cells where every cell the footprint can reach is > 0 (outside the grid counts as 0):
/// erosion. Values of kept cells are kept.
pub fn erode(grid: &Grid, offsets: &[(isize, isize)]) -> Grid {
    let mut out = grid.filled(0.0);
    let (nx, ny) = (grid.nx() as isize, grid.ny() as isize);
    for j in 0..ny {
        for i in 0..nx {
            let v = grid.get(i as usize, j as usize);
            if v <= 0.0 {
                continue;
            }
            let inside = offsets.iter().all(|&(di, dj)| {
                let (a, b) = (i + di, j + dj);
                a >= 0 && b >= 0 && a < nx && b < ny && grid.get(a as usize, b as usize) > 0.0
            });
            if inside {
                out.set(i as usize, j as usize, v);
            }
        }
    }
    out
}

/// Cells from which the footprint can reach a marked (> 0) cell: dilation, as a 0/1 mask.
pub fn dilate(mask: &Grid, offsets: &[(isize, isize)]) -> Grid {
    let mut out = mask.filled(0.0);
    let (nx, ny) = (mask.nx() as isize, mask.ny() as isize);
    for j in 0..ny {
        for i in 0..nx {
            if mask.get(i as usize, j as usize) <= 0.0 {
                continue;
            }
            // Cell c reaches marked cell m when m - c is an offset: mark m - offset.
            for &(di, dj) in offsets {
                let (a, b) = (i - di, j - dj);
                if a >= 0 && b >= 0 && a < nx && b < ny {
                    out.set(a as usize, b as usize, 1.0);
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::costmap::Region;

    #[test]
    fn disc_offsets_reach_what_the_disc_can() {
        let r = 0.025;
        let o = Footprint::Disc(0.0).offsets(r);
        assert_eq!(o, vec![(0, 0)]);
        let o = Footprint::Disc(0.03).offsets(r);
        // Reaches the 8 neighbours and the cells two away straight along the axes.
        assert!(o.contains(&(1, 1)) && o.contains(&(2, 0)) && o.contains(&(0, -2)));
        assert!(!o.contains(&(2, 2)) && !o.contains(&(3, 0)));
    }

    #[test]
    fn rect_offsets_cover_the_swept_rectangle() {
        let o = Footprint::Rect(-0.03, 0.01, 0.0, 0.0).offsets(0.025);
        let di: Vec<isize> = o.iter().map(|d| d.0).collect();
        assert_eq!(di, vec![-2, -1, 0, 1]);
        assert!(o.iter().all(|d| d.1 == 0));
    }

    #[test]
    fn erosion_and_dilation_are_duals_on_a_square() {
        let mut g = Grid::new(&Region::new(0.0, 0.0, 1.0, 1.0), 0.1).unwrap();
        for j in 2..8 {
            for i in 2..8 {
                g.set(i, j, 1.0);
            }
        }
        let off = Footprint::Disc(0.05).offsets(0.1);
        let e = erode(&g, &off);
        assert_eq!(e.nonzero(), 16);
        let d = dilate(&g, &off);
        assert_eq!(d.nonzero(), 64);
    }

    #[test]
    fn triangles_touch_rectangles_they_overlap() {
        let t = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        assert!(triangle_touches_rect(&t, 0.2, 0.2, 0.3, 0.3));
        assert!(!triangle_touches_rect(&t, 0.6, 0.6, 0.9, 0.9));
        assert!(triangle_touches_rect(&t, 0.45, 0.45, 0.9, 0.9));
        // Seen edge-on: a segment from (0,0) to (1,1).
        let s = [[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [1.0, 1.0, 1.0]];
        assert!(triangle_touches_rect(&s, 0.4, 0.4, 0.6, 0.6));
        assert!(!triangle_touches_rect(&s, 0.6, 0.1, 0.9, 0.3));
    }
}
