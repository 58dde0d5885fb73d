//! Benchmarks of containers on PyCRAM's kitchen with the real PR2: finding the kitchen's
//! containers, a drawer's joint set with a spoon riding in it, and opening in projection
//! (the hand on the handle while the joint moves: IK from sample to sample, the arm and the
//! drawer swept at every sample). Issue 17 asks opening a drawer ≤ 20 ms. Needs
//! `../shared/data/pycram` (or `$SPATULA_DATA_DIR/pycram`); skips without it. Results with
//! date and machine are in BENCHMARKS.md.
//!
//! Run: `cargo bench --bench containers`.

use criterion::{criterion_group, criterion_main, Criterion};
use spatula::bench_scene;
use spatula::containers::containers;
use spatula::motion::{open_motion, MotionParams, Opening};
use spatula::physics::ContactParams;
use spatula::predicates::{set_joints, ReachParams};
use spatula::robot::{load_urdf, UrdfOptions};
use spatula::world::{Articulation, Pose, World};

const DRAWER: &str = "sink_area_left_upper_drawer_main";
const DRAWER_JOINT: &str = "sink_area_left_upper_drawer_main_joint";

/// The kitchen, the parked PR2 at `(x, y, yaw)` and a spoon on the drawer's floor.
fn world(dir: &std::path::Path, x: f64, y: f64, yaw: f64) -> World {
    let opts = UrdfOptions::default();
    let kitchen = load_urdf(&dir.join("resources/worlds/kitchen.urdf"), &opts).unwrap();
    let pr2 = load_urdf(&dir.join("resources/robots/pr2.urdf"), &opts).unwrap();
    let robot = Articulation::new(pr2).parked().unwrap();
    World::new()
        .assert_articulated("kitchen", Articulation::new(kitchen), Pose::identity())
        .unwrap()
        .assert_articulated("pr2", robot, Pose::from_xyz_yaw(x, y, 0.0, yaw))
        .unwrap()
        .assert_object(
            "spoon",
            "spoon-1",
            Pose::from_xyz(1.4925, 1.1639, 0.7325),
            &Default::default(),
        )
        .unwrap()
}

fn params() -> MotionParams {
    MotionParams {
        reach: ReachParams {
            include_torso: true,
            ..ReachParams::default()
        },
        ..MotionParams::default()
    }
}

fn bench(c: &mut Criterion) {
    let Some(dir) = bench_scene::data_dir() else {
        eprintln!("skipping the container benchmarks: no real data (set SPATULA_DATA_DIR)");
        return;
    };
    let at_drawer = world(&dir, 0.35, 0.9, 0.0);
    let at_fridge = world(&dir, 0.2, -0.8, 0.5);
    let mut g = c.benchmark_group("containers");
    g.sample_size(20);
    g.bench_function("find the containers of PyCRAM's kitchen (16)", |b| {
        b.iter(|| {
            // A new world value each time: nothing cached from the last iteration.
            let w = at_drawer
                .move_object("spoon-1", Pose::from_xyz(1.4925, 1.1639, 0.7325))
                .unwrap();
            assert_eq!(containers(&w, "kitchen").unwrap().len(), 16)
        })
    });
    g.bench_function("set a drawer's joint, the spoon riding along", |b| {
        b.iter(|| {
            set_joints(
                &at_drawer,
                "kitchen",
                &[(DRAWER_JOINT, 0.4)],
                &ContactParams::default(),
            )
            .unwrap()
        })
    });
    let p = params();
    g.bench_function("open a drawer 0.4 m in projection (22 samples)", |b| {
        b.iter(|| {
            let m = open_motion(&at_drawer, "pr2", "right", DRAWER, 0.4, &p).unwrap();
            assert!(matches!(m, Opening::Done { .. }), "{m:?}");
        })
    });
    g.bench_function(
        "open the fridge door to 1.1 rad in projection (33 samples)",
        |b| {
            b.iter(|| {
                let m =
                    open_motion(&at_fridge, "pr2", "right", "iai_fridge_main", 1.1, &p).unwrap();
                assert!(matches!(m, Opening::Done { .. }), "{m:?}");
            })
        },
    );
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
