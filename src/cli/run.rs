//! `spatula run FILE`.

use std::path::Path;
use std::process::ExitCode;

use anyhow::Result;
use spatula::Session;

/// Evaluates `file`; on error prints the located report and exits with status 1.
pub fn main(file: &Path, seed: u64) -> Result<ExitCode> {
    let mut session = Session::with_seed(seed).map_err(|e| anyhow::anyhow!("{e}"))?;
    let interrupter = session.interrupter();
    let _ = ctrlc::set_handler(move || interrupter.interrupt());
    match session.eval_file(file) {
        Ok(_) => Ok(ExitCode::SUCCESS),
        Err(e) => {
            eprintln!("{e}");
            if e.report.contains('\n') {
                eprintln!("{}", e.report.trim_end());
            }
            Ok(ExitCode::from(1))
        }
    }
}
