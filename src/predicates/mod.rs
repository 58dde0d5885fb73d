//! The paper's predicates as plain Rust functions of a world (`&World`), by object name.
//!
//! They never change the world they are given. Unknown names are errors that list the
//! known ones.

mod blocking;
mod contact;
mod error;
pub mod explain;
mod gaze;
mod reachability;
mod ride;
mod stability;
mod support;
mod visibility;

pub use blocking::{blocking, BlockingParams};
pub(crate) use blocking::{links_at, parts_below};
pub use contact::{contact, contact_pairs, contact_point, contacts};
pub use error::PredicateError;
pub use gaze::{can_aim, link_camera, look_at, robot_camera, target_point};
pub use reachability::{
    arm_chain, free_arms, grasps_of, holding_arm, reach_attempts, reach_pose, reachable,
    reachable_arms, robot, ReachAttempt, ReachParams,
};
pub use ride::set_joints;
pub use stability::{stability_report, stable, stable_objects, world_stable};
pub use support::{collisions, stands_on, supports};
pub use visibility::{
    occluders, visibility, visibility_report, visible, visible_objects, VisibilityParams,
    VisibilityReport,
};
