//! What projection's checks cost, action by action, on the default kitchen: a drive's path
//! (in the open and around the counter), a pick's, a place's and a pour's arm motions. The whole
//! pancake plan's projection is `cargo bench --bench plans`.

use anyhow::Result;

use super::report::{Report, Stat};
use crate::motion::{self, ArmMotion, MotionParams, PathParams, Route};
use crate::predicates::ReachParams;
use crate::robot::GraspKind;
use crate::world::{kitchen_world, Pose};

/// The rows of the section "projection's checks".
pub fn action_checks(report: &mut Report, runs: usize) -> Result<()> {
    report.section("projection's checks (default kitchen, spatula's PR2)");
    let w = kitchen_world();
    let pp = PathParams::default();
    for (label, goal) in [
        (
            "navigating: path 0.27 m in the open (straight)",
            Pose::from_xyz(0.45, 0.35, 0.0),
        ),
        (
            "navigating: path to the far side of the counter (around it)",
            Pose::from_xyz_yaw(2.2, 0.6, 0.0, std::f64::consts::PI),
        ),
    ] {
        // Searched each time: `base_path` would answer the repeats from its memory.
        let route = motion::search_base_path(&w, "pr2", &goal, &[], &pp)?;
        let t = Stat::measure(runs, || {
            motion::search_base_path(&w, "pr2", &goal, &[], &pp)
        })?;
        let result = match route {
            Route::Found(p) => format!(
                "{:.2} m, {} poses checked, {} corners",
                p.length,
                p.checked,
                p.waypoints.len()
            ),
            Route::Blocked { message, .. } => message,
        };
        report.row(label, Some(t), result);
    }
    // As the plans check them: with the torso, which a lift may need.
    let mp = MotionParams {
        reach: ReachParams {
            include_torso: true,
            ..ReachParams::default()
        },
        ..MotionParams::default()
    };
    let side = GraspKind::Side;
    let at = w.pose("cup-1")?;
    // The pancake plan's pour: the robot in front of the stove, the mix over the maker.
    let near = w.move_object("pr2", Pose::from_xyz(0.75, -0.30, 0.0))?;
    motion_row(
        report,
        runs,
        "picking-up: approach, lift and retreat of cup-1 (side grasp)",
        || motion::pick_motion(&w, "pr2", "left", "cup-1", side, &[], &mp),
    )?;
    motion_row(
        report,
        runs,
        "putting-down: descent and retreat at cup-1's place",
        || motion::place_motion(&w, "pr2", "left", "cup-1", &at, side, &mp),
    )?;
    motion_row(
        report,
        runs,
        "pouring: mondamin brought down over the pancake maker",
        || motion::pour_motion(&near, "pr2", "left", "mondamin", "pancake-maker", side, &mp),
    )?;
    Ok(())
}

/// One arm motion's row: its time and what it found (free, and how many samples, or why not).
fn motion_row<E>(
    report: &mut Report,
    runs: usize,
    name: &str,
    mut check: impl FnMut() -> Result<ArmMotion, E>,
) -> Result<()>
where
    E: std::error::Error + Send + Sync + 'static,
{
    let result = match check()? {
        ArmMotion::Done { checked, .. } => format!("free, {checked} samples"),
        ArmMotion::Failed { message, .. } => message,
    };
    let t = Stat::measure(runs, check)?;
    report.row(name, Some(t), result);
    Ok(())
}
