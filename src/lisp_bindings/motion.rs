//! Motions in `spatula/robot`: `base-path` (driving along the floor), `pick-motion` and
//! `place-motion` (an arm's approach, lift, descent and retreat), `path-png`: what projection
//! checks before it lets the robot move.

use steel::rvals::SteelVal;

use super::convert::{
    error, fail, fail_robot, list, make_list, name, pose, pose_value, string, symbol, symbols,
    Native, SResult,
};
use super::robot::robot_arg;
use super::state::current_state;
use crate::geometry::Pose;
use crate::motion::{self, ArmMotion, MotionParams, PathParams, Route, Stroke};
use crate::predicates::{self, ReachParams};
use crate::robot::GraspKind;
use crate::world::World;

/// How high a pick lifts what it took before retreating, metres.
const LIFT: f64 = 0.05;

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
    let carried = names_arg(fname, "the carried objects", a.get(3))?;
    let contact = current_state().lock().checks.physics.contact;
    let params = PathParams {
        contact,
        ..PathParams::default()
    };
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

fn motion_params() -> MotionParams {
    let (reach, contact) = {
        let state = current_state();
        let s = state.lock();
        (s.checks.reach, s.checks.physics.contact)
    };
    MotionParams {
        // A lift may need the torso (the PR2 raises it to lift a tall bottle).
        reach: ReachParams {
            include_torso: true,
            ..reach
        },
        contact,
        ..MotionParams::default()
    }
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

/// The grasp and pre-grasp tool poses of `kind` by `arm` for `object` in `w`.
fn grasp_poses(
    fname: &str,
    w: &World,
    robot: &str,
    arm: &str,
    object: &str,
    kind: GraspKind,
) -> SResult<(Pose, Pose)> {
    let (_, _, art) = predicates::robot(w, robot).map_err(fail(fname))?;
    let mut arm_def = art.arm(arm).map_err(fail_robot(fname, robot))?.clone();
    arm_def.grasps = vec![kind];
    let grasp = current_state().lock().checks.reach.grasp;
    let g = predicates::grasps_of(w, robot, object, &arm_def, &grasp).map_err(fail(fname))?;
    let (_, at, pre) = g.into_iter().next().expect("one grasp asked for");
    Ok((at, pre))
}

fn grasp_arg(fname: &str, v: &SteelVal) -> SResult<GraspKind> {
    let g = name(fname, "the grasp", v)?;
    GraspKind::parse(&g).ok_or_else(|| {
        error(format!(
            "{fname}: unknown grasp '{g}; known: side, top, front, back, left, right"
        ))
    })
}

/// What `object` stands on in `w` (it may touch those while it leaves or lands).
fn supports(fname: &str, w: &World, object: &str) -> SResult<Vec<String>> {
    let contact = current_state().lock().checks.physics.contact;
    predicates::supports(w, object, &contact).map_err(fail(fname))
}

fn raised(p: &Pose, dz: f64) -> Pose {
    let [x, y, z] = p.xyz();
    p.with_xyz(x, y, z + dz)
}

/// `p` moved by the horizontal offset from `a` to `b`.
fn shifted(p: &Pose, a: &Pose, b: &Pose) -> Pose {
    let ([x, y, z], [ax, ay, _], [bx, by, _]) = (p.xyz(), a.xyz(), b.xyz());
    p.with_xyz(x + bx - ax, y + by - ay, z)
}

/// `(pick-motion world robot arm object grasp [load])`: the approach (pre-grasp to grasp),
/// the lift (10 cm up, holding it) and the retreat (back by the pre-grasp distance, holding
/// it) of `arm` taking `object` with `grasp`: `(done samples)` or `(failed stroke (name ...)
/// message)`. `load` (what stands on the object) rides along and may be touched.
fn pick_motion(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, _) = robot_arg(fname, a)?;
    let arm = name(fname, "the arm", &a[2])?;
    let object = name(fname, "the object", &a[3])?;
    let kind = grasp_arg(fname, &a[4])?;
    let load = names_arg(fname, "the load", a.get(5))?;
    w.object(&object).map_err(fail(fname))?;
    let (at, pre) = grasp_poses(fname, &w, &r, &arm, &object, kind)?;
    let up = raised(&at, LIFT);
    let back = shifted(&up, &at, &pre);
    // The fingers may close on the object against what it lies on (a flat spatula on the
    // counter); nothing else may be touched.
    let mut leaving = supports(fname, &w, &object)?;
    leaving.extend(load.iter().cloned());
    let mut first = leaving.clone();
    first.push(object.clone());
    let strokes = [
        stroke("approach", &pre, &at, None, first),
        stroke("lift", &at, &up, Some((&object, &at)), leaving),
        stroke("retreat", &up, &back, Some((&object, &at)), load),
    ];
    let m = motion::arm_motion(&w, &r, &arm, &strokes, &motion_params())
        .map_err(|e| error(format!("{fname}: {e}")))?;
    Ok(outcome(m))
}

/// `(place-motion world robot arm object pose grasp)`: `arm`, holding `object`, lowers it
/// onto `pose` from 10 cm above (the descent), lets go and pulls back to the pre-grasp (the
/// retreat): `(done samples)` or `(failed stroke (name ...) message)`.
fn place_motion(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, _) = robot_arg(fname, a)?;
    let arm = name(fname, "the arm", &a[2])?;
    let object = name(fname, "the object", &a[3])?;
    let place = pose(fname, "the place", &a[4])?;
    let kind = grasp_arg(fname, &a[5])?;
    let there = w.move_object(&object, place).map_err(fail(fname))?;
    let (at, pre) = grasp_poses(fname, &there, &r, &arm, &object, kind)?;
    let above = raised(&at, LIFT);
    let landing = supports(fname, &there, &object)?;
    let strokes = [
        stroke("descent", &above, &at, Some((&object, &at)), landing),
        stroke("retreat", &at, &pre, None, vec![object.clone()]),
    ];
    let m = motion::arm_motion(&there, &r, &arm, &strokes, &motion_params())
        .map_err(|e| error(format!("{fname}: {e}")))?;
    Ok(outcome(m))
}

fn stroke(
    name: &str,
    from: &Pose,
    to: &Pose,
    holding: Option<(&String, &Pose)>,
    may_touch: Vec<String>,
) -> Stroke {
    Stroke {
        name: name.to_string(),
        from: *from,
        to: *to,
        holding: holding.map(|(o, at)| (o.clone(), *at)),
        may_touch,
    }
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
    let backend = current_state().lock().checks.visibility.backend;
    crate::pictures::write_path(&w, &poses, std::path::Path::new(&file), backend)
        .map_err(fail(fname))?;
    Ok(SteelVal::StringV(file.into()))
}

/// The motion functions of `spatula/robot`: Scheme name, parameters, the Rust function.
pub(super) const FUNCTIONS: &[Native] = &[
    native!("base-path", "world robot goal [carried]", base_path),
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
    native!("path-png", "world path file", path_png),
];
