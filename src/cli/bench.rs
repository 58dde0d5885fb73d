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
        spatula: std::env::current_exe().ok(),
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

/// `spatula bench --verdicts SEEDS`: one JSON line per candidate on standard output; the
/// agreement with the peer's verdicts, when its file is there, on standard error.
pub fn verdicts(seeds: &str, candidates: usize) -> Result<ExitCode> {
    use spatula::bench::verdicts as v;
    let seeds = v::parse_seeds(seeds)?;
    if candidates == 0 {
        anyhow::bail!("--candidates must be at least 1, got 0");
    }
    let dir = spatula::bench_scene::data_dir().context(
        "--verdicts needs the benchmark scene: ../shared/data/pycram beside the crate, or SPATULA_DATA_DIR",
    )?;
    let q = spatula::bench::query::Query::on_bench_scene(&dir)?;
    let mut mine = Vec::new();
    for &seed in &seeds {
        for (i, (x, y)) in spatula::bench::query::Candidates::new(seed)
            .take(candidates)
            .enumerate()
        {
            let line = v::check(&q, seed, i, x, y)?;
            println!("{}", line.json());
            mine.push(line);
        }
    }
    if let Some(file) = v::peer_file(&dir) {
        match v::compare(&mine, &v::read_peer(&file)?) {
            Ok(a) => {
                for (k, name) in ["stable", "visible", "reachable", "solution"]
                    .iter()
                    .enumerate()
                {
                    eprintln!("{name:10} agrees with the peer on {}", a.share(k));
                }
                for (name, ours, peer) in &a.differences {
                    eprintln!(
                        "  {name} differs: seed {} #{} ({:.4}, {:.4}); here d {:.4} a {:.4} ratio {:.3}; peer d {:?} a {:?} ratio {:?}",
                        ours.seed, ours.i, ours.x, ours.y, ours.d, ours.a, ours.ratio, peer.d, peer.a, peer.ratio
                    );
                }
            }
            Err(e) => eprintln!("not compared with the peer: {e:#}"),
        }
    }
    Ok(ExitCode::SUCCESS)
}
