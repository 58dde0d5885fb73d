//! Where a user's file fails: Steel reports an error raised inside spatula's own libraries
//! (a plan failure no handler caught) at the library's line. Before evaluating a file, each
//! of its top-level forms is preceded by `(%at-form! LINE COLUMN)`, written at the end of the
//! line before it so that no line of the file moves, and the session keeps the last one
//! evaluated: the form that was running when the error came.

/// The value of a marker, which `eval_file` leaves out of the file's values.
pub const MARKED: &str = "%at-form";

/// The file's text with a marker before every top-level form after the first line, and
/// where the first form is (which the session records before the file runs: a marker on the
/// first line would show in Steel's reports of it). The text unchanged and `None` when it
/// cannot be read as balanced forms (Steel then reports what is wrong with it).
pub fn mark(source: &str) -> (String, Option<(usize, usize)>) {
    let Some(starts) = form_starts(source) else {
        return (source.to_string(), None);
    };
    let first = starts.first().map(|&s| line_column(source, s));
    let mut out = String::with_capacity(source.len() + 24 * starts.len());
    let mut done = 0;
    for start in starts {
        let (line, column) = line_column(source, start);
        // Before the newline that ends the previous line, when the form begins its line and
        // that line holds no comment or string the marker could fall into; else right
        // before the form (shifting the columns after it on its line).
        let at = source[..start]
            .rfind('\n')
            .filter(|&nl| nl >= done && source[nl..start].trim().is_empty())
            .filter(|&nl| {
                let line = &source[source[..nl].rfind('\n').map_or(0, |n| n + 1)..nl];
                !line.contains([';', '"', '|'])
            })
            .unwrap_or(start);
        if line == 1 && at == start {
            // On the first line: the first form, or one beside it (the same line).
            continue;
        }
        out.push_str(&source[done..at]);
        out.push_str(&format!(" (%at-form! {line} {column})"));
        done = at;
    }
    out.push_str(&source[done..]);
    (out, first)
}

/// 1-based line and column (in characters) of byte offset `at`.
fn line_column(source: &str, at: usize) -> (usize, usize) {
    let before = &source[..at];
    let line = before.matches('\n').count() + 1;
    let column = before[before.rfind('\n').map_or(0, |n| n + 1)..]
        .chars()
        .count()
        + 1;
    (line, column)
}

/// Byte offsets where the top-level forms begin, or `None` when the brackets do not balance
/// or a string or block comment does not end.
fn form_starts(s: &str) -> Option<Vec<usize>> {
    let b = s.as_bytes();
    let mut starts = Vec::new();
    let mut depth = 0usize;
    let mut i = 0;
    // Where a form's quote prefix (' ` , ,@ #') began, at depth 0.
    let mut prefix: Option<usize> = None;
    while i < b.len() {
        match b[i] {
            b';' => {
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
                continue;
            }
            b'#' if b.get(i + 1) == Some(&b'|') => {
                let end = s[i + 2..].find("|#")?;
                i += end + 4;
                continue;
            }
            b'"' => {
                if depth == 0 {
                    starts.push(prefix.take().unwrap_or(i));
                }
                i += 1;
                loop {
                    match b.get(i)? {
                        b'\\' => i += 2,
                        b'"' => break,
                        _ => i += 1,
                    }
                }
                i += 1;
                continue;
            }
            b'(' | b'[' => {
                if depth == 0 {
                    starts.push(prefix.take().unwrap_or(i));
                }
                depth += 1;
            }
            b')' | b']' => depth = depth.checked_sub(1)?,
            c if c.is_ascii_whitespace() => {}
            b'\'' | b'`' | b',' if depth == 0 => {
                prefix.get_or_insert(i);
            }
            _ => {
                // An atom (or a character literal such as #\( ): read to its end.
                let begin = i;
                if b[i] == b'#' && b.get(i + 1) == Some(&b'\\') {
                    i += 3;
                }
                while i < b.len()
                    && !b[i].is_ascii_whitespace()
                    && !matches!(b[i], b'(' | b')' | b'[' | b']' | b'"' | b';')
                {
                    i += 1;
                }
                if depth == 0 {
                    let p = prefix.take().unwrap_or(begin);
                    // `#'` and `#(` prefixes read as part of what follows.
                    if !(i - begin == 1 && b[begin] == b'#') {
                        starts.push(p);
                    } else {
                        prefix = Some(p);
                    }
                }
                continue;
            }
        }
        i += 1;
    }
    (depth == 0 && prefix.is_none()).then_some(starts)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn forms_are_found_past_comments_strings_and_characters() {
        let s = "; a ( comment\n(define x \"a ) string\") #| block ( |#\n  'sym #\\( 42\n(f [x])";
        let starts = form_starts(s).unwrap();
        let texts: Vec<&str> = starts.iter().map(|&i| &s[i..i + 4]).collect();
        assert_eq!(texts, vec!["(def", "'sym", "#\\( ", "42\n(", "(f ["]);
    }

    #[test]
    fn a_marker_never_lands_in_a_comment() {
        let (m, _) = mark("(define x 1) ; a note\n(f x)");
        assert!(m.contains("; a note\n (%at-form! 2 1)(f x)"), "{m}");
    }

    #[test]
    fn unbalanced_text_is_left_alone() {
        assert_eq!(form_starts("(define x"), None);
        assert_eq!(form_starts("x)"), None);
        assert_eq!(form_starts("\"open"), None);
        assert_eq!(mark("(define x"), ("(define x".to_string(), None));
    }

    #[test]
    fn markers_keep_every_line_where_it_was() {
        let s = "(define x 1)\n\n(top-level\n  (f x))\n";
        let (m, first) = mark(s);
        assert_eq!(first, Some((1, 1)));
        assert_eq!(m.lines().count(), s.lines().count());
        for (a, b) in s.lines().zip(m.lines()) {
            assert!(
                b.starts_with(a) || b.ends_with(a.trim_start()),
                "{a:?} -> {b:?}"
            );
        }
        // Nothing on the first line: its form is recorded before the file runs.
        assert!(
            m.starts_with("(define x 1)\n (%at-form! 3 1)\n(top-level"),
            "{m}"
        );
        assert_eq!(line_column("ab\ncd", 4), (2, 2));
    }
}
