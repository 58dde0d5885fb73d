//! Why a predicate said what it said, in sentences: the numbers behind `stable?`,
//! `visible?` and `reachable?` set against the thresholds that decided them. Scheme's
//! `(explain expr)` prints these.

use super::{reach_attempts, stability_report, visibility_report, PredicateError};
use super::{ReachParams, VisibilityParams};
use crate::physics::{Judge, StabilityParams};
use crate::render::Camera;
use crate::world::World;

fn mm(metres: f64) -> String {
    format!("{:.1} mm", metres * 1000.0)
}

fn deg(radians: f64) -> String {
    format!("{:.1}°", radians.to_degrees())
}

/// Why `stable?` says what it says of `object`: each simulated object's largest (or final)
/// motion against the thresholds, and when the first threshold was crossed.
pub fn explain_stable(
    w: &World,
    object: &str,
    params: &StabilityParams,
) -> Result<String, PredicateError> {
    let r = stability_report(w, object, params)?;
    let names = w.names();
    let i = w.resolve(object)?.object();
    let rule = match params.judge {
        Judge::Largest => "largest motion at any time",
        Judge::Final => "pose at the end against the start",
    };
    if let (Some(o), 0) = (r.overlaps.iter().find(|o| o.object == i), r.steps) {
        return Ok(format!(
            "{object} is not stable: it starts {} inside {} (more than the {} max-overlap), so it cannot be put there. Not simulated (set-physics-parameter! 'max-overlap #f to simulate it).\n",
            mm(o.depth),
            names[o.other],
            mm(params.max_overlap)
        ));
    }
    let mut out = match r.motion(i) {
        None => format!(
            "{object} is stable: it is static (fixed in the world), so nothing is simulated.\n"
        ),
        Some(m) if m.moved => format!(
            "{object} is not stable: it moved {} and turned {} (limits {} and {}), crossing a limit {:.3} s into the simulation.\n",
            mm(m.translation),
            deg(m.rotation),
            mm(params.max_translation),
            deg(params.max_rotation),
            m.moved_at.unwrap_or(r.time)
        ),
        Some(m) => format!(
            "{object} is stable: it moved {} and turned {}, within the limits {} and {}.\n",
            mm(m.translation),
            deg(m.rotation),
            mm(params.max_translation),
            deg(params.max_rotation)
        ),
    };
    if let Some(rest) = r.rest {
        out.push_str(&format!(
            "Not simulated: it stands upright on {}, its centre of mass well inside its base, nothing else within {}, so it falls {} straight down and stays (set-physics-parameter! 'shortcut #f to simulate).\n",
            names[rest.support],
            mm(crate::physics::rest::CLEARANCE as f64),
            mm(rest.drop)
        ));
        return Ok(out);
    }
    out.push_str(&format!(
        "Simulated {:.3} s of {} s in {} steps of {:.4} s (judged by the {rule}); {} object(s) moved with it, {} held fixed around it.\n",
        r.time,
        params.duration,
        r.steps,
        params.dt,
        r.motions.len(),
        r.fixed
    ));
    for m in r.motions.iter().filter(|m| m.object != i) {
        out.push_str(&format!(
            "  {}: moved {}, turned {}{}\n",
            names[m.object],
            mm(m.translation),
            deg(m.rotation),
            if m.moved { " (past a limit)" } else { "" }
        ));
    }
    Ok(out)
}

/// Why `visible?` says what it says: the seen and expected pixels, their ratio against the
/// threshold, and what covers the object.
pub fn explain_visible(
    w: &World,
    camera: &Camera,
    object: &str,
    params: &VisibilityParams,
) -> Result<String, PredicateError> {
    let r = visibility_report(w, camera, object, params)?;
    let verdict = if r.visible {
        "is visible"
    } else {
        "is not visible"
    };
    let mut out = format!(
        "{object} {verdict}: {} of the {:.0} pixels it would fill here are seen, ratio {:.2} (threshold {:.2}).\n",
        r.visible_pixels, r.expected_here, r.ratio, params.threshold
    );
    if r.mask_pixels == 0 {
        out.push_str("It is outside the camera's view (no pixel of it alone is in the image).\n");
    } else {
        out.push_str(&format!(
            "Alone it covers {} pixels in this image; {:.0} % of them are covered by other things.\n",
            r.mask_pixels,
            r.occluded_fraction * 100.0
        ));
    }
    if r.occluders.is_empty() {
        out.push_str("Nothing stands in front of it.\n");
    } else {
        let list: Vec<String> = r
            .occluders
            .iter()
            .map(|(n, px)| format!("{n} ({px} px)"))
            .collect();
        out.push_str(&format!("In front of it: {}.\n", list.join(", ")));
    }
    Ok(out)
}

/// Why `reachable?` says what it says: for every arm and grasp, whether IK reached it and
/// the remaining position and orientation errors against the tolerances (one arm's, when
/// `arm` names it).
pub fn explain_reachable(
    w: &World,
    robot: &str,
    object: &str,
    arm: Option<&str>,
    params: &ReachParams,
) -> Result<String, PredicateError> {
    let attempts = reach_attempts(w, robot, object, arm, params, false)?;
    let reached: Vec<&_> = attempts.iter().filter(|a| a.result.success).collect();
    let mut out = if reached.is_empty() {
        let orientation = if params.ik.orientation_tolerance.is_finite() {
            deg(params.ik.orientation_tolerance)
        } else {
            "any orientation".to_string()
        };
        format!("{object} is out of reach of {robot}: no arm and grasp gets within the tolerances ({} and {orientation}).\n",
            mm(params.ik.position_tolerance))
    } else {
        let ways: Vec<String> = reached
            .iter()
            .map(|a| {
                format!(
                    "{} arm, {} grasp",
                    a.arm,
                    a.grasp.map_or("pose", |g| g.name())
                )
            })
            .collect();
        format!("{object} is reachable by {robot}: {}.\n", ways.join("; "))
    };
    for a in &attempts {
        out.push_str(&format!(
            "  {} arm, {} grasp: {} (position error {}, orientation error {})\n",
            a.arm,
            a.grasp.map_or("pose", |g| g.name()),
            if a.result.success {
                "reached"
            } else {
                "missed"
            },
            mm(a.result.position_error),
            deg(a.result.orientation_error)
        ));
    }
    Ok(out)
}
