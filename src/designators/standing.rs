//! Where a robot should stand: `(to reach)`, `(to see)`, `(to open)` and `(to close)`
//! locations compiled into costmap constraints around what the robot is there for, and
//! the checks a base pose must pass (the robot clear, the object in reach or seen, the
//! container's opening motion made, the drive there).

use super::description::Designator;
use super::parts::{need_camera, Parts};
use super::plan::LocationPlan;
use super::validators::Validator;
use super::DesignatorError;

use crate::containers::{self, Container};
use crate::costmap::{Anchor, Constraint, Frame, Relation};
use crate::predicates;
use crate::world::World;

/// How far from the object a robot stands to reach it at least, metres (its base must not
/// crowd it).
const REACH_STANDOFF: f64 = 0.25;
/// Where a robot may stand to see an object: between these distances of it, metres.
const SEE_RANGE: (f64, f64) = (0.5, 2.5);
/// σ of the Gaussian around the robot that prefers places near it (the shorter drive), m.
const DRIVE_SIGMA: f64 = 1.0;
/// The fraction of an arm's reach a standing place keeps within.
const STANDING_REACH: f64 = 0.9;
/// How far in front of a container's opening the robot's base prefers to stand to take
/// what is inside, metres from the face (a PR2's half-width and a margin), and how widely.
const OPENING_STANDOFF: (f64, f64) = (0.5, 0.2);

/// `(to PURPOSE)`: where the robot should stand, around what it is there for, facing it,
/// its base clear, and able to drive there.
pub(super) fn standing(
    d: &Designator,
    w: &World,
    parts: &Parts,
    purpose: &str,
) -> Result<LocationPlan, DesignatorError> {
    let r = parts.robot(&format!("(to {purpose})"))?;
    let (_, _, art) = predicates::robot(w, &r)?;
    if art.description().base == crate::robot::Base::Fixed {
        return Err(DesignatorError::Unresolvable(format!(
            "(to {purpose}) is where `{r}` should stand, and `{r}` has a fixed base: it works from where it is; ask (a location ((on ...) (for ...) (in-reach ...))) for where to put things instead"
        )));
    }
    if parts.get("object").is_some() && parts.get("obj").is_some() {
        return Err(DesignatorError::Malformed(
            "`obj` is the old name of `object`: give one of them".to_string(),
        ));
    }
    let obj = parts
        .get("object")
        .or_else(|| parts.get("obj"))
        .ok_or_else(|| {
            DesignatorError::Malformed(format!(
                "(to {purpose}) needs the object: add (object name)"
            ))
        })?;
    for key in ["on", "in", "name", "for"] {
        if d.get(key).is_some() {
            return Err(DesignatorError::Malformed(format!(
                "(to {purpose}) is where the robot stands; `{key}` is for placing objects"
            )));
        }
    }
    let how = how_far(d, purpose)?;
    let arm = d.get("arm").and_then(|v| v.symbol().map(str::to_string));
    if let Some(arm) = &arm {
        if purpose == "see" {
            return Err(DesignatorError::Malformed(format!(
                "(arm {arm}) says which arm must reach or open: it goes with (to reach), (to open) or (to close), not (to see)"
            )));
        }
        art.arm(arm)
            .map_err(|e| DesignatorError::Unresolvable(format!("(arm {arm}): {}", e.about(&r))))?;
    }
    // What the robot must be near: the object, or the handle it opens a container by.
    let (target, opening) = match purpose {
        "open" | "close" => {
            let c = containers::container(w, &obj)?;
            let goal = opening_goal(w, &c, purpose, how)?;
            (
                c.handle.clone().or(c.opener.clone()).unwrap_or(obj.clone()),
                Some((c, goal)),
            )
        }
        _ => (obj.clone(), None),
    };
    let (near, far) = match purpose {
        "see" => (SEE_RANGE.1, SEE_RANGE.0),
        _ => (standing_reach(w, &r)?, REACH_STANDOFF),
    };
    let around = |relation, distance| Constraint::Spatial {
        relation,
        reference: target.clone(),
        frame: Frame::World,
        distance,
    };
    let mut constraints = vec![
        Constraint::Placing(r.clone()),
        around(Relation::Near, near),
        around(Relation::FarFrom, far),
        Constraint::Facing(Anchor::Object(target.clone())),
        // Prefer places near where the robot is: the shorter drive.
        Constraint::Gaussian {
            center: Anchor::Object(r.clone()),
            sigma: (DRIVE_SIGMA, DRIVE_SIGMA),
        },
    ];
    let mut validators = vec![Validator::CollisionFree];
    let mut camera = false;
    match (purpose, opening) {
        ("see", _) => {
            camera = need_camera(w, &r)?;
            validators.push(Validator::Seen(obj));
        }
        (_, Some((c, goal))) => {
            // A drawer is pulled straight out: the robot stands in front of it.
            if c.opener.as_deref() == Some(c.name.as_str()) {
                if let Some(front) = containers::front(w, &c) {
                    constraints.push(in_front_of_opening(&c, front));
                }
            }
            validators.push(Validator::Opens {
                container: c.name,
                target: goal,
                arm,
            });
        }
        _ => reaching(w, &r, art, obj, arm, &mut constraints, &mut validators)?,
    }
    // Last, the dearest: the drive there from where the robot stands now.
    validators.push(Validator::Drivable(w.pose(&r)?));
    Ok(LocationPlan {
        constraints,
        placed: Some(r),
        robot: parts.robot.clone(),
        camera,
        validators,
    })
}

/// `(angle a)` or `(distance d)`: how far a `(to open)` opens its container; refused with
/// the other purposes and together.
fn how_far(d: &Designator, purpose: &str) -> Result<Option<f64>, DesignatorError> {
    let angle = d.get("angle").and_then(|v| v.number());
    let distance = d.get("distance").and_then(|v| v.number());
    match (angle, distance) {
        (Some(_), Some(_)) => Err(DesignatorError::Malformed(
            "(to open) takes (angle ...) for a door or (distance ...) for a drawer, not both"
                .to_string(),
        )),
        (None, None) => Ok(None),
        (Some(x), None) | (None, Some(x)) if purpose == "open" => Ok(Some(x)),
        _ => {
            let key = if angle.is_some() { "angle" } else { "distance" };
            Err(DesignatorError::Malformed(format!(
                "({key} ...) says how far (to open) opens a container; (to {purpose}) does not take it"
            )))
        }
    }
}

/// The joint value `(to open)` (by `how` from closed, else all the way) or `(to close)`
/// moves the container to; [`DesignatorError::NoSolution`] when it is there already.
fn opening_goal(
    w: &World,
    c: &Container,
    purpose: &str,
    how: Option<f64>,
) -> Result<f64, DesignatorError> {
    let (joint, (closed, _)) = c.opening()?;
    let goal = match purpose {
        "close" => closed,
        _ => c.target(how)?,
    };
    let now = w
        .object(&c.object)?
        .articulation()
        .expect("a container's model is articulated")
        .joint_value(joint)
        .map_err(|e| DesignatorError::Unresolvable(e.to_string()))?;
    if (now - goal).abs() < 1e-6 {
        let state = if purpose == "close" { "closed" } else { "open" };
        return Err(DesignatorError::NoSolution(format!(
            "{} is {state} already (`{joint}` at {now:.3}): there is nothing to stand there for",
            c.name
        )));
    }
    Ok(goal)
}

/// The checks of `(to reach)`: the arm asked, or any free arm, reaches the object; inside
/// a container, a free arm takes it with its motions free, from in front of the opening.
fn reaching(
    w: &World,
    r: &str,
    art: &crate::world::Articulation,
    obj: String,
    arm: Option<String>,
    constraints: &mut Vec<Constraint>,
    validators: &mut Vec<Validator>,
) -> Result<(), DesignatorError> {
    if let Some(arm) = arm {
        validators.push(Validator::ReachableBy(obj, arm));
        return Ok(());
    }
    // Only a free hand takes what the robot does not hold already.
    if w.holder(&obj) != Some(r)
        && !art.arms().is_empty()
        && predicates::free_arms(w, r, art).is_empty()
    {
        let busy: Vec<String> = art
            .arms()
            .iter()
            .filter_map(|a| {
                w.held_in(r, &a.name)
                    .map(|o| format!("{} holds {o}", a.name))
            })
            .collect();
        return Err(DesignatorError::NoSolution(format!(
            "every arm of `{r}` is holding something ({}), so no free arm can reach {obj}; to stand where a holding arm reaches it (to put something on it), add (arm name)",
            busy.join(", ")
        )));
    }
    validators.push(Validator::Reachable(obj.clone()));
    // Inside a drawer or a fridge, reaching is not enough: the hand must get in and out
    // past the walls and the door, so the robot stands in front of the opening.
    if let Some(c) = container_holding(w, &obj) {
        validators.push(Validator::Pickable(obj));
        if let Some(front) = containers::front(w, &c) {
            constraints.push(in_front_of_opening(&c, front));
        }
    }
    Ok(())
}

/// The container `o` is inside, when it is inside one.
fn container_holding(w: &World, o: &str) -> Option<Container> {
    w.objects()
        .filter(|x| x.articulation().is_some())
        .filter_map(|x| containers::containers(w, x.name()).ok())
        .flatten()
        .find(|c| containers::is_inside(w, o, c).unwrap_or(false))
}

/// A Gaussian around the point [`OPENING_STANDOFF`] out from the middle of the opening.
fn in_front_of_opening(c: &Container, front: [f64; 2]) -> Constraint {
    let corners = c.inside.corners();
    let mid: [f64; 2] =
        std::array::from_fn(|k| corners.iter().map(|p| p[k]).sum::<f64>() / corners.len() as f64);
    // How far the inside reaches along the front direction from its middle.
    let depth = corners
        .iter()
        .map(|p| (p[0] - mid[0]) * front[0] + (p[1] - mid[1]) * front[1])
        .fold(0.0, f64::max);
    let d = depth + OPENING_STANDOFF.0;
    Constraint::Gaussian {
        center: Anchor::Point(mid[0] + front[0] * d, mid[1] + front[1] * d),
        sigma: (OPENING_STANDOFF.1, OPENING_STANDOFF.1),
    }
}

/// How far from an object's outline the robot's base may stand to grasp it: the farthest
/// shoulder's offset from the base plus 0.9 of that arm's reach.
fn standing_reach(w: &World, robot: &str) -> Result<f64, DesignatorError> {
    let (_, _, a) = predicates::robot(w, robot)?;
    let model = a.model();
    let mut best: f64 = 0.0;
    for arm in a.arms() {
        let chain = arm.chain(model);
        if let Some((k, reach)) = chain.shoulder_reach(model) {
            let j = &model.joints()[k];
            let [x, y, _] = a.link_poses()[j.parent].compose(&j.origin).xyz();
            best = best.max(x.hypot(y) + STANDING_REACH * reach);
        }
    }
    if best <= 0.0 {
        return Err(DesignatorError::Unresolvable(format!(
            "`{robot}` has no arm to reach with"
        )));
    }
    Ok(best)
}

#[cfg(test)]
mod test {
    use super::super::description::{Kind, Value};
    use super::super::location::plan;
    use super::*;
    use crate::world::kitchen_world;

    fn location(props: &[(&str, Value)]) -> Designator {
        Designator::new(
            Kind::Location,
            props
                .iter()
                .map(|(k, v)| (k.to_string(), vec![v.clone()]))
                .collect(),
        )
        .unwrap()
    }

    fn sym(s: &str) -> Value {
        Value::Symbol(s.to_string())
    }

    #[test]
    fn how_far_goes_with_to_open_only_and_alone() {
        let w = kitchen_world();
        let msg =
            |props: &[(&str, Value)]| plan(&location(props), &w, &[]).unwrap_err().to_string();
        let e = msg(&[
            ("to", sym("see")),
            ("object", sym("cup-1")),
            ("angle", Value::Number(1.0)),
        ]);
        assert!(e.contains("(to see) does not take it"), "{e}");
        let e = msg(&[
            ("to", sym("open")),
            ("object", sym("cup-1")),
            ("angle", Value::Number(1.0)),
            ("distance", Value::Number(0.2)),
        ]);
        assert!(e.contains("not both"), "{e}");
        let e = msg(&[("to", sym("open")), ("object", sym("cup-1"))]);
        assert!(e.contains("not a container link"), "{e}");
        let e = msg(&[
            ("to", sym("see")),
            ("object", sym("cup-1")),
            ("arm", sym("left")),
        ]);
        assert!(e.contains("not (to see)"), "{e}");
    }

    #[test]
    fn a_purpose_outside_the_four_is_refused_naming_them() {
        let e = Designator::new(Kind::Location, vec![("to".into(), vec![sym("fly")])])
            .unwrap_err()
            .to_string();
        assert!(e.contains("reach, see, open or close"), "{e}");
    }
}
