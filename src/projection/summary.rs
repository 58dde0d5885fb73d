//! What the worlds of a projection say together: how often the plan succeeded, with a 95 %
//! Wilson interval; its failures by kind, by plan step and by the check that turned a
//! designator's last candidate down; the slowest worlds; and, per failure kind, the command
//! that replays one.

use std::collections::BTreeMap;

use super::outcome::{Outcome, Run, Verdict};

/// The z of a two-sided 95 % interval.
const Z95: f64 = 1.959_963_984_540_054;

/// How many of the slowest worlds the summary names.
const SLOWEST: usize = 3;

/// The 95 % Wilson score interval of `successes` in `n` trials: (low, high); (0, 1) for no
/// trials.
pub fn wilson(successes: usize, n: usize) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let (k, n) = (successes as f64, n as f64);
    let p = k / n;
    let z2 = Z95 * Z95;
    let centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
    let half = Z95 * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt() / (1.0 + z2 / n);
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

/// The outcomes of a run, ready to print.
#[derive(Clone, Debug)]
pub struct Summary {
    /// The run.
    pub run: Run,
    /// Its outcomes, in world order.
    pub outcomes: Vec<Outcome>,
}

/// `step 18: (an action ((type putting-down) (object mondamin) ...))` → `putting-down
/// mondamin`: the action and what it is about, not the step's number (which retries shift
/// from world to world).
fn step_label(step: &str) -> String {
    let value = |key: &str| {
        step.find(&format!("({key} ")).map(|at| {
            step[at + key.len() + 2..]
                .chars()
                .take_while(|c| !c.is_whitespace() && *c != ')')
                .collect::<String>()
        })
    };
    match (value("type"), value("object")) {
        (Some(t), Some(o)) => format!("{t} {o}"),
        (Some(t), None) => t,
        _ => step.to_string(),
    }
}

fn count_by<'a>(items: impl Iterator<Item = &'a str>) -> Vec<(String, usize)> {
    let mut m: BTreeMap<&str, usize> = BTreeMap::new();
    for i in items {
        *m.entry(i).or_default() += 1;
    }
    let mut v: Vec<(String, usize)> = m.into_iter().map(|(k, n)| (k.to_string(), n)).collect();
    v.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
    v
}

impl Summary {
    /// Worlds, successes.
    pub fn counts(&self) -> (usize, usize) {
        let ok = self
            .outcomes
            .iter()
            .filter(|o| o.verdict == Verdict::Success)
            .count();
        (self.outcomes.len(), ok)
    }

    /// The summary as printed.
    pub fn text(&self) -> String {
        let (n, ok) = self.counts();
        let (lo, hi) = wilson(ok, n);
        let pct = |k: usize| {
            if n == 0 {
                0.0
            } else {
                100.0 * k as f64 / n as f64
            }
        };
        let mut out = format!(
            "{}: {ok} of {n} worlds succeeded ({:.1} %, 95 % interval {:.1}-{:.1} %)\n",
            self.run.plan,
            pct(ok),
            100.0 * lo,
            100.0 * hi
        );
        for v in [Verdict::Failure, Verdict::Error, Verdict::InvalidWorld] {
            let of: Vec<&Outcome> = self.outcomes.iter().filter(|o| o.verdict == v).collect();
            if of.is_empty() {
                continue;
            }
            out.push_str(&format!(
                "{} {}: {} ({:.1} %)\n",
                of.len(),
                match v {
                    Verdict::Failure => "failed",
                    Verdict::Error => "ended in an error",
                    _ => "were invalid worlds",
                },
                kinds(&of),
                pct(of.len())
            ));
        }
        let failed: Vec<&Outcome> = self
            .outcomes
            .iter()
            .filter(|o| o.verdict == Verdict::Failure)
            .collect();
        if !failed.is_empty() {
            let labels: Vec<String> = failed
                .iter()
                .filter_map(|o| o.step.as_deref().map(step_label))
                .collect();
            let by_label = count_by(labels.iter().map(String::as_str));
            out.push_str(&format!("failures by plan step: {}\n", listing(&by_label)));
            let checks = count_by(failed.iter().filter_map(|o| o.check.as_deref()));
            if !checks.is_empty() {
                out.push_str(&format!(
                    "failures by the check that turned the last candidate down: {}\n",
                    listing(&checks)
                ));
            }
        }
        let mut slow: Vec<&Outcome> = self.outcomes.iter().collect();
        slow.sort_by(|a, b| b.seconds.total_cmp(&a.seconds).then(a.world.cmp(&b.world)));
        let named: Vec<String> = slow
            .iter()
            .take(SLOWEST)
            .map(|o| {
                format!(
                    "world {} {:.2} s ({})",
                    o.world,
                    o.seconds,
                    o.verdict.name()
                )
            })
            .collect();
        if !named.is_empty() {
            out.push_str(&format!("slowest: {}\n", named.join(", ")));
        }
        let mut replayed: Vec<&str> = Vec::new();
        for o in &self.outcomes {
            if o.verdict == Verdict::Success {
                continue;
            }
            let kind = o.kind.as_deref().unwrap_or(o.verdict.name());
            if replayed.contains(&kind) {
                continue;
            }
            replayed.push(kind);
            out.push_str(&format!(
                "replay one {kind} (world {}): spatula run {} --world-seed {}\n",
                o.world, self.run.plan, o.seed
            ));
        }
        out
    }
}

/// `12 location-not-found, 3 manipulation-failure`.
fn kinds(of: &[&Outcome]) -> String {
    listing(&count_by(
        of.iter()
            .map(|o| o.kind.as_deref().unwrap_or(o.verdict.name())),
    ))
}

fn listing(v: &[(String, usize)]) -> String {
    v.iter()
        .map(|(k, n)| format!("{n} {k}"))
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn the_wilson_interval_is_the_textbooks() {
        // 8 of 10: 0.490 to 0.943 (Wilson 1927, as any table gives it).
        let (lo, hi) = wilson(8, 10);
        assert!(
            (lo - 0.4902).abs() < 1e-3 && (hi - 0.9433).abs() < 1e-3,
            "{lo} {hi}"
        );
        // All successes: the upper end is 1, the lower below it.
        let (lo, hi) = wilson(20, 20);
        assert!(hi == 1.0 && (lo - 0.8389).abs() < 1e-3, "{lo}");
        assert_eq!(wilson(0, 0), (0.0, 1.0));
    }

    #[test]
    fn failures_are_counted_by_kind_step_and_check_with_a_replay_each() {
        let o = |world, verdict, kind: Option<&str>, step: Option<&str>, secs| Outcome {
            verdict,
            kind: kind.map(str::to_string),
            step: step.map(str::to_string),
            check: kind.map(|_| "in collision".to_string()),
            seconds: secs,
            ..Outcome::new(world, 100 + world as u64)
        };
        let nav = Some("step 18: (an action ((type navigating) (location x)))");
        let nav2 = Some("step 21: (an action ((type navigating) (location y)))");
        let s = Summary {
            run: Run {
                plan: "p.scm".into(),
                seed: 0,
                worlds: 4,
            },
            outcomes: vec![
                o(0, Verdict::Success, None, None, 0.1),
                o(1, Verdict::Failure, Some("location-not-found"), nav, 0.5),
                o(2, Verdict::Failure, Some("location-not-found"), nav2, 0.2),
                o(3, Verdict::InvalidWorld, Some("invalid-world"), None, 0.05),
            ],
        };
        let t = s.text();
        assert!(t.contains("1 of 4 worlds succeeded (25.0 %"), "{t}");
        assert!(t.contains("2 failed: 2 location-not-found (50.0 %)"), "{t}");
        assert!(t.contains("1 were invalid worlds: 1 invalid-world"), "{t}");
        assert!(t.contains("failures by plan step: 2 navigating\n"), "{t}");
        assert_eq!(
            step_label("step 4: (an action ((type putting-down) (object mondamin) (location l)))"),
            "putting-down mondamin"
        );
        assert!(t.contains("last candidate down: 2 in collision"), "{t}");
        assert!(
            t.contains("slowest: world 1 0.50 s (failure), world 2 0.20 s"),
            "{t}"
        );
        assert!(
            t.contains(
                "replay one location-not-found (world 1): spatula run p.scm --world-seed 101"
            ),
            "{t}"
        );
        assert!(t.contains("replay one invalid-world (world 3)"), "{t}");
    }
}
