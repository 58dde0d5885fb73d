//! What a location designator's properties name, checked against a world: the objects
//! and links of its keys (nested object designators by their references) and its robot.

use super::description::{Designator, Value};
use super::DesignatorError;
use crate::costmap::default_robot;
use crate::predicates;
use crate::world::World;

/// Checks that `robot` has a camera to look through (its description names one).
pub(super) fn need_camera(w: &World, robot: &str) -> Result<bool, DesignatorError> {
    predicates::robot_camera(w, robot, Default::default())?;
    Ok(true)
}

/// Takes the nested designators' names, in the order [`nested`] lists them.
struct Names<'a> {
    names: std::slice::Iter<'a, String>,
}

impl Names<'_> {
    fn thing(&mut self, key: &str, v: &Value) -> Result<String, DesignatorError> {
        match v {
            Value::Symbol(s) => Ok(s.clone()),
            Value::Designator(_) => self.names.next().cloned().ok_or_else(|| {
                DesignatorError::Malformed(format!(
                    "`{key}`: its object designator was not resolved"
                ))
            }),
            other => Err(DesignatorError::Malformed(format!(
                "`{key}` needs an object, got {other}"
            ))),
        }
    }
}

/// What a location designator's properties name, checked against the world, and its robot.
pub(super) struct Parts {
    things: Vec<(String, String)>,
    pub(super) robot: Option<String>,
}

impl Parts {
    pub(super) fn get(&self, key: &str) -> Option<String> {
        self.things
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, n)| n.clone())
    }

    pub(super) fn every(&self, key: &str) -> Vec<String> {
        self.things
            .iter()
            .filter(|(k, _)| k == key)
            .map(|(_, n)| n.clone())
            .collect()
    }

    pub(super) fn robot(&self, why: &str) -> Result<String, DesignatorError> {
        self.robot.clone().ok_or_else(|| {
            DesignatorError::Unresolvable(format!(
                "{why} needs a robot, and the world has none with arms; add (robot name)"
            ))
        })
    }

    /// Reads `d`'s keys in `w`: `names` are its nested object designators' references, in
    /// the order of [`super::location::nested`]. Every object named must exist.
    pub(super) fn read(
        d: &Designator,
        w: &World,
        names: &[String],
    ) -> Result<Parts, DesignatorError> {
        let mut names = Names {
            names: names.iter(),
        };
        // Every object named must exist: one lookup here gives the clearest error.
        let mut things: Vec<(String, String)> = Vec::new();
        for p in d.properties() {
            if matches!(
                p.key.as_str(),
                "to" | "robot" | "name" | "arm" | "angle" | "distance"
            ) {
                // Checked where they are used.
                continue;
            }
            if p.key == "on" && p.value.symbol() == Some("plane") {
                continue;
            }
            let n = names.thing(&p.key, &p.value)?;
            w.resolve(&n)?;
            things.push((p.key.clone(), n));
        }
        let robot = match d.get("robot").and_then(|v| v.symbol()) {
            Some(r) => {
                predicates::robot(w, r)?;
                Some(r.to_string())
            }
            None => default_robot(w),
        };
        Ok(Parts { things, robot })
    }
}
