//! Benchmarks of visibility: `visible?` and `occluders` on the default kitchen seen from
//! its robot's head (CPU at 160x120 and 640x480, wgpu where an adapter exists), and on the
//! real kitchen with the real PR2 and meshes of `../shared/data/pycram` (SCENE.md § 9.2).
//! Results with date and machine are in BENCHMARKS.md.
//!
//! Run: `cargo bench --bench render`.

use std::path::PathBuf;

use criterion::{criterion_group, criterion_main, Criterion};
use spatula::predicates::{occluders, visible, VisibilityParams};
use spatula::render::{id_image, Backend, Camera, Intrinsics};
use spatula::robot::{load_urdf, UrdfOptions, PARK};
use spatula::world::{
    kitchen_world, mesh_shape, Articulation, MeshMode, ObjectOptions, Pose, World,
};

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
    let dir = std::env::var_os("SPATULA_DATA_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/data"))
        .join("pycram");
    if !dir.is_dir() {
        eprintln!("skipping the real-kitchen benchmarks: no {}", dir.display());
        return;
    }
    let kitchen = load_urdf(
        &dir.join("resources/worlds/kitchen.urdf"),
        &UrdfOptions::default(),
    )
    .unwrap();
    let pr2 = load_urdf(
        &dir.join("resources/robots/pr2.urdf"),
        &UrdfOptions::default(),
    )
    .unwrap();
    let mut joints: Vec<(&str, f64)> = PARK.to_vec();
    joints.extend([("head_pan_joint", 0.160), ("head_tilt_joint", 0.299)]);
    let mesh = |f: &str| {
        mesh_shape(
            &dir.join("resources/objects").join(f),
            MeshMode::Convex,
            [1.0; 3],
        )
        .unwrap()
    };
    let put = |w: World, n: &str, f: &str, p: Pose| {
        w.assert_object(
            "box",
            n,
            p,
            &ObjectOptions {
                mass: Some(0.1),
                shapes: Some(vec![mesh(f)]),
                ..Default::default()
            },
        )
        .unwrap()
    };
    let w = World::new()
        .assert_articulated("kitchen", Articulation::new(kitchen), Pose::identity())
        .unwrap()
        .assert_articulated(
            "pr2",
            Articulation::new(pr2).with_joints(&joints).unwrap(),
            Pose::from_xyz(0.55, 0.70, 0.0),
        )
        .unwrap();
    let w = put(w, "milk", "milk.stl", Pose::from_xyz(1.66, 0.92, 0.9435));
    let w = put(
        w,
        "cereal",
        "breakfast_cereal.stl",
        Pose::from_xyz(1.58, 0.62, 0.9577),
    );
    let w = put(w, "bowl", "bowl.stl", Pose::from_xyz(1.45, 0.45, 0.8883));
    let good = put(
        w,
        "cup",
        "jeroen_cup.stl",
        Pose::from_xyz(1.36, 0.68, 0.8557),
    );
    let occluding = good
        .move_object("cup", Pose::from_xyz(1.40, 0.86, 0.8557))
        .unwrap();
    // SCENE.md's camera: 320 x 200, 50 degrees vertical (73.4 horizontal), near 0.1, far 10.
    let cam = head_camera(
        &good,
        "pr2",
        "wide_stereo_optical_frame",
        Intrinsics {
            hfov: 2.0 * ((25f64).to_radians().tan() * 1.6).atan(),
            width: 320,
            height: 200,
            near: 0.1,
            far: 10.0,
        },
    );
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
