//! Looking at something: the world with a robot's head turned so a camera link's optical
//! axis points at a target (the `looking-at` action and the `seen` validator).

use super::{robot, PredicateError};
use crate::world::{Entity, World};

/// The centre of `name`'s bounding box (an object or a link), the point looked at.
pub fn target_point(w: &World, name: &str) -> Result<[f64; 3], PredicateError> {
    let (lo, hi) = w.entity_aabb(w.resolve(name)?);
    Ok([0, 1, 2].map(|k| (lo[k] + hi[k]) / 2.0))
}

/// `w` with `robot_name`'s joints between its root and `link` (its arms excepted) aimed so
/// the link's z axis points at `target`, as closely as the joint limits allow.
pub fn look_at(
    w: &World,
    robot_name: &str,
    target: [f64; 3],
    link: &str,
) -> Result<World, PredicateError> {
    let (_, o, art) = robot(w, robot_name)?;
    let model = art.model();
    let l = model.link(link)?;
    let arm_joints: Vec<usize> = art.arms().iter().flat_map(|x| x.joints.clone()).collect();
    let joints = crate::robot::aiming_joints(model, l, &arm_joints);
    if joints.is_empty() {
        return Err(PredicateError::BadParameter(format!(
            "no joint of `{robot_name}` outside its arms turns `{link}`"
        )));
    }
    let (state, _) = crate::robot::aim(model, art.state(), o.pose(), l, &joints, target)?;
    Ok(w.update_articulation(robot_name, |art| art.with_state(state))?)
}

/// The camera a robot sees through at `link` in `w`, with `intrinsics`.
pub fn link_camera(
    w: &World,
    robot_name: &str,
    link: &str,
    intrinsics: crate::render::Intrinsics,
) -> Result<crate::render::Camera, PredicateError> {
    let (i, _, art) = robot(w, robot_name)?;
    let l = art.model().link(link)?;
    Ok(crate::render::Camera::new(
        w.entity_pose(Entity::Link(i, l)),
        intrinsics,
    )?)
}
