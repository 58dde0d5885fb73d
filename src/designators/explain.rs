//! Why a designator has the solution it has, or none: what it asked for, how its last
//! search went (candidates tried, turned down per check, with examples), and its failure.
//! Scheme's `(explain d)` prints this.

use super::{Designator, Kind, Validator};
use crate::world::Pose;

/// The explanation of `d`: its description, its solution (or that it has none yet), and
/// its chain's last search.
pub fn explain(d: &Designator) -> String {
    let state = d.chain().lock();
    let mut out = format!("{}\n", d.description());
    match state.solutions.get(d.index()) {
        Some(v) => out.push_str(&format!(
            "Solution {} of {} found so far: {}.\n",
            d.index() + 1,
            state.solutions.len(),
            v.short()
        )),
        None if state.failure.is_some() => {}
        None => out.push_str(
            "Not resolved yet: (reference d) or (next-solution d) searches for its solution.\n",
        ),
    }
    if let Some(why) = &state.failure {
        out.push_str(&format!("The last search gave up: {why}\n"));
    }
    if d.kind() == Kind::Location && state.tried > 0 {
        let turned: u64 = state.rejected.iter().map(|(_, n)| n).sum();
        out.push_str(&format!(
            "The last search drew {} candidate(s) from the costmap and turned down {turned}",
            state.tried
        ));
        if state.rejected.is_empty() {
            out.push_str(".\n");
        } else {
            out.push_str(":\n");
            let mut rows = state.rejected.clone();
            rows.sort_by_key(|(_, n)| std::cmp::Reverse(*n));
            let width = rows.iter().map(|(r, _)| r.len()).max().unwrap_or(0);
            for (reason, n) in rows {
                let examples = state
                    .rejected_examples
                    .iter()
                    .find(|(r, _)| *r == reason)
                    .map(|(_, poses)| {
                        let list: Vec<String> = poses.iter().map(Pose::short).collect();
                        format!("  e.g. {}", list.join(", "))
                    })
                    .unwrap_or_default();
                out.push_str(&format!("  {n:>5} {reason:width$}{examples}\n"));
            }
        }
        if let Some(plan) = &state.plan {
            let checks: Vec<String> = plan.validators.iter().map(Validator::describe).collect();
            if !checks.is_empty() {
                out.push_str(&format!(
                    "Checks, in order (a candidate is turned down for the first it fails): {}.\n",
                    checks.join(", ")
                ));
            }
        }
    }
    out
}
