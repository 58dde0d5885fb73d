//! Benchmarks of the trunk: world copy, contact, stability, miniKanren and the paper's
//! first query. Results with date and machine are in BENCHMARKS.md.
//!
//! Run: `cargo bench --bench trunk`.

use criterion::{criterion_group, criterion_main, Criterion};
use spatula::physics::{ContactParams, StabilityParams};
use spatula::predicates::{contact_pairs, stable};
use spatula::world::{kitchen_world, Pose};
use spatula::{Session, SessionTemplate};

fn world(c: &mut Criterion) {
    let k = kitchen_world();
    c.bench_function("world copy", |b| b.iter(|| std::hint::black_box(k.clone())));
    c.bench_function("world move one object (10 objects)", |b| {
        b.iter(|| {
            k.move_object("cup-1", Pose::from_xyz(1.3, 0.5, 0.9))
                .unwrap()
        })
    });
}

fn physics(c: &mut Criterion) {
    let k = kitchen_world();
    let params = StabilityParams::default();
    let contact = ContactParams::default();
    // A new world value per iteration: nothing cached, as for a fresh candidate pose.
    let mut x = 0.0;
    let mut fresh = || {
        x = (x + 0.001) % 0.2;
        k.move_object("cup-1", Pose::from_xyz(1.25 + x, 0.55, 0.9))
            .unwrap()
    };
    c.bench_function(
        "stable? cup-1 on the default scene (stable, uncached world)",
        |b| {
            b.iter_batched(
                &mut fresh,
                |w| assert!(stable(&w, "cup-1", &params).unwrap()),
                criterion::BatchSize::SmallInput,
            )
        },
    );
    let falling = k
        .move_object("cup-1", Pose::from_xyz(1.3, 0.55, 1.1))
        .unwrap();
    c.bench_function("stable? cup-1 in mid-air (falls)", |b| {
        b.iter(|| assert!(!stable(&falling, "cup-1", &params).unwrap()))
    });
    c.bench_function("contact-pairs on the default scene (uncached world)", |b| {
        b.iter_batched(
            &mut fresh,
            |w| contact_pairs(&w, &contact),
            criterion::BatchSize::SmallInput,
        )
    });
}

fn scheme(c: &mut Criterion) {
    let mut s = Session::new().unwrap();
    s.eval(
        "(defrel (appendo l s out)
           (conde
             ((== '() l) (== s out))
             ((fresh (a d res)
                (== `(,a . ,d) l)
                (== `(,a . ,res) out)
                (appendo d s res)))))
         (define (split-10) (run* (x y) (appendo x y '(0 1 2 3 4 5 6 7 8 9))))
         (define w (assert-object (kitchen-world) 'mug 'mug-1 (make-pose -0.55 0.75 0.75)))
         (define (first-query)
           (run 1 (p)
             (fresh (w2)
               (pose-ono w 'plate-1 'mug-1 p)
               (assert-poseo w 'mug-1 p w2)
               (stableo w2 'mug-1))))",
    )
    .unwrap();
    c.bench_function("run* appendo splitting a 10-element list", |b| {
        b.iter(|| s.call("split-10", &[]).unwrap())
    });
    c.bench_function("paper's first query (mug on plate), first answer", |b| {
        b.iter(|| s.call("first-query", &[]).unwrap())
    });
}

/// Making a session: from scratch (the vocabulary and libraries compiled, what `spatula run`
/// pays at start) and from a template (a clone of that engine, what `spatula project` pays
/// per world); each then evaluates one form.
fn sessions(c: &mut Criterion) {
    let mut g = c.benchmark_group("sessions");
    g.sample_size(10);
    g.bench_function(
        "a new session from scratch, to its first evaluated form",
        |b| b.iter(|| Session::with_seed(0).unwrap().eval("(+ 1 2)").unwrap()),
    );
    let t = SessionTemplate::new().unwrap();
    g.bench_function(
        "a new session from a template, to its first evaluated form",
        |b| b.iter(|| t.session(0).unwrap().eval("(+ 1 2)").unwrap()),
    );
    g.finish();
}

criterion_group!(benches, world, physics, scheme, sessions);
criterion_main!(benches);
