//! Contract: a designator's printed query (`designator->query`) runs. Pasted into a session
//! with `w` bound to the world, a location's query gives the designator's first solution and
//! an object's query its matches in order. The designators are those of the Scheme test
//! suites (`tests/scheme/designators.scm`, `descriptions.scm`, the plans), on the default
//! kitchen.

use spatula::Session;

/// Location designators: each query's first answer is `(reference d w)`.
const LOCATIONS: &[&str] = &[
    "(a location ((on counter) (for cup-1)))",
    "(a location ((on counter) (for cup-1) (visible mondamin) (in-reach cup-1)))",
    "(a location ((on counter) (for bowl-1) (in-reach spatula-1)))",
    "(a location ((on counter) (for cup-1) (not-occluding mondamin)))",
    "(a location ((on counter) (for cup-1) (not-blocking spatula-1)))",
    "(a location ((on counter) (for cup-1) (left-of mondamin)))",
    "(a location ((on counter) (for cup-1) (near bowl-1)))",
    "(a location ((on counter) (for cup-1) (far-from mondamin)))",
    "(a location ((on plane) (name counter) (for bowl-1)))",
    "(a location ((on (an object ((type table)))) (for cup-1)))",
    "(a location ((on table) (for cup-1) (in-front-of plate-1)))",
    "(a location ((on counter) (for cup-1) (in-reach mondamin)))",
    "(a location ((to reach) (object cup-1)))",
    "(a location ((to reach) (object cup-1) (arm left)))",
    "(a location ((to see) (object bowl-1)))",
];

/// Object designators: each query lists what `(designator-solutions d n)` gives.
const OBJECTS: &[&str] = &[
    "(an object ((type cup)))",
    "(an object ((type cup) (on counter)))",
    "(an object ((on counter)))",
    "(an object ((name plate-1)))",
    "(an object ((type cup) (on (an object ((type counter))))))",
    "(an object ((reachable-by pr2) (on counter)))",
    "(an object ((visible-from pr2) (type bottle)))",
];

fn session() -> Session {
    let mut s = Session::with_seed(0).unwrap();
    s.eval("(define w (kitchen-world))").unwrap();
    s
}

fn text(s: &mut Session, src: &str) -> String {
    let v = s
        .eval(src)
        .unwrap_or_else(|e| panic!("{src}: {}", e.message));
    v.last().unwrap().to_string()
}

#[test]
fn a_locations_printed_query_gives_its_first_solution() {
    for d in LOCATIONS {
        let mut s = session();
        s.eval(&format!("(define d {d})")).unwrap();
        let solution = text(&mut s, "(reference d w)");
        let query = text(&mut s, "(designator->query d w)");
        assert!(
            !query.contains("#<"),
            "{d}: the query holds a value that cannot be read back: {query}"
        );
        // The query as text, read and run as a user would paste it.
        let answers = text(&mut s, &query);
        assert_eq!(answers, format!("({solution})"), "{d}:\n{query}");
    }
}

#[test]
fn an_objects_printed_query_lists_its_matches_in_order() {
    for d in OBJECTS {
        let mut s = session();
        s.eval(&format!("(define d {d})")).unwrap();
        let matches = text(&mut s, "(designator-solutions d 20)");
        let query = text(&mut s, "(designator->query d w)");
        assert!(!query.contains("#<"), "{d}: {query}");
        assert_eq!(text(&mut s, &query), matches, "{d}:\n{query}");
    }
}
