//! Running Scheme unit test files (the `(test name expr expected)` form of `lib/test.scm`),
//! for `spatula test` and for `cargo test`.

use std::path::{Path, PathBuf};

use crate::{EvalError, Session};

/// Results of one test file.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct FileResult {
    /// Tests that passed.
    pub passed: u64,
    /// Tests that failed, plus one when the file itself raised an error outside a test.
    pub failed: u64,
    /// The error the file raised outside any test, if it did.
    pub error: Option<String>,
}

/// Runs the tests of one file in a fresh session seeded with `seed`, one top-level form at a
/// time: a failure names the line of its `test` form, and an error outside a test form is
/// reported with its line (and counted as a failure) without skipping the rest of the file.
/// Failures are printed (expression, expected, computed) as they happen.
pub fn run_file(file: &Path, seed: u64) -> Result<FileResult, EvalError> {
    let mut session = Session::with_seed(seed)?;
    let mut result = FileResult::default();
    let text = std::fs::read_to_string(file).map_err(|e| EvalError {
        kind: crate::lisp_bindings::EvalErrorKind::Io,
        message: format!("cannot read {}: {e}", file.display()),
        location: None,
        report: format!("cannot read {}: {e}", file.display()),
    })?;
    let forms = match top_level_forms(&text) {
        Ok(f) => f,
        Err(why) => {
            println!("ERROR {}: {why}", file.display());
            result.failed += 1;
            result.error = Some(why);
            Vec::new()
        }
    };
    for (line, form) in forms {
        session.eval(&format!("(%test-at! {line})"))?;
        if let Err(e) = session.eval(form) {
            println!("ERROR {}:{line}: {}", file.display(), e.message);
            result.failed += 1;
            result
                .error
                .get_or_insert_with(|| format!("line {line}: {}", e.message));
        }
    }
    let counts = session.eval("(test-results)")?;
    let nums: Vec<u64> = counts
        .last()
        .and_then(|v| v.as_list())
        .unwrap_or_default()
        .iter()
        .filter_map(|v| v.as_f64())
        .map(|x| x as u64)
        .collect();
    if let [p, f] = nums.as_slice() {
        result.passed += p;
        result.failed += f;
    }
    Ok(result)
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

/// The `.scm` files at `path`: the file itself, or every `.scm` file in the folder and its
/// subfolders, sorted.
pub fn scheme_files(path: &Path) -> std::io::Result<Vec<PathBuf>> {
    if path.is_file() {
        return Ok(vec![path.to_path_buf()]);
    }
    let mut out = Vec::new();
    let mut stack = vec![path.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir)? {
            let p = entry?.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|e| e == "scm") {
                out.push(p);
            }
        }
    }
    out.sort();
    Ok(out)
}

#[cfg(test)]
mod test {
    use super::top_level_forms;

    #[test]
    fn forms_are_split_with_their_lines() {
        let src = "; a comment (not a form)\n(define x 1)\n\n'(a \"b)\" #\\( c)\n#| block ( |#\nx \"s\"\n(test \"t\"\n  x 1)";
        let forms = top_level_forms(src).unwrap();
        let got: Vec<(usize, &str)> = forms;
        assert_eq!(
            got,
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
}
