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

pub use crate::lisp_bindings::top_level_forms;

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
