//! Contract: every Scheme-visible name has a help entry (`src/lisp_bindings/help/*.md`,
//! also the Rust docs of `spatula::lisp_bindings::vocabulary`), no entry documents a name
//! that does not exist, a Rust function's entry shows the signature it was registered
//! with, and every example gives what its `;; =>` line says (or fails as its `;; error:`
//! line says). So the reference cannot drift from the code.

use std::collections::{BTreeMap, BTreeSet};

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

/// Top-level forms of `text` (comments skipped, quote marks kept with their datum).
fn forms(text: &str) -> Vec<String> {
    let chars: Vec<char> = text.chars().collect();
    let mut out: Vec<String> = Vec::new();
    let (mut depth, mut start, mut i) = (0i32, None::<usize>, 0);
    let mut in_string = false;
    while i < chars.len() {
        let c = chars[i];
        if in_string {
            if c == '\\' {
                i += 1;
            } else if c == '"' {
                in_string = false;
            }
        } else if c == ';' {
            while i < chars.len() && chars[i] != '\n' {
                i += 1;
            }
            continue;
        } else if c == '"' {
            in_string = true;
            start.get_or_insert(i);
        } else if c == '(' || c == '[' {
            start.get_or_insert(i);
            depth += 1;
        } else if c == ')' || c == ']' {
            depth -= 1;
            if depth == 0 {
                if let Some(s) = start.take() {
                    out.push(chars[s..=i].iter().collect::<String>());
                }
            }
        } else if c.is_whitespace() {
            if depth == 0 {
                if let Some(s) = start.take() {
                    out.push(chars[s..i].iter().collect::<String>());
                }
            }
        } else if c == '#' && chars.get(i + 1) == Some(&'\\') {
            start.get_or_insert(i);
            i += 2;
        } else {
            start.get_or_insert(i);
        }
        i += 1;
    }
    if let Some(s) = start {
        out.push(chars[s..].iter().collect::<String>());
    }
    // A lone quote mark belongs to the datum after it.
    let mut merged: Vec<String> = Vec::new();
    let mut pending = String::new();
    for f in out {
        if f.as_str() == "'" || f.as_str() == "`" || f.as_str() == "," {
            pending.push_str(&f);
        } else {
            merged.push(format!("{pending}{f}"));
            pending.clear();
        }
    }
    merged
}

/// Runs an entry's examples in `s`; returns what went wrong.
fn run_examples(s: &mut Session, e: &HelpEntry) -> Vec<String> {
    let mut problems = Vec::new();
    for block in e.examples() {
        let mut chunk = String::new();
        for line in block.lines() {
            let t = line.trim_start();
            let check = t
                .strip_prefix(";; =>")
                .map(|w| (true, w.trim()))
                .or_else(|| t.strip_prefix(";; error:").map(|w| (false, w.trim())));
            let Some((value_check, want)) = check else {
                chunk.push_str(line);
                chunk.push('\n');
                continue;
            };
            let fs = forms(&std::mem::take(&mut chunk));
            let Some((last, before)) = fs.split_last() else {
                problems.push(format!("{}: a check with no form before it", e.name));
                continue;
            };
            for f in before {
                if let Err(err) = s.eval(f) {
                    problems.push(format!("{}: {f} failed: {}", e.name, err.message));
                }
            }
            match (s.eval(last), value_check) {
                (Ok(v), true) => {
                    let got = v.last().map(|v| v.to_string()).unwrap_or_default();
                    if got != want {
                        problems.push(format!("{}: {last}\n  want {want}\n  got  {got}", e.name));
                    }
                }
                (Err(err), true) => {
                    problems.push(format!("{}: {last} failed: {}", e.name, err.message))
                }
                (Ok(v), false) => problems.push(format!(
                    "{}: {last} should fail with {want:?}, gave {}",
                    e.name,
                    v.last().map(|v| v.to_string()).unwrap_or_default()
                )),
                (Err(err), false) => {
                    if !err.message.contains(want) {
                        problems.push(format!(
                            "{}: {last}: the error {:?} does not contain {want:?}",
                            e.name, err.message
                        ));
                    }
                }
            }
        }
        for f in forms(&chunk) {
            if let Err(err) = s.eval(&f) {
                problems.push(format!("{}: {f} failed: {}", e.name, err.message));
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

#[test]
fn the_form_splitter_keeps_quotes_strings_and_comments_apart() {
    assert_eq!(
        forms("(a 1) ; (not this)\n'(b \"c)\" ) sym #\\( 'x"),
        vec!["(a 1)", "'(b \"c)\" )", "sym", "#\\(", "'x"]
    );
}
