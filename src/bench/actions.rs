//! What projection's checks cost, action by action, on the default kitchen: a drive's path
//! (in the open and around the counter), a pick's and a place's arm motions. The whole
//! pancake plan's projection is `cargo bench --bench plans`.

use anyhow::{anyhow, Result};

use super::report::{Report, Stat};
use crate::motion::{self, ArmMotion, MotionParams, PathParams, Route, Stroke};
use crate::predicates::{self, ReachParams};
use crate::world::{kitchen_world, Pose};

/// The rows of the section "projection's checks".
pub fn action_checks(report: &mut Report, runs: usize) -> Result<()> {
    report.section("projection's checks (default kitchen, spatula's PR2)");
    let w = kitchen_world();
    let pp = PathParams::default();
    for (label, goal) in [
        (
            "navigating: path 0.25 m in the open (straight)",
            Pose::from_xyz(0.30, 0.60, 0.0),
        ),
        (
            "navigating: path to the far side of the counter (around it)",
            Pose::from_xyz_yaw(2.2, 0.6, 0.0, std::f64::consts::PI),
        ),
    ] {
        let route = motion::base_path(&w, "pr2", &goal, &[], &pp)?;
        let t = Stat::measure(runs, || motion::base_path(&w, "pr2", &goal, &[], &pp))?;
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
    let mp = MotionParams::default();
    let grasp = |w: &crate::world::World| -> Result<(Pose, Pose)> {
        let (_, _, a) = predicates::robot(w, "pr2")?;
        let mut arm = a.arm("left").map_err(|e| anyhow!("{e}"))?.clone();
        arm.grasps = vec![crate::robot::GraspKind::Side];
        let g = predicates::grasps_of(w, "pr2", "cup-1", &arm, &ReachParams::default().grasp)?;
        Ok((g[0].1, g[0].2))
    };
    let (at, pre) = grasp(&w)?;
    let [x, y, z] = at.xyz();
    let up = at.with_xyz(x, y, z + 0.05);
    let stroke = |name: &str, from: &Pose, to: &Pose, holding: bool, touch: &[&str]| Stroke {
        name: name.into(),
        from: *from,
        to: *to,
        holding: holding.then(|| ("cup-1".to_string(), at)),
        may_touch: touch.iter().map(|s| s.to_string()).collect(),
    };
    let pick = [
        stroke("approach", &pre, &at, false, &["cup-1"]),
        stroke("lift", &at, &up, true, &["counter"]),
    ];
    let outcome = |m: ArmMotion| match m {
        ArmMotion::Done { checked, .. } => format!("free, {checked} samples"),
        ArmMotion::Failed { message, .. } => message,
    };
    let result = outcome(motion::arm_motion(&w, "pr2", "left", &pick, &mp)?);
    let t = Stat::measure(runs, || motion::arm_motion(&w, "pr2", "left", &pick, &mp))?;
    report.row(
        "picking-up: approach and lift of cup-1 (side grasp)",
        Some(t),
        result,
    );
    let place = [
        stroke("descent", &up, &at, true, &["counter"]),
        stroke("retreat", &at, &pre, false, &["cup-1"]),
    ];
    let result = outcome(motion::arm_motion(&w, "pr2", "left", &place, &mp)?);
    let t = Stat::measure(runs, || motion::arm_motion(&w, "pr2", "left", &place, &mp))?;
    report.row(
        "putting-down: descent and retreat at cup-1's place",
        Some(t),
        result,
    );
    Ok(())
}
