//! The benchmark cup dropped 2 mm onto the real counter (SCENE.md's candidate height): its
//! displacement and tilt every 25 ms over the 0.5 s horizon, under SCENE.md's stability
//! parameters, and the same drop onto a flat box at the counter's height beside it.
//!
//!     cargo run --release --example cup_drop [X Y]
//!
//! (default: seed 3's candidate 18, which rocked by 0.03 rad until 2026-12-20).

use anyhow::{Context, Result};
use spatula::bench::query::{Query, CANDIDATE_Z};
use spatula::bench_scene::{data_dir, COUNTER_TOP};
use spatula::physics::{simulate, StabilityParams, StopWhen};
use spatula::world::{Geometry, ObjectOptions, Pose, Shape, World};

fn main() -> Result<()> {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().context("X and Y are numbers, metres"))
        .collect::<Result<_>>()?;
    let (x, y) = match args[..] {
        [x, y] => (x, y),
        [] => (1.296314493995144, 0.4548220651724115),
        _ => anyhow::bail!("give X and Y, or nothing"),
    };
    let dir = data_dir().context("needs ../shared/data/pycram")?;
    let q = Query::on_bench_scene(&dir)?;
    let counter = q.place(x, y)?;
    // The same cup on a flat static box whose top is the counter's.
    let shapes = counter
        .object("cup")?
        .rigid_shapes()
        .context("a rigid cup")?;
    let flat = World::new()
        .assert_object(
            "box",
            "slab",
            Pose::from_xyz(x, y, COUNTER_TOP - 0.05),
            &ObjectOptions {
                fixed: Some(true),
                shapes: Some(vec![Shape::new(Geometry::Box {
                    size: [0.5, 0.5, 0.1],
                })?]),
                ..Default::default()
            },
        )?
        .assert_object(
            "box",
            "cup",
            Pose::from_xyz(x, y, CANDIDATE_Z),
            &ObjectOptions {
                mass: Some(0.1),
                shapes: Some(shapes.to_vec()),
                ..Default::default()
            },
        )?;
    println!("cup dropped 2 mm at ({x}, {y}); d: displacement (m), a: tilt (rad)");
    println!("    t   counter d  counter a     flat d     flat a");
    for k in 1..=20 {
        let t = 0.025 * f64::from(k);
        let p = StabilityParams {
            duration: t,
            ..q.stability
        };
        let at = |w: &World| -> Result<(f64, f64)> {
            let cup = w.index_of("cup").context("a cup")?;
            let r = simulate(w, &[cup], &p, StopWhen::AllDecided);
            let m = r.motion(cup).context("the cup is simulated")?;
            Ok((m.translation, m.rotation))
        };
        let (cd, ca) = at(&counter)?;
        let (fd, fa) = at(&flat)?;
        println!("{t:.3}  {cd:10.6} {ca:10.5} {fd:10.6} {fa:10.5}");
    }
    Ok(())
}
