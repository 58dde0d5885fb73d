//! Objects ride with what they stand in: when joints move links (a drawer slides out, a
//! tray on a robot turns), what stands on those links moves with them.
//!
//! Support is [`stands_on`] in the world before the joints move (it touches the link and
//! rests on the surface under its centre, within 1 cm), so a spoon on a drawer's floor
//! rides and a cup on the counter above the drawer does not. What stands on a rider rides
//! too (a cup on a plate in the drawer), and what a rider holds moves with its
//! holder as [`World::move_objects`] moves it. Objects held by a robot's arm stay in
//! their holder's care and are not decided here.

use super::{stands_on, PredicateError};
use crate::physics::ContactParams;
use crate::world::{Entity, Pose, World};

/// A link counts as moved when its pose changed by more than this, metres or radians.
const MOVED: f64 = 1e-9;

/// Room around a moved link within which an object may stand on it, metres: the 1 cm of
/// [`stands_on`] and a margin.
const NEAR: f64 = 0.02;

/// A new world where the articulated object `name` has the joint values `values`, and
/// every object standing on a link those joints move has moved with that link, keeping
/// its pose relative to it. Fails, changing nothing, when `name` is unknown or rigid or a
/// joint value is refused.
pub fn set_joints(
    w: &World,
    name: &str,
    values: &[(&str, f64)],
    params: &ContactParams,
) -> Result<World, PredicateError> {
    let after = w.update_articulation(name, |a| a.with_joints(values))?;
    let i = w.index_of(name).expect("update_articulation found it");
    let (old, new) = (
        w.objects().nth(i).expect("index"),
        after.objects().nth(i).expect("index"),
    );
    let links = old.articulation().expect("articulated").link_poses().len();
    let moved: Vec<(usize, Pose, Pose)> = (0..links)
        .filter_map(|l| {
            let (a, b) = (old.link_pose(l)?, new.link_pose(l)?);
            (a.distance(&b) > MOVED || a.angle_to(&b) > MOVED).then_some((l, a, b))
        })
        .collect();
    if moved.is_empty() {
        return Ok(after);
    }
    let riders = riders(w, i, &moved, params)?;
    let moves: Vec<(&str, Pose)> = riders
        .iter()
        .map(|(o, k)| {
            let (_, a, b) = &moved[*k];
            let rel = a.isometry().inverse() * w.pose(o).expect("a rider exists").isometry();
            (o.as_str(), b.compose(&Pose::from_isometry(rel)))
        })
        .collect();
    Ok(after.move_objects(&moves)?)
}

/// The objects standing on the moved links of object `owner` in `w`, directly or on other
/// riders, each with the index in `moved` of the link that carries it.
fn riders(
    w: &World,
    owner: usize,
    moved: &[(usize, Pose, Pose)],
    params: &ContactParams,
) -> Result<Vec<(String, usize)>, PredicateError> {
    let free: Vec<&str> = w
        .objects()
        .enumerate()
        .filter(|(k, o)| *k != owner && o.articulation().is_none() && w.holder(o.name()).is_none())
        .map(|(_, o)| o.name())
        .collect();
    let mut carriers: Vec<(Entity, usize)> = moved
        .iter()
        .enumerate()
        .map(|(k, (l, _, _))| (Entity::Link(owner, *l), k))
        .collect();
    let mut out: Vec<(String, usize)> = Vec::new();
    let mut next = 0;
    while next < carriers.len() {
        let (carrier, k) = carriers[next];
        next += 1;
        let (lo, hi) = w.entity_aabb(carrier);
        for &o in &free {
            if out.iter().any(|(x, _)| x == o) {
                continue;
            }
            let (olo, ohi) = w.entity_aabb(w.resolve(o)?);
            let apart = (0..3).any(|d| olo[d] > hi[d] + NEAR || ohi[d] < lo[d] - NEAR);
            if apart || !stands_on(w, o, &w.entity_name(carrier), params)? {
                continue;
            }
            out.push((o.to_string(), k));
            carriers.push((w.resolve(o)?, k));
        }
    }
    Ok(out)
}
