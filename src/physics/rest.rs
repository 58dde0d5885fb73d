//! The clear cases of stability, decided without simulating: an object standing upright on
//! one flat support, or a few millimetres above it, with its centre of mass well inside
//! what it stands on and nothing else near it, falls straight down the gap and stays.
//!
//! What has to hold, each checked on the collision scene (anything in doubt: simulate):
//!
//! - gravity points straight down and the object is the only dynamic body of its island;
//! - its **base**: the vertices of its shapes within [`FLAT`] of its lowest point (convex
//!   polyhedra, boxes, cylinders and compounds of them; anything else is not decided here);
//! - straight under every corner of the base and under its centre of mass, a fixed shape
//!   facing straight up, all at one height, at most [`MAX_DROP`] below the base;
//! - its centre of mass at least [`COM_MARGIN`] inside the base polygon;
//! - nothing but that flat support within [`CLEARANCE`] of the object and of the path it
//!   falls along: a convex support struck facing up lies wholly below its top (convexity);
//!   a triangle of a mesh, and every other fixed shape, either lies at or below the
//!   support's height or that far away.
//!
//! The simulation of such an object ends where this says (the drop, no turn) within the
//! solver's noise, so the shortcut applies only while the limits are well clear of that
//! noise: a drop [`DROP_SLACK`] short of `max_translation`, and `max_rotation` at least
//! [`MIN_ROTATION_LIMIT`]. `spatula bench` shows it verdict-identical to the simulation.

use parry3d::bounding_volume::{Aabb, BoundingVolume};
use parry3d::math::{Pose as PPose, Vector};
use parry3d::query::Ray;
use parry3d::shape::{Shape, SharedShape, Triangle};

use super::collision::CollisionScene;
use super::params::{Judge, StabilityParams};
use crate::world::{Object, World};

/// Base vertices lie within this of the lowest one; support heights within this of each
/// other, metres.
pub const FLAT: f32 = 1e-5;
/// The support faces up within about 0.08° (the z of its unit normal is at least this).
const UP: f32 = 1.0 - 1e-6;
/// The largest gap an object may fall across onto its support, metres.
pub const MAX_DROP: f64 = 0.005;
/// Nothing else within this of the object or its fall, metres.
pub const CLEARANCE: f32 = 0.005;
/// The centre of mass lies at least this far inside the base polygon, metres.
pub const COM_MARGIN: f64 = 0.002;
/// The drop must be this much shorter than `max_translation`, metres.
pub const DROP_SLACK: f64 = 0.002;
/// `max_rotation` must be at least this, radians, judged by the largest motion: a
/// simulated drop turns an object by up to about 0.02 rad on the way to rest.
pub const MIN_ROTATION_LIMIT: f64 = 0.04;
/// ... and at least this judged by the final pose: it ends within about 0.001 rad of
/// upright.
pub const MIN_FINAL_ROTATION_LIMIT: f64 = 0.01;
/// Corners of the polygon standing in for a cylinder's base circle.
const CYLINDER_CORNERS: usize = 16;

/// A decided rest: how far the object falls, and onto which object.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rest {
    /// The gap it falls across, metres (0 when it already stands on the support).
    pub drop: f64,
    /// The object it comes to rest on, world order.
    pub support: usize,
}

/// Whether object part `part` (the only dynamic part of its island) comes to rest on one
/// flat support; `fixed` are the parts the simulation would hold fixed around it.
pub(crate) fn resting(
    world: &World,
    scene: &CollisionScene,
    object: &Object,
    part: usize,
    fixed: &[usize],
    params: &StabilityParams,
) -> Option<Rest> {
    let g = world.gravity();
    let min_rotation = match params.judge {
        Judge::Largest => MIN_ROTATION_LIMIT,
        Judge::Final => MIN_FINAL_ROTATION_LIMIT,
    };
    if g[0] != 0.0 || g[1] != 0.0 || g[2] >= 0.0 || params.max_rotation < min_rotation {
        return None;
    }
    let max_drop = MAX_DROP.min(params.max_translation - DROP_SLACK);
    if max_drop < 0.0 {
        return None;
    }
    let shapes = &scene.parts[part].shapes;
    let mut points = Vec::new();
    for (shape, at) in shapes {
        if !vertices(shape, at, &mut points) {
            return None;
        }
    }
    let zmin = points.iter().map(|p| p.z).fold(f32::INFINITY, f32::min);
    let base: Vec<[f64; 2]> = points
        .iter()
        .filter(|p| p.z <= zmin + FLAT)
        .map(|p| [p.x as f64, p.y as f64])
        .collect();
    let polygon = convex_hull(base);
    let com = centre_of_mass(object)?;
    if polygon.len() < 3 || inside_by(&polygon, [com[0], com[1]]) < COM_MARGIN {
        return None;
    }

    // Straight under each corner (moved 0.5 mm towards the centre of mass, off the rim)
    // and under the centre of mass: a fixed shape facing up.
    let from = zmin as f64 + 5e-4;
    let mut probes: Vec<[f64; 2]> = polygon
        .iter()
        .map(|c| {
            let (dx, dy) = (com[0] - c[0], com[1] - c[1]);
            let n = dx.hypot(dy).max(1e-9);
            [c[0] + 5e-4 * dx / n, c[1] + 5e-4 * dy / n]
        })
        .collect();
    probes.push([com[0], com[1]]);
    let mut struck: Vec<(usize, usize)> = Vec::new();
    let mut heights = Vec::with_capacity(probes.len());
    for [x, y] in probes {
        let (z, p, s) = floor_under(scene, fixed, x, y, from, max_drop + 1e-3)?;
        heights.push(z);
        if !struck.contains(&(p, s)) {
            struck.push((p, s));
        }
    }
    let top = heights.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let bottom = heights.iter().copied().fold(f64::INFINITY, f64::min);
    let drop = zmin as f64 - top;
    // One support part (two shelves meeting under it: simulate), flat, within reach.
    let support_part = struck[0].0;
    if struck.iter().any(|&(p, _)| p != support_part)
        || top - bottom > FLAT as f64
        || drop < -(FLAT as f64)
        || drop > max_drop
    {
        return None;
    }

    // Nothing else near the object or its fall.
    let lowered: Vec<(SharedShape, PPose)> = shapes
        .iter()
        .map(|(s, at)| {
            (
                s.clone(),
                at.append_translation(Vector::new(0.0, 0.0, -drop.max(0.0) as f32)),
            )
        })
        .collect();
    let mut zone = scene.aabb(part).loosened(CLEARANCE);
    zone.mins.z -= drop.max(0.0) as f32;
    for &p in fixed {
        if !scene.aabb(p).intersects(&zone) {
            continue;
        }
        for (k, (shape, at)) in scene.parts[p].shapes.iter().enumerate() {
            let faces_up_here = struck.contains(&(p, k));
            if !clear(
                shape,
                at,
                &zone,
                top as f32,
                faces_up_here,
                shapes,
                &lowered,
            ) {
                return None;
            }
        }
    }
    Some(Rest {
        drop: drop.max(0.0),
        support: scene.part_object(support_part),
    })
}

/// Appends the world-frame vertices of `shape` at `at`; false for a shape whose base
/// cannot be read off its vertices (a ball, a capsule, a mesh).
fn vertices(shape: &SharedShape, at: &PPose, out: &mut Vec<Vector>) -> bool {
    if let Some(c) = shape.as_convex_polyhedron() {
        out.extend(c.points().iter().map(|&p| at.transform_point(p)));
        true
    } else if let Some(b) = shape.as_cuboid() {
        let h = b.half_extents;
        for k in 0..8 {
            let s = |bit: usize| if k & bit == 0 { -1.0 } else { 1.0 };
            out.push(at.transform_point(Vector::new(s(1) * h.x, s(2) * h.y, s(4) * h.z)));
        }
        true
    } else if let Some(c) = shape.as_cylinder() {
        // parry's cylinders stand along their local y; the corners are on the circle.
        for k in 0..CYLINDER_CORNERS {
            let t = k as f32 * std::f32::consts::TAU / CYLINDER_CORNERS as f32;
            let (sx, sz) = (c.radius * t.cos(), c.radius * t.sin());
            for y in [-c.half_height, c.half_height] {
                out.push(at.transform_point(Vector::new(sx, y, sz)));
            }
        }
        true
    } else if let Some(c) = shape.as_compound() {
        c.shapes()
            .iter()
            .all(|(local, s)| vertices(s, &(*at * *local), out))
    } else {
        false
    }
}

/// The object's centre of mass, world frame: its shapes' centroids weighted by volume.
fn centre_of_mass(o: &Object) -> Option<[f64; 3]> {
    let shapes = o.rigid_shapes()?;
    let pose = crate::world::to_parry_pose(o.pose());
    let (mut sum, mut total) = ([0.0f64; 3], 0.0f64);
    for s in shapes.iter() {
        let v = s.volume();
        let c = (pose * *s.collider_local()).transform_point(s.mass_properties(1.0).local_com);
        for (a, b) in sum.iter_mut().zip([c.x, c.y, c.z]) {
            *a += v * b as f64;
        }
        total += v;
    }
    (total > 0.0).then(|| sum.map(|a| a / total))
}

/// The convex hull of `points`, counter-clockwise (Andrew's monotone chain).
fn convex_hull(mut points: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    points.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    points.dedup_by(|a, b| (a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-9);
    if points.len() < 3 {
        return points;
    }
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut hull: Vec<[f64; 2]> = Vec::with_capacity(points.len() * 2);
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(points.iter())
        } else {
            Box::new(points.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}

/// How far `p` lies inside the counter-clockwise convex `polygon`: its distance to the
/// nearest edge line, negative outside.
fn inside_by(polygon: &[[f64; 2]], p: [f64; 2]) -> f64 {
    let n = polygon.len();
    (0..n)
        .map(|k| {
            let (a, b) = (polygon[k], polygon[(k + 1) % n]);
            let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
            let len = ex.hypot(ey);
            if len == 0.0 {
                return f64::INFINITY;
            }
            (ex * (p[1] - a[1]) - ey * (p[0] - a[0])) / len
        })
        .fold(f64::INFINITY, f64::min)
}

/// The highest fixed surface straight under `(x, y)` from height `from`, within `reach`
/// below it, facing up: (its height, part, shape index). `None` when there is none, or
/// when what is struck first does not face straight up.
fn floor_under(
    scene: &CollisionScene,
    fixed: &[usize],
    x: f64,
    y: f64,
    from: f64,
    reach: f64,
) -> Option<(f64, usize, usize)> {
    let ray = Ray::new(
        Vector::new(x as f32, y as f32, from as f32),
        Vector::new(0.0, 0.0, -1.0),
    );
    let mut best: Option<(f32, f32, usize, usize)> = None;
    for &p in fixed {
        let b = scene.aabb(p);
        if (x as f32) < b.mins.x
            || (x as f32) > b.maxs.x
            || (y as f32) < b.mins.y
            || (y as f32) > b.maxs.y
        {
            continue;
        }
        for (k, (shape, at)) in scene.parts[p].shapes.iter().enumerate() {
            if let Some(hit) = shape.cast_ray_and_get_normal(at, &ray, reach as f32, true) {
                if best.is_none_or(|(t, ..)| hit.time_of_impact < t) {
                    best = Some((hit.time_of_impact, hit.normal.z, p, k));
                }
            }
        }
    }
    let (t, nz, p, k) = best?;
    (t > 0.0 && nz >= UP).then_some((from - t as f64, p, k))
}

/// Whether fixed shape `shape` at `at` keeps clear of the object (`object` where it
/// stands, `lowered` where it lands) within `zone`: wholly at or below the support's
/// height `top` (a convex support struck facing up, `faces_up_here`, always is; a mesh
/// triangle by triangle), or farther than [`CLEARANCE`].
fn clear(
    shape: &SharedShape,
    at: &PPose,
    zone: &Aabb,
    top: f32,
    faces_up_here: bool,
    object: &[(SharedShape, PPose)],
    lowered: &[(SharedShape, PPose)],
) -> bool {
    let bounds = shape.compute_aabb(at);
    if !bounds.intersects(zone) || bounds.maxs.z <= top + FLAT {
        return true;
    }
    if faces_up_here && shape.is_convex() {
        return true;
    }
    if let Some(mesh) = shape.as_trimesh() {
        let local = zone.transform_by(&at.inverse());
        return mesh.bvh().intersect_aabb(&local).all(|t| {
            let tri = mesh.triangle(t);
            let world = [tri.a, tri.b, tri.c].map(|v| at.transform_point(v));
            world.iter().all(|v| v.z <= top + FLAT)
                || far(
                    &Triangle::new(world[0], world[1], world[2]),
                    &PPose::identity(),
                    object,
                    lowered,
                )
        });
    }
    if let Some(c) = shape.as_compound() {
        return c
            .shapes()
            .iter()
            .all(|(local, s)| clear(s, &(*at * *local), zone, top, false, object, lowered));
    }
    far(&*shape.0, at, object, lowered)
}

/// Whether `shape` at `at` is farther than [`CLEARANCE`] from every shape of the object,
/// where it stands and where it lands (an unsupported pair is not far).
fn far(
    shape: &dyn Shape,
    at: &PPose,
    object: &[(SharedShape, PPose)],
    lowered: &[(SharedShape, PPose)],
) -> bool {
    object.iter().chain(lowered).all(|(s, p)| {
        parry3d::query::distance(at, shape, p, &*s.0).is_ok_and(|d| d.distance > CLEARANCE)
    })
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn hull_of_a_square_with_an_inner_point() {
        let h = convex_hull(vec![
            [0.0, 0.0],
            [1.0, 0.0],
            [1.0, 1.0],
            [0.0, 1.0],
            [0.5, 0.5],
        ]);
        assert_eq!(h.len(), 4);
        assert!((inside_by(&h, [0.5, 0.5]) - 0.5).abs() < 1e-12);
        assert!((inside_by(&h, [0.9, 0.5]) - 0.1).abs() < 1e-12);
        assert!(inside_by(&h, [1.2, 0.5]) < 0.0);
    }
}
