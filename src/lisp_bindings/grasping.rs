//! Hands in `spatula/robot`: `grasp-of` (how an arm takes an object), `set-gripper`,
//! `tool-pose`, `park`: what the plans need to move a robot's arm and hand in projection.

use steel::rvals::SteelVal;
use steel::steel_vm::builtin::BuiltInModule;

use super::convert::{error, fail, fail_robot, make_list, name, pose_value, symbol, SResult};
use super::robot::robot_arg;
use super::state::current_state;
use super::world::world_value;
use crate::predicates;

fn pair(k: &str, v: f64) -> SteelVal {
    super::convert::cons(symbol(k), SteelVal::NumV(v))
}

/// `(grasp-of world robot object [arm])`: the first arm (or `arm`) and grasp that reach the
/// object, as `(arm grasp tcp-pose ((joint . value) ...))`, or `#f`.
fn grasp_of(a: &[SteelVal]) -> SResult<SteelVal> {
    const F: &str = "grasp-of";
    let (w, r, art) = robot_arg(F, a)?;
    let o = name(F, "the object", &a[2])?;
    let arm = a.get(3).map(|v| name(F, "the arm", v)).transpose()?;
    let params = current_state().lock().checks.reach;
    let attempts =
        predicates::reach_attempts(&w, &r, &o, arm.as_deref(), &params, true).map_err(fail(F))?;
    let Some(hit) = attempts.iter().find(|x| x.result.success) else {
        return Ok(SteelVal::BoolV(false));
    };
    let arm = art.arm(&hit.arm).map_err(fail_robot(F, &r))?;
    let kind = hit.grasp.expect("object grasps have a kind");
    let grasps = predicates::grasps_of(&w, &r, &o, arm, &params.grasp).map_err(fail(F))?;
    let (_, tcp, _) = grasps
        .iter()
        .find(|g| g.0 == kind)
        .expect("the grasp reached is one the arm offers");
    let m = art.model();
    Ok(make_list(vec![
        symbol(&hit.arm),
        symbol(kind.name()),
        pose_value(tcp),
        make_list(
            hit.joints
                .iter()
                .zip(&hit.result.q)
                .map(|(&k, &v)| pair(&m.joints()[k].name, v))
                .collect(),
        ),
    ]))
}

/// `(set-gripper world robot arm 'open|'closed)`.
fn set_gripper(a: &[SteelVal]) -> SResult<SteelVal> {
    const F: &str = "set-gripper";
    let (w, r, art) = robot_arg(F, a)?;
    let arm = art
        .arm(&name(F, "the arm", &a[2])?)
        .map_err(fail_robot(F, &r))?
        .clone();
    let open = match name(F, "'open or 'closed", &a[3])?.as_str() {
        "open" => true,
        "closed" => false,
        other => {
            return Err(error(format!(
                "{F}: the gripper is 'open or 'closed, got '{other}"
            )))
        }
    };
    if arm.gripper.is_empty() {
        return Err(error(format!(
            "{F}: arm `{}` of `{r}` has no gripper joints; its description names none (gripper (joint open closed))",
            arm.name
        )));
    }
    let mut state = art.state().to_vec();
    for (k, v) in arm.gripper_values(open) {
        state[k] = v;
    }
    world_value(
        w.update_articulation(&r, |x| x.with_state(state.clone()))
            .map_err(fail(F))?,
    )
}

/// `(tool-pose world robot arm)`: the world pose of the arm's tool centre point.
fn tool_pose(a: &[SteelVal]) -> SResult<SteelVal> {
    const F: &str = "tool-pose";
    let (w, r, art) = robot_arg(F, a)?;
    let arm = art
        .arm(&name(F, "the arm", &a[2])?)
        .map_err(fail_robot(F, &r))?;
    let o = w.object(&r).map_err(fail(F))?;
    Ok(pose_value(
        &o.pose()
            .compose(&art.link_poses()[arm.tool])
            .compose(&arm.tcp),
    ))
}

/// `(park world robot)`: the robot with its description's park joint state.
fn park(a: &[SteelVal]) -> SResult<SteelVal> {
    const F: &str = "park";
    let (w, r, _) = robot_arg(F, a)?;
    world_value(w.update_articulation(&r, |x| x.parked()).map_err(fail(F))?)
}

/// Registers the hand functions in `spatula/robot`.
pub fn register(module: &mut BuiltInModule) {
    let mut m = module;
    scheme_fn!(m, "grasp-of", "world robot object [arm]", |a| grasp_of(a));
    scheme_fn!(m, "set-gripper", "world robot arm state", |a| set_gripper(
        a
    ));
    scheme_fn!(m, "tool-pose", "world robot arm", |a| tool_pose(a));
    scheme_fn!(m, "park", "world robot", |a| park(a));
}
