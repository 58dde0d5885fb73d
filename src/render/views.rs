//! Cameras for looking at a whole world: straight down from above, framing everything but
//! the floor (the REPL's `,render`, `spatula render`).

use super::{Camera, Intrinsics, RenderError};
use crate::geometry::Pose;
use crate::world::World;

/// Objects wider than this (metres, x or y) are ground planes, not framed.
const GROUND_SIZE: f64 = 8.0;

/// The box framing every object of `w` narrower than a ground plane, `None` when there is
/// none.
pub fn framed_bounds(w: &World) -> Option<([f64; 3], [f64; 3])> {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for i in 0..w.len() {
        let (a, b) = w.entity_aabb(crate::world::Entity::Object(i));
        if b[0] - a[0] > GROUND_SIZE || b[1] - a[1] > GROUND_SIZE {
            continue;
        }
        for k in 0..3 {
            lo[k] = lo[k].min(a[k]);
            hi[k] = hi[k].max(b[k]);
        }
    }
    lo[0].is_finite().then_some((lo, hi))
}

/// A camera straight above the framed objects, looking down, world +x to the right and +y up
/// in the image (as costmap pictures are drawn), far enough that all of them fit the picture
/// with a 10 % margin.
pub fn overhead_camera(w: &World, intrinsics: Intrinsics) -> Result<Camera, RenderError> {
    let (lo, hi) = framed_bounds(w).unwrap_or(([-1.0, -1.0, 0.0], [1.0, 1.0, 1.0]));
    let center = [
        (lo[0] + hi[0]) / 2.0,
        (lo[1] + hi[1]) / 2.0,
        (lo[2] + hi[2]) / 2.0,
    ];
    // The image's width spans x, its height y.
    let half_w = (hi[0] - lo[0]).max(0.1) / 2.0 * 1.1;
    let half_h = (hi[1] - lo[1]).max(0.1) / 2.0 * 1.1;
    let dist =
        (half_w / (intrinsics.hfov / 2.0).tan()).max(half_h / (intrinsics.vfov() / 2.0).tan());
    let height = hi[2] + dist;
    let intrinsics = Intrinsics {
        far: intrinsics.far.max(height - lo[2].min(0.0) + 1.0),
        ..intrinsics
    };
    // The optical frame: x (image right) along world +x, y (image down) along world -y, z
    // (forward) down: half a turn about x.
    let pose = Pose::try_new([center[0], center[1], height], [1.0, 0.0, 0.0, 0.0])
        .expect("a unit quaternion");
    Camera::new(pose, intrinsics)
}
