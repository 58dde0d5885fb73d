use spatula::physics::*;
use spatula::world::*;
fn main() {
    let put = |w: World, t: &str, n: &str, p: Pose| {
        w.assert_object(t, n, p, &ObjectOptions::default()).unwrap()
    };
    let w = put(World::new(), "table", "table", Pose::identity());
    let w = put(w, "plate", "plate", Pose::from_xyz(0.0, 0.0, 0.75));
    let w = put(w, "mug", "mug", Pose::from_xyz(0.0, 0.0, 0.77));
    for gap in [0.0, 1e-4] {
        let p = StabilityParams {
            placement_gap: gap,
            ..Default::default()
        };
        let r = simulate(&w, &[2], &p, StopWhen::AllDecided);
        println!("gap {gap}: {:?} steps {}", r.motions, r.steps);
        let t = std::time::Instant::now();
        for _ in 0..100 {
            simulate(&w, &[2], &p, StopWhen::AnyWatchedMoved);
        }
        println!("  {:?}/check", t.elapsed() / 100);
    }
    let k = kitchen_world();
    let t = std::time::Instant::now();
    for _ in 0..100 {
        let i = k.index_of("cup-1").unwrap();
        simulate(
            &k,
            &[i],
            &StabilityParams::default(),
            StopWhen::AnyWatchedMoved,
        );
    }
    println!("kitchen cup {:?}/check", t.elapsed() / 100);
    println!(
        "{:?}",
        spatula::predicates::contact_pairs(&k, &ContactParams::default())
    );
}
