//! Benchmarks of the generative models: building the counter costmap of the default
//! kitchen with four constraints (on, reachable, occupancy, gaussian), warm (the world's
//! triangles already made) and cold (a new world value), one sample, and the benchmark
//! scene's counter costmap on the real kitchen (`../shared/data/pycram`). Results with
//! date and machine are in BENCHMARKS.md.
//!
//! Run: `cargo bench --bench costmap`.

use std::sync::Arc;

use criterion::{criterion_group, criterion_main, Criterion};
use rand::SeedableRng;
use spatula::bench_scene;
use spatula::costmap::{Anchor, Constraint, Costmap, CostmapOptions};
use spatula::world::{kitchen_world, Pose};

fn counter_constraints(support: &str, object: &str) -> Vec<Constraint> {
    vec![
        Constraint::Placing(object.into()),
        Constraint::On {
            support: support.into(),
            shrink: true,
        },
        Constraint::Reachable {
            robot: "pr2".into(),
            arm: "left".into(),
            inner: 0.3,
            outer: 0.95,
            sigma: None,
        },
        Constraint::Occupancy {
            padding: 0.02,
            ignore: vec![],
        },
        Constraint::Gaussian {
            center: Anchor::Object("pr2".into()),
            sigma: (0.6, 0.6),
        },
    ]
}

fn default_scene(c: &mut Criterion) {
    let w = kitchen_world();
    let cs = counter_constraints("counter", "cup-1");
    let o = CostmapOptions::default();
    let map = Costmap::build(&w, &cs, &o).unwrap();
    println!(
        "default counter costmap: {}x{} cells, {} > 0",
        map.grid().nx(),
        map.grid().ny(),
        map.support_cells()
    );
    c.bench_function(
        "costmap: counter, 4 constraints (on, reachable, occupancy, gaussian), warm",
        |b| b.iter(|| Costmap::build(&w, &cs, &o).unwrap()),
    );
    // A new world value each time: the plane triangles and collision scene are rebuilt.
    let mut k = 0u32;
    c.bench_function(
        "costmap: counter, 4 constraints, cold (new world value)",
        |b| {
            b.iter(|| {
                k += 1;
                let moved = w
                    .move_object(
                        "plate-1",
                        Pose::from_xyz(-0.40, 0.40 + (k % 7) as f64 * 1e-3, 0.75),
                    )
                    .unwrap();
                Costmap::build(&moved, &cs, &o).unwrap()
            })
        },
    );
    let mut rng = rand_pcg::Pcg64::seed_from_u64(1);
    c.bench_function("costmap: one sample", |b| b.iter(|| map.sample(&mut rng)));
    let map = Arc::new(map);
    let mut s = map.sampler(1);
    c.bench_function("costmap: one sample from a sampler stream", |b| {
        b.iter(|| s.next().unwrap())
    });
}

fn real_scene(c: &mut Criterion) {
    let Some(dir) = bench_scene::data_dir() else {
        eprintln!("skipping the real-kitchen costmap benchmarks: no real data");
        return;
    };
    let w = bench_scene::bench_world_with_objects(&dir).unwrap();
    let mut cs = counter_constraints("sink_area", "cup");
    cs.push(Constraint::VisibilityRange {
        camera: bench_scene::bench_camera(&w).unwrap(),
        max_distance: 2.5,
    });
    let o = CostmapOptions::default();
    let map = Costmap::build(&w, &cs, &o).unwrap();
    println!(
        "real counter costmap: {}x{} cells, {} > 0",
        map.grid().nx(),
        map.grid().ny(),
        map.support_cells()
    );
    c.bench_function(
        "costmap: real kitchen sink_area, 5 constraints (+ visibility range), warm",
        |b| b.iter(|| Costmap::build(&w, &cs, &o).unwrap()),
    );
    let mut k = 0u32;
    c.bench_function(
        "costmap: real kitchen sink_area, 5 constraints, cold",
        |b| {
            b.iter(|| {
                k += 1;
                let moved = w
                    .move_object(
                        "cereal",
                        Pose::from_xyz(1.58, 0.62 + (k % 7) as f64 * 1e-3, 0.9577),
                    )
                    .unwrap();
                Costmap::build(&moved, &cs, &o).unwrap()
            })
        },
    );
}

criterion_group!(benches, default_scene, real_scene);
criterion_main!(benches);
