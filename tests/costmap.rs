//! Contract: costmaps are distributions over the plane that sample what they say.
//! Sampled frequencies match the normalised product (chi-square with a fixed seed); `on`
//! samples keep the whole footprint on the support; `occupancy` samples overlap nothing;
//! `reachable` samples are mostly reachable by IK; relations, ranges and orientations hold
//! for every sample; the same seed gives the same samples; bad constraints are errors that
//! name what is wrong.

use std::sync::Arc;

use rand::SeedableRng;
use spatula::costmap::{
    Anchor, Constraint, Costmap, CostmapError, CostmapOptions, Frame, Region, Relation, TopSurface,
    YawMode,
};
use spatula::physics::ContactParams;
use spatula::predicates::{contacts, reachable, ReachParams};
use spatula::render::{Camera, Intrinsics};
use spatula::world::{kitchen_world, Geometry, ObjectOptions, Pose, Shape, World};

fn build(w: &World, cs: &[Constraint]) -> Result<Arc<Costmap>, CostmapError> {
    Costmap::build(w, cs, &CostmapOptions::default()).map(Arc::new)
}

fn on(support: &str) -> Constraint {
    Constraint::On {
        support: support.into(),
        shrink: true,
    }
}

fn placing(o: &str) -> Constraint {
    Constraint::Placing(o.into())
}

fn occupancy() -> Constraint {
    Constraint::Occupancy {
        padding: 0.02,
        ignore: vec![],
    }
}

fn reach(arm: &str) -> Constraint {
    Constraint::Reachable {
        robot: "pr2".into(),
        arm: arm.into(),
        inner: 0.3,
        outer: 0.95,
        sigma: None,
    }
}

fn samples(map: &Arc<Costmap>, n: usize, seed: u64) -> Vec<Pose> {
    map.sampler(seed).take(n).collect()
}

#[test]
fn sampled_frequencies_match_the_distribution() {
    let w = World::new();
    let cs = [
        Constraint::Region(Region::new(0.0, 0.0, 0.5, 0.25)),
        Constraint::Gaussian {
            center: Anchor::Point(0.1, 0.1),
            sigma: (0.15, 0.1),
        },
    ];
    let map = Costmap::build(
        &w,
        &cs,
        &CostmapOptions {
            resolution: 0.05,
            ..Default::default()
        },
    )
    .unwrap();
    let g = map.grid();
    assert_eq!((g.nx(), g.ny()), (10, 5));
    assert!((g.sum() - 1.0).abs() < 1e-9);
    let n = 200_000;
    let mut counts = vec![0usize; g.len()];
    let mut left_half = 0usize;
    let mut rng = rand_pcg::Pcg64::seed_from_u64(42);
    for _ in 0..n {
        let p = map.sample(&mut rng);
        let [x, y, _] = p.xyz();
        let (i, j) = g.cell_of(x, y).expect("samples fall inside the grid");
        counts[j * g.nx() + i] += 1;
        let (cx, _) = g.center(i, j);
        if x < cx {
            left_half += 1;
        }
    }
    let chi2: f64 = counts
        .iter()
        .zip(g.values())
        .map(|(&o, &p)| {
            let e = p * n as f64;
            (o as f64 - e).powi(2) / e
        })
        .sum();
    // 49 degrees of freedom: the 99.999th percentile is about 99.
    assert!(chi2 < 99.0, "chi-square {chi2} over 50 cells");
    // Points are uniform inside their cells.
    let share = left_half as f64 / n as f64;
    assert!((share - 0.5).abs() < 0.01, "left-half share {share}");
    // The peak is the cell holding the Gaussian's centre.
    let (pi, pj) = g.cell_of(0.1, 0.1).unwrap();
    let peak = counts
        .iter()
        .enumerate()
        .max_by_key(|(_, c)| **c)
        .unwrap()
        .0;
    assert_eq!(peak, pj * g.nx() + pi);
}

#[test]
fn on_samples_keep_the_footprint_on_the_support() {
    let w = kitchen_world();
    let top = TopSurface::of(&w, "counter").unwrap();
    for (object, support) in [
        ("cup-1", "counter"),
        ("cup-1", "plate-1"),
        ("spatula-1", "counter"),
    ] {
        let top = TopSurface::of(&w, support).unwrap();
        let map = build(&w, &[placing(object), on(support)]).unwrap();
        for p in samples(&map, 500, 3) {
            let (lo, hi) = w.object(object).unwrap().aabb_at(&p);
            assert!(
                (lo[2] - (top.top + 1e-4)).abs() < 1e-9,
                "{object} on {support}: lowest point {} for top {}",
                lo[2],
                top.top
            );
            for (x, y) in [
                (lo[0], lo[1]),
                (lo[0], hi[1]),
                (hi[0], lo[1]),
                (hi[0], hi[1]),
                ((lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0),
            ] {
                assert!(
                    top.height_at(&w, x, y, 0.01).is_some(),
                    "{object} on {support} at {:?}: footprint corner ({x:.4}, {y:.4}) overhangs",
                    p.xyz()
                );
            }
        }
    }
    // Without shrinking only the origin stays on: more cells, and footprints overhang.
    let loose = build(
        &w,
        &[
            placing("cup-1"),
            Constraint::On {
                support: "counter".into(),
                shrink: false,
            },
        ],
    )
    .unwrap();
    let tight = build(&w, &[placing("cup-1"), on("counter")]).unwrap();
    assert!(loose.support_cells() > tight.support_cells() + 50);
    let overhanging = samples(&loose, 2000, 1).iter().any(|p| {
        let (lo, hi) = w.object("cup-1").unwrap().aabb_at(p);
        top.height_at(&w, lo[0], lo[1], 0.01).is_none()
            || top.height_at(&w, hi[0], hi[1], 0.01).is_none()
    });
    assert!(
        overhanging,
        "without shrinking some footprint should overhang"
    );
}

#[test]
fn occupancy_samples_overlap_nothing() {
    let w = kitchen_world();
    let touch = ContactParams { distance: 0.0 };
    let collisions = |map: &Arc<Costmap>| {
        samples(map, 400, 5)
            .into_iter()
            .filter(|p| {
                let w2 = w.move_object("cup-1", *p).unwrap();
                !contacts(&w2, "cup-1", &touch).unwrap().is_empty()
            })
            .count()
    };
    let free = build(&w, &[placing("cup-1"), on("counter"), occupancy()]).unwrap();
    assert_eq!(collisions(&free), 0);
    // The check can fail: without occupancy, candidates land in the bowl, the bottle, ...
    let any = build(&w, &[placing("cup-1"), on("counter")]).unwrap();
    assert!(collisions(&any) > 10);
    // Padding keeps the cup's footprint 2 cm clear of the bowl's outline (a circle; its
    // 32-gon drawn inside it leaves under a millimetre).
    let bowl = w.object("bowl-1").unwrap().aabb();
    let (bx, by) = ((bowl.0[0] + bowl.1[0]) / 2.0, (bowl.0[1] + bowl.1[1]) / 2.0);
    let bowl_r = (bowl.1[0] - bowl.0[0]) / 2.0;
    for p in samples(&free, 400, 6) {
        let (lo, hi) = w.object("cup-1").unwrap().aabb_at(&p);
        let dx = (lo[0] - 0.02 - bx).max(bx - hi[0] - 0.02).max(0.0);
        let dy = (lo[1] - 0.02 - by).max(by - hi[1] - 0.02).max(0.0);
        assert!((dx * dx + dy * dy).sqrt() >= bowl_r - 1e-3, "{:?}", p.xyz());
    }
}

#[test]
fn reachable_samples_are_mostly_reachable_by_ik() {
    let w = kitchen_world();
    for arm in ["left", "right"] {
        let map = build(&w, &[placing("cup-1"), on("counter"), reach(arm)]).unwrap();
        let poses = samples(&map, 200, 11);
        let ok = poses
            .iter()
            .filter(|p| {
                let w2 = w.move_object("cup-1", **p).unwrap();
                reachable(&w2, "pr2", "cup-1", Some(arm), &ReachParams::default()).unwrap()
            })
            .count();
        eprintln!("{arm} arm: {ok} of 200 samples reachable");
        assert!(ok >= 160, "{arm} arm: {ok} of 200 samples reachable");
    }
}

#[test]
fn reach_ring_surrounds_the_shoulder() {
    let w = kitchen_world();
    let map = build(&w, &[placing("cup-1"), on("counter"), reach("left")]).unwrap();
    let robot = w.pose("pr2").unwrap().xyz();
    for p in samples(&map, 500, 2) {
        let [x, y, _] = p.xyz();
        let d = ((x - robot[0]).powi(2) + (y - robot[1]).powi(2)).sqrt();
        assert!(d < 1.1, "{:?} is {d} m from the robot", p.xyz());
    }
    // A Gaussian towards the robot shifts the samples closer.
    let near = build(
        &w,
        &[
            placing("cup-1"),
            on("counter"),
            Constraint::Reachable {
                robot: "pr2".into(),
                arm: "left".into(),
                inner: 0.3,
                outer: 0.95,
                sigma: Some(0.3),
            },
        ],
    )
    .unwrap();
    let mean_x = |m: &Arc<Costmap>| {
        let s = samples(m, 2000, 9);
        s.iter().map(|p| p.xyz()[0]).sum::<f64>() / s.len() as f64
    };
    assert!(mean_x(&near) < mean_x(&map) - 0.01);
}

#[test]
fn spatial_relations_hold_for_every_sample() {
    let w = kitchen_world();
    let bowl = w.object("bowl-1").unwrap().aabb();
    let rel = |relation, distance| Constraint::Spatial {
        relation,
        reference: "bowl-1".into(),
        frame: Frame::Robot(None),
        distance,
    };
    let check = |relation: Relation, ok: &dyn Fn(f64, f64) -> bool| {
        let map = build(
            &w,
            &[
                placing("cup-1"),
                on("counter"),
                rel(relation, relation.default_distance()),
            ],
        )
        .unwrap();
        for p in samples(&map, 300, 4) {
            let [x, y, _] = p.xyz();
            assert!(
                ok(x, y),
                "{} bowl-1: sample at ({x:.3}, {y:.3})",
                relation.name()
            );
        }
    };
    let (cx, cy) = ((bowl.0[0] + bowl.1[0]) / 2.0, (bowl.0[1] + bowl.1[1]) / 2.0);
    // The robot faces +x: left is +y, behind is farther along +x.
    check(Relation::LeftOf, &|_, y| y > cy);
    check(Relation::RightOf, &|_, y| y < cy);
    check(Relation::Behind, &|x, _| x > cx);
    check(Relation::InFrontOf, &|x, _| x < cx);
    let outside = |x: f64, y: f64| {
        let dx = (bowl.0[0] - x).max(x - bowl.1[0]).max(0.0);
        let dy = (bowl.0[1] - y).max(y - bowl.1[1]).max(0.0);
        (dx * dx + dy * dy).sqrt()
    };
    let r = 0.025 * std::f64::consts::SQRT_2;
    check(Relation::Near, &|x, y| outside(x, y) <= 0.3 + r);
    check(Relation::FarFrom, &|x, y| outside(x, y) >= 0.5 - r);
    // In the world frame of a robot turned by 90°, left is -x.
    let turned = w
        .move_object(
            "pr2",
            Pose::from_xyz_yaw(0.55, 0.60, 0.0, std::f64::consts::FRAC_PI_2),
        )
        .unwrap();
    let map = build(
        &turned,
        &[placing("cup-1"), on("counter"), rel(Relation::LeftOf, 0.3)],
    )
    .unwrap();
    assert!(samples(&map, 300, 4).iter().all(|p| p.xyz()[0] < cx));
    let world_frame = Constraint::Spatial {
        relation: Relation::LeftOf,
        reference: "bowl-1".into(),
        frame: Frame::World,
        distance: 0.3,
    };
    let map = build(&turned, &[placing("cup-1"), on("counter"), world_frame]).unwrap();
    assert!(samples(&map, 300, 4).iter().all(|p| p.xyz()[1] > cy));
}

#[test]
fn visibility_range_keeps_samples_in_view() {
    let w = kitchen_world();
    let cam = Camera::new(Pose::from_xyz(0.6, 0.6, 1.5), Intrinsics::default())
        .unwrap()
        .looking_at([1.4, 0.9, 0.9]);
    let map = build(
        &w,
        &[
            placing("cup-1"),
            on("counter"),
            Constraint::VisibilityRange {
                camera: cam,
                max_distance: 1.2,
            },
        ],
    )
    .unwrap();
    let all = build(&w, &[placing("cup-1"), on("counter")]).unwrap();
    assert!(map.support_cells() < all.support_cells());
    let i = cam.intrinsics;
    let o = cam.origin();
    for p in samples(&map, 300, 8) {
        let [x, y, z] = p.xyz();
        let c = [x, y, z + 0.05];
        let (u, v, _) = cam.project(c).expect("in front of the camera");
        assert!(u > -3.0 && v > -3.0 && u < i.width as f64 + 3.0 && v < i.height as f64 + 3.0);
        let d = ((c[0] - o[0]).powi(2) + (c[1] - o[1]).powi(2) + (c[2] - o[2]).powi(2)).sqrt();
        assert!(d < 1.2 + 0.05, "{d}");
    }
}

#[test]
fn orientations_follow_their_constraint() {
    let w = kitchen_world();
    let yaw_of = |cs: Vec<Constraint>| -> Vec<(f64, [f64; 3])> {
        let map = build(&w, &cs).unwrap();
        samples(&map, 200, 1)
            .iter()
            .map(|p| (p.yaw(), p.xyz()))
            .collect()
    };
    for (yaw, _) in yaw_of(vec![
        placing("spatula-1"),
        on("counter"),
        Constraint::Orientation(YawMode::Fixed(1.0)),
    ]) {
        assert!((yaw - 1.0).abs() < 1e-9);
    }
    for (yaw, _) in yaw_of(vec![placing("spatula-1"), on("counter")]) {
        assert!(
            (yaw - 0.3).abs() < 1e-9,
            "keeps the current yaw 0.3, got {yaw}"
        );
    }
    for (yaw, [x, y, _]) in yaw_of(vec![
        placing("cup-1"),
        on("counter"),
        Constraint::Facing(Anchor::Object("pr2".into())),
    ]) {
        let want = (0.6 - y).atan2(0.55 - x);
        let d = (yaw - want + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
            - std::f64::consts::PI;
        assert!(d.abs() < 0.02, "facing the robot: yaw {yaw}, want {want}");
    }
    let random: Vec<f64> = yaw_of(vec![
        placing("cup-1"),
        on("counter"),
        Constraint::Orientation(YawMode::Random),
    ])
    .iter()
    .map(|(y, _)| *y)
    .collect();
    assert!(random.iter().any(|y| *y > 2.0) && random.iter().any(|y| *y < -2.0));
}

#[test]
fn the_same_seed_gives_the_same_samples() {
    let w = kitchen_world();
    let map = build(
        &w,
        &[placing("cup-1"), on("counter"), reach("right"), occupancy()],
    )
    .unwrap();
    assert_eq!(samples(&map, 50, 7), samples(&map, 50, 7));
    assert_ne!(samples(&map, 50, 7), samples(&map, 50, 8));
    let again = build(
        &w,
        &[placing("cup-1"), on("counter"), reach("right"), occupancy()],
    )
    .unwrap();
    assert_eq!(map.grid(), again.grid());
}

#[test]
fn costmaps_leave_the_world_alone() {
    let w = kitchen_world();
    let before = w.snapshot();
    let map = build(
        &w,
        &[placing("cup-1"), on("counter"), reach("left"), occupancy()],
    )
    .unwrap();
    let _ = samples(&map, 100, 0);
    assert_eq!(w.snapshot(), before);
}

fn message(r: Result<Arc<Costmap>, CostmapError>) -> String {
    r.map(|_| ()).expect_err("should fail").to_string()
}

#[test]
fn bad_constraints_name_what_is_wrong() {
    let w = kitchen_world();
    let e = message(build(&w, &[on("countr")]));
    assert!(e.contains("countr") && e.contains("counter"), "{e}");
    let e = message(
        Costmap::build(
            &w,
            &[on("counter")],
            &CostmapOptions {
                resolution: 0.0,
                ..Default::default()
            },
        )
        .map(Arc::new),
    );
    assert!(e.contains("resolution"), "{e}");
    let e = message(
        Costmap::build(
            &w,
            &[on("floor")],
            &CostmapOptions {
                resolution: 1e-4,
                ..Default::default()
            },
        )
        .map(Arc::new),
    );
    assert!(e.contains("cells") && e.contains("limit"), "{e}");
    let e = message(build(
        &w,
        &[
            on("counter"),
            Constraint::Region(Region::new(5.0, 5.0, 6.0, 6.0)),
        ],
    ));
    assert!(
        e.starts_with("empty region") && e.contains("on counter covers"),
        "{e}"
    );
    let e = message(build(
        &w,
        &[
            on("counter"),
            Constraint::Spatial {
                relation: Relation::FarFrom,
                reference: "counter".into(),
                frame: Frame::World,
                distance: 3.0,
            },
        ],
    ));
    assert!(
        e.contains("far from counter")
            && e.contains(
                "zero everywhere in x 1.10..1.70, y 0.00..1.20, the bounds of on counter"
            ),
        "{e}"
    );
    let side = |relation| Constraint::Spatial {
        relation,
        reference: "bowl-1".into(),
        frame: Frame::World,
        distance: 0.3,
    };
    let e = message(build(
        &w,
        &[
            placing("cup-1"),
            on("counter"),
            side(Relation::LeftOf),
            side(Relation::RightOf),
        ],
    ));
    assert!(
        e.starts_with("left of bowl-1 × right of bowl-1: no overlap"),
        "{e}"
    );
    let e = message(build(&w, &[occupancy(), on("counter")]));
    assert!(e.contains("placing"), "{e}");
    let e = message(build(&w, &[placing("cup-1"), on("cup-1")]));
    assert!(e.contains("itself"), "{e}");
    let e = message(build(
        &w,
        &[Constraint::Reachable {
            robot: "counter".into(),
            arm: "left".into(),
            inner: 0.3,
            outer: 0.95,
            sigma: None,
        }],
    ));
    assert!(e.contains("counter"), "{e}");
}

#[test]
fn supports_without_a_top_are_errors() {
    // A box turned 45° about x: its top is a ridge, 2 cm wide within the 1 cm tolerance.
    let ridge = Shape::new(Geometry::Box {
        size: [0.3, 0.3, 0.3],
    })
    .unwrap();
    let q = std::f64::consts::FRAC_PI_8;
    let w = kitchen_world()
        .assert_object(
            "box",
            "ridge",
            Pose::try_new([0.0, -1.0, 0.3], [q.sin(), 0.0, 0.0, q.cos()]).unwrap(),
            &ObjectOptions {
                shapes: Some(vec![ridge]),
                fixed: Some(true),
                ..Default::default()
            },
        )
        .unwrap();
    let e = message(build(&w, &[on("ridge")]));
    assert!(
        e.contains("ridge") && e.contains("no upward-facing surface"),
        "{e}"
    );
    // A footprint larger than the support fits nowhere on it.
    let e = message(build(&w, &[placing("counter"), on("plate-1")]));
    assert!(e.contains("footprint") && e.contains("shrink"), "{e}");
}
