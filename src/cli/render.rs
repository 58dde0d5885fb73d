//! `spatula render SCENE.scm --out DIR`: pictures of what a Scheme file builds and asks.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result};
use spatula::render::Backend;
use spatula::Session;

/// Evaluates `file` while keeping every location designator's costmap, then writes into
/// `out`: the scene (the file's last value when it is a world, else `(current-world)`)
/// from the robot's camera and from above, its ID image, and one picture per costmap.
/// Prints each file with what it shows. A file that fails still gets the pictures of what
/// it reached, and the exit status is 1.
pub fn main(file: &Path, out: &Path, seed: u64) -> Result<ExitCode> {
    std::fs::create_dir_all(out)
        .with_context(|| format!("cannot make the picture folder {}", out.display()))?;
    let mut session = Session::with_seed(seed).map_err(|e| anyhow::anyhow!("{e}"))?;
    session.print_notices(true);
    let interrupter = session.interrupter();
    let _ = ctrlc::set_handler(move || interrupter.interrupt());
    session.record_costmaps(true);
    let (world, status) = match session.eval_file(file) {
        Ok(values) => {
            let last = values.iter().rev().find(|v| !v.is_void());
            let world = last.and_then(|v| v.as_world());
            (
                world.unwrap_or_else(|| session.current_world()),
                ExitCode::SUCCESS,
            )
        }
        Err(e) => {
            eprintln!("{}", e.printed());
            (session.current_world(), ExitCode::from(1))
        }
    };
    let backend = Backend::from_env();
    let views = spatula::pictures::write_views(&world, out, "scene", backend)
        .map_err(|e| anyhow::anyhow!("rendering the scene: {e}"))?;
    let what = |p: &PathBuf| match p.file_name().and_then(|n| n.to_str()) {
        Some(n) if n.ends_with("-robot.png") => "the scene from the robot's camera",
        Some(n) if n.ends_with("-above.png") => "the scene from above",
        _ => "the ID image (one colour per object)",
    };
    for p in &views {
        println!("{}  {}", p.display(), what(p));
    }
    for (k, r) in session.recorded_costmaps().iter().enumerate() {
        let p = out.join(format!("costmap-{}.png", k + 1));
        spatula::pictures::write_costmap(&r.world, &r.map, &p)
            .map_err(|e| anyhow::anyhow!("{}: {e}", r.description))?;
        let solved = match r.solutions.first() {
            Some(s) => {
                let [x, y, z] = s.xyz();
                format!(", first solution ({x:.3} {y:.3} {z:.3})")
            }
            None => String::new(),
        };
        println!("{}  the costmap of {}{solved}", p.display(), r.description);
    }
    Ok(status)
}
