//! Contract: evaluations are bounded. `Session::set_time_limit` stops an evaluation past
//! its limit, `(with-timeout s expr)` a part of one (catchably, where a designator search
//! or `check-time` sees it), an interrupt stops a long designator search in Rust; each
//! leaves the session usable and answering as before. Unbounded recursion is one error that
//! names the function.

use std::time::{Duration, Instant};

use spatula::{EvalErrorKind, Session};

/// A search that can never succeed (the robot cannot reach the bowl) and would draw a
/// hundred thousand candidates.
const HOPELESS: &str = "
(set-designator-parameter! 'max-samples 100000)
(set-designator-parameter! 'min-distance 0.0)
(define (hopeless) (a location ((on counter) (for cup-1) (in-reach bowl-1))))";

fn eval(s: &mut Session, src: &str) -> String {
    match s.eval(src) {
        Ok(v) => v.last().map(|v| v.to_string()).unwrap_or_default(),
        Err(e) => panic!("{src}: {}", e.report),
    }
}

#[test]
fn with_timeout_stops_a_long_search_with_a_catchable_error() {
    let mut s = Session::new().unwrap();
    eval(&mut s, HOPELESS);
    for search in ["parallel", "relational"] {
        eval(
            &mut s,
            &format!("(set-designator-parameter! 'search '{search})"),
        );
        let t = Instant::now();
        let caught = eval(
            &mut s,
            "(with-handler (lambda (e) (error-object-message e))
               (with-timeout 0.3 (reference (hopeless) (kitchen-world))))",
        );
        let took = t.elapsed();
        assert!(
            caught.contains("timeout: (with-timeout 0.3 ...) ran past its limit"),
            "{search}: {caught}"
        );
        assert!(took < Duration::from_secs(5), "{search}: {took:?}");
        // The deadline is gone with its form: the same session answers normally.
        assert_eq!(
            eval(&mut s, "(with-timeout 5 (stable? (kitchen-world) 'cup-1))"),
            "#t"
        );
        assert_eq!(eval(&mut s, "(check-time)"), "");
    }
}

#[test]
fn with_timeout_returns_the_value_in_time_and_checks_its_limit() {
    let mut s = Session::new().unwrap();
    assert_eq!(eval(&mut s, "(with-timeout 2 (+ 1 2))"), "3");
    assert_eq!(
        eval(&mut s, "(with-timeout 1 (with-timeout 2 'inner))"),
        "inner"
    );
    for bad in ["0", "-1", "+nan.0", "'soon"] {
        let e = s.eval(&format!("(with-timeout {bad} 1)")).unwrap_err();
        assert!(
            e.message.contains("with-timeout: the limit") && e.message.contains("seconds"),
            "{bad}: {}",
            e.message
        );
    }
    // An error inside the form leaves no deadline behind.
    assert!(s.eval("(with-timeout 0.05 (car '()))").is_err());
    std::thread::sleep(Duration::from_millis(100));
    assert_eq!(eval(&mut s, "(check-time)"), "");
}

#[test]
fn a_loop_that_never_checks_is_interrupted_past_its_deadline() {
    let mut s = Session::new().unwrap();
    let t = Instant::now();
    let e = s
        .eval("(define (spin n) (spin (+ n 1))) (with-timeout 0.2 (spin 0))")
        .unwrap_err();
    assert_eq!(e.kind, EvalErrorKind::TimedOut, "{}", e.report);
    assert!(e
        .message
        .contains("(with-timeout 0.2 ...) ran past its limit"));
    assert!(t.elapsed() < Duration::from_secs(5));
    assert_eq!(eval(&mut s, "(+ 2 2)"), "4");
}

#[test]
fn the_session_time_limit_bounds_every_evaluation() {
    let mut s = Session::new().unwrap();
    eval(&mut s, HOPELESS);
    s.set_time_limit(Some(Duration::from_millis(300)));
    let t = Instant::now();
    let e = s
        .eval("(reference (hopeless) (kitchen-world))")
        .unwrap_err();
    assert_eq!(e.kind, EvalErrorKind::TimedOut, "{}", e.report);
    assert!(
        e.message.contains("ran past its time limit of 0.3 s"),
        "{}",
        e.message
    );
    assert!(t.elapsed() < Duration::from_secs(5));
    // Each evaluation gets the whole limit again.
    assert_eq!(eval(&mut s, "(stable? (kitchen-world) 'cup-1)"), "#t");
    s.set_time_limit(None);
    assert_eq!(eval(&mut s, "(+ 1 1)"), "2");
}

#[test]
fn an_interrupt_stops_a_search_running_in_rust() {
    let mut s = Session::new().unwrap();
    eval(&mut s, HOPELESS);
    let i = s.interrupter();
    let t = Instant::now();
    let stopper = std::thread::spawn(move || {
        std::thread::sleep(Duration::from_millis(300));
        i.interrupt();
    });
    let e = s
        .eval("(reference (hopeless) (kitchen-world))")
        .unwrap_err();
    stopper.join().unwrap();
    assert_eq!(e.kind, EvalErrorKind::Interrupted, "{}", e.report);
    assert!(t.elapsed() < Duration::from_secs(5));
    assert_eq!(
        eval(&mut s, "(reachable? (kitchen-world) 'pr2 'cup-1)"),
        "#t"
    );
}

#[test]
fn a_long_and_compiles_in_linear_time() {
    // Steel 0.8.3's compiler visits an `if`'s then-branch twice: Steel's own `and` of 40
    // clauses would compile for hours, before any time limit can act. spatula's `and`
    // (the session prelude) nests in the else-branch. A liveness check: the answer within
    // a minute (the exponential one would not end), not a speed target.
    let clauses = vec!["(= a 1)"; 60].join(" ");
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let mut s = Session::new().unwrap();
        let v = s
            .eval(&format!(
                "(define a 1) (list (and {clauses}) (and) (and 1 2) (and 1 #f (car '())))"
            ))
            .map(|v| v.last().unwrap().to_string());
        let _ = tx.send(v);
    });
    let got = rx
        .recv_timeout(std::time::Duration::from_secs(60))
        .expect("a 60-clause `and` still compiling after a minute");
    assert_eq!(got.unwrap(), "(#t #t 2 #f)");
}

#[test]
fn the_fuzzer_input_that_compiled_for_minutes_is_stopped_by_the_time_limit() {
    // A mutated test file whose unterminated string made one long `and` (FUZZING.md):
    // with Steel's own `and` it compiled for minutes, past any time limit. Now it fails
    // or stops within its 2 s limit; a minute is the liveness bound, not a speed target.
    let src = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/fuzz/steel-long-and.scm"
    ))
    .unwrap();
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let mut s = Session::new().unwrap();
        s.set_time_limit(Some(Duration::from_secs(2)));
        let _ = s.eval(&src);
        let v = s.eval("(+ 1 2)").map(|v| v.last().unwrap().to_string());
        let _ = tx.send(v);
    });
    let got = rx
        .recv_timeout(Duration::from_secs(60))
        .expect("the fuzzer's input still running after a minute");
    assert_eq!(got.unwrap(), "3");
}

#[test]
fn unbounded_recursion_is_one_error_naming_the_function_and_the_session_goes_on() {
    let mut s = Session::new().unwrap();
    eval(&mut s, "(define (deeper n) (+ 1 (deeper (+ n 1))))");
    let e = s.eval("(deeper 0)").unwrap_err();
    assert_eq!(e.kind, EvalErrorKind::Scheme, "{}", e.report);
    assert!(
        e.message
            .starts_with("stack depth exceeded in `deeper`: more than 10,000,000 nested calls"),
        "{}",
        e.message
    );
    assert!(e.report.contains("tail call"), "{}", e.report);
    assert_eq!(eval(&mut s, "(+ 1 2)"), "3");
}

#[test]
fn memory_limits_need_the_counting_allocator() {
    // This test program keeps the system allocator: nothing is counted, and the setter
    // says what is missing instead of promising a limit it cannot hold.
    assert!(!spatula::memory::installed());
    let mut s = Session::new().unwrap();
    let e = s.set_memory_limit(Some(256 << 20)).unwrap_err();
    assert!(e.contains("CountingAllocator"), "{e}");
    assert_eq!(s.memory_limit(), None);
    assert_eq!(spatula::Session::sandboxed().unwrap().memory_limit(), None);
}
