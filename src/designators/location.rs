//! A location designator compiled against a world: the costmap constraints that generate
//! its candidates and the validators (the paper's predicates) that check each candidate in
//! a copy of the world with the object moved there.

use super::description::{Designator, Kind};
use super::parts::{need_camera, Parts};
use super::plan::LocationPlan;
use super::validators::Validator;
use super::DesignatorError;
use std::sync::Arc;

use crate::costmap::{Constraint, Costmap, CostmapOptions, Frame, Relation, YawMode, ANY_ARM};
use crate::predicates;
use crate::world::World;

/// The object designators nested in `d`'s properties, in order: these are resolved first
/// and their names passed to [`plan`].
pub fn nested(d: &Designator) -> Vec<&Designator> {
    d.properties()
        .iter()
        .filter_map(|p| p.value.designator())
        .filter(|n| n.kind() == Kind::Object)
        .map(|n| n.as_ref())
        .collect()
}

/// Clearance around a placed object's footprint, metres.
const PLACING_PADDING: f64 = 0.01;
/// The reach ring of a placed object that must stay reachable, as fractions of the arm's
/// reach: inner, and outer of the horizontal reach at the grasp height.
const REACH_RING: (f64, f64) = (0.3, 0.95);
/// A location designator made ready to search a world.
#[derive(Clone, Debug)]
pub enum Prepared {
    /// Its plan, and the costmap its candidates are drawn from.
    Ready {
        /// What it compiled into.
        plan: LocationPlan,
        /// The costmap of its constraints in that world.
        map: Arc<Costmap>,
    },
    /// No place in that world can satisfy its constraints, and this says why: the
    /// designator has no solution there, a failure a plan may recover from.
    NoPlace(String),
}

/// Compiles `d` in `w` ([`plan`]) and builds the costmap of its constraints. A costmap
/// that leaves no place ([`crate::costmap::CostmapError::is_no_place`]) is
/// [`Prepared::NoPlace`]; anything else wrong is an error in the designator.
pub fn prepare(d: &Designator, w: &World, names: &[String]) -> Result<Prepared, DesignatorError> {
    let plan = match plan(d, w, names) {
        Err(DesignatorError::NoSolution(why)) => return Ok(Prepared::NoPlace(why)),
        other => other?,
    };
    match Costmap::build(w, &plan.constraints, &CostmapOptions::default()) {
        Ok(map) => Ok(Prepared::Ready {
            plan,
            map: Arc::new(map),
        }),
        Err(e) if e.is_no_place() => Ok(Prepared::NoPlace(e.to_string())),
        Err(e) => Err(e.into()),
    }
}

/// Compiles a location designator in `w`; `names` are its nested object designators'
/// references, in the order of [`nested`].
pub fn plan(d: &Designator, w: &World, names: &[String]) -> Result<LocationPlan, DesignatorError> {
    if d.kind() != Kind::Location {
        return Err(DesignatorError::Malformed(format!(
            "{} is not a location designator",
            d.description()
        )));
    }
    let parts = Parts::read(d, w, names)?;
    let mut plan = match d.get("to").and_then(|v| v.symbol()) {
        Some(purpose) => super::standing::standing(d, w, &parts, purpose)?,
        None => placing(d, w, &parts)?,
    };
    for (key, relation) in [
        ("left-of", Relation::LeftOf),
        ("right-of", Relation::RightOf),
        ("behind", Relation::Behind),
        ("in-front-of", Relation::InFrontOf),
        ("near", Relation::Near),
        ("far-from", Relation::FarFrom),
    ] {
        for x in parts.every(key) {
            plan.constraints.push(Constraint::Spatial {
                relation,
                reference: x,
                frame: Frame::Robot(parts.robot.clone()),
                distance: relation.default_distance(),
            });
        }
    }
    Ok(plan)
}

/// `(on support) (for o) ...`: where to put an object, and what must hold once it is there.
fn placing(d: &Designator, w: &World, parts: &Parts) -> Result<LocationPlan, DesignatorError> {
    if parts.get("object").is_some() || parts.get("obj").is_some() {
        return Err(DesignatorError::Malformed(
            "`object` goes with (to reach) or (to see); to place an object, say (for name)"
                .to_string(),
        ));
    }
    if let Some(arm) = d.get("arm") {
        return Err(DesignatorError::Malformed(format!(
            "(arm {arm}) goes with (to reach); where a held object is put, (in-reach name) asks the arm holding it"
        )));
    }
    let placed = parts.get("for");
    let mut constraints = Vec::new();
    let mut walls = Vec::new();
    if let Some(o) = &placed {
        constraints.push(Constraint::Placing(o.clone()));
        constraints.push(Constraint::Orientation(YawMode::Keep));
    }
    match parts.get("in") {
        Some(container) => {
            if d.get("on").is_some() || d.get("name").is_some() {
                return Err(DesignatorError::Malformed(format!(
                    "(in {container}) is the place already; leave out (on ...) and (name ...)"
                )));
            }
            // What bounds the inside is the inside's business, not an obstacle.
            walls = crate::containers::container(w, &container)?.walls();
            constraints.push(Constraint::Inside { container });
        }
        None => constraints.push(Constraint::On {
            support: support(d, w, parts)?,
            shrink: placed.is_some(),
        }),
    }
    if placed.is_some() {
        constraints.push(Constraint::Occupancy {
            padding: PLACING_PADDING,
            ignore: walls,
        });
    }
    let mut validators = Vec::new();
    let mut camera = false;
    for x in parts.every("in-reach") {
        let r = parts.robot("in-reach")?;
        if placed.as_ref() == Some(&x) {
            // A held object goes where the arm holding it reaches.
            let arm = predicates::holding_arm(w, &r, &x)
                .unwrap_or(ANY_ARM)
                .to_string();
            constraints.push(Constraint::Reachable {
                robot: r,
                arm,
                inner: REACH_RING.0,
                outer: REACH_RING.1,
                sigma: None,
            });
        }
        validators.push(Validator::Reachable(x));
    }
    for x in parts.every("visible") {
        let r = parts.robot("visible")?;
        camera = need_camera(w, &r)?;
        validators.push(Validator::Visible(x));
    }
    for (key, make) in [
        (
            "not-occluding",
            Validator::NotOccluding as fn(String) -> Validator,
        ),
        ("not-blocking", Validator::NotBlocking),
    ] {
        for x in parts.every(key) {
            if placed.is_none() {
                return Err(DesignatorError::Malformed(format!(
                    "({key} {x}) is about the object placed: add (for name)"
                )));
            }
            let r = parts.robot(key)?;
            if key == "not-occluding" {
                camera = need_camera(w, &r)?;
            }
            validators.push(make(x));
        }
    }
    if let Some(o) = &placed {
        validators.push(Validator::Stable(o.clone()));
    }
    Ok(LocationPlan {
        constraints,
        placed,
        robot: parts.robot.clone(),
        camera,
        validators,
    })
}

/// The support of `(on s)`, `(on plane) (name s)` or `(name s)`.
fn support(d: &Designator, w: &World, parts: &Parts) -> Result<String, DesignatorError> {
    let plane_name = d.get("name").and_then(|v| v.symbol()).map(str::to_string);
    if let Some(n) = &plane_name {
        w.resolve(n)?;
    }
    match (d.get("on").and_then(|v| v.symbol()), parts.get("on"), plane_name) {
        (Some("plane"), _, Some(n)) => Ok(n),
        (Some("plane"), _, None) => Err(DesignatorError::Malformed(
            "(on plane) needs the plane's name: add (name counter)".to_string(),
        )),
        (_, Some(s), None) => Ok(s),
        (_, Some(s), Some(n)) if s == n => Ok(s),
        (_, Some(s), Some(n)) => Err(DesignatorError::Malformed(format!(
            "(on {s}) and (name {n}) name two supports; give one"
        ))),
        (_, None, Some(n)) => Ok(n),
        (_, None, None) => Err(DesignatorError::Malformed(
            "a location to place something needs a support, (on counter) or (on plane) (name counter), or a purpose, (to reach) or (to see)"
                .to_string(),
        )),
    }
}

#[cfg(test)]
mod test {
    use super::*;
    use crate::costmap::Anchor;
    use crate::designators::Value;
    use crate::world::{kitchen_world, Pose};
    use std::sync::Arc;

    fn sym(s: &str) -> Vec<Value> {
        vec![Value::Symbol(s.to_string())]
    }

    fn location(props: &[(&str, &str)]) -> Designator {
        Designator::new(
            Kind::Location,
            props.iter().map(|(k, v)| (k.to_string(), sym(v))).collect(),
        )
        .unwrap()
    }

    #[test]
    fn the_papers_query_compiles_into_a_costmap_and_checks() {
        let d = location(&[
            ("on", "counter"),
            ("for", "cup-1"),
            ("visible", "mondamin"),
            ("in-reach", "cup-1"),
        ]);
        let p = plan(&d, &kitchen_world(), &[]).unwrap();
        assert_eq!(p.placed.as_deref(), Some("cup-1"));
        assert_eq!(p.robot.as_deref(), Some("pr2"));
        assert!(p.camera);
        assert_eq!(
            p.validators,
            vec![
                Validator::Reachable("cup-1".into()),
                Validator::Visible("mondamin".into()),
                Validator::Stable("cup-1".into()),
            ]
        );
        // The reach ring of any arm joins the generator because the placed object is the
        // one that must stay reachable.
        assert!(p.constraints.iter().any(|c| matches!(
            c,
            Constraint::Reachable { arm, .. } if arm == ANY_ARM
        )));
        assert!(p.constraints.iter().any(
            |c| matches!(c, Constraint::On { support, shrink: true } if support == "counter")
        ));
    }

    #[test]
    fn a_held_object_goes_where_the_arm_holding_it_reaches() {
        let d = location(&[("on", "counter"), ("for", "cup-1"), ("in-reach", "cup-1")]);
        let w = kitchen_world()
            .attach_in_arm("cup-1", "pr2", "right")
            .unwrap();
        let p = plan(&d, &w, &[]).unwrap();
        // The ring is the right arm's, not every arm's.
        assert!(p.constraints.iter().any(|c| matches!(
            c,
            Constraint::Reachable { arm, .. } if arm == "right"
        )));
        // Held as a whole (a tray's load), any arm's.
        let whole = kitchen_world().attach("cup-1", "pr2").unwrap();
        let p = plan(&d, &whole, &[]).unwrap();
        assert!(p.constraints.iter().any(|c| matches!(
            c,
            Constraint::Reachable { arm, .. } if arm == ANY_ARM
        )));
    }

    #[test]
    fn to_reach_with_an_arm_asks_that_arm_and_every_hand_full_is_no_place() {
        let w = kitchen_world();
        let d = location(&[("to", "reach"), ("object", "cup-1"), ("arm", "left")]);
        let p = plan(&d, &w, &[]).unwrap();
        assert!(p
            .validators
            .contains(&Validator::ReachableBy("cup-1".into(), "left".into())));
        let bad = location(&[("to", "reach"), ("object", "cup-1"), ("arm", "middle")]);
        let e = plan(&bad, &w, &[]).unwrap_err().to_string();
        assert!(
            e.contains("(arm middle)") && e.contains("left, right"),
            "{e}"
        );
        let full = w
            .attach_in_arm("mondamin", "pr2", "left")
            .unwrap()
            .attach_in_arm("spatula-1", "pr2", "right")
            .unwrap();
        let any = location(&[("to", "reach"), ("object", "cup-1")]);
        match prepare(&any, &full, &[]).unwrap() {
            Prepared::NoPlace(why) => assert!(
                why.contains("left holds mondamin, right holds spatula-1"),
                "{why}"
            ),
            Prepared::Ready { .. } => panic!("a place to reach with no free hand"),
        }
        // What it holds it may still stand to reach (to put it somewhere).
        let held = location(&[("to", "reach"), ("object", "mondamin")]);
        assert!(matches!(
            prepare(&held, &full, &[]).unwrap(),
            Prepared::Ready { .. }
        ));
    }

    #[test]
    fn reaching_another_object_is_only_checked() {
        let d = location(&[
            ("on", "counter"),
            ("for", "cup-1"),
            ("in-reach", "spatula-1"),
        ]);
        let p = plan(&d, &kitchen_world(), &[]).unwrap();
        assert!(!p
            .constraints
            .iter()
            .any(|c| matches!(c, Constraint::Reachable { .. })));
        assert_eq!(p.validators[0], Validator::Reachable("spatula-1".into()));
    }

    #[test]
    fn standing_places_the_robot_facing_the_object() {
        let d = location(&[("to", "reach"), ("object", "cup-1")]);
        let p = plan(&d, &kitchen_world(), &[]).unwrap();
        assert_eq!(p.placed.as_deref(), Some("pr2"));
        assert!(p
            .constraints
            .contains(&Constraint::Facing(Anchor::Object("cup-1".into()))));
        assert_eq!(
            p.validators,
            vec![
                Validator::CollisionFree,
                Validator::Reachable("cup-1".into()),
                Validator::Drivable(Pose::from_xyz(0.55, 0.60, 0.0)),
            ]
        );
    }

    #[test]
    fn contradictions_in_the_description_are_named() {
        let w = kitchen_world();
        let msg = |props: &[(&str, &str)]| plan(&location(props), &w, &[]).unwrap_err().to_string();
        assert!(msg(&[("on", "counter"), ("name", "table")]).contains("two supports"));
        assert!(msg(&[("on", "plane")]).contains("needs the plane's name"));
        assert!(msg(&[("to", "see")]).contains("add (object name)"));
        assert!(msg(&[("to", "see"), ("object", "cup-1"), ("obj", "cup-1")]).contains("give one"));
        assert!(msg(&[("on", "counter"), ("for", "cup-9")]).contains("cup-9"));
        assert!(msg(&[("to", "reach"), ("obj", "cup-1"), ("for", "cup-1")])
            .contains("where the robot stands"));
    }

    #[test]
    fn keys_are_checked_against_the_kind() {
        let e = Designator::new(Kind::Object, vec![("for".into(), sym("cup-1"))]).unwrap_err();
        assert!(
            e.to_string()
                .contains("an object designator has no key `for`; known: type, name"),
            "{e}"
        );
        let d = location(&[("on", "counter"), ("for", "cup-1")]);
        assert_eq!(d.description(), "(a location ((on counter) (for cup-1)))");
        assert_eq!(d.next().index(), 1);
        assert!(Arc::ptr_eq(d.chain(), d.next().chain()));
        assert!(!Arc::ptr_eq(d.chain(), d.fresh().chain()));
    }
}
