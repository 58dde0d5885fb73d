//! Motions a projection checks before it lets a robot make them: the base driving along the
//! floor (`base`), the arm moving its hand along a straight line (`arm`). Both sweep the
//! robot's collision shapes (and what it carries) through the scene of one world value and
//! report what they would hit; neither changes a world.

mod arm;
mod base;
mod sweep;

pub use arm::{arm_motion, ArmMotion, MotionParams, Stroke};
pub use base::{base_path, BasePath, PathParams, Route};
