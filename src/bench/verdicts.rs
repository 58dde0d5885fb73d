//! Every predicate on every candidate (`spatula bench --verdicts SEEDS`): one JSON line per
//! candidate in the format of the PyBullet peer (`../shared/peer/pybullet`), and the
//! agreement with the peer's own file of verdicts, predicate by predicate.
//!
//! Unlike the query, nothing short-circuits: `stable`, `visible` and `reachable` are each
//! evaluated on the world with the cup at the candidate. `reachable` is SCENE.md § 9.3's
//! ([`Query::reachable`]: its targets, the position within 1 cm, the orientation not
//! checked, [`super::query::scene_reach`]); spatula's own `reachable?` (its grasp points and
//! directions, 5 mm and 2.9°) is reported beside it as `reachable_spatula`.

use std::path::Path;

use anyhow::{bail, Context, Result};

use super::query::{Candidates, Query};
use crate::predicates::{self, ReachParams};

/// One candidate's verdicts.
#[derive(Clone, Debug, PartialEq)]
pub struct Verdicts {
    /// The seed of the candidate stream.
    pub seed: u64,
    /// The candidate's index in it.
    pub i: usize,
    /// Where, metres.
    pub x: f64,
    /// Where, metres.
    pub y: f64,
    /// § 9.1.
    pub stable: bool,
    /// How far the cup's origin ended from where it started, metres.
    pub d: f64,
    /// How far it ended turned, radians.
    pub a: f64,
    /// § 9.2.
    pub visible: bool,
    /// The milk's visibility ratio.
    pub ratio: f64,
    /// § 9.3 ([`Query::reachable`]).
    pub reachable: bool,
    /// spatula's default `reachable` (5 mm, 0.05 rad).
    pub reachable_spatula: bool,
}

impl Verdicts {
    /// The JSON line: the peer's keys, then which `reachable` was used and spatula's own.
    pub fn json(&self) -> String {
        format!(
            "{{\"seed\": {}, \"i\": {}, \"x\": {}, \"y\": {}, \"stable\": {}, \"d\": {:.6}, \"a\": {:.6}, \"visible\": {}, \"ratio\": {:.4}, \"reachable\": {}, \"reach\": \"scene\", \"reachable_spatula\": {}}}",
            self.seed,
            self.i,
            self.x,
            self.y,
            self.stable,
            self.d,
            self.a,
            self.visible,
            self.ratio,
            self.reachable,
            self.reachable_spatula
        )
    }
}

/// `0..5` (5 left out), `0,2,4` or `3`: the seeds `--verdicts` takes.
pub fn parse_seeds(s: &str) -> Result<Vec<u64>> {
    let bad = || {
        anyhow::anyhow!(
            "--verdicts takes seeds as a range A..B (B left out, e.g. 0..5), a list such as 0,2,4 or one seed; got `{s}`"
        )
    };
    let number = |t: &str| t.trim().parse::<u64>().map_err(|_| bad());
    let seeds: Vec<u64> = if let Some((a, b)) = s.split_once("..") {
        let (a, b) = (number(a)?, number(b)?);
        if a >= b {
            return Err(bad().context(format!("the range {a}..{b} is empty")));
        }
        (a..b).collect()
    } else {
        s.split(',').map(number).collect::<Result<_>>()?
    };
    Ok(seeds)
}

/// Every predicate on candidate `i` of `seed`, at `(x, y)`.
pub fn check(q: &Query, seed: u64, i: usize, x: f64, y: f64) -> Result<Verdicts> {
    let w = q.place(x, y)?;
    let m = q.cup_motion(&w, &q.stability)?;
    let seen = predicates::visibility_report(&w, &q.camera, "milk", &q.visibility)?;
    Ok(Verdicts {
        seed,
        i,
        x,
        y,
        stable: !m.moved,
        d: m.translation,
        a: m.rotation,
        visible: seen.visible,
        ratio: seen.ratio,
        reachable: q.reachable(&w)?,
        reachable_spatula: predicates::reachable(&w, "pr2", "cup", None, &ReachParams::default())?,
    })
}

/// The first `n` candidates of each seed, every predicate on each.
pub fn verdicts(q: &Query, seeds: &[u64], n: usize) -> Result<Vec<Verdicts>> {
    let mut out = Vec::with_capacity(seeds.len() * n);
    for &seed in seeds {
        for (i, (x, y)) in Candidates::new(seed).take(n).enumerate() {
            out.push(check(q, seed, i, x, y)?);
        }
    }
    Ok(out)
}

/// One line of the peer's file: what it decided for one candidate.
#[derive(Clone, Debug, PartialEq)]
pub struct PeerVerdict {
    /// Seed and index.
    pub key: (u64, usize),
    /// Where.
    pub x: f64,
    /// Where.
    pub y: f64,
    /// Its three verdicts: stable, visible, reachable.
    pub verdicts: [bool; 3],
    /// Its displacement and rotation of the cup, and the milk's ratio (when given).
    pub d: Option<f64>,
    /// See `d`.
    pub a: Option<f64>,
    /// See `d`.
    pub ratio: Option<f64>,
}

/// Reads the peer's JSON lines (lines not starting with `{` are skipped, as its own
/// comparison script does). Each line is a flat object of numbers and booleans.
pub fn read_peer(path: &Path) -> Result<Vec<PeerVerdict>> {
    let text = std::fs::read_to_string(path).with_context(|| {
        format!(
            "cannot read the peer's verdicts {} (one JSON object per line, as ../shared/peer/pybullet/verdicts_v2_seeds0-4.jsonl)",
            path.display()
        )
    })?;
    let mut out = Vec::new();
    for (k, line) in text.lines().enumerate() {
        let line = line.trim();
        if !line.starts_with('{') {
            continue;
        }
        out.push(peer_line(line).with_context(|| format!("{}:{}: {line}", path.display(), k + 1))?);
    }
    Ok(out)
}

fn peer_line(line: &str) -> Result<PeerVerdict> {
    let body = line
        .strip_prefix('{')
        .and_then(|l| l.strip_suffix('}'))
        .context("a line is one JSON object, {...}")?;
    let mut fields: Vec<(String, String)> = Vec::new();
    for part in body.split(',') {
        let (k, v) = part
            .split_once(':')
            .context("each field is \"key\": value")?;
        fields.push((k.trim().trim_matches('"').to_string(), v.trim().to_string()));
    }
    let get = |k: &str| fields.iter().find(|(n, _)| n == k).map(|(_, v)| v.as_str());
    let number = |k: &str| -> Result<f64> {
        get(k)
            .with_context(|| format!("no \"{k}\""))?
            .parse::<f64>()
            .with_context(|| format!("\"{k}\" is not a number"))
    };
    let flag = |k: &str| -> Result<bool> {
        match get(k) {
            Some("true") => Ok(true),
            Some("false") => Ok(false),
            Some(v) => bail!("\"{k}\" is {v}, not true or false"),
            None => bail!("no \"{k}\""),
        }
    };
    let whole = |k: &str| -> Result<u64> {
        let v = number(k)?;
        if v < 0.0 || v.fract() != 0.0 {
            bail!("\"{k}\" is {v}, not a whole number >= 0");
        }
        Ok(v as u64)
    };
    Ok(PeerVerdict {
        key: (whole("seed")?, whole("i")? as usize),
        x: number("x")?,
        y: number("y")?,
        verdicts: [flag("stable")?, flag("visible")?, flag("reachable")?],
        d: number("d").ok(),
        a: number("a").ok(),
        ratio: number("ratio").ok(),
    })
}

/// How far two sets of verdicts agree, over the candidates both have.
#[derive(Clone, Debug, PartialEq)]
pub struct Agreement {
    /// Candidates compared.
    pub compared: usize,
    /// Agreements per predicate (stable, visible, reachable) and on being a solution.
    pub agree: [usize; 4],
    /// Each disagreement: the predicate's name, ours, the peer's.
    pub differences: Vec<(&'static str, Verdicts, PeerVerdict)>,
    /// Over the candidates compared: the mean and largest difference of the milk's ratio.
    pub ratio_difference: (f64, f64),
}

impl Agreement {
    /// Agreement `k` (stable, visible, reachable, solution) as `199/200 (99.5 %)`.
    pub fn share(&self, k: usize) -> String {
        format!(
            "{}/{} ({:.1} %)",
            self.agree[k],
            self.compared,
            100.0 * self.agree[k] as f64 / self.compared as f64
        )
    }
}

/// Compares `mine` with the peer's verdicts; a candidate at another place than the peer's
/// (by more than 10 µm) is an error: the two would not be judging the same thing.
pub fn compare(mine: &[Verdicts], peer: &[PeerVerdict]) -> Result<Agreement> {
    const NAMES: [&str; 3] = ["stable", "visible", "reachable"];
    let mut agree = [0usize; 4];
    let mut differences = Vec::new();
    let (mut sum, mut largest, mut compared) = (0.0, 0.0f64, 0usize);
    for v in mine {
        let Some(p) = peer.iter().find(|p| p.key == (v.seed, v.i)) else {
            continue;
        };
        if (p.x - v.x).abs() > 1e-5 || (p.y - v.y).abs() > 1e-5 {
            bail!(
                "seed {} candidate {}: the peer's is at ({}, {}), ours at ({}, {}): not the same candidates",
                v.seed, v.i, p.x, p.y, v.x, v.y
            );
        }
        compared += 1;
        let ours = [v.stable, v.visible, v.reachable];
        for k in 0..3 {
            if ours[k] == p.verdicts[k] {
                agree[k] += 1;
            } else {
                differences.push((NAMES[k], v.clone(), p.clone()));
            }
        }
        agree[3] += usize::from(ours.iter().all(|&b| b) == p.verdicts.iter().all(|&b| b));
        if let Some(r) = p.ratio {
            sum += (r - v.ratio).abs();
            largest = largest.max((r - v.ratio).abs());
        }
    }
    if compared == 0 {
        bail!("no candidate is in both files: the peer's seeds and indices are not these");
    }
    Ok(Agreement {
        compared,
        agree,
        differences,
        ratio_difference: (sum / compared as f64, largest),
    })
}

/// The peer's file beside the data: `DATA/../../peer/pybullet/verdicts_v2_seeds0-4.jsonl`
/// for `DATA` = `../shared/data/pycram`.
pub fn peer_file(data_dir: &Path) -> Option<std::path::PathBuf> {
    let f = data_dir
        .parent()?
        .parent()?
        .join("peer/pybullet/verdicts_v2_seeds0-4.jsonl");
    f.is_file().then_some(f)
}

/// The report's section: every predicate on the first 40 candidates of seeds 0-4, against
/// the peer's verdicts on the same candidates, each disagreement with both sides' numbers.
pub fn section(report: &mut super::report::Report, q: &Query, data_dir: &Path) -> Result<()> {
    report.section("verdicts against the PyBullet peer (seeds 0-4, 40 candidates each, every predicate; reachable as SCENE.md § 9.3)");
    let Some(file) = peer_file(data_dir) else {
        report.row(
            "agreement",
            None,
            "skipped: no ../shared/peer/pybullet/verdicts_v2_seeds0-4.jsonl",
        );
        return Ok(());
    };
    let mine = verdicts(q, &[0, 1, 2, 3, 4], 40)?;
    let a = compare(&mine, &read_peer(&file)?)?;
    for (k, name) in ["stable", "visible", "reachable", "all three (a solution)"]
        .iter()
        .enumerate()
    {
        report.row(&format!("{name} agrees"), None, a.share(k));
    }
    let spatula = mine.iter().filter(|v| v.reachable_spatula).count();
    let scene = mine.iter().filter(|v| v.reachable).count();
    report.row(
        "reachable: SCENE.md's (1 cm) / spatula's default (5 mm, 2.9°)",
        None,
        format!("{scene} / {spatula} of {}", mine.len()),
    );
    report.row(
        "visibility ratio, |here - peer|",
        None,
        format!(
            "mean {:.4}, largest {:.4}",
            a.ratio_difference.0, a.ratio_difference.1
        ),
    );
    for (name, v, p) in &a.differences {
        let numbers = match *name {
            "stable" => format!(
                "here d {:.4} m a {:.4} rad, peer d {} a {}",
                v.d,
                v.a,
                p.d.map_or("?".into(), |d| format!("{d:.4}")),
                p.a.map_or("?".into(), |a| format!("{a:.4}"))
            ),
            "visible" => format!(
                "ratio here {:.3}, peer {}",
                v.ratio,
                p.ratio.map_or("?".into(), |r| format!("{r:.3}"))
            ),
            _ => format!("spatula's default says {}", v.reachable_spatula),
        };
        report.row(
            &format!(
                "  {name} differs: seed {} #{} ({:.3}, {:.3})",
                v.seed, v.i, v.x, v.y
            ),
            None,
            // They differ, so the peer says the opposite.
            format!("here {}, peer {}; {numbers}", ours(v, name), !ours(v, name)),
        );
    }
    Ok(())
}

fn ours(v: &Verdicts, name: &str) -> bool {
    match name {
        "stable" => v.stable,
        "visible" => v.visible,
        _ => v.reachable,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeds_are_a_range_a_list_or_one() {
        assert_eq!(parse_seeds("0..5").unwrap(), vec![0, 1, 2, 3, 4]);
        assert_eq!(parse_seeds("0,2,4").unwrap(), vec![0, 2, 4]);
        assert_eq!(parse_seeds("7").unwrap(), vec![7]);
        for bad in ["", "a..3", "5..5", "1,,2", "-1"] {
            let e = format!("{:#}", parse_seeds(bad).unwrap_err());
            assert!(e.contains("A..B") && e.contains(&format!("`{bad}`")), "{e}");
        }
    }

    #[test]
    fn the_peers_lines_are_read_and_bad_ones_named() {
        let p = peer_line("{\"seed\": 0, \"i\": 3, \"x\": 1.27106, \"y\": 0.313222, \"stable\": true, \"d\": 7e-06, \"a\": 0.000363, \"visible\": false, \"ratio\": 0.5, \"reachable\": true}").unwrap();
        assert_eq!(p.key, (0, 3));
        assert_eq!(p.verdicts, [true, false, true]);
        assert_eq!(p.d, Some(7e-6));
        let e = format!("{:#}", peer_line("{\"seed\": 0, \"i\": 3}").unwrap_err());
        assert!(e.contains("no \"x\""), "{e}");
        let e = format!(
            "{:#}",
            peer_line("{\"seed\": 0, \"i\": 1, \"x\": 1, \"y\": 1, \"stable\": yes, \"visible\": true, \"reachable\": true}")
                .unwrap_err()
        );
        assert!(e.contains("\"stable\" is yes"), "{e}");
        let missing = read_peer(Path::new("/no/such/peer.jsonl")).unwrap_err();
        assert!(format!("{missing:#}").contains("cannot read the peer's verdicts"));
    }

    #[test]
    fn agreement_counts_each_predicate_and_refuses_other_candidates() {
        let v = |stable, visible, reachable| Verdicts {
            seed: 0,
            i: 0,
            x: 1.3,
            y: 0.5,
            stable,
            d: 0.0,
            a: 0.0,
            visible,
            ratio: 0.95,
            reachable,
            reachable_spatula: reachable,
        };
        let p = |verdicts, x| PeerVerdict {
            key: (0, 0),
            x,
            y: 0.5,
            verdicts,
            d: None,
            a: None,
            ratio: Some(0.9),
        };
        let a = compare(&[v(true, true, false)], &[p([true, false, false], 1.3)]).unwrap();
        assert_eq!(a.agree, [1, 0, 1, 1]);
        assert_eq!(a.differences.len(), 1);
        assert_eq!(a.differences[0].0, "visible");
        assert!((a.ratio_difference.1 - 0.05).abs() < 1e-12);
        assert!(compare(&[v(true, true, true)], &[p([true; 3], 1.4)]).is_err());
    }
}
