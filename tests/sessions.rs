//! Contract: sessions made from one `SessionTemplate` are as separate as sessions made each
//! from scratch: a definition, a designator parameter or a plan's trace in one is not seen
//! by another, alive at the same time or made later, and each gives the answers a session
//! of its own with the same seed gives.

use spatula::{Session, SessionTemplate, Value};

/// Values as printed.
fn shown(values: &[Value]) -> Vec<String> {
    values.iter().map(|v| v.to_string()).collect()
}

fn last(s: &mut Session, src: &str) -> String {
    s.eval(src).unwrap().last().unwrap().to_string()
}

#[test]
fn definitions_stay_in_the_session_that_made_them() {
    let t = SessionTemplate::new().unwrap();
    let mut a = t.session(0).unwrap();
    let mut b = t.session(0).unwrap();
    a.eval("(define only-in-a 42)").unwrap();
    assert_eq!(last(&mut a, "only-in-a"), "42");
    let e = b.eval("only-in-a").unwrap_err().to_string();
    assert!(e.contains("only-in-a"), "{e}");
    let mut c = t.session(0).unwrap();
    assert!(c.eval("only-in-a").is_err());
}

#[test]
fn the_libraries_state_is_each_sessions_own() {
    let t = SessionTemplate::new().unwrap();
    let mut a = t.session(0).unwrap();
    let mut b = t.session(0).unwrap();
    a.eval("(set-designator-parameter! 'max-samples 7) (set-trace-output! #f)")
        .unwrap();
    a.eval("(top-level (perform (an action ((type park-arms)))))")
        .unwrap();
    assert!(last(&mut a, "(designator-parameters)").contains("(max-samples . 7)"));
    assert_eq!(last(&mut a, "(length (plan-trace))"), "2");
    // A box shared with `a` would show its 7 and its trace here.
    assert!(last(&mut b, "(designator-parameters)").contains("(max-samples . 500)"));
    assert_eq!(last(&mut b, "(plan-trace)"), "()");
    let mut c = t.session(0).unwrap();
    assert!(last(&mut c, "(designator-parameters)").contains("(max-samples . 500)"));
}

#[test]
fn a_session_from_the_template_answers_as_a_session_of_its_own() {
    let t = SessionTemplate::new().unwrap();
    let query = "(car (car (reference (a location ((on counter) (for cup-1))) (kitchen-world))))";
    for seed in [0, 3] {
        let mut own = Session::with_seed(seed).unwrap();
        let mut made = t.session(seed).unwrap();
        assert_eq!(last(&mut made, query), last(&mut own, query), "seed {seed}");
    }
    // An error in one leaves the template whole for the next.
    let mut bad = t.session(0).unwrap();
    assert!(bad.eval("(car '())").is_err());
    let mut next = t.session(0).unwrap();
    assert_eq!(last(&mut next, "(stable? (kitchen-world) 'cup-1)"), "#t");
}

/// A file compiled once runs in each of its sessions as `eval_file` runs it there: the same
/// values, definitions each session's own, errors placed in the file's lines; a file that
/// does not compile gives `eval_file`'s error.
#[test]
fn a_compiled_file_runs_as_the_file_evaluated() {
    let dir = std::env::temp_dir().join(format!("spatula-compiled-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let plan = dir.join("plan.scm");
    std::fs::write(
        &plan,
        "(define counter 0)\n\
         (define (bump!) (set! counter (+ counter 1)) counter)\n\
         (bump!)\n\
         (define w (vary (kitchen-world) '((pose-noise cup-1 0.02 0))))\n\
         (list (bump!) (pose w 'cup-1))\n",
    )
    .unwrap();
    let t = SessionTemplate::new().unwrap();
    let c = t.compile_file(&plan).unwrap();
    for seed in [3, 4] {
        let mut run = c.session(0).unwrap();
        run.set_world_seed(Some(seed));
        let compiled = shown(&run.run_compiled(&c).unwrap());
        let mut eval = t.session(0).unwrap();
        eval.set_world_seed(Some(seed));
        let evaluated = shown(&eval.eval_file(&plan).unwrap());
        assert_eq!(compiled, evaluated);
        // Its own counter: 2 after the file, whichever session ran before.
        assert!(compiled.last().unwrap().starts_with("(2 "), "{compiled:?}");
    }
    let (a, b) = (
        c.session(0).unwrap().run_compiled(&c).unwrap(),
        c.session(0).unwrap().run_compiled(&c).unwrap(),
    );
    assert_eq!(a.last().unwrap().to_string(), b.last().unwrap().to_string());

    let failing = dir.join("failing.scm");
    std::fs::write(&failing, "(define x 1)\n\n(stable? (kitchen-world) 'mgu)\n").unwrap();
    let c = t.compile_file(&failing).unwrap();
    let e = c.session(0).unwrap().run_compiled(&c).unwrap_err();
    let expected = t.session(0).unwrap().eval_file(&failing).unwrap_err();
    assert_eq!(e.to_string(), expected.to_string());
    assert!(
        e.location
            .as_deref()
            .is_some_and(|l| l.contains("failing.scm:3:")),
        "{e:?}"
    );

    let broken = dir.join("broken.scm");
    std::fs::write(&broken, "(define x 1)\n(displayln (+ x 1)\n").unwrap();
    let e = t.compile_file(&broken).err().unwrap();
    let expected = t.session(0).unwrap().eval_file(&broken).unwrap_err();
    assert_eq!(e.to_string(), expected.to_string());
}
