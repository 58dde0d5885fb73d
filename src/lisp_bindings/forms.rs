//! Where a user's file fails: Steel reports an error raised inside spatula's own libraries
//! (a plan failure no handler caught) at the library's line. Before evaluating a file, each
//! of its top-level forms is preceded by `(%at-form! LINE COLUMN)`, written at the end of the
//! line before it so that no line of the file moves, and the session keeps the last one
//! evaluated: the form that was running when the error came. The forms are read by
//! [`top_level_forms`], which `spatula test` splits a file with too. A file is read into a
//! [`SourceFile`] (its text, marked), and an error is placed in it by [`placed_in_file`].

use std::path::{Path, PathBuf};

use super::error::{EvalError, EvalErrorKind};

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

/// Byte offsets where the top-level forms begin, or `None` when they do not read as
/// balanced forms.
fn form_starts(s: &str) -> Option<Vec<usize>> {
    let forms = top_level_forms(s).ok()?;
    Some(
        forms
            .iter()
            .map(|(_, f)| f.as_ptr() as usize - s.as_ptr() as usize)
            .collect(),
    )
}

/// The top-level forms of Scheme source, each with the line it starts on: what a reader
/// would take as one datum (a list, a quoted form, an atom), skipping comments. Fails on an
/// unclosed list or string, naming the line it opened on.
pub fn top_level_forms(text: &str) -> Result<Vec<(usize, &str)>, String> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let (mut i, mut line) = (0, 1);
    let mut depth = 0usize;
    let mut start: Option<(usize, usize)> = None;
    while i < bytes.len() {
        let c = bytes[i];
        match c {
            b'\n' => {
                line += 1;
                i += 1;
            }
            b';' => {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
            }
            b'#' if bytes.get(i + 1) == Some(&b'|') => {
                let open = line;
                i += 2;
                while i + 1 < bytes.len() && !(bytes[i] == b'|' && bytes[i + 1] == b'#') {
                    line += usize::from(bytes[i] == b'\n');
                    i += 1;
                }
                if i + 1 >= bytes.len() {
                    return Err(format!(
                        "the block comment opened on line {open} is never closed"
                    ));
                }
                i += 2;
            }
            b'"' => {
                let open = line;
                start.get_or_insert((i, line));
                i += 1;
                while i < bytes.len() && bytes[i] != b'"' {
                    line += usize::from(bytes[i] == b'\n');
                    i += if bytes[i] == b'\\' { 2 } else { 1 };
                }
                if i >= bytes.len() {
                    return Err(format!("the string opened on line {open} is never closed"));
                }
                i += 1;
                if depth == 0 {
                    let (s, l) = start.take().expect("started");
                    out.push((l, &text[s..i]));
                }
            }
            b'(' | b'[' => {
                start.get_or_insert((i, line));
                depth += 1;
                i += 1;
            }
            b')' | b']' => {
                if depth == 0 {
                    return Err(format!(
                        "line {line}: a `{}` with no `(` before it",
                        c as char
                    ));
                }
                depth -= 1;
                i += 1;
                if depth == 0 {
                    let (s, l) = start.take().expect("started");
                    out.push((l, &text[s..i]));
                }
            }
            b'\'' | b'`' | b',' => {
                start.get_or_insert((i, line));
                i += 1;
            }
            c if c.is_ascii_whitespace() => i += 1,
            _ => {
                // An atom: up to a delimiter (a character literal `#\(` included whole).
                start.get_or_insert((i, line));
                if c == b'#' && bytes.get(i + 1) == Some(&b'\\') {
                    i += 3;
                }
                while i < bytes.len()
                    && !bytes[i].is_ascii_whitespace()
                    && !matches!(bytes[i], b'(' | b')' | b'[' | b']' | b'"' | b';')
                {
                    i += 1;
                }
                if depth == 0 {
                    let (s, l) = start.take().expect("started");
                    out.push((l, &text[s..i]));
                }
            }
        }
    }
    if let Some((_, l)) = start {
        return Err(format!("the form that starts on line {l} is never closed"));
    }
    Ok(out)
}

/// A plan file as read, its top-level forms marked.
pub(super) struct SourceFile {
    pub(super) path: PathBuf,
    pub(super) source: String,
    pub(super) marked: String,
    pub(super) first: Option<(usize, usize)>,
    /// A regular file (Steel reads the metadata of a path it is given).
    real: bool,
}

impl SourceFile {
    /// The path Steel is given: none for a pipe (`/dev/stdin`).
    pub(super) fn steel_path(&self) -> Option<PathBuf> {
        self.real.then(|| self.path.clone())
    }
}

pub(super) fn read_file(path: &Path) -> Result<SourceFile, EvalError> {
    let source = std::fs::read_to_string(path).map_err(|e| EvalError {
        kind: EvalErrorKind::Io,
        message: format!("cannot read {}: {e}", path.display()),
        location: None,
        report: format!("cannot read {}: {e}", path.display()),
    })?;
    let real = std::fs::metadata(path).is_ok_and(|m| m.is_file());
    let (marked, first) = mark(&source);
    Ok(SourceFile {
        path: path.to_path_buf(),
        source,
        marked,
        first,
        real,
    })
}

/// An error Steel places inside spatula's libraries (or nowhere) is placed at the user's
/// form that was running, `path:line:col`, that line shown under the library's report.
pub(super) fn placed_in_file(
    mut e: EvalError,
    path: &Path,
    source: &str,
    form: Option<(usize, usize)>,
) -> EvalError {
    // The lines Steel quotes are the marked text's: show them as the user wrote them.
    e.report = without_markers(&e.report);
    let in_library = e
        .location
        .as_deref()
        .is_none_or(|l| l.starts_with("spatula/") || l.starts_with("#%private"));
    let Some((line, column)) = form.filter(|_| in_library) else {
        return e;
    };
    let place = format!("{}:{line}:{column}", path.display());
    let text = source.lines().nth(line - 1).unwrap_or("");
    let gutter = " ".repeat(line.to_string().len());
    e.report = format!(
        "{}\nnote: the form that was running\n{gutter} ┌─ {place}\n{gutter} │\n{line} │ {text}\n{gutter} │ {}^",
        e.report.trim_end(),
        " ".repeat(column - 1)
    );
    e.location = Some(place);
    e
}

/// `text` without the markers [`mark`] wrote into it.
fn without_markers(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(i) = rest.find(" (%at-form! ") {
        let after = &rest[i + " (%at-form! ".len()..];
        let end = after.find(')');
        let numbers = end.map(|e| &after[..e]);
        let is_marker = numbers.is_some_and(|n| {
            let parts: Vec<&str> = n.split(' ').collect();
            parts.len() == 2
                && parts
                    .iter()
                    .all(|p| !p.is_empty() && p.bytes().all(|b| b.is_ascii_digit()))
        });
        if is_marker {
            out.push_str(&rest[..i]);
            rest = &after[end.expect("a marker's end") + 1..];
        } else {
            out.push_str(&rest[..i + 1]);
            rest = &rest[i + 1..];
        }
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reports_quote_the_lines_without_markers() {
        let report = "1 │ (define (f n) (car n)) (%at-form! 2 1)\n  │ (%at-form! x) kept";
        assert_eq!(
            without_markers(report),
            "1 │ (define (f n) (car n))\n  │ (%at-form! x) kept"
        );
    }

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
    fn forms_are_split_with_their_lines() {
        let src = "; a comment (not a form)\n(define x 1)\n\n'(a \"b)\" #\\( c)\n#| block ( |#\nx \"s\"\n(test \"t\"\n  x 1)";
        let forms = top_level_forms(src).unwrap();
        assert_eq!(
            forms,
            vec![
                (2, "(define x 1)"),
                (4, "'(a \"b)\" #\\( c)"),
                (6, "x"),
                (6, "\"s\""),
                (7, "(test \"t\"\n  x 1)"),
            ]
        );
        assert_eq!(
            top_level_forms("(a\n(b)").unwrap_err(),
            "the form that starts on line 1 is never closed"
        );
        assert!(top_level_forms("(a))").unwrap_err().contains("line 1"));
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
