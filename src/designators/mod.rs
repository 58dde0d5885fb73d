//! Designators (the paper's section IV, CRAM's): symbolic descriptions of locations,
//! objects and actions whose parameters spatula infers.
//!
//! | module | owns |
//! |---|---|
//! | [`description`] | `Designator`, `Kind`, `Value`: what a designator says, checked key by key |
//! | [`location`] | a location designator compiled into a [`plan::LocationPlan`] |
//! | `parts` | what a location's keys name, checked against the world, and its robot |
//! | `standing` | where a robot stands: `(to reach)`, `(to see)`, `(to open)`, `(to close)` |
//! | [`mod@plan`] | what a location compiles into: constraints and validators |
//! | [`validators`] | each check of a candidate: its name, check, reason and sentence |
//! | [`chain`] | the solutions a designator shares with its `next-solution` successors |
//! | [`record`] | the costmaps searches drew from, kept for pictures |
//! | [`explain`] | why a designator has its solution, or none |
//! | [`resolve`] | a location's search in Rust, candidates checked on all cores |
//!
//! A location resolves in one of two ways that give the same answers (a test holds them
//! to it). The relational search (`lib/designators.scm`) is the paper's: candidates come
//! from the costmap as a miniKanren stream and the validators are the relations
//! `stableo`, `visibleo`, `reachableo`, ... over a copy of the world with the object moved
//! to the candidate. The parallel search ([`resolve::Search`], the default) checks the
//! same candidates with the same predicates, several at once.

pub mod chain;
pub mod description;
pub mod explain;
pub mod location;
mod parts;
pub mod plan;
pub mod record;
pub mod resolve;
mod standing;
pub mod validators;

pub use chain::{Chain, ChainState, SearchProgress, Solution};
pub use description::{Designator, Expect, Kind, Property, Value};
pub use location::{nested, plan, prepare, Prepared};
pub use plan::LocationPlan;
pub use record::{CostmapRecord, RecordedCostmap};
pub use validators::{Checks, Validator};

use thiserror::Error;

use crate::predicates::PredicateError;
use crate::world::WorldError;

/// Why a designator could not be made or resolved.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum DesignatorError {
    /// An unknown key, a missing value, a value of the wrong kind.
    #[error("malformed designator: {0}")]
    Malformed(String),
    /// An unknown object, or another world error.
    #[error(transparent)]
    World(#[from] WorldError),
    /// A predicate underneath failed.
    #[error(transparent)]
    Predicate(#[from] PredicateError),
    /// Its costmap could not be built (a bad parameter; not "no place", see
    /// [`location::Prepared::NoPlace`]).
    #[error(transparent)]
    Costmap(#[from] crate::costmap::CostmapError),
    /// The world lacks what the designator needs (a robot, a camera).
    #[error("{0}")]
    Unresolvable(String),
    /// The world as it is leaves it no solution (every hand is full): a failure a plan may
    /// recover from, as [`location::Prepared::NoPlace`].
    #[error("{0}")]
    NoSolution(String),
}
