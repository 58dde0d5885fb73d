//! Robots and articulated environments: URDF models, kinematic chains, inverse kinematics,
//! arms, robot descriptions.
//!
//! A [`Model`] is immutable and shared; where it stands and how its joints are set is part
//! of a world value (see `world::Articulation`).

mod aim;
mod arm;
mod builtin;
pub mod description;
mod error;
mod grasp;
mod ik;
mod kinematics;
mod model;
mod urdf;

pub use aim::{aim, aiming_joints};
pub use arm::{Arm, GripperJoint};
pub use builtin::{spatula_pr2, SPATULA_PR2_URDF};
pub use description::{Base, CameraMount, Convention, Datum, Description, Lens};
pub use error::{close_names, RobotError};
pub use grasp::{grasp_poses, hand_rotation, Axis, GraspKind, GraspParams, PR2_HAND};
pub use ik::{random_configuration, solve as solve_ik, IkParams, IkResult};
pub use kinematics::Chain;
pub use model::{joint_motion, Inertial, Joint, JointKind, Limits, Link, Mimic, Model, Visual};
pub use urdf::{
    check_urdfs, environment_package_path, load_urdf, parse_urdf, resolve_mesh, urdf_files,
    CollisionMode, Outcome, UrdfCheck, UrdfOptions,
};
