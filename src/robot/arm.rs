//! Arms: chains from a base link to a tool frame, with what grasping needs to know about the
//! hand at the end: which way it approaches, which way is "up" for it, its gripper joints
//! and the grasps it offers.

use super::error::RobotError;
use super::grasp::{Axis, GraspKind};
use super::kinematics::Chain;
use super::model::Model;
use crate::geometry::Pose;

/// One joint of a gripper and its open and closed values (radians or metres).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GripperJoint {
    /// The joint's index in the model.
    pub joint: usize,
    /// Its value with the gripper open.
    pub open: f64,
    /// Its value with the gripper closed.
    pub closed: f64,
}

/// An arm of a robot.
#[derive(Clone, Debug, PartialEq)]
pub struct Arm {
    /// Its name (`left`, `right`, `arm`, ...).
    pub name: String,
    /// Link the arm is mounted on (the chain's base).
    pub base: usize,
    /// The tool link (the chain's tip): the point between the fingertips, or the flange.
    pub tool: usize,
    /// The tool centre point in the tool link's frame (identity when the tool link is the
    /// point between the fingertips). Grasps place this frame; IK moves the tool link.
    pub tcp: Pose,
    /// Its free movable joints, base first.
    pub joints: Vec<usize>,
    /// The tool centre point's axis that points out of the hand towards what it grasps (+x
    /// for a PR2 gripper, +z for a Panda hand).
    pub approach: Axis,
    /// The tool centre point's axis that points up in a side grasp (across the fingers' closing
    /// direction: +z for a PR2 gripper, +x for a Panda hand).
    pub up: Axis,
    /// The gripper's joints (empty for a flange).
    pub gripper: Vec<GripperJoint>,
    /// The grasps it offers, in the order they are tried.
    pub grasps: Vec<GraspKind>,
}

/// Axes this close to parallel are not two directions, radians.
const PARALLEL: f64 = 1e-3;

impl Arm {
    /// The arm from `base` to `tool` (link names), named `name`, with a PR2-like hand:
    /// approach +x, up +z, no gripper joints, the side and top grasps.
    pub fn new(model: &Model, name: &str, base: &str, tool: &str) -> Result<Arm, RobotError> {
        let (b, t) = (model.link(base)?, model.link(tool)?);
        Arm::between(model, name, b, t)
    }

    /// As [`Arm::new`], with link indices.
    pub fn between(model: &Model, name: &str, base: usize, tool: usize) -> Result<Arm, RobotError> {
        let chain = Chain::new(model, base, tool).map_err(|_| {
            RobotError::BadRequest(format!(
                "arm `{name}`: the tool frame `{}` is not below the base `{}`; the base is a link on the path from the root to the tool",
                model.links()[tool].name,
                model.links()[base].name
            ))
        })?;
        if chain.is_empty() {
            return Err(RobotError::BadRequest(format!(
                "arm `{name}`: no movable joint between `{}` and `{}`: that is not an arm",
                model.links()[base].name,
                model.links()[tool].name
            )));
        }
        Ok(Arm {
            name: name.to_string(),
            base,
            tool,
            tcp: Pose::identity(),
            joints: chain.joints,
            approach: [1.0, 0.0, 0.0],
            up: [0.0, 0.0, 1.0],
            gripper: Vec::new(),
            grasps: GraspKind::DEFAULT.to_vec(),
        })
    }

    /// The same arm with other tool axes; they must be unit length (they are normalised) and
    /// not parallel.
    pub fn with_axes(mut self, approach: Axis, up: Axis) -> Result<Arm, RobotError> {
        let unit = |a: Axis, what: &str| {
            let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
            if !(n.is_finite() && n > 1e-9) {
                return Err(RobotError::BadRequest(format!(
                    "arm `{}`: the {what} axis {a:?} is not a direction",
                    self.name
                )));
            }
            Ok(a.map(|v| v / n))
        };
        let (a, u) = (unit(approach, "approach")?, unit(up, "up")?);
        let cos = a[0] * u[0] + a[1] * u[1] + a[2] * u[2];
        if cos.abs().min(1.0).acos() < PARALLEL {
            return Err(RobotError::BadRequest(format!(
                "arm `{}`: the approach axis {a:?} and the up axis {u:?} are parallel; up must point across the approach",
                self.name
            )));
        }
        // Up is kept across the approach: its part along the approach is dropped.
        let along = [a[0] * cos, a[1] * cos, a[2] * cos];
        let across = [u[0] - along[0], u[1] - along[1], u[2] - along[2]];
        self.approach = a;
        self.up = unit(across, "up")?;
        Ok(self)
    }

    /// The arm's kinematic chain.
    pub fn chain(&self, model: &Model) -> Chain {
        Chain::new(model, self.base, self.tool)
            .expect("an arm's chain was checked when it was made")
    }

    /// Where the tool link must be for the tool centre point to be at `tcp_target`.
    pub fn tool_target(&self, tcp_target: &Pose) -> Pose {
        tcp_target.compose(&Pose::from_isometry(self.tcp.isometry().inverse()))
    }

    /// The gripper's joint values, open or closed.
    pub fn gripper_values(&self, open: bool) -> Vec<(usize, f64)> {
        self.gripper
            .iter()
            .map(|g| (g.joint, if open { g.open } else { g.closed }))
            .collect()
    }
}
