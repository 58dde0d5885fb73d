//! Opening and closing a container (a drawer, a door): the robot's hand holds the handle
//! (the container's handle link, else the middle of the front of what opens) while the
//! joint moves from where it is to its target, sampled so the handle travels at most the
//! motion step between samples.
//!
//! At each sample the hand's pose is the grasp carried rigidly with the handle; the arm is
//! solved by IK from the previous sample (no joint may jump more than the motion's
//! `max_joint_step`; where it would, the step is halved, up to [`MAX_HALVINGS`] times) and
//! its links must touch nothing but the handle; what moves (the drawer or door, its handle,
//! what stands in it, riding with it as in [`crate::predicates::set_joints`]) must touch
//! nothing but the container's own model and the arm that pulls it: a box in front of a
//! drawer, a door swinging into the robot stop it, at the sample they are met.

use nalgebra::Vector3;

use super::arm::MotionParams;
use super::sweep::{names, Placed, Sweep};
use crate::containers::{self, Container};
use crate::geometry::Pose;
use crate::predicates::{self, arm_chain, PredicateError};
use crate::robot::{hand_rotation, solve_ik, Arm, Chain, JointKind};
use crate::world::{Articulation, Entity, Object, World};

/// How many times a sample's step may be halved where the arm cannot follow the handle.
pub const MAX_HALVINGS: usize = 4;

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
    let door = Door::of(w, container, target)?;
    let puller = Puller::of(w, robot, arm, params)?;
    let hold = door.hold(w, &puller.arm)?;
    let n = door.samples(target, params.step)?;
    let riders = door.riders(w, target, params)?;
    let mut q = puller.start.clone();
    let mut state = puller.state.clone();
    let mut prev = door.current;
    let mut last = w.clone();
    for i in 0..=n {
        let v = door.current + (target - door.current) * i as f64 / n as f64;
        let (step, of) = (i + 1, n + 1);
        let at = |what: String| format!("{what} (step {step} of {of}, {} at {v:.3})", door.joint);
        let fail = |hit: Vec<String>, message: String| Opening::Failed {
            step,
            of,
            hit,
            message,
        };
        q = match puller.follow(&door, &hold, prev, v, &q, i > 0)? {
            Ok(q) => q,
            Err(Why::Miss(tcp, by)) => {
                return Ok(fail(
                    Vec::new(),
                    at(format!(
                        "the {arm} arm of {robot} cannot hold the handle of {container} at {}",
                        tcp.short()
                    )) + &format!(": IK misses by {by:.3} m"),
                ))
            }
            Err(Why::Jump(jump)) => {
                return Ok(fail(
                    Vec::new(),
                    at(format!(
                        "the {arm} arm of {robot} would have to jump {jump:.2} in one joint to follow the handle of {container}"
                    )),
                ))
            }
        };
        prev = v;
        for (m, &j) in puller.chain.joints.iter().enumerate() {
            state[j] = q[m];
        }
        puller.model().resolve_mimics(&mut state);
        let wi = door.world_at(w, v, params)?;
        let hit = puller.hits(&wi, door.grip, &state, params)?;
        if !hit.is_empty() {
            let what = format!(
                "the {arm} arm of {robot} would hit {} while moving {container}",
                hit.join(", ")
            );
            return Ok(fail(hit, at(what)));
        }
        let hit = door.hits(&wi, &puller, &riders, params);
        if !hit.is_empty() {
            let what = format!(
                "{} would hit {} while it moves",
                door.opener,
                hit.join(", ")
            );
            return Ok(fail(hit, at(what)));
        }
        last = wi;
    }
    let world = last.update_articulation(robot, |a| a.with_state(state.clone()))?;
    Ok(Opening::Done {
        world,
        checked: n + 1,
    })
}

/// Whether `robot` opens (or closes) `container` to `target` from where it stands: `arm`,
/// or else the first of its free arms whose [`open_motion`] is done. What a robot choosing
/// where to stand to open a door checks (a `(to open)` location); errors as `open_motion`'s.
pub fn opens(
    w: &World,
    robot: &str,
    arm: Option<&str>,
    container: &str,
    target: f64,
    params: &MotionParams,
) -> Result<bool, PredicateError> {
    let (_, _, a) = predicates::robot(w, robot)?;
    let arms: Vec<&str> = match arm {
        // An arm the robot lacks is open_motion's error.
        Some(arm) => vec![arm],
        None => predicates::free_arms(w, robot, a)
            .into_iter()
            .map(|a| a.name.as_str())
            .collect(),
    };
    for arm in arms {
        if let Opening::Done { .. } = open_motion(w, robot, arm, container, target, params)? {
            return Ok(true);
        }
    }
    Ok(false)
}

/// Why the arm cannot hold the handle at a sample.
enum Why {
    /// IK misses the hand's pose there by this much, metres.
    Miss(Pose, f64),
    /// Holding it there would turn a joint by this much at once.
    Jump(f64),
}

/// The container's side: the joint, what it moves, the handle.
struct Door<'w> {
    env: &'w Object,
    art: &'w Articulation,
    index: usize,
    container: Container,
    joint: String,
    opener: String,
    /// The links the joint moves (the drawer or door and its handle).
    moving: Vec<usize>,
    /// The handle's link (the opener's when there is no handle).
    grip: Entity,
    /// Where the hand holds, in the grip link's frame.
    point: nalgebra::Point3<f64>,
    current: f64,
}

impl<'w> Door<'w> {
    fn of(w: &'w World, container: &str, target: f64) -> Result<Door<'w>, PredicateError> {
        let c = containers::container(w, container)?;
        let (Some(joint), Some(opener)) = (c.joint.clone(), c.opener.clone()) else {
            return Err(PredicateError::NotContainer(format!(
                "`{container}` does not open: no joint of its model moves it or a door of it"
            )));
        };
        let Entity::Link(index, _) = w.resolve(&c.name)? else {
            unreachable!("a container is a link");
        };
        let env = w.objects().nth(index).expect("object index");
        let art = env.articulation().expect("a link's model");
        let model = art.model();
        let k = model.joint(&joint)?;
        model
            .check_value(k, target)
            .map_err(|e| e.about(env.name()))?;
        let Entity::Link(_, opener_link) = w.resolve(&opener)? else {
            unreachable!("what opens a container is a link");
        };
        let moving = (0..model.links().len())
            .filter(|&l| model.is_below(l, opener_link))
            .collect();
        let grip = w.resolve(c.handle.as_deref().unwrap_or(&opener))?;
        let point = w
            .entity_pose(grip)
            .isometry()
            .inverse_transform_point(&grip_point(w, &c, grip).into());
        Ok(Door {
            env,
            art,
            index,
            current: art.state()[k],
            container: c,
            joint,
            opener,
            moving,
            grip,
            point,
        })
    }

    /// The handle's world pose with the joint at `v` (forward kinematics only).
    fn grip_pose(&self, v: f64) -> Result<Pose, PredicateError> {
        let Entity::Link(_, l) = self.grip else {
            unreachable!("a handle is a link");
        };
        let a = self.art.with_joints(&[(self.joint.as_str(), v)])?;
        Ok(self.env.pose().compose(&a.link_poses()[l]))
    }

    /// The world with the joint at `v`, what stands inside moved with it.
    fn world_at(&self, w: &World, v: f64, params: &MotionParams) -> Result<World, PredicateError> {
        predicates::set_joints(
            w,
            self.env.name(),
            &[(self.joint.as_str(), v)],
            &params.contact,
        )
    }

    /// The hand's pose on the handle where the joint is now: against the pull of opening
    /// from closed, kept on the handle wherever the joint is; fingers across a horizontal
    /// bar.
    fn hold(&self, w: &World, arm: &Arm) -> Result<Pose, PredicateError> {
        let now = self.grip_pose(self.current)?;
        let point = now.isometry() * self.point;
        let local = self.point;
        let (closed, open) = self
            .container
            .travel
            .unwrap_or((self.current, self.current + 1.0));
        let at_closed = self.grip_pose(closed)?;
        let ahead = self.grip_pose(closed + (open - closed).signum() * 1e-3)?;
        let (p0, p1) = (at_closed.isometry() * local, ahead.isometry() * local);
        let pull = Vector3::new(p1.x - p0.x, p1.y - p0.y, 0.0);
        let against = if pull.norm() > 1e-9 {
            -pull.normalize()
        } else {
            Vector3::x()
        };
        let turned = now.isometry().rotation * at_closed.isometry().rotation.inverse() * against;
        let approach = Vector3::new(turned.x, turned.y, 0.0).normalize();
        let (lo, hi) = w.entity_aabb(self.grip);
        let up = if (hi[0] - lo[0]).max(hi[1] - lo[1]) > hi[2] - lo[2] {
            Vector3::z().cross(&approach).normalize()
        } else {
            Vector3::z()
        };
        Ok(Pose::from_isometry(nalgebra::Isometry3::from_parts(
            nalgebra::Translation3::new(point.x, point.y, point.z),
            hand_rotation(approach, up, (arm.approach, arm.up)),
        )))
    }

    /// The hand's pose with the joint at `v`: `hold` carried with the handle.
    fn hand_at(&self, hold: &Pose, v: f64) -> Result<Pose, PredicateError> {
        let (now, then) = (self.grip_pose(self.current)?, self.grip_pose(v)?);
        Ok(Pose::from_isometry(
            then.isometry() * now.isometry().inverse() * hold.isometry(),
        ))
    }

    /// How many samples keep the hold's moves between them within `step` metres.
    fn samples(&self, target: f64, step: f64) -> Result<usize, PredicateError> {
        if !(step.is_finite() && step > 0.0) {
            return Err(PredicateError::BadParameter(format!(
                "motion step is {step}; it must be a positive number of metres"
            )));
        }
        const PIECES: usize = 8;
        let mut length = 0.0;
        let mut prev = self.grip_pose(self.current)?.isometry() * self.point;
        for i in 1..=PIECES {
            let v = self.current + (target - self.current) * i as f64 / PIECES as f64;
            let p = self.grip_pose(v)?.isometry() * self.point;
            length += (p - prev).norm();
            prev = p;
        }
        Ok(((length / step).ceil() as usize).max(1))
    }

    /// What rides in it: the objects the move to the target carries along.
    fn riders(
        &self,
        w: &World,
        target: f64,
        params: &MotionParams,
    ) -> Result<Vec<usize>, PredicateError> {
        let end = self.world_at(w, target, params)?;
        Ok(end
            .objects()
            .enumerate()
            .filter(|(j, o)| {
                o.articulation().is_none()
                    && w.objects().nth(*j).is_some_and(|b| b.pose() != o.pose())
            })
            .map(|(j, _)| j)
            .collect())
    }

    /// What the moving links and the riders touch in `wi` but their own model and the arm.
    fn hits(
        &self,
        wi: &World,
        puller: &Puller,
        riders: &[usize],
        params: &MotionParams,
    ) -> Vec<String> {
        let mut skip: Vec<Entity> = puller
            .links
            .iter()
            .map(|&l| Entity::Link(puller.index, l))
            .collect();
        skip.extend(riders.iter().map(|&j| Entity::Object(j)));
        let sweep = Sweep::new(wi, &[self.index], &skip, params.contact);
        let mut parts: Vec<usize> = self
            .moving
            .iter()
            .flat_map(|&l| sweep.scene.entity_parts(Entity::Link(self.index, l)))
            .collect();
        for &j in riders {
            parts.extend(sweep.scene.object_parts(j));
        }
        names(wi, &sweep.hits(&sweep.shapes_of(parts)))
    }
}

/// The robot's side: the arm that pulls, its chain and links.
struct Puller<'w> {
    robot: &'w Object,
    index: usize,
    arm: Arm,
    chain: Chain,
    base: Pose,
    /// The links the arm moves.
    links: Vec<usize>,
    start: Vec<f64>,
    state: Vec<f64>,
    carried: Vec<String>,
    params: MotionParams,
}

impl<'w> Puller<'w> {
    fn of(
        w: &'w World,
        robot: &str,
        arm: &str,
        params: &MotionParams,
    ) -> Result<Puller<'w>, PredicateError> {
        let (index, o, a) = predicates::robot(w, robot)?;
        let arm = a.arm(arm).map_err(|e| e.about(robot))?.clone();
        let (chain, base) = arm_chain(o, a, &arm, params.reach.include_torso)
            .or_else(|_| arm_chain(o, a, &arm, false))?;
        let model = a.model();
        let first = model.joints()[chain.joints[0]].child;
        let links = (0..model.links().len())
            .filter(|&l| model.is_below(l, first))
            .collect();
        Ok(Puller {
            robot: o,
            index,
            start: chain.joints.iter().map(|&j| a.state()[j]).collect(),
            state: a.state().to_vec(),
            carried: w.attached_to(robot),
            arm,
            chain,
            base,
            links,
            params: *params,
        })
    }

    fn model(&self) -> &crate::robot::Model {
        self.robot.model().expect("a robot has a model")
    }

    /// The arm's joints holding the hand on the handle with the joint at `v`, from `q` with
    /// the joint at `from`; where IK from there misses or jumps, through samples halfway.
    fn follow(
        &self,
        door: &Door,
        hold: &Pose,
        from: f64,
        v: f64,
        q: &[f64],
        check_jump: bool,
    ) -> Result<Result<Vec<f64>, Why>, PredicateError> {
        let mut pending = vec![v];
        let mut at = (from, q.to_vec());
        while let Some(&t) = pending.last() {
            match self.solve(&door.hand_at(hold, t)?, &at.1, check_jump)? {
                Ok(q1) => {
                    at = (t, q1);
                    pending.pop();
                }
                Err(why) if pending.len() > MAX_HALVINGS => return Ok(Err(why)),
                Err(_) => pending.push((at.0 + t) / 2.0),
            }
        }
        Ok(Ok(at.1))
    }

    /// IK for the hand at `tcp` from `start`, whole turns of continuous joints undone.
    fn solve(
        &self,
        tcp: &Pose,
        start: &[f64],
        check_jump: bool,
    ) -> Result<Result<Vec<f64>, Why>, PredicateError> {
        let model = self.model();
        let target = self.arm.tool_target(tcp);
        let mut r = solve_ik(
            model,
            &self.chain,
            &self.base,
            &target,
            &self.state,
            start,
            &self.params.reach.ik,
        )?;
        for (m, &j) in self.chain.joints.iter().enumerate() {
            if model.joints()[j].kind == JointKind::Continuous {
                let d = r.q[m] - start[m];
                r.q[m] = start[m] + (d + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                    - std::f64::consts::PI;
            }
        }
        if !r.success {
            return Ok(Err(Why::Miss(*tcp, r.position_error)));
        }
        let jump =
            r.q.iter()
                .zip(start)
                .map(|(x, y)| (x - y).abs())
                .fold(0.0, f64::max);
        if check_jump && jump > self.params.max_joint_step {
            return Ok(Err(Why::Jump(jump)));
        }
        Ok(Ok(r.q))
    }

    /// What the arm's links touch in `wi` at `state` but the handle and what the robot
    /// carries.
    fn hits(
        &self,
        wi: &World,
        grip: Entity,
        state: &[f64],
        params: &MotionParams,
    ) -> Result<Vec<String>, PredicateError> {
        let mut skip = vec![grip];
        for o in &self.carried {
            skip.push(wi.resolve(o)?);
        }
        let sweep = Sweep::new(wi, &[self.index], &skip, params.contact);
        let placed: Placed = predicates::links_at(self.robot, self.model(), &self.links, state);
        Ok(names(wi, &sweep.hits(&placed)))
    }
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
