//! A session for plan text you did not write ([`Session::sandboxed`](super::Session::sandboxed)):
//! the whole spatula vocabulary, none of the machine.
//!
//! What it takes away, and where:
//!
//! - **Steel's machine-reaching functions** (`engine.rs`). The engine is Steel's sandboxed
//!   one (no file system module, file ports that refuse, no TCP, HTTP or polling). What
//!   that engine still binds (processes, environment variables, nested engines, `load`,
//!   code from bytes, any module's values, blocking reads) is bound, once the libraries are
//!   compiled, to a function that refuses with its name ([`REFUSED`], the network's and the
//!   names of Steel's process and git modules), in the globals and in the builtin modules
//!   Steel's own source modules require; the process, git and network modules are empty.
//! - **`require` of files.** Modules resolve to Steel's and spatula's own; any other name is
//!   refused instead of read from disk.
//! - **What runs at compile time** (`text.rs`). Procedural macros (`defmacro`,
//!   `begin-for-syntax`, a `define-syntax` that is not a top-level `(define-syntax name
//!   (syntax-rules ...))`: one a macro expands to goes to Steel's macro engine, which runs
//!   its templates with the real functions) and reserved names (`#%prim.x`, mangled module
//!   names) are refused in the text before it is compiled, read by Steel's own lexer
//!   ([`check_source`]), and so are nests and sizes past [`MAX_DEPTH`] and
//!   [`MAX_SOURCE_BYTES`], since compiling cannot be interrupted. `eval` checks its datum
//!   by the same rules (`check_datum`).
//! - **One allocation or call no limit could stop.** `spatula/sandbox` wraps the
//!   constructors that take a size, `expt`, `string-replace` and the readers (which need a
//!   port: there is no standard input).
//! - **spatula's own files.** Natives that write files (pictures, `set-render-dir!`,
//!   `temp-directory`) refuse; those that read (URDFs, meshes, `set-package-path!`) read
//!   only regular files and folders under the directories the embedder allows
//!   ([`Sandbox::allow_reading`]), and URDFs find their meshes only there (no environment
//!   variables, `$(optenv)` its default).

use std::path::{Path, PathBuf};
use std::time::Duration;

mod engine;
mod text;

pub(in crate::lisp_bindings) use engine::{
    check_depth, check_size, engine, refuse_globals, PRELUDE,
};
pub use engine::{refused_names, REFUSED};
pub(in crate::lisp_bindings) use text::check_datum;
pub use text::{check_source, MAX_DEPTH, MAX_SOURCE_BYTES};

/// What a sandboxed session may read (the directories whose URDFs and meshes it may load;
/// nothing else is read, nothing is written) and its bounds. Made by the embedder, never by
/// plan text.
#[derive(Clone, Debug, PartialEq)]
pub struct Sandbox {
    readable: Vec<PathBuf>,
    time_limit: Option<Duration>,
    memory_limit: Option<u64>,
    max_samples: u64,
    max_pixels: u64,
}

/// A sandboxed evaluation's time limit unless the embedder sets another.
pub const DEFAULT_TIME_LIMIT: Duration = Duration::from_secs(60);
/// A sandboxed evaluation's memory limit unless the embedder sets another, bytes (1 GiB).
pub const DEFAULT_MEMORY_LIMIT: u64 = 1 << 30;
/// The most candidates one designator search of a sandboxed session draws, unless the
/// embedder sets another.
pub const DEFAULT_MAX_SAMPLES: u64 = 100_000;
/// The most pixels a camera of a sandboxed session has (2048 x 2048), unless the embedder
/// sets another.
pub const DEFAULT_MAX_PIXELS: u64 = 2048 * 2048;
/// The most a sandbox allows: what any camera may have (8192 x 8192).
pub const MAX_PIXELS_LIMIT: u64 = 8192 * 8192;
/// The largest `max_samples` a sandbox takes.
pub const MAX_SAMPLES_LIMIT: u64 = 1_000_000_000;
/// The longest time limit a sandbox takes (a day).
pub const TIME_LIMIT_LIMIT: Duration = Duration::from_secs(86_400);

impl Default for Sandbox {
    fn default() -> Self {
        Sandbox {
            readable: Vec::new(),
            time_limit: Some(DEFAULT_TIME_LIMIT),
            memory_limit: Some(DEFAULT_MEMORY_LIMIT),
            max_samples: DEFAULT_MAX_SAMPLES,
            max_pixels: DEFAULT_MAX_PIXELS,
        }
    }
}

impl Sandbox {
    /// A sandbox that reads nothing from disk (the shipped robots and the kitchen are built
    /// in), with the default bounds: 60 s and 1 GiB an evaluation, 100,000 candidates a
    /// designator search, 2048 x 2048 pixels a camera.
    pub fn new() -> Sandbox {
        Sandbox::default()
    }

    /// Each evaluation's time limit (`None`: none). Fails outside (0, 1 day].
    pub fn with_time_limit(mut self, limit: Option<Duration>) -> Result<Sandbox, String> {
        if let Some(l) = limit {
            if l.is_zero() || l > TIME_LIMIT_LIMIT {
                return Err(format!(
                    "a time limit of {} s: it must be more than 0 and at most {} s (a day), or none",
                    l.as_secs_f64(),
                    TIME_LIMIT_LIMIT.as_secs()
                ));
            }
        }
        self.time_limit = limit;
        Ok(self)
    }

    /// Each evaluation's memory limit, bytes (`None`: none); it holds where the program
    /// counts allocations ([`crate::memory::CountingAllocator`]). Fails outside 1 MiB to
    /// 1 TiB.
    pub fn with_memory_limit(mut self, bytes: Option<u64>) -> Result<Sandbox, String> {
        if let Some(b) = bytes {
            crate::memory::check_limit(b)?;
        }
        self.memory_limit = bytes;
        Ok(self)
    }

    /// The most candidates one designator search draws (`max-samples` is refused above
    /// it). Fails outside 1 to 10^9.
    pub fn with_max_samples(mut self, n: u64) -> Result<Sandbox, String> {
        self.max_samples = count_in("max-samples", n, MAX_SAMPLES_LIMIT, "")?;
        Ok(self)
    }

    /// The most pixels a camera (and so a render) has. Fails outside 1 to 8192 x 8192.
    pub fn with_max_pixels(mut self, n: u64) -> Result<Sandbox, String> {
        self.max_pixels = count_in("max-pixels", n, MAX_PIXELS_LIMIT, " (8192 x 8192)")?;
        Ok(self)
    }

    /// The most pixels a camera has.
    pub fn max_pixels(&self) -> u64 {
        self.max_pixels
    }

    /// Refuses a camera of more than [`Sandbox::max_pixels`] pixels.
    pub(crate) fn check_pixels(&self, fname: &str, width: u32, height: u32) -> Result<(), String> {
        let n = width as u64 * height as u64;
        if n > self.max_pixels {
            return Err(format!(
                "{fname}: a {width} x {height} camera has {n} pixels; a sandboxed session renders at most {} (Sandbox::with_max_pixels)",
                self.max_pixels
            ));
        }
        Ok(())
    }

    /// Each evaluation's time limit.
    pub fn time_limit(&self) -> Option<Duration> {
        self.time_limit
    }

    /// Each evaluation's memory limit, bytes.
    pub fn memory_limit(&self) -> Option<u64> {
        self.memory_limit
    }

    /// The most candidates one designator search draws.
    pub fn max_samples(&self) -> u64 {
        self.max_samples
    }

    /// Refuses a search of more than [`Sandbox::max_samples`] candidates.
    pub(crate) fn check_samples(&self, fname: &str, n: u64) -> Result<(), String> {
        if n > self.max_samples {
            return Err(format!(
                "{fname}: max-samples is {n}; a sandboxed session searches at most {} candidates per designator (Sandbox::with_max_samples)",
                self.max_samples
            ));
        }
        Ok(())
    }

    /// Lets the session read URDFs and meshes under `dir` (and its subdirectories). Fails
    /// when `dir` is not a directory.
    pub fn allow_reading(mut self, dir: impl AsRef<Path>) -> Result<Sandbox, String> {
        let dir = dir.as_ref();
        let real = dir
            .canonicalize()
            .ok()
            .filter(|d| d.is_dir())
            .ok_or_else(|| {
                format!(
                    "{} is not a directory; a sandbox reads under existing directories",
                    dir.display()
                )
            })?;
        if !self.readable.contains(&real) {
            self.readable.push(real);
        }
        Ok(self)
    }

    /// The directories it reads under, resolved.
    pub fn readable(&self) -> &[PathBuf] {
        &self.readable
    }

    /// `path`, resolved, if it lies under a readable directory; else the error `fname`
    /// raises.
    pub(crate) fn check_read(&self, fname: &str, path: &Path) -> Result<PathBuf, String> {
        let Ok(real) = path.canonicalize() else {
            // Missing: said so only inside the readable directories (outside, the answer
            // would tell which paths exist).
            let inside = path.is_absolute()
                && !path
                    .components()
                    .any(|c| c == std::path::Component::ParentDir)
                && self.readable.iter().any(|d| path.starts_with(d));
            if inside {
                return Err(format!("{fname}: {} does not exist", path.display()));
            }
            return Err(format!(
                "{fname}: {} is outside what this sandboxed session may read ({})",
                path.display(),
                self.describe_readable()
            ));
        };
        match real {
            // A file or a folder: not a pipe or a device, whose reading could wait forever.
            p if self.readable.iter().any(|d| p.starts_with(d)) && !(p.is_file() || p.is_dir()) => {
                Err(format!("{fname}: {} is not a regular file", path.display()))
            }
            p if self.readable.iter().any(|d| p.starts_with(d)) => Ok(p),
            _ => Err(format!(
                "{fname}: {} is outside what this sandboxed session may read ({})",
                path.display(),
                self.describe_readable()
            )),
        }
    }

    fn describe_readable(&self) -> String {
        if self.readable.is_empty() {
            "it may read no files".to_string()
        } else {
            format!(
                "it may read the files under {}",
                self.readable
                    .iter()
                    .map(|d| d.display().to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        }
    }
}

/// `n` when it is from 1 to `max`; else the error naming the sandbox's `what` and the range.
fn count_in(what: &str, n: u64, max: u64, note: &str) -> Result<u64, String> {
    if (1..=max).contains(&n) {
        Ok(n)
    } else {
        Err(format!(
            "a sandbox's {what} of {n}: it must be from 1 to {max}{note}"
        ))
    }
}

/// The error of a native that would write a file in a sandboxed session.
pub(crate) fn no_writes(fname: &str) -> String {
    format!("{fname}: a sandboxed session writes no files")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reading_is_held_to_the_allowed_directories() {
        let dir = std::env::temp_dir().join("spatula-sandbox-test");
        std::fs::create_dir_all(dir.join("inside")).unwrap();
        std::fs::write(dir.join("inside/a.urdf"), "x").unwrap();
        std::fs::write(dir.join("b.urdf"), "x").unwrap();
        let s = Sandbox::new().allow_reading(dir.join("inside")).unwrap();
        assert!(s.check_read("f", &dir.join("inside/a.urdf")).is_ok());
        let e = s.check_read("f", &dir.join("b.urdf")).unwrap_err();
        assert!(
            e.contains("outside what this sandboxed session may read"),
            "{e}"
        );
        // `..` does not lead out.
        assert!(s.check_read("f", &dir.join("inside/../b.urdf")).is_err());
        assert!(Sandbox::new()
            .allow_reading(dir.join("missing"))
            .unwrap_err()
            .contains("not a directory"));
        // A missing file: said so inside, outside like any other path outside.
        let e = s
            .check_read("f", &dir.join("inside/missing.urdf"))
            .unwrap_err();
        assert!(e.contains("does not exist"), "{e}");
        let e = s.check_read("f", &dir.join("missing.urdf")).unwrap_err();
        assert!(e.contains("outside what"), "{e}");
        assert!(Sandbox::new()
            .check_read("f", &dir.join("inside/a.urdf"))
            .unwrap_err()
            .contains("it may read no files"));
    }
}
