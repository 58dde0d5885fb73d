//! `spatula bench`: the benchmark of `../shared/bench/SCENE.md` and the default scene.

use std::path::Path;
use std::process::ExitCode;

use anyhow::{Context, Result};
use spatula::bench::suite::{run, Options};

/// Runs the benchmark, prints the table, then the JSON (or writes it to `json`). Exits 1
/// when a verdict at SCENE.md's fixed poses differs from the file's.
pub fn main(quick: bool, json: Option<&Path>, session: usize) -> Result<ExitCode> {
    let options = Options {
        quick,
        data_dir: spatula::bench_scene::data_dir(),
        session_queries: session,
    };
    let (report, mismatches) = run(&options)?;
    print!("{}", report.table());
    match json {
        Some(path) => {
            std::fs::write(path, report.json() + "\n")
                .with_context(|| format!("cannot write {}", path.display()))?;
            println!("\nJSON written to {}", path.display());
        }
        None => println!("\n{}", report.json()),
    }
    if mismatches.is_empty() {
        Ok(ExitCode::SUCCESS)
    } else {
        eprintln!(
            "spatula bench: verdicts differ from SCENE.md § 10: {}",
            mismatches.join("; ")
        );
        Ok(ExitCode::from(1))
    }
}
