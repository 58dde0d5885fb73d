//! The benchmark scene of `../shared/bench/SCENE.md`: the real kitchen, the real PR2 and
//! real object meshes of `pycram`, read in place (their licences keep them out of this
//! repository). Used by the real-data tests, the benchmarks and `spatula bench`.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};

use crate::render::{Camera, Intrinsics};
use crate::robot::{load_urdf, Description, Model, UrdfOptions};
use crate::world::{mesh_shape, Articulation, MeshMode, ObjectOptions, Pose, World};

/// The cup's pose where it is stable, visible-keeping, reachable and blocks nothing.
pub const GOOD: [f64; 3] = [1.36, 0.68, 0.8557];
/// Out of the arms' reach.
pub const FAR: [f64; 3] = [1.52, 0.70, 0.8557];
/// In front of the milk, hiding it from the robot's camera.
pub const OCCLUDING: [f64; 3] = [1.40, 0.86, 0.8557];
/// The robot's base.
pub const ROBOT: [f64; 3] = [0.55, 0.70, 0.0];
/// The counter's top surface (the kitchen link `sink_area`), metres.
pub const COUNTER_TOP: f64 = 0.853725;

/// `$SPATULA_DATA_DIR/pycram`, or `../shared/data/pycram` beside the crate, if it exists.
pub fn data_dir() -> Option<PathBuf> {
    let dir = std::env::var_os("SPATULA_DATA_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/data"))
        .join("pycram");
    dir.is_dir().then_some(dir)
}

/// The joint state of SCENE.md § 5: arms parked (the PR2's described park state), torso
/// down, head turned to the counter.
pub fn robot_state(m: &Model) -> Result<Vec<f64>> {
    let mut s = m.zero_state();
    for (k, v) in Description::for_model(m).park {
        s[k] = v;
    }
    for (j, v) in [("head_pan_joint", 0.160), ("head_tilt_joint", 0.299)] {
        let k = m.joint(j)?;
        m.check_value(k, v)?;
        s[k] = v;
    }
    m.resolve_mimics(&mut s);
    Ok(s)
}

fn object(dir: &Path, w: World, name: &str, file: &str, at: [f64; 3]) -> Result<World> {
    let path = dir.join("resources/objects").join(file);
    let shape = mesh_shape(&path, MeshMode::Convex, [1.0; 3])
        .with_context(|| format!("reading {}", path.display()))?;
    Ok(w.assert_object(
        "box",
        name,
        Pose::from_xyz(at[0], at[1], at[2]),
        &ObjectOptions {
            mass: Some(0.1),
            shapes: Some(vec![shape]),
            ..Default::default()
        },
    )?)
}

/// The kitchen and the PR2 in its benchmark state, the cup at [`GOOD`].
pub fn bench_world(dir: &Path) -> Result<World> {
    let opts = UrdfOptions::default();
    let kitchen = load_urdf(&dir.join("resources/worlds/kitchen.urdf"), &opts)?;
    let pr2 = load_urdf(&dir.join("resources/robots/pr2.urdf"), &opts)?;
    let state = robot_state(&pr2)?;
    let robot = Articulation::new(pr2).with_state(state)?;
    let w = World::new()
        .assert_articulated("kitchen", Articulation::new(kitchen), Pose::identity())?
        .assert_articulated("pr2", robot, Pose::from_xyz(ROBOT[0], ROBOT[1], ROBOT[2]))?;
    object(dir, w, "cup", "jeroen_cup.stl", GOOD)
}

/// [`bench_world`] with the milk, the cereal box and the bowl of SCENE.md § 4 too.
pub fn bench_world_with_objects(dir: &Path) -> Result<World> {
    let mut w = bench_world(dir)?;
    for (name, file, at) in [
        ("milk", "milk.stl", [1.66, 0.92, 0.9435]),
        ("cereal", "breakfast_cereal.stl", [1.58, 0.62, 0.9577]),
        ("bowl", "bowl.stl", [1.45, 0.45, 0.8883]),
    ] {
        w = object(dir, w, name, file, at)?;
    }
    Ok(w)
}

/// SCENE.md § 9.2's camera: the PR2's `wide_stereo_optical_frame`, 320 × 200 pixels, 50°
/// vertical field of view, near 0.1 m, far 10 m.
pub fn bench_camera(w: &World) -> Result<Camera> {
    let o = w.object("pr2")?;
    let a = o.articulation().context("the benchmark's pr2 is a robot")?;
    let l = a.model().link("wide_stereo_optical_frame")?;
    let pose = o.link_pose(l).context("the camera link has a pose")?;
    Ok(Camera::new(
        pose,
        Intrinsics {
            hfov: 2.0 * ((25f64).to_radians().tan() * 1.6).atan(),
            width: 320,
            height: 200,
            near: 0.1,
            far: 10.0,
        },
    )?)
}

/// The supports clutter is put on: the kitchen island, the table and the sink counter.
pub const CLUTTER_SUPPORTS: [&str; 3] = ["kitchen_island_surface", "table_area_main", "sink_area"];

/// `w` with cylinders (3 cm radius, 10 cm tall, 0.1 kg) standing on [`CLUTTER_SUPPORTS`]
/// until it holds `n` objects besides the kitchen and the robot, each touching its support
/// alone, at least 9 cm apart and away from the query: none on the counter between y = 0.15 and 1.25 (the candidates'
/// region and the camera's line of sight to the milk, with a margin). The objects the
/// query does not touch, for the scaling benchmark; the same `seed` gives the same world.
pub fn cluttered(w: &World, n: usize, seed: u64) -> Result<World> {
    use crate::costmap::{PoseOnOptions, PoseOnSampler};
    use crate::world::{Geometry, Shape};
    let movable = |w: &World| w.objects().filter(|o| o.articulation().is_none()).count();
    let shape = Shape::new(Geometry::Cylinder {
        radius: 0.03,
        height: 0.10,
    })?;
    let options = ObjectOptions {
        mass: Some(0.1),
        shapes: Some(vec![shape]),
        ..Default::default()
    };
    // One sampler per support, for a template of the clutter's shape.
    let template = w.assert_object(
        "bottle",
        "clutter-template",
        Pose::from_xyz(0.0, 0.0, 9.0),
        &options,
    )?;
    let mut samplers = CLUTTER_SUPPORTS
        .iter()
        .enumerate()
        .map(|(k, s)| {
            let o = PoseOnOptions {
                seed: seed.wrapping_mul(31).wrapping_add(k as u64),
                ..PoseOnOptions::default()
            };
            Ok(PoseOnSampler::new(&template, s, "clutter-template", o)?)
        })
        .collect::<Result<Vec<_>>>()?;
    let mut taken: Vec<[f64; 2]> = w
        .objects()
        .filter(|o| o.articulation().is_none())
        .map(|o| {
            let [x, y, _] = o.pose().xyz();
            [x, y]
        })
        .collect();
    let contact = crate::physics::ContactParams::default();
    let mut out = w.clone();
    let mut k = 0;
    let mut misses = 0;
    while movable(&out) < n {
        let m = samplers.len();
        let p = samplers[k % m].next_pose()?;
        k += 1;
        let [x, y, _] = p.xyz();
        let on_counter = (1.0..=2.1).contains(&x) && (0.15..=1.25).contains(&y);
        let crowded = taken
            .iter()
            .any(|t| (t[0] - x).powi(2) + (t[1] - y).powi(2) < 0.09f64.powi(2));
        if misses > 100_000 {
            anyhow::bail!("no room for {n} objects on {CLUTTER_SUPPORTS:?}");
        }
        if on_counter || crowded {
            misses += 1;
            continue;
        }
        let name = format!("clutter-{}", taken.len() + 1);
        let next = out.assert_object("bottle", &name, p, &options)?;
        // On its support alone: not against a wall or a panel beside it.
        let touching = crate::predicates::contacts(&next, &name, &contact)?;
        if touching.len() != 1 {
            misses += 1;
            continue;
        }
        taken.push([x, y]);
        out = next;
    }
    Ok(out)
}
