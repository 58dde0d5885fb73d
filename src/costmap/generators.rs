//! Each constraint as a function from a world to a grid: its bounds on the plane and its
//! values over a costmap's cells.

use super::constraint::{Anchor, Constraint, Frame, Relation, ANY_ARM};
use super::grid::{Grid, Region};
use super::raster::{dilate, erode, mark_covered, top_heights, top_heights_below, Footprint};
use super::CostmapError;
use crate::physics::CollisionScene;
use crate::predicates;
use crate::world::{Entity, World};

/// The object being placed, as the generators need it.
#[derive(Clone, Debug)]
pub(crate) struct Placed {
    /// Its name.
    pub name: String,
    /// Its index in the world.
    pub index: usize,
    /// The area it takes around its origin.
    pub footprint: Footprint,
    /// Its vertical extent, metres.
    pub height: f64,
}

/// What the generators share.
pub(crate) struct Context<'w> {
    pub world: &'w World,
    pub placed: Option<Placed>,
    /// The plane height the placed object's lowest point goes to (less the gap).
    pub height: f64,
    /// For a support with several surfaces, the one being placed on: its top.
    pub level: Option<f64>,
    /// The supports of the `on` constraints.
    pub supports: Vec<Entity>,
    /// Clearance between object and support, metres.
    pub gap: f64,
    /// How far below a support's top its top surface may lie, metres.
    pub surface_tolerance: f64,
    /// Height of the grasp point as a fraction of the object's height.
    pub grasp_height: f64,
}

/// The part of the plane outside which a constraint is zero, if it has one.
pub(crate) fn bounds(c: &Constraint, ctx: &Context) -> Result<Option<Region>, CostmapError> {
    let w = ctx.world;
    Ok(match c {
        Constraint::Region(r) => Some(*r),
        Constraint::On { support, .. } => {
            let (lo, hi) = w.entity_aabb(w.resolve(support)?);
            Some(Region::new(lo[0], lo[1], hi[0], hi[1]))
        }
        Constraint::Inside { container } => {
            let c = crate::containers::container(w, container)?;
            let corners = c.inside.corners();
            let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
            for p in corners {
                for k in 0..2 {
                    lo[k] = lo[k].min(p[k]);
                    hi[k] = hi[k].max(p[k]);
                }
            }
            Some(Region::new(lo[0], lo[1], hi[0], hi[1]))
        }
        Constraint::Reachable {
            robot, arm, outer, ..
        } => {
            let mut region: Option<Region> = None;
            for ring in reach_rings(ctx, robot, arm, 0.0, *outer)? {
                let r = Region::new(ring.x, ring.y, ring.x, ring.y).grown(ring.outer.max(0.0));
                region = Some(region.map_or(r, |a| a.union(&r)));
            }
            region
        }
        Constraint::Gaussian { center, sigma } => {
            let (x, y) = anchor(w, center)?;
            Some(Region::new(
                x - 4.0 * sigma.0,
                y - 4.0 * sigma.1,
                x + 4.0 * sigma.0,
                y + 4.0 * sigma.1,
            ))
        }
        Constraint::VisibilityRange {
            camera,
            max_distance,
        } => {
            let [x, y, _] = camera.origin();
            Some(Region::new(x, y, x, y).grown(*max_distance))
        }
        Constraint::Spatial {
            relation: Relation::Near,
            reference,
            distance,
            ..
        } => {
            let (lo, hi) = w.entity_aabb(w.resolve(reference)?);
            Some(Region::new(lo[0], lo[1], hi[0], hi[1]).grown(*distance))
        }
        _ => None,
    })
}

/// The values of a factor constraint over the cells of `grid`.
pub(crate) fn evaluate(c: &Constraint, ctx: &Context, grid: &Grid) -> Result<Grid, CostmapError> {
    let w = ctx.world;
    let mut out = grid.filled(0.0);
    match c {
        Constraint::On { support, shrink } => return on(ctx, grid, support, *shrink),
        Constraint::Inside { container } => return inside(ctx, grid, container),
        Constraint::Occupancy { padding, ignore } => return occupancy(ctx, grid, *padding, ignore),
        Constraint::Reachable {
            robot,
            arm,
            inner,
            outer,
            sigma,
        } => {
            let rings = reach_rings(ctx, robot, arm, *inner, *outer)?;
            let (bx, by) = {
                let [x, y, _] = w.pose(robot)?.xyz();
                (x, y)
            };
            out.fill_with(|x, y| {
                let inside = rings.iter().any(|ring| {
                    let d = ((x - ring.x).powi(2) + (y - ring.y).powi(2)).sqrt();
                    d >= ring.inner && d <= ring.outer
                });
                if !inside {
                    return 0.0;
                }
                sigma.map_or(1.0, |s| {
                    (-((x - bx).powi(2) + (y - by).powi(2)) / (2.0 * s * s)).exp()
                })
            });
        }
        Constraint::Gaussian { center, sigma } => {
            let (cx, cy) = anchor(w, center)?;
            out.fill_with(|x, y| {
                let q = ((x - cx) / sigma.0).powi(2) + ((y - cy) / sigma.1).powi(2);
                if q > 16.0 {
                    0.0
                } else {
                    (-0.5 * q).exp()
                }
            });
        }
        Constraint::VisibilityRange {
            camera,
            max_distance,
        } => {
            let z = ctx.height + ctx.gap + ctx.placed.as_ref().map_or(0.0, |p| p.height / 2.0);
            let o = camera.origin();
            let i = camera.intrinsics;
            out.fill_with(|x, y| {
                let d = ((x - o[0]).powi(2) + (y - o[1]).powi(2) + (z - o[2]).powi(2)).sqrt();
                if d > *max_distance {
                    return 0.0;
                }
                match camera.project([x, y, z]) {
                    Some((u, v, depth))
                        if u >= 0.0
                            && v >= 0.0
                            && u < i.width as f64
                            && v < i.height as f64
                            && depth >= i.near
                            && depth <= i.far =>
                    {
                        1.0
                    }
                    _ => 0.0,
                }
            });
        }
        Constraint::Spatial {
            relation,
            reference,
            frame,
            distance,
        } => {
            let (lo, hi) = w.entity_aabb(w.resolve(reference)?);
            let (cx, cy) = ((lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0);
            let yaw = frame_yaw(w, frame)?;
            let (fx, fy) = (yaw.cos(), yaw.sin());
            let axis = match relation {
                Relation::LeftOf => Some((-fy, fx)),
                Relation::RightOf => Some((fy, -fx)),
                Relation::Behind => Some((fx, fy)),
                Relation::InFrontOf => Some((-fx, -fy)),
                _ => None,
            };
            let relation = *relation;
            let distance = *distance;
            out.fill_with(|x, y| {
                let dx = (lo[0] - x).max(x - hi[0]).max(0.0);
                let dy = (lo[1] - y).max(y - hi[1]).max(0.0);
                let outside = (dx * dx + dy * dy).sqrt();
                match (relation, axis) {
                    (Relation::Near, _) => (1.0 - outside / distance).max(0.0),
                    (Relation::FarFrom, _) => f64::from(u8::from(outside >= distance)),
                    (_, Some((ax, ay))) => {
                        if outside <= 0.0 {
                            return 0.0;
                        }
                        let (vx, vy) = (x - cx, y - cy);
                        let n = (vx * vx + vy * vy).sqrt();
                        ((vx * ax + vy * ay) / n).max(0.0)
                    }
                    _ => 0.0,
                }
            });
        }
        Constraint::Placing(_)
        | Constraint::Region(_)
        | Constraint::Orientation(_)
        | Constraint::Facing(_) => out = out.filled(1.0),
    }
    Ok(out)
}

/// A grid over `grid`'s region grown by `margin`, on the same lattice.
fn grown(grid: &Grid, margin: f64) -> Result<Grid, CostmapError> {
    Grid::new(&grid.region().grown(margin), grid.resolution())
}

/// `grid`'s cells, valued from a grid of the same lattice that covers them.
fn crop(grid: &Grid, from: &Grid) -> Grid {
    let mut out = grid.filled(0.0);
    out.fill_with(|x, y| from.value_at(x, y));
    out
}

fn reach_of(f: Footprint) -> f64 {
    match f {
        Footprint::Disc(r) => r,
        Footprint::Rect(a, b, c, d) => a.abs().max(b.abs()).max(c.abs()).max(d.abs()),
    }
}

fn on(ctx: &Context, grid: &Grid, support: &str, shrink: bool) -> Result<Grid, CostmapError> {
    let w = ctx.world;
    let e = w.resolve(support)?;
    let scene = CollisionScene::of(w);
    let parts = scene.entity_parts(e);
    if parts.is_empty() {
        return Err(CostmapError::NoSurface(format!(
            "`{support}` has no collision shapes, so nothing can stand on it"
        )));
    }
    let (lo, hi) = w.entity_aabb(e);
    let top = ctx.level.unwrap_or(hi[2]);
    let r = grid.resolution();
    let footprint = ctx.placed.as_ref().filter(|_| shrink).map(|p| p.footprint);
    let big = grown(grid, footprint.map_or(0.0, reach_of) + 2.0 * r)?;
    let heights = top_heights(w, &parts, &big);
    let stride = big.nx() + 1;
    let tol = ctx.surface_tolerance;
    // On one of several surfaces, also not above it: that is another surface.
    let ceiling = if ctx.level.is_some() {
        top + tol
    } else {
        f64::INFINITY
    };
    let at = |i: usize, j: usize| {
        let h = heights[j * stride + i];
        h >= top - tol && h <= ceiling
    };
    let mut mask = big.filled(0.0);
    for j in 0..big.ny() {
        for i in 0..big.nx() {
            if at(i, j) && at(i + 1, j) && at(i, j + 1) && at(i + 1, j + 1) {
                mask.set(i, j, 1.0);
            }
        }
    }
    // Whether the grid sees the whole support: only then is an empty map the support's
    // fault rather than the other constraints'.
    let whole = big.region().contains(lo[0], lo[1]) && big.region().contains(hi[0], hi[1]);
    if mask.nonzero() == 0 && whole {
        return Err(CostmapError::NoSurface(format!(
            "`{support}` has no upward-facing surface: no {r} m cell of it lies within {} m of its top at z {top:.3}",
            ctx.surface_tolerance
        )));
    }
    if let (Some(fp), Some(p)) = (footprint, ctx.placed.as_ref()) {
        let before = mask.nonzero();
        mask = erode(&mask, &fp.offsets(r));
        if mask.nonzero() == 0 && before > 0 && whole {
            return Err(CostmapError::NoSurface(format!(
                "no place on `{support}` holds all of `{}`'s footprint ({}); pass 'shrink #f to (on ...) to let it overhang",
                p.name,
                describe_footprint(fp)
            )));
        }
    }
    Ok(crop(grid, &mask))
}

/// A container's floor at `ctx.level`: cells of it inside the walls, where nothing of the
/// container stands higher below the floor's ceiling, eroded by the placed footprint.
fn inside(ctx: &Context, grid: &Grid, container: &str) -> Result<Grid, CostmapError> {
    let w = ctx.world;
    let c = crate::containers::container(w, container)?;
    let level = ctx.level.expect("an inside costmap is built per floor");
    let room = c
        .inside
        .floors
        .iter()
        .find(|(z, _)| (z - level).abs() < 1e-9)
        .map_or(0.0, |&(_, r)| r);
    if let Some(p) = &ctx.placed {
        if p.height + ctx.gap > room {
            return Err(CostmapError::NoSurface(format!(
                "`{}` is {:.3} m high and the floor of `{container}` at z {level:.3} has {room:.3} m above it: it does not fit",
                p.name, p.height
            )));
        }
    }
    let scene = CollisionScene::of(w);
    let mut walls = Vec::new();
    for n in c.walls() {
        walls.extend(scene.entity_parts(w.resolve(&n)?));
    }
    let r = grid.resolution();
    let footprint = ctx.placed.as_ref().map(|p| p.footprint);
    let big = grown(grid, footprint.map_or(0.0, reach_of) + 2.0 * r)?;
    let ceiling = level + room - 1e-4;
    let heights = top_heights_below(w, &walls, &big, ceiling);
    let stride = big.nx() + 1;
    let tol = ctx.surface_tolerance;
    let at = |i: usize, j: usize| {
        let h = heights[j * stride + i];
        let (x, y) = big.corner(i, j);
        (h - level).abs() <= tol && c.inside.contains([x, y, level + 1e-3], 1e-6)
    };
    let mut mask = big.filled(0.0);
    for j in 0..big.ny() {
        for i in 0..big.nx() {
            if at(i, j) && at(i + 1, j) && at(i, j + 1) && at(i + 1, j + 1) {
                mask.set(i, j, 1.0);
            }
        }
    }
    if let (Some(fp), Some(p)) = (footprint, ctx.placed.as_ref()) {
        let before = mask.nonzero();
        mask = erode(&mask, &fp.offsets(r));
        if mask.nonzero() == 0 && before > 0 {
            return Err(CostmapError::NoSurface(format!(
                "no place inside `{container}` at z {level:.3} holds all of `{}`'s footprint ({})",
                p.name,
                describe_footprint(fp)
            )));
        }
    }
    Ok(crop(grid, &mask))
}

fn describe_footprint(f: Footprint) -> String {
    match f {
        Footprint::Disc(r) => format!("a circle of radius {r:.3} m"),
        Footprint::Rect(a, b, c, d) => format!("{:.3} × {:.3} m", b - a, d - c),
    }
}

fn occupancy(
    ctx: &Context,
    grid: &Grid,
    padding: f64,
    ignore: &[String],
) -> Result<Grid, CostmapError> {
    let w = ctx.world;
    let Some(p) = ctx.placed.as_ref() else {
        return Err(CostmapError::BadParameter(
            "occupancy needs the object being placed: add (placing 'name) to the costmap"
                .to_string(),
        ));
    };
    let mut skip: Vec<Entity> = ctx.supports.clone();
    skip.push(Entity::Object(p.index));
    for n in ignore {
        skip.push(w.resolve(n)?);
    }
    let fp = p.footprint.grown(padding);
    let r = grid.resolution();
    let mut mask = grown(grid, reach_of(fp) + 2.0 * r)?;
    let area = mask.region();
    let z0 = ctx.height + ctx.gap;
    let z1 = z0 + p.height;
    let scene = CollisionScene::of(w);
    let parts: Vec<usize> = (0..scene.len())
        .filter(|&q| {
            let e = scene.part_entity(q);
            let skipped = skip.iter().any(|s| match s {
                Entity::Object(i) => e.object() == *i,
                Entity::Link(..) => e == *s,
            });
            let b = scene.aabb(q);
            !skipped
                && (b.maxs.z as f64) >= z0
                && (b.mins.z as f64) <= z1
                && (b.maxs.x as f64) >= area.x.0
                && (b.mins.x as f64) <= area.x.1
                && (b.maxs.y as f64) >= area.y.0
                && (b.mins.y as f64) <= area.y.1
        })
        .collect();
    mark_covered(w, &parts, z0, z1, &mut mask);
    let blocked = dilate(&mask, &fp.offsets(r));
    let mut free = blocked.filled(0.0);
    for (f, b) in free.values_mut().iter_mut().zip(blocked.values()) {
        *f = 1.0 - b;
    }
    Ok(crop(grid, &free))
}

/// An arm's reach at the placing height: a ring around the shoulder.
pub(crate) struct Ring {
    pub x: f64,
    pub y: f64,
    pub inner: f64,
    pub outer: f64,
}

/// The rings of one arm, or of every arm when `arm` is [`ANY_ARM`].
fn reach_rings(
    ctx: &Context,
    robot: &str,
    arm: &str,
    inner: f64,
    outer: f64,
) -> Result<Vec<Ring>, CostmapError> {
    if arm != ANY_ARM {
        return Ok(vec![reach_ring(ctx, robot, arm, inner, outer)?]);
    }
    let (_, _, a) = predicates::robot(ctx.world, robot)?;
    if a.arms().is_empty() {
        return Err(CostmapError::BadParameter(format!(
            "`{robot}` has no arms to reach with"
        )));
    }
    a.arms()
        .iter()
        .map(|arm| reach_ring(ctx, robot, &arm.name, inner, outer))
        .collect()
}

fn reach_ring(
    ctx: &Context,
    robot: &str,
    arm: &str,
    inner: f64,
    outer: f64,
) -> Result<Ring, CostmapError> {
    let (_, o, a) = predicates::robot(ctx.world, robot)?;
    let model = a.model();
    let chain = a.arm(arm).map_err(|e| e.about(robot))?.chain(model);
    let Some((k, reach)) = chain.shoulder_reach(model) else {
        return Err(CostmapError::BadParameter(format!(
            "arm `{arm}` of `{robot}` has no free joint"
        )));
    };
    let j = &model.joints()[k];
    let [sx, sy, sz] = o
        .pose()
        .compose(&a.link_poses()[j.parent])
        .compose(&j.origin)
        .xyz();
    let z = ctx.height
        + ctx.gap
        + ctx
            .placed
            .as_ref()
            .map_or(0.0, |p| ctx.grasp_height * p.height);
    let dz = z - sz;
    let horizontal = (reach * reach - dz * dz).max(0.0).sqrt();
    Ok(Ring {
        x: sx,
        y: sy,
        inner: inner * reach,
        outer: outer * horizontal,
    })
}

/// `(x, y)` of an anchor.
pub(crate) fn anchor(w: &World, a: &Anchor) -> Result<(f64, f64), CostmapError> {
    Ok(match a {
        Anchor::Point(x, y) => (*x, *y),
        Anchor::Object(n) => {
            let (lo, hi) = w.entity_aabb(w.resolve(n)?);
            ((lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0)
        }
    })
}

/// The yaw of a frame's x axis in the world.
fn frame_yaw(w: &World, f: &Frame) -> Result<f64, CostmapError> {
    Ok(match f {
        Frame::World => 0.0,
        Frame::Robot(Some(name)) => w.pose(name)?.yaw(),
        Frame::Robot(None) => default_robot(w).map_or(Ok(0.0), |n| w.pose(&n).map(|p| p.yaw()))?,
    })
}

/// The robot relations are read from by default: the first object with arms.
pub fn default_robot(w: &World) -> Option<String> {
    w.objects()
        .find(|o| o.articulation().is_some_and(|a| !a.arms().is_empty()))
        .map(|o| o.name().to_string())
}
