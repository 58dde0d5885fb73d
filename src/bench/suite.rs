//! Everything `spatula bench` measures, in order: the default kitchen, the benchmark scene
//! of SCENE.md (its predicates at the fixed poses of § 10, verdicts checked) and the query
//! of § 8 over seeds.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use anyhow::{bail, Result};

use super::query::{Query, Verdict, BAD};
use super::report::{human, Report, Stat};
use crate::bench_scene::{FAR, GOOD, OCCLUDING};
use crate::physics::{ContactParams, StabilityParams};
use crate::predicates::{self, BlockingParams, ReachParams, VisibilityParams};
use crate::render::{Backend, Camera, Intrinsics};
use crate::world::{kitchen_world, Pose, World};

/// What to run.
#[derive(Clone, Debug, Default)]
pub struct Options {
    /// Fewer repetitions and seeds: under a minute.
    pub quick: bool,
    /// The real data (`.../pycram`); `None` runs the default scene only.
    pub data_dir: Option<PathBuf>,
    /// Queries of the long-session measurement (resident memory at its start and end);
    /// 0 leaves it out.
    pub session_queries: usize,
    /// The executable whose cold start is measured (the CLI gives its own); `None` leaves
    /// that row out.
    pub spatula: Option<PathBuf>,
}

impl Options {
    fn runs(&self) -> usize {
        if self.quick {
            5
        } else {
            20
        }
    }
}

/// Runs the benchmark. A verdict at a fixed pose that differs from SCENE.md's is an error
/// after the report is complete (the report says which).
pub fn run(options: &Options) -> Result<(Report, Vec<String>)> {
    let mut report = Report::default();
    facts(&mut report);
    // First, so that its memory readings are not those of the scenes loaded later.
    if options.session_queries > 0 {
        long_session(&mut report, options.session_queries)?;
    }
    super::startup::section(&mut report, options.spatula.as_deref(), options.runs())?;
    default_scene(&mut report, options)?;
    super::actions::action_checks(&mut report, options.runs())?;
    let mut mismatches = Vec::new();
    match &options.data_dir {
        Some(dir) => {
            let q = bench_scene(&mut report, options, dir, &mut mismatches)?;
            query(&mut report, options, &q)?;
            scaling(&mut report, options, &q, &mut mismatches)?;
            super::verdicts::section(&mut report, &q, dir)?;
            let n = if options.quick { 100 } else { 500 };
            super::perturbation::section(&mut report, &q, n)?;
            let n = if options.quick { 100 } else { 1000 };
            super::shortcut::section(&mut report, &q, n)?;
        }
        None => report.facts.push((
            "benchmark scene".into(),
            "skipped: no ../shared/data/pycram (set SPATULA_DATA_DIR)".into(),
        )),
    }
    report.section("memory");
    report.row("peak resident memory", None, peak_memory());
    Ok((report, mismatches))
}

fn facts(report: &mut Report) {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown".into());
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    report
        .facts
        .push(("machine".into(), format!("{cores} × {cpu}")));
    report.facts.push((
        "build".into(),
        if cfg!(debug_assertions) {
            "debug (numbers are not representative: install with cargo install --path .)".into()
        } else {
            "release".into()
        },
    ));
    report
        .facts
        .push(("gpu".into(), crate::render::gpu_status()));
}

fn default_scene(report: &mut Report, o: &Options) -> Result<()> {
    report.section("default scene (the default kitchen, spatula's PR2)");
    let w = kitchen_world();
    let runs = o.runs();
    let copy = Stat::measure(runs * 100, || Ok::<_, anyhow::Error>(w.clone()))?;
    report.target("world copy", copy, "", 1e-6);
    let mut k = 0u32;
    let fresh = |k: &mut u32| -> Result<World> {
        *k += 1;
        Ok(w.move_object(
            "plate-1",
            Pose::from_xyz(-0.40, 0.40 + f64::from(*k % 7) * 1e-3, 0.75),
        )?)
    };
    let pairs = Stat::measure(runs, || {
        let w = fresh(&mut k)?;
        Ok::<_, anyhow::Error>(predicates::contact_pairs(&w, &ContactParams::default()).len())
    })?;
    report.row("contact-pairs (new world value)", Some(pairs), "");
    let sp = StabilityParams::default();
    let stable = predicates::stable(&w, "cup-1", &sp)?;
    let st = Stat::measure(runs, || {
        let w = fresh(&mut k)?;
        Ok::<_, anyhow::Error>(predicates::stable(&w, "cup-1", &sp)?)
    })?;
    report.row("stable? cup-1", Some(st), stable.to_string());
    let cam = head_camera(&w)?;
    let vp = VisibilityParams {
        backend: Backend::Cpu,
        ..VisibilityParams::default()
    };
    let vis = predicates::visibility(&w, &cam, "mondamin", &vp)?;
    let vt = Stat::measure(runs, || {
        Ok::<_, anyhow::Error>(predicates::visibility_report(&w, &cam, "mondamin", &vp)?)
    })?;
    report.row(
        "visible? + occluders of mondamin, CPU 160 × 120",
        Some(vt),
        format!("pct {vis:.3}"),
    );
    let rp = ReachParams::default();
    let reach = predicates::reachable(&w, "pr2", "cup-1", None, &rp)?;
    let rt = Stat::measure(runs, || {
        Ok::<_, anyhow::Error>(predicates::reachable(&w, "pr2", "cup-1", None, &rp)?)
    })?;
    report.row("reachable? cup-1", Some(rt), reach.to_string());
    // The paper's Fig. 7 query as a designator, through Scheme and miniKanren.
    let mut s = crate::Session::with_seed(1).map_err(|e| anyhow::anyhow!("{e}"))?;
    s.eval(
        "(define k (kitchen-world))
         (define (fig7) (a location ((on counter) (for cup-1) (visible mondamin) (in-reach cup-1))))
         (define (first) (reference (fig7) k))
         (define (ten) (designator-solutions (fig7) 10))",
    )
    .map_err(|e| anyhow::anyhow!("{e}"))?;
    let cores = crate::designators::resolve::default_threads();
    for (search, threads, label) in [
        (
            "parallel",
            cores,
            format!("parallel search, {cores} threads (the default)"),
        ),
        ("parallel", 1, "parallel search, 1 thread".to_string()),
        (
            "relational",
            1,
            "relational search (miniKanren)".to_string(),
        ),
    ] {
        s.eval(&format!(
            "(set-designator-parameter! 'search '{search}) (set-designator-parameter! 'threads {threads})"
        ))
        .map_err(|e| anyhow::anyhow!("{e}"))?;
        let first =
            Stat::measure(runs, || s.call("first", &[])).map_err(|e| anyhow::anyhow!("{e}"))?;
        report.row(
            &format!("Fig. 7 designator, first solution, {label}"),
            Some(first),
            "",
        );
        let ten = Stat::measure(runs.min(10), || s.call("ten", &[]))
            .map_err(|e| anyhow::anyhow!("{e}"))?;
        report.row(
            &format!("Fig. 7 designator, ten solutions, {label}"),
            Some(ten),
            "",
        );
    }
    Ok(())
}

/// The default robot's head camera, with the session's default intrinsics.
fn head_camera(w: &World) -> Result<Camera> {
    Ok(crate::predicates::robot_camera(
        w,
        "pr2",
        Intrinsics::default(),
    )?)
}

fn bench_scene(
    report: &mut Report,
    o: &Options,
    dir: &std::path::Path,
    mismatches: &mut Vec<String>,
) -> Result<Query> {
    report.section("benchmark scene (SCENE.md: the real kitchen, the real PR2, real meshes)");
    let runs = o.runs();
    let t = Instant::now();
    let q = Query::on_bench_scene(dir)?;
    report.row(
        "loading the scene (URDFs, meshes, 2 s of settling), cold",
        Some(Stat::of(&[t.elapsed()])),
        "",
    );
    let copy = Stat::measure(runs * 100, || Ok::<_, anyhow::Error>(q.world.clone()))?;
    report.target("world copy", copy, "", 1e-6);
    let at = |p: [f64; 3]| q.place(p[0], p[1]);
    let good = at(GOOD)?;
    // Contacts in the base state, where the cup has settled at GOOD (§ 12.3).
    let base = &q.world;
    let cp = ContactParams::default();
    let c = predicates::contact(base, "cup", "sink_area", &cp)?;
    let ct = Stat::measure(runs, || {
        Ok::<_, anyhow::Error>(predicates::contact(base, "cup", "sink_area", &cp)?)
    })?;
    report.row(
        "contact cup sink_area (settled at GOOD)",
        Some(ct),
        c.to_string(),
    );
    let list = predicates::contacts(base, "cup", &cp)?;
    let lt = Stat::measure(runs, || {
        Ok::<_, anyhow::Error>(predicates::contacts(base, "cup", &cp)?)
    })?;
    report.row(
        "contacts of the cup (settled at GOOD)",
        Some(lt),
        format!("{list:?}"),
    );
    expect(
        mismatches,
        "contacts of the cup at GOOD are sink_area",
        list == ["sink_area"],
    );

    // stable: a new world value each run, so nothing is reused from an earlier check.
    let mut k = 0u32;
    let mut stable_at = |p: [f64; 3]| -> Result<(Stat, bool, f64, f64)> {
        let mut verdict = true;
        let mut motion = (0.0, 0.0);
        let s = Stat::measure(runs, || {
            k += 1;
            let w = q.place(p[0] + f64::from(k % 3) * 1e-9, p[1])?;
            let m = q.cup_motion(&w, &q.stability)?;
            verdict = !m.moved;
            motion = (m.translation, m.rotation);
            Ok::<_, anyhow::Error>(())
        })?;
        Ok((s, verdict, motion.0, motion.1))
    };
    let (s, v, d, a) = stable_at(GOOD)?;
    report.target(
        "stable? cup at GOOD",
        s,
        format!("{v} (moved {d:.4} m, {a:.4} rad)"),
        1e-3,
    );
    expect(mismatches, "stable at GOOD", v);
    let (s, v, d, a) = stable_at(BAD)?;
    report.row(
        "stable? cup at BAD",
        Some(s),
        format!("{v} (moved {d:.3} m, {a:.3} rad)"),
    );
    expect(mismatches, "unstable at BAD", !v);
    let occluding = at(OCCLUDING)?;
    for (backend, label) in [(Backend::Cpu, "CPU"), (Backend::Gpu, "GPU")] {
        let vp = VisibilityParams {
            backend,
            ..q.visibility
        };
        let first = predicates::visibility_report(&good, &q.camera, "milk", &vp);
        let Ok(g) = first else {
            report.row(
                &format!("visible? + occluders, {label}"),
                None,
                format!("skipped: {}", first.unwrap_err()),
            );
            continue;
        };
        let st = Stat::measure(runs, || {
            Ok::<_, anyhow::Error>(predicates::visibility_report(
                &good, &q.camera, "milk", &vp,
            )?)
        })?;
        let name = format!("visible? + occluders of the milk at GOOD, {label} 320 × 200");
        let result = format!("pct {:.3}, {} px", g.ratio, g.visible_pixels);
        if backend == Backend::Cpu {
            report.target(&name, st, result, 5e-4);
        } else {
            report.row(&name, Some(st), result);
        }
        let oc = predicates::visibility_report(&occluding, &q.camera, "milk", &vp)?;
        let st = Stat::measure(runs, || {
            Ok::<_, anyhow::Error>(predicates::visibility_report(
                &occluding, &q.camera, "milk", &vp,
            )?)
        })?;
        let occluders: Vec<&str> = oc.occluders.iter().map(|(n, _)| n.as_str()).collect();
        let name = format!("... with the cup at OCCLUDING, {label}");
        let result = format!("pct {:.3}, occluders {occluders:?}", oc.ratio);
        if backend == Backend::Cpu {
            report.target(&name, st, result, 5e-4);
        } else {
            report.row(&name, Some(st), result);
        }
        expect(mismatches, &format!("visible at GOOD ({label})"), g.visible);
        expect(
            mismatches,
            &format!("hidden at OCCLUDING by the cup ({label})"),
            !oc.visible && occluders.first() == Some(&"cup"),
        );
    }
    let reach_at = |p: [f64; 3]| -> Result<(Stat, bool)> {
        let w = q.place(p[0], p[1])?;
        let v = q.reachable(&w)?;
        let s = Stat::measure(runs, || q.reachable(&w))?;
        Ok((s, v))
    };
    let (s, v) = reach_at(GOOD)?;
    report.target("reachable? cup at GOOD", s, v.to_string(), 5e-4);
    expect(mismatches, "reachable at GOOD", v);
    let (s, v) = reach_at(OCCLUDING)?;
    report.row("reachable? cup at OCCLUDING", Some(s), v.to_string());
    expect(mismatches, "reachable at OCCLUDING", v);
    let (s, v) = reach_at(FAR)?;
    report.row(
        "reachable? cup at FAR (every attempt fails)",
        Some(s),
        v.to_string(),
    );
    expect(mismatches, "unreachable at FAR", !v);
    let far = at(FAR)?;
    expect(
        mismatches,
        "stable at FAR",
        predicates::stable(&far, "cup", &q.stability)?,
    );
    expect(
        mismatches,
        "visible at FAR",
        predicates::visible(&far, &q.camera, "milk", &q.visibility)?,
    );
    expect(
        mismatches,
        "stable at OCCLUDING",
        predicates::stable(&occluding, "cup", &q.stability)?,
    );
    let bp = BlockingParams::default();
    let b = predicates::blocking(&good, "pr2", "cup", &bp)?;
    let bt = Stat::measure(runs, || {
        Ok::<_, anyhow::Error>(predicates::blocking(&good, "pr2", "cup", &bp)?)
    })?;
    report.row("blocking of the cup at GOOD", Some(bt), format!("{b:?}"));
    report.row(
        "verdicts at SCENE.md § 10's poses",
        None,
        if mismatches.is_empty() {
            "all as the file states".to_string()
        } else {
            format!("DIFFER: {}", mismatches.join("; "))
        },
    );
    Ok(q)
}

fn expect(mismatches: &mut Vec<String>, what: &str, ok: bool) {
    if !ok {
        mismatches.push(what.to_string());
    }
}

fn query(report: &mut Report, o: &Options, q: &Query) -> Result<()> {
    report.section("the query of SCENE.md § 8: stable, then visible, then reachable");
    let cores = crate::designators::resolve::default_threads();
    let seeds: u64 = if o.quick { 5 } else { 20 };
    let ten_seeds: u64 = if o.quick { 2 } else { 5 };
    let mut medians = Vec::new();
    for threads in [1, cores] {
        if threads == 1 && cores == 1 {
            continue;
        }
        let first = runs(q, seeds, 1, threads)?;
        let ten = runs(q, ten_seeds, 10, threads)?;
        if threads > 1 {
            let serial = runs(q, ten_seeds, 10, 1)?;
            for (seed, (a, b)) in serial.iter().zip(&ten).enumerate() {
                let at = |r: &super::query::Run| -> Vec<_> {
                    r.checked.iter().map(|c| (c.at, c.verdict)).collect()
                };
                if at(a) != at(b) {
                    bail!("seed {seed}: {threads} threads checked other candidates or gave other verdicts than 1");
                }
            }
        }
        let on = if threads == 1 {
            "1 thread".to_string()
        } else {
            format!("{threads} threads")
        };
        let totals: Vec<Duration> = first.iter().map(|r| r.total).collect();
        let mut tried: Vec<usize> = first.iter().map(|r| r.checked.len()).collect();
        tried.sort_unstable();
        let first_stat = Stat::of(&totals);
        report.target(
            &format!("first solution, seeds 0..{}, {on}", seeds - 1),
            first_stat,
            format!(
                "candidates tried: median {}, max {}",
                tried[tried.len() / 2],
                tried.last().copied().unwrap_or(0)
            ),
            5e-3,
        );
        let totals: Vec<Duration> = ten.iter().map(|r| r.total).collect();
        let mut rejected = [0usize; 3];
        let mut time = [Duration::ZERO; 3];
        for r in &ten {
            for (a, b) in rejected.iter_mut().zip(r.rejected()) {
                *a += b;
            }
            for (a, b) in time.iter_mut().zip(r.predicate_time()) {
                *a += b;
            }
        }
        let checked: usize = ten.iter().map(|r| r.checked.len()).sum();
        let ten_stat = Stat::of(&totals);
        report.target(
            &format!("ten solutions, seeds 0..{}, {on}", ten_seeds - 1),
            ten_stat,
            format!(
                "{checked} candidates; rejected by stable {}, visible {}, reachable {}",
                rejected[0], rejected[1], rejected[2]
            ),
            5e-2,
        );
        report.row(
            "... time in each predicate",
            None,
            format!(
                "stable {}, visible {}, reachable {}",
                human(time[0].as_secs_f64()),
                human(time[1].as_secs_f64()),
                human(time[2].as_secs_f64())
            ),
        );
        medians.push((first_stat.median, ten_stat.median));
    }
    if let [(f1, t1), (fn_, tn)] = medians[..] {
        report.row(
            &format!("speed-up on {cores} threads (same answers as 1)"),
            None,
            format!(
                "first solution {:.2}×, ten solutions {:.2}×",
                f1 / fn_,
                t1 / tn
            ),
        );
    }
    // Seed 0's first 40 candidates, every conjunct checked (SCENE.md § 12.7 compares these).
    let mut shares = [0usize; 3];
    let mut solutions = 0;
    for (x, y) in super::query::Candidates::new(0).take(40) {
        let w = q.place(x, y)?;
        let s = predicates::stable(&w, "cup", &q.stability)?;
        let v = predicates::visible(&w, &q.camera, "milk", &q.visibility)?;
        let r = q.reachable(&w)?;
        shares[0] += usize::from(!s);
        shares[1] += usize::from(!v);
        shares[2] += usize::from(!r);
        solutions += usize::from(s && v && r);
    }
    report.row(
        "seed 0, first 40 candidates, no short-circuit",
        None,
        format!(
            "{}/40 unstable, {}/40 hidden, {}/40 unreachable, {solutions} solutions (SCENE.md: 6, 7, 12, 19)",
            shares[0], shares[1], shares[2]
        ),
    );
    let (x, y) = q_first(0);
    let first = q.check(x, y)?;
    report.row(
        "seed 0's first candidate",
        None,
        format!(
            "{} (SCENE.md: a solution)",
            if first.verdict == Verdict::Solution {
                "a solution"
            } else {
                "not a solution"
            }
        ),
    );
    Ok(())
}

/// The query on the benchmark scene with clutter it does not touch: 10, 50 and 200
/// objects besides the kitchen and the robot. Each check gets a new world value (as each
/// candidate does), so per-world caches are rebuilt every time.
fn scaling(
    report: &mut Report,
    o: &Options,
    q: &Query,
    mismatches: &mut Vec<String>,
) -> Result<()> {
    report
        .section("scaling: the same query with 10, 50 and 200 objects (cylinders off the counter)");
    let cores = crate::designators::resolve::default_threads();
    let runs = o.runs();
    let reference = q.run_on(0, 10, 10_000, cores)?;
    let answers =
        |r: &super::query::Run| -> Vec<_> { r.checked.iter().map(|c| (c.at, c.verdict)).collect() };
    for n in [10, 50, 200] {
        let t = Instant::now();
        let world = crate::bench_scene::cluttered(&q.world, n, 1)?;
        let built = t.elapsed();
        let qn = Query { world, ..q.clone() };
        let mut k = 0u32;
        let mut fresh = || {
            k += 1;
            qn.place(GOOD[0] + f64::from(k % 3) * 1e-9, GOOD[1])
        };
        let st = Stat::measure(runs, || {
            Ok::<_, anyhow::Error>(predicates::stable(&fresh()?, "cup", &qn.stability)?)
        })?;
        let vt = Stat::measure(runs, || {
            Ok::<_, anyhow::Error>(predicates::visibility_report(
                &fresh()?,
                &qn.camera,
                "milk",
                &qn.visibility,
            )?)
        })?;
        let run = qn.run_on(0, 10, 10_000, cores)?;
        let same = answers(&run) == answers(&reference);
        if !same {
            mismatches.push(format!(
                "with {n} objects the query gave other answers than without the clutter"
            ));
        }
        let objects = qn.world.len();
        report.row(
            &format!("{n} objects: stable? cup at GOOD"),
            Some(st),
            format!(
                "{objects} objects in the world, built in {}",
                human(built.as_secs_f64())
            ),
        );
        report.row(
            &format!("{n} objects: visible? + occluders at GOOD"),
            Some(vt),
            "",
        );
        let per = run.total.as_secs_f64() / 10.0;
        report.row(
            &format!("{n} objects: time per solution (ten, seed 0, {cores} threads)"),
            None,
            format!(
                "{} ({} candidates; {})",
                human(per),
                run.checked.len(),
                if same {
                    "the answers without the clutter"
                } else {
                    "OTHER answers than without the clutter"
                }
            ),
        );
    }
    Ok(())
}

/// The first `n` solutions of seeds `0..seeds` on `threads` threads.
fn runs(q: &Query, seeds: u64, n: usize, threads: usize) -> Result<Vec<super::query::Run>> {
    (0..seeds)
        .map(|seed| {
            let r = q.run_on(seed, n, 10_000, threads)?;
            if r.solutions().len() < n {
                bail!("seed {seed}: fewer than {n} solutions in 10000 candidates");
            }
            let [s, v, re] = r.rejected();
            super::progress::note(&format!(
                "query, {n} solution(s) on {threads} thread(s): seed {}/{seeds}, {} tried, rejected {s} unstable, {v} not visible, {re} unreachable",
                seed + 1,
                r.checked.len()
            ));
            Ok(r)
        })
        .collect()
}

fn q_first(seed: u64) -> (f64, f64) {
    super::query::Candidates::new(seed)
        .next()
        .expect("an endless stream")
}

/// One session answering `n` queries in turn, each a line evaluated as the REPL does — the Fig. 7 designator's first solution, a
/// `stable?`, a `visible?` and a `reachable?` in a world with the cup moved, a failed call
/// — with resident memory read at the start, after a tenth, and at the end.
fn long_session(report: &mut Report, n: usize) -> Result<()> {
    report.section(&format!(
        "a long session: {n} queries in one Scheme session"
    ));
    let mut s = crate::Session::with_seed(3).map_err(|e| anyhow::anyhow!("{e}"))?;
    s.eval(
        "(define k (kitchen-world))
         (define cam (camera-at-link k 'pr2 'wide_stereo_optical_frame))
         (define (query i)
           (let ((w (assert-pose k 'cup-1 (make-pose (+ 1.25 (* 0.001 (modulo i 50))) 0.55 0.9001))))
             (case (modulo i 5)
               ((0) (reference (a location ((on counter) (for cup-1) (visible mondamin) (in-reach cup-1))) k))
               ((1) (stable? w 'cup-1))
               ((2) (visible? w cam 'mondamin))
               ((3) (reachable? w 'pr2 'cup-1))
               (else (with-handler (lambda (e) 'refused) (pose w 'mgu))))))",
    )
    .map_err(|e| anyhow::anyhow!("{e}"))?;
    let rss = || resident_kb().unwrap_or(0);
    let t = Instant::now();
    let mut at_tenth = 0;
    let start = rss();
    for i in 0..n {
        // Each query is a new line of source, as in the REPL.
        s.eval(&format!("(query {i})"))
            .map_err(|e| anyhow::anyhow!("query {i}: {e}"))?;
        if i + 1 == n / 10 {
            at_tenth = rss();
        }
        if (i + 1) % 100 == 0 {
            super::progress::note(&format!("long session: query {}/{n}", i + 1));
        }
    }
    let end = rss();
    let total = t.elapsed();
    report.row(
        "resident memory: start / after a tenth / end",
        None,
        format!(
            "{start} kB / {at_tenth} kB / {end} kB (growth after the first tenth: {} kB)",
            end as i64 - at_tenth as i64
        ),
    );
    report.row(
        "time per query",
        None,
        format!(
            "{} ({} in all)",
            human(total.as_secs_f64() / n as f64),
            human(total.as_secs_f64())
        ),
    );
    Ok(())
}

/// Resident memory of this process now (`VmRSS`), kB.
fn resident_kb() -> Option<u64> {
    std::fs::read_to_string("/proc/self/status")
        .ok()?
        .lines()
        .find(|l| l.starts_with("VmRSS"))?
        .split_whitespace()
        .nth(1)?
        .parse()
        .ok()
}

/// Peak resident memory of this process (`VmHWM`), or "unknown".
fn peak_memory() -> String {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM"))
                .map(|l| l.trim_start_matches("VmHWM:").trim().to_string())
        })
        .unwrap_or_else(|| "unknown".into())
}
