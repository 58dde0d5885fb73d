//! `contact(W, O1, O2)` in the paper's three modes.

use super::PredicateError;
use crate::physics::{CollisionScene, ContactParams, ContactPoint};
use crate::world::World;

fn index(w: &World, name: &str) -> Result<usize, PredicateError> {
    w.index_of(name)
        .ok_or_else(|| PredicateError::World(w.unknown(name)))
}

/// Both objects given: do `a` and `b` touch (within `params.distance`)? An object does not
/// touch itself.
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
    let (i, j) = (index(w, a)?, index(w, b)?);
    Ok(CollisionScene::of(w).contact(i, j, params))
}

/// One object given: every object touching `a`, in world order.
pub fn contacts(w: &World, a: &str, params: &ContactParams) -> Result<Vec<String>, PredicateError> {
    let i = index(w, a)?;
    let names = w.names();
    Ok(CollisionScene::of(w)
        .touching(i, params)
        .into_iter()
        .map(|j| names[j].clone())
        .collect())
}

/// No object given: every touching pair, each once, the earlier-asserted object first,
/// sorted in world order.
pub fn contact_pairs(w: &World, params: &ContactParams) -> Vec<(String, String)> {
    let names = w.names();
    CollisionScene::of(w)
        .touching_pairs(params)
        .iter()
        .map(|&(i, j)| (names[i].clone(), names[j].clone()))
        .collect()
}
