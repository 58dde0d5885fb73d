//! `(explain expr)`: the sentences name the numbers that decided the verdict.

use spatula::Session;

fn text(s: &mut Session, src: &str) -> String {
    let v = s
        .eval(src)
        .unwrap_or_else(|e| panic!("{src}: {}", e.message));
    v.last().unwrap().as_str().expect("a string")
}

#[test]
fn a_falling_cup_is_explained_by_how_far_it_moved_and_when() {
    let mut s = Session::new().unwrap();
    let t = text(
        &mut s,
        "(%explanation 'stable? (list (assert-pose (kitchen-world) 'cup-1 (make-pose 1.2 0.5 1.2)) 'cup-1))",
    );
    assert!(t.starts_with("cup-1 is not stable: it moved"), "{t}");
    assert!(t.contains("limits 10.0 mm and 5.0°"), "{t}");
    assert!(t.contains("into the simulation"), "{t}");
    let t = text(
        &mut s,
        "(%explanation 'stable? (list (kitchen-world) 'cup-1))",
    );
    assert!(t.starts_with("cup-1 is stable: it moved"), "{t}");
    // The verdict agrees with the predicate's.
    let v = s
        .eval("(explain (stable? (kitchen-world) 'cup-1))")
        .unwrap();
    assert_eq!(v.last().unwrap().to_string(), "#t");
}

#[test]
fn an_occluded_bottle_is_explained_by_its_ratio_and_what_hides_it() {
    let mut s = Session::new().unwrap();
    s.eval(
        "(define w (kitchen-world))
         (define cam (robot-camera w 'pr2))
         (define hidden (assert-object w 'bowl 'bowl-9 (pose-compose (make-pose 0 0 0) (list (map (lambda (a b) (/ (+ a b) 2)) (car (camera-pose cam)) (car (pose w 'mondamin))) '(0 0 0 1)))))",
    )
    .unwrap();
    let seen = text(&mut s, "(%explanation 'visible? (list w cam 'mondamin))");
    assert!(seen.starts_with("mondamin is visible"), "{seen}");
    assert!(seen.contains("Nothing stands in front of it."), "{seen}");
    let hid = text(
        &mut s,
        "(%explanation 'visible? (list hidden cam 'mondamin))",
    );
    assert!(hid.starts_with("mondamin is not visible"), "{hid}");
    assert!(hid.contains("threshold 0.90"), "{hid}");
    assert!(hid.contains("In front of it: bowl-9"), "{hid}");
}

#[test]
fn an_unreachable_plate_is_explained_arm_by_arm() {
    let mut s = Session::new().unwrap();
    let t = text(
        &mut s,
        "(%explanation 'reachable? (list (kitchen-world) 'pr2 'plate-1))",
    );
    assert!(t.starts_with("plate-1 is out of reach of pr2"), "{t}");
    for line in [
        "left arm, side grasp: missed",
        "right arm, top grasp: missed",
    ] {
        assert!(t.contains(line), "{t}");
    }
    let t = text(
        &mut s,
        "(%explanation 'reachable? (list (kitchen-world) 'pr2 'cup-1 'left))",
    );
    assert!(t.starts_with("cup-1 is reachable by pr2: left arm"), "{t}");
    assert!(
        !t.contains("right arm"),
        "one arm asked, one arm explained: {t}"
    );
}

#[test]
fn a_designator_that_gives_up_is_explained_by_its_rejections_with_examples() {
    let mut s = Session::new().unwrap();
    s.eval(
        "(define d (a location ((on counter) (for bowl-1) (in-reach plate-1))))
         (set-designator-parameter! 'max-samples 30)",
    )
    .unwrap();
    // The failure is explained and handed back, not raised.
    let v = s.eval("(explain (reference d))").unwrap();
    assert!(
        v.last()
            .unwrap()
            .to_string()
            .starts_with("#<failure location-not-found"),
        "{:?}",
        v.last()
    );
    let t = text(&mut s, "(%explain-designator d)");
    assert!(t.contains("gave up: no pose in 30 samples"), "{t}");
    assert!(
        t.contains("drew 30 candidate(s) from the costmap and turned down 30"),
        "{t}"
    );
    assert!(t.contains("30 left plate-1 out of reach  e.g. ("), "{t}");
    // Three examples, each a pose on the counter.
    let examples = t.lines().find(|l| l.contains("e.g.")).unwrap();
    assert_eq!(examples.matches("yaw").count(), 3, "{examples}");
    assert!(t.contains("Checks, in order"), "{t}");
    // The relational search keeps examples too.
    s.eval(
        "(set-designator-parameter! 'search 'relational)
         (define d2 (a location ((on counter) (for bowl-1) (in-reach plate-1))))",
    )
    .unwrap();
    assert!(s.eval("(reference d2)").is_err());
    let t2 = text(&mut s, "(%explain-designator d2)");
    assert!(t2.contains("30 left plate-1 out of reach  e.g. ("), "{t2}");
    let resolved = text(
        &mut s,
        "(define d3 (a location ((on counter) (for cup-1)))) (reference d3) (%explain-designator d3)",
    );
    assert!(
        resolved.contains("Solution 1 of 1 found so far: ("),
        "{resolved}"
    );
}
