//! Whether deciding the clear cases without simulating ([`crate::physics::rest`]) keeps
//! the simulation's answers: random candidates of the query, each judged with the shortcut
//! and by the full simulation, under SCENE.md's stability and spatula's default.

use std::time::{Duration, Instant};

use anyhow::Result;

use super::query::{Candidates, Query};
use crate::physics::StabilityParams;

/// What the comparison showed.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// Candidates judged.
    pub candidates: usize,
    /// Those the shortcut decided.
    pub decided: usize,
    /// Those whose verdict differs between the two, with where.
    pub differ: Vec<(f64, f64)>,
    /// The largest difference of the cup's displacement where the shortcut decided, metres.
    pub largest_difference: f64,
    /// Time of the checks with the shortcut, and of the full simulations.
    pub time: [Duration; 2],
}

/// The first `n` candidates of `seed`, each judged with `params` as they are and with the
/// shortcut off.
pub fn compare(q: &Query, params: &StabilityParams, seed: u64, n: usize) -> Result<Comparison> {
    let simulated = StabilityParams {
        shortcut: false,
        ..*params
    };
    let mut c = Comparison {
        candidates: n,
        decided: 0,
        differ: Vec::new(),
        largest_difference: 0.0,
        time: [Duration::ZERO; 2],
    };
    for (x, y) in Candidates::new(seed).take(n) {
        let w = q.place(x, y)?;
        let t = Instant::now();
        let (fast, decided) = q.cup_motion_and_rest(&w, params)?;
        c.time[0] += t.elapsed();
        let t = Instant::now();
        let full = q.cup_motion(&w, &simulated)?;
        c.time[1] += t.elapsed();
        if decided {
            c.decided += 1;
            let d = (fast.translation - full.translation).abs();
            c.largest_difference = c.largest_difference.max(d);
        }
        if fast.moved != full.moved {
            c.differ.push((x, y));
        }
    }
    Ok(c)
}

/// The report's section: the first `n` candidates of seed 11 (not one of the peer's nor the
/// perturbation's), under SCENE.md's stability and spatula's default.
pub fn section(report: &mut super::report::Report, q: &Query, n: usize) -> Result<()> {
    report.section(&format!(
        "stability decided without simulating (seed 11, {n} candidates, against the full simulation)"
    ));
    let default = StabilityParams::default();
    for (label, params) in [("SCENE.md's", q.stability), ("spatula's default", default)] {
        let c = compare(q, &params, 11, n)?;
        report.row(
            &format!("{label}: decided without simulating"),
            None,
            format!("{} of {}", c.decided, c.candidates),
        );
        report.row(
            &format!("{label}: verdicts that differ from the simulation's"),
            None,
            format!("{} of {}", c.differ.len(), c.candidates),
        );
        report.row(
            &format!("{label}: largest displacement difference where decided"),
            None,
            format!("{:.2} mm", c.largest_difference * 1000.0),
        );
        let per = |d: Duration| d.as_secs_f64() * 1000.0 / n.max(1) as f64;
        report.row(
            &format!("{label}: mean time per candidate, shortcut / simulation"),
            None,
            format!("{:.2} ms / {:.2} ms", per(c.time[0]), per(c.time[1])),
        );
        for (x, y) in &c.differ {
            report.row(&format!("  differs at ({x:.4}, {y:.4})"), None, "");
        }
    }
    Ok(())
}
