//! `stands-on`: an object resting on a support, as an object designator's `(on s)` means it.

use super::{contact, PredicateError};
use crate::physics::{CollisionScene, ContactParams};
use crate::world::{Entity, World};

/// What `o` would collide with where it is: everything it touches but what it stands on (a
/// robot's base on the floor; a kitchen's floor link, not its counter). The one test of a
/// robot pose: `navigating` refuses a goal with collisions, and a `(to reach)` or `(to see)`
/// location turns such candidates down.
pub fn collisions(
    w: &World,
    o: &str,
    params: &ContactParams,
) -> Result<Vec<String>, PredicateError> {
    let mut hit = Vec::new();
    for x in contact::contacts(w, o, params)? {
        if !stands_on(w, o, &x, params)? {
            hit.push(x);
        }
    }
    Ok(hit)
}

/// What `o` stands on where it is: the objects and links it touches and rests on.
pub fn supports(w: &World, o: &str, params: &ContactParams) -> Result<Vec<String>, PredicateError> {
    let mut out = Vec::new();
    for x in contact::contacts(w, o, params)? {
        if stands_on(w, o, &x, params)? {
            out.push(x);
        }
    }
    Ok(out)
}

/// How far an object's lowest point may lie from the support surface under it and still
/// stand on it, metres.
const RESTING: f64 = 0.01;

/// Does `o` stand on `s`? It touches `s`, and its lowest point rests on `s`'s top: within
/// 1 cm of it and above `s`'s own bottom, its centre over `s` (so a cup on the counter does
/// not stand on the table beside it, nor an object beside a thin tray on the tray). For a
/// model read from a URDF (a kitchen, a tray) and for a link of one, "its top" is the
/// surface straight under `o`'s centre: a counter at its height, a tray's floor, a
/// drawer's floor between its walls.
pub fn stands_on(
    w: &World,
    o: &str,
    s: &str,
    params: &ContactParams,
) -> Result<bool, PredicateError> {
    let (olo, ohi) = w.entity_aabb(w.resolve(o)?);
    let support = w.resolve(s)?;
    let (slo, shi) = w.entity_aabb(support);
    let (cx, cy) = ((olo[0] + ohi[0]) / 2.0, (olo[1] + ohi[1]) / 2.0);
    if !(slo[0] <= cx && cx <= shi[0] && slo[1] <= cy && cy <= shi[1]) {
        return Ok(false);
    }
    let bottom = olo[2];
    let model_part = match support {
        Entity::Object(i) => w
            .objects()
            .nth(i)
            .is_some_and(|x| x.articulation().is_some()),
        Entity::Link(..) => true,
    };
    if model_part {
        let scene = CollisionScene::of(w);
        let parts = scene.entity_parts(support);
        let Some(top) = scene.height_under(&parts, cx, cy, bottom + RESTING) else {
            return Ok(false);
        };
        return Ok(bottom >= top - RESTING && contact(w, o, s, params)?);
    }
    Ok(bottom >= shi[2] - RESTING && bottom > slo[2] + 0.001 && contact(w, o, s, params)?)
}
