//! Contract: `stable` gives the paper's verdicts on the scenes the trunk issue names, with
//! objects placed exactly touching their supports (spatula handles the placement gap).

use spatula::physics::StabilityParams;
use spatula::predicates::{stable, stable_objects, world_stable};
use spatula::world::{Geometry, ObjectOptions, Pose, Shape, World};

fn put(w: World, ty: &str, name: &str, pose: Pose) -> World {
    w.assert_object(ty, name, pose, &ObjectOptions::default())
        .unwrap()
}

/// A table at the origin (top at 0.75, x in [-0.4, 0.4]).
fn table() -> World {
    put(World::new(), "table", "table", Pose::identity())
}

const TOP: f64 = 0.75;

fn is_stable(w: &World, o: &str) -> bool {
    stable(w, o, &StabilityParams::default()).unwrap()
}

#[test]
fn mug_centred_on_plate_is_stable() {
    let w = put(table(), "plate", "plate", Pose::from_xyz(0.0, 0.0, TOP));
    let w = put(w, "mug", "mug", Pose::from_xyz(0.0, 0.0, TOP + 0.02));
    assert!(is_stable(&w, "mug"));
    assert!(is_stable(&w, "plate"));
    assert!(world_stable(&w, &StabilityParams::default()).unwrap());
}

#[test]
fn mug_on_the_plates_edge_falls() {
    let w = put(table(), "plate", "plate", Pose::from_xyz(0.0, 0.0, TOP));
    // Mug centre 1 cm beyond the rim (r = 0.13): most of its base hangs over the table.
    let w = put(w, "mug", "mug", Pose::from_xyz(-0.14, 0.0, TOP + 0.02));
    assert!(!is_stable(&w, "mug"));
}

#[test]
fn plate_off_centre_on_a_mug_falls() {
    let w = put(table(), "mug", "mug", Pose::from_xyz(0.0, 0.0, TOP));
    let w = put(w, "plate", "plate", Pose::from_xyz(0.09, 0.0, TOP + 0.095));
    assert!(!is_stable(&w, "plate"));
    assert!(!world_stable(&w, &StabilityParams::default()).unwrap());
}

#[test]
fn mug_past_the_table_edge_falls() {
    // Table edge at x = 0.4; mug radius 0.041: centre of mass 2 cm past the edge.
    let w = put(table(), "mug", "mug", Pose::from_xyz(0.42, 0.0, TOP));
    assert!(!is_stable(&w, "mug"));
    // ... while 2 cm inside the edge it stands.
    let w = put(table(), "mug", "mug", Pose::from_xyz(0.38, 0.0, TOP));
    assert!(is_stable(&w, "mug"));
}

#[test]
fn stack_of_three_is_stable() {
    let w = put(table(), "tray", "tray", Pose::from_xyz(0.0, 0.0, TOP));
    let w = put(w, "plate", "plate", Pose::from_xyz(0.0, 0.0, TOP + 0.02));
    let w = put(w, "mug", "mug", Pose::from_xyz(0.0, 0.0, TOP + 0.04));
    for o in ["tray", "plate", "mug"] {
        assert!(is_stable(&w, o), "{o}");
    }
    let all = stable_objects(&w, &StabilityParams::default()).unwrap();
    assert_eq!(all, vec!["table", "tray", "plate", "mug"]);
}

fn on_tilted_board(degrees: f64) -> World {
    let board = Shape::at(
        Geometry::Box {
            size: [1.0, 0.6, 0.05],
        },
        Pose::from_xyz(0.0, 0.0, 0.025),
    )
    .unwrap();
    let tilt = nalgebra::UnitQuaternion::from_axis_angle(
        &nalgebra::Vector3::y_axis(),
        degrees.to_radians(),
    );
    let board_pose = Pose::from_isometry(nalgebra::Isometry3::from_parts(
        nalgebra::Translation3::new(0.0, 0.0, 0.5),
        tilt,
    ));
    let w = World::new()
        .assert_object(
            "box",
            "board",
            board_pose,
            &ObjectOptions {
                fixed: Some(true),
                shapes: Some(vec![board]),
                ..Default::default()
            },
        )
        .unwrap();
    let on_top = board_pose.compose(&Pose::from_xyz(0.0, 0.0, 0.05));
    put(w, "box", "crate", on_top)
}

#[test]
fn friction_holds_on_a_gentle_slope_only() {
    // Friction 0.5 holds up to atan(0.5) = 26.6 degrees.
    assert!(is_stable(&on_tilted_board(15.0), "crate"));
    assert!(!is_stable(&on_tilted_board(35.0), "crate"));
}

#[test]
fn an_object_in_mid_air_falls() {
    let w = put(table(), "mug", "mug", Pose::from_xyz(0.0, 0.0, TOP + 0.2));
    assert!(!is_stable(&w, "mug"));
    let w = put(World::new(), "cup", "cup", Pose::from_xyz(0.0, 0.0, 1.0));
    assert!(!is_stable(&w, "cup"));
}

#[test]
fn static_objects_are_stable_and_unknown_names_are_errors() {
    let w = table();
    assert!(is_stable(&w, "table"));
    let e = stable(&w, "teapot", &StabilityParams::default()).unwrap_err();
    assert!(e.to_string().contains("teapot") && e.to_string().contains("table"));
}

#[test]
fn the_default_kitchen_is_stable() {
    let w = spatula::world::kitchen_world();
    let params = StabilityParams::default();
    assert!(world_stable(&w, &params).unwrap());
    assert_eq!(stable_objects(&w, &params).unwrap(), w.names());
}

#[test]
fn stability_never_changes_the_world() {
    let w = put(table(), "mug", "mug", Pose::from_xyz(0.0, 0.0, TOP + 0.2));
    let before = w.snapshot();
    let _ = stable(&w, "mug", &StabilityParams::default());
    let _ = stable_objects(&w, &StabilityParams::default());
    assert_eq!(before, w.snapshot());
}

#[test]
fn judged_by_the_final_pose_falls_still_count_and_motions_are_where_objects_ended() {
    use spatula::physics::{settled, Judge};
    use spatula::predicates::stability_report;
    let final_judge = StabilityParams {
        judge: Judge::Final,
        ..StabilityParams::default()
    };
    // A mug dropped from 8 mm lands 8 mm lower: largest seen and final agree it moved
    // less than 1 cm; from 3 cm it moved 3 cm by both.
    let w = put(table(), "mug", "mug", Pose::from_xyz(0.0, 0.0, TOP + 0.008));
    assert!(stable(&w, "mug", &final_judge).unwrap());
    let w = put(table(), "mug", "mug", Pose::from_xyz(0.0, 0.0, TOP + 0.03));
    assert!(!stable(&w, "mug", &final_judge).unwrap());
    assert!(!is_stable(&w, "mug"));
    // A mug past the edge falls either way; judged finally, its motion is where it ended.
    let w = put(table(), "mug", "mug", Pose::from_xyz(0.42, 0.0, TOP));
    assert!(!stable(&w, "mug", &final_judge).unwrap());
    let i = w.resolve("mug").unwrap().object();
    let r = stability_report(&w, "mug", &final_judge).unwrap();
    let m = r.motion(i).unwrap();
    assert!((m.end.distance(w.object("mug").unwrap().pose()) - m.translation).abs() < 1e-9);
    // Settling moves a dropped mug onto the table and leaves a resting one in place.
    let w = put(table(), "mug", "mug", Pose::from_xyz(0.0, 0.0, TOP + 0.005));
    let s = settled(&w, 1.0, &StabilityParams::default());
    let z = s.object("mug").unwrap().pose().xyz()[2];
    assert!((z - TOP).abs() < 1e-3, "settled at {z}");
    assert!(is_stable(&s, "mug"));
}
