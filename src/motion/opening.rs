//! Opening and closing a container (a drawer, a door): the robot's hand holds the handle
//! (the container's handle link, else the middle of the front of what opens) while the
//! joint moves from where it is to its target, sampled so the handle travels at most the
//! motion step between samples.
//!
//! At each sample the hand's pose is the grasp carried rigidly with the handle; the arm is
//! solved by IK from the previous sample (no joint may jump more than the motion's
//! `max_joint_step`) and its links must touch nothing but the handle; what moves (the
//! drawer or door, its handle, what stands in it, riding with it as in
//! [`crate::predicates::set_joints`]) must touch nothing but the container's own model
//! and the arm that pulls it: a box in front of a drawer, a door swinging into the robot's
//! base stop it, at the sample they are met.

use nalgebra::Vector3;

use super::arm::MotionParams;
use super::sweep::{names, Placed, Sweep};
use crate::containers::{self, Container};
use crate::geometry::Pose;
use crate::predicates::{self, arm_chain, PredicateError};
use crate::robot::{hand_rotation, solve_ik, JointKind};
use crate::world::{Entity, World};

/// A joint this close to its target is there, metres or radians.
pub const AT_TARGET: f64 = 1e-6;

/// How many times a sample's step may be halved where the arm cannot follow the handle.
const MAX_HALVINGS: usize = 4;

/// Why the arm cannot hold the handle at a sample.
enum Why {
    /// IK misses the hand's pose there by this much, metres.
    Miss(Pose, f64),
    /// Holding it there would turn a joint by this much at once.
    Jump(f64),
}
use Why::{Jump, Miss};

/// What [`open_motion`] found.
#[derive(Clone, Debug)]
pub enum Opening {
    /// Every sample reached and free: the world with the joint at its target, what stood
    /// in the container moved with it and the arm where the motion ended.
    Done {
        /// That world.
        world: World,
        /// Samples checked.
        checked: usize,
    },
    /// The motion stopped.
    Failed {
        /// The sample (1-based: the first holds the handle where it is) where it stopped, and
        /// how many there are.
        step: usize,
        /// ...
        of: usize,
        /// What would be hit there (empty when the arm cannot follow).
        hit: Vec<String>,
        /// Why, in a sentence.
        message: String,
    },
}

/// Moves the joint that opens `container` to `target` (metres or radians) with `arm` of
/// `robot` holding its handle. Errors (changing nothing) for unknown names, a link that is
/// no container or does not open, an arm the robot lacks, and a target outside the joint's
/// limits; a motion that cannot be made is [`Opening::Failed`].
pub fn open_motion(
    w: &World,
    robot: &str,
    arm: &str,
    container: &str,
    target: f64,
    params: &MotionParams,
) -> Result<Opening, PredicateError> {
    let c = containers::container(w, container)?;
    let (joint, opener) = match (&c.joint, &c.opener) {
        (Some(j), Some(o)) => (j.clone(), o.clone()),
        _ => {
            return Err(PredicateError::NotContainer(format!(
                "`{container}` does not open: no joint of its model moves it or a door of it"
            )))
        }
    };
    let Entity::Link(ei, _) = w.resolve(&c.name)? else {
        unreachable!("a container is a link");
    };
    let env = w
        .objects()
        .nth(ei)
        .expect("object index")
        .name()
        .to_string();
    let env_model = w
        .objects()
        .nth(ei)
        .expect("index")
        .articulation()
        .expect("a link's model")
        .model()
        .clone();
    let k = env_model.joint(&joint)?;
    env_model
        .check_value(k, target)
        .map_err(|e| e.about(&env))?;
    let current = w
        .objects()
        .nth(ei)
        .expect("index")
        .articulation()
        .expect("model")
        .state()[k];
    let grip_link = c.handle.clone().unwrap_or_else(|| opener.clone());
    let grip = w.resolve(&grip_link)?;
    let at = |v: f64| -> Result<(World, Pose), PredicateError> {
        let moved = predicates::set_joints(w, &env, &[(joint.as_str(), v)], &params.contact)?;
        let pose = moved.entity_pose(grip);
        Ok((moved, pose))
    };
    let (_, grip0) = at(current)?;
    let point = grip_point(w, &c, grip);
    let local = grip0.isometry().inverse_transform_point(&point.into());
    // The hand comes against the pull of opening from closed, and keeps that hold on the
    // handle wherever the joint is.
    let (closed, open) = c.travel.unwrap_or((current, target));
    let (_, grip_c) = at(closed)?;
    let ahead = closed + (open - closed).signum() * 1e-3;
    let (_, grip1) = at(ahead)?;
    let (p0, p1) = (grip_c.isometry() * local, grip1.isometry() * local);
    let pull = Vector3::new(p1.x - p0.x, p1.y - p0.y, 0.0);
    let approach_c = if pull.norm() > 1e-9 {
        -pull.normalize()
    } else {
        Vector3::x()
    };
    // The same direction with the joint where it is now.
    let turn = grip0.isometry().rotation * grip_c.isometry().rotation.inverse();
    let approach = turn * approach_c;
    let approach = Vector3::new(approach.x, approach.y, 0.0).normalize();
    let (lo, hi) = w.entity_aabb(grip);
    let horizontal_bar = (hi[0] - lo[0]).max(hi[1] - lo[1]) > hi[2] - lo[2];
    let up = if horizontal_bar {
        // Fingers closing across a horizontal bar: the hand's up axis along it.
        Vector3::z().cross(&approach).normalize()
    } else {
        Vector3::z()
    };
    let (ri, ro, ra) = predicates::robot(w, robot)?;
    let arm_def = ra.arm(arm).map_err(|e| e.about(robot))?.clone();
    let rotation = hand_rotation(approach, up, (arm_def.approach, arm_def.up));
    let tcp0 = Pose::from_isometry(nalgebra::Isometry3::from_parts(
        nalgebra::Translation3::new(point[0], point[1], point[2]),
        rotation,
    ));
    let n = samples(&at, current, target, &point, &grip0, params.step)?;
    let rmodel = ra.model();
    let (chain, base) = arm_chain(ro, ra, &arm_def, params.reach.include_torso)
        .or_else(|_| arm_chain(ro, ra, &arm_def, false))?;
    let first = rmodel.joints()[chain.joints[0]].child;
    let links: Vec<usize> = (0..rmodel.links().len())
        .filter(|&l| rmodel.is_below(l, first))
        .collect();
    let mut q: Vec<f64> = chain.joints.iter().map(|&j| ra.state()[j]).collect();
    let mut state = ra.state().to_vec();
    let state0 = state.clone();
    let carried = w.attached_to(robot);
    let Entity::Link(_, opener_link) = w.resolve(&opener)? else {
        unreachable!("what opens a container is a link");
    };
    let moving: Vec<usize> = (0..env_model.links().len())
        .filter(|&l| env_model.is_below(l, opener_link))
        .collect();
    // What rides in it: what the move to the target carries along.
    let (end, _) = at(target)?;
    let riders: Vec<usize> = end
        .objects()
        .enumerate()
        .filter(|(j, o)| {
            o.articulation().is_none() && w.objects().nth(*j).is_some_and(|b| b.pose() != o.pose())
        })
        .map(|(j, _)| j)
        .collect();
    // The hand's pose with the joint at v: the hold carried with the handle.
    let env_obj = w.objects().nth(ei).expect("index");
    let env_art = env_obj.articulation().expect("a container's model");
    let Entity::Link(_, grip_l) = grip else {
        unreachable!("a handle or a drawer is a link");
    };
    let tcp_at = |v: f64| -> Result<Pose, PredicateError> {
        let a = env_art.with_joints(&[(joint.as_str(), v)])?;
        let g = env_obj.pose().compose(&a.link_poses()[grip_l]);
        Ok(Pose::from_isometry(
            g.isometry() * grip0.isometry().inverse() * tcp0.isometry(),
        ))
    };
    // The arm's joints holding the hand there from `start`, or why not.
    let hold = |v: f64,
                start: &[f64],
                check_jump: bool|
     -> Result<Result<Vec<f64>, Why>, PredicateError> {
        let tcp = tcp_at(v)?;
        let mut r = solve_ik(
            rmodel,
            &chain,
            &base,
            &arm_def.tool_target(&tcp),
            &state0,
            start,
            &params.reach.ik,
        )?;
        // A continuous joint turned by whole turns is where it was.
        for (m, &j) in chain.joints.iter().enumerate() {
            if rmodel.joints()[j].kind == JointKind::Continuous {
                let d = r.q[m] - start[m];
                r.q[m] = start[m] + (d + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                    - std::f64::consts::PI;
            }
        }
        if !r.success {
            return Ok(Err(Miss(tcp, r.position_error)));
        }
        let jump =
            r.q.iter()
                .zip(start)
                .map(|(x, y)| (x - y).abs())
                .fold(0.0, f64::max);
        if check_jump && jump > params.max_joint_step {
            return Ok(Err(Jump(jump)));
        }
        Ok(Ok(r.q))
    };
    let mut prev_v = current;
    let mut last = w.clone();
    for i in 0..=n {
        let v = current + (target - current) * i as f64 / n as f64;
        let (wi, _) = at(v)?;
        let (step, of) = (i + 1, n + 1);
        let fail = |hit: Vec<String>, message: String| Opening::Failed {
            step,
            of,
            hit,
            message,
        };
        // From the last sample's joints; where the arm cannot follow in one go, through
        // samples halfway (up to four halvings), as a controller following the handle would.
        let mut pending = vec![v];
        let mut from = (prev_v, q.clone());
        let mut reached = None;
        while let Some(&t) = pending.last() {
            match hold(t, &from.1, i > 0)? {
                Ok(q1) => {
                    from = (t, q1);
                    pending.pop();
                    if pending.is_empty() {
                        reached = Some(from.1.clone());
                    }
                }
                Err(why) if pending.len() > MAX_HALVINGS => {
                    return Ok(fail(
                        Vec::new(),
                        match why {
                            Miss(tcp, by) => format!(
                                "the {arm} arm of {robot} cannot hold the handle of {container} at {} (step {step} of {of}, {joint} at {v:.3}): IK misses by {by:.3} m",
                                tcp.short()
                            ),
                            Jump(jump) => format!(
                                "the {arm} arm of {robot} would have to jump {jump:.2} in one joint to follow the handle of {container} (step {step} of {of}, {joint} at {v:.3})"
                            ),
                        },
                    ));
                }
                Err(_) => pending.push((from.0 + t) / 2.0),
            }
        }
        let r_q = reached.expect("the loop ends on reaching v");
        prev_v = v;
        q = r_q;
        for (m, &j) in chain.joints.iter().enumerate() {
            state[j] = q[m];
        }
        rmodel.resolve_mimics(&mut state);
        // The arm: nothing but the handle (and what the robot carries).
        let mut skip = vec![grip];
        for o in &carried {
            skip.push(wi.resolve(o)?);
        }
        let sweep = Sweep::new(&wi, &[ri], &skip, params.contact);
        let placed: Placed = predicates::links_at(ro, rmodel, &links, &state);
        let hits = sweep.hits(&placed);
        if !hits.is_empty() {
            let hit = names(&wi, &hits);
            let message = format!(
                "the {arm} arm of {robot} would hit {} while moving {container} (step {step} of {of}, {joint} at {v:.3})",
                hit.join(", ")
            );
            return Ok(fail(hit, message));
        }
        // What moves: the drawer or door, its handle, what rides in it.
        let mut skip: Vec<Entity> = links.iter().map(|&l| Entity::Link(ri, l)).collect();
        skip.extend(riders.iter().map(|&j| Entity::Object(j)));
        let sweep = Sweep::new(&wi, &[ei], &skip, params.contact);
        let mut parts: Vec<usize> = moving
            .iter()
            .flat_map(|&l| sweep.scene.entity_parts(Entity::Link(ei, l)))
            .collect();
        for &j in &riders {
            parts.extend(sweep.scene.object_parts(j));
        }
        let hits = sweep.hits(&sweep.shapes_of(parts));
        if !hits.is_empty() {
            let hit = names(&wi, &hits);
            let message = format!(
                "{opener} would hit {} while it moves (step {step} of {of}, {joint} at {v:.3})",
                hit.join(", ")
            );
            return Ok(fail(hit, message));
        }
        last = wi;
    }
    let world = last.update_articulation(robot, |a| a.with_state(state.clone()))?;
    Ok(Opening::Done {
        world,
        checked: n + 1,
    })
}

/// Where the hand holds: the middle of the handle, else the middle of the face of what
/// opens that leads when it opens.
fn grip_point(w: &World, c: &Container, grip: Entity) -> [f64; 3] {
    let (lo, hi) = w.entity_aabb(grip);
    let mid: [f64; 3] = std::array::from_fn(|k| (lo[k] + hi[k]) / 2.0);
    if c.handle.is_some() {
        return mid;
    }
    // No handle: the front face's middle, towards the container's outside from its inside.
    let inner: [f64; 3] = {
        let cs = c.inside.corners();
        std::array::from_fn(|k| cs.iter().map(|p| p[k]).sum::<f64>() / cs.len() as f64)
    };
    let d = [mid[0] - inner[0], mid[1] - inner[1]];
    if d[0].abs() >= d[1].abs() {
        [if d[0] >= 0.0 { hi[0] } else { lo[0] }, mid[1], mid[2]]
    } else {
        [mid[0], if d[1] >= 0.0 { hi[1] } else { lo[1] }, mid[2]]
    }
}

/// How many samples keep the grip point's moves between them within `step` metres.
fn samples(
    at: &dyn Fn(f64) -> Result<(World, Pose), PredicateError>,
    from: f64,
    to: f64,
    point: &[f64; 3],
    grip0: &Pose,
    step: f64,
) -> Result<usize, PredicateError> {
    if !(step.is_finite() && step > 0.0) {
        return Err(PredicateError::BadParameter(format!(
            "motion step is {step}; it must be a positive number of metres"
        )));
    }
    const PIECES: usize = 8;
    let local = grip0.isometry().inverse_transform_point(&(*point).into());
    let mut length = 0.0;
    let mut prev = nalgebra::Point3::from(*point);
    for i in 1..=PIECES {
        let (_, g) = at(from + (to - from) * i as f64 / PIECES as f64)?;
        let p = g.isometry() * local;
        length += (p - prev).norm();
        prev = p;
    }
    Ok(((length / step).ceil() as usize).max(1))
}
