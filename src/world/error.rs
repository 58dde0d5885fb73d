//! Errors of the world database.

use thiserror::Error;

/// What went wrong in a world operation. Messages name the bad value and what is accepted.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum WorldError {
    /// The name is not an object in the world.
    #[error("no object `{name}` in the world; known: {}", list_or_none(known))]
    UnknownObject {
        /// The name asked for.
        name: String,
        /// Names the world does hold.
        known: Vec<String>,
    },
    /// An object with this name exists already.
    #[error("an object named `{name}` is already in the world (a `{existing_type}`); names must be unique: retract it first or pick another name")]
    DuplicateName {
        /// The taken name.
        name: String,
        /// Type of the object that holds it.
        existing_type: String,
    },
    /// The type is not in the world's catalog.
    #[error("unknown object type `{name}`; known types: {}", list_or_none(known))]
    UnknownType {
        /// The type asked for.
        name: String,
        /// Types the catalog holds.
        known: Vec<String>,
    },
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
    /// A physical property out of range (mass, friction, ...).
    #[error("bad {property}: {value}; {accepted}")]
    BadProperty {
        /// Which property.
        property: &'static str,
        /// The given value, printed.
        value: String,
        /// What would be accepted.
        accepted: &'static str,
    },
}

fn list_or_none(names: &[String]) -> String {
    if names.is_empty() {
        "(none)".to_string()
    } else {
        names.join(", ")
    }
}
