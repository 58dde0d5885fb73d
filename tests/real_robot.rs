//! Contract: the real PR2 and the real kitchen of `../shared/data/pycram` load completely,
//! and forward kinematics of the benchmark's joint state reproduces the frame poses that
//! `../shared/bench/SCENE.md` lists (derived there from the URDF's joint origins).
//!
//! Outside CI a missing data folder skips these tests with a message; under `CI=true` it is
//! a failure.

mod common;

use common::data_dir;

use spatula::geometry::Pose;
use spatula::robot::{discover_arms, load_urdf, JointKind, Model, UrdfOptions};

/// The joint state of SCENE.md § 5.
pub fn bench_state(m: &Model) -> Vec<f64> {
    let mut s = m.zero_state();
    let set = [
        ("torso_lift_joint", 0.0),
        ("head_pan_joint", 0.160),
        ("head_tilt_joint", 0.299),
        ("r_shoulder_pan_joint", -1.712),
        ("r_shoulder_lift_joint", -0.256),
        ("r_upper_arm_roll_joint", -1.463),
        ("r_elbow_flex_joint", -2.12),
        ("r_forearm_roll_joint", 1.766),
        ("r_wrist_flex_joint", -0.07),
        ("r_wrist_roll_joint", 0.051),
        ("l_shoulder_pan_joint", 1.712),
        ("l_shoulder_lift_joint", -0.264),
        ("l_upper_arm_roll_joint", 1.38),
        ("l_elbow_flex_joint", -2.12),
        ("l_forearm_roll_joint", 16.996),
        ("l_wrist_flex_joint", -0.073),
        ("l_wrist_roll_joint", 0.0),
    ];
    for (name, v) in set {
        let k = m.joint(name).unwrap();
        m.check_value(k, v).unwrap();
        s[k] = v;
    }
    m.resolve_mimics(&mut s);
    s
}

fn close(p: &Pose, xyz: [f64; 3], q: Option<[f64; 4]>, what: &str) {
    let a = p.xyz();
    for i in 0..3 {
        assert!((a[i] - xyz[i]).abs() < 2e-4, "{what}: {p} vs {xyz:?}");
    }
    if let Some(q) = q {
        let b = Pose::try_new(xyz, q).unwrap();
        assert!(p.angle_to(&b) < 1e-3, "{what}: {p} vs {q:?}");
    }
}

#[test]
fn the_pr2_loads_with_every_link_joint_and_mesh() {
    let Some(dir) = data_dir() else { return };
    let m = load_urdf(
        &dir.join("resources/robots/pr2.urdf"),
        &UrdfOptions::default(),
    )
    .unwrap();
    assert_eq!(m.links().len(), 88);
    assert_eq!(m.joints().len(), 87);
    let count = |k: JointKind| m.joints().iter().filter(|j| j.kind == k).count();
    assert_eq!(count(JointKind::Fixed), 42);
    assert_eq!(count(JointKind::Revolute), 21);
    assert_eq!(count(JointKind::Continuous), 19);
    assert_eq!(count(JointKind::Prismatic), 5);
    // Every link that names collision meshes has shapes.
    let with_collision = m.links().iter().filter(|l| !l.collision.is_empty()).count();
    assert!(
        with_collision >= 40,
        "{with_collision} links with collision shapes"
    );
    let arms = discover_arms(&m);
    let names: Vec<&str> = arms.iter().map(|a| a.name.as_str()).collect();
    assert_eq!(names, vec!["left", "right"]);
    for a in &arms {
        assert_eq!(a.joints.len(), 7, "{}", a.name);
        assert_eq!(m.links()[a.base].name, "torso_lift_link");
    }
}

#[test]
fn forward_kinematics_matches_the_benchmark_frames() {
    let Some(dir) = data_dir() else { return };
    let m = load_urdf(
        &dir.join("resources/robots/pr2.urdf"),
        &UrdfOptions::default(),
    )
    .unwrap();
    let base = Pose::from_xyz(0.55, 0.70, 0.0);
    let poses: Vec<Pose> = m
        .link_poses(&bench_state(&m))
        .iter()
        .map(|p| base.compose(p))
        .collect();
    let at = |name: &str| poses[m.link(name).unwrap()];
    close(
        &at("wide_stereo_optical_frame"),
        [0.64295, 0.75621, 1.26155],
        Some([0.61254, -0.52161, 0.38505, -0.45217]),
        "camera",
    );
    close(
        &at("r_gripper_tool_frame"),
        [0.8890, 0.2331, 0.8828],
        Some([-0.0108, -0.01579, 0.20893, 0.97774]),
        "right tool",
    );
    close(
        &at("l_gripper_tool_frame"),
        [0.8846, 1.1573, 0.9181],
        Some([0.00998, -0.04978, -0.21685, 0.97488]),
        "left tool",
    );
    close(
        &at("r_shoulder_pan_link"),
        [0.50, 0.512, 0.7907],
        None,
        "right shoulder",
    );
    close(
        &at("l_shoulder_pan_link"),
        [0.50, 0.888, 0.7907],
        None,
        "left shoulder",
    );
}

#[test]
fn the_kitchen_loads_with_its_counter_where_the_benchmark_says() {
    let Some(dir) = data_dir() else { return };
    let m = load_urdf(
        &dir.join("resources/worlds/kitchen.urdf"),
        &UrdfOptions::default(),
    )
    .unwrap();
    assert_eq!(m.links().len(), 84);
    assert_eq!(m.joints().len(), 83);
    let poses = m.link_poses(&m.zero_state());
    let sink = poses[m.link("sink_area").unwrap()];
    close(&sink, [1.535, 0.29, 0.41], None, "sink_area frame");
    assert!((sink.yaw().abs() - std::f64::consts::PI).abs() < 1e-9);
    // The sink area mesh: a static link, so exact triangles; its top at z = 0.853725.
    let link = &m.links()[m.link("sink_area").unwrap()];
    let top = link
        .collision
        .iter()
        .map(|s| s.aabb(&sink).1[2])
        .fold(f64::NEG_INFINITY, f64::max);
    assert!((top - 0.853725).abs() < 1e-5, "top {top}");
}

#[test]
fn spatula_pr2_has_the_kinematics_of_the_real_pr2() {
    let Some(dir) = data_dir() else { return };
    let real = load_urdf(
        &dir.join("resources/robots/pr2.urdf"),
        &UrdfOptions::default(),
    )
    .unwrap();
    let own = spatula::robot::spatula_pr2();
    let real_poses = real.link_poses(&bench_state(&real));
    let own_poses = own.link_poses(&bench_state(&own));
    let mut compared = 0;
    for (i, l) in own.links().iter().enumerate() {
        let j = real
            .link(&l.name)
            .unwrap_or_else(|_| panic!("{} not in the real PR2", l.name));
        assert!(
            own_poses[i].distance(&real_poses[j]) < 1e-9
                && own_poses[i].angle_to(&real_poses[j]) < 1e-9,
            "{}: {} vs {}",
            l.name,
            own_poses[i],
            real_poses[j]
        );
        compared += 1;
    }
    assert_eq!(compared, own.links().len());
    assert!(compared >= 40);
}

/// The benchmark scene: the real kitchen, the real PR2 in its § 5 state, the cup at GOOD.
fn bench_world(dir: &std::path::Path) -> spatula::world::World {
    use spatula::world::{mesh_shape, Articulation, MeshMode, ObjectOptions, World};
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
    let state = bench_state(&pr2);
    let robot = Articulation::new(pr2).with_state(state).unwrap();
    let cup = mesh_shape(
        &dir.join("resources/objects/jeroen_cup.stl"),
        MeshMode::Convex,
        [1.0; 3],
    )
    .unwrap();
    World::new()
        .assert_articulated("kitchen", Articulation::new(kitchen), Pose::identity())
        .unwrap()
        .assert_articulated("pr2", robot, Pose::from_xyz(0.55, 0.70, 0.0))
        .unwrap()
        .assert_object(
            "cup",
            "cup",
            Pose::from_xyz(1.36, 0.68, 0.8557),
            &ObjectOptions {
                mass: Some(0.1),
                shapes: Some(vec![cup]),
                ..Default::default()
            },
        )
        .unwrap()
}

#[test]
fn on_the_real_scene_the_pr2_reaches_good_but_not_far() {
    use spatula::predicates::{reachable, ReachParams};
    let Some(dir) = data_dir() else { return };
    let w = bench_world(&dir);
    let p = ReachParams::default();
    assert!(reachable(&w, "pr2", "cup", None, &p).unwrap(), "GOOD");
    let far = w
        .move_object("cup", Pose::from_xyz(1.52, 0.70, 0.8557))
        .unwrap();
    assert!(!reachable(&far, "pr2", "cup", None, &p).unwrap(), "FAR");
}

#[test]
fn on_the_real_scene_a_box_in_front_of_the_cup_blocks_it() {
    use spatula::predicates::{blocking, BlockingParams};
    use spatula::world::{Geometry, ObjectOptions, Shape};
    let Some(dir) = data_dir() else { return };
    let w = bench_world(&dir);
    let params = BlockingParams::default();
    assert!(blocking(&w, "pr2", "cup", &params).unwrap().is_empty());
    let board = Shape::at(
        Geometry::Box {
            size: [0.02, 0.3, 0.25],
        },
        Pose::from_xyz(0.0, 0.0, 0.125),
    )
    .unwrap();
    let blocked = w
        .assert_object(
            "box",
            "board",
            Pose::from_xyz(1.29, 0.68, 0.8538),
            &ObjectOptions {
                shapes: Some(vec![board]),
                ..Default::default()
            },
        )
        .unwrap();
    assert_eq!(
        blocking(&blocked, "pr2", "cup", &params).unwrap(),
        vec!["board"]
    );
}

#[test]
fn a_kitchen_link_is_a_support_for_the_sampler() {
    use spatula::costmap::{PoseOnOptions, PoseOnSampler};
    let Some(dir) = data_dir() else { return };
    let w = bench_world(&dir);
    let mut s = PoseOnSampler::new(&w, "sink_area", "cup", PoseOnOptions::default()).unwrap();
    for _ in 0..20 {
        let p = s.next_pose().unwrap();
        let [x, y, z] = p.xyz();
        assert!((z - (0.853725 + 1e-4)).abs() < 1e-5, "{p}");
        assert!(
            (1.2409..=1.8285).contains(&x) && (-0.7435..=1.3235).contains(&y),
            "{p}"
        );
    }
}

/// The benchmark scene with the milk, cereal and bowl too (SCENE.md § 4, nominal poses).
fn bench_world_with_objects(dir: &std::path::Path) -> spatula::world::World {
    use spatula::world::{mesh_shape, MeshMode, ObjectOptions};
    let mut w = bench_world(dir);
    for (name, file, [x, y, z]) in [
        ("milk", "milk.stl", [1.66, 0.92, 0.9435]),
        ("cereal", "breakfast_cereal.stl", [1.58, 0.62, 0.9577]),
        ("bowl", "bowl.stl", [1.45, 0.45, 0.8883]),
    ] {
        let shape = mesh_shape(
            &dir.join("resources/objects").join(file),
            MeshMode::Convex,
            [1.0; 3],
        )
        .unwrap();
        w = w
            .assert_object(
                "box",
                name,
                Pose::from_xyz(x, y, z),
                &ObjectOptions {
                    mass: Some(0.1),
                    shapes: Some(vec![shape]),
                    ..Default::default()
                },
            )
            .unwrap();
    }
    w
}

/// SCENE.md § 9.2's camera: the PR2's wide_stereo_optical_frame, 320 x 200, 50° vertical.
fn bench_camera(w: &spatula::world::World) -> spatula::render::Camera {
    use spatula::render::{Camera, Intrinsics};
    let o = w.object("pr2").unwrap();
    let l = o
        .articulation()
        .unwrap()
        .model()
        .link("wide_stereo_optical_frame")
        .unwrap();
    Camera::new(
        o.link_pose(l).unwrap(),
        Intrinsics {
            hfov: 2.0 * ((25f64).to_radians().tan() * 1.6).atan(),
            width: 320,
            height: 200,
            near: 0.1,
            far: 10.0,
        },
    )
    .unwrap()
}

#[test]
fn on_the_real_scene_the_milk_is_visible_until_the_cup_stands_in_front() {
    use spatula::predicates::{visibility_report, VisibilityParams};
    use spatula::render::Backend;
    let Some(dir) = data_dir() else { return };
    let w = bench_world_with_objects(&dir);
    let cam = bench_camera(&w);
    let p = VisibilityParams {
        backend: Backend::Cpu,
        ..VisibilityParams::default()
    };
    // SCENE.md § 10: GOOD — fully visible, about 465 pixels; OCCLUDING — pct about 0.61.
    let good = visibility_report(&w, &cam, "milk", &p).unwrap();
    assert!(good.visible && good.ratio > 0.97, "{good:?}");
    assert!((440..=490).contains(&good.expected_pixels), "{good:?}");
    let occluding = w
        .move_object("cup", Pose::from_xyz(1.40, 0.86, 0.8557))
        .unwrap();
    let r = visibility_report(&occluding, &cam, "milk", &p).unwrap();
    assert!(!r.visible && (0.55..0.68).contains(&r.ratio), "{r:?}");
    assert_eq!(r.occluders[0].0, "cup");
}

#[test]
fn on_the_real_scene_gpu_and_cpu_count_the_same_pixels() {
    use spatula::render::{three_renders, Backend};
    let Some(dir) = data_dir() else { return };
    let w = bench_world_with_objects(&dir);
    let cam = bench_camera(&w);
    if spatula::render::id_image(&w, &cam, None, Backend::Gpu).is_err() {
        eprintln!(
            "skipped: no wgpu adapter ({})",
            spatula::render::gpu_status()
        );
        return;
    }
    let occluding = w
        .move_object("cup", Pose::from_xyz(1.40, 0.86, 0.8557))
        .unwrap();
    for (world, target) in [
        (&w, "milk"),
        (&w, "cereal"),
        (&w, "bowl"),
        (&occluding, "milk"),
        (&w, "sink_area"),
    ] {
        let e = world.resolve(target).unwrap();
        let a = three_renders(world, e, &cam, Backend::Cpu).unwrap();
        let b = three_renders(world, e, &cam, Backend::Gpu).unwrap();
        let seen = |r: &spatula::render::ThreeRenders| r.seen.iter().flatten().count();
        let close =
            |x: usize, y: usize| (x as f64 - y as f64).abs() <= 3.0 + 0.03 * x.max(y) as f64;
        assert!(
            close(a.expected, b.expected)
                && close(a.mask.len(), b.mask.len())
                && close(seen(&a), seen(&b)),
            "{target}: cpu {} {} {} vs gpu {} {} {}",
            a.expected,
            a.mask.len(),
            seen(&a),
            b.expected,
            b.mask.len(),
            seen(&b)
        );
    }
}
