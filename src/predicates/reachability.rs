//! `reachable(W, R, O)` and `reachable(W, R, O, S)` (paper III-C): can an arm of robot R
//! take object O with one of the grasps the arm offers (the paper's side and top grasps for
//! a PR2; see `robot::grasp`)? Approximate, as in the paper: IK only, no collisions (see
//! `blocking` for those).

use super::PredicateError;
use crate::geometry::Pose;
use crate::robot::{grasp_poses, solve_ik, Arm, Chain, GraspKind, GraspParams, IkParams, IkResult};
use crate::world::{Articulation, Object, World};

/// Parameters of reaching. Defaults in parentheses.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ReachParams {
    /// The IK solver.
    pub ik: IkParams,
    /// The grasps.
    pub grasp: GraspParams,
    /// Let the joint above each arm's base move too (the PR2's torso) (default false).
    pub include_torso: bool,
}

/// One reaching attempt: an arm, a grasp and what IK found.
#[derive(Clone, Debug, PartialEq)]
pub struct ReachAttempt {
    /// The arm's name.
    pub arm: String,
    /// The grasp (`None` for a plain pose target).
    pub grasp: Option<GraspKind>,
    /// The joints IK moved, base first.
    pub joints: Vec<usize>,
    /// What IK found.
    pub result: IkResult,
}

/// The robot called `name`: its index, object and articulation.
pub fn robot<'w>(
    w: &'w World,
    name: &str,
) -> Result<(usize, &'w Object, &'w Articulation), PredicateError> {
    let i = w.index_of(name).ok_or_else(|| w.unknown(name))?;
    let o = w.object(name)?;
    let a = o.articulation().ok_or_else(|| {
        PredicateError::World(crate::world::WorldError::NotArticulated {
            name: name.to_string(),
            type_name: o.type_name().to_string(),
        })
    })?;
    Ok((i, o, a))
}

/// The chain IK moves for `arm`, and the world pose of its base.
pub fn arm_chain(
    robot: &Object,
    a: &Articulation,
    arm: &Arm,
    include_torso: bool,
) -> Result<(Chain, Pose), PredicateError> {
    let model = a.model();
    let mut chain = arm.chain(model);
    if include_torso {
        chain = chain.with_joint_above(model)?;
    }
    let base = robot.pose().compose(&a.link_poses()[chain.base]);
    Ok((chain, base))
}

/// IK for `arm` of `robot` to put its tool centre point at `target` (world frame).
pub fn reach_pose(
    w: &World,
    robot_name: &str,
    arm: &str,
    target: &Pose,
    params: &ReachParams,
) -> Result<ReachAttempt, PredicateError> {
    let (_, o, a) = robot(w, robot_name)?;
    let arm = a.arm(arm).map_err(|e| e.about(robot_name))?.clone();
    attempt(o, a, &arm, None, target, params, params.ik.seed)
}

fn attempt(
    o: &Object,
    a: &Articulation,
    arm: &Arm,
    grasp: Option<GraspKind>,
    target: &Pose,
    params: &ReachParams,
    seed: u64,
) -> Result<ReachAttempt, PredicateError> {
    let model = a.model();
    let (chain, base) = arm_chain(o, a, arm, params.include_torso)?;
    let start: Vec<f64> = chain.joints.iter().map(|&k| a.state()[k]).collect();
    // IK moves the tool link; the target is the tool centre point's.
    let target = &arm.tool_target(target);
    // Out of reach whatever the joints: no need to iterate.
    if base.distance(target) > chain.max_reach(model) + params.ik.position_tolerance {
        let tip = chain.tip_pose(model, &base, &start, a.state());
        return Ok(ReachAttempt {
            arm: arm.name.clone(),
            grasp,
            joints: chain.joints.clone(),
            result: IkResult {
                q: start,
                position_error: tip.distance(target),
                orientation_error: tip.angle_to(target),
                success: false,
                attempt: 0,
                iterations: 0,
            },
        });
    }
    let ik = IkParams { seed, ..params.ik };
    let result = solve_ik(model, &chain, &base, target, a.state(), &start, &ik)?;
    Ok(ReachAttempt {
        arm: arm.name.clone(),
        grasp,
        joints: chain.joints.clone(),
        result,
    })
}

/// The grasps `arm` of `robot` offers for `object`, in order: each kind with the tool centre
/// point's grasp and pre-grasp poses.
pub fn grasps_of(
    w: &World,
    robot_name: &str,
    object: &str,
    arm: &Arm,
    params: &GraspParams,
) -> Result<Vec<(GraspKind, Pose, Pose)>, PredicateError> {
    params.validate().map_err(PredicateError::BadParameter)?;
    let (_, o, _) = robot(w, robot_name)?;
    let target = w.resolve(object)?;
    let bounds = w.entity_aabb(target);
    let turned = w.entity_pose(target).isometry().rotation;
    Ok(arm
        .grasps
        .iter()
        .map(|&g| {
            let (grasp, pre) = grasp_poses(
                g,
                bounds,
                o.pose().xyz(),
                &turned,
                (arm.approach, arm.up),
                params,
            );
            (g, grasp, pre)
        })
        .collect())
}

/// Every attempt to reach `object` with each arm (or just `arm`) and each grasp, in order
/// (arms by name, side before top). With `stop_at_first`, stops after the first success.
/// What the robot holds in an arm ([`World::attach_in_arm`]) only that arm reaches: where
/// it goes, the hand holding it must get there. Anything else only the free arms reach (a
/// hand holding something cannot take another thing): none when every arm is busy.
pub fn reach_attempts(
    w: &World,
    robot_name: &str,
    object: &str,
    arm: Option<&str>,
    params: &ReachParams,
    stop_at_first: bool,
) -> Result<Vec<ReachAttempt>, PredicateError> {
    let (_, o, a) = robot(w, robot_name)?;
    if a.arms().is_empty() {
        return Err(PredicateError::BadParameter(format!(
            "robot `{robot_name}` has no arms; configure one with set-robot-arm"
        )));
    }
    let arms: Vec<&Arm> = match arm.or_else(|| holding_arm(w, robot_name, object)) {
        Some(name) => vec![a.arm(name).map_err(|e| e.about(robot_name))?],
        None => free_arms(w, robot_name, a),
    };
    let mut out = Vec::new();
    for &arm in &arms {
        for (g, grasp, pre) in &grasps_of(w, robot_name, object, arm, &params.grasp)? {
            let mut at = attempt(o, a, arm, Some(*g), grasp, params, params.ik.seed)?;
            if at.result.success && params.grasp.check_pre_grasp {
                let p = attempt(o, a, arm, Some(*g), pre, params, params.ik.seed)?;
                at.result.success = p.result.success;
            }
            let success = at.result.success;
            out.push(at);
            if success && stop_at_first {
                return Ok(out);
            }
        }
    }
    Ok(out)
}

/// The arms of `robot` (its articulation `a`) holding nothing.
pub fn free_arms<'a>(w: &World, robot: &str, a: &'a Articulation) -> Vec<&'a Arm> {
    a.arms()
        .iter()
        .filter(|arm| w.held_in(robot, &arm.name).is_none())
        .collect()
}

/// The arm of `robot` that holds `object`, when it holds it in one.
pub fn holding_arm<'w>(w: &'w World, robot: &str, object: &str) -> Option<&'w str> {
    if w.holder(object) == Some(robot) {
        w.holding_arm(object)
    } else {
        None
    }
}

/// Can any arm of `robot` (or `arm`) take `object` with one of the grasps it offers? What
/// the robot holds in an arm, only that arm; anything else, only the arms holding nothing.
pub fn reachable(
    w: &World,
    robot_name: &str,
    object: &str,
    arm: Option<&str>,
    params: &ReachParams,
) -> Result<bool, PredicateError> {
    Ok(reach_attempts(w, robot_name, object, arm, params, true)?
        .iter()
        .any(|a| a.result.success))
}

/// The arms that can take `object`, by name.
pub fn reachable_arms(
    w: &World,
    robot_name: &str,
    object: &str,
    params: &ReachParams,
) -> Result<Vec<String>, PredicateError> {
    let (_, _, a) = robot(w, robot_name)?;
    let mut out = Vec::new();
    for arm in a.arms() {
        if reachable(w, robot_name, object, Some(&arm.name), params)? {
            out.push(arm.name.clone());
        }
    }
    Ok(out)
}
