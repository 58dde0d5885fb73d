//! spatula's own robot, shipped in the binary: `lib/robots/spatula_pr2.urdf`, a PR2-like
//! model with the real PR2's kinematics and primitive geometry.

use std::sync::{Arc, OnceLock};

use super::{parse_urdf, Model, UrdfOptions};

/// The URDF text of spatula's PR2-like robot.
pub const SPATULA_PR2_URDF: &str = include_str!("../../lib/robots/spatula_pr2.urdf");

/// The model of spatula's PR2-like robot (parsed once).
pub fn spatula_pr2() -> Arc<Model> {
    static MODEL: OnceLock<Arc<Model>> = OnceLock::new();
    MODEL
        .get_or_init(|| {
            Arc::new(
                parse_urdf(
                    SPATULA_PR2_URDF,
                    None,
                    "spatula-pr2",
                    &UrdfOptions::default(),
                )
                .expect("the shipped robot model is valid"),
            )
        })
        .clone()
}
