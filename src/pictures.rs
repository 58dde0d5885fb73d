//! Pictures of a world for people who would rather look than read: the robot's view, the
//! scene from above, the ID image, and costmaps (the REPL's `,render`, `spatula render`).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::costmap::{costmap_png, Costmap, CostmapError, PictureOptions};
use crate::geometry::Pose;
use crate::render::{
    ids_png, overhead_camera, scene_png, scene_with_line_png, Backend, Camera, Intrinsics,
    RenderError,
};
use crate::world::World;

/// The size of the pictures (the predicates' cameras are smaller: they count pixels).
pub fn picture_intrinsics() -> Intrinsics {
    Intrinsics {
        width: 480,
        height: 360,
        far: 20.0,
        ..Intrinsics::default()
    }
}

/// The first robot of `w` with a camera (its description names one) and the camera it sees
/// through, at the resolution of `intrinsics` (and the field of view the description gives,
/// else that of `intrinsics`).
pub fn robot_camera(w: &World, intrinsics: Intrinsics) -> Option<(String, Camera)> {
    w.names().into_iter().find_map(|name| {
        w.object(&name).ok()?.articulation()?;
        let mut camera = crate::predicates::robot_camera(w, &name, intrinsics).ok()?;
        camera.intrinsics.width = intrinsics.width;
        camera.intrinsics.height = intrinsics.height;
        Some((name, camera))
    })
}

/// Writes `{stem}-robot.png` (shaded, from the robot's camera, when there is a robot),
/// `{stem}-above.png` (shaded, straight down) and `{stem}-ids.png` (each object in a
/// distinct colour, from the robot's camera or else from above) into `dir`; returns the
/// paths written, in that order.
pub fn write_views(
    w: &World,
    dir: &Path,
    stem: &str,
    backend: Backend,
) -> Result<Vec<PathBuf>, RenderError> {
    let intrinsics = picture_intrinsics();
    let above = overhead_camera(w, intrinsics)?;
    let robot = robot_camera(w, intrinsics);
    let mut written = Vec::new();
    if let Some((_, camera)) = &robot {
        let p = dir.join(format!("{stem}-robot.png"));
        scene_png(w, camera, &p, backend)?;
        written.push(p);
    }
    let p = dir.join(format!("{stem}-above.png"));
    scene_png(w, &above, &p, backend)?;
    written.push(p);
    let p = dir.join(format!("{stem}-ids.png"));
    let ids_camera = robot.map_or(above, |(_, c)| c);
    ids_png(w, &ids_camera, &p, backend)?;
    written.push(p);
    Ok(written)
}

/// Writes the picture of a designator's costmap in its world, with 60 of its samples
/// drawn as dots.
pub fn write_costmap(w: &World, map: &Arc<Costmap>, path: &Path) -> Result<(), CostmapError> {
    let options = PictureOptions {
        samples: 60,
        ..PictureOptions::default()
    };
    costmap_png(w, map, path, &options).map(|_| ())
}

/// Writes the scene from above with a base path drawn through `poses` (5 cm above the floor
/// under each), as `spatula run --render` shows a navigation.
pub fn write_path(
    w: &World,
    poses: &[Pose],
    path: &Path,
    backend: Backend,
) -> Result<(), RenderError> {
    let above = overhead_camera(w, picture_intrinsics())?;
    let points: Vec<[f64; 3]> = poses
        .iter()
        .map(|p| {
            let [x, y, z] = p.xyz();
            [x, y, z + 0.05]
        })
        .collect();
    scene_with_line_png(w, &above, &points, path, backend)
}
