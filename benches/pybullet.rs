//! Benchmarks of robots other people wrote (`../shared/data/pybullet_data`): loading the
//! Franka Panda with its meshes, `reachable?` of an object on PyBullet's table by it, and the
//! projection of `plans/panda-table.scm` (three picks and places into a tray) in a session
//! that has the scene already. Skips without the data. Results are in BENCHMARKS.md.
//!
//! Run: `cargo bench --bench pybullet`.

use std::path::PathBuf;

use criterion::{criterion_group, criterion_main, Criterion};
use spatula::predicates::{reachable, ReachParams};
use spatula::robot::{load_urdf, UrdfOptions};
use spatula::world::{Articulation, Motion, Object, Pose, World};

fn data_dir() -> Option<PathBuf> {
    let d = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/data/pybullet_data");
    if !d.is_dir() {
        eprintln!(
            "skipping: no {} (the pybullet_data of ../shared)",
            d.display()
        );
        return None;
    }
    Some(d)
}

fn panda(c: &mut Criterion) {
    let Some(dir) = data_dir() else { return };
    let urdf = dir.join("franka_panda/panda.urdf");
    let cold = UrdfOptions {
        cache: false,
        ..UrdfOptions::default()
    };
    let mut g = c.benchmark_group("panda");
    g.sample_size(20);
    g.bench_function("load the Panda with its meshes (no cache)", |b| {
        b.iter(|| load_urdf(&urdf, &cold).unwrap())
    });
    g.finish();

    let load = |f: &str| load_urdf(&dir.join(f), &UrdfOptions::default()).unwrap();
    let lego = Object::from_model(
        "lego",
        "lego",
        load("lego/lego.urdf"),
        Pose::from_xyz(-0.2, 0.1, 0.6411),
        None,
        Motion::Dynamic,
    )
    .unwrap();
    let w = World::new()
        .assert_articulated(
            "table",
            Articulation::new(load("table/table.urdf")),
            Pose::identity(),
        )
        .unwrap()
        .assert_articulated(
            "panda",
            Articulation::new(load("franka_panda/panda.urdf"))
                .parked()
                .unwrap(),
            Pose::from_xyz(-0.6, 0.0, 0.625),
        )
        .unwrap()
        .insert(lego)
        .unwrap();
    let params = ReachParams::default();
    assert!(reachable(&w, "panda", "lego", None, &params).unwrap());
    c.bench_function("reachable? of the lego on the table by the Panda", |b| {
        b.iter(|| reachable(&w, "panda", "lego", None, &params).unwrap())
    });

    let mut s = spatula::Session::with_seed(0).unwrap();
    let plan = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("plans/panda-table.scm");
    s.eval_file(&plan).unwrap();
    s.eval("(set-trace-output! #f)").unwrap();
    let mut g = c.benchmark_group("panda plan");
    g.sample_size(20);
    g.bench_function(
        "project plans/panda-table.scm (three picks and places)",
        |b| {
            b.iter(|| {
                let v = s.eval("(caddr (tidy-up))").unwrap();
                assert_eq!(v[0].as_bool(), Some(true));
            })
        },
    );
    g.finish();
}

criterion_group!(benches, panda);
criterion_main!(benches);
