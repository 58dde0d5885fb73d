//! Names of things in a world: objects, and the links of articulated objects.
//!
//! A link is named `object/link` (`kitchen/sink_area`), or by its bare name (`sink_area`)
//! when no other articulated object has a link of that name and no object is called that.
//! Wherever an object name is accepted, a link name is too.

use std::collections::HashMap;

use super::object::ObjectBounds;
use super::{Pose, World, WorldError};

/// An object, or one link of an articulated object.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Entity {
    /// Object index in world order.
    Object(usize),
    /// Object index and link index in its model.
    Link(usize, usize),
}

impl Entity {
    /// The object the entity belongs to.
    pub fn object(&self) -> usize {
        match *self {
            Entity::Object(i) | Entity::Link(i, _) => i,
        }
    }
}

/// Bare link name -> every (object, link) that has it.
struct LinkIndex(HashMap<String, Vec<(usize, usize)>>);

impl World {
    fn link_index(&self) -> std::sync::Arc<LinkIndex> {
        self.cached(|w| {
            let mut m: HashMap<String, Vec<(usize, usize)>> = HashMap::new();
            for (i, o) in w.objects().enumerate() {
                if let Some(a) = o.articulation() {
                    for (l, link) in a.model().links().iter().enumerate() {
                        m.entry(link.name.clone()).or_default().push((i, l));
                    }
                }
            }
            LinkIndex(m)
        })
    }

    /// The error for `name` where an object is needed and `name` names none: for a link,
    /// that links move with their joints; for anything else, the unknown-name error.
    pub(super) fn not_an_object(&self, name: &str) -> WorldError {
        if let Ok(Entity::Link(o, _)) = self.resolve(name) {
            let owner = self.objects().nth(o).expect("object index").name();
            return WorldError::Robot(crate::robot::RobotError::BadRequest(format!(
                "`{name}` is a link of `{owner}`: links move with their joints; set the joint state, or move `{owner}`"
            )));
        }
        self.unknown(name)
    }

    /// What `name` refers to: an object, `object/link`, or a bare link name that is unique.
    pub fn resolve(&self, name: &str) -> Result<Entity, WorldError> {
        if let Some(i) = self.index_of(name) {
            return Ok(Entity::Object(i));
        }
        if let Some((obj, link)) = name.split_once('/') {
            if let Some(i) = self.index_of(obj) {
                let o = self.object(obj)?;
                let a = o.articulation().ok_or_else(|| WorldError::NotArticulated {
                    name: obj.to_string(),
                    type_name: o.type_name().to_string(),
                })?;
                return Ok(Entity::Link(
                    i,
                    a.model().link(link).map_err(|e| e.about(obj))?,
                ));
            }
        }
        let index = self.link_index();
        match index.0.get(name).map(Vec::as_slice) {
            Some([(i, l)]) => Ok(Entity::Link(*i, *l)),
            Some(many) => Err(WorldError::AmbiguousLink {
                name: name.to_string(),
                choices: many.iter().map(|&(i, l)| self.qualified(i, l)).collect(),
            }),
            None => Err(self.unknown(name)),
        }
    }

    fn qualified(&self, i: usize, l: usize) -> String {
        let o = &self.objects().nth(i).expect("object index");
        let link = &o.articulation().expect("articulated").model().links()[l].name;
        format!("{}/{link}", o.name())
    }

    /// How an entity is named in answers: the object's name (also for the one link of a
    /// model that has a single link with collision shapes: a table, a tray), or the link's
    /// bare name when that is unambiguous, else `object/link`.
    pub fn entity_name(&self, e: Entity) -> String {
        match e {
            Entity::Object(i) => self
                .objects()
                .nth(i)
                .expect("object index")
                .name()
                .to_string(),
            Entity::Link(i, l) => {
                let o = self.objects().nth(i).expect("object index");
                let model = o.articulation().expect("articulated").model();
                let mut solid = model
                    .links()
                    .iter()
                    .enumerate()
                    .filter(|(_, x)| !x.collision.is_empty());
                if let (Some((only, _)), None) = (solid.next(), solid.next()) {
                    if only == l {
                        return o.name().to_string();
                    }
                }
                let link = &model.links()[l].name;
                let unique = self.link_index().0.get(link).is_some_and(|v| v.len() == 1);
                if unique && !self.contains(link) {
                    link.clone()
                } else {
                    self.qualified(i, l)
                }
            }
        }
    }

    /// World-frame bounds `(min, max)` of an entity's collision shapes, in `f64`; the point
    /// bounds of its pose when it has none. Computed once per object value (a mesh's
    /// bounds take a pass over its vertices) and shared by the worlds that hold it.
    pub fn entity_aabb(&self, e: Entity) -> ([f64; 3], [f64; 3]) {
        let o = self.objects().nth(e.object()).expect("object index");
        let b = o.cached(ObjectBounds::of);
        let found = match e {
            Entity::Object(_) => b.whole,
            Entity::Link(_, l) => b.links.get(l).copied().flatten(),
        };
        found.unwrap_or_else(|| {
            let p = self.entity_pose(e).xyz();
            (p, p)
        })
    }

    /// World pose of an entity: an object's pose or a link's pose.
    pub fn entity_pose(&self, e: Entity) -> Pose {
        let o = self.objects().nth(e.object()).expect("object index");
        match e {
            Entity::Object(_) => *o.pose(),
            Entity::Link(_, l) => o.link_pose(l).expect("link of an articulated object"),
        }
    }
}
