//! Grids over the plane: a rectangle of square cells with one value ≥ 0 each.
//!
//! Cell `(i, j)` covers `x0 + i·r ≤ x < x0 + (i+1)·r`, `y0 + j·r ≤ y < y0 + (j+1)·r`, and
//! values are stored row by row (`j` major). Regions are snapped outwards to multiples of
//! the resolution, so every grid of one resolution shares one lattice: the same point
//! falls in the "same" cell whatever region a costmap covers.

use super::CostmapError;

/// The most cells a grid may have (16 million: 128 MB of values). A 10 m × 10 m room at
/// the default 2.5 cm resolution has 160 000.
pub const MAX_CELLS: usize = 16_000_000;

/// The paper's grid size: 2.5 cm.
pub const DEFAULT_RESOLUTION: f64 = 0.025;

/// An axis-aligned rectangle of the plane, metres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Region {
    /// `(min, max)` along x.
    pub x: (f64, f64),
    /// `(min, max)` along y.
    pub y: (f64, f64),
}

impl Region {
    /// The rectangle `[x0, x1] × [y0, y1]`.
    pub fn new(x0: f64, y0: f64, x1: f64, y1: f64) -> Region {
        Region {
            x: (x0, x1),
            y: (y0, y1),
        }
    }

    /// The overlap of two rectangles (possibly empty: see [`Region::is_empty`]).
    pub fn intersect(&self, o: &Region) -> Region {
        Region {
            x: (self.x.0.max(o.x.0), self.x.1.min(o.x.1)),
            y: (self.y.0.max(o.y.0), self.y.1.min(o.y.1)),
        }
    }

    /// The smallest rectangle holding both.
    pub fn union(&self, o: &Region) -> Region {
        Region {
            x: (self.x.0.min(o.x.0), self.x.1.max(o.x.1)),
            y: (self.y.0.min(o.y.0), self.y.1.max(o.y.1)),
        }
    }

    /// Grown by `d` on every side.
    pub fn grown(&self, d: f64) -> Region {
        Region::new(self.x.0 - d, self.y.0 - d, self.x.1 + d, self.y.1 + d)
    }

    /// True when it holds no area.
    pub fn is_empty(&self) -> bool {
        !(self.x.0 < self.x.1 && self.y.0 < self.y.1)
    }

    /// True when `(x, y)` lies inside (edges included).
    pub fn contains(&self, x: f64, y: f64) -> bool {
        x >= self.x.0 && x <= self.x.1 && y >= self.y.0 && y <= self.y.1
    }

    /// Readable form for messages: `x 0.10..2.10, y -0.30..0.30`.
    pub fn describe(&self) -> String {
        format!(
            "x {:.2}..{:.2}, y {:.2}..{:.2}",
            self.x.0, self.x.1, self.y.0, self.y.1
        )
    }
}

/// See the module docs.
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    x0: f64,
    y0: f64,
    resolution: f64,
    nx: usize,
    ny: usize,
    values: Vec<f64>,
}

impl Grid {
    /// A grid of zeros over `region` (snapped outwards to the lattice) with square cells of
    /// `resolution` metres.
    ///
    /// Fails for a resolution that is not a finite number > 0, an empty or non-finite
    /// region, and a grid of more than [`MAX_CELLS`] cells (the message says how many it
    /// would have had).
    pub fn new(region: &Region, resolution: f64) -> Result<Grid, CostmapError> {
        if !(resolution.is_finite() && resolution > 0.0) {
            return Err(CostmapError::BadParameter(format!(
                "the resolution is {resolution}; it must be a finite number of metres > 0 (default {DEFAULT_RESOLUTION})"
            )));
        }
        let finite = [region.x.0, region.x.1, region.y.0, region.y.1]
            .iter()
            .all(|v| v.is_finite());
        if !finite || region.is_empty() {
            return Err(CostmapError::EmptyRegion(format!(
                "the region {} holds no area",
                region.describe()
            )));
        }
        let i0 = (region.x.0 / resolution + 1e-9).floor();
        let j0 = (region.y.0 / resolution + 1e-9).floor();
        let i1 = (region.x.1 / resolution - 1e-9).ceil().max(i0 + 1.0);
        let j1 = (region.y.1 / resolution - 1e-9).ceil().max(j0 + 1.0);
        let (nx, ny) = (i1 - i0, j1 - j0);
        let cells = nx * ny;
        if cells > MAX_CELLS as f64 {
            return Err(CostmapError::TooLarge(format!(
                "a grid over {} at {resolution} m would have {nx} × {ny} = {cells:.0} cells, more than the limit of {MAX_CELLS}; use a coarser resolution or a smaller region",
                region.describe()
            )));
        }
        let (nx, ny) = (nx as usize, ny as usize);
        Ok(Grid {
            x0: i0 * resolution,
            y0: j0 * resolution,
            resolution,
            nx,
            ny,
            values: vec![0.0; nx * ny],
        })
    }

    /// A grid of the same cells, every value `v`.
    pub fn filled(&self, v: f64) -> Grid {
        Grid {
            values: vec![v; self.values.len()],
            ..self.clone()
        }
    }

    /// Cells along x.
    pub fn nx(&self) -> usize {
        self.nx
    }

    /// Cells along y.
    pub fn ny(&self) -> usize {
        self.ny
    }

    /// Side of a cell, metres.
    pub fn resolution(&self) -> f64 {
        self.resolution
    }

    /// The rectangle the cells cover.
    pub fn region(&self) -> Region {
        Region::new(
            self.x0,
            self.y0,
            self.x0 + self.nx as f64 * self.resolution,
            self.y0 + self.ny as f64 * self.resolution,
        )
    }

    /// Number of cells.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// True for a grid without cells (never: grids have at least one).
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// The values, row by row.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// The values, row by row, to write.
    pub fn values_mut(&mut self) -> &mut [f64] {
        &mut self.values
    }

    /// Value of cell `(i, j)`.
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.values[j * self.nx + i]
    }

    /// Sets cell `(i, j)`.
    pub fn set(&mut self, i: usize, j: usize, v: f64) {
        self.values[j * self.nx + i] = v;
    }

    /// Centre of cell `(i, j)`.
    pub fn center(&self, i: usize, j: usize) -> (f64, f64) {
        (
            self.x0 + (i as f64 + 0.5) * self.resolution,
            self.y0 + (j as f64 + 0.5) * self.resolution,
        )
    }

    /// Lower-left corner of cell `(i, j)` (also lattice point `(i, j)`, for `i ≤ nx`).
    pub fn corner(&self, i: usize, j: usize) -> (f64, f64) {
        (
            self.x0 + i as f64 * self.resolution,
            self.y0 + j as f64 * self.resolution,
        )
    }

    /// The cell holding `(x, y)`, if the grid covers it.
    pub fn cell_of(&self, x: f64, y: f64) -> Option<(usize, usize)> {
        let i = ((x - self.x0) / self.resolution).floor();
        let j = ((y - self.y0) / self.resolution).floor();
        (i >= 0.0 && j >= 0.0 && (i as usize) < self.nx && (j as usize) < self.ny)
            .then_some((i as usize, j as usize))
    }

    /// Value at `(x, y)`; 0 outside the grid.
    pub fn value_at(&self, x: f64, y: f64) -> f64 {
        self.cell_of(x, y).map_or(0.0, |(i, j)| self.get(i, j))
    }

    /// Index range of the cells overlapping `[lo, hi]` along x, clipped to the grid
    /// (empty when outside).
    pub fn i_range(&self, lo: f64, hi: f64) -> std::ops::Range<usize> {
        axis_range(self.x0, self.resolution, self.nx, lo, hi)
    }

    /// Index range of the cells overlapping `[lo, hi]` along y, clipped to the grid.
    pub fn j_range(&self, lo: f64, hi: f64) -> std::ops::Range<usize> {
        axis_range(self.y0, self.resolution, self.ny, lo, hi)
    }

    /// Sets every cell to `f(x, y)` of its centre.
    pub fn fill_with(&mut self, mut f: impl FnMut(f64, f64) -> f64) {
        for j in 0..self.ny {
            for i in 0..self.nx {
                let (x, y) = self.center(i, j);
                self.values[j * self.nx + i] = f(x, y);
            }
        }
    }

    /// Multiplies cell by cell with a grid of the same cells.
    pub fn multiply(&mut self, other: &Grid) {
        debug_assert_eq!((self.nx, self.ny), (other.nx, other.ny));
        for (a, b) in self.values.iter_mut().zip(&other.values) {
            *a *= b;
        }
    }

    /// Sum of all values.
    pub fn sum(&self) -> f64 {
        self.values.iter().sum()
    }

    /// Largest value.
    pub fn max(&self) -> f64 {
        self.values.iter().copied().fold(0.0, f64::max)
    }

    /// Number of cells with a value > 0.
    pub fn nonzero(&self) -> usize {
        self.values.iter().filter(|v| **v > 0.0).count()
    }

    /// Scales the values to sum to 1; false (and unchanged) when they sum to 0.
    pub fn normalize(&mut self) -> bool {
        let s = self.sum();
        if !(s > 0.0 && s.is_finite()) {
            return false;
        }
        for v in &mut self.values {
            *v /= s;
        }
        true
    }
}

fn axis_range(o: f64, r: f64, n: usize, lo: f64, hi: f64) -> std::ops::Range<usize> {
    let a = ((lo - o) / r).floor().max(0.0);
    let b = ((hi - o) / r).floor() + 1.0;
    let b = b.min(n as f64);
    if a >= b || a.is_nan() || b.is_nan() {
        return 0..0;
    }
    a as usize..b as usize
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regions_snap_to_one_lattice() {
        let g = Grid::new(&Region::new(0.01, -0.02, 0.09, 0.05), 0.025).unwrap();
        assert_eq!((g.nx(), g.ny()), (4, 3));
        let r = g.region();
        assert!((r.x.0 - 0.0).abs() < 1e-12 && (r.y.0 + 0.025).abs() < 1e-12);
        assert_eq!(g.cell_of(0.01, 0.0), Some((0, 1)));
        assert_eq!(g.cell_of(0.2, 0.0), None);
        let h = Grid::new(&Region::new(0.0, 0.0, 1.0, 1.0), 0.025).unwrap();
        assert_eq!((h.nx(), h.ny()), (40, 40));
    }

    #[test]
    fn bad_grids_are_errors() {
        let r = Region::new(0.0, 0.0, 1.0, 1.0);
        assert!(Grid::new(&r, 0.0).is_err());
        assert!(Grid::new(&r, f64::NAN).is_err());
        let e = Grid::new(&r, 1e-5).unwrap_err().to_string();
        assert!(e.contains("100000 × 100000"), "{e}");
        assert!(Grid::new(&Region::new(1.0, 0.0, 1.0, 1.0), 0.1).is_err());
    }

    #[test]
    fn normalizing_sums_to_one() {
        let mut g = Grid::new(&Region::new(0.0, 0.0, 0.1, 0.1), 0.05).unwrap();
        g.fill_with(|x, _| x);
        assert!(g.normalize());
        assert!((g.sum() - 1.0).abs() < 1e-12);
        assert!(g.get(1, 0) > g.get(0, 0));
        let mut z = g.filled(0.0);
        assert!(!z.normalize());
    }

    #[test]
    fn ranges_clip_to_the_grid() {
        let g = Grid::new(&Region::new(0.0, 0.0, 1.0, 1.0), 0.1).unwrap();
        assert_eq!(g.i_range(-5.0, 0.15), 0..2);
        assert_eq!(g.i_range(0.95, 7.0), 9..10);
        assert_eq!(g.i_range(2.0, 3.0), 0..0);
    }
}
