//! Errors of the generative models.

use thiserror::Error;

use crate::predicates::PredicateError;
use crate::world::WorldError;

/// Why a costmap could not be built or sampled.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum CostmapError {
    /// An unknown object or link, or another world error.
    #[error(transparent)]
    World(#[from] WorldError),
    /// A predicate underneath failed (a robot without arms, a bad camera).
    #[error(transparent)]
    Predicate(#[from] PredicateError),
    /// A picture that could not be written.
    #[error(transparent)]
    Render(#[from] crate::render::RenderError),
    /// A parameter out of range; the message names it and what is accepted.
    #[error("{0}")]
    BadParameter(String),
    /// The constraints cover no common area of the plane.
    #[error("empty region: {0}")]
    EmptyRegion(String),
    /// The grid would exceed the cell limit; the message says how large it would be.
    #[error("grid too large: {0}")]
    TooLarge(String),
    /// A support with no upward-facing surface (or none the object fits on).
    #[error("{0}")]
    NoSurface(String),
    /// The product of the constraints is zero everywhere.
    #[error("{constraints}: no overlap{detail}")]
    ZeroProduct {
        /// The constraints whose product vanished, joined with ` × `.
        constraints: String,
        /// More about why, starting with `; ` (or empty).
        detail: String,
    },
}

impl From<crate::robot::RobotError> for CostmapError {
    fn from(e: crate::robot::RobotError) -> Self {
        CostmapError::World(e.into())
    }
}

impl CostmapError {
    /// The constraints are well formed but leave no place in this world (no overlap, an
    /// empty region, a support without a surface the object fits on): for a designator,
    /// a failure a plan may recover from, not a mistake in what it says.
    pub fn is_no_place(&self) -> bool {
        matches!(
            self,
            CostmapError::ZeroProduct { .. }
                | CostmapError::EmptyRegion(_)
                | CostmapError::NoSurface(_)
        )
    }
}
