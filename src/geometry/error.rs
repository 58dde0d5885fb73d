//! Errors of geometry: poses, shapes and mesh files.

use thiserror::Error;

/// A pose, shape or mesh that cannot be used. Messages name the bad value and what is
/// accepted.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum GeometryError {
    /// A pose with non-finite numbers, a zero quaternion or the wrong shape.
    #[error("bad pose: {0}")]
    BadPose(String),
    /// A shape with bad dimensions or mesh data.
    #[error("bad shape: {0}")]
    BadShape(String),
    /// A mesh file that is missing, unreadable or empty.
    #[error("cannot use mesh file {path}: {reason}")]
    MeshFile {
        /// The file.
        path: String,
        /// Why it cannot be used.
        reason: String,
    },
}
