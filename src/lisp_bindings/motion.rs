//! Motions in `spatula/robot`: `base-path` (driving along the floor), `pick-motion` and
//! `place-motion` (an arm's approach, lift, descent and retreat), `path-png`: what projection
//! checks before it lets the robot move.

use steel::rvals::SteelVal;

use super::convert::{
    error, fail, list, make_list, name, pose, pose_value, string, symbol, symbols, Native, SResult,
};
use super::robot::robot_arg;
use super::state::current_state;
use crate::geometry::Pose;
use crate::motion::{self, ArmMotion, MotionParams, Route};
use crate::robot::GraspKind;

fn names_arg(fname: &str, what: &str, v: Option<&SteelVal>) -> SResult<Vec<String>> {
    match v {
        None => Ok(Vec::new()),
        Some(v) => list(fname, what, v)?
            .iter()
            .map(|x| name(fname, what, x))
            .collect(),
    }
}

/// `(base-path world robot goal [carried])`: `(path length (pose ...))` or
/// `(blocked (name ...) message)`.
fn base_path(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, _) = robot_arg(fname, a)?;
    let goal = pose(fname, "the goal pose", &a[2])?;
    // What the robot holds, unless the call says what it carries.
    let carried = match a.get(3) {
        Some(_) => names_arg(fname, "the carried objects", a.get(3))?,
        None => w.attached_to(&r),
    };
    let params = current_state().lock().checks.path();
    let route = motion::base_path(&w, &r, &goal, &carried, &params)
        .map_err(|e| error(format!("{fname}: {e}")))?;
    Ok(match route {
        Route::Found(p) => make_list(vec![
            symbol("path"),
            SteelVal::NumV(p.length),
            make_list(p.waypoints.iter().map(pose_value).collect()),
        ]),
        Route::Blocked { by, message } => make_list(vec![
            symbol("blocked"),
            symbols(&by),
            SteelVal::StringV(message.into()),
        ]),
    })
}

/// The session's arm motion parameters (as a location's checks make them).
fn motion_params() -> MotionParams {
    current_state().lock().checks.motion()
}

fn outcome(m: ArmMotion) -> SteelVal {
    match m {
        ArmMotion::Done { checked, .. } => {
            make_list(vec![symbol("done"), SteelVal::IntV(checked as isize)])
        }
        ArmMotion::Failed {
            stroke,
            hit,
            message,
            ..
        } => make_list(vec![
            symbol("failed"),
            symbol(&stroke),
            symbols(&hit),
            SteelVal::StringV(message.into()),
        ]),
    }
}

/// `(suited-grasps world robot arm object)`: the grasps the arm tries on the object.
fn suited_grasps(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, art) = robot_arg(fname, a)?;
    let arm = name(fname, "the arm", &a[2])?;
    let object = name(fname, "the object", &a[3])?;
    let arm = art
        .arm(&arm)
        .map_err(|e| error(format!("{fname}: {}", e.about(&r))))?;
    let kinds = motion::suited_grasps(&w, arm, &object).map_err(fail(fname))?;
    Ok(symbols(&kinds.iter().map(|k| k.name()).collect::<Vec<_>>()))
}

/// `(pickable? world robot object)`: a free arm takes the object with its motions free.
fn is_pickable(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, _) = robot_arg(fname, a)?;
    let object = name(fname, "the object", &a[2])?;
    w.object(&object).map_err(fail(fname))?;
    Ok(SteelVal::BoolV(
        motion::pickable(&w, &r, &object, &motion_params()).map_err(fail(fname))?,
    ))
}

/// `(opens? world robot container target [arm])`: `arm`, else a free arm, moves the
/// container's joint to `target` from where the robot stands (`opening-motion` done).
fn opens(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, _) = robot_arg(fname, a)?;
    let container = name(fname, "the container", &a[2])?;
    let target = super::convert::finite(fname, "the target (metres or radians)", &a[3])?;
    let arm = match a.get(4) {
        None | Some(SteelVal::BoolV(false)) => None,
        Some(v) => Some(name(fname, "the arm", v)?),
    };
    Ok(SteelVal::BoolV(
        motion::opens(&w, &r, arm.as_deref(), &container, target, &motion_params())
            .map_err(fail(fname))?,
    ))
}

/// `(opening-motion world robot arm container target)`: the joint opening `container` moved
/// to `target` with `arm` holding its handle: `(done world samples)` or `(failed step of
/// (name ...) message)`.
fn opening_motion(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, _) = robot_arg(fname, a)?;
    let arm = name(fname, "the arm", &a[2])?;
    let container = name(fname, "the container", &a[3])?;
    let target = super::convert::finite(fname, "the target (metres or radians)", &a[4])?;
    let m = motion::open_motion(&w, &r, &arm, &container, target, &motion_params())
        .map_err(fail(fname))?;
    Ok(match m {
        motion::Opening::Done { world, checked } => make_list(vec![
            symbol("done"),
            super::world::world_value(world)?,
            SteelVal::IntV(checked as isize),
        ]),
        motion::Opening::Failed {
            step,
            of,
            hit,
            message,
        } => make_list(vec![
            symbol("failed"),
            SteelVal::IntV(step as isize),
            SteelVal::IntV(of as isize),
            symbols(&hit),
            SteelVal::StringV(message.into()),
        ]),
    })
}

fn grasp_arg(fname: &str, v: &SteelVal) -> SResult<GraspKind> {
    let g = name(fname, "the grasp", v)?;
    GraspKind::parse(&g).ok_or_else(|| {
        error(format!(
            "{fname}: unknown grasp '{g}; known: side, top, front, back, left, right"
        ))
    })
}

/// `(pick-motion world robot arm object grasp [load])`: the approach (pre-grasp to grasp),
/// the lift (5 cm up, holding it) and the retreat (back by the pre-grasp distance, holding
/// it) of `arm` taking `object` with `grasp`: `(done samples)` or `(failed stroke (name ...)
/// message)`. `load` (what stands on the object) rides along and may be touched.
fn pick_motion(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, _) = robot_arg(fname, a)?;
    let arm = name(fname, "the arm", &a[2])?;
    let object = name(fname, "the object", &a[3])?;
    let kind = grasp_arg(fname, &a[4])?;
    let load = names_arg(fname, "the load", a.get(5))?;
    let m = motion::pick_motion(&w, &r, &arm, &object, kind, &load, &motion_params())
        .map_err(|e| error(format!("{fname}: {e}")))?;
    Ok(outcome(m))
}

/// `(place-motion world robot arm object pose grasp)`: `arm`, holding `object`, lowers it
/// onto `pose` from 5 cm above (the descent), lets go and pulls back to the pre-grasp (the
/// retreat): `(done samples)` or `(failed stroke (name ...) message)`.
fn place_motion(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, _) = robot_arg(fname, a)?;
    let arm = name(fname, "the arm", &a[2])?;
    let object = name(fname, "the object", &a[3])?;
    let place = pose(fname, "the place", &a[4])?;
    let kind = grasp_arg(fname, &a[5])?;
    let m = motion::place_motion(&w, &r, &arm, &object, &place, kind, &motion_params())
        .map_err(|e| error(format!("{fname}: {e}")))?;
    Ok(outcome(m))
}

/// `(pour-motion world robot arm object target grasp)`: `arm`, holding `object`, brings it
/// down over `target` to pour: `(done samples)` or `(failed stroke (name ...) message)`.
fn pour_motion(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, _) = robot_arg(fname, a)?;
    let arm = name(fname, "the arm", &a[2])?;
    let object = name(fname, "the object", &a[3])?;
    let target = name(fname, "the target", &a[4])?;
    let kind = grasp_arg(fname, &a[5])?;
    let m = motion::pour_motion(&w, &r, &arm, &object, &target, kind, &motion_params())
        .map_err(|e| error(format!("{fname}: {e}")))?;
    Ok(outcome(m))
}

/// `(pour-pose world object target)`: where `object` is held to pour onto `target`.
fn pour_pose(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = super::convert::world(fname, &a[0])?;
    let object = name(fname, "the object", &a[1])?;
    let target = name(fname, "the target", &a[2])?;
    let p = motion::pour_pose(&w, &object, &target).map_err(|e| error(format!("{fname}: {e}")))?;
    Ok(pose_value(&p))
}

/// `(path-png world path file)`: the scene from above with the path's poses joined by a
/// line.
fn path_png(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = super::convert::world(fname, &a[0])?;
    let poses: Vec<Pose> = list(fname, "the path's poses", &a[1])?
        .iter()
        .map(|p| pose(fname, "a pose of the path", p))
        .collect::<SResult<_>>()?;
    let file = string(fname, "the file name", &a[2])?;
    super::convert::writable(fname)?;
    let backend = current_state().lock().checks.visibility.backend;
    crate::pictures::write_path(&w, &poses, std::path::Path::new(&file), backend)
        .map_err(fail(fname))?;
    Ok(SteelVal::StringV(file.into()))
}

/// The motion functions of `spatula/robot`: Scheme name, parameters, the Rust function.
pub(super) const FUNCTIONS: &[Native] = &[
    native!("base-path", "world robot goal [carried]", base_path),
    native!("pickable?", "world robot object", is_pickable),
    native!("suited-grasps", "world robot arm object", suited_grasps),
    native!("opens?", "world robot container target [arm]", opens),
    native!(
        "opening-motion",
        "world robot arm container target",
        opening_motion
    ),
    native!(
        "pick-motion",
        "world robot arm object grasp [load]",
        pick_motion
    ),
    native!(
        "place-motion",
        "world robot arm object pose grasp",
        place_motion
    ),
    native!(
        "pour-motion",
        "world robot arm object target grasp",
        pour_motion
    ),
    native!("pour-pose", "world object target", pour_pose),
    native!("path-png", "world path file", path_png),
];
