//! Contract: every Scheme-visible name has a help entry (`src/lisp_bindings/help/*.md`,
//! also the Rust docs of `spatula::lisp_bindings::vocabulary`), no entry documents a name
//! that does not exist, a Rust function's entry shows the signature it was registered
//! with, and every example gives what its `;; =>` line says (or fails as its `;; error:`
//! line says). So the reference cannot drift from the code.

use std::collections::{BTreeMap, BTreeSet};

use spatula::examples::{run_block, Printing};
use spatula::lisp_bindings::help::{self, HelpEntry};
use spatula::lisp_bindings::{provided_names, signatures, SCHEME_LIBRARIES};
use spatula::Session;

/// Every Scheme-visible name (internal `%` names left out) with its recorded parameters
/// (`None` for the libraries' functions and forms).
fn visible_names() -> BTreeMap<String, Option<&'static str>> {
    let _ = Session::new().unwrap(); // records the signatures
    let mut names: BTreeMap<String, Option<&'static str>> = signatures::all()
        .into_iter()
        .filter(|(_, n, _)| !n.starts_with('%'))
        .map(|(_, n, p)| (n.to_string(), Some(p)))
        .collect();
    for (_, _, source) in SCHEME_LIBRARIES {
        for n in provided_names(source) {
            if !n.starts_with('%') {
                names.entry(n.to_string()).or_insert(None);
            }
        }
    }
    names
}

#[test]
fn every_scheme_visible_name_has_exactly_one_entry_and_every_entry_a_name() {
    let names = visible_names();
    let mut count: BTreeMap<&str, usize> = BTreeMap::new();
    for e in help::entries() {
        *count.entry(e.name.as_str()).or_default() += 1;
    }
    let missing: Vec<&String> = names
        .keys()
        .filter(|n| !count.contains_key(n.as_str()))
        .collect();
    assert!(missing.is_empty(), "no help entry for: {missing:?}");
    let twice: Vec<_> = count.iter().filter(|(_, c)| **c > 1).collect();
    assert!(twice.is_empty(), "documented twice: {twice:?}");
    let stale: Vec<&&str> = count.keys().filter(|n| !names.contains_key(**n)).collect();
    assert!(
        stale.is_empty(),
        "entries for names that do not exist: {stale:?}"
    );
    assert!(names.len() > 200, "{} names", names.len());
}

#[test]
fn rust_functions_show_the_signature_they_were_registered_with() {
    let names = visible_names();
    let mut wrong = Vec::new();
    for e in help::entries() {
        let Some(Some(params)) = names.get(&e.name) else {
            continue;
        };
        let want = if params.is_empty() {
            format!("({})", e.name)
        } else {
            format!("({} {params})", e.name)
        };
        let first = e.signatures.first().map(String::as_str).unwrap_or("");
        if !(first == want || first.starts_with(&format!("{want} "))) {
            wrong.push(format!("{}: `{first}`, registered as `{want}`", e.name));
        }
    }
    assert!(wrong.is_empty(), "signatures differ:\n{}", wrong.join("\n"));
}

#[test]
fn help_prints_every_entry_and_apropos_finds_it() {
    let mut s = Session::new().unwrap();
    for e in help::entries() {
        assert!(!e.signatures.is_empty(), "{} has no signature line", e.name);
        assert!(!e.summary().is_empty(), "{} has no description", e.name);
        assert!(!e.examples().is_empty(), "{} has no example", e.name);
        let found = s.eval(&format!("(apropos {:?})", e.name)).unwrap();
        let list = found.last().unwrap().to_string();
        assert!(
            list.trim_matches(|c| c == '(' || c == ')')
                .split(' ')
                .any(|n| n == e.name),
            "(apropos {:?}) = {list}",
            e.name
        );
    }
    // The printed text is the entry's: signature and example included.
    let text = help::help_text_for("stable?").unwrap();
    assert!(text.contains("(stable? world object)"), "{text}");
    assert!(text.contains("(kitchen-world)"), "{text}");
    // Unknown names suggest the close ones; a bad argument says what is accepted.
    let e = s.eval("(help 'stabel?)").unwrap_err();
    assert!(e.message.contains("did you mean: stable?"), "{}", e.message);
    let e = s.eval("(help 42)").unwrap_err();
    assert!(
        e.message.contains("quoted name") && e.message.contains("42"),
        "{}",
        e.message
    );
    let e = s.eval("(apropos 'x)").unwrap_err();
    assert!(e.message.starts_with("apropos:"), "{}", e.message);
}

/// Runs an entry's examples in `s`; returns what went wrong.
fn run_examples(s: &mut Session, e: &HelpEntry) -> Vec<String> {
    let mut problems = Vec::new();
    for block in e.examples() {
        for o in run_block(s, block, Printing::Exact) {
            if o.ok {
                continue;
            }
            let got = match &o.got {
                Ok(v) => format!("gave {v}"),
                Err(m) => format!("failed: {m}"),
            };
            match &o.stated {
                Some(want) => {
                    problems.push(format!("{}: {}\n  want {want}\n  {got}", e.name, o.form))
                }
                None => problems.push(format!("{}: {} {got}", e.name, o.form)),
            }
        }
    }
    problems
}

#[test]
fn every_example_gives_what_its_entry_says() {
    let mut problems = Vec::new();
    let mut checked = 0;
    let groups: BTreeSet<&str> = help::entries().iter().map(|e| e.group).collect();
    for group in groups {
        // One session per help file, examples in file order (as the help files promise).
        let mut s = Session::new().unwrap();
        for e in help::entries().iter().filter(|e| e.group == group) {
            problems.extend(run_examples(&mut s, e));
            checked += 1;
        }
    }
    assert!(
        problems.is_empty(),
        "{} problems:\n{}",
        problems.len(),
        problems.join("\n")
    );
    assert!(checked > 200, "{checked} entries");
}
