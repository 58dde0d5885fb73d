//! Robot descriptions: what spatula must know about a robot beyond its URDF, as data.
//!
//! - **arms**: name, base link, tool frame, the tool's approach and up axes, gripper joints
//!   with their open and closed values, the grasps offered ([`Arm`]);
//! - **camera**: a link and its convention (a ROS optical frame, z forward; or x forward),
//!   or an external camera at a world pose with its own field of view and resolution;
//! - **torso** joints, **head** (pan/tilt) joints, the **park** joint state;
//! - **base**: mobile (navigating, `(to reach)` and `(to see)` move it) or fixed.
//!
//! A description is written as an s-expression ([`Description::to_datum`],
//! [`Description::from_datum`]; `docs/robots.md` has the format). spatula ships descriptions
//! for the robots it knows, applied by the URDF's robot name ([`shipped`]); for any other
//! robot, [`suggest`] proposes one from the URDF's structure.

mod datum;
mod form;
mod shipped;
mod suggest;

pub use datum::Datum;
pub use shipped::{shipped, shipped_names};
pub use suggest::suggest;

use super::arm::Arm;
use super::error::RobotError;
use super::model::Model;
use crate::geometry::Pose;

/// How a camera frame is oriented.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Convention {
    /// ROS's optical frame: z forward, x right, y down.
    Optical,
    /// A body frame: x forward, y left, z up (ROS's `camera_link`).
    XForward,
}

impl Convention {
    /// `optical` or `x-forward`.
    pub fn name(&self) -> &'static str {
        match self {
            Convention::Optical => "optical",
            Convention::XForward => "x-forward",
        }
    }

    /// The optical frame (z forward, x right, y down) in this frame.
    pub fn optical_in_frame(&self) -> Pose {
        match self {
            Convention::Optical => Pose::identity(),
            // Columns: optical x (right) = -y, optical y (down) = -z, optical z = +x.
            Convention::XForward => Pose::from_isometry(nalgebra::Isometry3::from_parts(
                nalgebra::Translation3::identity(),
                nalgebra::UnitQuaternion::from_rotation_matrix(
                    &nalgebra::Rotation3::from_matrix_unchecked(nalgebra::Matrix3::new(
                        0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, -1.0, 0.0,
                    )),
                ),
            )),
        }
    }

    /// The frame's forward axis, in the frame.
    pub fn forward(&self) -> [f64; 3] {
        match self {
            Convention::Optical => [0.0, 0.0, 1.0],
            Convention::XForward => [1.0, 0.0, 0.0],
        }
    }
}

/// Field of view and resolution given with a camera (else the session's are used).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lens {
    /// Horizontal field of view, radians.
    pub hfov: f64,
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
}

/// Where a robot sees from.
#[derive(Clone, Debug, PartialEq)]
pub enum CameraMount {
    /// A link of the robot (its head's camera).
    Link {
        /// The link's index.
        link: usize,
        /// How the link's frame is oriented.
        convention: Convention,
        /// Its lens, if the description gives one.
        lens: Option<Lens>,
    },
    /// A camera that is not part of the robot (on a tripod), at a world pose of its
    /// optical frame.
    External {
        /// Pose of the optical frame in the world (z forward, x right, y down).
        pose: Pose,
        /// Its lens, if the description gives one.
        lens: Option<Lens>,
    },
}

/// Whether the robot can move its base.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Base {
    /// It drives: navigating, `(to reach)` and `(to see)` move it.
    Mobile,
    /// It is bolted down: it works from where it stands.
    Fixed,
}

impl Base {
    /// `mobile` or `fixed`.
    pub fn name(&self) -> &'static str {
        match self {
            Base::Mobile => "mobile",
            Base::Fixed => "fixed",
        }
    }
}

/// What spatula knows about a robot beyond its URDF. Indices refer to the model the
/// description was checked against.
#[derive(Clone, Debug, PartialEq)]
pub struct Description {
    /// The arms, by name.
    pub arms: Vec<Arm>,
    /// Where it sees from, if anywhere.
    pub camera: Option<CameraMount>,
    /// Torso joints (moved with an arm when reaching with the torso).
    pub torso: Vec<usize>,
    /// Head joints that aim the camera (pan, tilt).
    pub head: Vec<usize>,
    /// The park joint state: arms out of the way.
    pub park: Vec<(usize, f64)>,
    /// Mobile or fixed.
    pub base: Base,
}

impl Description {
    /// A description with nothing in it: no arms, no camera, a fixed base (an environment).
    pub fn empty() -> Description {
        Description {
            arms: Vec::new(),
            camera: None,
            torso: Vec::new(),
            head: Vec::new(),
            park: Vec::new(),
            base: Base::Fixed,
        }
    }

    /// The description of `model`: the shipped one for its name when it fits the model, else
    /// the suggestion.
    pub fn for_model(model: &Model) -> Description {
        shipped(model)
            .and_then(Result::ok)
            .unwrap_or_else(|| suggest(model))
    }

    /// The arm called `name`.
    pub fn arm(&self, name: &str) -> Option<&Arm> {
        self.arms.iter().find(|a| a.name == name)
    }

    /// Reads a description of a robot with `model` from its written form, checking every
    /// name and value against the model. `robot` names the robot in errors.
    pub fn from_datum(d: &Datum, model: &Model, robot: &str) -> Result<Description, RobotError> {
        form::read(d, model, robot)
    }

    /// The written form, which [`Description::from_datum`] reads back.
    pub fn to_datum(&self, model: &Model) -> Datum {
        form::write(self, model)
    }
}
