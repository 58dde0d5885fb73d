//! `spatula project PLAN --worlds N`: the plan file run once per world, each world its own
//! session (made from a template in milliseconds, the plan compiled once per thread) with
//! its own seed, on all cores; one JSON line per world, and a summary. `--shard K/N` runs
//! every N-th world from the K-th (one slice of a job array); `--merge FILES...`
//! summarises the slices' files together.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use anyhow::{bail, Context, Result};
use spatula::projection::outcome::Run;
use spatula::projection::{world_seed, Outcome, Summary, Verdict};
use spatula::world::World;
use spatula::{CompiledFile, EvalErrorKind, Interrupter, SessionTemplate};

/// How to project.
pub struct Options {
    /// How many worlds the whole run has (every shard).
    pub worlds: usize,
    /// Threads; 0: one per core.
    pub threads: usize,
    /// The slice of the worlds this process projects: (K, N).
    pub shard: (usize, usize),
    /// Where the results go.
    pub out: Option<PathBuf>,
    /// The time limit of one world, seconds (0: none).
    pub time_limit: f64,
    /// Where the plot goes, if one is asked.
    pub plot: Option<PathBuf>,
    /// Each world sandboxed, or with a memory limit.
    pub sandbox: super::SandboxArgs,
}

/// `K/N` with K < N.
pub fn parse_shard(s: &str) -> Result<(usize, usize)> {
    let bad = || {
        anyhow::anyhow!(
            "--shard takes K/N, the K-th of N slices counted from 0 (0/4 ... 3/4), got {s:?}"
        )
    };
    let (k, n) = s.split_once('/').ok_or_else(bad)?;
    let (k, n): (usize, usize) = (
        k.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    if n == 0 || k >= n {
        return Err(bad());
    }
    Ok((k, n))
}

/// What a thread projects its worlds with.
struct Projector<'a> {
    template: &'a SessionTemplate,
    /// The plan compiled once in the template; `None` when it does not compile (each
    /// world then evaluates the file and gets its error).
    compiled: Option<CompiledFile>,
    file: &'a Path,
    time_limit: f64,
    /// `--memory-limit`, for each world's session.
    limits: &'a super::SandboxArgs,
    /// Each world's searches on one thread (the worlds use the cores already).
    one_thread_searches: bool,
    stop: &'a Stop,
}

impl Projector<'_> {
    /// One world: its own session from the thread's template (or from the plan compiled
    /// in it), the world seed set, the plan run, its output dropped. None when Ctrl-C came
    /// before it began or interrupted it.
    fn world(&self, world: usize, seed: u64) -> Option<(Outcome, Option<World>)> {
        let stop = self.stop;
        let start = Instant::now();
        let mut outcome = Outcome::new(world, seed);
        let session = match &self.compiled {
            Some(c) => c.session(seed),
            None => self.template.session(seed),
        };
        let mut session = match session {
            Ok(s) => s,
            Err(e) => {
                outcome.verdict = Verdict::Error;
                outcome.kind = Some("panic".into());
                outcome.message = Some(e.message);
                return Some((outcome, None));
            }
        };
        session.set_world_seed(Some(seed));
        session.discard_output(true);
        // The worlds use the cores already: a search checks its candidates one at a time
        // (the same answers as on many threads, without threads waiting on each other).
        if self.one_thread_searches {
            let _ = session.eval("(set-designator-parameter! 'threads 1)");
        }
        if self.time_limit > 0.0 {
            session.set_time_limit(Some(Duration::from_secs_f64(self.time_limit)));
        }
        // Checked before the threads began: it cannot fail here.
        let _ = self.limits.limit(&mut session);
        let interrupter = session.interrupter();
        stop.running.lock().unwrap().push(interrupter.clone());
        if stop.is_set() {
            // Ctrl-C came while the session was being made.
            stop.finished(&interrupter);
            return None;
        }
        let result = match &self.compiled {
            Some(c) => session.run_compiled(c),
            None => session.eval_file(self.file),
        };
        stop.finished(&interrupter);
        if stop.is_set() && matches!(&result, Err(e) if e.kind == EvalErrorKind::Interrupted) {
            // Ctrl-C ended it: its outcome would be the interruption, not the plan's.
            return None;
        }
        let noted = session.take_unhandled_failure();
        if let Err(e) = result {
            match noted {
                Some(f) if f.kind == "invalid-world" && e.message.contains("invalid world") => {
                    outcome.verdict = Verdict::InvalidWorld;
                    outcome.kind = Some(f.kind);
                    outcome.message = Some(f.message);
                }
                Some(f)
                    if e.message
                        .contains(&format!("unhandled failure: {}", f.kind)) =>
                {
                    outcome.verdict = Verdict::Failure;
                    outcome.kind = Some(f.kind);
                    outcome.message = Some(f.message);
                    outcome.step = f.step;
                    outcome.designator = f.designator;
                    outcome.check = f.check;
                }
                _ => {
                    outcome.verdict = Verdict::Error;
                    outcome.kind = Some(
                        match e.kind {
                            EvalErrorKind::TimedOut => "timeout",
                            EvalErrorKind::MemoryLimit => "memory-limit",
                            EvalErrorKind::Interrupted => "interrupted",
                            EvalErrorKind::Panic => "panic",
                            EvalErrorKind::Io => "unreadable-plan",
                            EvalErrorKind::Scheme => "scheme-error",
                        }
                        .into(),
                    );
                    outcome.message = Some(e.message);
                }
            }
        }
        outcome.candidates = session.candidates_tried();
        let (varied, written) = session.take_varied();
        outcome.varied = varied;
        outcome.seconds = start.elapsed().as_secs_f64();
        Some((outcome, written))
    }
}

/// What Ctrl-C reaches: the flag that stops the threads taking worlds, and the session
/// each thread is projecting a world in.
#[derive(Default)]
struct Stop {
    stopped: AtomicBool,
    running: Mutex<Vec<Interrupter>>,
}

impl Stop {
    fn is_set(&self) -> bool {
        self.stopped.load(Ordering::Relaxed)
    }

    /// No more worlds are taken; the worlds under way stop at their next instruction and
    /// are left out of the results (their outcome would be the interruption, not the
    /// plan's). Runs on Ctrl-C's own thread: it interrupts again until every world under
    /// way has ended, since an interruption that comes just before a world's evaluation
    /// begins is cleared by that beginning.
    fn stop(&self) {
        self.stopped.store(true, Ordering::Relaxed);
        loop {
            let running = self.running.lock().unwrap();
            if running.is_empty() {
                return;
            }
            for i in running.iter() {
                i.interrupt();
            }
            drop(running);
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    fn finished(&self, session: &Interrupter) {
        self.running.lock().unwrap().retain(|i| !i.is(session));
    }
}

/// Projects the worlds of this shard on `threads` threads; each thread makes its own
/// template (an engine serves one thread) and takes the next world not yet taken, so the
/// outcomes are the same for any number of threads. Stops taking worlds once `stop` is set.
fn project_all(
    file: &Path,
    run_seed: u64,
    worlds: &[usize],
    threads: usize,
    time_limit: f64,
    limits: &super::SandboxArgs,
    stop: &Stop,
) -> Result<(Vec<Outcome>, Option<World>)> {
    let next = AtomicUsize::new(0);
    let done: Mutex<Vec<Outcome>> = Mutex::new(Vec::with_capacity(worlds.len()));
    // The belief state as written, from the lowest world that says it (for the plot).
    let written: Mutex<Option<(usize, World)>> = Mutex::new(None);
    let failed: Mutex<Option<String>> = Mutex::new(None);
    std::thread::scope(|scope| {
        for _ in 0..threads {
            scope.spawn(|| {
                let template = match limits.template() {
                    Ok(t) => t,
                    Err(e) => {
                        *failed.lock().unwrap() = Some(e.to_string());
                        return;
                    }
                };
                // The plan compiled once for all the thread's worlds.
                let projector = Projector {
                    template: &template,
                    compiled: template.compile_file(file).ok(),
                    file,
                    time_limit,
                    limits,
                    one_thread_searches: threads > 1,
                    stop,
                };
                loop {
                    let j = next.fetch_add(1, Ordering::Relaxed);
                    if j >= worlds.len() || stop.is_set() {
                        return;
                    }
                    let i = worlds[j];
                    let seed = world_seed(run_seed, i);
                    let Some((o, w)) = projector.world(i, seed) else {
                        return;
                    };
                    if let Some(w) = w {
                        let mut first = written.lock().unwrap();
                        if first.as_ref().is_none_or(|(k, _)| i < *k) {
                            *first = Some((i, w));
                        }
                    }
                    done.lock().unwrap().push(o);
                }
            });
        }
    });
    if let Some(e) = failed.into_inner().unwrap() {
        bail!("cannot start a session: {e}");
    }
    let mut out = done.into_inner().unwrap();
    out.sort_by_key(|o| o.world);
    Ok((out, written.into_inner().unwrap().map(|(_, w)| w)))
}

fn write_results(path: &Path, run: &Run, outcomes: &[Outcome]) -> Result<()> {
    let mut f = std::io::BufWriter::new(
        std::fs::File::create(path)
            .with_context(|| format!("cannot write the results to {}", path.display()))?,
    );
    for o in outcomes {
        writeln!(f, "{}", o.to_json(run))?;
    }
    f.flush()?;
    Ok(())
}

/// `spatula project FILE --worlds N ...`.
pub fn main(file: &Path, seed: u64, options: Options) -> Result<ExitCode> {
    let Options {
        worlds,
        threads,
        shard,
        out,
        time_limit,
        plot,
        sandbox,
    } = options;
    // Refused here, once, rather than in every thread.
    sandbox.sandbox()?;
    sandbox.memory()?;
    if worlds == 0 {
        bail!("--worlds must be 1 or more (how many worlds to project), got 0");
    }
    if !(time_limit.is_finite() && time_limit >= 0.0) {
        bail!("--time-limit must be a number of seconds >= 0 (0: none), got {time_limit}");
    }
    std::fs::metadata(file).with_context(|| format!("cannot read the plan {}", file.display()))?;
    let (k, n) = shard;
    let mine: Vec<usize> = (0..worlds).filter(|i| i % n == k).collect();
    if mine.is_empty() {
        bail!(
            "shard {k}/{n} of {worlds} worlds has none: give --worlds at least {}",
            k + 1
        );
    }
    let threads = match threads {
        0 => std::thread::available_parallelism().map_or(1, |n| n.get()),
        t => t,
    }
    .min(mine.len());
    let out = out.unwrap_or_else(|| {
        PathBuf::from(if n == 1 {
            "projection.jsonl".to_string()
        } else {
            format!("projection-{k}-of-{n}.jsonl")
        })
    });
    let run = Run {
        plan: file.display().to_string(),
        seed,
        worlds,
    };
    let stop = Arc::new(Stop::default());
    {
        let stop = stop.clone();
        let _ = ctrlc::set_handler(move || stop.stop());
    }
    eprintln!(
        "projecting {} of {worlds} worlds of {} on {threads} thread(s) ...",
        mine.len(),
        run.plan
    );
    let start = Instant::now();
    let (outcomes, written) = project_all(file, seed, &mine, threads, time_limit, &sandbox, &stop)?;
    let elapsed = start.elapsed().as_secs_f64();
    write_results(&out, &run, &outcomes)?;
    let interrupted = stop.is_set();
    if interrupted {
        println!(
            "interrupted: {} of {} worlds projected",
            outcomes.len(),
            mine.len()
        );
    }
    let summary = Summary { run, outcomes };
    let text = summary.text();
    // A sandboxed projection's worlds replay sandboxed too.
    if sandbox.sandbox {
        let mut flags = String::from("--sandbox");
        for d in &sandbox.allow_read {
            flags.push_str(&format!(" --allow-read {}", d.display()));
        }
        print!(
            "{}",
            text.replace(": spatula run ", &format!(": spatula run {flags} "))
        );
    } else {
        print!("{text}");
    }
    println!(
        "{:.1} s wall for {} worlds; results in {}",
        elapsed,
        summary.outcomes.len(),
        out.display()
    );
    if let Some(p) = plot {
        spatula::projection::plot::write(&summary, written.as_ref(), &p)
            .with_context(|| format!("cannot write the plot {}", p.display()))?;
        println!("plot in {}", p.display());
    }
    // As a shell expects of a program Ctrl-C ended (128 + SIGINT).
    Ok(if interrupted {
        ExitCode::from(130)
    } else {
        ExitCode::SUCCESS
    })
}

/// `spatula project --merge FILES...`: the summary of slices' results together.
pub fn merge(files: &[PathBuf]) -> Result<ExitCode> {
    let mut run: Option<(Run, PathBuf)> = None;
    let mut outcomes: Vec<(Outcome, PathBuf)> = Vec::new();
    for f in files {
        let text = std::fs::read_to_string(f)
            .with_context(|| format!("cannot read the results file {}", f.display()))?;
        for (n, line) in text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty())
        {
            let (r, o) = Outcome::from_json(line)
                .map_err(|e| anyhow::anyhow!("{}:{}: {e}", f.display(), n + 1))?;
            match &run {
                None => run = Some((r, f.clone())),
                Some((first, from)) if *first != r => bail!(
                    "{} is of another run than {}: {} seed {} ({} worlds) against {} seed {} ({} worlds)",
                    f.display(),
                    from.display(),
                    r.plan,
                    r.seed,
                    r.worlds,
                    first.plan,
                    first.seed,
                    first.worlds
                ),
                Some(_) => {}
            }
            if let Some((_, other)) = outcomes.iter().find(|(x, _)| x.world == o.world) {
                bail!(
                    "world {} is in {} and in {}: a slice given twice?",
                    o.world,
                    other.display(),
                    f.display()
                );
            }
            outcomes.push((o, f.clone()));
        }
    }
    let Some((run, _)) = run else {
        bail!(
            "no results in {}",
            files
                .iter()
                .map(|f| f.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        );
    };
    let mut outcomes: Vec<Outcome> = outcomes.into_iter().map(|(o, _)| o).collect();
    outcomes.sort_by_key(|o| o.world);
    if outcomes.len() < run.worlds {
        println!(
            "{} of the run's {} worlds are in these files (a slice missing?)",
            outcomes.len(),
            run.worlds
        );
    }
    print!("{}", Summary { run, outcomes }.text());
    Ok(ExitCode::SUCCESS)
}
