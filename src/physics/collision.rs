//! The collision scene of a world: every object's shapes placed in the world frame, their
//! bounds, and which objects touch.
//!
//! Built on demand from a world value and cached with it ([`World::cached`]), so repeated
//! contact queries on one world cost one build. Contact is *real* contact: two objects touch
//! when some pair of their shapes is closer than [`ContactParams::distance`] (default 1 mm)
//! or interpenetrates. Rapier's "predicted" contacts, up to 2 cm apart, are not contacts.

use std::sync::{Arc, OnceLock};

use parry3d::bounding_volume::{Aabb, BoundingVolume};
use parry3d::math::Pose as PPose;
use parry3d::query;
use parry3d::shape::SharedShape;

use crate::world::{to_parry_pose, World};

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

/// An object's shapes in the world frame.
pub(crate) struct PlacedObject {
    pub(crate) parts: Vec<(SharedShape, PPose)>,
    pub(crate) aabb: Aabb,
}

/// The collision view of one world value. See the module docs.
pub struct CollisionScene {
    pub(crate) objects: Vec<PlacedObject>,
    default_pairs: OnceLock<Arc<Vec<(usize, usize)>>>,
}

impl CollisionScene {
    /// The scene of `world`, built once per world value.
    pub fn of(world: &World) -> Arc<CollisionScene> {
        world.cached(CollisionScene::build)
    }

    fn build(world: &World) -> CollisionScene {
        let objects = world
            .objects()
            .map(|o| {
                let pose = to_parry_pose(o.pose());
                let parts: Vec<(SharedShape, PPose)> = o
                    .shapes()
                    .iter()
                    .map(|s| (s.collider().clone(), pose * *s.collider_local()))
                    .collect();
                let mut aabb = Aabb::new_invalid();
                for (shape, p) in &parts {
                    aabb.merge(&shape.compute_aabb(p));
                }
                PlacedObject { parts, aabb }
            })
            .collect();
        CollisionScene {
            objects,
            default_pairs: OnceLock::new(),
        }
    }

    /// Number of objects (world order).
    pub fn len(&self) -> usize {
        self.objects.len()
    }

    /// True for a scene without objects.
    pub fn is_empty(&self) -> bool {
        self.objects.is_empty()
    }

    /// World bounds of object `i`.
    pub fn aabb(&self, i: usize) -> Aabb {
        self.objects[i].aabb
    }

    /// The closest contact between objects `i` and `j` if they are within
    /// `params.distance` of each other; `None` when they do not touch.
    pub fn contact(&self, i: usize, j: usize, params: &ContactParams) -> Option<ContactPoint> {
        if i == j {
            return None;
        }
        let eps = params.distance as f32;
        let (a, b) = (&self.objects[i], &self.objects[j]);
        if !a.aabb.loosened(eps).intersects(&b.aabb) {
            return None;
        }
        let mut best: Option<ContactPoint> = None;
        for (sa, pa) in &a.parts {
            for (sb, pb) in &b.parts {
                if let Some(c) = shape_contact(sa, pa, sb, pb, eps) {
                    if best.is_none_or(|b| c.distance < b.distance) {
                        best = Some(c);
                    }
                }
            }
        }
        best
    }

    /// Every touching pair `(i, j)` with `i < j`, in order.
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
        let mut order: Vec<usize> = (0..self.objects.len()).collect();
        let lo = |i: usize| self.objects[i].aabb.mins.x - eps;
        order.sort_by(|&a, &b| lo(a).total_cmp(&lo(b)));
        let mut pairs = Vec::new();
        for (k, &i) in order.iter().enumerate() {
            let hi = self.objects[i].aabb.maxs.x + eps;
            for &j in &order[k + 1..] {
                if lo(j) > hi {
                    break;
                }
                if self.contact(i, j, params).is_some() {
                    pairs.push((i.min(j), i.max(j)));
                }
            }
        }
        pairs.sort_unstable();
        pairs
    }

    /// Objects touching object `i`, in world order.
    pub fn touching(&self, i: usize, params: &ContactParams) -> Vec<usize> {
        let pairs = self.touching_pairs(params);
        let mut out: Vec<usize> = pairs
            .iter()
            .filter_map(|&(a, b)| {
                if a == i {
                    Some(b)
                } else if b == i {
                    Some(a)
                } else {
                    None
                }
            })
            .collect();
        out.sort_unstable();
        out
    }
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
