//! Stability by simulation, with the paper's semantics: on a copy of the scene, simulate a
//! short horizon (0.5 s) and see which objects moved.
//!
//! Only what the query needs is simulated: the watched objects' **contact island** (the
//! objects they touch, transitively through dynamic objects) is dynamic; static objects it
//! touches and every other object within [`StabilityParams::neighbourhood`] of it are fixed
//! colliders, so a falling object still lands on what is next to it; everything else is left
//! out. The simulation stops as soon as the answer is known: when a watched object has
//! moved past the threshold (and the question was "does anything move?"), or when every
//! simulated body has fallen asleep.
//!
//! **Placement gap.** Rapier's contact recycling makes an object that rests *exactly* on
//! its support (zero gap) sink into it and read as unstable. spatula therefore lifts every
//! dynamic object of the simulated copy by [`StabilityParams::placement_gap`] (0.1 mm) per
//! level of the stack it stands on, so users may place objects exactly touching.

use std::collections::VecDeque;

use rapier3d::prelude::{
    ColliderBuilder, IntegrationParameters, PhysicsWorld, RigidBodyBuilder, RigidBodyHandle,
};

use super::collision::{CollisionScene, ContactParams};
use super::overlap::{overlap, Overlap};
use super::params::{Judge, StabilityParams};
use super::rest::Rest;
use crate::world::{to_parry_pose, Object, Pose, World};

/// What the simulation did to one dynamic object.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObjectMotion {
    /// Index of the object in world order.
    pub object: usize,
    /// Largest distance its origin was seen from where it started, metres (with
    /// [`Judge::Final`]: the distance at the end).
    pub translation: f64,
    /// Largest angle it was seen turned by, radians (with [`Judge::Final`]: at the end).
    pub rotation: f64,
    /// Whether it crossed a threshold (with [`Judge::Final`]: is past one at the end).
    pub moved: bool,
    /// When it (last) crossed a threshold, seconds into the simulation.
    pub moved_at: Option<f64>,
    /// Its pose when the simulation stopped.
    pub end: crate::world::Pose,
}

/// How a simulation ended and what moved.
#[derive(Clone, Debug, PartialEq)]
pub struct SimulationReport {
    /// Every simulated dynamic object, in world order.
    pub motions: Vec<ObjectMotion>,
    /// Steps taken.
    pub steps: usize,
    /// Simulated time, seconds.
    pub time: f64,
    /// Number of objects taking part as fixed colliders.
    pub fixed: usize,
    /// When the answer was read off the scene instead of simulated ([`super::rest`]): how
    /// far the one object falls and what it comes to rest on.
    pub rest: Option<Rest>,
    /// Watched objects that started deeper than `max_overlap` inside another: not stable,
    /// whatever the simulation did (when one decided the answer, nothing was simulated).
    pub overlaps: Vec<Overlap>,
}

impl SimulationReport {
    /// The motion of object `i`, if it was simulated.
    pub fn motion(&self, i: usize) -> Option<&ObjectMotion> {
        self.motions.iter().find(|m| m.object == i)
    }

    /// True when object `i` moved (objects that were not simulated did not).
    pub fn moved(&self, i: usize) -> bool {
        self.motion(i).is_some_and(|m| m.moved)
    }
}

/// When a simulation may stop before its horizon.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StopWhen {
    /// As soon as any watched object has moved ("is it stable?").
    AnyWatchedMoved,
    /// Only when every body sleeps or has moved ("which ones are stable?").
    AllDecided,
}

/// `world` after its free objects have come to rest: every dynamic object simulated for
/// `duration` seconds (or until all sleep) and moved to where it ended. SCENE.md § 4's
/// "base state".
pub fn settled(world: &World, duration: f64, params: &StabilityParams) -> World {
    let all: Vec<usize> = (0..world.len()).collect();
    let p = StabilityParams {
        duration,
        judge: Judge::Final,
        ..*params
    };
    let report = simulate(world, &all, &p, StopWhen::AllDecided);
    let mut w = world.clone();
    for m in &report.motions {
        let name = world.objects().nth(m.object).map(|o| o.name().to_string());
        if let Some(n) = name {
            // The object exists and the pose came from the simulation: finite and valid.
            if let Ok(next) = w.move_object(&n, m.end) {
                w = next;
            }
        }
    }
    w
}

/// Simulates the contact island of `watch` (object indices) on a copy of `world`.
pub fn simulate(
    world: &World,
    watch: &[usize],
    params: &StabilityParams,
    stop: StopWhen,
) -> SimulationReport {
    // With no overlap limit, what starts inside something is pushed out first, and its
    // motion is measured from where it was placed (the shortcut does not apply).
    if params.max_overlap.is_infinite() {
        if let Some(apart) = super::overlap::separated(world, watch, &params.contact) {
            let simulated = StabilityParams {
                shortcut: false,
                ..*params
            };
            return simulate_from(&apart, world, watch, &simulated, stop);
        }
    }
    simulate_from(world, world, watch, params, stop)
}

/// [`simulate`] of `world`, each object's motion measured from where it is in `placed`
/// (the same objects, in the same order).
fn simulate_from(
    world: &World,
    placed: &World,
    watch: &[usize],
    params: &StabilityParams,
    stop: StopWhen,
) -> SimulationReport {
    let scene = CollisionScene::of(world);
    let objects: Vec<&Object> = world.objects().map(|o| o.as_ref()).collect();
    let island = Island::grow(&scene, &objects, watch, &params.contact);
    if island.dynamic.is_empty() {
        return SimulationReport {
            motions: Vec::new(),
            steps: 0,
            time: 0.0,
            fixed: 0,
            rest: None,
            overlaps: Vec::new(),
        };
    }
    let overlaps: Vec<Overlap> = watch
        .iter()
        .filter(|&&w| objects[w].is_dynamic())
        .filter_map(|&w| {
            overlap(
                &scene,
                w,
                &island.adjacency,
                params.max_overlap,
                &params.contact,
            )
        })
        .collect();
    if let Some(&first) = overlaps.first() {
        if watch.len() == 1 || stop == StopWhen::AnyWatchedMoved {
            return placed_inside(objects[first.object], first);
        }
    }
    let fixed = island.fixed_parts(&scene, params.neighbourhood);
    if let ([w], [part]) = (watch, &island.dynamic[..]) {
        let rest = params
            .shortcut
            .then(|| super::rest::resting(world, &scene, objects[*w], *part, &fixed, params))
            .flatten();
        if let Some(rest) = rest {
            return rested(objects[*w], *w, rest, fixed.len());
        }
    }
    let lift = stack_levels(&scene, &island.dynamic, &island.adjacency);
    let mut phys = physics_world(world, params);
    let bodies = insert_dynamic(&mut phys, &scene, &objects, &island.dynamic, &lift, params);
    insert_fixed(&mut phys, &scene, &objects, &fixed);
    let placed: Vec<&Object> = placed.objects().map(|o| o.as_ref()).collect();
    let (mut motions, steps) = run(&mut phys, &bodies, &placed, watch, params, stop);
    for m in motions.iter_mut() {
        if overlaps.iter().any(|o| o.object == m.object) && !m.moved {
            m.moved = true;
            m.moved_at = Some(0.0);
        }
    }
    SimulationReport {
        motions,
        steps,
        time: steps as f64 * params.dt,
        fixed: fixed.len(),
        rest: None,
        overlaps,
    }
}

/// The report of an object that starts inside another: not stable, not simulated.
fn placed_inside(o: &Object, overlap: Overlap) -> SimulationReport {
    SimulationReport {
        motions: vec![ObjectMotion {
            object: overlap.object,
            translation: 0.0,
            rotation: 0.0,
            moved: true,
            moved_at: Some(0.0),
            end: *o.pose(),
        }],
        steps: 0,
        time: 0.0,
        fixed: 0,
        rest: None,
        overlaps: vec![overlap],
    }
}

/// The report of object `i` decided at rest: it falls straight down by the drop.
fn rested(o: &Object, i: usize, rest: Rest, fixed: usize) -> SimulationReport {
    let [x, y, z] = o.pose().xyz();
    let end = Pose::try_new([x, y, z - rest.drop], o.pose().quaternion()).unwrap_or(*o.pose());
    SimulationReport {
        motions: vec![ObjectMotion {
            object: i,
            translation: rest.drop,
            rotation: 0.0,
            moved: false,
            moved_at: None,
            end,
        }],
        steps: 0,
        time: 0.0,
        fixed,
        rest: Some(rest),
        overlaps: Vec::new(),
    }
}

/// The parts a check simulates: the watched objects' parts and what touches them,
/// transitively through dynamic parts.
struct Island {
    /// What touches each part reached (empty for parts not reached and static ones).
    adjacency: Vec<Vec<usize>>,
    /// Whether each part is in the island.
    member: Vec<bool>,
    /// The island's dynamic parts, in part order.
    dynamic: Vec<usize>,
}

impl Island {
    /// Grows the island over parts, through dynamic ones, asking each part reached for
    /// what touches it: nothing elsewhere in the scene is tested. Every dynamic part of
    /// the island gets its neighbours (which is all [`stack_levels`] reads).
    fn grow(
        scene: &CollisionScene,
        objects: &[&Object],
        watch: &[usize],
        contact: &ContactParams,
    ) -> Island {
        let np = scene.len();
        let mut adjacency: Vec<Vec<usize>> = vec![Vec::new(); np];
        let mut member = vec![false; np];
        let mut queue: VecDeque<usize> = VecDeque::new();
        for &w in watch {
            if objects[w].is_dynamic() {
                for p in scene.object_parts(w) {
                    if !member[p] {
                        member[p] = true;
                        queue.push_back(p);
                    }
                }
            }
        }
        while let Some(p) = queue.pop_front() {
            adjacency[p] = scene.touching_part(p, contact);
            for &q in &adjacency[p] {
                if !member[q] {
                    member[q] = true;
                    if scene.part_dynamic(q) {
                        queue.push_back(q);
                    }
                }
            }
        }
        let dynamic = (0..np)
            .filter(|&p| member[p] && scene.part_dynamic(p))
            .collect();
        Island {
            adjacency,
            member,
            dynamic,
        }
    }

    /// The fixed colliders: the island's static parts, and every part within `margin`
    /// metres of a dynamic one (so a falling object lands on what is next to it).
    fn fixed_parts(&self, scene: &CollisionScene, margin: f64) -> Vec<usize> {
        use parry3d::bounding_volume::BoundingVolume;
        let margin = margin as f32;
        (0..scene.len())
            .filter(|&p| {
                (self.member[p] && !scene.part_dynamic(p))
                    || (!self.member[p]
                        && self
                            .dynamic
                            .iter()
                            .any(|&d| scene.aabb(d).loosened(margin).intersects(&scene.aabb(p))))
            })
            .collect()
    }
}

/// An empty rapier world with `world`'s gravity and the check's time step and solver.
fn physics_world(world: &World, params: &StabilityParams) -> PhysicsWorld {
    let mut phys = PhysicsWorld::new();
    phys.gravity = {
        let g = world.gravity();
        rapier3d::math::Vector::new(g[0] as f32, g[1] as f32, g[2] as f32)
    };
    phys.integration_parameters = IntegrationParameters {
        dt: params.dt as f32,
        num_solver_iterations: params.solver_iterations.max(1),
        // rapier's tolerances are fractions of this: at its 1 m, a cup may sink 5 mm into
        // the counter unopposed and contacts are predicted 2 cm out.
        length_unit: params.length_unit as f32,
        // Recycled contact points (kept while the bodies moved less than 5 % of the length
        // unit) are stale ones: they kept a cup dropped 2 mm onto the counter rocking by
        // 0.03 rad for the whole horizon, its verdict flipping with a 1 µm move.
        contact_recycling: false,
        ..IntegrationParameters::default()
    };
    phys
}

/// Inserts each dynamic part as a whole rigid object, lifted by the placement gap per
/// stack level (`lift`, in the order of `dynamic`); returns (object index, body) pairs.
fn insert_dynamic(
    phys: &mut PhysicsWorld,
    scene: &CollisionScene,
    objects: &[&Object],
    dynamic: &[usize],
    lift: &[u32],
    params: &StabilityParams,
) -> Vec<(usize, RigidBodyHandle)> {
    let mut handles = Vec::with_capacity(dynamic.len());
    for (k, &p) in dynamic.iter().enumerate() {
        let i = scene.part_object(p);
        let o = objects[i];
        let shapes = o.rigid_shapes().expect("dynamic objects are rigid");
        let mut pose = to_parry_pose(o.pose());
        pose.translation.z += (params.placement_gap * lift[k] as f64) as f32;
        let mut body = RigidBodyBuilder::dynamic().pose(pose).build();
        body.activation_mut().time_until_sleep = params.time_until_sleep as f32;
        let h = phys.insert_body(body);
        let total: f64 = shapes.iter().map(|s| s.volume()).sum();
        for s in shapes.iter() {
            let share = if total > 0.0 {
                s.volume() / total
            } else {
                1.0 / shapes.len() as f64
            };
            let c = ColliderBuilder::new(s.collider().clone())
                .position(*s.collider_local())
                .friction(o.friction() as f32)
                .restitution(0.0)
                // Mass properties made once per shape, not by rapier for every check.
                .mass_properties(s.mass_properties((o.mass() * share) as f32));
            phys.insert_collider(c, Some(h));
        }
        handles.push((i, h));
    }
    handles
}

/// Inserts the fixed parts' shapes, placed in the world, on one fixed body.
fn insert_fixed(
    phys: &mut PhysicsWorld,
    scene: &CollisionScene,
    objects: &[&Object],
    fixed: &[usize],
) {
    let ground = phys.insert_body(RigidBodyBuilder::fixed());
    for &p in fixed {
        let friction = objects[scene.part_object(p)].friction() as f32;
        for (shape, at) in &scene.parts[p].shapes {
            // Fixed colliders carry no mass: density 0 spares rapier computing a triangle
            // mesh's inertia for every check.
            let c = ColliderBuilder::new(shape.clone())
                .position(*at)
                .friction(friction)
                .restitution(0.0)
                .density(0.0);
            phys.insert_collider(c, Some(ground));
        }
    }
}

/// Steps `phys` until the answer is known (`stop`) or the horizon ends, following each
/// body's motion; returns the motions, in object order, and the steps taken.
fn run(
    phys: &mut PhysicsWorld,
    bodies: &[(usize, RigidBodyHandle)],
    objects: &[&Object],
    watch: &[usize],
    params: &StabilityParams,
    stop: StopWhen,
) -> (Vec<ObjectMotion>, usize) {
    let mut is_watched = vec![false; objects.len()];
    for &w in watch {
        is_watched[w] = true;
    }
    let start: Vec<Pose> = bodies.iter().map(|&(i, _)| *objects[i].pose()).collect();
    let mut motions: Vec<ObjectMotion> = bodies
        .iter()
        .zip(&start)
        .map(|(&(i, _), &at)| ObjectMotion {
            object: i,
            translation: 0.0,
            rotation: 0.0,
            end: at,
            moved: false,
            moved_at: None,
        })
        .collect();
    let max_steps = (params.duration / params.dt).round().max(1.0) as usize;
    let mut steps = 0;
    while steps < max_steps {
        phys.step();
        steps += 1;
        let t = steps as f64 * params.dt;
        let mut all_asleep = true;
        let mut all_moved = true;
        let mut watched_moved = false;
        for (k, &(i, h)) in bodies.iter().enumerate() {
            let body = &phys.bodies[h];
            let m = &mut motions[k];
            follow(
                m,
                crate::world::from_parry_pose(body.position()),
                &start[k],
                t,
                params,
            );
            watched_moved |= m.moved && is_watched[i];
            all_asleep &= body.is_sleeping();
            all_moved &= m.moved;
        }
        // A moving body can still knock over a resting one, so "settled" means asleep.
        // Judged by the final pose, a body past a threshold may still come back.
        let decided = params.judge == Judge::Largest;
        let done = match stop {
            StopWhen::AnyWatchedMoved => (decided && watched_moved) || all_asleep,
            StopWhen::AllDecided => all_asleep || (decided && all_moved),
        };
        if done {
            break;
        }
    }
    motions.sort_by_key(|m| m.object);
    (motions, steps)
}

/// Updates `m` with the body now at `p` (it started at `start`) at time `t`, judged as
/// `params.judge` says.
fn follow(m: &mut ObjectMotion, p: Pose, start: &Pose, t: f64, params: &StabilityParams) {
    m.end = p;
    let (d, a) = (p.distance(start), p.angle_to(start));
    let beyond = |d: f64, a: f64| d > params.max_translation || a > params.max_rotation;
    match params.judge {
        Judge::Largest => {
            m.translation = m.translation.max(d);
            m.rotation = m.rotation.max(a);
            if !m.moved && beyond(m.translation, m.rotation) {
                m.moved = true;
                m.moved_at = Some(t);
            }
        }
        Judge::Final => {
            // The motion so far is where it is now; `moved` may change back.
            m.translation = d;
            m.rotation = a;
            let now = beyond(d, a);
            if now && !m.moved {
                m.moved_at = Some(t);
            }
            if !now {
                m.moved_at = None;
            }
            m.moved = now;
        }
    }
}

/// Stack level of each dynamic island part (same order as `dynamic`): 1 on a static
/// support, one more than its highest dynamic support otherwise. A part supports another
/// when they touch and its base is lower.
fn stack_levels(scene: &CollisionScene, dynamic: &[usize], adjacency: &[Vec<usize>]) -> Vec<u32> {
    let n = scene.len();
    let mut level: Vec<Option<u32>> = (0..n)
        .map(|p| (!scene.part_dynamic(p)).then_some(0))
        .collect();
    let mut order: Vec<usize> = dynamic.to_vec();
    order.sort_by(|&a, &b| scene.aabb(a).mins.z.total_cmp(&scene.aabb(b).mins.z));
    for &p in &order {
        let base = scene.aabb(p).mins.z;
        let below = adjacency[p]
            .iter()
            .filter(|&&q| scene.aabb(q).mins.z < base)
            .filter_map(|&q| level[q])
            .max();
        level[p] = Some(below.map_or(1, |l| l + 1));
    }
    dynamic.iter().map(|&p| level[p].unwrap_or(1)).collect()
}
