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
    // A spinner with the section and, in the query, the seed with its tries and
    // rejections; only on a terminal.
    let bar = std::io::IsTerminal::is_terminal(&std::io::stderr()).then(|| {
        let b = indicatif::ProgressBar::new_spinner();
        b.enable_steady_tick(std::time::Duration::from_millis(120));
        b
    });
    if let Some(b) = &bar {
        let b = b.clone();
        spatula::bench::progress::set_sink(Some(Box::new(move |line| {
            b.set_message(line.to_string())
        })));
    }
    let result = run(&options);
    spatula::bench::progress::set_sink(None);
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let (report, mismatches) = result?;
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
