//! `blocking(W, R, O, B)` (paper III-C, Fig. 5): which objects might block a grasp of O.
//!
//! For each arm and each grasp, IK is solved from several seeds (the current configuration,
//! then random ones), giving different arm configurations that put the tool at the grasp.
//! The links of the arm (everything the arm's first joint moves, gripper included) are
//! checked for contact against the world at each configuration. B is every object or link
//! in contact, except the robot itself, the target and its support (what it touches, or
//! what lies at most 2 cm under it).

use super::reachability::{arm_chain, grasps_of, robot, ReachParams};
use super::PredicateError;
use crate::physics::{CollisionScene, ContactParams};
use crate::robot::{solve_ik, IkParams};
use crate::world::{to_parry_pose, Entity, World};

/// Parameters of blocking. Defaults in parentheses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlockingParams {
    /// Reaching (IK, grasps, torso).
    pub reach: ReachParams,
    /// IK solutions sought per arm and grasp (default 4).
    pub solutions: usize,
    /// What counts as contact.
    pub contact: ContactParams,
}

impl Default for BlockingParams {
    fn default() -> Self {
        BlockingParams {
            reach: ReachParams::default(),
            solutions: 4,
            contact: ContactParams::default(),
        }
    }
}

/// The objects and links that might block a grasp of `object` by `robot`, in world order.
pub fn blocking(
    w: &World,
    robot_name: &str,
    object: &str,
    params: &BlockingParams,
) -> Result<Vec<String>, PredicateError> {
    let (ri, o, a) = robot(w, robot_name)?;
    let model = a.model();
    let target = w.resolve(object)?;
    let scene = CollisionScene::of(w);
    // Excluded: the robot, the target, and what it touches or stands on.
    let target_parts = scene.entity_parts(target);
    let mut supports = scene.touching(&target_parts, &params.contact);
    supports.extend(parts_below(&scene, &target_parts));
    let skip =
        |q: usize| scene.part_object(q) == ri || target_parts.contains(&q) || supports.contains(&q);
    let mut hits: Vec<usize> = Vec::new();
    for arm in a.arms() {
        let grasps = grasps_of(w, robot_name, object, arm, &params.reach.grasp)?;
        let (chain, base) = arm_chain(o, a, arm, params.reach.include_torso)?;
        // Links the arm moves: the subtree below its first joint.
        let first = model.joints()[chain.joints[0]].child;
        let moved: Vec<usize> = (0..model.links().len())
            .filter(|&l| model.is_below(l, first))
            .collect();
        let start: Vec<f64> = chain.joints.iter().map(|&k| a.state()[k]).collect();
        for (_, grasp, _) in &grasps {
            let grasp = &arm.tool_target(grasp);
            if base.distance(grasp) > chain.max_reach(model) + params.reach.ik.position_tolerance {
                continue;
            }
            for s in 0..params.solutions {
                let ik = IkParams {
                    seed: params.reach.ik.seed.wrapping_add(s as u64),
                    ..params.reach.ik
                };
                // Seed s > 0 starts from its own random configuration: one restart only.
                let begin = if s == 0 {
                    start.clone()
                } else {
                    random_start(model, &chain, ik.seed)
                };
                let r = solve_ik(model, &chain, &base, grasp, a.state(), &begin, &ik)?;
                if !r.success {
                    // The first solve already tried several starts: an arm and grasp it
                    // cannot reach is not worth more seeds.
                    if s == 0 {
                        break;
                    }
                    continue;
                }
                let mut state = a.state().to_vec();
                for (k, &j) in chain.joints.iter().enumerate() {
                    state[j] = r.q[k];
                }
                model.resolve_mimics(&mut state);
                let placed = links_at(o, model, &moved, &state);
                hits.extend(scene.parts_touching_shapes(&placed, skip, &params.contact));
            }
        }
    }
    let mut entities: Vec<Entity> = hits.into_iter().map(|q| scene.part_entity(q)).collect();
    entities.sort();
    entities.dedup();
    Ok(entities.into_iter().map(|e| w.entity_name(e)).collect())
}

/// The collision shapes of `links` of robot `o` placed in the world at joint state `state`.
pub(crate) fn links_at(
    o: &crate::world::Object,
    model: &crate::robot::Model,
    links: &[usize],
    state: &[f64],
) -> Vec<(parry3d::shape::SharedShape, parry3d::math::Pose)> {
    let poses = model.link_poses(state);
    links
        .iter()
        .flat_map(|&l| {
            let at = to_parry_pose(&o.pose().compose(&poses[l]));
            model.links()[l]
                .collision
                .iter()
                .map(move |sh| (sh.collider().clone(), at * *sh.collider_local()))
        })
        .collect()
}

/// Parts whose top lies at most 2 cm under the bottom of `parts` and that overlap them in x
/// and y: what they stand on, even when placed a little above it.
pub(crate) fn parts_below(scene: &CollisionScene, parts: &[usize]) -> Vec<usize> {
    const BELOW: f32 = 0.02;
    let mut out = Vec::new();
    for &p in parts {
        let a = scene.aabb(p);
        for q in 0..scene.len() {
            let b = scene.aabb(q);
            let overlaps = a.mins.x < b.maxs.x
                && b.mins.x < a.maxs.x
                && a.mins.y < b.maxs.y
                && b.mins.y < a.maxs.y;
            if overlaps && b.maxs.z <= a.mins.z + 1e-4 && b.maxs.z >= a.mins.z - BELOW {
                out.push(q);
            }
        }
    }
    out
}

fn random_start(model: &crate::robot::Model, chain: &crate::robot::Chain, seed: u64) -> Vec<f64> {
    use rand::SeedableRng;
    let mut rng = rand_pcg::Pcg64::seed_from_u64(seed ^ 0x5EED_B10C);
    crate::robot::random_configuration(&chain.limits(model), &mut rng)
}
