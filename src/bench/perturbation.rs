//! Whether a stability verdict is a property of the place or of rounding: random
//! candidates of the query, each judged again with the cup moved by ±1 µm in x and in y
//! and by 0.1 mm in x. A verdict that changes under such a move is chaotic (it was, when
//! rapier's recycled contacts kept the cup rocking). Also the cup's final tilt after its
//! 2 mm drop, whose median says whether it comes to rest upright.

use anyhow::Result;

use super::query::{Candidates, Query};
use crate::physics::StabilityParams;

/// The moves each candidate is judged again after, metres: ±1 µm in x and y, 0.1 mm in x.
pub const MOVES: [(f64, f64); 5] = [
    (1e-6, 0.0),
    (-1e-6, 0.0),
    (0.0, 1e-6),
    (0.0, -1e-6),
    (1e-4, 0.0),
];

/// What the perturbed candidates showed.
#[derive(Clone, Debug, PartialEq)]
pub struct Perturbation {
    /// Candidates judged.
    pub candidates: usize,
    /// Those whose verdict changed under one of [`MOVES`], with where and the motion
    /// (displacement, rotation) at the candidate itself.
    pub flips: Vec<((f64, f64), (f64, f64))>,
    /// The median of how far the cup ends turned from upright, radians, over the candidates
    /// judged stable (whichever motion the judge compares).
    pub median_tilt: f64,
}

/// The cup's motion at `(x, y)`: (verdict, displacement and rotation as judged, the
/// rotation at the end).
fn judged(q: &Query, params: &StabilityParams, x: f64, y: f64) -> Result<(bool, f64, f64, f64)> {
    let w = q.place(x, y)?;
    let m = q.cup_motion(&w, params)?;
    let tilt = m.end.angle_to(w.object("cup")?.pose());
    Ok((!m.moved, m.translation, m.rotation, tilt))
}

/// The first `n` candidates of `seed`, judged with `params` at the candidate and after
/// each of [`MOVES`].
pub fn perturbation(
    q: &Query,
    params: &StabilityParams,
    seed: u64,
    n: usize,
) -> Result<Perturbation> {
    let mut flips = Vec::new();
    let mut tilts = Vec::new();
    for (x, y) in Candidates::new(seed).take(n) {
        let (stable, d, a, tilt) = judged(q, params, x, y)?;
        if stable {
            tilts.push(tilt);
        }
        for (dx, dy) in MOVES {
            if judged(q, params, x + dx, y + dy)?.0 != stable {
                flips.push(((x, y), (d, a)));
                break;
            }
        }
    }
    tilts.sort_by(f64::total_cmp);
    Ok(Perturbation {
        candidates: n,
        flips,
        median_tilt: tilts.get(tilts.len() / 2).copied().unwrap_or(f64::NAN),
    })
}

/// The report's section: the first `n` candidates of seed 7 (not one of the peer's),
/// under SCENE.md's stability (final pose, 1 cm, 0.03 rad, a cup placed into another object
/// simulated like any other) and spatula's default (largest motion, 1 cm, 5°; a cup starting
/// more than 2 mm inside another is not stable, not simulated).
pub fn section(report: &mut super::report::Report, q: &Query, n: usize) -> Result<()> {
    report.section(&format!(
        "stability under perturbation, simulated (seed 7, {n} candidates, each moved ±1 µm in x and y and 0.1 mm in x)"
    ));
    let default = StabilityParams::default();
    for (label, params) in [("SCENE.md's", q.stability), ("spatula's default", default)] {
        // The simulation's own behaviour: the shortcut would answer the clear cases
        // without it (and with no tilt); the next section compares the two.
        let simulated = StabilityParams {
            shortcut: false,
            ..params
        };
        let p = perturbation(q, &simulated, 7, n)?;
        report.row(
            &format!("{label}: verdicts that change"),
            None,
            format!("{} of {}", p.flips.len(), p.candidates),
        );
        report.row(
            &format!("{label}: median final tilt of the cups that stay"),
            None,
            format!("{:.5} rad", p.median_tilt),
        );
        for ((x, y), (d, a)) in &p.flips {
            report.row(
                &format!("  changes at ({x:.4}, {y:.4})"),
                None,
                format!("moved {d:.4} m, {a:.4} rad"),
            );
        }
    }
    Ok(())
}
