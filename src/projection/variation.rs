//! How a plan's belief state varies from world to world: Gaussian noise on object poses,
//! objects that are there only with a probability, a robot's start somewhere in a region.
//! Each is applied with its own random stream, seeded from the world's seed and its place
//! in the list, so a world is the same whoever projects it and however many do.

use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

use crate::physics::{CollisionScene, ContactParams};
use crate::world::{Pose, World};

/// One way the world varies.
#[derive(Clone, Debug, PartialEq)]
pub enum Variation {
    /// Gaussian noise on the pose of `object`, or of every free object ([`free_objects`]:
    /// movable and not held) when `None`: σ metres in x and in y, σ radians in yaw.
    PoseNoise {
        /// The object, or every free object.
        object: Option<String>,
        /// σ of x and of y, metres.
        sigma: f64,
        /// σ of the yaw, radians.
        sigma_yaw: f64,
    },
    /// `object` is there with this probability, else it is taken out of the world.
    Present {
        /// The object.
        object: String,
        /// Between 0 and 1.
        probability: f64,
    },
    /// The robot's base starts uniformly in the rectangle from `lo` to `hi` (x, y; metres),
    /// its yaw as it was; a start where the robot would touch anything but the floor is
    /// drawn again, up to [`START_TRIES`] times.
    StartRegion {
        /// The robot.
        robot: String,
        /// The rectangle's corner with the smaller x and y.
        lo: [f64; 2],
        /// Its other corner.
        hi: [f64; 2],
    },
}

/// What the variations of one world drew: each quantity (`cup-1 dx`, `mondamin present`,
/// `pr2 x`) with its value, and where each object they moved starts (x, y).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Varied {
    /// Name and value, in the order drawn.
    pub quantities: Vec<(String, f64)>,
    /// Object and its start (x, y), metres.
    pub placed: Vec<(String, [f64; 2])>,
}

/// How many starts a [`Variation::StartRegion`] draws before the world is invalid.
pub const START_TRIES: usize = 50;

/// How deep one object may lie inside another after a variation, metres: deeper, the
/// world is invalid (objects resting on each other touch at about 0).
pub const MAX_PENETRATION: f64 = 0.005;

/// How far beyond everything the world held before a varied object may be, metres.
pub const MAP_MARGIN: f64 = 0.5;

/// Why a varied world cannot be projected.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum VariationError {
    /// The variation itself is wrong (an unknown object, a negative σ): a mistake in the plan.
    #[error("{0}")]
    Bad(String),
    /// This world came out invalid (objects inside each other, one off the map): an
    /// outcome of its own, `invalid-world`.
    #[error("invalid world: {0}")]
    Invalid(String),
}

/// The random stream of variation `index` in the world with seed `world_seed`.
fn stream(world_seed: u64, index: usize) -> Pcg64 {
    Pcg64::seed_from_u64(splitmix(world_seed ^ splitmix(index as u64 + 0x5EED)))
}

/// SplitMix64's finaliser: nearby inputs, unrelated outputs.
pub fn splitmix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The seed of world `index` of a projection run with seed `run_seed`: below 2^62, so
/// Scheme holds it as a plain integer.
pub fn world_seed(run_seed: u64, index: usize) -> u64 {
    splitmix(run_seed ^ splitmix(index as u64)) >> 2
}

/// The seed a `(custom PROC)` variation at `index` of the list gets in world `world_seed`.
pub fn custom_seed(world_seed: u64, index: usize) -> u64 {
    splitmix(world_seed ^ splitmix(index as u64 + 0xC057)) >> 2
}

/// A standard normal draw (Box-Muller).
fn normal(rng: &mut Pcg64) -> f64 {
    let u: f64 = 1.0 - rng.random::<f64>();
    let v: f64 = rng.random::<f64>();
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}

impl Variation {
    /// Checks the variation against `w`: the objects it names exist (a robot for a start
    /// region), σ and probabilities in range, the region not empty.
    pub fn check(&self, w: &World) -> Result<(), VariationError> {
        let exists = |o: &str| {
            w.object(o)
                .map(|_| ())
                .map_err(|e| VariationError::Bad(e.to_string()))
        };
        match self {
            Variation::PoseNoise {
                object,
                sigma,
                sigma_yaw,
            } => {
                if let Some(o) = object {
                    exists(o)?;
                }
                for (what, v) in [("σ", sigma), ("yaw σ", sigma_yaw)] {
                    if !v.is_finite() || *v < 0.0 {
                        return Err(VariationError::Bad(format!(
                            "pose-noise: {what} must be 0 or more (metres for x and y, radians for yaw), got {v}"
                        )));
                    }
                }
            }
            Variation::Present {
                object,
                probability,
            } => {
                exists(object)?;
                if !(0.0..=1.0).contains(probability) {
                    return Err(VariationError::Bad(format!(
                        "present: the probability must be between 0 and 1, got {probability}"
                    )));
                }
            }
            Variation::StartRegion { robot, lo, hi } => {
                exists(robot)?;
                if w.object(robot)
                    .ok()
                    .and_then(|o| o.articulation())
                    .is_none()
                {
                    return Err(VariationError::Bad(format!(
                        "start-region: `{robot}` is no robot (it has no joints to drive)"
                    )));
                }
                if !(lo.iter().chain(hi).all(|v| v.is_finite()) && lo[0] <= hi[0] && lo[1] <= hi[1])
                {
                    return Err(VariationError::Bad(format!(
                        "start-region: the region runs from its smaller corner to its larger, (x0 y0) to (x1 y1) with x0 <= x1 and y0 <= y1; got ({} {}) to ({} {})",
                        lo[0], lo[1], hi[0], hi[1]
                    )));
                }
            }
        }
        Ok(())
    }

    /// `w` varied as world `world_seed` has it, this being variation `index` of the list.
    pub fn apply(&self, w: &World, world_seed: u64, index: usize) -> Result<World, VariationError> {
        self.apply_noting(w, world_seed, index, &mut Varied::default())
    }

    /// [`Variation::apply`], noting what it drew in `varied`.
    pub fn apply_noting(
        &self,
        w: &World,
        world_seed: u64,
        index: usize,
        varied: &mut Varied,
    ) -> Result<World, VariationError> {
        self.check(w)?;
        let mut rng = stream(world_seed, index);
        let bad = |e: crate::world::WorldError| VariationError::Bad(e.to_string());
        match self {
            Variation::PoseNoise {
                object,
                sigma,
                sigma_yaw,
            } => {
                let names: Vec<String> = match object {
                    Some(o) => vec![o.clone()],
                    None => free_objects(w),
                };
                let mut out = w.clone();
                for o in names {
                    let p = out.pose(&o).map_err(bad)?;
                    let [x, y, z] = p.xyz();
                    let dx = sigma * normal(&mut rng);
                    let dy = sigma * normal(&mut rng);
                    let dyaw = sigma_yaw * normal(&mut rng);
                    // Turned about the vertical through its origin, then shifted.
                    let moved = Pose::from_xyz_yaw(0.0, 0.0, 0.0, dyaw)
                        .compose(&p.with_xyz(0.0, 0.0, 0.0))
                        .with_xyz(x + dx, y + dy, z);
                    out = out.move_object(&o, moved).map_err(bad)?;
                    varied.quantities.push((format!("{o} dx"), dx));
                    varied.quantities.push((format!("{o} dy"), dy));
                    varied.quantities.push((format!("{o} dyaw"), dyaw));
                    varied.placed.push((o.clone(), [x + dx, y + dy]));
                }
                Ok(out)
            }
            Variation::Present {
                object,
                probability,
            } => {
                let here = rng.random::<f64>() < *probability;
                varied
                    .quantities
                    .push((format!("{object} present"), if here { 1.0 } else { 0.0 }));
                if here {
                    Ok(w.clone())
                } else {
                    w.retract(object).map_err(bad)
                }
            }
            Variation::StartRegion { robot, lo, hi } => {
                let p = w.pose(robot).map_err(bad)?;
                let [_, _, z] = p.xyz();
                let params = ContactParams::default();
                for _ in 0..START_TRIES {
                    let x = lo[0] + (hi[0] - lo[0]) * rng.random::<f64>();
                    let y = lo[1] + (hi[1] - lo[1]) * rng.random::<f64>();
                    let at = p.with_xyz(x, y, z);
                    let moved = w.move_object(robot, at).map_err(bad)?;
                    let hit = crate::predicates::collisions(&moved, robot, &params)
                        .map_err(|e| VariationError::Bad(e.to_string()))?;
                    if hit.is_empty() {
                        varied.quantities.push((format!("{robot} x"), x));
                        varied.quantities.push((format!("{robot} y"), y));
                        varied.placed.push((robot.clone(), [x, y]));
                        return Ok(moved);
                    }
                }
                Err(VariationError::Invalid(format!(
                    "no start of `{robot}` in ({:.2} {:.2}) to ({:.2} {:.2}) touches nothing but the floor in {START_TRIES} tries",
                    lo[0], lo[1], hi[0], hi[1]
                )))
            }
        }
    }
}

/// The objects pose noise moves when it names none: those of a `movable` class (cups,
/// bottles, plates, ...; not the counter, the stove, a robot or a kitchen model), not held.
pub fn free_objects(w: &World) -> Vec<String> {
    w.objects()
        .filter(|o| o.articulation().is_none() && w.holder(o.name()).is_none())
        .filter(|o| w.is_a(o.name(), "movable").unwrap_or(false))
        .map(|o| o.name().to_string())
        .collect()
}

/// `w` varied by every variation in order, as world `world_seed` has it, then checked: no
/// object that moved lies more than [`MAX_PENETRATION`] inside another, nor beyond
/// [`MAP_MARGIN`] of everything the world held before.
pub fn vary(w: &World, variations: &[Variation], world_seed: u64) -> Result<World, VariationError> {
    let mut out = w.clone();
    for (k, v) in variations.iter().enumerate() {
        out = v.apply(&out, world_seed, k)?;
    }
    check_varied(w, &out)?;
    Ok(out)
}

/// Whether the objects `varied` moved against `before` stand clear of each other and on
/// the map.
pub fn check_varied(before: &World, varied: &World) -> Result<(), VariationError> {
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for o in before.objects() {
        let (a, b) = o.aabb();
        for k in 0..3 {
            lo[k] = lo[k].min(a[k] - MAP_MARGIN);
            hi[k] = hi[k].max(b[k] + MAP_MARGIN);
        }
    }
    let scene = CollisionScene::of(varied);
    let params = ContactParams::default();
    for o in varied.objects() {
        let name = o.name();
        let moved = match before.pose(name) {
            Ok(p) => p.distance(o.pose()) > 0.0 || p.angle_to(o.pose()) > 0.0,
            Err(_) => true,
        };
        if !moved {
            continue;
        }
        let (a, b) = o.aabb();
        let mid: [f64; 3] = std::array::from_fn(|k| (a[k] + b[k]) / 2.0);
        if (0..3).any(|k| mid[k] < lo[k] || mid[k] > hi[k]) {
            return Err(VariationError::Invalid(format!(
                "`{name}` at ({:.2} {:.2} {:.2}) is off the map (more than {MAP_MARGIN} m beyond everything the world held)",
                mid[0], mid[1], mid[2]
            )));
        }
        let mine = scene.entity_parts(varied.resolve(name).expect("an object of the world"));
        for x in crate::predicates::contacts(varied, name, &params)
            .map_err(|e| VariationError::Bad(e.to_string()))?
        {
            let theirs = scene.entity_parts(varied.resolve(&x).expect("a contact of the world"));
            if let Some(c) = scene.contact(&mine, &theirs, &params) {
                if c.distance < -MAX_PENETRATION {
                    return Err(VariationError::Invalid(format!(
                        "`{name}` lies {:.0} mm inside `{x}`",
                        -c.distance * 1000.0
                    )));
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod test {
    use super::*;
    use crate::world::kitchen_world;

    fn noise(object: Option<&str>, sigma: f64, sigma_yaw: f64) -> Variation {
        Variation::PoseNoise {
            object: object.map(str::to_string),
            sigma,
            sigma_yaw,
        }
    }

    #[test]
    fn a_world_is_the_same_for_its_seed_and_another_for_another() {
        let w = kitchen_world();
        let v = [noise(None, 0.02, 0.1)];
        let a = vary(&w, &v, 7).unwrap();
        let b = vary(&w, &v, 7).unwrap();
        let c = vary(&w, &v, 8).unwrap();
        let at = |w: &World, o: &str| w.pose(o).unwrap();
        assert_eq!(at(&a, "cup-1").xyz(), at(&b, "cup-1").xyz());
        assert_ne!(at(&a, "cup-1").xyz(), at(&c, "cup-1").xyz());
        // Movable things move, in x and y only; fixtures and the robot stay.
        let (p, q) = (at(&w, "cup-1"), at(&a, "cup-1"));
        assert!(p.distance(&q) > 0.0 && (p.xyz()[2] - q.xyz()[2]).abs() < 1e-12);
        for fixed in ["counter", "stove", "pr2"] {
            assert_eq!(at(&w, fixed).xyz(), at(&a, fixed).xyz(), "{fixed}");
        }
        assert!(!free_objects(&w).contains(&"counter".to_string()));
    }

    #[test]
    fn the_noise_has_the_sigma_asked() {
        let w = kitchen_world();
        let v = [noise(Some("cup-1"), 0.02, 0.0)];
        let x0 = w.pose("cup-1").unwrap().xyz()[0];
        let n = 400;
        let dx: Vec<f64> = (0..n)
            .map(|k| vary(&w, &v, k).map(|w| w.pose("cup-1").unwrap().xyz()[0] - x0))
            .filter_map(Result::ok)
            .collect();
        let mean = dx.iter().sum::<f64>() / dx.len() as f64;
        let sd = (dx.iter().map(|d| (d - mean).powi(2)).sum::<f64>() / dx.len() as f64).sqrt();
        assert!(
            mean.abs() < 0.004 && (sd - 0.02).abs() < 0.004,
            "{mean} {sd}"
        );
    }

    #[test]
    fn presence_keeps_an_object_about_as_often_as_asked() {
        let w = kitchen_world();
        let v = [Variation::Present {
            object: "mondamin".into(),
            probability: 0.3,
        }];
        let kept = (0..1000)
            .filter(|&k| vary(&w, &v, k).unwrap().object("mondamin").is_ok())
            .count();
        assert!((250..350).contains(&kept), "{kept}");
    }

    #[test]
    fn a_start_region_puts_the_robot_inside_it_touching_nothing() {
        let w = kitchen_world();
        let v = [Variation::StartRegion {
            robot: "pr2".into(),
            lo: [0.3, 0.4],
            hi: [0.7, 0.8],
        }];
        for k in 0..5 {
            let out = vary(&w, &v, k).unwrap();
            let [x, y, _] = out.pose("pr2").unwrap().xyz();
            assert!(
                (0.3..=0.7).contains(&x) && (0.4..=0.8).contains(&y),
                "{x} {y}"
            );
            assert!(
                crate::predicates::collisions(&out, "pr2", &ContactParams::default())
                    .unwrap()
                    .is_empty()
            );
        }
        // Inside the counter there is no start.
        let inside = [Variation::StartRegion {
            robot: "pr2".into(),
            lo: [1.2, 0.5],
            hi: [1.25, 0.55],
        }];
        assert!(matches!(
            vary(&w, &inside, 0),
            Err(VariationError::Invalid(_))
        ));
    }

    #[test]
    fn objects_pushed_into_each_other_or_off_the_map_make_an_invalid_world() {
        let w = kitchen_world();
        let cup = w.pose("cup-1").unwrap();
        let [x, y, z] = w.pose("mondamin").unwrap().xyz();
        let into = w.move_object("cup-1", cup.with_xyz(x, y, z)).unwrap();
        let e = check_varied(&w, &into).unwrap_err().to_string();
        assert!(
            e.starts_with("invalid world: `cup-1` lies") && e.contains("inside `mondamin`"),
            "{e}"
        );
        let far = w.move_object("cup-1", cup.with_xyz(40.0, 0.0, z)).unwrap();
        assert!(check_varied(&w, &far)
            .unwrap_err()
            .to_string()
            .contains("off the map"));
        assert_eq!(check_varied(&w, &w), Ok(()));
    }

    #[test]
    fn bad_variations_say_what_is_accepted() {
        let w = kitchen_world();
        let e = |v: Variation| v.check(&w).unwrap_err().to_string();
        assert!(e(noise(None, -0.1, 0.0)).contains("must be 0 or more"));
        assert!(e(noise(Some("cup-9"), 0.1, 0.0)).contains("cup-9"));
        assert!(e(Variation::Present {
            object: "cup-1".into(),
            probability: 1.5
        })
        .contains("between 0 and 1"));
        assert!(e(Variation::StartRegion {
            robot: "cup-1".into(),
            lo: [0.0, 0.0],
            hi: [1.0, 1.0]
        })
        .contains("no robot"));
        assert!(e(Variation::StartRegion {
            robot: "pr2".into(),
            lo: [1.0, 0.0],
            hi: [0.0, 1.0]
        })
        .contains("x0 <= x1"));
    }
}
