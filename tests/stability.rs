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

/// The report of `o` as `params` say, and the full simulation's (the shortcut off).
fn decided_and_simulated(
    w: &World,
    o: &str,
    params: &StabilityParams,
) -> (
    spatula::physics::SimulationReport,
    spatula::physics::SimulationReport,
) {
    use spatula::predicates::stability_report;
    let simulated = StabilityParams {
        shortcut: false,
        ..*params
    };
    (
        stability_report(w, o, params).unwrap(),
        stability_report(w, o, &simulated).unwrap(),
    )
}

#[test]
fn an_object_standing_flat_on_one_support_is_decided_as_the_simulation_decides() {
    let params = StabilityParams::default();
    let w = put(
        table(),
        "mug",
        "mug",
        Pose::from_xyz(0.1, 0.05, TOP + 0.003),
    );
    let (fast, full) = decided_and_simulated(&w, "mug", &params);
    let i = w.resolve("mug").unwrap().object();
    let table_index = w.resolve("table").unwrap().object();
    let rest = fast
        .rest
        .expect("a mug 3 mm above the table's middle is a clear case");
    assert_eq!(rest.support, table_index);
    assert!((rest.drop - 0.003).abs() < 1e-5, "drop {}", rest.drop);
    assert_eq!(fast.steps, 0);
    assert!(full.rest.is_none() && full.steps > 0);
    let (a, b) = (fast.motion(i).unwrap(), full.motion(i).unwrap());
    assert!(!a.moved && !b.moved);
    // Where it ends: 3 mm lower, upright; the simulation's within half a millimetre.
    assert!((a.end.xyz()[2] - TOP).abs() < 1e-5);
    assert!(a.end.distance(&b.end) < 5e-4, "{} vs {}", a.end, b.end);
    assert!(b.rotation < 0.02);
    // Exactly touching (the user's usual placement) is a clear case too.
    let w = put(table(), "mug", "mug", Pose::from_xyz(0.0, 0.0, TOP));
    assert!(decided_and_simulated(&w, "mug", &params).0.rest.is_some());
}

#[test]
fn what_is_in_doubt_is_simulated() {
    let params = StabilityParams::default();
    let simulated = |w: &World, o: &str, p: &StabilityParams| {
        let (fast, full) = decided_and_simulated(w, o, p);
        let i = w.resolve(o).unwrap().object();
        assert!(fast.rest.is_none(), "{o} should have been simulated");
        assert_eq!(fast.motion(i).unwrap().moved, full.motion(i).unwrap().moved);
        !fast.motion(i).unwrap().moved
    };
    // Part of the base over the edge: whether it stands is the simulation's to say.
    let w = put(table(), "mug", "mug", Pose::from_xyz(0.42, 0.0, TOP));
    assert!(!simulated(&w, "mug", &params));
    let w = put(table(), "mug", "mug", Pose::from_xyz(0.38, 0.0, TOP));
    assert!(simulated(&w, "mug", &params));
    // On a slope, standing on another dynamic object, in mid-air.
    assert!(simulated(&on_tilted_board(15.0), "crate", &params));
    let w = put(table(), "plate", "plate", Pose::from_xyz(0.0, 0.0, TOP));
    let w = put(w, "mug", "mug", Pose::from_xyz(0.0, 0.0, TOP + 0.02));
    assert!(simulated(&w, "mug", &params));
    let w = put(table(), "mug", "mug", Pose::from_xyz(0.0, 0.0, TOP + 0.008));
    assert!(
        simulated(&w, "mug", &params),
        "an 8 mm drop is more than 5 mm"
    );
    // Something else 3 mm beside it (on the side away from the handle).
    let w = put(table(), "mug", "mug", Pose::from_xyz(0.0, 0.0, TOP));
    let w = put(
        w,
        "box",
        "box",
        Pose::from_xyz(-(0.041 + 0.003 + 0.15), 0.0, TOP),
    );
    assert!(simulated(&w, "mug", &params));
    // ... but 2 cm beside it is not near.
    let w = put(table(), "mug", "mug", Pose::from_xyz(0.0, 0.0, TOP));
    let w = put(
        w,
        "box",
        "box",
        Pose::from_xyz(-(0.041 + 0.02 + 0.15), 0.0, TOP),
    );
    assert!(decided_and_simulated(&w, "mug", &params).0.rest.is_some());
    // Limits tighter than the simulation's own wobble, or the shortcut off.
    let w = put(table(), "mug", "mug", Pose::from_xyz(0.0, 0.0, TOP));
    let tight = StabilityParams {
        max_rotation: 0.01,
        ..params
    };
    simulated(&w, "mug", &tight);
    let off = StabilityParams {
        shortcut: false,
        ..params
    };
    assert!(simulated(&w, "mug", &off));
}

#[test]
fn an_object_placed_inside_another_is_not_stable_and_not_simulated() {
    use spatula::predicates::stability_report;
    let params = StabilityParams::default();
    // The mug's base 1 cm inside a box standing on the table, on the side away from its
    // handle.
    let w = put(table(), "box", "box", Pose::from_xyz(0.0, 0.0, TOP));
    let w = put(
        w,
        "mug",
        "mug",
        Pose::from_xyz(0.15 + 0.041 - 0.01, 0.0, TOP + 0.03),
    );
    let i = w.resolve("mug").unwrap().object();
    let r = stability_report(&w, "mug", &params).unwrap();
    assert_eq!(r.steps, 0);
    let o = r.overlaps.first().expect("the mug starts inside the box");
    assert_eq!((o.object, o.other), (i, w.resolve("box").unwrap().object()));
    assert!((o.depth - 0.01).abs() < 1e-3, "depth {}", o.depth);
    assert!(!is_stable(&w, "mug"));
    assert!(!world_stable(&w, &params).unwrap());
    assert!(!stable_objects(&w, &params)
        .unwrap()
        .contains(&"mug".to_string()));
    // With no limit it is simulated: the box pushes it out.
    let any = StabilityParams {
        max_overlap: f64::INFINITY,
        ..params
    };
    let r = stability_report(&w, "mug", &any).unwrap();
    assert!(r.steps > 0 && r.overlaps.is_empty());
    // ... pushed out first (the way out shared by mass: the mug, 0.32 kg against the box's
    // 0.4, goes 56 % of it), measured from where it was placed, and smoothly: a micrometre
    // changes where it ends by well under a tenth of a millimetre.
    let pushed = r.motion(i).unwrap();
    assert!(pushed.translation > 0.005, "{}", pushed.translation);
    let nudged = put(table(), "box", "box", Pose::from_xyz(0.0, 0.0, TOP));
    let nudged = put(
        nudged,
        "mug",
        "mug",
        Pose::from_xyz(0.15 + 0.041 - 0.01 + 1e-6, 0.0, TOP + 0.03),
    );
    let r2 = stability_report(&nudged, "mug", &any).unwrap();
    let d2 = r2.motion(i).unwrap().translation;
    assert!(
        (d2 - pushed.translation).abs() < 1e-4,
        "{d2} vs {}",
        pushed.translation
    );
    // 1 mm inside is within the default 2 mm: simulated, and it stands.
    let w = put(table(), "box", "box", Pose::from_xyz(0.0, 0.0, TOP));
    let w = put(
        w,
        "mug",
        "mug",
        Pose::from_xyz(0.15 + 0.041 - 0.001, 0.0, TOP),
    );
    let r = stability_report(&w, "mug", &params).unwrap();
    assert!(r.overlaps.is_empty() && r.steps > 0);
    // A bad limit is an error naming it.
    let bad = StabilityParams {
        max_overlap: 0.0,
        ..params
    };
    let e = stable(&w, "mug", &bad).unwrap_err().to_string();
    assert!(e.contains("max-overlap is 0"), "{e}");
}
