//! `spatula check-urdf PATH...`: loads every URDF under the paths, one line per file.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{bail, Context, Result};
use spatula::robot::{check_urdfs, urdf_files, Outcome, UrdfOptions};

/// Prints `ok`, `warn` (with the warnings) or `error` (with the reason) per file and a total;
/// exits 1 when a file was refused.
pub fn main(paths: &[PathBuf], all_warnings: bool) -> Result<ExitCode> {
    let mut files = Vec::new();
    for p in paths {
        let found = urdf_files(p).with_context(|| format!("cannot read {}", p.display()))?;
        if found.is_empty() {
            bail!("no .urdf files under {}", p.display());
        }
        files.extend(found.into_iter().map(|f| (p.clone(), f)));
    }
    let list: Vec<PathBuf> = files.iter().map(|(_, f)| f.clone()).collect();
    let checks = check_urdfs(&list, &UrdfOptions::default());
    let (mut clean, mut warned, mut refused) = (0, 0, 0);
    for ((root, _), c) in files.iter().zip(&checks) {
        let shown = shown(root, &c.path);
        match &c.outcome {
            Outcome::Loaded(w) if w.is_empty() => {
                clean += 1;
                println!("ok     {shown}");
            }
            Outcome::Loaded(w) => {
                warned += 1;
                println!(
                    "warn   {shown}: {} warning{}: {}",
                    w.len(),
                    if w.len() == 1 { "" } else { "s" },
                    if all_warnings {
                        w.join(" | ")
                    } else {
                        first(w)
                    }
                );
            }
            Outcome::Refused(e) => {
                refused += 1;
                println!("error  {shown}: {e}");
            }
        }
    }
    println!(
        "{} files: {} loaded ({clean} clean, {warned} with warnings), {refused} refused",
        checks.len(),
        clean + warned
    );
    Ok(if refused == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// The path below the folder given, or as given.
fn shown(root: &Path, path: &Path) -> String {
    match path.strip_prefix(root) {
        Ok(rel) if !rel.as_os_str().is_empty() => rel.display().to_string(),
        _ => path.display().to_string(),
    }
}

/// The first warning, and how many more (`--warnings` prints them all).
fn first(w: &[String]) -> String {
    match w.len() {
        1 => w[0].clone(),
        n => format!("{} | and {} more (--warnings shows them)", w[0], n - 1),
    }
}
