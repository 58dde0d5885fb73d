//! The world database: objects, shapes, types and the immutable [`World`] value.
//!
//! Units are metres, radians, kilograms; frames are right-handed with z up.

mod articulation;
mod attachment;
mod catalog;
mod class_of;
mod classes;
mod database;
mod entity;
mod error;
mod kitchen;
mod object;

pub use articulation::Articulation;
pub use catalog::{Catalog, ObjectType};
pub use classes::{classes_entry, Class, Classes, CLASS_KEYS};
pub use database::{ObjectOptions, World, GRAVITY};
pub use entity::Entity;
pub use error::WorldError;
pub use kitchen::kitchen_world;
pub use object::{Body, Motion, Object, Part, Physical, VisualPart};

pub use crate::geometry::{
    from_parry_pose, mesh_shape, read_mesh, to_parry_pose, Geometry, GeometryError, MeshData,
    MeshMode, Pose, Shape,
};
