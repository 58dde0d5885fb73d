//! The collision scene of a world: every object's shapes placed in the world frame, their
//! bounds, and which objects touch.
//!
//! Built on demand from a world value and cached with it ([`World::cached`]), so repeated
//! contact queries on one world cost one build. Contact is *real* contact: two objects touch
//! when some pair of their shapes is closer than [`ContactParams::distance`] (default 1 mm)
//! or interpenetrates. Rapier's "predicted" contacts, up to 2 cm apart, are not contacts.

use std::ops::Range;
use std::sync::{Arc, OnceLock};

use parry3d::bounding_volume::{Aabb, BoundingVolume};
use parry3d::math::Pose as PPose;
use parry3d::query;
use parry3d::shape::SharedShape;

use crate::world::{to_parry_pose, Entity, World};

/// How close two shapes must be to count as touching.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactParams {
    /// Largest gap between two shapes that still counts as contact, metres (default
    /// `0.001`). It must exceed the 0.1 mm placement gap that spatula leaves between a
    /// placed object and its support, and the sub-millimetre jitter of settled objects.
    pub distance: f64,
}

impl Default for ContactParams {
    fn default() -> Self {
        ContactParams { distance: 1e-3 }
    }
}

/// One contact between two objects: the closest pair of points of their closest shapes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactPoint {
    /// Point on the first object's surface, world frame (metres).
    pub point1: [f64; 3],
    /// Point on the second object's surface, world frame (metres).
    pub point2: [f64; 3],
    /// Signed distance between the shapes: negative when they interpenetrate (metres).
    pub distance: f64,
}

/// A part's shapes in the world frame.
pub(crate) struct PlacedPart {
    /// The object it belongs to.
    pub(crate) object: usize,
    /// Its link, for a part of an articulated object.
    pub(crate) link: Option<usize>,
    pub(crate) shapes: Vec<(SharedShape, PPose)>,
    pub(crate) aabb: Aabb,
    pub(crate) dynamic: bool,
}

/// One object's parts in the world frame: link, shapes, bounds.
#[allow(clippy::type_complexity)]
struct ObjectParts(Vec<(Option<usize>, Vec<(SharedShape, PPose)>, Aabb)>);

impl ObjectParts {
    fn of(o: &crate::world::Object) -> ObjectParts {
        ObjectParts(
            o.parts()
                .into_iter()
                .map(|part| {
                    let pose = to_parry_pose(&part.pose);
                    let shapes: Vec<(SharedShape, PPose)> = part
                        .shapes
                        .iter()
                        .map(|s| (s.collider().clone(), pose * *s.collider_local()))
                        .collect();
                    let mut aabb = Aabb::new_invalid();
                    for (shape, p) in &shapes {
                        aabb.merge(&shape.compute_aabb(p));
                    }
                    (part.link, shapes, aabb)
                })
                .collect(),
        )
    }
}

/// The collision view of one world value. See the module docs.
///
/// It works on **parts**: a rigid object is one part, an articulated object one part per
/// link with collision shapes. Parts of the same object never count as touching each
/// other (a robot's links overlap at their joints).
pub struct CollisionScene {
    pub(crate) parts: Vec<PlacedPart>,
    object_parts: Vec<Range<usize>>,
    default_pairs: OnceLock<Arc<Vec<(usize, usize)>>>,
}

impl CollisionScene {
    /// The scene of `world`, built once per world value.
    pub fn of(world: &World) -> Arc<CollisionScene> {
        world.cached(CollisionScene::build)
    }

    fn build(world: &World) -> CollisionScene {
        let mut parts = Vec::new();
        let mut object_parts = Vec::with_capacity(world.len());
        for (i, o) in world.objects().enumerate() {
            let start = parts.len();
            // Placed once per object value: a world that moved one object re-places only it.
            let own = o.cached(ObjectParts::of);
            parts.extend(own.0.iter().map(|(link, shapes, aabb)| PlacedPart {
                object: i,
                link: *link,
                shapes: shapes.clone(),
                aabb: *aabb,
                dynamic: o.is_dynamic(),
            }));
            object_parts.push(start..parts.len());
        }
        CollisionScene {
            parts,
            object_parts,
            default_pairs: OnceLock::new(),
        }
    }

    /// Number of parts.
    pub fn len(&self) -> usize {
        self.parts.len()
    }

    /// True for a scene without parts.
    pub fn is_empty(&self) -> bool {
        self.parts.is_empty()
    }

    /// World bounds of part `p`.
    pub fn aabb(&self, p: usize) -> Aabb {
        self.parts[p].aabb
    }

    /// The parts of object `i`.
    pub fn object_parts(&self, i: usize) -> Range<usize> {
        self.object_parts[i].clone()
    }

    /// The parts of an entity: all of an object's, or the one of a link (none for a link
    /// without collision shapes).
    pub fn entity_parts(&self, e: Entity) -> Vec<usize> {
        match e {
            Entity::Object(i) => self.object_parts(i).collect(),
            Entity::Link(i, l) => self
                .object_parts(i)
                .filter(|&p| self.parts[p].link == Some(l))
                .collect(),
        }
    }

    /// The entity a part stands for: its link, or its (rigid) object.
    pub fn part_entity(&self, p: usize) -> Entity {
        let part = &self.parts[p];
        match part.link {
            Some(l) => Entity::Link(part.object, l),
            None => Entity::Object(part.object),
        }
    }

    /// The object of part `p`.
    pub fn part_object(&self, p: usize) -> usize {
        self.parts[p].object
    }

    /// Whether part `p` belongs to a dynamic object.
    pub fn part_dynamic(&self, p: usize) -> bool {
        self.parts[p].dynamic
    }

    /// The closest contact between parts `p` and `q` if they are within
    /// `params.distance` of each other; `None` when they do not touch or belong to the same
    /// object.
    pub fn part_contact(&self, p: usize, q: usize, params: &ContactParams) -> Option<ContactPoint> {
        let (a, b) = (&self.parts[p], &self.parts[q]);
        if a.object == b.object {
            return None;
        }
        let eps = params.distance as f32;
        if !a.aabb.loosened(eps).intersects(&b.aabb) {
            return None;
        }
        let mut best: Option<ContactPoint> = None;
        for (sa, pa) in &a.shapes {
            for (sb, pb) in &b.shapes {
                if let Some(c) = shape_contact(sa, pa, sb, pb, eps) {
                    if best.is_none_or(|b| c.distance < b.distance) {
                        best = Some(c);
                    }
                }
            }
        }
        best
    }

    /// Whether parts `p` and `q` (of different objects) touch: [`Self::part_contact`] is
    /// some, told without finding the closest of their contacts.
    pub fn parts_touch(&self, p: usize, q: usize, params: &ContactParams) -> bool {
        let (a, b) = (&self.parts[p], &self.parts[q]);
        if a.object == b.object {
            return false;
        }
        let eps = params.distance as f32;
        if !a.aabb.loosened(eps).intersects(&b.aabb) {
            return false;
        }
        a.shapes.iter().any(|(sa, pa)| {
            b.shapes
                .iter()
                .any(|(sb, pb)| shapes_touch(sa, pa, sb, pb, eps))
        })
    }

    /// The closest contact between any part of `a` and any part of `b`.
    pub fn contact(
        &self,
        a: &[usize],
        b: &[usize],
        params: &ContactParams,
    ) -> Option<ContactPoint> {
        let mut best: Option<ContactPoint> = None;
        for &p in a {
            for &q in b {
                if let Some(c) = self.part_contact(p, q, params) {
                    if best.is_none_or(|b| c.distance < b.distance) {
                        best = Some(c);
                    }
                }
            }
        }
        best
    }

    /// Every touching pair of parts `(p, q)` with `p < q` from different objects, in order.
    pub fn touching_pairs(&self, params: &ContactParams) -> Arc<Vec<(usize, usize)>> {
        if *params == ContactParams::default() {
            self.default_pairs
                .get_or_init(|| Arc::new(self.compute_pairs(params)))
                .clone()
        } else {
            Arc::new(self.compute_pairs(params))
        }
    }

    fn compute_pairs(&self, params: &ContactParams) -> Vec<(usize, usize)> {
        let eps = params.distance as f32;
        // Sweep along x over bounds loosened by the contact distance.
        let mut order: Vec<usize> = (0..self.parts.len()).collect();
        let lo = |i: usize| self.parts[i].aabb.mins.x - eps;
        order.sort_by(|&a, &b| lo(a).total_cmp(&lo(b)));
        let mut pairs = Vec::new();
        for (k, &i) in order.iter().enumerate() {
            let hi = self.parts[i].aabb.maxs.x + eps;
            for &j in &order[k + 1..] {
                if lo(j) > hi {
                    break;
                }
                if self.parts_touch(i, j, params) {
                    pairs.push((i.min(j), i.max(j)));
                }
            }
        }
        pairs.sort_unstable();
        pairs
    }

    /// The parts touching part `p`, sorted: a bounds test against every part and the
    /// narrow phase only where bounds meet, so the cost is that of the few parts near `p`
    /// however many objects the scene holds elsewhere (no scene-wide pair list is made).
    pub fn touching_part(&self, p: usize, params: &ContactParams) -> Vec<usize> {
        let eps = params.distance as f32;
        let near = self.parts[p].aabb.loosened(eps);
        (0..self.parts.len())
            .filter(|&q| q != p && near.intersects(&self.parts[q].aabb))
            .filter(|&q| self.parts_touch(p, q, params))
            .collect()
    }

    /// Parts touching any of `shapes` (placed in the world), except those `skip` rejects,
    /// sorted. For shapes that are not in the scene, such as a robot arm at a candidate
    /// configuration.
    pub fn parts_touching_shapes(
        &self,
        shapes: &[(SharedShape, PPose)],
        skip: impl Fn(usize) -> bool,
        params: &ContactParams,
    ) -> Vec<usize> {
        let eps = params.distance as f32;
        let boxes: Vec<Aabb> = shapes
            .iter()
            .map(|(s, p)| s.compute_aabb(p).loosened(eps))
            .collect();
        let mut all = Aabb::new_invalid();
        for b in &boxes {
            all.merge(b);
        }
        let mut out = Vec::new();
        for (q, part) in self.parts.iter().enumerate() {
            if skip(q) || !all.intersects(&part.aabb) {
                continue;
            }
            let hit = shapes.iter().zip(&boxes).any(|((sa, pa), ba)| {
                ba.intersects(&part.aabb)
                    && part
                        .shapes
                        .iter()
                        .any(|(sb, pb)| shapes_touch(sa, pa, sb, pb, eps))
            });
            if hit {
                out.push(q);
            }
        }
        out
    }

    /// The height of the highest point of `parts` straight under `(x, y)`, at or below
    /// `from` (metres), by a ray cast down; `None` when nothing of them lies there.
    pub fn height_under(&self, parts: &[usize], x: f64, y: f64, from: f64) -> Option<f64> {
        self.cast(parts, [x, y, from], [0.0, 0.0, -1.0], f64::MAX)
            .map(|t| from - t)
    }

    /// How far a ray from `origin` along the unit vector `dir` travels before it meets one
    /// of `parts`, up to `max` metres; 0 when `origin` lies inside one (shapes are solid);
    /// `None` when it meets none.
    pub fn cast(&self, parts: &[usize], origin: [f64; 3], dir: [f64; 3], max: f64) -> Option<f64> {
        self.cast_with_normal(parts, origin, dir, max)
            .map(|(t, _)| t)
    }

    /// [`CollisionScene::cast`] with the normal of the face met (as parry reports it: the
    /// face's outward normal for convex shapes and the triangle's normal for meshes).
    pub fn cast_with_normal(
        &self,
        parts: &[usize],
        origin: [f64; 3],
        dir: [f64; 3],
        max: f64,
    ) -> Option<(f64, [f64; 3])> {
        use parry3d::query::Ray;
        let v = |a: [f64; 3]| parry3d::math::Vector::new(a[0] as f32, a[1] as f32, a[2] as f32);
        let ray = Ray::new(v(origin), v(dir));
        let end: [f64; 3] = std::array::from_fn(|k| origin[k] + dir[k] * max.min(1e3));
        let (lo, hi): ([f64; 3], [f64; 3]) = (
            std::array::from_fn(|k| origin[k].min(end[k])),
            std::array::from_fn(|k| origin[k].max(end[k])),
        );
        parts
            .iter()
            .filter(|&&p| {
                let b = &self.parts[p].aabb;
                let (bl, bh) = (
                    [b.mins.x, b.mins.y, b.mins.z],
                    [b.maxs.x, b.maxs.y, b.maxs.z],
                );
                (0..3).all(|k| bl[k] as f64 <= hi[k] && lo[k] <= bh[k] as f64)
            })
            .flat_map(|&p| self.parts[p].shapes.iter())
            .filter_map(|(shape, pose)| shape.cast_ray_and_get_normal(pose, &ray, max as f32, true))
            .fold(
                None,
                |best: Option<parry3d::query::RayIntersection>, h| match best {
                    Some(b) if b.time_of_impact <= h.time_of_impact => Some(b),
                    _ => Some(h),
                },
            )
            .map(|h| {
                let n = h.normal;
                (
                    f64::from(h.time_of_impact),
                    [n.x as f64, n.y as f64, n.z as f64],
                )
            })
    }

    /// Parts of other objects touching any of `parts`, sorted. From the scene's pair list
    /// when it has been made already; else part by part ([`CollisionScene::touching_part`]),
    /// so a robot tried at a candidate pose pays for what is near it, not for every pair
    /// of a kitchen's links.
    pub fn touching(&self, parts: &[usize], params: &ContactParams) -> Vec<usize> {
        let cached = (*params == ContactParams::default())
            .then(|| self.default_pairs.get())
            .flatten();
        let mut out: Vec<usize> = match cached {
            Some(pairs) => pairs
                .iter()
                .filter_map(|&(a, b)| {
                    if parts.contains(&a) {
                        Some(b)
                    } else if parts.contains(&b) {
                        Some(a)
                    } else {
                        None
                    }
                })
                .collect(),
            None => parts
                .iter()
                .flat_map(|&p| self.touching_part(p, params))
                .collect(),
        };
        out.retain(|q| !parts.contains(q));
        out.sort_unstable();
        out.dedup();
        out
    }
}

/// Whether two placed shapes touch (within `eps`): what [`shape_contact`] says, without
/// the contact's points. Shapes that overlap are told by an intersection test (GJK), not
/// by the penetration depth (EPA) a contact would compute; only shapes that do not overlap
/// ask the contact query whether they are within `eps`.
fn shapes_touch(sa: &SharedShape, pa: &PPose, sb: &SharedShape, pb: &PPose, eps: f32) -> bool {
    let ba = sa.compute_aabb(pa).loosened(eps);
    if !ba.intersects(&sb.compute_aabb(pb)) {
        return false;
    }
    if query::intersection_test(pa, &*sa.0, pb, &*sb.0).is_ok_and(|i| i.intersecting) {
        return true;
    }
    shape_contact(sa, pa, sb, pb, eps).is_some()
}

fn shape_contact(
    sa: &SharedShape,
    pa: &PPose,
    sb: &SharedShape,
    pb: &PPose,
    eps: f32,
) -> Option<ContactPoint> {
    let ba = sa.compute_aabb(pa).loosened(eps);
    if !ba.intersects(&sb.compute_aabb(pb)) {
        return None;
    }
    // Every pair of our shape kinds is supported by parry's dispatcher (convex pairs by
    // GJK/EPA, meshes through their BVH); an unsupported pair would be a parry change, and
    // reads as "not touching" rather than a crash.
    let c = query::contact(pa, &*sa.0, pb, &*sb.0, eps).ok().flatten()?;
    if c.dist > eps {
        return None;
    }
    let p = |v: parry3d::math::Vector| [v.x as f64, v.y as f64, v.z as f64];
    Some(ContactPoint {
        point1: p(c.point1),
        point2: p(c.point2),
        distance: c.dist as f64,
    })
}

#[cfg(test)]
mod test {
    use super::*;
    use crate::world::kitchen_world;

    #[test]
    fn touching_part_by_part_is_what_the_pair_list_says() {
        // The robot (many links, some touching the floor) and every object of the kitchen.
        let w = kitchen_world();
        let params = ContactParams::default();
        let fresh = CollisionScene::build(&w);
        let listed = CollisionScene::build(&w);
        listed.touching_pairs(&params);
        let mut some = 0;
        for (i, _) in w.objects().enumerate() {
            let parts: Vec<usize> = fresh.object_parts(i).collect();
            let by_parts = fresh.touching(&parts, &params);
            assert_eq!(by_parts, listed.touching(&parts, &params), "object {i}");
            some += by_parts.len();
        }
        assert!(some > 0, "the kitchen's objects touch something");
    }

    #[test]
    fn parts_touch_when_and_only_when_they_have_a_contact() {
        // Every pair of the kitchen's parts, overlapping, within the contact distance or
        // apart, and the robot moved into the counter so that its links overlap it.
        let w = kitchen_world();
        let into = w
            .move_object("pr2", crate::world::Pose::from_xyz(1.2, 0.6, 0.0))
            .unwrap();
        let params = ContactParams::default();
        for world in [&w, &into] {
            let scene = CollisionScene::build(world);
            let mut touching = 0;
            for p in 0..scene.parts.len() {
                for q in 0..scene.parts.len() {
                    let c = scene.part_contact(p, q, &params).is_some();
                    assert_eq!(scene.parts_touch(p, q, &params), c, "parts {p} and {q}");
                    touching += c as usize;
                }
            }
            assert!(touching > 0);
        }
    }
}
