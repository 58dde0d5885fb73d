//! `spatula test [PATH]`: every `.scm` file under PATH, each in a fresh session.

use std::path::Path;
use std::process::ExitCode;

use anyhow::{bail, Context, Result};
use spatula::testing::{run_file, scheme_files};

/// Runs every file and prints `N passed, N failed`; non-zero exit when anything failed.
pub fn main(path: &Path, seed: u64) -> Result<ExitCode> {
    let files = scheme_files(path).with_context(|| format!("cannot read {}", path.display()))?;
    if files.is_empty() {
        bail!("no .scm files under {}", path.display());
    }
    let (mut passed, mut failed) = (0, 0);
    for f in &files {
        let r = run_file(f, seed).map_err(|e| anyhow::anyhow!("{e}"))?;
        println!("{}: {} passed, {} failed", f.display(), r.passed, r.failed);
        passed += r.passed;
        failed += r.failed;
    }
    println!("{passed} passed, {failed} failed");
    Ok(if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
