//! Timings as `median [min, max]`, and the report `spatula bench` prints: a table for
//! people and JSON for tools.

use std::fmt::Write as _;
use std::time::{Duration, Instant};

/// Median, least and greatest of repeated measurements, seconds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stat {
    /// Median.
    pub median: f64,
    /// Least.
    pub min: f64,
    /// Greatest.
    pub max: f64,
    /// How many runs.
    pub runs: usize,
}

impl Stat {
    /// The statistics of these durations (at least one).
    pub fn of(samples: &[Duration]) -> Stat {
        let mut s: Vec<f64> = samples.iter().map(Duration::as_secs_f64).collect();
        s.sort_by(f64::total_cmp);
        let n = s.len().max(1);
        let median = if s.is_empty() {
            0.0
        } else if n % 2 == 1 {
            s[n / 2]
        } else {
            (s[n / 2 - 1] + s[n / 2]) / 2.0
        };
        Stat {
            median,
            min: s.first().copied().unwrap_or(0.0),
            max: s.last().copied().unwrap_or(0.0),
            runs: samples.len(),
        }
    }

    /// Times `f` `runs` times (after one untimed warm-up run).
    pub fn measure<T, E>(runs: usize, mut f: impl FnMut() -> Result<T, E>) -> Result<Stat, E> {
        f()?;
        let mut samples = Vec::with_capacity(runs);
        for _ in 0..runs.max(1) {
            let t = Instant::now();
            let v = f()?;
            samples.push(t.elapsed());
            std::hint::black_box(v);
        }
        Ok(Stat::of(&samples))
    }
}

/// A duration for people: `16 ns`, `0.72 ms`, `1.30 s`.
pub fn human(seconds: f64) -> String {
    if seconds < 1e-6 {
        format!("{:.0} ns", seconds * 1e9)
    } else if seconds < 1e-3 {
        format!("{:.1} µs", seconds * 1e6)
    } else if seconds < 1.0 {
        format!("{:.2} ms", seconds * 1e3)
    } else {
        format!("{seconds:.2} s")
    }
}

/// One line of the report.
#[derive(Clone, Debug)]
pub struct Row {
    /// What was measured: `stable? cup at GOOD`.
    pub name: String,
    /// Its timing, if timed.
    pub stat: Option<Stat>,
    /// What it found: `true`, `pct 0.996`, `3 solutions in 7 candidates`.
    pub result: String,
    /// The target it is held to, if any: `≤ 1 ms`.
    pub target: Option<(f64, String)>,
}

/// Rows in sections.
#[derive(Clone, Debug, Default)]
pub struct Report {
    /// (section title, rows).
    pub sections: Vec<(String, Vec<Row>)>,
    /// Facts about the run: machine, build, GPU.
    pub facts: Vec<(String, String)>,
}

impl Report {
    /// Starts a section.
    pub fn section(&mut self, title: &str) {
        super::progress::note(title);
        self.sections.push((title.to_string(), Vec::new()));
    }

    /// Adds a row to the last section.
    pub fn row(&mut self, name: &str, stat: Option<Stat>, result: impl Into<String>) {
        self.push(Row {
            name: name.to_string(),
            stat,
            result: result.into(),
            target: None,
        });
    }

    /// Adds a row held to a target median of `seconds`.
    pub fn target(&mut self, name: &str, stat: Stat, result: impl Into<String>, seconds: f64) {
        self.push(Row {
            name: name.to_string(),
            stat: Some(stat),
            result: result.into(),
            target: Some((seconds, format!("≤ {}", human(seconds)))),
        });
    }

    fn push(&mut self, r: Row) {
        if self.sections.is_empty() {
            self.section("");
        }
        self.sections.last_mut().expect("a section").1.push(r);
    }

    /// The readable table.
    pub fn table(&self) -> String {
        let mut out = String::new();
        for (k, v) in &self.facts {
            let _ = writeln!(out, "{k}: {v}");
        }
        for (title, rows) in &self.sections {
            let _ = writeln!(out, "\n## {title}\n");
            let width = rows
                .iter()
                .map(|r| r.name.chars().count())
                .max()
                .unwrap_or(0);
            for r in rows {
                let time = r.stat.map_or(String::new(), |s| {
                    format!("{} [{}, {}]", human(s.median), human(s.min), human(s.max))
                });
                let target = r.target.as_ref().map_or(String::new(), |(t, label)| {
                    let ok = r.stat.is_some_and(|s| s.median <= *t);
                    format!("  target {label} {}", if ok { "✓" } else { "✗" })
                });
                let pad = width - r.name.chars().count();
                let _ = writeln!(
                    out,
                    "  {}{}  {:<32} {}{}",
                    r.name,
                    " ".repeat(pad),
                    time,
                    r.result,
                    target
                );
            }
        }
        out
    }

    /// The report as one JSON object.
    pub fn json(&self) -> String {
        let mut out = String::from("{");
        out.push_str("\"facts\":{");
        for (i, (k, v)) in self.facts.iter().enumerate() {
            if i > 0 {
                out.push(',');
            }
            let _ = write!(out, "{}:{}", quote(k), quote(v));
        }
        out.push_str("},\"sections\":[");
        for (i, (title, rows)) in self.sections.iter().enumerate() {
            if i > 0 {
                out.push(',');
            }
            let _ = write!(out, "{{\"title\":{},\"rows\":[", quote(title));
            for (j, r) in rows.iter().enumerate() {
                if j > 0 {
                    out.push(',');
                }
                let _ = write!(
                    out,
                    "{{\"name\":{},\"result\":{}",
                    quote(&r.name),
                    quote(&r.result)
                );
                if let Some(s) = r.stat {
                    let _ = write!(
                        out,
                        ",\"median_s\":{:e},\"min_s\":{:e},\"max_s\":{:e},\"runs\":{}",
                        s.median, s.min, s.max, s.runs
                    );
                }
                if let Some((t, _)) = &r.target {
                    let met = r.stat.is_some_and(|s| s.median <= *t);
                    let _ = write!(out, ",\"target_s\":{t:e},\"met\":{met}");
                }
                out.push('}');
            }
            out.push_str("]}");
        }
        out.push_str("]}");
        out
    }
}

/// A JSON string literal.
pub fn quote(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            c if (c as u32) < 0x20 => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn medians_of_odd_and_even_counts() {
        let ms = |v: &[u64]| {
            v.iter()
                .map(|&x| Duration::from_millis(x))
                .collect::<Vec<_>>()
        };
        let s = Stat::of(&ms(&[5, 1, 3]));
        assert_eq!((s.median, s.min, s.max, s.runs), (0.003, 0.001, 0.005, 3));
        assert_eq!(Stat::of(&ms(&[4, 1, 3, 2])).median, 0.0025);
    }

    #[test]
    fn json_is_escaped_and_targets_are_judged() {
        let mut r = Report::default();
        r.facts.push(("machine".into(), "2 \"cores\"".into()));
        r.section("scene");
        let s = Stat::of(&[Duration::from_micros(500)]);
        r.target("stable?", s, "true", 1e-3);
        r.target("visible?", s, "pct 1.0", 1e-4);
        let j = r.json();
        assert!(j.contains("\"machine\":\"2 \\\"cores\\\"\""), "{j}");
        assert!(
            j.contains("\"met\":true") && j.contains("\"met\":false"),
            "{j}"
        );
        let t = r.table();
        assert!(
            t.contains("target ≤ 1.00 ms ✓") && t.contains("target ≤ 100.0 µs ✗"),
            "{t}"
        );
    }
}
