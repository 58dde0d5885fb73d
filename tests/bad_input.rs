//! Contract: every Scheme-visible function answers bad input with an error that names the
//! function and the bad value (and says what it accepts), and the session then answers a
//! normal query as before, with no world changed.
//!
//! Two tables. One is generated here from the signature every Rust function records when
//! it is registered: each gets too few and too many arguments, and arguments of the wrong
//! type. The other is written by hand in `tests/scheme/bad-input.scm` (unknown objects and
//! links, NaN and infinities, malformed poses and designators, relations in modes they do
//! not support); the last test here fails when a function of the Scheme libraries has no
//! row there, so the table grows with the vocabulary.

use std::collections::BTreeSet;

use spatula::lisp_bindings::signatures;
use spatula::Session;

/// Functions that accept any value (type predicates, printers) or any number for every
/// argument (constructors of numbers), so a wrong type cannot be made from one value.
const ACCEPT_ANY_VALUE: &[&str] = &[
    "value->string",
    "display->string",
    "display",
    "write",
    "displayln",
    "world?",
    "pose?",
    "camera?",
    "constraint?",
    "costmap?",
    "designator?",
];

/// The values tried, in order, as "every argument of the wrong type" until one is refused:
/// a number, then a symbol (for functions whose arguments are all numbers).
const WRONG: &[&str] = &["42", "'nope"];

/// (required, maximum or None for a rest argument) from a recorded parameter list such as
/// `world robot object [arm]` or `pose . options`.
fn arity(params: &str) -> (usize, Option<usize>) {
    let (fixed, rest) = match params.split_once('.') {
        Some((f, _)) => (f, true),
        None => (params, false),
    };
    let words: Vec<&str> = fixed.split_whitespace().collect();
    let required = words.iter().filter(|w| !w.starts_with('[')).count();
    (required, (!rest).then_some(words.len()))
}

fn public_functions() -> Vec<(&'static str, &'static str)> {
    // Signatures are recorded when the first session builds its modules.
    let _ = Session::new().unwrap();
    signatures::all()
        .into_iter()
        .filter(|(_, name, _)| !name.starts_with('%'))
        .map(|(_, name, params)| (name, params))
        .collect()
}

fn call(name: &str, args: &[&str]) -> String {
    if args.is_empty() {
        format!("({name})")
    } else {
        format!("({name} {})", args.join(" "))
    }
}

fn sane(s: &mut Session) {
    let v = s.eval("(stable? (kitchen-world) 'cup-1)").unwrap();
    assert_eq!(v.last().unwrap().to_string(), "#t");
}

#[test]
fn every_function_refuses_the_wrong_number_of_arguments_and_names_itself() {
    let functions = public_functions();
    assert!(functions.len() > 140, "{} functions", functions.len());
    let mut s = Session::new().unwrap();
    let mut tried = 0;
    for (name, params) in &functions {
        let (required, max) = arity(params);
        let mut counts = Vec::new();
        if required > 0 {
            counts.push(required - 1);
        }
        if let Some(m) = max {
            counts.push(m + 1);
        }
        for n in counts {
            let src = call(name, &vec!["1"; n]);
            let e = s
                .eval(&src)
                .expect_err(&format!("{src} should be an arity error"));
            let want = format!("got {n}");
            assert!(
                e.message.contains(&format!("({name}")) && e.message.contains(&want),
                "{src}: {}",
                e.message
            );
            tried += 1;
        }
    }
    eprintln!(
        "{} functions, {tried} calls of the wrong arity",
        functions.len()
    );
    assert!(tried > 200, "{tried} calls");
    sane(&mut s);
}

#[test]
fn every_function_refuses_arguments_of_the_wrong_type_and_names_the_value() {
    let mut s = Session::new().unwrap();
    s.eval("(define k (kitchen-world)) (define before (world-snapshot k))")
        .unwrap();
    let mut refused = BTreeSet::new();
    for (name, params) in public_functions() {
        let (required, _) = arity(params);
        if required == 0 || ACCEPT_ANY_VALUE.contains(&name) {
            continue;
        }
        let refusal = WRONG.iter().find_map(|bad| {
            let src = call(name, &vec![*bad; required]);
            s.eval(&src)
                .err()
                .map(|e| (src, e, bad.trim_start_matches('\'')))
        });
        let Some((src, e, bad)) = refusal else {
            panic!("({name} {params}) accepts 42 and 'nope for every argument: list it in ACCEPT_ANY_VALUE or check its arguments");
        };
        assert!(
            e.message.starts_with(&format!("{name}:")) && e.message.contains(bad),
            "{src}: {}",
            e.message
        );
        refused.insert(name);
    }
    eprintln!("{} functions refused a wrong type", refused.len());
    assert!(refused.len() > 100, "{} functions", refused.len());
    sane(&mut s);
    let same = s.eval("(equal? before (world-snapshot k))").unwrap();
    assert_eq!(same.last().unwrap().to_string(), "#t");
}

#[test]
fn functions_listed_as_taking_any_value_really_do() {
    // The exemptions above must stay true, or they hide a missing check.
    let mut s = Session::new().unwrap();
    let known: BTreeSet<&str> = public_functions().into_iter().map(|(n, _)| n).collect();
    for name in ACCEPT_ANY_VALUE {
        assert!(known.contains(name), "{name} is no longer a function");
        for bad in WRONG {
            let src = format!("({name} {bad})");
            assert!(s.eval(&src).is_ok(), "{src} failed");
        }
    }
}

#[test]
fn every_library_function_has_a_row_in_the_hand_table() {
    let table = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/scheme/bad-input.scm"
    ))
    .unwrap();
    let mut missing = Vec::new();
    for (_, file, source) in spatula::lisp_bindings::SCHEME_LIBRARIES {
        let macros: BTreeSet<&str> = source
            .match_indices("(define-syntax ")
            .filter_map(|(i, m)| source[i + m.len()..].split_whitespace().next())
            .collect();
        // The names each library provides, internal ones and macros left out.
        let names: Vec<&str> = spatula::lisp_bindings::provided_names(source)
            .into_iter()
            .filter(|n| !n.starts_with('%') && !macros.contains(n))
            .collect();
        for n in names {
            let used = table.contains(&format!("({n} ")) || table.contains(&format!("({n})"));
            let value = table.contains(&format!(" {n})")) || table.contains(&format!(" {n} "));
            if !used && !value {
                missing.push(format!("{n} ({file})"));
            }
        }
    }
    assert!(
        missing.is_empty(),
        "no bad-input row in tests/scheme/bad-input.scm for: {}",
        missing.join(", ")
    );
}
