//! Objects placed inside others. A pose where an object starts more than
//! [`StabilityParams::max_overlap`] inside another cannot be reached by putting it there,
//! and simulating it measures only how the solver pushes the two apart: rapier does so
//! chaotically (a 1 µm move of a cup placed into the bowl changes how far it is pushed by
//! up to 0.5 mm), so such an object is not stable, decided without simulating.

use super::collision::CollisionScene;
use super::stability::StabilityParams;

/// An object starting inside another.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Overlap {
    /// The object, world order.
    pub object: usize,
    /// The one it is deepest inside.
    pub other: usize,
    /// How deep, metres.
    pub depth: f64,
}

/// The deepest overlap of object `i` with any other object, if deeper than
/// `params.max_overlap`; `touching` gives the parts touching each of its parts.
pub(crate) fn overlap(
    scene: &CollisionScene,
    i: usize,
    touching: &[Vec<usize>],
    params: &StabilityParams,
) -> Option<Overlap> {
    if params.max_overlap.is_infinite() {
        return None;
    }
    let mut deepest: Option<Overlap> = None;
    for p in scene.object_parts(i) {
        for &q in &touching[p] {
            let Some(c) = scene.part_contact(p, q, &params.contact) else {
                continue;
            };
            let depth = -c.distance;
            if depth > params.max_overlap && deepest.is_none_or(|d| depth > d.depth) {
                deepest = Some(Overlap {
                    object: i,
                    other: scene.part_object(q),
                    depth,
                });
            }
        }
    }
    deepest
}
