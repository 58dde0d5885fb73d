//! Containers: links with an inside (a drawer's box, a fridge behind its door), the joint
//! that opens each, its handle, and the space inside.
//!
//! A link is a container when its class (by the naming table of [`crate::world::Classes`])
//! is a kind of `container`, or when, unnamed, a prismatic joint moves it; and when its
//! geometry has an inside: from the middle of its bounds, which must be empty, rays along
//! the link's own axes meet a floor below and walls on at least three of the four sides
//! (its own shapes, or a door's). The inside is the box those rays span, in the link's
//! frame; its floors are the upward faces under its middle (the bottom, shelves), each with
//! the room above it.
//!
//! How it opens comes from its class's `(opens ...)`: `joint`, its own joint (a drawer);
//! `door`, a link on a movable joint under it (a fridge's door). Its handle is a link of
//! class `handle` under what opens (the door's, the drawer's), if there is one.

use crate::physics::CollisionScene;
use crate::predicates::PredicateError;
use crate::robot::{JointKind, Model};
use crate::world::{Entity, Pose, World, WorldError};

/// The smallest inside a container has along each axis, metres: less is a slot, not a box.
const MIN_INSIDE: f64 = 0.02;

/// Rays that meet something closer than this did not leave the wall they started in.
const TOUCHING: f64 = 1e-4;

/// The room a shelf needs above it to count as a floor, metres. A ray down meets a mesh
/// board's underside as well as its top, and both faces look the same to it: the room
/// between them is the board's thickness, under this for the boards of real kitchens
/// (PyCRAM's fridge shelves are 3.3 cm).
const MIN_ROOM: f64 = 0.05;

/// What spatula knows of one container.
#[derive(Clone, Debug, PartialEq)]
pub struct Container {
    /// The container link, as [`World::entity_name`] names it.
    pub name: String,
    /// The model it is a link of (the kitchen).
    pub object: String,
    /// Its class: the naming table's, or `container` for an unnamed link.
    pub class: String,
    /// The joint that opens it, when it opens.
    pub joint: Option<String>,
    /// The link that joint moves: the container itself (a drawer) or its door.
    pub opener: Option<String>,
    /// The handle to pull, when it has one.
    pub handle: Option<String>,
    /// Its joint's value when closed and when fully open (the limit nearest zero, the
    /// other limit).
    pub travel: Option<(f64, f64)>,
    /// Other links of the model reaching into the inside that hold its floors (a fridge's
    /// shelves modelled in the cabinet around it).
    pub shelves: Vec<String>,
    /// The space inside.
    pub inside: Inside,
}

impl Container {
    /// The names of what bounds the inside: the container, its door, its shelves' links.
    pub fn walls(&self) -> Vec<String> {
        let mut out = vec![self.name.clone()];
        out.extend(self.opener.iter().filter(|o| **o != self.name).cloned());
        out.extend(self.shelves.iter().cloned());
        out
    }

    /// The joint that opens it and its travel (closed, open); an error naming the
    /// container when it does not open.
    pub fn opening(&self) -> Result<(&str, (f64, f64)), PredicateError> {
        match (&self.joint, self.travel) {
            (Some(joint), Some(travel)) => Ok((joint, travel)),
            _ => Err(PredicateError::NotContainer(format!(
                "`{}` does not open: no joint of its model moves it or a door of it",
                self.name
            ))),
        }
    }

    /// The joint value that opens it `how` far from closed (metres for a drawer, radians
    /// for a door), all the way when `None`. Errors name the container for one that does
    /// not open, and the travel for a `how` that is not more than 0 or goes past it.
    pub fn target(&self, how: Option<f64>) -> Result<f64, PredicateError> {
        let (joint, (closed, open)) = self.opening()?;
        let Some(how) = how else { return Ok(open) };
        let most = (open - closed).abs();
        if !how.is_finite() || how <= 0.0 {
            return Err(PredicateError::BadParameter(format!(
                "opening `{}` by {how}: it must be more than 0 and at most {most:.3}",
                self.name
            )));
        }
        if how > most + 1e-9 {
            return Err(PredicateError::BadParameter(format!(
                "opening `{}` by {how} goes past `{joint}`'s travel from {closed:.3} to {open:.3}; at most {most:.3}",
                self.name
            )));
        }
        Ok(closed + how.min(most) * (open - closed).signum())
    }
}

/// A container's inside: a box in the link's frame and its floors.
#[derive(Clone, Debug, PartialEq)]
pub struct Inside {
    /// The link's pose when it was measured (world frame).
    pub frame: Pose,
    /// The box's corners in the link's frame, metres.
    pub lo: [f64; 3],
    /// The far corner.
    pub hi: [f64; 3],
    /// The floors, highest first: world height of each and the room above it, metres.
    pub floors: Vec<(f64, f64)>,
}

impl Inside {
    /// Whether the world point `p` lies in the box (with `margin` metres to spare outside).
    pub fn contains(&self, p: [f64; 3], margin: f64) -> bool {
        let local = self.frame.isometry().inverse_transform_point(&p.into());
        (0..3).all(|k| self.lo[k] - margin <= local[k] && local[k] <= self.hi[k] + margin)
    }

    /// The box's eight corners in the world frame.
    pub fn corners(&self) -> Vec<[f64; 3]> {
        let mut out = Vec::with_capacity(8);
        for x in [self.lo[0], self.hi[0]] {
            for y in [self.lo[1], self.hi[1]] {
                for z in [self.lo[2], self.hi[2]] {
                    let p = self.frame.isometry().transform_point(&[x, y, z].into());
                    out.push([p.x, p.y, p.z]);
                }
            }
        }
        out
    }
}

/// The containers of the articulated object `env`, in model order.
pub fn containers(w: &World, env: &str) -> Result<Vec<Container>, PredicateError> {
    let i = w.index_of(env).ok_or_else(|| w.unknown(env))?;
    let o = w.objects().nth(i).expect("object index");
    let Some(a) = o.articulation() else {
        return Err(WorldError::NotArticulated {
            name: env.to_string(),
            type_name: o.type_name().to_string(),
        }
        .into());
    };
    let model = a.model().clone();
    Ok((0..model.links().len())
        .filter_map(|l| container_at(w, i, l, &model))
        .collect())
}

/// The container `name` names (a link), or an error listing the containers of its model.
pub fn container(w: &World, name: &str) -> Result<Container, PredicateError> {
    let e = w.resolve(name)?;
    let listing = |i: usize| -> Result<String, PredicateError> {
        let env = w.objects().nth(i).expect("object index").name().to_string();
        let all = containers(w, &env)?;
        Ok(if all.is_empty() {
            format!("`{env}` has none")
        } else {
            format!(
                "the containers of `{env}`: {}",
                all.iter()
                    .map(|c| c.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        })
    };
    match e {
        Entity::Link(i, l) => {
            let o = w.objects().nth(i).expect("object index");
            let model = o.articulation().expect("a link's object").model().clone();
            match container_at(w, i, l, &model) {
                Some(c) => Ok(c),
                None => Err(PredicateError::NotContainer(format!(
                    "`{name}` is no container (no link with walls around an empty inside); {}",
                    listing(i)?
                ))),
            }
        }
        Entity::Object(i) => {
            let o = w.objects().nth(i).expect("object index");
            let why = match o.articulation() {
                Some(_) => format!("; {}", listing(i)?),
                None => String::new(),
            };
            Err(PredicateError::NotContainer(format!(
                "`{name}` is an object, not a container link: `in` names a drawer, a fridge or another container of a model{why}; to put something on or in an object, say (on {name})"
            )))
        }
    }
}

/// How far outside a container's inside an object's middle may lie and still be in it,
/// metres (it rests on the floor, its middle above it).
const IN_MARGIN: f64 = 0.01;

/// Whether object `o` is in `container`: the middle of its bounds lies in the container's
/// inside (within 1 cm).
pub fn is_inside(w: &World, o: &str, container: &Container) -> Result<bool, PredicateError> {
    let (lo, hi) = w.entity_aabb(w.resolve(o)?);
    let mid: [f64; 3] = std::array::from_fn(|k| (lo[k] + hi[k]) / 2.0);
    Ok(container.inside.contains(mid, IN_MARGIN))
}

/// The objects in `container`, in world order.
pub fn contents(w: &World, container: &Container) -> Result<Vec<String>, PredicateError> {
    let mut out = Vec::new();
    for o in w.objects().filter(|o| o.articulation().is_none()) {
        if is_inside(w, o.name(), container)? {
            out.push(o.name().to_string());
        }
    }
    Ok(out)
}

/// The horizontal direction (world frame, unit) out of the container's front: the side of
/// its inside where its handle is (a door's with the door closed; a drawer's handle moves
/// with its inside). `None` without a handle.
pub fn front(w: &World, c: &Container) -> Option<[f64; 2]> {
    let Ok(Entity::Link(i, h)) = w.resolve(c.handle.as_deref()?) else {
        return None;
    };
    let o = w.objects().nth(i)?;
    let a = o.articulation()?;
    let door = c.opener.as_ref().is_some_and(|d| *d != c.name);
    let closed = match (&c.joint, c.travel) {
        (Some(j), Some((closed, _))) if door => a.with_joints(&[(j.as_str(), closed)]).ok()?,
        _ => (**a).clone(),
    };
    let handle = o.pose().compose(&closed.link_poses()[h]).xyz();
    let corners = c.inside.corners();
    let mid: [f64; 3] =
        std::array::from_fn(|k| corners.iter().map(|p| p[k]).sum::<f64>() / corners.len() as f64);
    let rot = c.inside.frame.isometry().rotation;
    let d = rot.inverse() * nalgebra::Vector3::new(handle[0] - mid[0], handle[1] - mid[1], 0.0);
    let axis = if d.x.abs() >= d.y.abs() {
        nalgebra::Vector3::new(d.x.signum(), 0.0, 0.0)
    } else {
        nalgebra::Vector3::new(0.0, d.y.signum(), 0.0)
    };
    let out = rot * axis;
    let n = out.x.hypot(out.y);
    (n > 1e-9).then(|| [out.x / n, out.y / n])
}

fn container_at(w: &World, i: usize, l: usize, model: &Model) -> Option<Container> {
    let classes = w.catalog().classes();
    let link = &model.links()[l];
    let moving = link
        .parent_joint
        .map(|j| &model.joints()[j])
        .filter(|j| j.kind.is_movable());
    let class = match classes.link_class(&link.name) {
        Some(c) if classes.is_a(c, "container") => c.to_string(),
        None if moving.is_some_and(|j| j.kind == JointKind::Prismatic) => "container".to_string(),
        _ => return None,
    };
    let opens = classes
        .property(&class, "opens")
        .and_then(|v| v.first()?.symbol().map(str::to_string))
        .unwrap_or_else(|| "joint".to_string());
    let (joint, opener) = match opens.as_str() {
        "door" => match door_under(model, l, classes) {
            Some((j, d)) => (Some(j), Some(d)),
            None => (None, None),
        },
        _ => match moving {
            Some(j) => (Some(model.joint(&j.name).ok()?), Some(l)),
            None => (None, None),
        },
    };
    let name = |l: usize| w.entity_name(Entity::Link(i, l));
    let mut walls = vec![Entity::Link(i, l)];
    if let Some(d) = opener.filter(|&d| d != l) {
        walls.push(Entity::Link(i, d));
    }
    let (inside, shelves) = measure(w, &walls, model)?;
    let handle = opener.and_then(|o| {
        (0..model.links().len()).find(|&h| {
            h != o
                && model.is_below(h, o)
                && classes
                    .link_class(&model.links()[h].name)
                    .is_some_and(|c| classes.is_a(c, "handle"))
        })
    });
    let travel = joint.and_then(|j| {
        let lim = model.joints()[j].limits?;
        let closed = if lim.lower <= 0.0 && 0.0 <= lim.upper {
            0.0
        } else if lim.lower.abs() < lim.upper.abs() {
            lim.lower
        } else {
            lim.upper
        };
        let open = if (lim.upper - closed).abs() >= (lim.lower - closed).abs() {
            lim.upper
        } else {
            lim.lower
        };
        Some((closed, open))
    });
    Some(Container {
        name: name(l),
        object: w.objects().nth(i).expect("object index").name().to_string(),
        class,
        joint: joint.map(|j| model.joints()[j].name.clone()),
        opener: opener.map(name),
        handle: handle.map(name),
        travel,
        shelves: shelves.into_iter().map(name).collect(),
        inside,
    })
}

/// The first link under `l` on a movable joint whose class is a door (else any movable
/// one), with that joint.
fn door_under(model: &Model, l: usize, classes: &crate::world::Classes) -> Option<(usize, usize)> {
    let movable: Vec<(usize, usize)> = model
        .joints()
        .iter()
        .enumerate()
        .filter(|(_, j)| j.kind.is_movable() && model.is_below(j.child, l) && j.child != l)
        .map(|(k, j)| (k, j.child))
        .collect();
    movable
        .iter()
        .copied()
        .find(|&(_, c)| {
            classes
                .link_class(&model.links()[c].name)
                .is_some_and(|x| classes.is_a(x, "door"))
        })
        .or_else(|| movable.first().copied())
}

/// The inside of the first of `walls` (a link), bounded by all of them, and the other
/// links of the model whose floors lie in it (fixed links only: not another drawer);
/// `None` when it has none.
fn measure(w: &World, walls: &[Entity], model: &Model) -> Option<(Inside, Vec<usize>)> {
    let scene = CollisionScene::of(w);
    let own = scene.entity_parts(walls[0]);
    if own.is_empty() {
        return None;
    }
    let parts: Vec<usize> = walls.iter().flat_map(|e| scene.entity_parts(*e)).collect();
    let frame = w.entity_pose(walls[0]);
    let (lo, hi) = w.entity_aabb(walls[0]);
    let seed: [f64; 3] = std::array::from_fn(|k| (lo[k] + hi[k]) / 2.0);
    let reach = (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max) * 2.0;
    let axis = |k: usize, sign: f64| -> [f64; 3] {
        let mut v = [0.0; 3];
        v[k] = sign;
        let r = frame.isometry().rotation * nalgebra::Vector3::from(v);
        [r.x, r.y, r.z]
    };
    // Where a ray leaves the bounds when it meets nothing: the slab distance.
    let exit = |d: [f64; 3]| -> f64 {
        (0..3)
            .filter(|&k| d[k].abs() > 1e-9)
            .map(|k| {
                let bound = if d[k] > 0.0 { hi[k] } else { lo[k] };
                (bound - seed[k]) / d[k]
            })
            .fold(f64::INFINITY, f64::min)
    };
    let mut box_lo = [0.0; 3];
    let mut box_hi = [0.0; 3];
    let mut sides = 0;
    let mut floor = false;
    for k in 0..3 {
        for sign in [-1.0, 1.0] {
            let d = axis(k, sign);
            let hit = scene.cast(&parts, seed, d, reach);
            if hit.is_some_and(|t| t < TOUCHING) {
                // Its middle is solid: a panel, a shelf board, not a box.
                return None;
            }
            let t = hit.unwrap_or_else(|| exit(d));
            if hit.is_some() && k < 2 {
                sides += 1;
            }
            if hit.is_some() && k == 2 && sign < 0.0 {
                floor = true;
            }
            if sign < 0.0 {
                box_lo[k] = -t;
            } else {
                box_hi[k] = t;
            }
        }
    }
    if !floor || sides < 3 || (0..3).any(|k| box_hi[k] - box_lo[k] < MIN_INSIDE) {
        return None;
    }
    let local_seed = frame.isometry().inverse_transform_point(&seed.into());
    let lo_l: [f64; 3] = std::array::from_fn(|k| local_seed[k] + box_lo[k]);
    let hi_l: [f64; 3] = std::array::from_fn(|k| local_seed[k] + box_hi[k]);
    let top = seed[2] + box_hi[2];
    let bottom = seed[2] + box_lo[2];
    let mut inside = Inside {
        frame,
        lo: lo_l,
        hi: hi_l,
        floors: Vec::new(),
    };
    let corners = inside.corners();
    let (blo, bhi): ([f64; 3], [f64; 3]) = (
        std::array::from_fn(|k| corners.iter().map(|c| c[k]).fold(f64::INFINITY, f64::min)),
        std::array::from_fn(|k| {
            corners
                .iter()
                .map(|c| c[k])
                .fold(f64::NEG_INFINITY, f64::max)
        }),
    );
    let Entity::Link(i, _) = walls[0] else {
        return None;
    };
    let shelves: Vec<usize> = (0..model.links().len())
        .filter(|&l| {
            let fixed = model.links()[l]
                .parent_joint
                .is_none_or(|j| !model.joints()[j].kind.is_movable());
            let e = Entity::Link(i, l);
            if !fixed || walls.contains(&e) || scene.entity_parts(e).is_empty() {
                return false;
            }
            let (lo, hi) = w.entity_aabb(e);
            (0..3).all(|k| lo[k] < bhi[k] - TOUCHING && blo[k] + TOUCHING < hi[k])
        })
        .collect();
    let mut all = parts.clone();
    for &l in &shelves {
        all.extend(scene.entity_parts(Entity::Link(i, l)));
    }
    inside.floors = floors(&scene, &all, seed, top, bottom);
    Some((inside, shelves))
}

/// The floors under `(seed x, seed y)` between `bottom` and `top`: each upward face a ray
/// down meets, with the room above it up to the face over it.
fn floors(
    scene: &CollisionScene,
    parts: &[usize],
    seed: [f64; 3],
    top: f64,
    bottom: f64,
) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut ceiling = top;
    let mut from = top - TOUCHING;
    while from > bottom - TOUCHING {
        let Some(t) = scene.cast(
            parts,
            [seed[0], seed[1], from],
            [0.0, 0.0, -1.0],
            from - bottom + 0.01,
        ) else {
            break;
        };
        let z = from - t;
        if t < TOUCHING {
            // Inside a shelf board: go down through it.
            ceiling = from;
            from -= 0.002;
            continue;
        }
        if ceiling - z >= MIN_ROOM {
            out.push((z, ceiling - z));
        }
        ceiling = z;
        from = z - TOUCHING;
        if z <= bottom + TOUCHING {
            break;
        }
    }
    out
}
