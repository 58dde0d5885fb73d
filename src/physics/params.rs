//! The stability simulation's parameters, their defaults (the measured ones of the notes)
//! and the check of their numbers.

use super::collision::ContactParams;

/// Parameters of the stability simulation. Defaults are the measured ones of the notes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StabilityParams {
    /// Simulated horizon, seconds (default `0.5`, the paper's).
    pub duration: f64,
    /// Time step, seconds (default `1/240`).
    pub dt: f64,
    /// An object moved when its origin travelled farther than this, metres (default `0.01`).
    pub max_translation: f64,
    /// ... or turned by more than this, radians (default 5° = `0.0873`).
    pub max_rotation: f64,
    /// A body still for this long falls asleep and is settled, seconds (default `0.2`;
    /// `0.1` gives wrong verdicts, rapier's own `0.5` equals the horizon).
    pub time_until_sleep: f64,
    /// Lift per stack level that keeps exactly-touching objects from sinking, metres
    /// (default `0.0001`).
    pub placement_gap: f64,
    /// Objects outside the island but within this distance of it take part as fixed
    /// colliders, metres (default `0.05`).
    pub neighbourhood: f64,
    /// What counts as contact when the island is grown.
    pub contact: ContactParams,
    /// Which motion is held to the thresholds (default [`Judge::Largest`]).
    pub judge: Judge,
    /// Velocity-solver iterations per step (rapier's `num_solver_iterations`, default 4).
    pub solver_iterations: usize,
    /// The size of the things simulated, metres (rapier's `length_unit`, default 0.1:
    /// household objects). Its tolerances scale with it: the penetration left uncorrected
    /// (0.5 mm at 0.1), how far out contacts are predicted (2 mm).
    pub length_unit: f64,
    /// Decide an object standing upright on one flat support, nothing else near it,
    /// without simulating (default true; see [`super::rest`]). The verdicts are the
    /// simulation's (`spatula bench` compares them); false always simulates.
    pub shortcut: bool,
    /// An object starting deeper than this inside another is not stable: it cannot be put
    /// there, and how a simulation pushes the two apart is chaotic (default 0.002 m;
    /// infinite: simulate whatever the overlap, the paper's and SCENE.md's). See
    /// [`super::overlap`].
    pub max_overlap: f64,
}

/// Which motion of an object is compared with the thresholds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Judge {
    /// The largest distance and angle seen at any time: an object that tips and rocks
    /// back has moved. Lets a check stop as soon as a threshold is crossed.
    #[default]
    Largest,
    /// Where it is at the end of the horizon against where it started (the paper's, and
    /// SCENE.md § 9.1's): a wobble that settles back is not a move. Runs the whole horizon
    /// unless every body falls asleep first.
    Final,
}

impl Default for StabilityParams {
    fn default() -> Self {
        StabilityParams {
            duration: 0.5,
            dt: 1.0 / 240.0,
            max_translation: 0.01,
            max_rotation: 5f64.to_radians(),
            time_until_sleep: 0.2,
            placement_gap: 1e-4,
            neighbourhood: 0.05,
            contact: ContactParams::default(),
            judge: Judge::Largest,
            solver_iterations: 4,
            length_unit: 0.1,
            shortcut: true,
            max_overlap: 0.002,
        }
    }
}

impl StabilityParams {
    /// Checks that every number is usable; the message names the bad one.
    pub fn validate(&self) -> Result<(), String> {
        let checks: [(&str, f64, bool); 9] = [
            ("duration", self.duration, self.duration > 0.0),
            ("dt", self.dt, self.dt > 0.0 && self.dt <= self.duration),
            (
                "max-translation",
                self.max_translation,
                self.max_translation > 0.0,
            ),
            ("max-rotation", self.max_rotation, self.max_rotation > 0.0),
            (
                "time-until-sleep",
                self.time_until_sleep,
                self.time_until_sleep > 0.0,
            ),
            (
                "placement-gap",
                self.placement_gap,
                self.placement_gap >= 0.0,
            ),
            (
                "neighbourhood",
                self.neighbourhood,
                self.neighbourhood >= 0.0,
            ),
            (
                "contact-distance",
                self.contact.distance,
                self.contact.distance >= 0.0,
            ),
            ("length-unit", self.length_unit, self.length_unit > 0.0),
        ];
        if self.max_overlap.is_nan() || self.max_overlap <= 0.0 {
            return Err(format!(
                "stability parameter max-overlap is {}; it must be a positive number of metres (or #f: no limit)",
                self.max_overlap
            ));
        }
        if !(1..=64).contains(&self.solver_iterations) {
            return Err(format!(
                "stability parameter solver-iterations is {}; it must be an integer from 1 to 64",
                self.solver_iterations
            ));
        }
        for (name, v, ok) in checks {
            if !(v.is_finite() && ok) {
                let accepted = match name {
                    "dt" => "a finite positive number no larger than the duration",
                    "placement-gap" | "neighbourhood" | "contact-distance" => {
                        "a finite number >= 0"
                    }
                    _ => "a finite positive number",
                };
                return Err(format!(
                    "stability parameter {name} is {v}; it must be {accepted}"
                ));
            }
        }
        Ok(())
    }
}
