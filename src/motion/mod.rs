//! Motions a projection checks before it lets a robot make them: the base driving along the
//! floor (`base`), the arm moving its hand along straight lines (`arm`), and those lines
//! for picking and placing (`manipulation`), and a hand on a handle while a drawer or a
//! door moves (`opening`). They sweep the robot's collision shapes (and what it carries)
//! through the scene of one world value and report what they would hit; none changes the
//! world it is given (an opening gives back the world it ends in).

mod arm;
mod base;
mod grid_search;
mod manipulation;
mod opening;
mod sweep;

pub use arm::{arm_motion, ArmMotion, MotionParams, Stroke};
pub use base::{base_path, search_base_path, BasePath, PathParams, Route};
pub use manipulation::{
    pick_motion, pickable, place_motion, pour_motion, pour_pose, suited_grasps, LIFT,
    POUR_CLEARANCE,
};
pub use opening::{open_motion, opens, Opening, MAX_HALVINGS};
