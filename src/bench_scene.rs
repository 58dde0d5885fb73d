//! The benchmark scene of `../shared/bench/SCENE.md`: the real kitchen, the real PR2 and
//! real object meshes of `pycram`, read in place (their licences keep them out of this
//! repository). Used by the real-data tests, the benchmarks and `spatula bench`.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};

use crate::render::{Camera, Intrinsics};
use crate::robot::{load_urdf, Model, UrdfOptions, PARK};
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

/// The joint state of SCENE.md § 5: arms parked, torso down, head turned to the counter.
pub fn robot_state(m: &Model) -> Result<Vec<f64>> {
    let mut s = m.zero_state();
    for (j, v) in PARK
        .iter()
        .chain(&[("head_pan_joint", 0.160), ("head_tilt_joint", 0.299)])
    {
        let k = m.joint(j)?;
        m.check_value(k, *v)?;
        s[k] = *v;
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
