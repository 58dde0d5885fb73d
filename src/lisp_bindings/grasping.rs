//! Hands in `spatula/robot`: `grasp-of` (how an arm takes an object), `set-gripper`,
//! `tool-pose`, `park`: what the plans need to move a robot's arm and hand in projection.

use steel::rvals::SteelVal;

use super::convert::{
    error, fail, fail_robot, make_list, name, pose_value, symbol, Native, SResult,
};
use super::robot::robot_arg;
use super::state::current_state;
use super::world::world_value;
use crate::predicates;
use crate::robot::GraspKind;

fn pair(k: &str, v: f64) -> SteelVal {
    super::convert::cons(symbol(k), SteelVal::NumV(v))
}

/// `(grasp-of world robot object [arm] [grasp])`: the first arm (or `arm`; `#f` for any) and
/// grasp that reach the object, as `(arm grasp tcp-pose ((joint . value) ...))`, or `#f`.
/// With `grasp` (`side`, `top`, `front`, `back`, `left`, `right`; `#f` for the arm's own)
/// only that grasp is tried, whether or not the arm's description lists it among its usual
/// ones.
fn grasp_of(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, art) = robot_arg(fname, a)?;
    let o = name(fname, "the object", &a[2])?;
    let arm = match a.get(3) {
        None | Some(SteelVal::BoolV(false)) => None,
        Some(v) => Some(name(fname, "the arm", v)?),
    };
    let grasp = match a.get(4) {
        None | Some(SteelVal::BoolV(false)) => None,
        Some(v) => Some(grasp_kind(fname, v)?),
    };
    // A grasp asked for: the arms offer just that one, for this call.
    let (w, art) = match grasp {
        None => (w, art),
        Some(kind) => {
            let mut only = art.as_ref().clone();
            for x in art.arms() {
                if arm.as_deref().is_none_or(|n| n == x.name) {
                    let mut x = x.clone();
                    x.grasps = vec![kind];
                    only = only.with_arm(x);
                }
            }
            let w = w
                .update_articulation(&r, |_| Ok(only.clone()))
                .map_err(fail(fname))?;
            (w, std::sync::Arc::new(only))
        }
    };
    let params = current_state().lock().checks.reach;
    let attempts = predicates::reach_attempts(&w, &r, &o, arm.as_deref(), &params, true)
        .map_err(fail(fname))?;
    let Some(hit) = attempts.iter().find(|x| x.result.success) else {
        return Ok(SteelVal::BoolV(false));
    };
    let arm = art.arm(&hit.arm).map_err(fail_robot(fname, &r))?;
    let kind = hit.grasp.expect("object grasps have a kind");
    let grasps = predicates::grasps_of(&w, &r, &o, arm, &params.grasp).map_err(fail(fname))?;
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

/// A grasp's name: `side`, `top`, `front`, `back`, `left` or `right`.
fn grasp_kind(fname: &str, v: &SteelVal) -> SResult<GraspKind> {
    let g = name(fname, "the grasp", v)?;
    GraspKind::parse(&g).ok_or_else(|| {
        let known: Vec<&str> = GraspKind::ALL.iter().map(|k| k.name()).collect();
        error(format!(
            "{fname}: unknown grasp '{g}; known: {}",
            known.join(", ")
        ))
    })
}

/// `(set-gripper world robot arm 'open|'closed)`.
fn set_gripper(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, art) = robot_arg(fname, a)?;
    let arm = art
        .arm(&name(fname, "the arm", &a[2])?)
        .map_err(fail_robot(fname, &r))?
        .clone();
    let open = match name(fname, "'open or 'closed", &a[3])?.as_str() {
        "open" => true,
        "closed" => false,
        other => {
            return Err(error(format!(
                "{fname}: the gripper is 'open or 'closed, got '{other}"
            )))
        }
    };
    if arm.gripper.is_empty() {
        return Err(error(format!(
            "{fname}: arm `{}` of `{r}` has no gripper joints; its description names none (gripper (joint open closed))",
            arm.name
        )));
    }
    let mut state = art.state().to_vec();
    for (k, v) in arm.gripper_values(open) {
        state[k] = v;
    }
    world_value(
        w.update_articulation(&r, |x| x.with_state(state.clone()))
            .map_err(fail(fname))?,
    )
}

/// `(tool-pose world robot arm)`: the world pose of the arm's tool centre point.
fn tool_pose(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, art) = robot_arg(fname, a)?;
    let arm = art
        .arm(&name(fname, "the arm", &a[2])?)
        .map_err(fail_robot(fname, &r))?;
    let o = w.object(&r).map_err(fail(fname))?;
    Ok(pose_value(
        &o.pose()
            .compose(&art.link_poses()[arm.tool])
            .compose(&arm.tcp),
    ))
}

/// `(park world robot)`: the robot with its description's park joint state.
fn park(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, _) = robot_arg(fname, a)?;
    world_value(
        w.update_articulation(&r, |x| x.parked())
            .map_err(fail(fname))?,
    )
}

/// The grasping functions of `spatula/robot`: Scheme name, parameters, the Rust function.
pub(super) const FUNCTIONS: &[Native] = &[
    native!("grasp-of", "world robot object [arm] [grasp]", grasp_of),
    native!("set-gripper", "world robot arm state", set_gripper),
    native!("tool-pose", "world robot arm", tool_pose),
    native!("park", "world robot", park),
];
