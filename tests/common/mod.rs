//! Helpers shared by the integration tests that read the real data in place.

use std::path::PathBuf;

/// `$SPATULA_DATA_DIR/pycram`, or `../shared/data/pycram` beside the crate. Outside CI a
/// missing folder skips the calling test with a message (`None`); under `CI=true` it is a
/// failure, so the real-data tests cannot silently stop running.
#[allow(dead_code)]
pub fn data_dir() -> Option<PathBuf> {
    shared_dir("pycram")
}

/// `$SPATULA_DATA_DIR/pybullet_data`, or `../shared/data/pybullet_data`; missing as for
/// [`data_dir`].
#[allow(dead_code)]
pub fn pybullet_dir() -> Option<PathBuf> {
    shared_dir("pybullet_data")
}

fn shared_dir(name: &str) -> Option<PathBuf> {
    let dir = std::env::var_os("SPATULA_DATA_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/data"))
        .join(name);
    if dir.is_dir() {
        return Some(dir);
    }
    if std::env::var("CI").is_ok_and(|v| v == "true") {
        panic!(
            "real data not found at {} (set SPATULA_DATA_DIR)",
            dir.display()
        );
    }
    eprintln!(
        "skipped: real data not found at {} (set SPATULA_DATA_DIR)",
        dir.display()
    );
    None
}
