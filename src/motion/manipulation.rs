//! The arm motions of picking and placing, as strokes for [`arm_motion`]: a pick's
//! approach (pre-grasp to grasp), lift ([`LIFT`] up, holding the object) and retreat (back by
//! the pre-grasp distance, still holding it); a place's descent ([`LIFT`] down onto the place,
//! holding it) and retreat (from the grasp to the pre-grasp, let go); a pour's approach
//! ([`LIFT`] down to where the object is held over the target).
//!
//! What each stroke may touch: the fingers closing on an object, setting it down or letting
//! go of it may touch what it stands on and what that stands on (a flat spatula on the
//! counter, a pancake on a plate on the table: the fingers reach below the object's top);
//! the retreat after a pick touches only the object's load, which rides along (given to a
//! pick; attached to the object for a place).

use super::arm::{arm_motion, ArmMotion, MotionParams, Stroke};
use crate::geometry::Pose;
use crate::predicates::{self, PredicateError};
use crate::robot::GraspKind;
use crate::world::World;

/// How high a pick lifts what it took, and how far above its place a descent starts, metres.
pub const LIFT: f64 = 0.05;

/// The motions of `arm` taking `object` with a `kind` grasp; `load` (what stands on the
/// object) rides along and may be touched. Errors for unknown names or an arm the robot
/// lacks.
pub fn pick_motion(
    w: &World,
    robot: &str,
    arm: &str,
    object: &str,
    kind: GraspKind,
    load: &[String],
    params: &MotionParams,
) -> Result<ArmMotion, PredicateError> {
    w.object(object)?;
    let (at, pre) = grasp_poses(w, robot, arm, object, kind, params)?;
    let up = raised(&at, LIFT);
    let back = shifted(&up, &at, &pre);
    let mut leaving = below(w, object, params)?;
    leaving.extend(load.iter().cloned());
    let mut first = leaving.clone();
    first.push(object.to_string());
    let held = Some((object.to_string(), at));
    let strokes = [
        stroke("approach", pre, at, None, first),
        stroke("lift", at, up, held.clone(), leaving),
        stroke("retreat", up, back, held, load.to_vec()),
    ];
    arm_motion(w, robot, arm, &strokes, params)
}

/// Whether a free arm of `robot` can take `object` where it stands: one of the grasps that
/// suit it (its class's `grasps` the arm offers, else the arm's own) whose pick motions
/// ([`pick_motion`]: approach, lift, retreat) are free. What a robot reaching into a drawer
/// or a fridge needs besides `reachable`.
pub fn pickable(
    w: &World,
    robot: &str,
    object: &str,
    params: &MotionParams,
) -> Result<bool, PredicateError> {
    let (_, _, a) = predicates::robot(w, robot)?;
    for arm in predicates::free_arms(w, robot, a) {
        for kind in suited_grasps(w, arm, object)? {
            let m = pick_motion(w, robot, &arm.name, object, kind, &[], params)?;
            if matches!(m, ArmMotion::Done { .. }) {
                return Ok(true);
            }
        }
    }
    Ok(false)
}

/// The grasps `arm` tries on `object`: those its class suits (`grasps` of the nearest
/// class that says) that the arm offers, in the class's order; the arm's own when its class
/// names none of them.
pub fn suited_grasps(
    w: &World,
    arm: &crate::robot::Arm,
    object: &str,
) -> Result<Vec<GraspKind>, PredicateError> {
    let classes = w.catalog().classes();
    let suited: Vec<GraspKind> = w
        .classes_of(object)?
        .iter()
        .find_map(|c| classes.property(c, "grasps"))
        .map(|v| {
            v.iter()
                .filter_map(|d| d.symbol().and_then(GraspKind::parse))
                .filter(|g| arm.grasps.contains(g))
                .collect()
        })
        .unwrap_or_default();
    Ok(if suited.is_empty() {
        arm.grasps.clone()
    } else {
        suited
    })
}

/// The motions of `arm`, holding `object` with a `kind` grasp, putting it down at `place`.
pub fn place_motion(
    w: &World,
    robot: &str,
    arm: &str,
    object: &str,
    place: &Pose,
    kind: GraspKind,
    params: &MotionParams,
) -> Result<ArmMotion, PredicateError> {
    // What stands on the object (attached to it) comes down with it.
    let there = w.move_object(object, *place)?;
    let (at, pre) = grasp_poses(&there, robot, arm, object, kind, params)?;
    let above = raised(&at, LIFT);
    let mut landing = below(&there, object, params)?;
    landing.extend(there.attached_to(object));
    let mut leaving = landing.clone();
    leaving.push(object.to_string());
    let strokes = [
        stroke(
            "descent",
            above,
            at,
            Some((object.to_string(), at)),
            landing,
        ),
        stroke("retreat", at, pre, None, leaving),
    ];
    arm_motion(&there, robot, arm, &strokes, params)
}

/// How far above the target's top a poured-from object's bottom is held, metres.
pub const POUR_CLEARANCE: f64 = 0.05;

/// Where `object` is held to pour onto `target`: upright as it is, centred over the
/// target's bounds, its bottom [`POUR_CLEARANCE`] above their top.
pub fn pour_pose(w: &World, object: &str, target: &str) -> Result<Pose, PredicateError> {
    let o = w.object(object)?;
    let (lo, _) = o.aabb();
    let (tlo, thi) = w.resolve(target).map(|e| w.entity_aabb(e))?;
    let [_, _, z] = o.pose().xyz();
    let x = (tlo[0] + thi[0]) / 2.0;
    let y = (tlo[1] + thi[1]) / 2.0;
    Ok(o.pose()
        .with_xyz(x, y, thi[2] + POUR_CLEARANCE + (z - lo[2])))
}

/// The motion of `arm`, holding `object` with a `kind` grasp, bringing it down over
/// `target` to pour: from [`LIFT`] above the pour pose ([`pour_pose`]) to it, holding it.
/// What the object and the arm may not touch: anything but what the robot carries.
pub fn pour_motion(
    w: &World,
    robot: &str,
    arm: &str,
    object: &str,
    target: &str,
    kind: GraspKind,
    params: &MotionParams,
) -> Result<ArmMotion, PredicateError> {
    let there = w.move_object(object, pour_pose(w, object, target)?)?;
    let (at, _) = grasp_poses(&there, robot, arm, object, kind, params)?;
    let above = raised(&at, LIFT);
    let strokes = [stroke(
        "approach",
        above,
        at,
        Some((object.to_string(), at)),
        Vec::new(),
    )];
    arm_motion(&there, robot, arm, &strokes, params)
}

/// The grasp and pre-grasp tool poses of `kind` by `arm` for `object` in `w`.
fn grasp_poses(
    w: &World,
    robot: &str,
    arm: &str,
    object: &str,
    kind: GraspKind,
    params: &MotionParams,
) -> Result<(Pose, Pose), PredicateError> {
    let (_, _, art) = predicates::robot(w, robot)?;
    let mut arm_def = art.arm(arm).map_err(|e| e.about(robot))?.clone();
    arm_def.grasps = vec![kind];
    let g = predicates::grasps_of(w, robot, object, &arm_def, &params.reach.grasp)?;
    let (_, at, pre) = g.into_iter().next().expect("one grasp asked for");
    Ok((at, pre))
}

/// What `object` stands on, and what those stand on.
fn below(w: &World, object: &str, params: &MotionParams) -> Result<Vec<String>, PredicateError> {
    let mut out = predicates::supports(w, object, &params.contact)?;
    for s in out.clone() {
        // Links (a counter top of a URDF kitchen) are not objects with supports of their own.
        if w.contains(&s) {
            for t in predicates::supports(w, &s, &params.contact)? {
                if !out.contains(&t) {
                    out.push(t);
                }
            }
        }
    }
    // The links of a model just under it (within the 2 cm fingers reach below a flat
    // object): a kitchen's island under the slab of its top.
    let scene = crate::physics::CollisionScene::of(w);
    let i = w.index_of(object).ok_or_else(|| w.unknown(object))?;
    let own: Vec<usize> = scene.object_parts(i).collect();
    for q in predicates::parts_below(&scene, &own) {
        if let e @ crate::world::Entity::Link(..) = scene.part_entity(q) {
            let n = w.entity_name(e);
            if !out.contains(&n) {
                out.push(n);
            }
        }
    }
    Ok(out)
}

fn stroke(
    name: &str,
    from: Pose,
    to: Pose,
    holding: Option<(String, Pose)>,
    may_touch: Vec<String>,
) -> Stroke {
    Stroke {
        name: name.to_string(),
        from,
        to,
        holding,
        may_touch,
    }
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
