//! The world database: objects, shapes, types and the immutable [`World`] value.
//!
//! Units are metres, radians, kilograms; frames are right-handed with z up.

mod catalog;
mod database;
mod error;
mod kitchen;
mod mesh;
mod object;
mod pose;
mod shape;

pub use catalog::{Catalog, ObjectType};
pub use database::{ObjectOptions, World, GRAVITY};
pub use error::WorldError;
pub use kitchen::kitchen_world;
pub use mesh::{mesh_shape, read_mesh, MeshData, MeshMode};
pub use object::{Motion, Object, Physical};
pub use pose::Pose;
pub use shape::{from_parry_pose, to_parry_pose, Geometry, Shape};
