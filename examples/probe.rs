use spatula::predicates::*;
use spatula::world::*;
fn main() {
    let k = kitchen_world();
    println!("{k}");
    let p = ReachParams::default();
    for o in [
        "cup-1",
        "mondamin",
        "bowl-1",
        "spatula-1",
        "plate-1",
        "pancake-maker",
    ] {
        let t = std::time::Instant::now();
        let r = reachable_arms(&k, "pr2", o, &p).unwrap();
        let at = reach_attempts(&k, "pr2", o, None, &p, false).unwrap();
        println!(
            "{o}: {r:?} {:?} attempts {:?}",
            t.elapsed(),
            at.iter()
                .map(|a| (
                    a.arm.clone(),
                    a.grasp.map(|g| g.name()),
                    a.result.success,
                    (a.result.position_error * 1000.0).round(),
                    a.result.iterations
                ))
                .collect::<Vec<_>>()
        );
    }
    println!(
        "pairs {:?}",
        contact_pairs(&k, &spatula::physics::ContactParams::default())
    );
    println!(
        "stable {:?}",
        world_stable(&k, &spatula::physics::StabilityParams::default())
    );
    let t = std::time::Instant::now();
    let b = blocking(&k, "pr2", "cup-1", &BlockingParams::default()).unwrap();
    println!("blocking cup {b:?} {:?}", t.elapsed());
    let w = k
        .assert_object(
            "box",
            "obstacle",
            Pose::from_xyz(1.18, 0.55, 0.9),
            &ObjectOptions {
                shapes: Some(vec![Shape::at(
                    Geometry::Box {
                        size: [0.05, 0.3, 0.25],
                    },
                    Pose::from_xyz(0.0, 0.0, 0.125),
                )
                .unwrap()]),
                ..Default::default()
            },
        )
        .unwrap();
    let t = std::time::Instant::now();
    let b = blocking(&w, "pr2", "cup-1", &BlockingParams::default()).unwrap();
    println!("blocking cup with obstacle {b:?} {:?}", t.elapsed());
}
