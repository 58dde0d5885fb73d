//! Errors of the world database.

use thiserror::Error;

use crate::geometry::GeometryError;

/// What went wrong in a world operation. Messages name the bad value and what is accepted.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum WorldError {
    /// The name is not an object in the world.
    #[error(
        "no object `{name}` in the world{}; known: {}",
        did_you_mean(close),
        list_or_none(known)
    )]
    UnknownObject {
        /// The name asked for.
        name: String,
        /// Names the world does hold.
        known: Vec<String>,
        /// Names of objects and links that look like it.
        close: Vec<String>,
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
    /// A bad pose, shape or mesh file.
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    /// An object or type whose shapes cannot be used (none, or a triangle mesh on an object
    /// that moves).
    #[error("bad shape: {0}")]
    BadShape(String),
    /// A class definition or link naming pattern that cannot be used.
    #[error("bad class: {0}")]
    BadClass(String),
    /// A robot operation on an object that is not articulated.
    #[error("`{name}` is a `{type_name}`, not a robot or an articulated model")]
    NotArticulated {
        /// The object.
        name: String,
        /// Its type.
        type_name: String,
    },
    /// A link name that fits several articulated objects.
    #[error("`{name}` is a link of several objects; say which: {}", choices.join(", "))]
    AmbiguousLink {
        /// The bare link name.
        name: String,
        /// Qualified names that match.
        choices: Vec<String>,
    },
    /// An error of a robot model (URDF, joint values, arms).
    #[error(transparent)]
    Robot(#[from] crate::robot::RobotError),
    /// An attachment that cannot be made (an object holding itself, or held twice).
    #[error("cannot attach: {0}")]
    BadAttachment(String),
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

fn did_you_mean(close: &[String]) -> String {
    if close.is_empty() {
        String::new()
    } else {
        format!("; did you mean {}?", close.join(", "))
    }
}

fn list_or_none(names: &[String]) -> String {
    if names.is_empty() {
        "(none)".to_string()
    } else {
        names.join(", ")
    }
}
