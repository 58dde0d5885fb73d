//! The default scene: a small kitchen with the objects of the pancake story.

use super::{Articulation, ObjectOptions, Pose, World};
use crate::robot::spatula_pr2;

/// The default kitchen (see the README for a map). x points from the room into the counter,
/// y runs along it, z is up; the floor is at z = 0.
///
/// - `floor` at the origin.
/// - `counter` (top at 0.90) centred at (1.40, 0.60), spanning x 1.10..1.70, y 0.00..1.20.
/// - `stove` (top at 0.90) beside it at (1.40, -0.30), with the `pancake-maker` on it.
/// - `table` (top at 0.75) at (-0.40, 0.40).
/// - On the counter: `mondamin` (the pancake-mix bottle), `cup-1`, `bowl-1`, `spatula-1`.
/// - On the table: `plate-1`.
/// - `pr2`, spatula's PR2-like robot, at (0.55, 0.60) facing the counter (+x), arms parked,
///   head tilted down at the counter; it reaches the front half of the counter.
///
/// Every object stands exactly on its support (z = support height) and is stable.
pub fn kitchen_world() -> World {
    let place = |w: World, ty: &str, name: &str, pose: Pose| {
        w.assert_object(ty, name, pose, &ObjectOptions::default())
            .expect("the default kitchen is well formed")
    };
    let counter_top = 0.90;
    let table_top = 0.75;
    let mut w = World::new();
    w = place(w, "floor", "floor", Pose::identity());
    w = place(w, "counter", "counter", Pose::from_xyz(1.40, 0.60, 0.0));
    w = place(w, "stove", "stove", Pose::from_xyz(1.40, -0.30, 0.0));
    w = place(w, "table", "table", Pose::from_xyz(-0.40, 0.40, 0.0));
    w = place(
        w,
        "pancake-maker",
        "pancake-maker",
        Pose::from_xyz(1.40, -0.30, counter_top),
    );
    w = place(
        w,
        "bottle",
        "mondamin",
        Pose::from_xyz(1.45, 0.30, counter_top),
    );
    w = place(w, "cup", "cup-1", Pose::from_xyz(1.30, 0.55, counter_top));
    w = place(w, "bowl", "bowl-1", Pose::from_xyz(1.50, 0.85, counter_top));
    w = place(
        w,
        "spatula",
        "spatula-1",
        Pose::from_xyz_yaw(1.25, 0.95, counter_top, 0.3),
    );
    w = place(
        w,
        "plate",
        "plate-1",
        Pose::from_xyz(-0.40, 0.40, table_top),
    );
    let robot = Articulation::new(spatula_pr2())
        .parked()
        .and_then(|a| a.with_joints(&[("head_pan_joint", 0.0), ("head_tilt_joint", 0.5)]))
        .expect("the park configuration is within the limits");
    w.assert_articulated("pr2", robot, Pose::from_xyz(0.55, 0.60, 0.0))
        .expect("the default kitchen is well formed")
}
