//! `spatula run FILE`.

use std::path::Path;
use std::process::ExitCode;

use anyhow::{Context, Result};

/// How to run a file.
pub struct Options<'a> {
    /// Plans write a picture of the robot's view after each step into this folder.
    pub render: Option<&'a Path>,
    /// The run stops after this many seconds (0: no limit) with a `timeout:` error.
    pub time_limit: f64,
    /// Print every designator search's decisions.
    pub trace: bool,
    /// Show a progress bar while designators search.
    pub progress: bool,
    /// Replay this world of a projection: its variation and its samplers' seed.
    pub world_seed: Option<u64>,
    /// Evaluate in a sandboxed session.
    pub sandbox: super::SandboxArgs,
}

/// Evaluates `file`; on error prints the located report and exits with status 1.
pub fn main(file: &Path, seed: u64, options: Options) -> Result<ExitCode> {
    let Options {
        render,
        time_limit,
        trace,
        progress,
        world_seed,
        sandbox,
    } = options;
    if world_seed.is_some() && seed != 0 {
        anyhow::bail!(
            "--world-seed K replays world K of a projection, whose samplers K seeds too: leave out --seed"
        );
    }
    let seed = world_seed.unwrap_or(seed);
    anyhow::ensure!(
        time_limit.is_finite() && time_limit >= 0.0,
        "--time-limit must be a number of seconds >= 0 (0: none), got {time_limit}"
    );
    anyhow::ensure!(
        !(sandbox.sandbox && render.is_some()),
        "--render writes pictures and a sandboxed run writes no files: leave out one of them"
    );
    let mut session = sandbox.session(seed)?;
    session.print_notices(true);
    session.set_world_seed(world_seed);
    if time_limit > 0.0 {
        session.set_time_limit(Some(std::time::Duration::from_secs_f64(time_limit)));
    }
    let interrupter = session.interrupter();
    let _ = ctrlc::set_handler(move || interrupter.interrupt());
    if let Some(dir) = render {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("cannot make the picture folder {}", dir.display()))?;
        let dir = dir
            .to_str()
            .context("the picture folder's name must be UTF-8")?;
        session
            .eval(&format!("(set-render-dir! {dir:?})"))
            .map_err(|e| anyhow::anyhow!("{e}"))?;
    }
    if trace {
        session
            .eval("(set-designator-parameter! 'trace #t)")
            .map_err(|e| anyhow::anyhow!("{e}"))?;
    }
    let _bar = progress.then(|| super::progress::SearchBar::start(&mut session));
    // `-` is standard input.
    let result = if file == Path::new("-") {
        let mut text = String::new();
        std::io::Read::read_to_string(&mut std::io::stdin(), &mut text)
            .context("cannot read standard input")?;
        session.eval(&text)
    } else {
        session.eval_file(file)
    };
    match result {
        Ok(_) => Ok(ExitCode::SUCCESS),
        Err(e) => {
            eprintln!("{}", e.printed());
            Ok(ExitCode::from(1))
        }
    }
}
