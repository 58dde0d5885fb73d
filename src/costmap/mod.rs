//! Generative models: samplers that propose candidate poses.
//!
//! For now the paper's `randomPoseOn`: poses uniformly over a support's top surface.

mod surface;

pub use surface::{is_pose_on, PoseOnOptions, PoseOnSampler, TopSurface, YawMode};
