//! Errors of the predicates.

use thiserror::Error;

use crate::world::WorldError;

/// Why a predicate could not answer.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum PredicateError {
    /// An unknown object or another world error.
    #[error(transparent)]
    World(#[from] WorldError),
    /// A render that could not be made (bad camera, no GPU, a file).
    #[error(transparent)]
    Render(#[from] crate::render::RenderError),
    /// A parameter out of range; the message names it and what is accepted.
    #[error("{0}")]
    BadParameter(String),
    /// A name that is no container where one is needed; the message lists the containers.
    #[error("{0}")]
    NotContainer(String),
}

impl From<crate::robot::RobotError> for PredicateError {
    fn from(e: crate::robot::RobotError) -> Self {
        PredicateError::World(e.into())
    }
}
