//! `contact(W, O1, O2)` in the paper's three modes. Objects and links are named alike
//! (see `world::Entity`); parts of one object never touch each other.

use super::PredicateError;
use crate::physics::{CollisionScene, ContactParams, ContactPoint};
use crate::world::{Entity, World};

/// Both given: do `a` and `b` touch (within `params.distance`)? An object does not touch
/// itself or its own links.
pub fn contact(
    w: &World,
    a: &str,
    b: &str,
    params: &ContactParams,
) -> Result<bool, PredicateError> {
    Ok(contact_point(w, a, b, params)?.is_some())
}

/// The closest contact of `a` and `b`, if they touch.
pub fn contact_point(
    w: &World,
    a: &str,
    b: &str,
    params: &ContactParams,
) -> Result<Option<ContactPoint>, PredicateError> {
    let (ea, eb) = (w.resolve(a)?, w.resolve(b)?);
    let scene = CollisionScene::of(w);
    Ok(scene.contact(&scene.entity_parts(ea), &scene.entity_parts(eb), params))
}

/// One given: everything touching `a` (objects, or links of articulated objects), in world
/// order.
pub fn contacts(w: &World, a: &str, params: &ContactParams) -> Result<Vec<String>, PredicateError> {
    let scene = CollisionScene::of(w);
    let parts = scene.entity_parts(w.resolve(a)?);
    let mut entities: Vec<Entity> = scene
        .touching(&parts, params)
        .into_iter()
        .map(|p| scene.part_entity(p))
        .collect();
    entities.sort();
    entities.dedup();
    Ok(entities.into_iter().map(|e| w.entity_name(e)).collect())
}

/// None given: every touching pair of different objects (or their links), each once, the
/// earlier one first, in world order.
pub fn contact_pairs(w: &World, params: &ContactParams) -> Vec<(String, String)> {
    let scene = CollisionScene::of(w);
    scene
        .touching_pairs(params)
        .iter()
        .map(|&(p, q)| {
            (
                w.entity_name(scene.part_entity(p)),
                w.entity_name(scene.part_entity(q)),
            )
        })
        .collect()
}
