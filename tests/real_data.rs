//! Contract: spatula reads the real object and kitchen meshes of `../shared/data/pycram`
//! (or `$SPATULA_DATA_DIR/pycram`) in place: their bounds match the benchmark's table,
//! they stand stably, and the pose sampler finds the top of a real counter mesh.
//!
//! Outside CI a missing data folder skips these tests with a message; under `CI=true` it is
//! a failure.

mod common;

use common::data_dir;

use spatula::costmap::{PoseOnOptions, PoseOnSampler};
use spatula::physics::{ContactParams, StabilityParams};
use spatula::predicates::{contacts, stable};
use spatula::world::{mesh_shape, MeshMode, ObjectOptions, Pose, World};

fn object_world(dir: &std::path::Path, file: &str) -> World {
    let shape = mesh_shape(
        &dir.join("resources/objects").join(file),
        MeshMode::Convex,
        [1.0; 3],
    )
    .unwrap();
    World::new()
        .assert_object(
            "table",
            "table",
            Pose::identity(),
            &ObjectOptions::default(),
        )
        .unwrap()
        .assert_object(
            "box",
            "thing",
            Pose::identity(),
            &ObjectOptions {
                mass: Some(0.1),
                shapes: Some(vec![shape]),
                ..Default::default()
            },
        )
        .unwrap()
}

#[test]
fn object_meshes_have_the_benchmark_bounds() {
    let Some(dir) = data_dir() else { return };
    // (file, min corner, max corner) from ../shared/bench/SCENE.md, metres.
    let table = [
        (
            "milk.stl",
            [-0.03251, -0.03249, -0.08766],
            [0.03168, 0.03262, 0.10613],
        ),
        (
            "breakfast_cereal.stl",
            [-0.07499, -0.03008, -0.10188],
            [0.07251, 0.02804, 0.12173],
        ),
        (
            "bowl.stl",
            [-0.06949, -0.07179, -0.03247],
            [0.07017, 0.06721, 0.03465],
        ),
        (
            "jeroen_cup.stl",
            [-0.035, -0.035, 0.0],
            [0.035, 0.035, 0.16],
        ),
    ];
    for (file, lo, hi) in table {
        let w = object_world(&dir, file);
        let (a, b) = w.object("thing").unwrap().aabb();
        for i in 0..3 {
            assert!(
                (a[i] - lo[i]).abs() < 2e-5,
                "{file} min {i}: {} vs {}",
                a[i],
                lo[i]
            );
            assert!(
                (b[i] - hi[i]).abs() < 2e-5,
                "{file} max {i}: {} vs {}",
                b[i],
                hi[i]
            );
        }
    }
}

#[test]
fn real_objects_stand_on_a_table_and_fall_from_the_air() {
    let Some(dir) = data_dir() else { return };
    let params = StabilityParams::default();
    for (file, base) in [
        ("jeroen_cup.stl", 0.0),
        ("milk.stl", 0.08766),
        ("bowl.stl", 0.03247),
    ] {
        let w = object_world(&dir, file);
        let on_table = w
            .move_object("thing", Pose::from_xyz(0.0, 0.0, 0.75 + base))
            .unwrap();
        assert!(
            stable(&on_table, "thing", &params).unwrap(),
            "{file} on the table"
        );
        assert_eq!(
            contacts(&on_table, "thing", &ContactParams::default()).unwrap(),
            vec!["table"]
        );
        let in_air = w
            .move_object("thing", Pose::from_xyz(0.0, 0.0, 0.9 + base))
            .unwrap();
        assert!(
            !stable(&in_air, "thing", &params).unwrap(),
            "{file} in the air"
        );
    }
}

#[test]
fn the_sampler_finds_the_top_of_the_real_sink_counter() {
    let Some(dir) = data_dir() else { return };
    // SinkArea.obj is the counter with the sink: a static triangle mesh, 14 pieces.
    let counter = mesh_shape(
        &dir.join("iai_kitchen/meshes/racks/SinkArea.obj"),
        MeshMode::Triangles,
        [1.0; 3],
    )
    .unwrap();
    let cup = mesh_shape(
        &dir.join("resources/objects/jeroen_cup.stl"),
        MeshMode::Convex,
        [1.0; 3],
    )
    .unwrap();
    let w = World::new()
        .assert_object(
            "counter",
            "sink-area",
            Pose::identity(),
            &ObjectOptions {
                shapes: Some(vec![counter]),
                ..Default::default()
            },
        )
        .unwrap()
        .assert_object(
            "cup",
            "cup",
            Pose::from_xyz(0.0, 0.0, 5.0),
            &ObjectOptions {
                mass: Some(0.1),
                shapes: Some(vec![cup]),
                ..Default::default()
            },
        )
        .unwrap();
    let (_, top) = w.object("sink-area").unwrap().aabb();
    let mut sampler = PoseOnSampler::new(&w, "sink-area", "cup", PoseOnOptions::default()).unwrap();
    let params = StabilityParams::default();
    let mut stable_count = 0;
    for _ in 0..10 {
        let p = sampler.next_pose().unwrap();
        assert!((p.xyz()[2] - (top[2] + 1e-4)).abs() < 1e-9, "{p}");
        let placed = w.move_object("cup", p).unwrap();
        assert_eq!(
            contacts(&placed, "cup", &ContactParams::default()).unwrap(),
            vec!["sink-area"]
        );
        if stable(&placed, "cup", &params).unwrap() {
            stable_count += 1;
        }
    }
    // Candidates on the flat top stand; the sampler only offers top-surface points.
    assert!(stable_count >= 8, "{stable_count} of 10 stable");
}
