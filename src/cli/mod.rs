//! The command-line front ends. Each turns a [`spatula::Session`] into a tool.

pub mod bench;
pub mod check_urdf;
pub mod commands;
pub mod complete;
pub mod progress;
pub mod project;
pub mod render;
pub mod repl;
pub mod run;
pub mod test;

use std::path::PathBuf;

use anyhow::Result;
use spatula::{Sandbox, Session};

/// `--sandbox` and `--allow-read DIR`, of `spatula run` and `spatula repl`.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct SandboxArgs {
    /// Evaluate in a sandboxed session, for plan text you did not write: the whole
    /// vocabulary, no files written, none read but URDFs and meshes under --allow-read,
    /// no processes, environment variables, network or `require` of files.
    #[arg(long)]
    pub sandbox: bool,
    /// With --sandbox: a directory whose URDFs and meshes the session may read (repeat
    /// for more).
    #[arg(long, value_name = "DIR", requires = "sandbox")]
    pub allow_read: Vec<PathBuf>,
}

impl SandboxArgs {
    /// The session to evaluate in, its samplers seeded by `seed`.
    pub fn session(&self, seed: u64) -> Result<Session> {
        if !self.sandbox {
            return Session::with_seed(seed).map_err(|e| anyhow::anyhow!("{e}"));
        }
        let mut sandbox = Sandbox::new();
        for dir in &self.allow_read {
            sandbox = sandbox
                .allow_reading(dir)
                .map_err(|e| anyhow::anyhow!("--allow-read: {e}"))?;
        }
        spatula::SessionTemplate::sandboxed(sandbox)
            .and_then(|t| t.session(seed))
            .map_err(|e| anyhow::anyhow!("{e}"))
    }
}
