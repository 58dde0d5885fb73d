//! Progress bars (indicatif) for long designator searches: samples tried out of the most
//! a search may draw, and the rejections so far per reason. Drawn on standard error, only
//! when it is a terminal.

use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::Duration;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use spatula::designators::SearchProgress;
use spatula::Session;

/// Whether to show progress: not with `--no-progress`, else when standard error is a
/// terminal.
pub fn wanted(no_progress: bool) -> bool {
    !no_progress && std::io::stderr().is_terminal()
}

/// Searches shorter than this show no bar.
const SHOW_AFTER: Duration = Duration::from_millis(300);

/// A bar that follows a session's designator searches until dropped.
pub struct SearchBar {
    done: Arc<AtomicBool>,
    thread: Option<JoinHandle<()>>,
}

impl SearchBar {
    /// Starts following `session`'s searches.
    pub fn start(session: &mut Session) -> SearchBar {
        let progress = session.search_progress();
        let done = Arc::new(AtomicBool::new(false));
        let flag = done.clone();
        let thread = std::thread::spawn(move || follow(&progress, &flag));
        SearchBar {
            done,
            thread: Some(thread),
        }
    }
}

impl Drop for SearchBar {
    fn drop(&mut self) {
        self.done.store(true, Ordering::Relaxed);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

fn style() -> ProgressStyle {
    ProgressStyle::with_template("{prefix} [{bar:30}] {pos}/{len} tried  {msg}")
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .progress_chars("=> ")
}

fn follow(progress: &Mutex<SearchProgress>, done: &AtomicBool) {
    let mut bar: Option<(u64, ProgressBar)> = None;
    let mut since: Option<(u64, std::time::Instant)> = None;
    while !done.load(Ordering::Relaxed) {
        std::thread::sleep(Duration::from_millis(100));
        let p = progress.lock().unwrap_or_else(|e| e.into_inner()).clone();
        if !p.active {
            if let Some((_, b)) = bar.take() {
                b.finish_and_clear();
            }
            since = None;
            continue;
        }
        // A new search, or one long enough to show.
        let started = match since {
            Some((n, t)) if n == p.searches => t,
            _ => {
                if let Some((_, b)) = bar.take() {
                    b.finish_and_clear();
                }
                let now = std::time::Instant::now();
                since = Some((p.searches, now));
                now
            }
        };
        if started.elapsed() < SHOW_AFTER {
            continue;
        }
        let b = match &bar {
            Some((n, b)) if *n == p.searches => b.clone(),
            _ => {
                let b = ProgressBar::with_draw_target(
                    Some(p.max_samples),
                    ProgressDrawTarget::stderr(),
                );
                b.set_style(style());
                let mut what = p.description.clone();
                if what.chars().count() > 48 {
                    what = format!("{}…", what.chars().take(47).collect::<String>());
                }
                b.set_prefix(what);
                bar = Some((p.searches, b.clone()));
                b
            }
        };
        b.set_position(p.tried);
        b.set_message(p.summary());
    }
    if let Some((_, b)) = bar {
        b.finish_and_clear();
    }
}
