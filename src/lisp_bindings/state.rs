//! Per-session state that Scheme functions share: the REPL's belief world, physics
//! parameters and the seed stream. One per [`Session`](super::Session); engines on other
//! threads have their own.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, MutexGuard, Weak};
use std::time::Instant;

use crate::world::{kitchen_world, World};

/// The mutable part of a session. Worlds inside it are immutable values; "changing the
/// current world" replaces the value.
#[derive(Clone, Debug)]
pub struct SessionState {
    /// The belief state of `(current-world)`; starts as `(kitchen-world)`.
    pub current_world: World,
    /// The parameters every check uses: stability and contact (`stable?`, `contact?`),
    /// reaching (`reachable?`, `blocking`, `ik`), `blocking`'s IK solutions, the camera's
    /// default intrinsics, visibility; location designators check with the same.
    pub checks: crate::designators::Checks,
    /// Directories searched for `package://` meshes before the environment variables.
    pub package_path: Vec<std::path::PathBuf>,
    /// The session seed (`--seed N`).
    pub seed: u64,
    /// How many seeds `(next-seed!)` has handed out since the seed was set.
    pub seeds_drawn: u64,
    /// Set by an interrupt (Ctrl-C) or an overdue deadline: long computations in Rust (a
    /// designator's search) stop at their next check. Cleared when an evaluation ends.
    pub stop: Arc<AtomicBool>,
    /// The deadlines of the evaluation under way: its time limit, then each enclosing
    /// `with-timeout`, innermost last.
    pub deadlines: Vec<Deadline>,
    /// Why the watchdog stopped the evaluation, when it did.
    pub stopped_because: Option<Stopped>,
    /// Whether an evaluation is under way (the watchdog looks only then).
    pub evaluating: bool,
    /// What the evaluation under way allocated and still holds (counted only when the
    /// program's allocator counts, [`crate::memory`]).
    pub memory: crate::memory::Meter,
    /// The memory limit of the evaluation under way, bytes.
    pub memory_limit: Option<u64>,
    /// Print each decision of every designator search (`spatula run --trace`).
    pub trace_search: bool,
    /// Where designator searches report how far they got, when something displays it.
    pub progress: Option<Arc<Mutex<crate::designators::SearchProgress>>>,
    /// When recording (`spatula render`), the costmap of every location search, in order.
    pub recorded_costmaps: Option<crate::designators::CostmapRecord>,
    /// URDF files whose warnings were already reported in this session.
    pub urdfs_reported: std::collections::HashSet<std::path::PathBuf>,
    /// Warnings not yet shown: one line per file (`FILE: N warnings`) and its warnings,
    /// taken by the REPL and `spatula run` after each evaluation ([`super::Session::take_notices`]).
    pub notices: Vec<String>,
    /// Print notices on standard error as they arise instead of keeping them (the REPL,
    /// `spatula run`).
    pub notices_to_stderr: bool,
    /// Line and column of the top-level form of the file being evaluated that runs now
    /// (`eval_file`), to place errors raised inside the libraries.
    pub user_form: Option<(usize, usize)>,
    /// The seed of the world `(vary ...)` makes (`spatula run --world-seed K`, or world K of
    /// `spatula project`); `None`: the world as written.
    pub world_seed: Option<u64>,
    /// The failure a `top-level` plan ended with, unhandled, last.
    pub unhandled: Option<UnhandledFailure>,
    /// Designator candidates drawn in this session, over every search.
    pub candidates_tried: u64,
    /// What `vary` drew in this session, and the world it varied.
    pub varied: crate::projection::variation::Varied,
    /// The world `vary` was given last (the belief state as written).
    pub varied_from: Option<World>,
    /// Drop what the session's programs print instead of writing it to standard output
    /// (`spatula project`: thousands of worlds).
    pub discard_output: bool,
    /// What a sandboxed session may read ([`super::Session::sandboxed`]); `None` for an
    /// ordinary session.
    pub sandbox: Option<Arc<super::sandbox::Sandbox>>,
}

/// Why the watchdog stopped an evaluation: its message and the error kind it gives.
#[derive(Clone, Debug, PartialEq)]
pub struct Stopped {
    /// What the error says.
    pub message: String,
    /// [`super::EvalErrorKind::TimedOut`] or [`super::EvalErrorKind::MemoryLimit`].
    pub kind: super::EvalErrorKind,
}

/// A failure no handler took: what `spatula project` reports of a world whose plan failed.
#[derive(Clone, Debug, PartialEq)]
pub struct UnhandledFailure {
    /// Its kind: `location-not-found`, `manipulation-failure`, ...
    pub kind: String,
    /// Its message.
    pub message: String,
    /// The plan step it happened in (`step 18: (an action ...)`).
    pub step: Option<String>,
    /// The designator it is about, as written.
    pub designator: Option<String>,
    /// For a location designator whose search gave up: the check its last candidate failed.
    pub check: Option<String>,
}

/// The message of the first of `deadlines` already past, if one is.
fn passed(deadlines: &[Deadline]) -> Option<String> {
    let now = Instant::now();
    deadlines
        .iter()
        .find(|d| now >= d.at)
        .map(Deadline::message)
}

/// A point in time an evaluation (or part of it) must be done by.
#[derive(Clone, Debug)]
pub struct Deadline {
    /// When.
    pub at: Instant,
    /// The limit it came from, seconds.
    pub seconds: f64,
    /// `with-timeout`, or the evaluation's time limit.
    pub what: DeadlineKind,
}

/// Where a deadline comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DeadlineKind {
    /// The session's time limit for one evaluation (`spatula run --time-limit`).
    TimeLimit,
    /// A `(with-timeout seconds expr)` form.
    WithTimeout,
}

impl Deadline {
    /// The message of an evaluation stopped by this deadline.
    pub fn message(&self) -> String {
        match self.what {
            DeadlineKind::TimeLimit => format!(
                "timeout: the evaluation ran past its time limit of {} s (spatula run --time-limit)",
                self.seconds
            ),
            DeadlineKind::WithTimeout => {
                format!("timeout: (with-timeout {} ...) ran past its limit", self.seconds)
            }
        }
    }
}

impl SessionState {
    /// A fresh state with the given seed.
    pub fn new(seed: u64) -> Self {
        SessionState {
            current_world: kitchen_world(),
            checks: crate::designators::Checks::default(),
            package_path: Vec::new(),
            seed,
            seeds_drawn: 0,
            stop: Arc::new(AtomicBool::new(false)),
            deadlines: Vec::new(),
            stopped_because: None,
            evaluating: false,
            memory: crate::memory::Meter::new(),
            memory_limit: None,
            recorded_costmaps: None,
            trace_search: false,
            progress: None,
            urdfs_reported: Default::default(),
            notices: Vec::new(),
            notices_to_stderr: false,
            user_form: None,
            world_seed: None,
            unhandled: None,
            candidates_tried: 0,
            varied: Default::default(),
            varied_from: None,
            discard_output: false,
            sandbox: None,
        }
    }

    /// Why the evaluation must stop now, if it must: interrupted, or past a deadline.
    pub fn overdue(&self) -> Option<String> {
        if self.stop.load(Ordering::Relaxed) {
            return Some(
                self.stopped_because
                    .as_ref()
                    .map_or_else(|| "interrupted".to_string(), |s| s.message.clone()),
            );
        }
        passed(&self.deadlines)
    }

    /// A check that long computations call from any thread: `Some(why)` once they must
    /// stop. It sees the deadlines of this moment and any later interrupt.
    pub fn stop_check(&self) -> impl Fn() -> Option<String> + Send + Sync {
        let stop = self.stop.clone();
        let deadlines = self.deadlines.clone();
        move || {
            if stop.load(Ordering::Relaxed) {
                return Some("interrupted".to_string());
            }
            passed(&deadlines)
        }
    }

    /// The next seed of the session's deterministic seed stream (SplitMix64 over the session
    /// seed and a counter), so the n-th sampler of a run always gets the same seed.
    pub fn next_seed(&mut self) -> u64 {
        let s = self.peek_seed();
        self.seeds_drawn += 1;
        s
    }

    /// The seed `next_seed` will hand out next, without handing it out.
    pub fn peek_seed(&self) -> u64 {
        let mut z = self
            .seed
            .wrapping_add((self.seeds_drawn + 1).wrapping_mul(0x9E37_79B9_7F4A_7C15));
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
}

/// Shared handle to a session's state.
#[derive(Clone, Debug)]
pub struct Shared(Arc<Mutex<SessionState>>);

impl Shared {
    /// Wraps a state.
    pub fn new(state: SessionState) -> Self {
        Shared(Arc::new(Mutex::new(state)))
    }

    /// Locks the state (a panic elsewhere never poisons it for good).
    pub fn lock(&self) -> MutexGuard<'_, SessionState> {
        self.0.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// A handle that does not keep the state alive (the watchdog's).
    pub fn downgrade(&self) -> Weak<Mutex<SessionState>> {
        Arc::downgrade(&self.0)
    }
}

thread_local! {
    static CURRENT: std::cell::RefCell<Option<Shared>> = const { std::cell::RefCell::new(None) };
}

/// The state of the session evaluating on this thread. Scheme functions are plain `fn`
/// pointers, so they find their session's state here; [`enter`] sets it for the length of
/// one evaluation.
pub fn current_state() -> Shared {
    CURRENT.with(|c| c.borrow().clone()).unwrap_or_else(|| {
        // Only reachable when an engine is driven outside a Session: give it a private state
        // rather than crash.
        let s = Shared::new(SessionState::new(0));
        CURRENT.with(|c| *c.borrow_mut() = Some(s.clone()));
        s
    })
}

/// Makes `state` current on this thread until the guard drops (then the previous one is
/// back, so nested evaluations of different sessions are fine).
pub fn enter(state: &Shared) -> EnterGuard {
    let previous = CURRENT.with(|c| c.borrow_mut().replace(state.clone()));
    EnterGuard { previous }
}

/// Restores the previously current state on drop.
pub struct EnterGuard {
    previous: Option<Shared>,
}

impl Drop for EnterGuard {
    fn drop(&mut self) {
        let previous = self.previous.take();
        CURRENT.with(|c| *c.borrow_mut() = previous);
    }
}
