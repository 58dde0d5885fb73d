//! The projection of whole plans, every check on, in a session that has already started
//! and loaded the plan file (so without start-up): `plans/pancake.scm` (twenty steps:
//! navigating along base paths, picking up and putting down with their arm
//! motions, pouring, flipping, serving) and `plans/breakfast-real-kitchen.scm` (PyCRAM's
//! kitchen and PR2: the fridge and a drawer opened and closed, three things fetched and
//! laid out; needs `../shared/data/pycram`, skipped without it).

use criterion::{criterion_group, criterion_main, Criterion};
use std::path::PathBuf;

fn pancake(c: &mut Criterion) {
    let mut s = spatula::Session::with_seed(0).unwrap();
    let plan = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("plans/pancake.scm");
    s.eval_file(&plan).unwrap();
    s.eval("(set-trace-output! #f)").unwrap();
    let mut g = c.benchmark_group("plans");
    g.sample_size(10);
    g.bench_function("project plans/pancake.scm (every check on)", |b| {
        b.iter(|| {
            // The same seed every time, so every run draws the same candidates. The object
            // designators keep the answer of the first run (as they would in a session);
            // the location designators are made anew by each run.
            let v = s
                .eval("(set-seed! 0) (car (contacts (car (serve-pancake)) 'pancake-1))")
                .unwrap();
            assert_eq!(v.last().map(|x| x.to_string()).as_deref(), Some("plate-1"));
        })
    });
    g.finish();
}

fn breakfast(c: &mut Criterion) {
    if spatula::bench_scene::data_dir().is_none() {
        eprintln!("skipping the breakfast plan: no real data (set SPATULA_DATA_DIR)");
        return;
    }
    let mut s = spatula::Session::with_seed(0).unwrap();
    let plan = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("plans/breakfast-real-kitchen.scm");
    s.eval_file(&plan).unwrap();
    s.eval("(set-trace-output! #f)").unwrap();
    let mut g = c.benchmark_group("plans");
    g.sample_size(10);
    g.bench_function(
        "project plans/breakfast-real-kitchen.scm, its scene set up again (every check on)",
        |b| {
            b.iter(|| {
                // The whole file again from seed 0: the scene's places and the plan's draws
                // as `spatula run` makes them (the URDFs come from the model cache).
                s.eval("(set-seed! 0)").unwrap();
                s.eval_file(&plan).unwrap();
                let v = s.eval("(contacts final 'spoon-1)").unwrap();
                assert_eq!(
                    v.last().map(|x| x.to_string()).as_deref(),
                    Some("(kitchen_island_surface)")
                );
            })
        },
    );
    // The scene alone (the file up to its projection), so that the projection's own time is
    // the difference, with the seeds it draws in `spatula run`.
    let text = std::fs::read_to_string(&plan).unwrap();
    let setup = text
        .split("(define result (breakfast))")
        .next()
        .unwrap()
        .to_string();
    g.bench_function(
        "set up the scene of plans/breakfast-real-kitchen.scm (its file before the projection)",
        |b| {
            b.iter(|| {
                s.eval("(set-seed! 0)").unwrap();
                s.eval(&setup).unwrap();
            })
        },
    );
    g.finish();
}

criterion_group!(benches, pancake, breakfast);
criterion_main!(benches);
