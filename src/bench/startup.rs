//! How long spatula takes to start: a cold process running a one-form plan (from process
//! start to its exit, an upper bound of the time to the first evaluated form), a session
//! compiled from scratch, and a session made from a template (what `spatula project` and
//! embedding programs make per world).

use std::path::Path;
use std::process::Command;

use anyhow::{bail, Context, Result};

use super::report::{Report, Stat};

/// The start-up rows. `spatula`: the executable to start (the CLI passes its own); without
/// one the cold-process row is left out.
pub fn section(report: &mut Report, spatula: Option<&Path>, runs: usize) -> Result<()> {
    report.section("start-up");
    if let Some(exe) = spatula {
        let plan = std::env::temp_dir().join(format!("spatula-startup-{}.scm", std::process::id()));
        std::fs::write(&plan, "(displayln 1)\n")
            .with_context(|| format!("cannot write {}", plan.display()))?;
        let cold = Stat::measure(runs, || process(exe, &plan));
        let _ = std::fs::remove_file(&plan);
        report.target(
            "cold process: `spatula run` of (displayln 1)",
            cold?,
            "",
            0.150,
        );
    }
    // Compiling the vocabulary is what every process pays once; few runs suffice.
    let scratch = Stat::measure(runs.min(5), || {
        crate::Session::new().map_err(|e| anyhow::anyhow!("{e}"))
    })?;
    report.row("a session from scratch (Session::new)", Some(scratch), "");
    let template = crate::SessionTemplate::new().map_err(|e| anyhow::anyhow!("{e}"))?;
    let mut seed = 0;
    let from_template = Stat::measure(runs, || {
        seed += 1;
        template.session(seed).map_err(|e| anyhow::anyhow!("{e}"))
    })?;
    report.target(
        "a session from a template (SessionTemplate::session)",
        from_template,
        "",
        0.020,
    );
    Ok(())
}

/// One cold process running `plan`; an error unless it printed 1 and succeeded.
fn process(exe: &Path, plan: &Path) -> Result<()> {
    let out = Command::new(exe)
        .arg("run")
        .arg(plan)
        .output()
        .with_context(|| format!("cannot start {}", exe.display()))?;
    if !out.status.success() || String::from_utf8_lossy(&out.stdout).trim() != "1" {
        bail!(
            "{} run {} failed: {}{}",
            exe.display(),
            plan.display(),
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
    }
    Ok(())
}
