//! The checks of a location's candidates, one definition each: its name (the Scheme spec and
//! the relational goal's key), what it checks, the reason a candidate failing it is turned
//! down with, and the sentence `explain` lists it by. Adding a validator is one variant and
//! one arm in each `match` here; `lib/designators.scm` has its goal and its printed query
//! side by side in one table, keyed by [`Validator::name`].

use crate::motion::{self, PathParams, Route};
use crate::physics::StabilityParams;
use crate::predicates::{self, BlockingParams, PredicateError, ReachParams, VisibilityParams};
use crate::render::{Camera, Intrinsics};
use crate::world::{Pose, World};

/// One check of a candidate, made in the world with the placed object at the candidate.
#[derive(Clone, Debug, PartialEq)]
pub enum Validator {
    /// The object stays put (`stable`).
    Stable(String),
    /// The object is visible from the robot's camera.
    Visible(String),
    /// An arm of the robot can grasp the object (`reachable`): what the robot holds in an
    /// arm, that arm; anything else, an arm holding nothing once the placed object is put
    /// down.
    Reachable(String),
    /// This arm of the robot (the second name) can grasp the object (the first).
    ReachableBy(String, String),
    /// A free arm of the robot can take the object, its pick motions free
    /// ([`motion::pickable`]): asked where the object is inside a container.
    Pickable(String),
    /// A free arm of the robot (or this one) moves the container's joint to the target
    /// with its hand on the handle ([`motion::opens`]): where to stand to open or close it.
    Opens {
        /// The container.
        container: String,
        /// The joint value it opens (or closes) to.
        target: f64,
        /// The arm that must do it; any free arm when `None`.
        arm: Option<String>,
    },
    /// The placed object is not among the object's occluders.
    NotOccluding(String),
    /// The placed object blocks no grasp of the object (`blocking`).
    NotBlocking(String),
    /// The placed object (a robot) touches nothing but what it stands on
    /// ([`predicates::collisions`], the test `navigating` applies).
    CollisionFree,
    /// The robot's camera, turned towards the object (when it has a head), sees it.
    Seen(String),
    /// The placed robot's base can drive to the candidate from this pose, where it stood
    /// when the designator was planned, with what it holds ([`motion::base_path`], the path
    /// `navigating` drives).
    Drivable(Pose),
}

/// The parameters the validators check with (a session's, in Scheme).
#[derive(Clone, Debug, PartialEq)]
pub struct Checks {
    /// `stable`, and contact for `collision-free` and `blocking`.
    pub physics: StabilityParams,
    /// `reachable` and `blocking`.
    pub reach: ReachParams,
    /// IK solutions per arm and grasp that `blocking` checks.
    pub blocking_solutions: usize,
    /// The robot camera's intrinsics.
    pub camera: Intrinsics,
    /// `visible` and `occluders`.
    pub visibility: VisibilityParams,
}

impl Default for Checks {
    fn default() -> Self {
        Checks {
            physics: StabilityParams::default(),
            reach: ReachParams::default(),
            blocking_solutions: BlockingParams::default().solutions,
            camera: Intrinsics::default(),
            visibility: VisibilityParams::default(),
        }
    }
}

impl Checks {
    /// The arm motions' parameters: their defaults, reaching as `reachable` reaches (the
    /// torso too, as picking up does) and touching as `collision-free` touches.
    pub fn motion(&self) -> motion::MotionParams {
        motion::MotionParams {
            reach: ReachParams {
                include_torso: true,
                ..self.reach
            },
            contact: self.physics.contact,
            ..motion::MotionParams::default()
        }
    }

    /// The base path's parameters: its defaults, touching as `collision-free` touches.
    pub fn path(&self) -> PathParams {
        PathParams {
            contact: self.physics.contact,
            ..PathParams::default()
        }
    }
}

/// What a check needs besides the world: the robot, the placed object, the parameters.
pub struct Context<'a> {
    /// The robot the plan is for.
    pub robot: Option<&'a str>,
    /// The object placed at the candidate.
    pub placed: Option<&'a str>,
    /// Whether the plan looks through the robot's camera.
    pub camera: bool,
    /// The parameters.
    pub checks: &'a Checks,
}

impl Context<'_> {
    fn robot(&self) -> Result<&str, PredicateError> {
        self.robot.ok_or_else(|| {
            PredicateError::BadParameter("the designator's checks need a robot".into())
        })
    }

    fn placed(&self) -> Result<&str, PredicateError> {
        self.placed.ok_or_else(|| {
            PredicateError::BadParameter("the designator's checks need an object placed".into())
        })
    }

    fn view(&self, w: &World) -> Result<Camera, PredicateError> {
        if !self.camera {
            return Err(PredicateError::BadParameter(
                "the designator's checks need a robot camera".into(),
            ));
        }
        predicates::robot_camera(w, self.robot()?, self.checks.camera)
    }
}

impl Validator {
    /// Its name: `stable`, `visible`, `reachable`, `not-occluding`, `not-blocking`,
    /// `collision-free`, `seen` (the key of its Scheme spec and goal).
    pub fn name(&self) -> &'static str {
        match self {
            Validator::Stable(_) => "stable",
            Validator::Visible(_) => "visible",
            Validator::Reachable(_) => "reachable",
            Validator::ReachableBy(..) => "reachable-by-arm",
            Validator::Pickable(_) => "pickable",
            Validator::Opens { .. } => "opens",
            Validator::NotOccluding(_) => "not-occluding",
            Validator::NotBlocking(_) => "not-blocking",
            Validator::CollisionFree => "collision-free",
            Validator::Seen(_) => "seen",
            Validator::Drivable(_) => "drivable",
        }
    }

    /// Whether it costs far more than the others (a base path's search): run after them,
    /// never beside them.
    pub fn is_dear(&self) -> bool {
        matches!(
            self,
            Validator::Drivable(_) | Validator::Pickable(_) | Validator::Opens { .. }
        )
    }

    /// The names it is about: the object checked (none for `collision-free` and
    /// `drivable`, which are about the placed object), and the arm for `reachable-by-arm`
    /// (and `opens`, when it names one; its target is a number, not a name).
    pub fn arguments(&self) -> Vec<&str> {
        match self {
            Validator::CollisionFree | Validator::Drivable(_) => Vec::new(),
            Validator::Stable(o)
            | Validator::Visible(o)
            | Validator::Reachable(o)
            | Validator::Pickable(o)
            | Validator::NotOccluding(o)
            | Validator::NotBlocking(o)
            | Validator::Seen(o) => vec![o],
            Validator::ReachableBy(o, arm) => vec![o, arm],
            Validator::Opens { container, arm, .. } => std::iter::once(container.as_str())
                .chain(arm.as_deref())
                .collect(),
        }
    }

    /// Why a candidate failing this check was turned down: `unstable`, `hid mondamin`, ...
    pub fn reason(&self) -> String {
        match self {
            Validator::Stable(_) => "unstable".to_string(),
            Validator::Visible(o) => format!("hid {o}"),
            Validator::Reachable(o) => format!("left {o} out of reach"),
            Validator::ReachableBy(o, arm) => format!("left {o} out of the {arm} arm's reach"),
            Validator::Pickable(o) => format!("could not pick up {o}"),
            Validator::Opens {
                container, target, ..
            } => format!("could not move {container} to {target:.3}"),
            Validator::NotOccluding(o) => format!("occluded {o}"),
            Validator::NotBlocking(o) => format!("blocked a grasp of {o}"),
            Validator::CollisionFree => "in collision".to_string(),
            Validator::Seen(o) => format!("could not see {o}"),
            Validator::Drivable(_) => "no path to it".to_string(),
        }
    }

    /// What it asks, as `explain` lists the checks: `cup-1 stays put`, `mondamin visible`.
    pub fn describe(&self) -> String {
        match self {
            Validator::Stable(o) => format!("{o} stays put"),
            Validator::Visible(o) => format!("{o} visible"),
            Validator::Reachable(o) => format!("{o} in reach"),
            Validator::ReachableBy(o, arm) => format!("{o} in reach of the {arm} arm"),
            Validator::Pickable(o) => format!("{o} picked up with its motions free"),
            Validator::Opens {
                container,
                target,
                arm,
            } => match arm {
                Some(arm) => format!("the {arm} arm moves {container} to {target:.3}"),
                None => format!("a free arm moves {container} to {target:.3}"),
            },
            Validator::NotOccluding(o) => format!("{o} not occluded"),
            Validator::NotBlocking(o) => format!("no grasp of {o} blocked"),
            Validator::CollisionFree => "touching nothing but what it stands on".into(),
            Validator::Seen(o) => format!("{o} seen when looked at"),
            Validator::Drivable(p) => {
                let [x, y, _] = p.xyz();
                format!("a base path from ({x:.2} {y:.2})")
            }
        }
    }

    /// Whether the world `w` (the placed object at the candidate) passes the check.
    pub fn passes(&self, w: &World, ctx: &Context) -> Result<bool, PredicateError> {
        let c = ctx.checks;
        Ok(match self {
            Validator::Stable(o) => predicates::stable(w, o, &c.physics)?,
            Validator::Reachable(o) => {
                // The object placed is let go of there: its hand is free to take the others.
                let robot = ctx.robot()?;
                match ctx.placed {
                    Some(p) if p != robot && p != o => {
                        predicates::reachable(&w.detach(p)?, robot, o, None, &c.reach)?
                    }
                    _ => predicates::reachable(w, robot, o, None, &c.reach)?,
                }
            }
            Validator::ReachableBy(o, arm) => {
                predicates::reachable(w, ctx.robot()?, o, Some(arm), &c.reach)?
            }
            Validator::Pickable(o) => motion::pickable(w, ctx.robot()?, o, &c.motion())?,
            Validator::Opens {
                container,
                target,
                arm,
            } => motion::opens(
                w,
                ctx.robot()?,
                arm.as_deref(),
                container,
                *target,
                &c.motion(),
            )?,
            Validator::Visible(o) => predicates::visible(w, &ctx.view(w)?, o, &c.visibility)?,
            Validator::Seen(o) => {
                // Turned towards it when the robot has a head to turn.
                let robot = ctx.robot()?;
                let turned = if predicates::can_aim(w, robot)? {
                    predicates::look_at(w, robot, predicates::target_point(w, o)?, None)?
                } else {
                    w.clone()
                };
                predicates::visible(&turned, &ctx.view(&turned)?, o, &c.visibility)?
            }
            Validator::NotOccluding(o) => {
                let placed = ctx.placed()?;
                !predicates::occluders(w, &ctx.view(w)?, o, &c.visibility)?
                    .iter()
                    .any(|x| x == placed)
            }
            Validator::NotBlocking(o) => {
                let params = BlockingParams {
                    reach: c.reach,
                    solutions: c.blocking_solutions,
                    contact: c.physics.contact,
                };
                let placed = ctx.placed()?;
                !predicates::blocking(w, ctx.robot()?, o, &params)?
                    .iter()
                    .any(|x| x == placed)
            }
            Validator::CollisionFree => {
                predicates::collisions(w, ctx.placed()?, &c.physics.contact)?.is_empty()
            }
            Validator::Drivable(start) => {
                let robot = ctx.placed()?;
                let goal = w.pose(robot)?;
                // Back where it stood; what it holds rides back with it.
                let from = w.move_object(robot, *start)?;
                let carried = from.attached_to(robot);
                matches!(
                    motion::base_path(&from, robot, &goal, &carried, &c.path())?,
                    Route::Found(_)
                )
            }
        })
    }
}
