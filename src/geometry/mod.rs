//! Geometry shared by worlds and robots: poses, collision shapes and mesh files.
//!
//! Units are metres and radians; frames are right-handed with z up. Cylinders, capsules and
//! frustums run along their local z axis, as in URDF.

mod error;
mod mesh;
mod pose;
mod shape;

pub use error::GeometryError;
pub use mesh::{
    mesh_shape, mesh_shapes, read_mesh, read_mesh_parts, MeshData, MeshMode, MAX_COORDINATE,
};
pub use pose::Pose;
pub use shape::{from_parry_pose, to_parry_pose, Geometry, Shape};
