//! The paper's query of Fig. 7 as a designator: a pose for the cup on the counter with the
//! pancake mix visible and the cup reachable, on the default kitchen. Time to the first
//! solution and to ten, a new designator (and so a new costmap and sampler) each time.
//! The paper reports a mean of 1.3 s on a 2.4 GHz Core 2 Duo. Results in BENCHMARKS.md.
//!
//! Run: `cargo bench --bench designators`.

use criterion::{criterion_group, criterion_main, Criterion};
use spatula::Session;

fn fig7(c: &mut Criterion) {
    let mut s = Session::with_seed(1).unwrap();
    s.eval(
        "(define k (kitchen-world))
         (define (fig7) (a location ((on counter) (for cup-1) (visible mondamin) (in-reach cup-1))))
         (define (first) (reference (fig7) k))
         (define (ten) (designator-solutions (fig7) 10))
         (define (tried) (let ((d (fig7))) (reference d k) (designator-tried d)))",
    )
    .unwrap();
    let n: Vec<String> = (0..20)
        .map(|_| format!("{:?}", s.eval("(tried)").unwrap()))
        .collect();
    println!(
        "samples drawn to the first solution, 20 runs: {}",
        n.join(" ")
    );
    c.bench_function("designator: Fig. 7 query, first solution", |b| {
        b.iter(|| s.call("first", &[]).unwrap())
    });
    c.bench_function("designator: Fig. 7 query, ten solutions", |b| {
        b.iter(|| s.call("ten", &[]).unwrap())
    });
}

criterion_group!(benches, fig7);
criterion_main!(benches);
