//! The `spatula` command: `repl`, `run FILE`, `project FILE`, `render FILE`, `test [PATH]`,
//! `bench`, `check-urdf PATH...`. A thin layer over
//! [`spatula::Session`].

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod cli;

/// Counting allocations makes memory limits possible (`--memory-limit`, the sandbox's).
#[global_allocator]
static ALLOCATOR: spatula::memory::CountingAllocator = spatula::memory::CountingAllocator;

/// spatula: choose the parameters of robot actions so that they have the right effects.
#[derive(Parser)]
#[command(version, about)]
struct Args {
    /// Seed of every sampler, so that answers are reproducible.
    #[arg(long, global = true, default_value_t = 0)]
    seed: u64,
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Interactive Scheme session (the default).
    Repl {
        #[command(flatten)]
        sandbox: cli::SandboxArgs,
    },
    /// Evaluate a Scheme file; exits non-zero with a located message on error.
    Run {
        /// The file to run, e.g. plans/mug-on-plate.scm (`-`: standard input).
        file: PathBuf,
        /// Write a picture of the robot's view after every plan step into this folder.
        #[arg(long, value_name = "DIR")]
        render: Option<PathBuf>,
        /// Stop the run after this many seconds with a timeout error (0: no limit).
        #[arg(long, value_name = "SECONDS", default_value_t = 600.0)]
        time_limit: f64,
        /// Print every decision of every designator search: each candidate, the check
        /// that turned it down, each solution and each give-up.
        #[arg(long)]
        trace: bool,
        /// No progress bar (there is one, on standard error, while a designator's search
        /// takes more than 0.3 s and standard error is a terminal).
        #[arg(long)]
        no_progress: bool,
        /// Replay world K of `spatula project`: `(vary ...)` varies the belief state as
        /// that world has it, and every sampler is seeded by K (instead of --seed).
        #[arg(long, value_name = "K")]
        world_seed: Option<u64>,
        #[command(flatten)]
        sandbox: cli::SandboxArgs,
    },
    /// Project a plan file over many worlds, its belief state varied as its `(vary ...)`
    /// says: one JSON line per world (success, or the failure: kind, message, plan step,
    /// designator, the check that turned its last candidate down), and a summary with the
    /// success rate, failures by kind, step and check, and how to replay one. Ctrl-C
    /// interrupts the worlds under way and gives the summary of those done (exit 130).
    Project {
        /// The plan file, e.g. plans/pancake.scm (not with --merge).
        #[arg(required_unless_present = "merge")]
        file: Option<PathBuf>,
        /// How many worlds the run has (every shard together).
        #[arg(long, value_name = "N", default_value_t = 100)]
        worlds: usize,
        /// Threads projecting worlds (0: one per core).
        #[arg(long, value_name = "T", default_value_t = 0)]
        threads: usize,
        /// Project only slice K of N (every N-th world from the K-th; K from 0), for a
        /// job array: --shard $SLURM_ARRAY_TASK_ID/64.
        #[arg(long, value_name = "K/N")]
        shard: Option<String>,
        /// Where the JSON lines go (default: projection.jsonl, or projection-K-of-N.jsonl
        /// for a shard).
        #[arg(long, value_name = "FILE")]
        out: Option<PathBuf>,
        /// Stop a world after this many seconds: its outcome is a timeout (0: no limit).
        #[arg(long, value_name = "SECONDS", default_value_t = 600.0)]
        time_limit: f64,
        /// Also draw the success rate against each varied quantity (binned, with 95 %
        /// intervals) and the scene from above with the varied objects' starts coloured by
        /// outcome, into this PNG.
        #[arg(long, value_name = "FILE.png")]
        plot: Option<PathBuf>,
        /// Instead: the summary of these results files (the shards of one run) together.
        #[arg(long, value_name = "FILES", num_args = 1.., conflicts_with_all = ["file", "shard", "out"])]
        merge: Vec<PathBuf>,
        #[command(flatten)]
        sandbox: cli::SandboxArgs,
    },
    /// Measure the paper's query on the benchmark scene (../shared/bench/SCENE.md) and the
    /// default kitchen; prints a table and JSON.
    Bench {
        /// Fewer repetitions and seeds: under a minute.
        #[arg(long)]
        quick: bool,
        /// Write the JSON to this file instead of printing it.
        #[arg(long, value_name = "FILE")]
        json: Option<PathBuf>,
        /// Also answer this many queries in one session and report its resident memory
        /// at the start and the end (e.g. 10000).
        #[arg(long, value_name = "QUERIES", default_value_t = 0)]
        session: usize,
        /// Instead: every predicate on every candidate of these seeds (0..5, 0,2,4 or 3),
        /// one JSON line each in the PyBullet peer's format, and the agreement with the
        /// peer's file (on standard error) when ../shared/peer/pybullet has it.
        #[arg(long, value_name = "SEEDS")]
        verdicts: Option<String>,
        /// Candidates per seed for --verdicts.
        #[arg(long, value_name = "N", default_value_t = 40)]
        candidates: usize,
    },
    /// Pictures of a scene file: the robot's view, from above, the ID image, and the
    /// costmap of every designator it resolves.
    Render {
        /// The Scheme file, e.g. plans/breakfast-scene.scm.
        file: PathBuf,
        /// The folder the pictures go into (made if missing).
        #[arg(long, value_name = "DIR", default_value = "spatula-pictures")]
        out: PathBuf,
    },
    /// Load every URDF under the paths (files or folders) and print one line per file:
    /// ok, warn (what was tolerated) or error (why it was refused), then a total.
    CheckUrdf {
        /// URDF files or folders searched for them.
        #[arg(required = true)]
        paths: Vec<PathBuf>,
        /// Print every warning of a file, not just the first.
        #[arg(long)]
        warnings: bool,
    },
    /// Run Scheme unit tests written with (test name expr expected).
    Test {
        /// A .scm file or a folder searched for .scm files.
        #[arg(default_value = "tests/scheme")]
        path: PathBuf,
    },
}

fn main() -> ExitCode {
    // A panic spatula catches (a reader library's, Steel's) becomes an error message of
    // its own: say nothing here. Any other is a bug: one line instead of a backtrace.
    std::panic::set_hook(Box::new(|info| {
        if !spatula::panics::is_caught() {
            eprintln!("spatula: internal error: {info}");
        }
    }));
    let args = Args::parse();
    let command = args.command.unwrap_or(Command::Repl {
        sandbox: cli::SandboxArgs::default(),
    });
    let result = match command {
        Command::Repl { sandbox } => cli::repl::main(args.seed, &sandbox),
        Command::Run {
            file,
            render,
            time_limit,
            trace,
            no_progress,
            world_seed,
            sandbox,
        } => cli::run::main(
            &file,
            args.seed,
            cli::run::Options {
                render: render.as_deref(),
                time_limit,
                trace,
                progress: cli::progress::wanted(no_progress),
                world_seed,
                sandbox,
            },
        ),
        Command::Project { merge, .. } if !merge.is_empty() => cli::project::merge(&merge),
        Command::Project {
            file,
            worlds,
            threads,
            shard,
            out,
            time_limit,
            plot,
            sandbox,
            ..
        } => (|| {
            let shard = match shard {
                Some(s) => cli::project::parse_shard(&s)?,
                None => (0, 1),
            };
            let file = file.expect("clap requires the plan without --merge");
            cli::project::main(
                &file,
                args.seed,
                cli::project::Options {
                    worlds,
                    threads,
                    shard,
                    out,
                    time_limit,
                    plot,
                    sandbox,
                },
            )
        })(),
        Command::Render { file, out } => cli::render::main(&file, &out, args.seed),
        Command::Test { path } => cli::test::main(&path, args.seed),
        Command::CheckUrdf { paths, warnings } => cli::check_urdf::main(&paths, warnings),
        Command::Bench {
            verdicts: Some(seeds),
            candidates,
            ..
        } => cli::bench::verdicts(&seeds, candidates),
        Command::Bench {
            quick,
            json,
            session,
            ..
        } => cli::bench::main(quick, json.as_deref(), session),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("spatula: {e:#}");
            ExitCode::from(2)
        }
    }
}
