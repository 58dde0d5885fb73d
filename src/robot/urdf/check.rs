//! Loading every URDF under some paths, for `spatula check-urdf` and the loading tests.

use std::path::{Path, PathBuf};

use super::{load_urdf, UrdfOptions};

/// What loading one file gave.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// It loaded; the warnings (empty for a clean file).
    Loaded(Vec<String>),
    /// It was refused, with this message.
    Refused(String),
}

/// One file's check.
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfCheck {
    /// The file.
    pub path: PathBuf,
    /// What loading it gave.
    pub outcome: Outcome,
}

/// The `.urdf` files at `path` (a file, or a folder searched recursively), sorted.
pub fn urdf_files(path: &Path) -> std::io::Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    if path.is_file() {
        out.push(path.to_path_buf());
        return Ok(out);
    }
    let mut stack = vec![path.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir)? {
            let p = entry?.path();
            if p.is_dir() {
                stack.push(p);
            } else if p
                .extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("urdf"))
            {
                out.push(p);
            }
        }
    }
    out.sort();
    Ok(out)
}

/// Loads each file (read afresh, not from the cache) and says what happened.
pub fn check_urdfs(files: &[PathBuf], options: &UrdfOptions) -> Vec<UrdfCheck> {
    let options = UrdfOptions {
        cache: false,
        ..options.clone()
    };
    files
        .iter()
        .map(|f| UrdfCheck {
            path: f.clone(),
            outcome: match load_urdf(f, &options) {
                Ok(m) => Outcome::Loaded(m.warnings().to_vec()),
                Err(e) => Outcome::Refused(e.to_string()),
            },
        })
        .collect()
}
