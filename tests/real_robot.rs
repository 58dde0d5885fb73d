//! Contract: the real PR2 and the real kitchen of `../shared/data/pycram` load completely,
//! and forward kinematics of the benchmark's joint state reproduces the frame poses that
//! `../shared/bench/SCENE.md` lists (derived there from the URDF's joint origins).
//!
//! Outside CI a missing data folder skips these tests with a message; under `CI=true` it is
//! a failure.
#![cfg(feature = "bench")]

mod common;

use common::data_dir;
use spatula::bench_scene::{bench_camera, bench_world, bench_world_with_objects};

fn robot_state_of(m: &Model) -> Vec<f64> {
    spatula::bench_scene::robot_state(m).unwrap()
}

use spatula::geometry::Pose;
use spatula::robot::{description::suggest, load_urdf, Description, JointKind, Model, UrdfOptions};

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
    // Both the shipped description and the one suggested from the URDF alone find the arms.
    for d in [Description::for_model(&m), suggest(&m)] {
        let names: Vec<&str> = d.arms.iter().map(|a| a.name.as_str()).collect();
        assert_eq!(names, vec!["left", "right"]);
        for a in &d.arms {
            assert_eq!(a.joints.len(), 7, "{}", a.name);
            assert_eq!(m.links()[a.base].name, "torso_lift_link");
        }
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
        .link_poses(&robot_state_of(&m))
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
    let real_poses = real.link_poses(&robot_state_of(&real));
    let own_poses = own.link_poses(&robot_state_of(&own));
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

#[test]
fn on_the_real_scene_the_pr2_reaches_good_but_not_far() {
    use spatula::predicates::{reachable, ReachParams};
    let Some(dir) = data_dir() else { return };
    let w = bench_world(&dir).unwrap();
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
    let w = bench_world(&dir).unwrap();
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
    let w = bench_world(&dir).unwrap();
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

#[test]
fn on_the_real_scene_the_milk_is_visible_until_the_cup_stands_in_front() {
    use spatula::predicates::{visibility_report, VisibilityParams};
    use spatula::render::Backend;
    let Some(dir) = data_dir() else { return };
    let w = bench_world_with_objects(&dir).unwrap();
    let cam = bench_camera(&w).unwrap();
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
    let w = bench_world_with_objects(&dir).unwrap();
    let cam = bench_camera(&w).unwrap();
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
        let close =
            |x: usize, y: usize| (x as f64 - y as f64).abs() <= 3.0 + 0.03 * x.max(y) as f64;
        // Pixel by pixel: what the scene render shows at each of the target's pixels (the
        // target itself, an occluder, nothing) is the same part on both backends.
        let gpu_seen: std::collections::HashMap<u32, Option<usize>> =
            b.mask.iter().copied().zip(b.seen.iter().copied()).collect();
        let differing = a
            .mask
            .iter()
            .zip(&a.seen)
            .filter(|(px, part)| gpu_seen.get(px) != Some(part))
            .count();
        assert!(
            close(a.expected, b.expected)
                && close(a.mask.len(), b.mask.len())
                && differing as f64 <= 3.0 + 0.03 * a.mask.len() as f64,
            "{target}: cpu {} {}, gpu {} {}, {differing} pixels see different parts",
            a.expected,
            a.mask.len(),
            b.expected,
            b.mask.len(),
        );
    }
}

#[test]
fn costmaps_on_the_real_kitchen_counters_are_not_empty() {
    use spatula::costmap::{Constraint, Costmap, CostmapOptions};
    use spatula::predicates::{reachable, ReachParams};
    use std::sync::Arc;
    let Some(dir) = data_dir() else { return };
    let w = bench_world_with_objects(&dir).unwrap();
    let on = |s: &str| Constraint::On {
        support: s.into(),
        shrink: true,
    };
    let occupancy = Constraint::Occupancy {
        padding: 0.02,
        ignore: vec![],
    };
    // (The island mesh `kitchen_island` lies 3 mm under its collision box
    // `kitchen_island_surface`: that box is what things stand on.)
    for support in ["sink_area", "kitchen_island_surface", "table_area_main"] {
        let map = Costmap::build(
            &w,
            &[
                Constraint::Placing("cup".into()),
                on(support),
                occupancy.clone(),
            ],
            &CostmapOptions::default(),
        )
        .unwrap_or_else(|e| panic!("{support}: {e}"));
        assert!(
            map.support_cells() > 20,
            "{support}: {} cells",
            map.support_cells()
        );
    }
    // The benchmark's query: the counter in front of the robot, reachable, free, in view.
    let reach = |arm: &str| Constraint::Reachable {
        robot: "pr2".into(),
        arm: arm.into(),
        inner: 0.3,
        outer: 0.95,
        sigma: None,
    };
    let counter = (1.2409, 1.8285, -0.7435, 1.3235);
    for arm in ["left", "right"] {
        let map = Arc::new(
            Costmap::build(
                &w,
                &[
                    Constraint::Placing("cup".into()),
                    on("sink_area"),
                    reach(arm),
                    occupancy.clone(),
                    Constraint::VisibilityRange {
                        camera: bench_camera(&w).unwrap(),
                        max_distance: 2.5,
                    },
                ],
                &CostmapOptions::default(),
            )
            .unwrap(),
        );
        let poses: Vec<Pose> = map.sampler(0).take(100).collect();
        let mut ok = 0;
        for p in &poses {
            let [x, y, z] = p.xyz();
            assert!((z - (0.853725 + 1e-4) - 0.0).abs() < 0.01, "{p}");
            assert!(
                x > counter.0 && x < counter.1 && y > counter.2 && y < counter.3,
                "{p}"
            );
            let w2 = w.move_object("cup", *p).unwrap();
            if reachable(&w2, "pr2", "cup", Some(arm), &ReachParams::default()).unwrap() {
                ok += 1;
            }
        }
        eprintln!("real PR2, {arm} arm: {ok} of 100 costmap samples reachable");
        assert!(ok >= 80, "{arm}: {ok} of 100 reachable");
    }
}

#[test]
fn the_benchmark_query_gives_scene_md_verdicts_at_its_fixed_poses() {
    use spatula::bench::query::{Candidates, Query, Verdict, BAD};
    use spatula::bench_scene::{FAR, GOOD, OCCLUDING};
    let Some(dir) = data_dir() else {
        eprintln!("skipped: no real data");
        return;
    };
    let q = Query::on_bench_scene(&dir).unwrap();
    // The base state: everything settled, the cup resting on the counter at GOOD.
    let cp = spatula::physics::ContactParams::default();
    assert_eq!(
        spatula::predicates::contacts(&q.world, "cup", &cp).unwrap(),
        ["sink_area"]
    );
    let verdict = |p: [f64; 3]| q.check(p[0], p[1]).unwrap().verdict;
    assert_eq!(verdict(GOOD), Verdict::Solution);
    assert_eq!(verdict(BAD), Verdict::Unstable);
    assert_eq!(verdict(OCCLUDING), Verdict::Hidden);
    assert_eq!(verdict(FAR), Verdict::Unreachable);
    // § 11: the first candidate of seed 0 is already a solution.
    let (x, y) = Candidates::new(0).next().unwrap();
    assert_eq!(q.check(x, y).unwrap().verdict, Verdict::Solution);
    let run = q.run(0, 3, 100).unwrap();
    assert_eq!(run.solutions().len(), 3);
    assert_eq!(run.solutions()[0], (x, y));
}

#[test]
fn the_benchmark_query_answers_alike_on_any_thread_count() {
    use spatula::bench::query::Query;
    let Some(dir) = data_dir() else {
        eprintln!("skipped: no real data");
        return;
    };
    let q = Query::on_bench_scene(&dir).unwrap();
    let answer = |seed: u64, threads: usize| -> Vec<_> {
        q.run_on(seed, 6, 200, threads)
            .unwrap()
            .checked
            .iter()
            .map(|c| (c.at, c.verdict))
            .collect()
    };
    for seed in [0, 3] {
        let serial = answer(seed, 1);
        // Rejections by every conjunct, so the order of reading verdicts matters.
        let rejected = q.run_on(seed, 6, 200, 1).unwrap().rejected();
        assert!(serial.len() > 6, "seed {seed}: {rejected:?}");
        for threads in [2, 3, 8] {
            assert_eq!(
                answer(seed, threads),
                serial,
                "seed {seed}, {threads} threads"
            );
        }
    }
}

#[test]
fn clutter_stands_on_its_supports_and_leaves_the_query_alone() {
    use spatula::bench::query::Query;
    use spatula::bench_scene::{cluttered, CLUTTER_SUPPORTS, GOOD};
    let Some(dir) = data_dir() else {
        eprintln!("skipped: no real data");
        return;
    };
    let q = Query::on_bench_scene(&dir).unwrap();
    let w = cluttered(&q.world, 60, 1).unwrap();
    let clutter: Vec<String> = w
        .objects()
        .map(|o| o.name().to_string())
        .filter(|n| n.starts_with("clutter-"))
        .collect();
    assert_eq!(
        clutter.len(),
        56,
        "60 objects besides the kitchen and the robot"
    );
    let cp = spatula::physics::ContactParams::default();
    let mut supports = std::collections::BTreeSet::new();
    for n in &clutter {
        // Each stands on one support and touches nothing else.
        let touching = spatula::predicates::contacts(&w, n, &cp).unwrap();
        assert_eq!(touching.len(), 1, "{n} touches {touching:?}");
        supports.insert(touching[0].clone());
    }
    assert!(
        supports.len() >= 2,
        "clutter on {supports:?} of {CLUTTER_SUPPORTS:?}"
    );
    let sp = spatula::physics::StabilityParams::default();
    for n in clutter.iter().step_by(7) {
        assert!(
            spatula::predicates::stable(&w, n, &sp).unwrap(),
            "{n} falls"
        );
    }
    // The cup's check simulates the same island, with the same outcome, among the clutter.
    let report = |w: &spatula::world::World| {
        let w = w
            .move_object(
                "cup",
                spatula::world::Pose::from_xyz(GOOD[0], GOOD[1], GOOD[2]),
            )
            .unwrap();
        let r = spatula::predicates::stability_report(&w, "cup", &q.stability).unwrap();
        (r.motions.len(), r.fixed, r.steps, r.motions[0].end)
    };
    assert_eq!(report(&w), report(&q.world));
}

/// The benchmark cup dropped 2 mm onto the real counter (a triangle mesh) comes to rest
/// upright, wherever it lands within a micrometre: it used to rock by 0.03 rad for the whole
/// 0.5 s (rapier's contact points recycled at its 1 m length unit), so SCENE.md's verdict
/// (final pose within 1 cm and 0.03 rad) flipped between these three places.
#[test]
fn the_benchmark_cup_dropped_onto_the_real_counter_comes_to_rest() {
    use spatula::physics::{simulate, Judge, StabilityParams, StopWhen};
    let Some(dir) = data_dir() else { return };
    let w = bench_world(&dir).unwrap();
    let cup = w.index_of("cup").unwrap();
    // The simulation itself, not the shortcut that reads this case off the scene.
    let scene = StabilityParams {
        judge: Judge::Final,
        max_rotation: 0.03,
        shortcut: false,
        ..StabilityParams::default()
    };
    for (x, y) in [
        (1.296314493995144, 0.4548220651724115),
        (1.296315493995144, 0.4548220651724115),
        (1.296314, 0.454822),
    ] {
        let placed = w.move_object("cup", Pose::from_xyz(x, y, 0.8557)).unwrap();
        let r = simulate(&placed, &[cup], &scene, StopWhen::AllDecided);
        let m = r.motion(cup).unwrap();
        assert!(
            !m.moved && m.rotation < 0.005 && m.translation < 0.003,
            "at ({x}, {y}): moved {:.4} m, turned {:.4} rad",
            m.translation,
            m.rotation
        );
        // At rest before the horizon: the simulation stopped when it fell asleep.
        assert!(r.time < scene.duration, "still moving after {} s", r.time);
    }
}

/// Every predicate on seed 0's first 40 candidates agrees with the independent PyBullet
/// engine's verdicts (`../shared/peer/pybullet`), SCENE.md's definitions on both sides.
#[test]
fn seed_0s_verdicts_agree_with_the_pybullet_peer() {
    use spatula::bench::query::Query;
    use spatula::bench::verdicts::{compare, peer_file, read_peer, verdicts};
    let Some(dir) = data_dir() else { return };
    let Some(file) = peer_file(&dir) else {
        assert!(
            std::env::var("CI").is_err(),
            "no ../shared/peer/pybullet/verdicts_v2_seeds0-4.jsonl"
        );
        return;
    };
    let q = Query::on_bench_scene(&dir).unwrap();
    let mine = verdicts(&q, &[0], 40).unwrap();
    let a = compare(&mine, &read_peer(&file).unwrap()).unwrap();
    assert_eq!(a.compared, 40);
    assert!(
        a.differences.is_empty(),
        "{:?}",
        a.differences
            .iter()
            .map(|(name, v, p)| format!(
                "{name} at #{} ({}, {}): peer {:?}",
                v.i, v.x, v.y, p.verdicts
            ))
            .collect::<Vec<_>>()
    );
}

/// SCENE.md § 9.3's `reachable` aims at the cup's origin raised by 8 cm with fixed world
/// orientations; spatula's aims at the middle of the cup's bounding box with the side grasp
/// turned towards the object from the robot. At the arm's reach limit the two differ: seed
/// 2's candidate 4 is within 1 cm by SCENE.md's targets (as PyBullet finds), not by
/// spatula's, even with SCENE.md's tolerances.
#[test]
fn the_benchmark_reaches_scene_md_targets_not_spatula_grasps() {
    use spatula::bench::query::Query;
    let Some(dir) = data_dir() else { return };
    let q = Query::on_bench_scene(&dir).unwrap();
    let w = q.place(1.490601, 0.806548).unwrap();
    assert!(q.reachable(&w).unwrap());
    assert!(!spatula::predicates::reachable(&w, "pr2", "cup", None, &q.reach).unwrap());
    // Beyond the limit neither reaches; well inside both do.
    let far = q
        .place(spatula::bench_scene::FAR[0], spatula::bench_scene::FAR[1])
        .unwrap();
    assert!(!q.reachable(&far).unwrap());
    let good = q.place(1.36, 0.68).unwrap();
    assert!(q.reachable(&good).unwrap());
    assert!(spatula::predicates::reachable(&good, "pr2", "cup", None, &q.reach).unwrap());
}

/// No stability verdict hangs on a micrometre: the first 20 candidates of seed 7 keep theirs
/// when moved by ±1 µm or 0.1 mm, and the cups that stay end upright.
#[test]
fn stability_verdicts_survive_a_micrometre() {
    use spatula::bench::perturbation::perturbation;
    use spatula::bench::query::Query;
    let Some(dir) = data_dir() else { return };
    let q = Query::on_bench_scene(&dir).unwrap();
    let simulated = spatula::physics::StabilityParams {
        shortcut: false,
        ..q.stability
    };
    let p = perturbation(&q, &simulated, 7, 20).unwrap();
    assert!(p.flips.is_empty(), "{:?}", p.flips);
    assert!(p.median_tilt < 0.005, "median final tilt {}", p.median_tilt);
}

/// Deciding the cup standing on the counter without simulating gives the simulation's
/// verdicts, under SCENE.md's stability and spatula's default, and decides most candidates
/// (the rest overlap the bowl or the cereal box, or stand within 5 mm of something).
#[test]
fn the_shortcut_gives_the_simulations_verdicts_on_the_real_counter() {
    use spatula::bench::query::Query;
    use spatula::bench::shortcut::compare;
    let Some(dir) = data_dir() else { return };
    let q = Query::on_bench_scene(&dir).unwrap();
    for params in [q.stability, spatula::physics::StabilityParams::default()] {
        let c = compare(&q, &params, 11, 40).unwrap();
        assert!(c.differ.is_empty(), "{:?}", c.differ);
        assert!(c.decided >= 20, "decided {} of 40", c.decided);
        assert!(
            c.decided < 40,
            "the overlapping candidates must be simulated"
        );
        assert!(c.largest_difference < 5e-4, "{}", c.largest_difference);
    }
}

/// Under SCENE.md's stability (no overlap limit), cups placed 10-40 mm inside the bowl or
/// the cereal box keep their verdict when moved by 1 µm or 0.1 mm: they are pushed out of
/// the overlap before the simulation, as PyBullet's position correction does. Rapier's own
/// push was chaotic: these five of seed 7's first 500 candidates flipped.
#[test]
fn cups_placed_inside_others_keep_their_verdict_under_a_micrometre() {
    use spatula::bench::perturbation::MOVES;
    use spatula::bench::query::Query;
    let Some(dir) = data_dir() else { return };
    let q = Query::on_bench_scene(&dir).unwrap();
    let params = spatula::physics::StabilityParams {
        shortcut: false,
        ..q.stability
    };
    let moved = |x: f64, y: f64| q.cup_motion(&q.place(x, y).unwrap(), &params).unwrap();
    for (x, y) in [
        (1.575074208, 0.601030269),
        (1.423157389, 0.361613813),
        (1.496310119, 0.530547003),
        (1.505512433, 0.529663874),
        (1.507191298, 0.632570662),
    ] {
        let at = moved(x, y);
        for (dx, dy) in MOVES {
            let m = moved(x + dx, y + dy);
            assert_eq!(
                m.moved, at.moved,
                "({x}, {y}) moved by ({dx}, {dy}): {:.5} m there, {:.5} m here",
                at.translation, m.translation
            );
            assert!((m.translation - at.translation).abs() < 1e-3);
        }
    }
}
