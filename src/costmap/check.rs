//! A costmap's options, and what its constraints and options may be: their numbers
//! checked before anything is built, each message naming the bad value and what it must be.

use super::constraint::{Anchor, Constraint};
use super::grid::DEFAULT_RESOLUTION;
use super::CostmapError;

/// Options of a costmap. Defaults in parentheses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CostmapOptions {
    /// Side of a cell, metres (0.025, the paper's).
    pub resolution: f64,
    /// Clearance between the placed object's lowest point and the support's top, metres
    /// (0.0001, the placement gap).
    pub gap: f64,
    /// How far below a support's top its top surface may lie, metres (0.01).
    pub surface_tolerance: f64,
    /// Height of the grasp point as a fraction of the placed object's height, for the
    /// reach ring (0.5, as the grasps use).
    pub grasp_height: f64,
}

impl Default for CostmapOptions {
    fn default() -> Self {
        CostmapOptions {
            resolution: DEFAULT_RESOLUTION,
            gap: 1e-4,
            surface_tolerance: 0.01,
            grasp_height: 0.5,
        }
    }
}

/// Checks the options' numbers; the message names the bad one.
pub(super) fn check_options(o: &CostmapOptions) -> Result<(), CostmapError> {
    let bad = |name: &str, v: f64, what: &str| {
        Err(CostmapError::BadParameter(format!(
            "{name} is {v}; it must be {what}"
        )))
    };
    if !(o.resolution.is_finite() && o.resolution > 0.0) {
        return bad(
            "the resolution",
            o.resolution,
            "a finite number of metres > 0 (default 0.025)",
        );
    }
    if !(o.gap.is_finite() && o.gap >= 0.0) {
        return bad("the gap", o.gap, "a finite number of metres >= 0");
    }
    if !(o.surface_tolerance.is_finite() && o.surface_tolerance >= 0.0) {
        return bad(
            "the surface tolerance",
            o.surface_tolerance,
            "a finite number of metres >= 0",
        );
    }
    if !(0.0..=1.0).contains(&o.grasp_height) {
        return bad(
            "the grasp height",
            o.grasp_height,
            "a fraction of the object's height, 0 to 1",
        );
    }
    Ok(())
}

/// Checks a constraint's numbers; the message names the bad one.
pub fn check(c: &Constraint) -> Result<(), CostmapError> {
    let bad = |what: String| {
        Err(CostmapError::BadParameter(format!(
            "{}: {what}",
            c.describe()
        )))
    };
    let positive = |v: f64| v.is_finite() && v > 0.0;
    match c {
        Constraint::Region(r) => {
            if ![r.x.0, r.x.1, r.y.0, r.y.1].iter().all(|v| v.is_finite()) {
                return bad("the corners must be finite, metres".into());
            }
            if r.is_empty() {
                return Err(CostmapError::EmptyRegion(format!(
                    "the region {} holds no area: give (region x0 y0 x1 y1) with x0 < x1 and y0 < y1",
                    r.describe()
                )));
            }
        }
        Constraint::Reachable {
            inner,
            outer,
            sigma,
            ..
        } => {
            if !(inner.is_finite() && *inner >= 0.0 && outer.is_finite() && *outer > 0.0) {
                return bad(format!(
                    "inner {inner} and outer {outer} must be fractions of the reach, inner >= 0, outer > 0"
                ));
            }
            if let Some(s) = sigma {
                if !positive(*s) {
                    return bad(format!("the Gaussian's σ is {s}; it must be > 0 metres"));
                }
            }
        }
        Constraint::Gaussian { center, sigma } => {
            if !(positive(sigma.0) && positive(sigma.1)) {
                return bad(format!(
                    "σ is ({} {}); it must be > 0 metres",
                    sigma.0, sigma.1
                ));
            }
            if let Anchor::Point(x, y) = center {
                if !(x.is_finite() && y.is_finite()) {
                    return bad(format!("the centre ({x} {y}) must be finite, metres"));
                }
            }
        }
        Constraint::VisibilityRange { max_distance, .. } if !positive(*max_distance) => {
            return bad(format!(
                "the detection distance is {max_distance}; it must be > 0 metres"
            ));
        }
        Constraint::Occupancy { padding, .. } if !(padding.is_finite() && *padding >= 0.0) => {
            return bad(format!("the padding is {padding}; it must be >= 0 metres"));
        }
        Constraint::Spatial { distance, .. } if !positive(*distance) => {
            return bad(format!("the distance is {distance}; it must be > 0 metres"));
        }
        Constraint::Orientation(y) => y.validate().map_err(CostmapError::BadParameter)?,
        Constraint::Facing(Anchor::Point(x, y)) if !(x.is_finite() && y.is_finite()) => {
            return bad(format!("the point ({x} {y}) must be finite, metres"));
        }
        _ => {}
    }
    Ok(())
}
