//! Contract: the Steel 0.8.3 pitfalls of `../shared/notes/dependencies.md` stay handled.
//! Each test pins one: if a Steel upgrade changes the behaviour, the test says what to
//! revisit.

use std::time::Duration;

use spatula::{EvalErrorKind, Session};

fn eval(s: &mut Session, src: &str) -> String {
    match s.eval(src) {
        Ok(v) => v.last().map(|v| v.to_string()).unwrap_or_default(),
        Err(e) => panic!("{src}: {}", e.report),
    }
}

#[test]
fn tail_self_call_in_a_lambda_is_still_miscompiled_and_the_workaround_works() {
    let mut s = Session::new().unwrap();
    // The pattern that breaks naive miniKanren: a lambda in tail position tail-calls the
    // enclosing top-level function.
    let broken = s.eval(
        "(define (countdown n) (if (= n 0) '() (lambda () (countdown (- n 1)))))
         (define (force-all s k) (if (procedure? s) (force-all (s) (+ k 1)) k))
         (force-all (countdown 5) 0)",
    );
    assert!(
        broken.is_err(),
        "Steel now compiles the tail self-call in a lambda correctly; the let-binding \
         workaround in lib/mk.scm (`suspend`, %mk-mplus, %mk-bind) may be dropped"
    );
    // The workaround: bind the call's result before returning it.
    let fixed = eval(
        &mut s,
        "(define (countdown2 n) (if (= n 0) '() (lambda () (let ((r (countdown2 (- n 1)))) r))))
         (force-all (countdown2 5) 0)",
    );
    assert_eq!(fixed, "5");
}

#[test]
fn worlds_are_equal_only_when_they_are_the_same_value() {
    let mut s = Session::new().unwrap();
    assert_eq!(eval(&mut s, "(equal? (make-world) (kitchen-world))"), "#f");
    assert_eq!(
        eval(&mut s, "(equal? (kitchen-world) (kitchen-world))"),
        "#t"
    );
    assert_eq!(
        eval(&mut s, "(run* (q) (== (make-world) (kitchen-world)))"),
        "()"
    );
    assert_eq!(
        eval(
            &mut s,
            "(define k (kitchen-world)) (equal? k (assert-pose k 'cup-1 (make-pose 1 1 1)))"
        ),
        "#f"
    );
    assert_eq!(
        eval(&mut s, "(equal? (box-shape 1 1 1) (box-shape 1 1 2))"),
        "#f"
    );
}

#[test]
fn host_panics_become_errors_and_the_session_survives() {
    let mut s = Session::new().unwrap();
    eval(&mut s, "(define w (kitchen-world))");
    let e = s.eval("(assert! #f)").unwrap_err();
    assert_eq!(e.kind, EvalErrorKind::Panic, "{}", e.report);
    assert_eq!(eval(&mut s, "(+ 1 2)"), "3");
    assert_eq!(eval(&mut s, "(length (object-names w))"), "11");
    // A handler that re-raises inside another handler.
    let nested = s.eval(
        "(with-handler (lambda (e) 'outer)
           (with-handler (lambda (e) (raise-error \"again\")) (error \"inner\")))",
    );
    if let Err(e) = nested {
        assert!(matches!(
            e.kind,
            EvalErrorKind::Panic | EvalErrorKind::Scheme
        ));
    }
    assert_eq!(eval(&mut s, "(stable? w 'cup-1)"), "#t");
}

#[test]
fn a_reference_to_a_later_definition_in_the_same_input_does_not_crash() {
    // Steel panics (index out of bounds) when a unit calls a global defined later in the
    // same unit; the session reports it and goes on.
    let mut s = Session::new().unwrap();
    let r = s.eval("(define (f) (g)) (f) (define (g) 1)");
    assert!(r.is_err());
    assert_eq!(eval(&mut s, "(* 6 7)"), "42");
}

#[test]
fn an_interrupt_stops_a_running_evaluation_and_keeps_the_session() {
    let mut s = Session::new().unwrap();
    let i = s.interrupter();
    let t = std::thread::spawn(move || {
        std::thread::sleep(Duration::from_millis(300));
        i.interrupt();
    });
    let e = s
        .eval("(define (spin n) (spin (+ n 1))) (spin 0)")
        .unwrap_err();
    t.join().unwrap();
    assert_eq!(e.kind, EvalErrorKind::Interrupted, "{}", e.report);
    assert_eq!(eval(&mut s, "(+ 1 1)"), "2");
    // An interrupt between evaluations does not leak into the next one.
    s.interrupter().interrupt();
    assert_eq!(eval(&mut s, "(+ 2 2)"), "4");
}

/// Steel 0.8.3 never frees a named let's closure, nor an inner recursive `define`'s, nor
/// anything either captures: a loop closing over a designator leaked its chain (costmap,
/// world, solutions) on every call, 23 MB over a 10,000-query session. The libraries
/// therefore loop through top-level functions that take their state as arguments; this
/// keeps it that way.
#[test]
fn the_scheme_libraries_loop_without_named_lets_or_inner_defines() {
    let mut found = Vec::new();
    for (_, file, source) in spatula::lisp_bindings::SCHEME_LIBRARIES {
        for (n, line) in source.lines().enumerate() {
            let code = line.split(';').next().unwrap_or("");
            let named_let = code.match_indices("(let ").any(|(i, m)| {
                code[i + m.len()..]
                    .chars()
                    .next()
                    .is_some_and(|c| c != '(' && !c.is_whitespace())
            });
            let inner_define = code.starts_with(' ') && code.trim_start().starts_with("(define ");
            if named_let || inner_define {
                found.push(format!("{file}:{}: {}", n + 1, line.trim()));
            }
        }
    }
    assert!(found.is_empty(), "{}", found.join("\n"));
}
