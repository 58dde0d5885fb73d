//! The support surfaces of a URDF model, each at its own height: what `(on kitchen)` means
//! for a kitchen read from a URDF (its counters at their heights, a tray's floor, a table's
//! top), where a catalog object or a link has one top.
//!
//! Seen from above, a cell of the model is flat when its four corners lie within the
//! surface tolerance of each other; flat cells are grouped by height, from the top down,
//! into **levels** (a new level starts more than the tolerance below the last one's top).
//! The costmap of an `on` constraint over such a support is the sum of one costmap per level,
//! each built as if the support's top were that level's height.

use super::grid::{Grid, Region};
use super::raster::top_heights;
use super::CostmapError;
use crate::physics::CollisionScene;
use crate::world::{Entity, World};

/// A level with fewer flat cells than this is a handle or a knob, not a surface.
const MIN_CELLS: usize = 4;

/// Whether `(on e)` means the surfaces of a model rather than one top: `e` is a whole
/// object read from a URDF (a robot, an environment, a tray), not a link of one or a
/// catalog object.
pub fn has_levels(world: &World, e: Entity) -> bool {
    match e {
        Entity::Object(i) => world
            .objects()
            .nth(i)
            .is_some_and(|o| o.articulation().is_some()),
        Entity::Link(..) => false,
    }
}

/// The heights of `e`'s levels, highest first.
pub fn levels(
    world: &World,
    e: Entity,
    resolution: f64,
    tolerance: f64,
) -> Result<Vec<f64>, CostmapError> {
    let parts = CollisionScene::of(world).entity_parts(e);
    let (lo, hi) = world.entity_aabb(e);
    let grid = Grid::new(&Region::new(lo[0], lo[1], hi[0], hi[1]), resolution)?;
    let heights = top_heights(world, &parts, &grid);
    let stride = grid.nx() + 1;
    let mut flat = Vec::new();
    for j in 0..grid.ny() {
        for i in 0..grid.nx() {
            let c = [(i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1)]
                .map(|(a, b)| heights[b * stride + a]);
            let top = c.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let bottom = c.iter().copied().fold(f64::INFINITY, f64::min);
            if bottom.is_finite() && top - bottom <= tolerance {
                flat.push(top);
            }
        }
    }
    flat.sort_by(|a, b| b.total_cmp(a));
    let mut out: Vec<(f64, usize)> = Vec::new();
    for h in flat {
        match out.last_mut() {
            Some((top, n)) if *top - h <= tolerance => *n += 1,
            _ => out.push((h, 1)),
        }
    }
    Ok(out
        .into_iter()
        .filter(|&(_, n)| n >= MIN_CELLS)
        .map(|(h, _)| h)
        .collect())
}
