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

/// The PR2's park configuration of the arms, torso down (radians, metres), from the
/// benchmark scene: arms folded in front of the body, clear of tables and counters.
pub const PARK: &[(&str, f64)] = &[
    ("torso_lift_joint", 0.0),
    ("r_shoulder_pan_joint", -1.712),
    ("r_shoulder_lift_joint", -0.256),
    ("r_upper_arm_roll_joint", -1.463),
    ("r_elbow_flex_joint", -2.12),
    ("r_forearm_roll_joint", 1.766),
    ("r_wrist_flex_joint", -0.07),
    ("r_wrist_roll_joint", 0.051),
    ("l_shoulder_pan_joint", 1.712),
    ("l_shoulder_lift_joint", -0.264),
    ("l_upper_arm_roll_joint", 1.38),
    ("l_elbow_flex_joint", -2.12),
    ("l_forearm_roll_joint", 16.996),
    ("l_wrist_flex_joint", -0.073),
    ("l_wrist_roll_joint", 0.0),
];
