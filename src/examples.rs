//! Checked examples in documentation: the help entries (`src/lisp_bindings/help/*.md`)
//! and the tutorial (`docs/tutorial.md`) show Scheme with the values it gives, and tests
//! evaluate them so the text cannot rot.
//!
//! In a ```` ```scheme ```` block, a line `;; => text` states what the form before it
//! prints as, and `;; error: text` a part of the error it raises; other forms must run
//! without error.

use crate::{Session, Value};

/// How values are printed for comparison.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Printing {
    /// `write` syntax, floats exact (the help entries).
    Exact,
    /// As the REPL prints results: floats rounded to four decimals (the tutorial).
    Repl,
}

/// The ```` ```scheme ```` blocks of a Markdown text, in order.
pub fn scheme_blocks(markdown: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut rest = markdown;
    while let Some(start) = rest.find("```scheme\n") {
        let after = &rest[start + 10..];
        let Some(end) = after.find("```") else { break };
        out.push(&after[..end]);
        rest = &after[end + 3..];
    }
    out
}

/// The top-level forms of Scheme `text`: comments skipped, quote marks kept with their
/// datum.
pub fn forms(text: &str) -> Vec<String> {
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
                    out.push(chars[s..=i].iter().collect());
                }
            }
        } else if c.is_whitespace() {
            if depth == 0 {
                if let Some(s) = start.take() {
                    out.push(chars[s..i].iter().collect());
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
        out.push(chars[s..].iter().collect());
    }
    let mut merged: Vec<String> = Vec::new();
    let mut pending = String::new();
    for f in out {
        if matches!(f.as_str(), "'" | "`" | ",") {
            pending.push_str(&f);
        } else {
            merged.push(format!("{pending}{f}"));
            pending.clear();
        }
    }
    merged
}

fn printed(v: &[Value], printing: Printing) -> String {
    let Some(v) = v.last() else {
        return String::new();
    };
    match printing {
        Printing::Exact => v.to_string(),
        Printing::Repl => v.readable(),
    }
}

/// One check of a block: the form, what the text says, and what it gave.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Outcome {
    /// The form checked.
    pub form: String,
    /// What the text states (`;; =>` or `;; error:`), `None` for an unchecked form.
    pub stated: Option<String>,
    /// What evaluating it printed, or the error's message.
    pub got: Result<String, String>,
    /// Whether that agrees with the text.
    pub ok: bool,
}

/// Evaluates `block` form by form in `s`, comparing with its `;; =>` and `;; error:`
/// lines.
pub fn run_block(s: &mut Session, block: &str, printing: Printing) -> Vec<Outcome> {
    let mut out = Vec::new();
    let mut chunk = String::new();
    let mut run = |s: &mut Session, f: &str, stated: Option<(bool, &str)>| {
        let r = s.eval(f);
        let got = r
            .as_ref()
            .map(|v| printed(v, printing))
            .map_err(|e| e.message.clone());
        let ok = match (stated, &got) {
            (None, g) => g.is_ok(),
            (Some((true, want)), Ok(g)) => g == want,
            (Some((false, want)), Err(m)) => m.contains(want),
            _ => false,
        };
        out.push(Outcome {
            form: f.to_string(),
            stated: stated.map(|(_, w)| w.to_string()),
            got,
            ok,
        });
    };
    for line in block.lines() {
        let t = line.trim_start();
        let check = t
            .strip_prefix(";; =>")
            .map(|w| (true, w.trim()))
            .or_else(|| t.strip_prefix(";; error:").map(|w| (false, w.trim())));
        let Some(check) = check else {
            chunk.push_str(line);
            chunk.push('\n');
            continue;
        };
        let fs = forms(&std::mem::take(&mut chunk));
        match fs.split_last() {
            Some((last, before)) => {
                for f in before {
                    run(s, f, None);
                }
                run(s, last, Some(check));
            }
            None => run(s, "", Some(check)),
        }
    }
    for f in forms(&chunk) {
        run(s, &f, None);
    }
    out
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn forms_keep_quotes_strings_and_comments_apart() {
        assert_eq!(
            forms("(a 1) ; (not this)\n'(b \"c)\" ) sym #\\( 'x"),
            vec!["(a 1)", "'(b \"c)\" )", "sym", "#\\(", "'x"]
        );
    }

    #[test]
    fn a_block_agrees_or_says_where_it_does_not() {
        let mut s = Session::new().unwrap();
        let block = "(define x 2)\n(+ x 1)\n;; => 3\n(* x 0.123456)\n;; => 0.2469\n(car '())\n;; error: car\n(+ x 1)\n;; => 4\n";
        let o = run_block(&mut s, block, Printing::Repl);
        assert_eq!(o.len(), 5);
        assert!(o[..4].iter().all(|o| o.ok), "{o:?}");
        assert!(!o[4].ok);
        assert_eq!(o[4].got, Ok("3".to_string()));
        let exact = run_block(&mut s, "(* x 0.123456)\n;; => 0.2469\n", Printing::Exact);
        assert!(!exact[0].ok, "exact printing keeps every digit");
    }
}
