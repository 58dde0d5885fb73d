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
    /// Stop an evaluation that holds more than this many megabytes (default: 1024 with
    /// --sandbox, none without).
    #[arg(long, value_name = "MB")]
    pub memory_limit: Option<f64>,
}

impl SandboxArgs {
    /// The session to evaluate in, its samplers seeded by `seed`.
    pub fn session(&self, seed: u64) -> Result<Session> {
        let memory = match self.memory_limit {
            None => None,
            Some(mb) if mb.is_finite() && mb > 0.0 => Some((mb * (1u64 << 20) as f64) as u64),
            Some(mb) => {
                anyhow::bail!("--memory-limit must be a positive number of megabytes, got {mb}")
            }
        };
        let mut session = if self.sandbox {
            let mut sandbox = Sandbox::new();
            for dir in &self.allow_read {
                sandbox = sandbox
                    .allow_reading(dir)
                    .map_err(|e| anyhow::anyhow!("--allow-read: {e}"))?;
            }
            spatula::SessionTemplate::sandboxed(sandbox)
                .and_then(|t| t.session(seed))
                .map_err(|e| anyhow::anyhow!("{e}"))?
        } else {
            Session::with_seed(seed).map_err(|e| anyhow::anyhow!("{e}"))?
        };
        if memory.is_some() {
            session
                .set_memory_limit(memory)
                .map_err(|e| anyhow::anyhow!("--memory-limit: {e}"))?;
        }
        Ok(session)
    }
}
