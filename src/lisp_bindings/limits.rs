//! The bounds of an evaluation: its time limit and `with-timeout`s, its memory limit, and
//! an interrupt (Ctrl-C); the watchdog thread that stops code that never checks them.
//!
//! A designator's search in Rust checks between rounds of candidates and fails with a
//! catchable error; the watchdog interrupts any other code half a second past a deadline,
//! and at once when the evaluation holds more memory than its limit (counted by
//! [`crate::memory`]).

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, Weak};
use std::time::{Duration, Instant};

use steel::steel_vm::ThreadStateController;

use super::error::{EvalError, EvalErrorKind};
use super::state::{Deadline, DeadlineKind, SessionState, Shared, Stopped};

/// Interrupts a running evaluation from another thread (Ctrl-C). Cheap to clone.
#[derive(Clone)]
pub struct Interrupter(pub(super) ThreadStateController, pub(super) Arc<AtomicBool>);

impl Interrupter {
    /// Stops the session's current evaluation at its next instruction (a designator's
    /// search in Rust at its next round of candidates); it returns an
    /// [`EvalErrorKind::Interrupted`] error. Without a running evaluation this does nothing.
    pub fn interrupt(&self) {
        self.1.store(true, Ordering::Relaxed);
        self.0.interrupt();
    }

    /// Whether `other` interrupts the same session.
    pub fn is(&self, other: &Interrupter) -> bool {
        Arc::ptr_eq(&self.1, &other.1)
    }
}

/// How long past a deadline the watchdog waits for the evaluation to stop at one of its
/// own checks (a catchable `timeout:` error) before it interrupts it.
const GRACE: Duration = Duration::from_millis(500);

/// How often the watchdog looks.
const POLL: Duration = Duration::from_millis(20);

/// Watches `state`'s deadlines and memory while the session lives: an evaluation still
/// running [`GRACE`] after a deadline, or holding more than its memory limit, is
/// interrupted (Scheme code that never reaches a check, such as a loop of its own, is
/// stopped this way).
pub(super) fn spawn_watchdog(state: Weak<Mutex<SessionState>>, c: ThreadStateController) {
    let _ = std::thread::Builder::new()
        .name("spatula-watchdog".into())
        .spawn(move || loop {
            std::thread::sleep(POLL);
            let Some(shared) = state.upgrade() else {
                return;
            };
            let mut s = shared.lock().unwrap_or_else(|p| p.into_inner());
            if s.stop.load(Ordering::Relaxed) || !s.evaluating {
                continue;
            }
            let now = Instant::now();
            let stop = if let Some(d) = s.deadlines.iter().find(|d| now >= d.at + GRACE) {
                Some(Stopped {
                    message: d.message(),
                    kind: EvalErrorKind::TimedOut,
                })
            } else {
                s.memory_limit
                    .filter(|&limit| s.memory.bytes() > limit as i64)
                    .map(|limit| Stopped {
                        message: memory_message(limit),
                        kind: EvalErrorKind::MemoryLimit,
                    })
            };
            if let Some(stop) = stop {
                s.stopped_because = Some(stop);
                s.stop.store(true, Ordering::Relaxed);
                c.interrupt();
            }
        });
}

fn memory_message(limit: u64) -> String {
    format!(
        "memory: the evaluation holds more than its limit of {} MB (Session::set_memory_limit, spatula run --memory-limit)",
        limit / (1 << 20)
    )
}

/// What one evaluation may use.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Limits {
    /// Wall time.
    pub time: Option<Duration>,
    /// Memory it allocates and still holds, bytes.
    pub memory: Option<u64>,
}

/// Checks a memory limit for [`super::Session::set_memory_limit`].
pub(super) fn check_memory_limit(bytes: Option<u64>) -> Result<(), String> {
    let Some(b) = bytes else {
        return Ok(());
    };
    crate::memory::check_limit(b)?;
    if !crate::memory::installed() {
        return Err(
            "memory limits need spatula::memory::CountingAllocator as the program's #[global_allocator] (the spatula command has it)"
                .to_string(),
        );
    }
    Ok(())
}

impl Limits {
    /// Starts an evaluation under these limits: interrupts cleared, its deadline set, its
    /// memory counted from zero.
    pub(super) fn start(&self, state: &Shared, controller: &ThreadStateController) {
        controller.resume();
        let mut s = state.lock();
        s.stop.store(false, Ordering::Relaxed);
        s.stopped_because = None;
        s.deadlines.clear();
        if let Some(l) = self.time {
            s.deadlines.push(Deadline {
                at: Instant::now() + l,
                seconds: l.as_secs_f64(),
                what: DeadlineKind::TimeLimit,
            });
        }
        s.memory.reset();
        s.memory_limit = self.memory;
        s.evaluating = true;
    }
}

/// Ends an evaluation: its deadlines and stop flag cleared; why it was stopped, if it was:
/// `Some(Some(why))` by the watchdog or a limit, `Some(None)` by an interrupt.
pub(super) fn end(state: &Shared, controller: &ThreadStateController) -> Option<Option<Stopped>> {
    let stopped = {
        let mut s = state.lock();
        s.deadlines.clear();
        s.evaluating = false;
        // A search an error ended is not under way any more (its bar goes away).
        if let Some(p) = &s.progress {
            p.lock().unwrap_or_else(|e| e.into_inner()).active = false;
        }
        let was = s.stop.swap(false, Ordering::Relaxed);
        let why = s.stopped_because.take();
        was.then_some(why)
    };
    controller.resume();
    stopped
}

/// `e` as the evaluation's error once it was stopped (`end`'s answer): the limit's reason
/// in place of Steel's words, and its kind.
pub(super) fn stopped_error(mut e: EvalError, stopped: Option<Option<Stopped>>) -> EvalError {
    match stopped {
        Some(Some(why)) => {
            e.kind = why.kind;
            // Steel's report of the interrupt, with the reason in place of its words.
            let rest: Vec<&str> = e
                .report
                .lines()
                .filter(|l| l.trim() != "interrupted" && !l.contains("Interrupted by user"))
                .collect();
            e.report = format!("{}\n{}", why.message, rest.join("\n"))
                .trim_end()
                .to_string();
            e.message = why.message;
        }
        Some(None) => e.kind = EvalErrorKind::Interrupted,
        None if e.message.contains("timeout:") => e.kind = EvalErrorKind::TimedOut,
        None => {}
    }
    e
}
