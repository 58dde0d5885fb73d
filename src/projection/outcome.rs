//! What one world's projection came to, and its line in a results file (JSON lines, one
//! object per world, each naming the run it belongs to so that files of different runs are
//! not merged).

use serde_json::{json, Value};

use super::variation::Varied;

/// How a world's projection ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Verdict {
    /// The plan file ran to its end.
    Success,
    /// A plan failure no handler took (`location-not-found`, ...).
    Failure,
    /// A Scheme error, a time limit, a panic: the plan's or spatula's mistake in this world.
    Error,
    /// The variation made a world that cannot be projected (objects inside each other).
    InvalidWorld,
}

impl Verdict {
    /// `success`, `failure`, `error`, `invalid-world`.
    pub fn name(self) -> &'static str {
        match self {
            Verdict::Success => "success",
            Verdict::Failure => "failure",
            Verdict::Error => "error",
            Verdict::InvalidWorld => "invalid-world",
        }
    }

    fn parse(s: &str) -> Option<Verdict> {
        [
            Verdict::Success,
            Verdict::Failure,
            Verdict::Error,
            Verdict::InvalidWorld,
        ]
        .into_iter()
        .find(|v| v.name() == s)
    }
}

/// The run a world belongs to: results of one run are merged, of different runs not.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    /// The plan file, as given.
    pub plan: String,
    /// The run's seed.
    pub seed: u64,
    /// How many worlds the whole run has (all shards).
    pub worlds: usize,
}

/// One world's projection.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// Its index in the run, from 0.
    pub world: usize,
    /// Its seed (`spatula run PLAN --world-seed SEED` replays it).
    pub seed: u64,
    /// How it ended.
    pub verdict: Verdict,
    /// The failure's kind (`location-not-found`), or for an error `scheme-error`,
    /// `timeout`, `interrupted`, `panic`; for an invalid world `invalid-world`.
    pub kind: Option<String>,
    /// The failure's or error's message.
    pub message: Option<String>,
    /// The plan step it happened in.
    pub step: Option<String>,
    /// The designator it is about.
    pub designator: Option<String>,
    /// The check that turned the designator's last candidate down.
    pub check: Option<String>,
    /// Designator candidates drawn, all searches.
    pub candidates: u64,
    /// Wall time of the world, seconds.
    pub seconds: f64,
    /// What its variations drew.
    pub varied: Varied,
}

impl Outcome {
    /// World `world` with seed `seed`, a success so far, nothing drawn or timed yet.
    pub fn new(world: usize, seed: u64) -> Outcome {
        Outcome {
            world,
            seed,
            verdict: Verdict::Success,
            kind: None,
            message: None,
            step: None,
            designator: None,
            check: None,
            candidates: 0,
            seconds: 0.0,
            varied: Varied::default(),
        }
    }

    /// Its JSON line (no newline).
    pub fn to_json(&self, run: &Run) -> String {
        json!({
            "plan": run.plan,
            "run_seed": run.seed,
            "worlds": run.worlds,
            "world": self.world,
            "seed": self.seed,
            "outcome": self.verdict.name(),
            "kind": self.kind,
            "message": self.message,
            "step": self.step,
            "designator": self.designator,
            "check": self.check,
            "candidates": self.candidates,
            "seconds": self.seconds,
            "varied": self.varied.quantities,
            "placed": self.varied.placed,
        })
        .to_string()
    }

    /// A line of a results file: the run it belongs to and the outcome; `Err` says what is
    /// wrong with it.
    pub fn from_json(line: &str) -> Result<(Run, Outcome), String> {
        let v: Value = serde_json::from_str(line).map_err(|e| format!("not JSON: {e}"))?;
        let text = |k: &str| v.get(k).and_then(Value::as_str).map(str::to_string);
        let int = |k: &str| {
            v.get(k)
                .and_then(Value::as_u64)
                .ok_or_else(|| format!("`{k}` is missing or not a whole number"))
        };
        let run = Run {
            plan: text("plan").ok_or("`plan` is missing")?,
            seed: int("run_seed")?,
            worlds: int("worlds")? as usize,
        };
        let verdict = text("outcome")
            .as_deref()
            .and_then(Verdict::parse)
            .ok_or("`outcome` must be success, failure, error or invalid-world")?;
        Ok((
            run,
            Outcome {
                world: int("world")? as usize,
                seed: int("seed")?,
                verdict,
                kind: text("kind"),
                message: text("message"),
                step: text("step"),
                designator: text("designator"),
                check: text("check"),
                candidates: int("candidates")?,
                seconds: v
                    .get("seconds")
                    .and_then(Value::as_f64)
                    .ok_or("`seconds` is missing")?,
                varied: Varied {
                    quantities: serde_json::from_value(
                        v.get("varied").cloned().unwrap_or_default(),
                    )
                    .map_err(|e| format!("`varied` must be [[name, number], ...]: {e}"))?,
                    placed: serde_json::from_value(v.get("placed").cloned().unwrap_or_default())
                        .map_err(|e| format!("`placed` must be [[name, [x, y]], ...]: {e}"))?,
                },
            },
        ))
    }
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn a_line_reads_back_as_it_was_written() {
        let run = Run {
            plan: "plans/pancake.scm".into(),
            seed: 7,
            worlds: 100,
        };
        let o = Outcome {
            world: 3,
            seed: 12345678901234567890,
            verdict: Verdict::Failure,
            kind: Some("location-not-found".into()),
            message: Some("no pose in 500 samples: \"quoted\"\nnext line".into()),
            step: Some("step 4: navigating".into()),
            designator: Some("(a location ((to reach) (object cup-1)))".into()),
            check: Some("in collision".into()),
            candidates: 512,
            seconds: 0.25,
            varied: Varied {
                quantities: vec![
                    ("cup-1 dx".into(), 0.0125),
                    ("mondamin present".into(), 1.0),
                ],
                placed: vec![("cup-1".into(), [1.2, 0.5])],
            },
        };
        assert_eq!(Outcome::from_json(&o.to_json(&run)).unwrap(), (run, o));
        let e = Outcome::from_json("{\"plan\": \"p\"}").unwrap_err();
        assert!(e.contains("run_seed"), "{e}");
        assert!(Outcome::from_json("not json")
            .unwrap_err()
            .contains("not JSON"));
    }
}
