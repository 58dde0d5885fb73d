//! Benchmarks of visibility: `visible?` and `occluders` on the default kitchen seen from
//! its robot's head (CPU at 160x120 and 640x480, wgpu where an adapter exists), and on the
//! real kitchen with the real PR2 and meshes of `../shared/data/pycram` (SCENE.md § 9.2).
//! Results with date and machine are in BENCHMARKS.md.
//!
//! Run: `cargo bench --bench render`.

use criterion::{criterion_group, criterion_main, Criterion};
use spatula::bench_scene;
use spatula::predicates::{occluders, visible, VisibilityParams};
use spatula::render::{id_image, Backend, Camera, Intrinsics};
use spatula::world::{kitchen_world, Pose, World};

fn head_camera(w: &World, robot: &str, link: &str, i: Intrinsics) -> Camera {
    let o = w.object(robot).unwrap();
    let l = o.articulation().unwrap().model().link(link).unwrap();
    Camera::new(o.link_pose(l).unwrap(), i).unwrap()
}

fn params(backend: Backend) -> VisibilityParams {
    VisibilityParams {
        backend,
        ..VisibilityParams::default()
    }
}

fn default_scene(c: &mut Criterion) {
    let k = kitchen_world();
    let small = head_camera(
        &k,
        "pr2",
        "wide_stereo_optical_frame",
        Intrinsics::default(),
    );
    let large = head_camera(
        &k,
        "pr2",
        "wide_stereo_optical_frame",
        Intrinsics {
            width: 640,
            height: 480,
            ..Intrinsics::default()
        },
    );
    let hidden = k
        .move_object("cup-1", Pose::from_xyz(1.35, 0.32, 0.9))
        .unwrap();
    let mut backends = vec![("cpu", Backend::Cpu)];
    if id_image(&World::new(), &small, None, Backend::Gpu).is_ok() {
        backends.push(("gpu", Backend::Gpu));
    } else {
        eprintln!(
            "no wgpu adapter: GPU benchmarks skipped ({})",
            spatula::render::gpu_status()
        );
    }
    for (name, b) in backends {
        let p = params(b);
        c.bench_function(
            &format!("visible? cup-1, default scene, 160x120, {name}"),
            |x| x.iter(|| assert!(visible(&k, &small, "cup-1", &p).unwrap())),
        );
        c.bench_function(
            &format!("occluders of cup-1 (none), 160x120, {name}"),
            |x| x.iter(|| assert!(occluders(&k, &small, "cup-1", &p).unwrap().is_empty())),
        );
        c.bench_function(
            &format!("occluders of mondamin hidden by the cup, 160x120, {name}"),
            |x| {
                x.iter(|| {
                    assert_eq!(
                        occluders(&hidden, &small, "mondamin", &p).unwrap(),
                        vec!["cup-1"]
                    )
                })
            },
        );
        c.bench_function(
            &format!("visible? cup-1, default scene, 640x480, {name}"),
            |x| x.iter(|| assert!(visible(&k, &large, "cup-1", &p).unwrap())),
        );
        c.bench_function(&format!("whole ID image, 160x120, {name}"), |x| {
            x.iter(|| id_image(&k, &small, None, b).unwrap())
        });
    }
}

fn real_scene(c: &mut Criterion) {
    let Some(dir) = bench_scene::data_dir() else {
        eprintln!("skipping the real-kitchen benchmarks: no real data (set SPATULA_DATA_DIR)");
        return;
    };
    let good = bench_scene::bench_world_with_objects(&dir).unwrap();
    let occluding = good
        .move_object("cup", {
            let [x, y, z] = bench_scene::OCCLUDING;
            Pose::from_xyz(x, y, z)
        })
        .unwrap();
    // SCENE.md's camera: 320 x 200, 50 degrees vertical (73.4 horizontal), near 0.1, far 10.
    let cam = bench_scene::bench_camera(&good).unwrap();
    let p = params(Backend::Cpu);
    let r = spatula::predicates::visibility_report(&good, &cam, "milk", &p).unwrap();
    let o = spatula::predicates::visibility_report(&occluding, &cam, "milk", &p).unwrap();
    println!(
        "real kitchen, milk at GOOD: ratio {:.3} ({} px); at OCCLUDING: ratio {:.3}, occluders {:?}",
        r.ratio, r.expected_pixels, o.ratio, o.occluders
    );
    c.bench_function(
        "visible? milk, real kitchen and PR2, 320x200, cpu (cup at GOOD)",
        |x| x.iter(|| assert!(visible(&good, &cam, "milk", &p).unwrap())),
    );
    c.bench_function(
        "occluders of milk, real kitchen, 320x200, cpu (cup OCCLUDING)",
        |x| x.iter(|| occluders(&occluding, &cam, "milk", &p).unwrap()),
    );
}

criterion_group!(benches, default_scene, real_scene);
criterion_main!(benches);
