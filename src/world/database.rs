//! The world database: an immutable value holding objects, their types and gravity.
//!
//! **Nothing mutates a world in place.** `assert_object`, `retract`, `move_object` and
//! `with_type` return a new world and leave the one they were called on as it was, so a
//! query can never change the belief state it started from and backtracking needs no undo.
//! Cloning a world is O(1) (one `Arc`); an update copies the object table's pointers and
//! shares every object it does not touch.

use std::any::{Any, TypeId};
use std::collections::HashMap;
use std::fmt::Write as _;
use std::sync::{Arc, Mutex};

use super::object::Attachment;
use super::{Articulation, Body, Catalog, Object, ObjectType, Pose, Shape, WorldError};

/// Standard gravity, pointing down world z (m/s²).
pub const GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];

/// Overrides for an object made from a catalog type (each `None` keeps the type's value).
#[derive(Clone, Debug, Default)]
pub struct ObjectOptions {
    /// Mass in kilograms.
    pub mass: Option<f64>,
    /// Friction coefficient.
    pub friction: Option<f64>,
    /// Static (`true`) or dynamic (`false`).
    pub fixed: Option<bool>,
    /// Replacement collision shapes, in the object frame.
    pub shapes: Option<Vec<Shape>>,
}

/// An immutable world value. See the module docs.
#[derive(Clone)]
pub struct World {
    data: Arc<WorldData>,
}

struct WorldData {
    objects: Arc<Vec<Arc<Object>>>,
    index: Arc<HashMap<Arc<str>, usize>>,
    catalog: Arc<Catalog>,
    gravity: [f64; 3],
    /// What holds what, see [`World::attach`].
    attached: Arc<Vec<Attachment>>,
    cache: WorldCache,
}

/// Values derived from one world value (collision scenes, BVHs), computed at most once each.
#[derive(Default)]
struct WorldCache {
    slots: Mutex<Vec<(TypeId, Arc<dyn Any + Send + Sync>)>>,
}

impl Default for World {
    fn default() -> Self {
        World::new()
    }
}

impl World {
    /// An empty world with the household catalog and standard gravity.
    pub fn new() -> Self {
        World::from_parts(
            Arc::new(Vec::new()),
            Arc::new(HashMap::new()),
            Catalog::household(),
            GRAVITY,
            Arc::new(Vec::new()),
        )
    }

    fn from_parts(
        objects: Arc<Vec<Arc<Object>>>,
        index: Arc<HashMap<Arc<str>, usize>>,
        catalog: Arc<Catalog>,
        gravity: [f64; 3],
        attached: Arc<Vec<Attachment>>,
    ) -> Self {
        World {
            data: Arc::new(WorldData {
                objects,
                index,
                catalog,
                gravity,
                attached,
                cache: WorldCache::default(),
            }),
        }
    }

    /// What holds what, in the order they were attached.
    pub(super) fn attachments(&self) -> &[Attachment] {
        &self.data.attached
    }

    /// This world with other attachments.
    pub(super) fn with_attached(&self, attached: Vec<Attachment>) -> World {
        World::from_parts(
            self.data.objects.clone(),
            self.data.index.clone(),
            self.data.catalog.clone(),
            self.data.gravity,
            Arc::new(attached),
        )
    }

    /// This world's catalog, gravity and attachments with another object table.
    fn with_objects(
        &self,
        objects: Arc<Vec<Arc<Object>>>,
        index: Arc<HashMap<Arc<str>, usize>>,
    ) -> World {
        World::from_parts(
            objects,
            index,
            self.data.catalog.clone(),
            self.data.gravity,
            self.data.attached.clone(),
        )
    }

    /// Gravity in m/s², world frame.
    pub fn gravity(&self) -> [f64; 3] {
        self.data.gravity
    }

    /// The object types this world knows.
    pub fn catalog(&self) -> &Catalog {
        &self.data.catalog
    }

    /// Number of objects.
    pub fn len(&self) -> usize {
        self.data.objects.len()
    }

    /// True when the world holds no objects.
    pub fn is_empty(&self) -> bool {
        self.data.objects.is_empty()
    }

    /// Objects in the order they were asserted.
    pub fn objects(&self) -> impl Iterator<Item = &Arc<Object>> {
        self.data.objects.iter()
    }

    /// Object names in the order they were asserted.
    pub fn names(&self) -> Vec<String> {
        self.objects().map(|o| o.name().to_string()).collect()
    }

    /// Position of `name` in assertion order.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.data.index.get(name).copied()
    }

    /// True when an object called `name` exists.
    pub fn contains(&self, name: &str) -> bool {
        self.data.index.contains_key(name)
    }

    /// The object called `name`, or an error listing the known names.
    pub fn object(&self, name: &str) -> Result<&Arc<Object>, WorldError> {
        self.index_of(name)
            .map(|i| &self.data.objects[i])
            .ok_or_else(|| self.unknown(name))
    }

    /// The error for an unknown object name.
    pub fn unknown(&self, name: &str) -> WorldError {
        WorldError::UnknownObject {
            name: name.to_string(),
            known: self.names(),
            close: self.similar_names(name),
        }
    }

    /// Names of objects and links in the world that look like `name` (small edits away, or
    /// containing it): for "did you mean" in messages.
    pub fn similar_names(&self, name: &str) -> Vec<String> {
        let mut all: Vec<String> = self.names();
        for o in self.objects() {
            if let Some(a) = o.articulation() {
                all.extend(a.model().links().iter().map(|l| l.name.clone()));
            }
        }
        crate::robot::close_names(name, all.iter().map(String::as_str))
    }

    /// Pose of the object called `name`.
    pub fn pose(&self, name: &str) -> Result<Pose, WorldError> {
        Ok(*self.object(name)?.pose())
    }

    /// A new world with one more object, made from catalog type `type_name`.
    ///
    /// Fails, leaving this world as it is, when the type is unknown, the name is taken or an
    /// option is out of range.
    pub fn assert_object(
        &self,
        type_name: &str,
        name: &str,
        pose: Pose,
        options: &ObjectOptions,
    ) -> Result<World, WorldError> {
        let t = self.catalog().get(type_name)?;
        let mut physical = t.physical().clone();
        if let Some(m) = options.mass {
            physical.mass = m;
        }
        if let Some(f) = options.friction {
            physical.friction = f;
        }
        if let Some(fixed) = options.fixed {
            physical.motion = if fixed {
                super::Motion::Static
            } else {
                super::Motion::Dynamic
            };
        }
        let shapes: Arc<[Shape]> = match &options.shapes {
            Some(s) => s.clone().into(),
            None => t.shapes().clone(),
        };
        let object = Object::new(name, type_name, shapes, pose, physical)?;
        self.insert(object)
    }

    /// A new world with `object` added. Fails when its name is taken.
    pub fn insert(&self, object: Object) -> Result<World, WorldError> {
        // By index: a lookup that fails would build the unknown-name error and its
        // suggestions (an edit distance to every name) for every insertion.
        if let Some(i) = self.index_of(object.name()) {
            return Err(WorldError::DuplicateName {
                name: object.name().to_string(),
                existing_type: self.data.objects[i].type_name().to_string(),
            });
        }
        let mut objects = (*self.data.objects).clone();
        let mut index = (*self.data.index).clone();
        index.insert(object.name().into(), objects.len());
        objects.push(Arc::new(object));
        Ok(self.with_objects(Arc::new(objects), Arc::new(index)))
    }

    /// A new world without the object called `name`.
    pub fn retract(&self, name: &str) -> Result<World, WorldError> {
        let i = self.index_of(name).ok_or_else(|| self.unknown(name))?;
        let mut objects = (*self.data.objects).clone();
        objects.remove(i);
        let index = objects
            .iter()
            .enumerate()
            .map(|(i, o)| (Arc::from(o.name()), i))
            .collect();
        // What it held stays where it is; nothing holds it any more.
        let attached = self
            .data
            .attached
            .iter()
            .filter(|a| &*a.object != name && &*a.holder != name)
            .cloned()
            .collect();
        Ok(World::from_parts(
            Arc::new(objects),
            Arc::new(index),
            self.data.catalog.clone(),
            self.data.gravity,
            Arc::new(attached),
        ))
    }

    /// A new world where the object called `name` stands at `pose`.
    pub fn move_object(&self, name: &str, pose: Pose) -> Result<World, WorldError> {
        self.move_objects(&[(name, pose)])
    }

    /// A new world with several objects moved at once.
    pub fn move_objects(&self, moves: &[(&str, Pose)]) -> Result<World, WorldError> {
        let mut objects = (*self.data.objects).clone();
        for (name, pose) in moves {
            let Some(i) = self.index_of(name) else {
                return Err(self.not_an_object(name));
            };
            objects[i] = Arc::new(objects[i].at_pose(*pose));
        }
        // What a moved object holds moves with it, rigidly, unless it was moved itself. Most
        // worlds hold nothing (every candidate of a search is a move): then nothing to do.
        let moved = |n: &str| moves.iter().any(|(m, _)| *m == n);
        for (name, pose) in moves.iter().filter(|_| !self.data.attached.is_empty()) {
            let before = self.data.objects[self.index_of(name).expect("moved above")].pose();
            for carried in self.attached_to(name) {
                if moved(&carried) {
                    continue;
                }
                let i = self.index_of(&carried).expect("attachments name objects");
                let offset = before.isometry().inverse() * self.data.objects[i].pose().isometry();
                objects[i] =
                    Arc::new(objects[i].at_pose(pose.compose(&Pose::from_isometry(offset))));
            }
        }
        Ok(self.with_objects(Arc::new(objects), self.data.index.clone()))
    }

    /// A new world whose catalog also knows `object_type` (replacing a type of that name).
    pub fn with_type(&self, object_type: ObjectType) -> World {
        let mut catalog = (*self.data.catalog).clone();
        catalog.insert(object_type);
        self.with_catalog(catalog)
    }

    /// A new world whose catalog has the classes `classes`.
    pub fn with_classes(&self, classes: super::Classes) -> World {
        let mut catalog = (*self.data.catalog).clone();
        catalog.set_classes(classes);
        self.with_catalog(catalog)
    }

    fn with_catalog(&self, catalog: Catalog) -> World {
        World::from_parts(
            self.data.objects.clone(),
            self.data.index.clone(),
            Arc::new(catalog),
            self.data.gravity,
            self.data.attached.clone(),
        )
    }

    /// A new world with an articulated object (a robot or an environment) added, its base
    /// at `pose`. Fails when the name is taken.
    pub fn assert_articulated(
        &self,
        name: &str,
        articulation: Articulation,
        pose: Pose,
    ) -> Result<World, WorldError> {
        self.insert(Object::articulated(name, articulation, pose))
    }

    /// A new world where the articulated object `name` has the articulation `make` returns
    /// for its current one (new joint values, new arms). Fails, changing nothing, when
    /// `name` is unknown or rigid, or when `make` fails.
    pub fn update_articulation(
        &self,
        name: &str,
        make: impl FnOnce(&Articulation) -> Result<Articulation, crate::robot::RobotError>,
    ) -> Result<World, WorldError> {
        let i = self.index_of(name).ok_or_else(|| self.unknown(name))?;
        let o = &self.data.objects[i];
        let a = o.articulation().ok_or_else(|| WorldError::NotArticulated {
            name: name.to_string(),
            type_name: o.type_name().to_string(),
        })?;
        let replaced = o.with_articulation(make(a).map_err(|e| e.about(name))?);
        let mut objects = (*self.data.objects).clone();
        objects[i] = Arc::new(replaced);
        Ok(self.with_objects(Arc::new(objects), self.data.index.clone()))
    }

    /// True when both worlds hold the same objects (names, types, shapes, properties) at the
    /// same poses within `tolerance` metres and radians. The paper's `similarWorld`.
    pub fn similar(&self, other: &World, tolerance: f64) -> bool {
        if Arc::ptr_eq(&self.data, &other.data) {
            return true;
        }
        self.len() == other.len()
            && self.data.attached == other.data.attached
            && self.objects().all(|a| match other.object(a.name()) {
                Ok(b) => {
                    a.type_name() == b.type_name()
                        && a.physical() == b.physical()
                        && a.body() == b.body()
                        && a.pose().distance(b.pose()) <= tolerance
                        && a.pose().angle_to(b.pose()) <= tolerance
                }
                Err(_) => false,
            })
    }

    /// True when both worlds are the same value (same objects in the same order, exactly the
    /// same poses, same catalog and gravity). This is what `equal?` uses in Scheme.
    pub fn same_value(&self, other: &World) -> bool {
        Arc::ptr_eq(&self.data, &other.data)
            || (self.data.gravity == other.data.gravity
                && (Arc::ptr_eq(&self.data.objects, &other.data.objects)
                    || *self.data.objects == *other.data.objects)
                && (Arc::ptr_eq(&self.data.catalog, &other.data.catalog)
                    || *self.data.catalog == *other.data.catalog)
                && self.data.attached == other.data.attached)
    }

    /// A deterministic text image of the whole world, bit-exact in every number. Two worlds
    /// have the same snapshot exactly when nothing observable differs; tests compare
    /// snapshots taken before and after an operation to prove it changed nothing.
    pub fn snapshot(&self) -> String {
        let mut s = String::new();
        let bits = |v: f64| format!("{:016x}", v.to_bits());
        let pose_bits = |p: &Pose| {
            let [x, y, z] = p.xyz();
            let [qx, qy, qz, qw] = p.quaternion();
            [x, y, z, qx, qy, qz, qw].map(bits).join(" ")
        };
        let g = self.gravity();
        let _ = writeln!(s, "gravity {} {} {}", bits(g[0]), bits(g[1]), bits(g[2]));
        for o in self.objects() {
            let p = o.physical();
            let _ = writeln!(
                s,
                "object {} type {} pose {} mass {} friction {} {}",
                o.name(),
                o.type_name(),
                pose_bits(o.pose()),
                bits(p.mass),
                bits(p.friction),
                p.motion.as_str()
            );
            match o.body() {
                Body::Rigid(shapes) => {
                    for sh in shapes.iter() {
                        let _ = writeln!(
                            s,
                            "  shape {} at {}",
                            sh.geometry().describe(),
                            pose_bits(sh.local_pose())
                        );
                    }
                }
                Body::Articulated(a) => {
                    let _ = writeln!(
                        s,
                        "  model {} from {:?} joints {}",
                        a.model().name(),
                        a.model().source(),
                        a.state()
                            .iter()
                            .map(|v| bits(*v))
                            .collect::<Vec<_>>()
                            .join(" ")
                    );
                    for arm in a.arms() {
                        let _ = writeln!(s, "  arm {:?}", arm);
                    }
                }
            }
        }
        for a in self.data.attached.iter() {
            let _ = writeln!(s, "attached {} to {}", a.object, a.holder);
            if let Some(arm) = &a.arm {
                let _ = writeln!(s, "  in its {arm} arm");
            }
        }
        for t in self.catalog().types() {
            let _ = writeln!(
                s,
                "type {} {:?} {}",
                t.name(),
                t.physical(),
                t.shapes().len()
            );
        }
        s
    }

    /// A value derived from this world, computed by `make` the first time it is asked for
    /// and shared afterwards (one slot per type `T`). Used for collision scenes.
    pub fn cached<T: Any + Send + Sync>(&self, make: impl FnOnce(&World) -> T) -> Arc<T> {
        let id = TypeId::of::<T>();
        if let Some(v) = self.lookup_cache::<T>(id) {
            return v;
        }
        // Compute without holding the lock: `make` may ask for other cached values.
        let value: Arc<T> = Arc::new(make(self));
        let mut slots = self
            .data
            .cache
            .slots
            .lock()
            .unwrap_or_else(|p| p.into_inner());
        if let Some((_, v)) = slots.iter().find(|(t, _)| *t == id) {
            if let Ok(v) = v.clone().downcast::<T>() {
                return v;
            }
        }
        slots.push((id, value.clone()));
        value
    }

    fn lookup_cache<T: Any + Send + Sync>(&self, id: TypeId) -> Option<Arc<T>> {
        let slots = self
            .data
            .cache
            .slots
            .lock()
            .unwrap_or_else(|p| p.into_inner());
        slots
            .iter()
            .find(|(t, _)| *t == id)
            .and_then(|(_, v)| v.clone().downcast::<T>().ok())
    }
}

impl std::fmt::Debug for World {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{self}")
    }
}

impl std::fmt::Display for World {
    /// `#<world 3 objects: counter plate mug>` (at most eight names).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let n = self.len();
        write!(f, "#<world {n} object{}", if n == 1 { "" } else { "s" })?;
        if n > 0 {
            write!(f, ":")?;
            for o in self.objects().take(8) {
                write!(f, " {}", o.name())?;
            }
            if n > 8 {
                write!(f, " ...")?;
            }
        }
        write!(f, ">")
    }
}

#[cfg(test)]
mod test {
    use super::*;

    fn plate_and_mug() -> World {
        World::new()
            .assert_object(
                "plate",
                "plate",
                Pose::identity(),
                &ObjectOptions::default(),
            )
            .unwrap()
            .assert_object(
                "mug",
                "mug",
                Pose::from_xyz(0.0, 0.0, 0.02),
                &ObjectOptions::default(),
            )
            .unwrap()
    }

    #[test]
    fn updates_return_new_worlds_and_leave_the_old_one() {
        let w = plate_and_mug();
        let before = w.snapshot();
        let w2 = w.move_object("mug", Pose::from_xyz(1.0, 0.0, 0.0)).unwrap();
        let w3 = w.retract("plate").unwrap();
        assert_eq!(w.snapshot(), before);
        assert_eq!(w2.pose("mug").unwrap().xyz(), [1.0, 0.0, 0.0]);
        assert_eq!(w3.names(), vec!["mug"]);
        assert_eq!(w3.object("mug").unwrap().type_name(), "mug");
        assert!(w.same_value(&w.clone()));
        assert!(!w.same_value(&w2));
    }

    #[test]
    fn duplicate_names_and_unknown_names_are_errors() {
        let w = plate_and_mug();
        let e = w
            .assert_object("cup", "mug", Pose::identity(), &ObjectOptions::default())
            .unwrap_err();
        assert!(e.to_string().contains("`mug` is already"), "{e}");
        let e = w.retract("spoon").unwrap_err().to_string();
        assert!(e.contains("spoon") && e.contains("plate, mug"), "{e}");
        let e = w
            .assert_object(
                "mug",
                "m2",
                Pose::identity(),
                &ObjectOptions {
                    mass: Some(-1.0),
                    ..Default::default()
                },
            )
            .unwrap_err();
        assert!(e.to_string().contains("mass"), "{e}");
    }

    #[test]
    fn similar_tolerates_small_motion_only() {
        let w = plate_and_mug();
        let w2 = w
            .move_object("mug", Pose::from_xyz(0.0, 0.0, 0.0205))
            .unwrap();
        assert!(w.similar(&w2, 1e-3));
        assert!(!w.similar(&w2, 1e-4));
        assert!(!w.similar(&w.retract("mug").unwrap(), 1.0));
    }

    #[test]
    fn the_cache_is_per_value() {
        let w = plate_and_mug();
        let a = w.cached(|w| w.len());
        let b = w.cached(|_| 99usize);
        assert_eq!((*a, *b), (2, 2));
        let w2 = w.retract("mug").unwrap();
        assert_eq!(*w2.cached(|w| w.len()), 1);
    }

    #[test]
    fn worlds_cross_threads() {
        fn send_sync<T: Send + Sync>() {}
        send_sync::<World>();
        let w = plate_and_mug();
        let names = std::thread::spawn(move || w.names()).join().unwrap();
        assert_eq!(names, vec!["plate", "mug"]);
    }

    #[test]
    fn prints_names() {
        assert_eq!(plate_and_mug().to_string(), "#<world 2 objects: plate mug>");
        assert_eq!(World::new().to_string(), "#<world 0 objects>");
    }
}
