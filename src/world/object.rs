//! Objects: named rigid bodies with collision shapes, a pose and physical properties.

use std::any::{Any, TypeId};
use std::sync::{Arc, Mutex};

use super::{Articulation, Pose, Shape, WorldError};
use crate::robot::{Model, RobotError};

/// Whether physics may move an object.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Motion {
    /// Never moves (counters, tables, stoves, walls): a fixed collider.
    Static,
    /// A free rigid body under gravity (mugs, plates, bottles).
    Dynamic,
}

impl Motion {
    /// `"static"` or `"dynamic"`.
    pub fn as_str(&self) -> &'static str {
        match self {
            Motion::Static => "static",
            Motion::Dynamic => "dynamic",
        }
    }
}

/// Physical properties shared by an object type and the objects made from it.
#[derive(Clone, Debug, PartialEq)]
pub struct Physical {
    /// Total mass in kilograms (shared among the shapes by volume). Ignored for static
    /// objects.
    pub mass: f64,
    /// Coulomb friction coefficient (dimensionless, default 0.5).
    pub friction: f64,
    /// Static or dynamic.
    pub motion: Motion,
}

impl Physical {
    /// Checks that the numbers are usable: mass positive and finite, friction finite and not
    /// negative.
    pub fn validate(&self) -> Result<(), WorldError> {
        if !(self.mass.is_finite() && self.mass > 0.0) {
            return Err(WorldError::BadProperty {
                property: "mass",
                value: format!("{}", self.mass),
                accepted: "a mass is a positive finite number of kilograms",
            });
        }
        if !(self.friction.is_finite() && self.friction >= 0.0) {
            return Err(WorldError::BadProperty {
                property: "friction",
                value: format!("{}", self.friction),
                accepted: "a friction coefficient is a finite number >= 0 (0.5 is typical)",
            });
        }
        Ok(())
    }
}

/// What an object is made of.
#[derive(Clone, Debug)]
pub enum Body {
    /// One rigid body: shapes in the object frame.
    Rigid(Arc<[Shape]>),
    /// A robot or an environment: links on joints. Always static in physics: the model is
    /// fixed to the world and its joints hold their values.
    Articulated(Arc<Articulation>),
}

impl PartialEq for Body {
    fn eq(&self, other: &Self) -> bool {
        match (self, other) {
            (Body::Rigid(a), Body::Rigid(b)) => Arc::ptr_eq(a, b) || a == b,
            (Body::Articulated(a), Body::Articulated(b)) => Arc::ptr_eq(a, b) || a == b,
            _ => false,
        }
    }
}

/// A piece of an object that collides: the whole of a rigid object, or one link with
/// collision shapes.
#[derive(Clone, Copy, Debug)]
pub struct Part<'a> {
    /// The link's index in the model, or `None` for a rigid object.
    pub link: Option<usize>,
    /// Pose of the part's frame in the world.
    pub pose: Pose,
    /// Its shapes, in the part's frame.
    pub shapes: &'a [Shape],
}

/// A piece of an object that is seen: a rigid object, or a link with visual shapes.
#[derive(Clone, Debug)]
pub struct VisualPart<'a> {
    /// The link's index in the model, or `None` for a rigid object.
    pub link: Option<usize>,
    /// Pose of the part's frame in the world.
    pub pose: Pose,
    /// Its visual shapes, in the part's frame.
    pub shapes: Vec<&'a Shape>,
    /// Its colour, when the model gives one.
    pub rgba: Option<[f64; 4]>,
}

/// An object in a world. Immutable; worlds share objects through `Arc`.
#[derive(Clone, Debug, PartialEq)]
pub struct Object {
    name: Arc<str>,
    type_name: Arc<str>,
    body: Body,
    pose: Pose,
    physical: Physical,
    source: Source,
    cache: ObjectCache,
}

/// The URDF model a rigid object was made from, if any (its warnings, its links' names).
#[derive(Clone, Debug, Default)]
struct Source(Option<Arc<Model>>);

impl PartialEq for Source {
    fn eq(&self, other: &Self) -> bool {
        match (&self.0, &other.0) {
            (Some(a), Some(b)) => Arc::ptr_eq(a, b) || a == b,
            (None, None) => true,
            _ => false,
        }
    }
}

/// Values derived from one object value (its bounds, its parts for collision and
/// rendering), made on first use. Worlds that share the object share them, so a world
/// that differs in one object rebuilds only that object's. A changed object is a new value
/// and starts empty: cloning gives an empty cache, never a stale one.
#[derive(Default)]
struct ObjectCache {
    slots: Mutex<Vec<(TypeId, Arc<dyn Any + Send + Sync>)>>,
}

impl Clone for ObjectCache {
    fn clone(&self) -> Self {
        ObjectCache::default()
    }
}

impl PartialEq for ObjectCache {
    /// Caches hold what the object already determines.
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl std::fmt::Debug for ObjectCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("ObjectCache")
    }
}

impl Object {
    /// Makes an object. Fails when there are no shapes, the physical properties are bad, or
    /// a dynamic object has a triangle-mesh shape (its mass and contacts would be wrong:
    /// moving objects use convex hulls, static ones may use exact triangles).
    pub fn new(
        name: &str,
        type_name: &str,
        shapes: Arc<[Shape]>,
        pose: Pose,
        physical: Physical,
    ) -> Result<Self, WorldError> {
        if shapes.is_empty() {
            return Err(WorldError::BadShape(format!(
                "object `{name}` has no collision shapes; give at least one"
            )));
        }
        physical.validate()?;
        if physical.motion == Motion::Dynamic {
            if let Some(s) = shapes
                .iter()
                .find(|s| matches!(s.geometry(), super::Geometry::TriMesh { .. }))
            {
                return Err(WorldError::BadShape(format!(
                    "object `{name}` moves (it is dynamic) but has the triangle mesh {}; \
                     a moving object needs solid shapes: read the mesh as 'convex, or make \
                     the object 'static #t",
                    s.geometry().describe()
                )));
            }
        }
        Ok(Object {
            name: name.into(),
            type_name: type_name.into(),
            body: Body::Rigid(shapes),
            pose,
            physical,
            source: Source::default(),
            cache: ObjectCache::default(),
        })
    }

    /// A rigid object made from a URDF model whose joints are all fixed (a mug, a lego brick):
    /// the collision shapes of every link in the root link's frame, the links' total mass,
    /// the root link's friction (else 0.5). `motion` says whether physics moves it.
    pub fn from_model(
        name: &str,
        type_name: &str,
        model: Arc<Model>,
        pose: Pose,
        mass: Option<f64>,
        motion: Motion,
    ) -> Result<Object, WorldError> {
        if let Some(j) = model.joints().iter().find(|j| j.kind.is_movable()) {
            return Err(WorldError::Robot(RobotError::BadRequest(format!(
                "`{}` has the movable joint `{}`: it is articulated, not one rigid object",
                model.name(),
                j.name
            ))));
        }
        let poses = model.link_poses(&model.zero_state());
        let shapes: Vec<Shape> = model
            .links()
            .iter()
            .zip(&poses)
            .flat_map(|(l, p)| {
                l.collision
                    .iter()
                    .map(move |s| s.placed(p.compose(s.local_pose())))
            })
            .collect();
        let total: f64 = model
            .links()
            .iter()
            .filter_map(|l| l.inertial.map(|i| i.mass))
            .sum();
        let mass = match mass {
            Some(m) => m,
            None if total > 0.0 => total,
            None if motion == Motion::Static => 1.0,
            None => {
                return Err(WorldError::BadProperty {
                    property: "mass",
                    value: "0 (the URDF's links weigh nothing)".into(),
                    accepted: "a moving object needs a mass: give 'mass in kilograms",
                })
            }
        };
        let physical = Physical {
            mass,
            friction: model.links()[0].friction.unwrap_or(0.5),
            motion,
        };
        let mut o = Object::new(name, type_name, shapes.into(), pose, physical)?;
        o.source = Source(Some(model));
        Ok(o)
    }

    /// An articulated object (a robot, a kitchen) with its base at `pose`. Its type is the
    /// model's name; it is static.
    pub fn articulated(name: &str, articulation: Articulation, pose: Pose) -> Object {
        let physical = Physical {
            mass: articulation.mass(),
            friction: 0.5,
            motion: Motion::Static,
        };
        Object {
            name: name.into(),
            type_name: articulation.model().name().into(),
            body: Body::Articulated(Arc::new(articulation)),
            pose,
            physical,
            source: Source::default(),
            cache: ObjectCache::default(),
        }
    }

    /// A value derived from this object, computed by `make` the first time it is asked for
    /// and shared afterwards, by every world holding this object value (one slot per type).
    pub fn cached<T: Any + Send + Sync>(&self, make: impl FnOnce(&Object) -> T) -> Arc<T> {
        let id = TypeId::of::<T>();
        let find = |slots: &Vec<(TypeId, Arc<dyn Any + Send + Sync>)>| {
            slots
                .iter()
                .find(|(t, _)| *t == id)
                .and_then(|(_, v)| v.clone().downcast::<T>().ok())
        };
        if let Some(v) = find(&self.cache.slots.lock().unwrap_or_else(|p| p.into_inner())) {
            return v;
        }
        // Made without the lock held: `make` may ask for other cached values.
        let value = Arc::new(make(self));
        let mut slots = self.cache.slots.lock().unwrap_or_else(|p| p.into_inner());
        if let Some(v) = find(&slots) {
            return v;
        }
        slots.push((id, value.clone()));
        value
    }

    /// What the object is made of.
    pub fn body(&self) -> &Body {
        &self.body
    }

    /// The articulation of a robot or environment, `None` for a rigid object.
    pub fn articulation(&self) -> Option<&Arc<Articulation>> {
        match &self.body {
            Body::Articulated(a) => Some(a),
            Body::Rigid(_) => None,
        }
    }

    /// The URDF model the object was made from: a robot's or environment's, or a rigid
    /// object's read from a URDF; `None` for catalog objects.
    pub fn model(&self) -> Option<&Arc<Model>> {
        match &self.body {
            Body::Articulated(a) => Some(a.model()),
            Body::Rigid(_) => self.source.0.as_ref(),
        }
    }

    /// The same object with another articulation (a new joint state or arm set).
    pub fn with_articulation(&self, articulation: Articulation) -> Object {
        Object {
            body: Body::Articulated(Arc::new(articulation)),
            ..self.clone()
        }
    }

    /// The pieces that collide, in order: the object itself when rigid, else each link with
    /// collision shapes, in the model's link order.
    pub fn parts(&self) -> Vec<Part<'_>> {
        match &self.body {
            Body::Rigid(shapes) => vec![Part {
                link: None,
                pose: self.pose,
                shapes,
            }],
            Body::Articulated(a) => a
                .model()
                .links()
                .iter()
                .enumerate()
                .filter(|(_, l)| !l.collision.is_empty())
                .map(|(i, l)| Part {
                    link: Some(i),
                    pose: self.pose.compose(&a.link_poses()[i]),
                    shapes: &l.collision,
                })
                .collect(),
        }
    }

    /// The pieces that are seen, for rendering: the object itself when rigid (its collision
    /// shapes are its looks), else each link with visual shapes, with the URDF colour of
    /// its first coloured visual.
    pub fn visual_parts(&self) -> Vec<VisualPart<'_>> {
        match &self.body {
            Body::Rigid(shapes) => vec![VisualPart {
                link: None,
                pose: self.pose,
                shapes: shapes.iter().collect(),
                rgba: None,
            }],
            Body::Articulated(a) => a
                .model()
                .links()
                .iter()
                .enumerate()
                .filter(|(_, l)| !l.visual.is_empty())
                .map(|(i, l)| VisualPart {
                    link: Some(i),
                    pose: self.pose.compose(&a.link_poses()[i]),
                    shapes: l.visual.iter().map(|v| &v.shape).collect(),
                    rgba: l.visual.iter().find_map(|v| v.rgba),
                })
                .collect(),
        }
    }

    /// World pose of link `link` of an articulated object.
    pub fn link_pose(&self, link: usize) -> Option<Pose> {
        self.articulation()
            .and_then(|a| a.link_poses().get(link))
            .map(|p| self.pose.compose(p))
    }

    /// The object's unique name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The name of its type (`mug`, `counter`, ...).
    pub fn type_name(&self) -> &str {
        &self.type_name
    }

    /// The collision shapes of a rigid object, in the object frame (`None` when
    /// articulated: see [`Object::parts`]).
    pub fn rigid_shapes(&self) -> Option<&Arc<[Shape]>> {
        match &self.body {
            Body::Rigid(s) => Some(s),
            Body::Articulated(_) => None,
        }
    }

    /// Pose of the object's origin in the world frame. For catalog objects the origin is the
    /// centre of the base.
    pub fn pose(&self) -> &Pose {
        &self.pose
    }

    /// Mass, friction and motion.
    pub fn physical(&self) -> &Physical {
        &self.physical
    }

    /// Mass in kilograms.
    pub fn mass(&self) -> f64 {
        self.physical.mass
    }

    /// Friction coefficient.
    pub fn friction(&self) -> f64 {
        self.physical.friction
    }

    /// Static or dynamic.
    pub fn motion(&self) -> Motion {
        self.physical.motion
    }

    /// True for objects physics may move.
    pub fn is_dynamic(&self) -> bool {
        self.physical.motion == Motion::Dynamic
    }

    /// The same object at another pose.
    pub fn at_pose(&self, pose: Pose) -> Object {
        Object {
            pose,
            ..self.clone()
        }
    }

    /// World-frame axis-aligned bounds of all shapes at the object's pose, `(min, max)`.
    pub fn aabb(&self) -> ([f64; 3], [f64; 3]) {
        let b = self.cached(ObjectBounds::of);
        b.whole.unwrap_or_else(|| {
            let p = self.pose.xyz();
            (p, p)
        })
    }

    /// World-frame axis-aligned bounds if the object stood at `pose`. An articulated
    /// object without collision shapes has the point bounds of its pose.
    pub fn aabb_at(&self, pose: &Pose) -> ([f64; 3], [f64; 3]) {
        let moved = self.at_pose(*pose);
        let parts = moved.parts();
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for part in &parts {
            for s in part.shapes {
                let (a, b) = s.aabb(&part.pose);
                for i in 0..3 {
                    lo[i] = lo[i].min(a[i]);
                    hi[i] = hi[i].max(b[i]);
                }
            }
        }
        if lo[0] > hi[0] {
            let p = pose.xyz();
            return (p, p);
        }
        (lo, hi)
    }
}

/// One object held by another, as a whole or (a robot) in one of its arms.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Attachment {
    /// What is held.
    pub object: Arc<str>,
    /// What holds it.
    pub holder: Arc<str>,
    /// The holder's arm that holds it, when the holder is a robot holding it in a hand.
    pub arm: Option<Arc<str>>,
}

/// An object's axis-aligned bounds in the world frame, all of it and per link: computed
/// once per object value (a mesh's take a pass over its vertices) and cached with it.
type Bounds = ([f64; 3], [f64; 3]);

fn union(a: Option<Bounds>, b: Bounds) -> Bounds {
    match a {
        None => b,
        Some((lo, hi)) => (
            std::array::from_fn(|k| lo[k].min(b.0[k])),
            std::array::from_fn(|k| hi[k].max(b.1[k])),
        ),
    }
}

pub(super) struct ObjectBounds {
    pub(super) whole: Option<Bounds>,
    pub(super) links: Vec<Option<Bounds>>,
}

impl ObjectBounds {
    pub(super) fn of(o: &Object) -> ObjectBounds {
        let mut links: Vec<Option<Bounds>> = Vec::new();
        let mut whole: Option<Bounds> = None;
        for part in o.parts() {
            for s in part.shapes {
                let ab = s.aabb(&part.pose);
                whole = Some(union(whole, ab));
                if let Some(l) = part.link {
                    if links.len() <= l {
                        links.resize(l + 1, None);
                    }
                    links[l] = Some(union(links[l], ab));
                }
            }
        }
        ObjectBounds { whole, links }
    }
}
