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
    /// `--memory-limit`, bytes; an error for a value no limit can be.
    pub fn memory(&self) -> Result<Option<u64>> {
        match self.memory_limit {
            None => Ok(None),
            Some(mb) if mb.is_finite() && mb > 0.0 => {
                let bytes = (mb * (1u64 << 20) as f64) as u64;
                spatula::memory::check_limit(bytes)
                    .map_err(|e| anyhow::anyhow!("--memory-limit {mb}: {e}"))?;
                Ok(Some(bytes))
            }
            Some(mb) => {
                anyhow::bail!("--memory-limit must be a positive number of megabytes, got {mb}")
            }
        }
    }

    /// The sandbox asked for (`--sandbox`), reading under `--allow-read`, with
    /// `--memory-limit` in place of its default.
    pub fn sandbox(&self) -> Result<Option<Sandbox>> {
        if !self.sandbox {
            return Ok(None);
        }
        let mut sandbox = Sandbox::new();
        for dir in &self.allow_read {
            sandbox = sandbox
                .allow_reading(dir)
                .map_err(|e| anyhow::anyhow!("--allow-read: {e}"))?;
        }
        if let Some(bytes) = self.memory()? {
            sandbox = sandbox
                .with_memory_limit(Some(bytes))
                .map_err(|e| anyhow::anyhow!("--memory-limit: {e}"))?;
        }
        Ok(Some(sandbox))
    }

    /// A template for sessions as asked: sandboxed or not.
    pub fn template(&self) -> Result<spatula::SessionTemplate> {
        match self.sandbox()? {
            Some(s) => spatula::SessionTemplate::sandboxed(s),
            None => spatula::SessionTemplate::new(),
        }
        .map_err(|e| anyhow::anyhow!("{e}"))
    }

    /// Applies `--memory-limit` to a session (a sandboxed one has it already).
    pub fn limit(&self, session: &mut Session) -> Result<()> {
        if let Some(bytes) = self.memory()? {
            session
                .set_memory_limit(Some(bytes))
                .map_err(|e| anyhow::anyhow!("--memory-limit: {e}"))?;
        }
        Ok(())
    }

    /// The session to evaluate in, its samplers seeded by `seed`.
    pub fn session(&self, seed: u64) -> Result<Session> {
        let mut session = if self.sandbox {
            self.template()?
                .session(seed)
                .map_err(|e| anyhow::anyhow!("{e}"))?
        } else {
            Session::with_seed(seed).map_err(|e| anyhow::anyhow!("{e}"))?
        };
        self.limit(&mut session)?;
        Ok(session)
    }
}
