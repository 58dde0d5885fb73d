//! An arm moving its tool centre point along straight lines (strokes): a pick's approach,
//! lift and retreat, a place's descent and retreat. Each stroke is sampled every `step`
//! metres (the orientation turning with it); the first pose of the first stroke is solved by
//! IK from the arm's current joints, each later one from the previous solution (restarts
//! only when that fails), and no joint may jump more than `max_joint_step` between two
//! samples. At every sample the links the arm moves (everything below its first joint, the
//! hand included) and the held object, carried in the hand as it was where the world has it, are
//! checked against the scene: the robot itself, what it carries (attached to it), the held
//! object and what each stroke names may be touched.

use super::sweep::{names, Placed, Sweep};
use crate::geometry::Pose;
use crate::physics::ContactParams;
use crate::predicates::{self, arm_chain, PredicateError, ReachParams};
use crate::robot::solve_ik;
use crate::world::{to_parry_pose, Entity, World};

/// Parameters of arm motions. Defaults in parentheses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotionParams {
    /// Largest distance between two checked tool poses, metres (0.02).
    pub step: f64,
    /// Largest change of one joint between two samples, radians or metres (0.5).
    pub max_joint_step: f64,
    /// IK and its tolerances: those of `reachable?`.
    pub reach: ReachParams,
    /// What counts as touching.
    pub contact: ContactParams,
}

impl Default for MotionParams {
    fn default() -> Self {
        MotionParams {
            step: 0.02,
            max_joint_step: 0.5,
            reach: ReachParams::default(),
            contact: ContactParams::default(),
        }
    }
}

/// One straight-line motion of the tool centre point.
#[derive(Clone, Debug, PartialEq)]
pub struct Stroke {
    /// What it is, for messages: `approach`, `lift`, `retreat`, ...
    pub name: String,
    /// Where the tool centre point starts and ends (world frame).
    pub from: Pose,
    /// ...
    pub to: Pose,
    /// The object in the hand, if any, and the tool pose at which it is where the world has
    /// it: it moves with the tool from there.
    pub holding: Option<(String, Pose)>,
    /// Objects or links this stroke may touch (what is grasped, its support).
    pub may_touch: Vec<String>,
}

/// What `arm_motion` found.
#[derive(Clone, Debug, PartialEq)]
pub enum ArmMotion {
    /// Every sample reached and free.
    Done {
        /// The arm's joints at the end: (joint index, value).
        joints: Vec<(usize, f64)>,
        /// Samples checked.
        checked: usize,
    },
    /// A stroke that cannot be made.
    Failed {
        /// The stroke's name.
        stroke: String,
        /// The sample where it failed (1-based) and how many the stroke has.
        step: usize,
        /// ...
        of: usize,
        /// What would be hit there (empty when the arm cannot follow).
        hit: Vec<String>,
        /// Why, in a sentence.
        message: String,
    },
}

/// Checks `strokes` of `arm` of `robot`, one after another from its current joints.
pub fn arm_motion(
    w: &World,
    robot: &str,
    arm: &str,
    strokes: &[Stroke],
    params: &MotionParams,
) -> Result<ArmMotion, PredicateError> {
    if !(params.step.is_finite() && params.step > 0.0) {
        return Err(PredicateError::BadParameter(format!(
            "motion step is {}; it must be a positive number of metres",
            params.step
        )));
    }
    let (ri, o, a) = predicates::robot(w, robot)?;
    let model = a.model();
    let arm_def = a.arm(arm).map_err(|e| e.about(robot))?.clone();
    // The joint above the arm (a torso) where there is one.
    let (chain, base) = arm_chain(o, a, &arm_def, params.reach.include_torso)
        .or_else(|_| arm_chain(o, a, &arm_def, false))?;
    let first = model.joints()[chain.joints[0]].child;
    let links: Vec<usize> = (0..model.links().len())
        .filter(|&l| model.is_below(l, first))
        .collect();
    let mut q: Vec<f64> = chain.joints.iter().map(|&k| a.state()[k]).collect();
    let mut state = a.state().to_vec();
    let mut checked = 0;
    let mut solved_once = false;
    // What the robot carries is its own, as its links are: the arm may touch it.
    let carried = w.attached_to(robot);
    for stroke in strokes {
        let (sweep, held) = stroke_scene(w, ri, stroke, &carried, params.contact)?;
        let n = ((stroke.from.distance(&stroke.to) / params.step).ceil() as usize).max(1);
        let begin = if solved_once { 1 } else { 0 };
        for k in begin..=n {
            let t = k as f64 / n as f64;
            let tcp = interpolate(&stroke.from, &stroke.to, t);
            let target = arm_def.tool_target(&tcp);
            // From the previous sample's joints first; a restart elsewhere is caught by the
            // jump check below.
            let r = solve_ik(model, &chain, &base, &target, &state, &q, &params.reach.ik)?;
            let fail = |hit: Vec<String>, why: String| ArmMotion::Failed {
                stroke: stroke.name.clone(),
                step: k.max(1),
                of: n,
                hit,
                message: why,
            };
            if !r.success {
                return Ok(fail(
                    Vec::new(),
                    format!(
                        "the {arm} arm of {robot} cannot follow the {} at {}: IK misses by {:.3} m",
                        stroke.name,
                        tcp.short(),
                        r.position_error
                    ),
                ));
            }
            if solved_once {
                let jump = largest_jump(&r.q, &q);
                if jump > params.max_joint_step {
                    return Ok(fail(
                        Vec::new(),
                        format!(
                            "the {arm} arm of {robot} would have to jump {jump:.2} in one joint during the {} near {}",
                            stroke.name,
                            tcp.short()
                        ),
                    ));
                }
            }
            solved_once = true;
            q = r.q;
            for (k, &j) in chain.joints.iter().enumerate() {
                state[j] = q[k];
            }
            model.resolve_mimics(&mut state);
            checked += 1;
            let mut placed: Placed = predicates::links_at(o, model, &links, &state);
            let tool = to_parry_pose(&tcp);
            placed.extend(held.iter().map(|(s, p)| (s.clone(), tool * *p)));
            let hits = sweep.hits(&placed);
            if !hits.is_empty() {
                let hit = names(w, &hits);
                let what = match &stroke.holding {
                    Some((h, _)) => format!("{h} or the {arm} arm"),
                    None => format!("the {arm} arm"),
                };
                let message = format!(
                    "{what} of {robot} would hit {} during the {} (step {} of {n}, the hand at {})",
                    hit.join(", "),
                    stroke.name,
                    k.max(1),
                    tcp.short()
                );
                return Ok(fail(hit, message));
            }
        }
    }
    Ok(ArmMotion::Done {
        joints: chain.joints.iter().copied().zip(q).collect(),
        checked,
    })
}

/// What a stroke is checked against: the scene without the robot and what the stroke may
/// touch, holds or the robot carries; and the held object's shapes relative to the tool at
/// the stroke's start (none when it holds nothing).
fn stroke_scene(
    w: &World,
    robot: usize,
    stroke: &Stroke,
    carried: &[String],
    contact: ContactParams,
) -> Result<(Sweep, Placed), PredicateError> {
    let mut skip: Vec<Entity> = Vec::new();
    for n in stroke
        .may_touch
        .iter()
        .chain(stroke.holding.iter().map(|h| &h.0))
        .chain(carried.iter())
    {
        skip.push(w.resolve(n)?);
    }
    let sweep = Sweep::new(w, &[robot], &skip, contact);
    let held: Placed = match &stroke.holding {
        None => Vec::new(),
        Some((h, at)) => {
            let i = w.index_of(h).ok_or_else(|| w.unknown(h))?;
            let to_tool = to_parry_pose(&Pose::from_isometry(at.isometry().inverse()));
            sweep
                .shapes_of(sweep.scene.object_parts(i))
                .into_iter()
                .map(|(s, p)| (s, to_tool * p))
                .collect()
        }
    };
    Ok((sweep, held))
}

/// The largest change of one joint between two configurations (radians or metres).
fn largest_jump(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// The pose a share `t` of the way from `a` to `b`: position linearly, orientation by slerp.
fn interpolate(a: &Pose, b: &Pose, t: f64) -> Pose {
    let (ia, ib) = (a.isometry(), b.isometry());
    Pose::from_isometry(ia.lerp_slerp(ib, t))
}
