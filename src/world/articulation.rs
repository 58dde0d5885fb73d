//! Articulated objects: a robot or an environment model with a joint state.
//!
//! An [`Articulation`] is part of a world value: the shared, immutable [`Model`], the value
//! of every joint, the pose of every link in the object's frame (forward kinematics, done
//! once when the state is set) and the robot's [`Description`] (arms, camera, head, park
//! state, base). Changing a joint or the description makes a new articulation, and so a new
//! world.

use std::sync::Arc;

use crate::geometry::Pose;
use crate::robot::{Arm, Description, Model, RobotError};

/// A model, its joint state and what follows from it.
#[derive(Clone, Debug)]
pub struct Articulation {
    model: Arc<Model>,
    state: Vec<f64>,
    link_poses: Vec<Pose>,
    description: Arc<Description>,
}

impl PartialEq for Articulation {
    fn eq(&self, other: &Self) -> bool {
        (Arc::ptr_eq(&self.model, &other.model) || self.model == other.model)
            && self.state == other.state
            && (Arc::ptr_eq(&self.description, &other.description)
                || self.description == other.description)
    }
}

impl Articulation {
    /// The model at its zero state (every joint at 0 or the nearest limit), with the
    /// description spatula ships for its robot name, else the one suggested from the URDF.
    pub fn new(model: Arc<Model>) -> Articulation {
        let state = model.zero_state();
        let link_poses = model.link_poses(&state);
        let description = Arc::new(Description::for_model(&model));
        Articulation {
            model,
            state,
            link_poses,
            description,
        }
    }

    /// The robot's description.
    pub fn description(&self) -> &Arc<Description> {
        &self.description
    }

    /// A new articulation with another description (checked against this model when it
    /// was read).
    pub fn with_description(&self, description: Description) -> Articulation {
        Articulation {
            description: Arc::new(description),
            ..self.clone()
        }
    }

    /// A new articulation with the description's park state set (the other joints keep
    /// their values).
    pub fn parked(&self) -> Result<Articulation, RobotError> {
        let mut state = self.state.clone();
        for &(k, v) in &self.description.park {
            state[k] = v;
        }
        self.with_state(state)
    }

    /// The model.
    pub fn model(&self) -> &Arc<Model> {
        &self.model
    }

    /// Value of every joint, by joint index (mimic joints resolved, fixed joints 0).
    pub fn state(&self) -> &[f64] {
        &self.state
    }

    /// Pose of each link in the object's frame.
    pub fn link_poses(&self) -> &[Pose] {
        &self.link_poses
    }

    /// The arms used for reaching and blocking.
    pub fn arms(&self) -> &[Arm] {
        &self.description.arms
    }

    /// The arm called `name`, or an error listing the arms.
    pub fn arm(&self, name: &str) -> Result<&Arm, RobotError> {
        self.description
            .arm(name)
            .ok_or_else(|| RobotError::UnknownArm {
                robot: self.model.name().to_string(),
                name: name.to_string(),
                known: self.arms().iter().map(|a| a.name.clone()).collect(),
            })
    }

    /// The value of the free joint called `name`.
    pub fn joint_value(&self, name: &str) -> Result<f64, RobotError> {
        Ok(self.state[self.model.joint(name)?])
    }

    /// A new articulation with some joints set by name. Every value is checked (finite,
    /// within limits, not a mimic joint) before anything changes.
    pub fn with_joints(&self, values: &[(&str, f64)]) -> Result<Articulation, RobotError> {
        let mut state = self.state.clone();
        for (name, v) in values {
            let k = self.model.joint(name)?;
            self.model.check_value(k, *v)?;
            state[k] = *v;
        }
        self.with_state(state)
    }

    /// A new articulation with the whole state (one value per joint; mimic and fixed
    /// joints are recomputed).
    pub fn with_state(&self, mut state: Vec<f64>) -> Result<Articulation, RobotError> {
        if state.len() != self.state.len() {
            return Err(RobotError::BadRequest(format!(
                "a joint state of {} values for a model with {} joints",
                state.len(),
                self.state.len()
            )));
        }
        self.model.resolve_mimics(&mut state);
        let link_poses = self.model.link_poses(&state);
        Ok(Articulation {
            model: self.model.clone(),
            state,
            link_poses,
            description: self.description.clone(),
        })
    }

    /// A new articulation whose arm `arm.name` is replaced (or added).
    pub fn with_arm(&self, arm: Arm) -> Articulation {
        let mut d = (*self.description).clone();
        d.arms.retain(|a| a.name != arm.name);
        d.arms.push(arm);
        d.arms.sort_by(|a, b| a.name.cmp(&b.name));
        self.with_description(d)
    }

    /// Total mass of the links that give one, kilograms (1 when none does).
    pub fn mass(&self) -> f64 {
        let m: f64 = self
            .model
            .links()
            .iter()
            .filter_map(|l| l.inertial.map(|i| i.mass))
            .sum();
        if m > 0.0 {
            m
        } else {
            1.0
        }
    }
}
