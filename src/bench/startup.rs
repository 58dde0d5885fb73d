//! How long spatula takes to start: a cold process running a one-form plan (from process
//! start to its exit, an upper bound of the time to the first evaluated form), a session
//! compiled from scratch, and a session made from a template (what `spatula project` and
//! embedding programs make per world); each also sandboxed (`Session::sandboxed`), and a
//! designator query in an ordinary and a sandboxed session.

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
        let cold = Stat::measure(runs, || process(exe, &plan, &[]));
        let sandboxed = Stat::measure(runs, || process(exe, &plan, &["--sandbox"]));
        let _ = std::fs::remove_file(&plan);
        report.target(
            "cold process: `spatula run` of (displayln 1)",
            cold?,
            "",
            0.150,
        );
        report.row(
            "cold process: `spatula run --sandbox` of (displayln 1)",
            Some(sandboxed?),
            "",
        );
    }
    // Compiling the vocabulary is what every process pays once; few runs suffice.
    let scratch = Stat::measure(runs.min(5), || {
        crate::Session::new().map_err(|e| anyhow::anyhow!("{e}"))
    })?;
    report.row("a session from scratch (Session::new)", Some(scratch), "");
    let sandboxed = Stat::measure(runs.min(5), || {
        crate::Session::sandboxed().map_err(|e| anyhow::anyhow!("{e}"))
    })?;
    report.row(
        "a sandboxed session from scratch (Session::sandboxed)",
        Some(sandboxed),
        "",
    );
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
    let sandbox = crate::SessionTemplate::sandboxed(crate::Sandbox::new())
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    let from_sandbox = Stat::measure(runs, || {
        seed += 1;
        sandbox.session(seed).map_err(|e| anyhow::anyhow!("{e}"))
    })?;
    report.row(
        "a sandboxed session from a template (SessionTemplate::sandboxed)",
        Some(from_sandbox),
        "",
    );
    // The same query in each: the designator is made afresh, so each run searches.
    for (name, mut session) in [
        ("a designator query, ordinary session", template.session(1)),
        ("a designator query, sandboxed session", sandbox.session(1)),
    ] {
        let session = session.as_mut().map_err(|e| anyhow::anyhow!("{e}"))?;
        session
            .eval("(define w (kitchen-world))")
            .map_err(|e| anyhow::anyhow!("{e}"))?;
        let query = Stat::measure(runs, || {
            session
                .eval("(reference (a location ((on counter) (for cup-1))))")
                .map_err(|e| anyhow::anyhow!("{e}"))
        })?;
        report.row(name, Some(query), "(on counter) (for cup-1)");
    }
    Ok(())
}

/// One cold process running `plan` (with `flags`); an error unless it printed 1 and
/// succeeded.
fn process(exe: &Path, plan: &Path, flags: &[&str]) -> Result<()> {
    let out = Command::new(exe)
        .arg("run")
        .args(flags)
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
