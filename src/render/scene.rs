//! The render scene of a world: every visual part's shapes in the world frame, a colour per
//! part, and a BVH over all shapes for ray casting. Built once per world value.
//!
//! Shapes are rendered as boxes or triangle meshes: cylinders, spheres, capsules and convex
//! hulls are tessellated (32 segments around) once per shape, so that ray casting is fast
//! (parry casts rays on convex shapes by GJK, about 2 µs a ray; on a triangle mesh's BVH a
//! fraction of that) and both backends draw exactly the same triangles.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock, Weak};

use parry3d::bounding_volume::{Aabb, BoundingVolume};
use parry3d::math::Pose as PPose;
use parry3d::partitioning::{Bvh, BvhBuildStrategy};
use parry3d::shape::SharedShape;

use crate::world::{to_parry_pose, Entity, World};

/// A part that is seen: a rigid object or a link with visual shapes.
#[derive(Clone)]
pub struct RenderPart {
    /// What it is.
    pub entity: Entity,
    /// Its shapes placed in the world.
    pub shapes: Vec<(SharedShape, PPose)>,
    /// For each shape, whether it is convex (a primitive or a hull: its triangles face
    /// outwards, so faces turned away from the camera can be skipped).
    pub convex: Vec<bool>,
    /// For each convex shape, its face planes in the world, `(n, c)` with `n·x + c <= 0`
    /// inside: a ray meets a convex polyhedron in a few dozen dot products, much faster
    /// than through a triangle mesh's BVH, and at the same faces.
    pub planes: Vec<Option<Arc<[[f32; 4]]>>>,
    /// World bounds of all its shapes, `(min, max)`.
    pub bounds: ([f64; 3], [f64; 3]),
    /// Its colour, RGB in 0..1.
    pub color: [f32; 3],
    /// Each shape's world bounds, for the scene's BVH.
    pub boxes: Vec<Aabb>,
}

/// See the module docs.
pub struct RenderScene {
    /// The parts, in world order.
    pub parts: Vec<RenderPart>,
    /// For each BVH leaf: (part, shape within the part).
    pub(crate) leaves: Vec<(usize, usize)>,
    /// Over the leaves, built when a whole-scene ray cast first needs it (a visibility
    /// check casts only against the leaves in its view and never does).
    bvh: OnceLock<Bvh>,
    boxes: Vec<Aabb>,
}

/// A colour for an object without one: a fixed palette indexed by a hash of its type.
pub fn palette_color(key: &str) -> [f32; 3] {
    const PALETTE: [[f32; 3]; 10] = [
        [0.90, 0.45, 0.20],
        [0.25, 0.55, 0.85],
        [0.30, 0.70, 0.35],
        [0.85, 0.75, 0.25],
        [0.65, 0.40, 0.75],
        [0.85, 0.35, 0.45],
        [0.35, 0.75, 0.75],
        [0.60, 0.50, 0.35],
        [0.55, 0.60, 0.25],
        [0.45, 0.45, 0.60],
    ];
    let h = key
        .bytes()
        .fold(2166136261u32, |h, b| (h ^ b as u32).wrapping_mul(16777619));
    PALETTE[(h % PALETTE.len() as u32) as usize]
}

impl RenderScene {
    /// The render scene of `world`, built once per world value.
    pub fn of(world: &World) -> Arc<RenderScene> {
        world.cached(RenderScene::build)
    }

    fn build(world: &World) -> RenderScene {
        let mut parts = Vec::new();
        for (i, o) in world.objects().enumerate() {
            // Made once per object value: a world that moved one object re-places only it.
            let own = o.cached(ObjectParts::of);
            parts.extend(own.0.iter().map(|p| RenderPart {
                entity: match p.entity {
                    Entity::Link(_, l) => Entity::Link(i, l),
                    Entity::Object(_) => Entity::Object(i),
                },
                ..p.clone()
            }));
        }
        let mut leaves = Vec::new();
        let mut boxes: Vec<Aabb> = Vec::new();
        for (p, part) in parts.iter().enumerate() {
            for (k, b) in part.boxes.iter().enumerate() {
                leaves.push((p, k));
                boxes.push(*b);
            }
        }
        RenderScene {
            parts,
            leaves,
            bvh: OnceLock::new(),
            boxes,
        }
    }

    /// The BVH over the leaves (built on first use).
    pub(crate) fn bvh(&self) -> &Bvh {
        self.bvh
            .get_or_init(|| Bvh::from_leaves(BvhBuildStrategy::Binned, &self.boxes))
    }
}

/// One object's render parts, in the world frame; their entities name object 0 (the scene
/// puts in the object's index).
struct ObjectParts(Vec<RenderPart>);

impl ObjectParts {
    fn of(o: &crate::world::Object) -> ObjectParts {
        let mut parts = Vec::new();
        for vp in o.visual_parts() {
            let at = to_parry_pose(&vp.pose);
            let shapes: Vec<(SharedShape, PPose)> = vp
                .shapes
                .iter()
                .map(|s| (render_shape(s.collider()), at * *s.collider_local()))
                .collect();
            let convex: Vec<bool> = vp
                .shapes
                .iter()
                .map(|s| s.collider().as_trimesh().is_none())
                .collect();
            let planes = vp
                .shapes
                .iter()
                .zip(&shapes)
                .zip(&convex)
                .map(|((s, (_, world_at)), &c)| {
                    c.then(|| {
                        local_planes(s.collider())
                            .iter()
                            .map(|p| transform_plane(p, world_at))
                            .collect::<Arc<[[f32; 4]]>>()
                    })
                })
                .collect();
            let mut lo = [f64::INFINITY; 3];
            let mut hi = [f64::NEG_INFINITY; 3];
            for s in &vp.shapes {
                let (a, b) = s.aabb(&vp.pose);
                for k in 0..3 {
                    lo[k] = lo[k].min(a[k]);
                    hi[k] = hi[k].max(b[k]);
                }
            }
            let entity = match vp.link {
                Some(l) => Entity::Link(0, l),
                None => Entity::Object(0),
            };
            // Without a colour of its own, a link takes one by its name (a kitchen read from
            // a URDF shows its parts apart), an object by its type.
            let color = match (vp.rgba, vp.link, o.model()) {
                (Some(c), _, _) => [c[0] as f32, c[1] as f32, c[2] as f32],
                (None, Some(l), Some(m)) => palette_color(&m.links()[l].name),
                (None, _, _) => palette_color(o.type_name()),
            };
            let boxes = shapes
                .iter()
                .map(|(s, at)| s.compute_aabb(at).loosened(1e-5))
                .collect();
            parts.push(RenderPart {
                entity,
                shapes,
                convex,
                planes,
                bounds: (lo, hi),
                color,
                boxes,
            });
        }
        ObjectParts(parts)
    }
}

impl RenderScene {
    /// The parts of an entity: an object's (all its links, for a model) or a link's.
    pub fn entity_parts(&self, e: Entity) -> Vec<usize> {
        self.parts
            .iter()
            .enumerate()
            .filter(|(_, p)| match e {
                Entity::Object(i) => p.entity.object() == i,
                Entity::Link(..) => p.entity == e,
            })
            .map(|(k, _)| k)
            .collect()
    }

    /// World bounds of several parts.
    pub fn bounds_of(&self, parts: &[usize]) -> Option<([f64; 3], [f64; 3])> {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for &p in parts {
            let (a, b) = self.parts[p].bounds;
            for k in 0..3 {
                lo[k] = lo[k].min(a[k]);
                hi[k] = hi[k].max(b[k]);
            }
        }
        (lo[0] <= hi[0]).then_some((lo, hi))
    }
}

type ShapeCache = Mutex<HashMap<usize, (Weak<dyn parry3d::shape::Shape>, SharedShape)>>;

/// The shape a collision shape is rendered as: itself for boxes and triangle meshes, its
/// tessellation for the rest (cached per shape for the whole process).
fn render_shape(shape: &SharedShape) -> SharedShape {
    if shape.as_cuboid().is_some() || shape.as_trimesh().is_some() {
        return shape.clone();
    }
    static CACHE: OnceLock<ShapeCache> = OnceLock::new();
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    let key = Arc::as_ptr(&shape.0) as *const () as usize;
    let mut map = cache.lock().unwrap_or_else(|p| p.into_inner());
    if let Some((weak, made)) = map.get(&key) {
        if weak.upgrade().is_some_and(|s| Arc::ptr_eq(&s, &shape.0)) {
            return made.clone();
        }
    }
    let (vertices, triangles) = tessellate(shape.0.as_ref());
    let made = SharedShape::trimesh(vertices, triangles).unwrap_or_else(|_| shape.clone());
    map.retain(|_, (w, _)| w.strong_count() > 0);
    map.insert(key, (Arc::downgrade(&shape.0), made.clone()));
    made
}

/// Triangles of a parry shape in its own frame.
pub(crate) fn tessellate(shape: &dyn parry3d::shape::Shape) -> (Vec<glam::Vec3>, Vec<[u32; 3]>) {
    const SEGMENTS: u32 = 32;
    if let Some(c) = shape.as_cuboid() {
        c.to_trimesh()
    } else if let Some(c) = shape.as_cylinder() {
        c.to_trimesh(SEGMENTS)
    } else if let Some(b) = shape.as_ball() {
        b.to_trimesh(SEGMENTS, SEGMENTS / 2)
    } else if let Some(c) = shape.as_capsule() {
        c.to_trimesh(SEGMENTS, SEGMENTS / 2)
    } else if let Some(c) = shape.as_convex_polyhedron() {
        c.to_trimesh()
    } else if let Some(t) = shape.as_trimesh() {
        (t.vertices().to_vec(), t.indices().to_vec())
    } else {
        // Shapes spatula does not make: draw their bounding box.
        let bb = shape.compute_local_aabb();
        parry3d::shape::Cuboid::new(bb.half_extents()).to_trimesh()
    }
}

type PlaneCache = Mutex<HashMap<usize, (Weak<dyn parry3d::shape::Shape>, Arc<Vec<[f32; 4]>>)>>;

/// Face planes of a convex shape's tessellation in its own frame, outward normals, one per
/// distinct face (cached per shape for the whole process).
fn local_planes(shape: &SharedShape) -> Arc<Vec<[f32; 4]>> {
    static CACHE: OnceLock<PlaneCache> = OnceLock::new();
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    let key = Arc::as_ptr(&shape.0) as *const () as usize;
    if let Some((weak, made)) = cache.lock().unwrap_or_else(|p| p.into_inner()).get(&key) {
        if weak.upgrade().is_some_and(|s| Arc::ptr_eq(&s, &shape.0)) {
            return made.clone();
        }
    }
    let (vs, ts) = tessellate(shape.0.as_ref());
    let n = vs.len().max(1) as f32;
    let centre = vs.iter().fold(glam::Vec3::ZERO, |a, v| a + *v) / n;
    let mut planes: Vec<[f32; 4]> = Vec::new();
    for t in &ts {
        let (a, b, c) = (vs[t[0] as usize], vs[t[1] as usize], vs[t[2] as usize]);
        let mut normal = (b - a).cross(c - a);
        if normal.length() < 1e-12 {
            continue;
        }
        normal = normal.normalize();
        if normal.dot(a - centre) < 0.0 {
            normal = -normal;
        }
        let d = -normal.dot(a);
        // A sliver triangle's normal is rounding noise: a plane that leaves some vertex
        // outside is not a face of the hull, and would cut a slice off it.
        if vs.iter().any(|v| normal.dot(*v) + d > 1e-5) {
            continue;
        }
        let same = planes.iter().any(|p| {
            glam::Vec3::new(p[0], p[1], p[2]).dot(normal) > 0.99999 && (p[3] - d).abs() < 1e-6
        });
        if !same {
            planes.push([normal.x, normal.y, normal.z, d]);
        }
    }
    let made = Arc::new(planes);
    cache
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .insert(key, (Arc::downgrade(&shape.0), made.clone()));
    made
}

fn transform_plane(p: &[f32; 4], at: &PPose) -> [f32; 4] {
    let n = at.rotation * glam::Vec3::new(p[0], p[1], p[2]);
    let d = p[3] - n.dot(at.translation);
    [n.x, n.y, n.z, d]
}

/// Where a ray enters a convex polyhedron given by its planes, within `(0, max]`, and the
/// entering face's normal: `None` when it misses. A ray starting inside hits where it
/// leaves.
pub(crate) fn ray_convex(
    planes: &[[f32; 4]],
    o: glam::Vec3,
    d: glam::Vec3,
    max: f32,
) -> Option<(f32, glam::Vec3)> {
    let mut enter = f32::NEG_INFINITY;
    let mut exit = f32::INFINITY;
    let mut enter_n = glam::Vec3::ZERO;
    let mut exit_n = glam::Vec3::ZERO;
    for p in planes {
        let n = glam::Vec3::new(p[0], p[1], p[2]);
        let dist = n.dot(o) + p[3];
        let den = n.dot(d);
        if den.abs() < 1e-12 {
            if dist > 0.0 {
                return None;
            }
            continue;
        }
        let t = -dist / den;
        if den < 0.0 {
            if t > enter {
                enter = t;
                enter_n = n;
            }
        } else if t < exit {
            exit = t;
            exit_n = n;
        }
        if enter > exit {
            return None;
        }
    }
    let (t, n) = if enter >= 0.0 {
        (enter, enter_n)
    } else {
        (exit, exit_n)
    };
    (t >= 0.0 && t <= max && enter <= exit).then_some((t, n))
}

#[cfg(test)]
mod test {
    use super::*;

    /// Every vertex of `shape` (a convex polyhedron) is where a ray from outside, aimed
    /// at it from its centroid's side, first meets the planes: none cuts into the hull.
    fn hull_is_whole(shape: &SharedShape) -> Result<(), String> {
        let c = shape.as_convex_polyhedron().expect("a hull");
        let planes = local_planes(shape);
        let n = c.points().len() as f32;
        let centre = c.points().iter().fold(glam::Vec3::ZERO, |a, v| a + *v) / n;
        for &v in c.points() {
            let out = (v - centre).normalize();
            let from = v + out * 0.5;
            let (t, _) = ray_convex(&planes, from, -out, 1.0).ok_or("a ray missed")?;
            let short = 0.5 - t;
            if short < -2e-4 {
                return Err(format!(
                    "the ray to {v:?} enters {:.2} mm inside",
                    -short * 1e3
                ));
            }
        }
        Ok(())
    }

    #[test]
    fn hulls_are_drawn_whole() {
        // A finely tessellated cylinder: its hull's merged faces triangulate into slivers,
        // whose normals are rounding noise.
        let mut points = Vec::new();
        for k in 0..96 {
            let a = k as f32 * std::f32::consts::TAU / 96.0;
            for z in [0.0, 0.16] {
                points.push(glam::Vec3::new(
                    0.035 * a.cos(),
                    0.035 * a.sin(),
                    z + 1e-6 * (k % 3) as f32,
                ));
            }
        }
        let cylinder = SharedShape::convex_hull(&points).expect("a hull");
        hull_is_whole(&cylinder).unwrap();
        // The benchmark's meshes, where present.
        if let Some(dir) = crate::bench_scene::data_dir() {
            for file in [
                "jeroen_cup.stl",
                "milk.stl",
                "breakfast_cereal.stl",
                "bowl.stl",
            ] {
                let path = dir.join("resources/objects").join(file);
                let s =
                    crate::geometry::mesh_shape(&path, crate::geometry::MeshMode::Convex, [1.0; 3])
                        .unwrap();
                hull_is_whole(s.collider())
                    .map_err(|e| format!("{file}: {e}"))
                    .unwrap();
            }
        }
    }
}
