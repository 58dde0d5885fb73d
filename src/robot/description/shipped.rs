//! The descriptions spatula ships, applied by the URDF's robot name: `lib/robots/*.scm`.

use super::{Datum, Description};
use crate::robot::error::RobotError;
use crate::robot::model::Model;

/// URDF robot names and the description written for them.
const SHIPPED: &[(&str, &str)] = &[
    ("pr2", include_str!("../../../lib/robots/pr2.scm")),
    (
        "spatula-pr2",
        include_str!("../../../lib/robots/spatula-pr2.scm"),
    ),
    ("panda", include_str!("../../../lib/robots/panda.scm")),
    (
        "xarm6_with_gripper",
        include_str!("../../../lib/robots/xarm6_with_gripper.scm"),
    ),
    ("xarm6", include_str!("../../../lib/robots/xarm6.scm")),
    ("lbr_iiwa", include_str!("../../../lib/robots/lbr_iiwa.scm")),
];

/// The URDF robot names spatula has a description for.
pub fn shipped_names() -> Vec<&'static str> {
    SHIPPED.iter().map(|(n, _)| *n).collect()
}

/// The shipped description for `model`'s robot name: `None` when there is none, an error
/// when the model of that name does not fit it (another robot with the same name).
pub fn shipped(model: &Model) -> Option<Result<Description, RobotError>> {
    let (_, text) = SHIPPED.iter().find(|(n, _)| *n == model.name())?;
    let datum = Datum::parse(text).expect("the shipped descriptions are well-formed");
    Some(Description::from_datum(&datum, model, model.name()))
}
