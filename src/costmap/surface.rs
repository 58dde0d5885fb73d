//! Top surfaces of supports and the `pose-on` sampler (the paper's `randomPoseOn`).
//!
//! A support's **top surface** is the set of points `(x, y)` inside its bounds where the
//! support's highest point under `(x, y)` lies within [`PoseOnOptions::surface_tolerance`]
//! of its overall top: the flat top of a counter, a table or a plate; not the hole of a
//! sink, not the floor between a table's legs. Candidates are drawn uniformly over the
//! support's bounds and kept when a ray cast straight down hits that surface.
//!
//! A candidate's height comes from the bounding boxes, as in the paper: the object's lowest
//! point (at the candidate orientation) sits [`PoseOnOptions::gap`] above the support's top.

use parry3d::math::Vector as PVec;
use parry3d::query::Ray;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

use crate::physics::CollisionScene;
use crate::predicates::PredicateError;
use crate::world::{Entity, Pose, World};

/// How candidate orientations are chosen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum YawMode {
    /// Keep the object's current orientation (the default: mugs, plates and bottles are
    /// round, and a placed object keeps the grasp it was carried in).
    Keep,
    /// The object's current orientation turned by a uniform random yaw about world z.
    Random,
    /// Upright, turned to this yaw (radians about world z).
    Fixed(f64),
    /// Upright, the object's x axis turned towards this point of the plane.
    Facing(f64, f64),
}

impl YawMode {
    /// The rotation of a sample at `(x, y)`: `current` is the object's orientation now,
    /// `random` a uniform number in `[0, 1)` (used by [`YawMode::Random`] only).
    pub fn rotation(
        &self,
        current: nalgebra::UnitQuaternion<f64>,
        x: f64,
        y: f64,
        random: f64,
    ) -> nalgebra::UnitQuaternion<f64> {
        let about_z =
            |a: f64| nalgebra::UnitQuaternion::from_axis_angle(&nalgebra::Vector3::z_axis(), a);
        match *self {
            YawMode::Keep => current,
            YawMode::Random => about_z(random * std::f64::consts::TAU) * current,
            YawMode::Fixed(a) => about_z(a),
            YawMode::Facing(tx, ty) => about_z((ty - y).atan2(tx - x)),
        }
    }

    /// Checks the numbers; the message names the bad one.
    pub fn validate(&self) -> Result<(), String> {
        match *self {
            YawMode::Fixed(a) if !a.is_finite() => {
                Err(format!("yaw is {a}; it must be a finite angle in radians"))
            }
            YawMode::Facing(x, y) if !(x.is_finite() && y.is_finite()) => Err(format!(
                "the point to face is ({x} {y}); it must be finite, metres"
            )),
            _ => Ok(()),
        }
    }
}

/// Options of the pose-on sampler.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseOnOptions {
    /// Seed of the sampler's random stream; the same seed gives the same poses.
    pub seed: u64,
    /// Orientation of the candidates.
    pub yaw: YawMode,
    /// Clearance between the object's lowest point and the support's top, metres (default
    /// `0.0001`, the placement gap of the notes).
    pub gap: f64,
    /// How far below the support's top a point may lie and still be top surface, metres
    /// (default `0.01`).
    pub surface_tolerance: f64,
    /// Rejected draws allowed in a row before the support is declared to have no top
    /// surface (default `10000`).
    pub max_misses: usize,
}

impl Default for PoseOnOptions {
    fn default() -> Self {
        PoseOnOptions {
            seed: 0,
            yaw: YawMode::Keep,
            gap: 1e-4,
            surface_tolerance: 0.01,
            max_misses: 10_000,
        }
    }
}

/// The top surface of one support (an object or a link) in one world.
#[derive(Clone, Debug)]
pub struct TopSurface {
    /// The support.
    pub support: Entity,
    /// Its parts in the world's collision scene.
    parts: Vec<usize>,
    /// World-frame x range of the support's bounds, metres.
    pub x: (f64, f64),
    /// World-frame y range of the support's bounds, metres.
    pub y: (f64, f64),
    /// Height of the support's top, metres.
    pub top: f64,
}

impl TopSurface {
    /// The top surface of the object called `support`.
    pub fn of(world: &World, support: &str) -> Result<TopSurface, PredicateError> {
        let e = world.resolve(support)?;
        // Bounds in f64, so a plate's top at 0.77 is 0.77 and not 0.76999998.
        let (lo, hi) = world.entity_aabb(e);
        Ok(TopSurface {
            support: e,
            parts: CollisionScene::of(world).entity_parts(e),
            x: (lo[0], hi[0]),
            y: (lo[1], hi[1]),
            top: hi[2],
        })
    }

    /// Height of the support under `(x, y)` if that point is on its top surface.
    pub fn height_at(&self, world: &World, x: f64, y: f64, tolerance: f64) -> Option<f64> {
        let scene = CollisionScene::of(world);
        let start = self.top + 0.05;
        let ray = Ray::new(
            PVec::new(x as f32, y as f32, start as f32),
            PVec::new(0.0, 0.0, -1.0),
        );
        let max = (0.05 + tolerance) as f32;
        let hit = self
            .parts
            .iter()
            .flat_map(|&p| scene.parts[p].shapes.iter())
            .filter_map(|(shape, pose)| shape.cast_ray(pose, &ray, max, true))
            .fold(None, |best: Option<f32>, t| {
                Some(best.map_or(t, |b| b.min(t)))
            })?;
        let z = start - hit as f64;
        (z >= self.top - tolerance).then_some(z)
    }
}

/// An infinite, seeded stream of poses for `object` on `support`'s top surface.
#[derive(Clone, Debug)]
pub struct PoseOnSampler {
    world: World,
    surface: TopSurface,
    object: String,
    support_name: String,
    base_rotation: nalgebra::UnitQuaternion<f64>,
    /// Height of the object's lowest point relative to its origin, at `base_rotation` and
    /// any turn of it about world z (which leaves heights alone).
    fixed_base: f64,
    options: PoseOnOptions,
    rng: Pcg64,
    drawn: u64,
}

impl PoseOnSampler {
    /// A sampler over `world` (a snapshot: later worlds do not change it).
    ///
    /// Fails when either name is unknown, when support and object are the same, or when an
    /// option is out of range.
    pub fn new(
        world: &World,
        support: &str,
        object: &str,
        options: PoseOnOptions,
    ) -> Result<Self, PredicateError> {
        let obj = world.object(object)?;
        check_request(world, support, object, &options)?;
        let surface = TopSurface::of(world, support)?;
        let base_rotation = obj.pose().isometry().rotation;
        let fixed_base = base_height(obj, upright_part(options.yaw, base_rotation));
        Ok(PoseOnSampler {
            world: world.clone(),
            surface,
            object: object.to_string(),
            support_name: support.to_string(),
            base_rotation,
            fixed_base,
            options,
            rng: Pcg64::seed_from_u64(options.seed),
            drawn: 0,
        })
    }

    /// Number of poses drawn so far.
    pub fn drawn(&self) -> u64 {
        self.drawn
    }

    /// The next candidate pose. Fails only when `max_misses` draws in a row miss the top
    /// surface (the support has none, e.g. a sphere).
    pub fn next_pose(&mut self) -> Result<Pose, PredicateError> {
        let s = &self.surface;
        for _ in 0..self.options.max_misses.max(1) {
            let x = lerp(s.x, self.rng.random::<f64>());
            let y = lerp(s.y, self.rng.random::<f64>());
            if s.height_at(&self.world, x, y, self.options.surface_tolerance)
                .is_none()
            {
                continue;
            }
            let random = match self.options.yaw {
                YawMode::Random => self.rng.random::<f64>(),
                _ => 0.0,
            };
            let rotation = self.options.yaw.rotation(self.base_rotation, x, y, random);
            let base = self.fixed_base;
            let z = s.top + self.options.gap - base;
            self.drawn += 1;
            return Ok(Pose::from_isometry(nalgebra::Isometry3::from_parts(
                nalgebra::Translation3::new(x, y, z),
                rotation,
            )));
        }
        Err(PredicateError::BadParameter(format!(
            "`{}` has no top surface to place `{}` on: {} draws over its bounds all missed it",
            self.support_name, self.object, self.options.max_misses
        )))
    }
}

/// The rotation whose heights a yaw mode's samples share: the current orientation for
/// `Keep` and `Random` (a turn about z keeps heights), upright otherwise.
pub(crate) fn upright_part(
    yaw: YawMode,
    current: nalgebra::UnitQuaternion<f64>,
) -> nalgebra::UnitQuaternion<f64> {
    match yaw {
        YawMode::Keep | YawMode::Random => current,
        _ => nalgebra::UnitQuaternion::identity(),
    }
}

/// Height of `object`'s lowest point relative to its origin when turned by `rotation`.
pub(crate) fn base_height(
    object: &crate::world::Object,
    rotation: nalgebra::UnitQuaternion<f64>,
) -> f64 {
    let oriented = Pose::from_isometry(nalgebra::Isometry3::from_parts(
        nalgebra::Translation3::identity(),
        rotation,
    ));
    object.aabb_at(&oriented).0[2]
}

/// The checks a sampler and [`is_pose_on`] make of what they are asked: another object
/// as the support, a gap and a tolerance of metres >= 0, a valid yaw mode.
fn check_request(
    world: &World,
    support: &str,
    object: &str,
    options: &PoseOnOptions,
) -> Result<(), PredicateError> {
    if world.resolve(support)? == world.resolve(object)? {
        return Err(PredicateError::BadParameter(format!(
            "cannot place `{object}` on itself; name another object as the support"
        )));
    }
    if !(options.gap.is_finite() && options.gap >= 0.0) {
        return Err(PredicateError::BadParameter(format!(
            "gap is {}; it must be a finite number of metres >= 0",
            options.gap
        )));
    }
    if !(options.surface_tolerance.is_finite() && options.surface_tolerance >= 0.0) {
        return Err(PredicateError::BadParameter(format!(
            "surface tolerance is {}; it must be a finite number of metres >= 0",
            options.surface_tolerance
        )));
    }
    options
        .yaw
        .validate()
        .map_err(PredicateError::BadParameter)?;
    Ok(())
}

/// Is `pose` a pose the sampler could have drawn for `object` on `support`: above the top
/// surface, with the object's lowest point within `options.surface_tolerance` of
/// `top + gap`? (Orientation is not checked.)
pub fn is_pose_on(
    world: &World,
    support: &str,
    object: &str,
    pose: &Pose,
    options: &PoseOnOptions,
) -> Result<bool, PredicateError> {
    let obj = world.object(object)?;
    check_request(world, support, object, options)?;
    let surface = TopSurface::of(world, support)?;
    let [x, y, _] = pose.xyz();
    if surface
        .height_at(world, x, y, options.surface_tolerance)
        .is_none()
    {
        return Ok(false);
    }
    let (lo, _) = obj.aabb_at(pose);
    Ok((lo[2] - (surface.top + options.gap)).abs() <= options.surface_tolerance)
}

fn lerp((lo, hi): (f64, f64), t: f64) -> f64 {
    lo + (hi - lo) * t
}
