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

/// Runs the tests of one file in a fresh session seeded with `seed`. Failures are printed
/// (expression, expected, computed) as they happen.
pub fn run_file(file: &Path, seed: u64) -> Result<FileResult, EvalError> {
    let mut session = Session::with_seed(seed)?;
    let mut result = FileResult::default();
    if let Err(e) = session.eval_file(file) {
        println!("ERROR {e}");
        if e.report.contains('\n') {
            println!("{}", e.report.trim_end());
        }
        result.failed += 1;
        result.error = Some(e.to_string());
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
