//! Objects placed inside others. A pose where an object starts more than
//! [`crate::physics::StabilityParams::max_overlap`] inside another cannot be reached by putting it there,
//! and simulating it measures only how the solver pushes the two apart: rapier does so
//! chaotically (a 1 µm move of a cup placed into the bowl changes how far it is pushed by
//! up to 0.5 mm), so such an object is not stable, decided without simulating.
//!
//! With no limit (`max_overlap` infinite: the paper's definition, SCENE.md's), the object is
//! simulated anyway, but first pushed out of what it starts inside (`separated`), as
//! PyBullet's position correction does: then its verdict no longer hangs on a micrometre.

use super::collision::{CollisionScene, ContactParams, ContactPoint};
use crate::world::{Object, Pose, World};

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

/// The deepest overlap of object `i` with any other object, if deeper than `max_overlap`
/// (metres; none when infinite); `touching` gives the parts touching each of its parts,
/// `contact` what counts as touching.
pub(crate) fn overlap(
    scene: &CollisionScene,
    i: usize,
    touching: &[Vec<usize>],
    max_overlap: f64,
    contact: &ContactParams,
) -> Option<Overlap> {
    if max_overlap.is_infinite() {
        return None;
    }
    deepest_contact(scene, i, |p| touching[p].clone(), contact)
        .filter(|(c, _)| -c.distance > max_overlap)
        .map(|(c, other)| Overlap {
            object: i,
            other,
            depth: -c.distance,
        })
}

/// The deepest contact of object `i` with another object's part among those `touching`
/// each of its parts gives: (the contact, the other object).
fn deepest_contact(
    scene: &CollisionScene,
    i: usize,
    touching: impl Fn(usize) -> Vec<usize>,
    contact: &ContactParams,
) -> Option<(ContactPoint, usize)> {
    let mut deepest: Option<(ContactPoint, usize)> = None;
    for p in scene.object_parts(i) {
        for q in touching(p) {
            if let Some(c) = scene.part_contact(p, q, contact) {
                if deepest.is_none_or(|(d, _)| c.distance < d.distance) {
                    deepest = Some((c, scene.part_object(q)));
                }
            }
        }
    }
    deepest
}

/// Overlaps shallower than this are left to the solver, metres (its allowed error at a
/// 0.1 m length unit).
pub const SLOP: f64 = 5e-4;

/// Pushes per simulation at most: each moves one watched object out of the one it is
/// deepest inside.
const PUSHES: usize = 8;

/// `world` with each watched dynamic object pushed out of what it starts inside, the way
/// a solver's position correction would, without momentum: along the contact's shortest
/// way out (never down), shared with a dynamic other by their masses (the lighter moves
/// more; a static other does not move). `None` when nothing starts inside anything by
/// more than [`SLOP`]. Where the pushed cup ends varies by at most 0.5 mm over 1 µm
/// moves, where rapier's own push varied by up to 3 mm (see the module docs).
pub(crate) fn separated(world: &World, watch: &[usize], contact: &ContactParams) -> Option<World> {
    let mut w = world.clone();
    let mut moved = false;
    for _ in 0..PUSHES {
        let Some((i, j, v)) = deepest_push(&w, watch, contact) else {
            break;
        };
        let (o, other) = (w.objects().nth(i)?.clone(), w.objects().nth(j)?.clone());
        let share = if other.is_dynamic() {
            other.mass() / (o.mass() + other.mass())
        } else {
            1.0
        };
        w = shifted(&w, &o, [v[0] * share, v[1] * share, v[2].max(0.0) * share])?;
        if other.is_dynamic() {
            let k = 1.0 - share;
            w = shifted(&w, &other, [-v[0] * k, -v[1] * k, 0.0])?;
        }
        moved = true;
    }
    moved.then_some(w)
}

/// The first watched dynamic object starting more than [`SLOP`] inside another: (it, the
/// other, the way out).
fn deepest_push(
    w: &World,
    watch: &[usize],
    contact: &ContactParams,
) -> Option<(usize, usize, [f64; 3])> {
    let scene = CollisionScene::of(w);
    for &i in watch {
        if !w.objects().nth(i).is_some_and(|o| o.is_dynamic()) {
            continue;
        }
        let deepest = deepest_contact(&scene, i, |p| scene.touching_part(p, contact), contact);
        if let Some((c, j)) = deepest.filter(|(c, _)| c.distance < -SLOP) {
            // point1 lies on the object, point2 on the other, each inside the other one:
            // moving the object by point2 - point1 separates them.
            let v = [0, 1, 2].map(|k| c.point2[k] - c.point1[k]);
            return Some((i, j, v));
        }
    }
    None
}

/// `w` with `o` moved by `by` (world frame).
fn shifted(w: &World, o: &Object, by: [f64; 3]) -> Option<World> {
    let p = o.pose();
    let [x, y, z] = p.xyz();
    let to = Pose::try_new([x + by[0], y + by[1], z + by[2]], p.quaternion()).ok()?;
    w.move_object(o.name(), to).ok()
}
