//! Looking at something: the world with a robot's head turned so its camera points at a
//! target (the `looking-at` action and the `seen` validator), and the camera a robot sees
//! through, from its description.

use super::{robot, PredicateError};
use crate::render::{Camera, Intrinsics};
use crate::robot::{CameraMount, Lens};
use crate::world::{Entity, World};

/// The centre of `name`'s bounding box (an object or a link), the point looked at.
pub fn target_point(w: &World, name: &str) -> Result<[f64; 3], PredicateError> {
    let (lo, hi) = w.entity_aabb(w.resolve(name)?);
    Ok([0, 1, 2].map(|k| (lo[k] + hi[k]) / 2.0))
}

/// Whether `robot_name` can turn its camera: a camera on a link and head joints to turn it.
pub fn can_aim(w: &World, robot_name: &str) -> Result<bool, PredicateError> {
    let (_, _, art) = robot(w, robot_name)?;
    let d = art.description();
    Ok(matches!(d.camera, Some(CameraMount::Link { .. })) && !d.head.is_empty())
}

/// `w` with `robot_name`'s head turned so its camera points at `target`, as closely as the
/// joint limits allow: the description's head joints and camera, or, given `link`, the
/// joints between the root and that link outside the arms, turning its z axis.
pub fn look_at(
    w: &World,
    robot_name: &str,
    target: [f64; 3],
    link: Option<&str>,
) -> Result<World, PredicateError> {
    let (_, o, art) = robot(w, robot_name)?;
    let model = art.model();
    let d = art.description();
    let (frame, joints) = match link {
        Some(name) => {
            let l = model.link(name).map_err(|e| e.about(robot_name))?;
            let arm_joints: Vec<usize> = art.arms().iter().flat_map(|x| x.joints.clone()).collect();
            let joints = crate::robot::aiming_joints(model, l, &arm_joints);
            if joints.is_empty() {
                return Err(PredicateError::BadParameter(format!(
                    "no joint of `{robot_name}` outside its arms turns `{name}`"
                )));
            }
            ((l, [0.0, 0.0, 1.0]), joints)
        }
        None => match &d.camera {
            Some(CameraMount::Link {
                link, convention, ..
            }) if !d.head.is_empty() => ((*link, convention.forward()), d.head.clone()),
            Some(CameraMount::External { .. }) => {
                return Err(PredicateError::BadParameter(format!(
                    "robot `{robot_name}` sees through a camera in the world, not on a head: it has nothing to turn"
                )))
            }
            Some(CameraMount::Link { .. }) => {
                return Err(PredicateError::BadParameter(format!(
                    "robot `{robot_name}` has no head joints to turn its camera; its description names none (head ...)"
                )))
            }
            None => {
                return Err(PredicateError::BadParameter(format!(
                    "robot `{robot_name}` has no camera; describe one with (camera (link ...)) or (camera (pose ...))"
                )))
            }
        },
    };
    let (state, _) = crate::robot::aim(model, art.state(), o.pose(), frame, &joints, target)?;
    Ok(w.update_articulation(robot_name, |art| art.with_state(state))?)
}

/// The camera a robot sees through at `link` in `w`, with `intrinsics`.
pub fn link_camera(
    w: &World,
    robot_name: &str,
    link: &str,
    intrinsics: Intrinsics,
) -> Result<Camera, PredicateError> {
    let (i, _, art) = robot(w, robot_name)?;
    let l = art.model().link(link).map_err(|e| e.about(robot_name))?;
    Ok(Camera::new(w.entity_pose(Entity::Link(i, l)), intrinsics)?)
}

/// The camera `robot_name` sees through, from its description: its camera link's optical
/// frame (a link in another convention turned to it) or the external camera's pose, with
/// the description's lens where it gives one, else `intrinsics`.
pub fn robot_camera(
    w: &World,
    robot_name: &str,
    intrinsics: Intrinsics,
) -> Result<Camera, PredicateError> {
    let (i, _, art) = robot(w, robot_name)?;
    let with_lens = |lens: &Option<Lens>| match lens {
        Some(l) => Intrinsics {
            hfov: l.hfov,
            width: l.width,
            height: l.height,
            ..intrinsics
        },
        None => intrinsics,
    };
    match &art.description().camera {
        Some(CameraMount::Link {
            link,
            convention,
            lens,
        }) => {
            let pose = w
                .entity_pose(Entity::Link(i, *link))
                .compose(&convention.optical_in_frame());
            Ok(Camera::new(pose, with_lens(lens))?)
        }
        Some(CameraMount::External { pose, lens }) => Ok(Camera::new(*pose, with_lens(lens))?),
        None => Err(PredicateError::BadParameter(format!(
            "robot `{robot_name}` has no camera: its description names none; add (camera (link name)) or, for a camera on a tripod, (camera (pose ((x y z) (qx qy qz qw))))"
        ))),
    }
}
