//! The search on a base path's floor grid: A* over two layers (the robot at the start's
//! heading and at the goal's) joined by turns in place, and the poses of the path it finds,
//! each layer's run shortened where the grid's line of sight allows. `base.rs` sweeps the
//! result and marks what it hit for the next search.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use crate::costmap::Grid;
use crate::geometry::Pose;

/// What a leg of a path does: drive in a layer (at its heading), or turn in a cell.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Leg {
    Drive(usize),
    Turn((usize, usize)),
}

/// The poses of a path of grid states (layer, cell): the start, the corners of each layer's
/// run (shortened where that layer's line of sight allows) at its heading, the turn where
/// the layer changes, the goal; and what each leg between two poses does.
pub(super) fn driven(
    layers: &[Grid; 2],
    states: &[(usize, (usize, usize))],
    start: &Pose,
    goal: &Pose,
) -> (Vec<Pose>, Vec<Leg>) {
    let headings = [start.yaw(), goal.yaw()];
    let switch = states.iter().position(|s| s.0 == 1).unwrap_or(states.len());
    let runs = [&states[..switch], &states[switch..]];
    let (from, to) = (states[0].1, states[states.len() - 1].1);
    let grid = &layers[0];
    let z = start.xyz()[2];
    let at = |c: (usize, usize), layer: usize| {
        let (x, y) = if c == from {
            (start.xyz()[0], start.xyz()[1])
        } else if c == to {
            (goal.xyz()[0], goal.xyz()[1])
        } else {
            grid.center(c.0, c.1)
        };
        Pose::from_xyz_yaw(x, y, z, headings[layer])
    };
    let mut poses = vec![*start];
    let mut legs = Vec::new();
    for (layer, run) in runs.iter().enumerate() {
        if run.is_empty() {
            continue;
        }
        let cells: Vec<(usize, usize)> = run.iter().map(|s| s.1).collect();
        if layer == 1 {
            // The turn, where the first run ended (or where the robot stands).
            legs.push(Leg::Turn(cells[0]));
            poses.push(at(cells[0], 1));
        }
        for &c in &shortened(&layers[layer], &cells)[1..] {
            legs.push(Leg::Drive(layer));
            poses.push(at(c, layer));
        }
    }
    (poses, legs)
}

/// The path's cells where it turns, skipping those the grid's line of sight lets it cut.
fn shortened(grid: &Grid, cells: &[(usize, usize)]) -> Vec<(usize, usize)> {
    let mut out = vec![cells[0]];
    let mut k = 0;
    while k + 1 < cells.len() {
        let mut far = k + 1;
        for j in (k + 2..cells.len()).rev() {
            if line_free(grid, cells[k], cells[j]) {
                far = j;
                break;
            }
        }
        out.push(cells[far]);
        k = far;
    }
    out
}

/// No occupied cell on the segment between two cell centres (sampled at a quarter cell).
fn line_free(grid: &Grid, a: (usize, usize), b: (usize, usize)) -> bool {
    let (ax, ay) = grid.center(a.0, a.1);
    let (bx, by) = grid.center(b.0, b.1);
    let n = (((bx - ax).hypot(by - ay) / (grid.resolution() / 4.0)).ceil() as usize).max(1);
    (0..=n).all(|k| {
        let t = k as f64 / n as f64;
        grid.cell_of(ax + t * (bx - ax), ay + t * (by - ay))
            .is_some_and(|(i, j)| grid.get(i, j) <= 0.0)
    })
}

#[derive(PartialEq)]
struct Open(f64, usize);
impl Eq for Open {}
impl Ord for Open {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}
impl PartialOrd for Open {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// The shortest path of grid states (layer, cell) from (0, `from`) to (1, `to`): 8-connected
/// moves between free (≤ 0) cells of a layer, and a change from layer 0 to 1 in a cell free
/// in `turn`.
#[allow(clippy::type_complexity)]
pub(super) fn a_star(
    layers: &[Grid; 2],
    turn: &Grid,
    from: (usize, usize),
    to: (usize, usize),
) -> Option<Vec<(usize, (usize, usize))>> {
    let (nx, ny) = (turn.nx(), turn.ny());
    let cells = nx * ny;
    let cell = |k: usize| ((k % cells) % nx, (k % cells) / nx);
    let h = |(i, j): (usize, usize)| {
        let (dx, dy) = (i.abs_diff(to.0) as f64, j.abs_diff(to.1) as f64);
        dx.max(dy) + (std::f64::consts::SQRT_2 - 1.0) * dx.min(dy)
    };
    let goal = cells + to.1 * nx + to.0;
    let mut cost = vec![f64::INFINITY; 2 * cells];
    let mut came = vec![usize::MAX; 2 * cells];
    let mut open = BinaryHeap::new();
    let first = from.1 * nx + from.0;
    cost[first] = 0.0;
    open.push(Open(h(from), first));
    while let Some(Open(_, k)) = open.pop() {
        if k == goal {
            let mut path = vec![(1, to)];
            let mut x = k;
            while came[x] != usize::MAX {
                x = came[x];
                path.push((x / cells, cell(x)));
            }
            path.reverse();
            return Some(path);
        }
        let (layer, (i, j)) = (k / cells, cell(k));
        let mut next: Vec<(usize, f64)> = Vec::with_capacity(9);
        if layer == 0 && turn.get(i, j) <= 0.0 {
            next.push((k + cells, 0.0));
        }
        for (di, dj) in [
            (-1, -1),
            (0, -1),
            (1, -1),
            (-1, 0),
            (1, 0),
            (-1, 1),
            (0, 1),
            (1, 1),
        ] {
            let (a, b) = (i as isize + di, j as isize + dj);
            if a < 0 || b < 0 || a >= nx as isize || b >= ny as isize {
                continue;
            }
            let (a, b) = (a as usize, b as usize);
            if layers[layer].get(a, b) > 0.0 {
                continue;
            }
            let step = if di != 0 && dj != 0 {
                std::f64::consts::SQRT_2
            } else {
                1.0
            };
            next.push((layer * cells + b * nx + a, step));
        }
        for (n, step) in next {
            let c2 = cost[k] + step;
            if c2 < cost[n] {
                cost[n] = c2;
                came[n] = k;
                open.push(Open(c2 + h(cell(n)), n));
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::costmap::Region;

    #[test]
    fn a_star_goes_around_a_wall() {
        let mut g = Grid::new(&Region::new(0.0, 0.0, 1.0, 1.0), 0.1).unwrap();
        for j in 0..8 {
            g.set(5, j, 1.0);
        }
        let turn = g.filled(0.0);
        let states = a_star(&[g.clone(), g.clone()], &turn, (1, 1), (9, 1)).unwrap();
        let path: Vec<(usize, usize)> = states.iter().map(|s| s.1).collect();
        assert_eq!(states.first(), Some(&(0, (1, 1))));
        assert_eq!(states.last(), Some(&(1, (9, 1))));
        assert!(path.iter().all(|&(i, j)| g.get(i, j) <= 0.0));
        // Over the wall's end at row 8.
        assert!(path.iter().any(|&(i, j)| i == 5 && j >= 8));
        let corners = shortened(&g, &path);
        assert!(corners.len() < path.len() && corners.len() >= 3);
        for l in corners.windows(2) {
            assert!(line_free(&g, l[0], l[1]));
        }
    }

    #[test]
    fn a_star_says_when_there_is_no_way() {
        let mut g = Grid::new(&Region::new(0.0, 0.0, 1.0, 1.0), 0.1).unwrap();
        for j in 0..g.ny() {
            g.set(5, j, 1.0);
        }
        let turn = g.filled(0.0);
        assert_eq!(a_star(&[g.clone(), g.clone()], &turn, (1, 1), (9, 1)), None);
    }
}
