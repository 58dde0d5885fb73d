//! What a location designator compiles into: the costmap constraints that generate its
//! candidates and the validators that check them (made by `location::plan`).

use super::validators::Validator;
use crate::costmap::Constraint;

/// What a location designator compiles into.
#[derive(Clone, Debug, PartialEq)]
pub struct LocationPlan {
    /// The generator: the constraints of its costmap.
    pub constraints: Vec<Constraint>,
    /// The object moved to each candidate (the robot, for `(to reach)` and `(to see)`).
    pub placed: Option<String>,
    /// The robot the plan is for.
    pub robot: Option<String>,
    /// Whether the checks look through the robot's camera (its description says which).
    pub camera: bool,
    /// The checks, cheapest first (a candidate is turned down for the first that fails).
    pub validators: Vec<Validator>,
}
