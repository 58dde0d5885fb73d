//! Contract: the same seed gives the same answers in the same order — across runs, across
//! thread counts, and between the parallel and the relational search. Random kitchens (the
//! default one with boxes added on the counter), random location designators and random
//! seeds; each answer is the solutions, the candidates tried and the rejection counts.

use proptest::prelude::*;
use spatula::Session;

/// Location designators over the default kitchen; they differ in which checks turn
/// candidates down.
const DESIGNATORS: &[&str] = &[
    "(a location ((on counter) (for cup-1) (visible mondamin) (in-reach cup-1)))",
    "(a location ((on counter) (for cup-1) (near mondamin) (not-occluding mondamin) (in-reach cup-1)))",
    "(a location ((on counter) (for bowl-1) (left-of mondamin) (not-blocking spatula-1)))",
    "(a location ((to reach) (object cup-1)))",
    "(a location ((to see) (object mondamin)))",
];

/// The kitchen with `boxes` (x, y on the counter) added as static crates.
fn kitchen(boxes: &[(f64, f64)]) -> String {
    let mut w = "(kitchen-world)".to_string();
    for (k, (x, y)) in boxes.iter().enumerate() {
        w = format!(
            "(assert-object {w} 'box 'crate-{k} (make-pose {x} {y} 0.9) 'static #t 'shapes (list (shape-at (box-shape 0.08 0.08 0.16) (make-pose 0 0 0.08))))"
        );
    }
    w
}

/// Solutions, tried and rejections of the case's designator's first three solutions.
fn answer(s: &mut Session, search: &str, threads: usize, seed: u64) -> String {
    let src = format!(
        "(set-designator-parameter! 'search '{search})
         (set-designator-parameter! 'threads {threads})
         (set-seed! {seed})
         (let* ((d (make-designator-of-case)) (sols (designator-solutions d 3)))
           (list sols (designator-tried d) (designator-rejections d)))"
    );
    match s.eval(&src) {
        Ok(v) => v.last().map(|v| v.to_string()).unwrap_or_default(),
        Err(e) => format!("error: {}", e.message),
    }
}

/// The case's world as the current world, and its designator (a new one each call).
fn setup(boxes: &[(f64, f64)], which: usize) -> String {
    format!(
        "(set-current-world! {})
         (set-designator-parameter! 'max-samples 60)
         (define (make-designator-of-case) {})",
        kitchen(boxes),
        DESIGNATORS[which]
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]

    #[test]
    fn the_same_seed_gives_the_same_answers(
        boxes in prop::collection::vec((1.15f64..1.45, 0.1f64..1.1), 0..3),
        which in 0..DESIGNATORS.len(),
        seed in 0u64..10_000,
    ) {
        let mut s = Session::new().unwrap();
        s.eval(&setup(&boxes, which)).unwrap();
        let first = answer(&mut s, "parallel", 1, seed);
        prop_assert!(!first.starts_with("error"), "{}", first);
        // Another query in between: answers depend on the seed, not on what came before.
        s.eval("(set-seed! 99) (reference (a location ((on counter) (for cup-1))))")
            .unwrap();
        prop_assert_eq!(&answer(&mut s, "parallel", 1, seed), &first, "a second run");
        prop_assert_eq!(&answer(&mut s, "parallel", 2, seed), &first, "2 threads");
        prop_assert_eq!(&answer(&mut s, "parallel", 4, seed), &first, "4 threads");
        prop_assert_eq!(&answer(&mut s, "relational", 1, seed), &first, "the relational search");
        // And a fresh session agrees.
        let mut t = Session::new().unwrap();
        t.eval(&setup(&boxes, which)).unwrap();
        prop_assert_eq!(&answer(&mut t, "parallel", 3, seed), &first, "a new session");
    }
}
