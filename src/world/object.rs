//! Objects: named rigid bodies with collision shapes, a pose and physical properties.

use std::sync::Arc;

use super::{Pose, Shape, WorldError};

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

/// An object in a world. Immutable; worlds share objects through `Arc`.
#[derive(Clone, Debug)]
pub struct Object {
    name: Arc<str>,
    type_name: Arc<str>,
    shapes: Arc<[Shape]>,
    pose: Pose,
    physical: Physical,
}

impl PartialEq for Object {
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
            && self.type_name == other.type_name
            && self.pose == other.pose
            && self.physical == other.physical
            && (Arc::ptr_eq(&self.shapes, &other.shapes) || self.shapes == other.shapes)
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
            shapes,
            pose,
            physical,
        })
    }

    /// The object's unique name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The name of its type (`mug`, `counter`, ...).
    pub fn type_name(&self) -> &str {
        &self.type_name
    }

    /// Its collision shapes, in the object frame.
    pub fn shapes(&self) -> &Arc<[Shape]> {
        &self.shapes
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
        self.aabb_at(&self.pose)
    }

    /// World-frame axis-aligned bounds if the object stood at `pose`.
    pub fn aabb_at(&self, pose: &Pose) -> ([f64; 3], [f64; 3]) {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for s in self.shapes.iter() {
            let (a, b) = s.aabb(pose);
            for i in 0..3 {
                lo[i] = lo[i].min(a[i]);
                hi[i] = hi[i].max(b[i]);
            }
        }
        (lo, hi)
    }
}
