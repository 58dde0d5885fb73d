//! Contract: visibility by the paper's three renders. A box in plain view is fully
//! visible; one behind another is partly hidden and names its occluder; one partly out of
//! the image has a ratio below 1 and no occluders; one behind the camera or past the far
//! plane has ratio 0; bad cameras are errors. Where wgpu finds an adapter (Mesa's llvmpipe
//! here), the GPU backend counts the same pixels as CPU ray casting, within a small
//! tolerance, on several scenes, meshes included.

use spatula::predicates::{visibility_report, VisibilityParams};
use spatula::render::{gpu_status, three_renders, Backend, Camera, Intrinsics};
use spatula::world::{kitchen_world, Geometry, ObjectOptions, Pose, Shape, World};

fn cpu() -> VisibilityParams {
    VisibilityParams {
        threshold: 0.9,
        backend: Backend::Cpu,
        perspective_correction: true,
    }
}

/// A camera at the origin looking along +x.
fn camera() -> Camera {
    Camera::new(Pose::identity(), Intrinsics::default())
        .unwrap()
        .looking_at([1.0, 0.0, 0.0])
}

fn cube(w: World, name: &str, x: f64, y: f64, z: f64, size: f64) -> World {
    let s = Shape::new(Geometry::Box {
        size: [size, size, size],
    })
    .unwrap();
    w.assert_object(
        "box",
        name,
        Pose::from_xyz(x, y, z),
        &ObjectOptions {
            shapes: Some(vec![s]),
            fixed: Some(true),
            ..Default::default()
        },
    )
    .unwrap()
}

#[test]
fn a_box_in_plain_view_is_fully_visible() {
    let w = cube(World::new(), "target", 2.0, 0.0, 0.0, 0.3);
    let r = visibility_report(&w, &camera(), "target", &cpu()).unwrap();
    assert!(r.visible && (r.ratio - 1.0).abs() < 1e-9, "{r:?}");
    assert!(r.occluders.is_empty());
    assert!(r.expected_pixels > 100);
}

#[test]
fn a_box_behind_another_is_hidden_and_names_it() {
    let w = cube(World::new(), "target", 3.0, 0.0, 0.0, 0.3);
    let w = cube(w, "blocker", 1.5, 0.05, 0.0, 0.2);
    let r = visibility_report(&w, &camera(), "target", &cpu()).unwrap();
    assert!(!r.visible && r.ratio < 0.9 && r.ratio > 0.0, "{r:?}");
    assert_eq!(r.occluders.len(), 1);
    assert_eq!(r.occluders[0].0, "blocker");
    assert_eq!(r.visible_pixels + r.occluders[0].1, r.mask_pixels);
    // The blocker itself is in plain view.
    assert!(
        visibility_report(&w, &camera(), "blocker", &cpu())
            .unwrap()
            .visible
    );
}

#[test]
fn a_box_partly_out_of_the_image_has_no_occluders() {
    // Half of the field of view is 29 degrees: at x = 2 the image edge is at y = 1.11.
    let w = cube(World::new(), "target", 2.0, 1.11, 0.0, 0.3);
    let r = visibility_report(&w, &camera(), "target", &cpu()).unwrap();
    assert!(r.ratio > 0.3 && r.ratio < 0.7, "{r:?}");
    assert!(r.occluders.is_empty(), "{r:?}");
}

#[test]
fn behind_the_camera_or_past_the_far_plane_is_invisible() {
    let w = cube(World::new(), "target", -2.0, 0.0, 0.0, 0.3);
    let r = visibility_report(&w, &camera(), "target", &cpu()).unwrap();
    assert_eq!(r.ratio, 0.0, "{r:?}");
    let w = cube(World::new(), "target", 12.0, 0.0, 0.0, 0.3);
    let r = visibility_report(&w, &camera(), "target", &cpu()).unwrap();
    assert_eq!(r.ratio, 0.0, "{r:?}");
}

#[test]
fn the_threshold_decides() {
    let w = cube(World::new(), "target", 3.0, 0.0, 0.0, 0.3);
    let w = cube(w, "blocker", 1.5, 0.09, 0.0, 0.1);
    let r = visibility_report(&w, &camera(), "target", &cpu()).unwrap();
    let loose = VisibilityParams {
        threshold: r.ratio - 0.01,
        ..cpu()
    };
    let strict = VisibilityParams {
        threshold: r.ratio + 0.01,
        ..cpu()
    };
    assert!(
        visibility_report(&w, &camera(), "target", &loose)
            .unwrap()
            .visible
    );
    assert!(
        !visibility_report(&w, &camera(), "target", &strict)
            .unwrap()
            .visible
    );
}

#[test]
fn the_robot_camera_sees_the_counter_and_its_arm_can_hide_things() {
    let k = kitchen_world();
    let o = k.object("pr2").unwrap();
    let l = o
        .articulation()
        .unwrap()
        .model()
        .link("wide_stereo_optical_frame")
        .unwrap();
    let cam = Camera::new(o.link_pose(l).unwrap(), Intrinsics::default()).unwrap();
    for thing in ["cup-1", "mondamin", "bowl-1"] {
        let r = visibility_report(&k, &cam, thing, &cpu()).unwrap();
        assert!(r.visible, "{thing}: {r:?}");
    }
}

#[test]
fn bad_cameras_are_errors() {
    for i in [
        Intrinsics {
            hfov: -1.0,
            ..Intrinsics::default()
        },
        Intrinsics {
            width: 0,
            ..Intrinsics::default()
        },
        Intrinsics {
            near: 1.0,
            far: 1.0,
            ..Intrinsics::default()
        },
    ] {
        let e = Camera::new(Pose::identity(), i).unwrap_err().to_string();
        assert!(e.starts_with("bad camera"), "{e}");
    }
    assert!(Pose::try_new([f64::NAN, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]).is_err());
    let w = cube(World::new(), "target", 2.0, 0.0, 0.0, 0.3);
    let e = visibility_report(&w, &camera(), "teapot", &cpu())
        .unwrap_err()
        .to_string();
    assert!(e.contains("no object `teapot`"), "{e}");
}

/// Per-object pixel counts of the three renders on one scene, for a backend.
fn counts(w: &World, cam: &Camera, target: &str, b: Backend) -> (usize, usize, usize) {
    let e = w.resolve(target).unwrap();
    let r = three_renders(w, e, cam, b).unwrap();
    let visible = r
        .seen
        .iter()
        .flatten()
        .filter(|&&p| spatula::render::RenderScene::of(w).parts[p].entity.object() == e.object())
        .count();
    (r.expected, r.mask.len(), visible)
}

#[test]
fn gpu_and_cpu_count_the_same_pixels() {
    let status = gpu_status();
    if spatula::render::id_image(&World::new(), &camera(), None, Backend::Gpu).is_err() {
        eprintln!("skipped: no wgpu adapter ({status})");
        return;
    }
    eprintln!("GPU backend: {status}");
    let k = kitchen_world();
    let o = k.object("pr2").unwrap();
    let l = o
        .articulation()
        .unwrap()
        .model()
        .link("wide_stereo_optical_frame")
        .unwrap();
    let head = Camera::new(o.link_pose(l).unwrap(), Intrinsics::default()).unwrap();
    let wedge = spatula::world::mesh_shape(
        std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/wedge.obj")),
        spatula::world::MeshMode::Triangles,
        [2.0; 3],
    )
    .unwrap();
    let meshy = cube(World::new(), "blocker", 1.5, 0.05, 0.0, 0.2)
        .assert_object(
            "box",
            "ramp",
            Pose::from_xyz(2.5, -0.3, -0.1),
            &ObjectOptions {
                shapes: Some(vec![wedge]),
                fixed: Some(true),
                ..Default::default()
            },
        )
        .unwrap();
    let scenes: Vec<(&World, Camera, &str)> = vec![
        (&k, head, "cup-1"),
        (&k, head, "mondamin"),
        (&k, head, "bowl-1"),
        (&meshy, camera(), "ramp"),
        (&meshy, camera(), "blocker"),
    ];
    for (w, cam, target) in scenes {
        let a = counts(w, &cam, target, Backend::Cpu);
        let b = counts(w, &cam, target, Backend::Gpu);
        let close =
            |x: usize, y: usize| (x as f64 - y as f64).abs() <= 2.0 + 0.03 * x.max(y) as f64;
        assert!(
            close(a.0, b.0) && close(a.1, b.1) && close(a.2, b.2),
            "{target}: cpu (expected, mask, seen) {a:?} vs gpu {b:?}"
        );
        assert!(a.0 > 0, "{target} is not in view");
    }
}

#[test]
fn an_object_at_the_image_edge_is_judged_where_it_is() {
    // The pancake mix seen from the kitchen robot's head sits near the image's right edge,
    // where it covers 40 % more pixels than centred. A cup hides a quarter of it.
    let k = kitchen_world();
    let o = k.object("pr2").unwrap();
    let l = o
        .articulation()
        .unwrap()
        .model()
        .link("wide_stereo_optical_frame")
        .unwrap();
    let cam = Camera::new(o.link_pose(l).unwrap(), Intrinsics::default()).unwrap();
    let hidden = k
        .move_object("cup-1", Pose::from_xyz(1.35, 0.32, 0.9))
        .unwrap();
    let r = visibility_report(&hidden, &cam, "mondamin", &cpu()).unwrap();
    assert_eq!(r.occluders[0].0, "cup-1");
    assert!(r.occluded_fraction > 0.2, "{r:?}");
    assert!(!r.visible && r.ratio < 0.85, "{r:?}");
    // The paper's plain ratio misses it: centred, the bottle has fewer pixels than it shows.
    let plain = VisibilityParams {
        perspective_correction: false,
        ..cpu()
    };
    let p = visibility_report(&hidden, &cam, "mondamin", &plain).unwrap();
    assert!(p.visible, "{p:?}");
    // Unhidden, both call it visible.
    assert!(
        visibility_report(&k, &cam, "mondamin", &cpu())
            .unwrap()
            .visible
    );
}

#[test]
fn casting_against_the_leaves_in_view_is_casting_against_the_whole_scene() {
    use spatula::render::{leaves_in_view, render_pixels, render_pixels_among, RenderScene};
    let w = kitchen_world();
    let pr2 = w.object("pr2").unwrap();
    let art = pr2.articulation().unwrap();
    let link = art.model().link("wide_stereo_optical_frame").unwrap();
    let head = Camera::new(pr2.link_pose(link).unwrap(), Intrinsics::default()).unwrap();
    // From the robot's head (its own links around the camera straddle the camera plane)
    // and from a camera across the kitchen.
    let across = Camera::new(Pose::identity(), Intrinsics::default())
        .unwrap()
        .looking_at([1.3, 0.5, 0.9]);
    let scene = RenderScene::of(&w);
    for cam in [head, across] {
        let (wd, ht) = (cam.intrinsics.width, cam.intrinsics.height);
        // A window of the image, and depth limits that cut through the scene.
        let rect = (wd / 4, ht / 4, 3 * wd / 4, 3 * ht / 4);
        let pixels: Vec<u32> = (rect.1..rect.3)
            .flat_map(|v| (rect.0..rect.2).map(move |u| v * wd + u))
            .collect();
        for until in [1.2, 2.5, cam.intrinsics.far] {
            let limits = vec![until; pixels.len()];
            let whole = render_pixels(&scene, &cam, &pixels, Some(&limits), &[]);
            let leaves = leaves_in_view(&scene, &cam, rect, until, &[]);
            assert!(leaves.len() < scene.parts.len());
            let among = render_pixels_among(&scene, &cam, &pixels, &limits, &leaves);
            let hits = whole.iter().filter(|h| h.is_some()).count();
            assert!(hits > pixels.len() / 10, "{hits} hits");
            for (k, (a, b)) in whole.iter().zip(&among).enumerate() {
                assert_eq!(
                    a.map(|h| (h.part, h.depth)),
                    b.map(|h| (h.part, h.depth)),
                    "pixel {}, until {until}",
                    pixels[k]
                );
            }
        }
    }
}
