//! The solutions a designator and its `next-solution` successors share: found so far, in
//! order, with the generator they came from and why candidates were turned down. The
//! chain is generic in its solutions so that it need not know the designator that holds
//! it (`description::Value` holds designators; a designator holds its chain).

use std::collections::VecDeque;
use std::fmt;
use std::sync::{Arc, Mutex, MutexGuard};

use super::plan::LocationPlan;
use crate::costmap::{Costmap, CostmapSampler};
use crate::world::{Pose, World};

/// How far the search under way has got, for a progress display polling it from another
/// thread (the chain itself stays locked while a parallel search runs).
#[derive(Clone, Debug, Default)]
pub struct SearchProgress {
    /// The designator, as written.
    pub description: String,
    /// Candidates drawn so far.
    pub tried: u64,
    /// The most it will draw.
    pub max_samples: u64,
    /// Turned down, per reason, in first-seen order.
    pub rejected: Vec<(String, u64)>,
    /// Whether a search is under way.
    pub active: bool,
    /// Searches started in this session.
    pub searches: u64,
}

impl SearchProgress {
    /// "312 unstable, 140 hid mondamin", most frequent first.
    pub fn summary(&self) -> String {
        rejection_summary(&self.rejected)
    }
}

/// Reasons with their counts, most frequent first: "312 unstable, 140 hid mondamin".
fn rejection_summary(rejected: &[(String, u64)]) -> String {
    let mut r = rejected.to_vec();
    r.sort_by_key(|(_, n)| std::cmp::Reverse(*n));
    r.iter()
        .map(|(why, n)| format!("{n} {why}"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn with_progress(p: &Option<Arc<Mutex<SearchProgress>>>, f: impl FnOnce(&mut SearchProgress)) {
    if let Some(p) = p {
        f(&mut p.lock().unwrap_or_else(|e| e.into_inner()));
    }
}

/// What a chain's solutions are (a designator's values: `description::Value`), as far as
/// the chain needs to know: how a trace line shows one.
pub trait Solution: Clone + fmt::Debug {
    /// One solution, short, for a trace line.
    fn short(&self) -> String;
}

/// A designator's chain of solutions (shared by `Arc` between the designators of one chain).
#[derive(Debug)]
pub struct Chain<S> {
    state: Mutex<ChainState<S>>,
}

impl<S> Default for Chain<S> {
    fn default() -> Self {
        Chain {
            state: Mutex::new(ChainState::default()),
        }
    }
}

/// What a chain knows.
#[derive(Debug)]
pub struct ChainState<S> {
    /// The world the candidates were made in: the last search's.
    pub world: Option<World>,
    /// The candidate stream of a location: the costmap's sampler, continued across
    /// `next-solution` while the world stays the same.
    pub sampler: Option<CostmapSampler>,
    /// The location plan of the last search, compiled against its world.
    pub plan: Option<LocationPlan>,
    /// Candidates drawn from the sampler but not used (a parallel search's batch past its
    /// solution): drawn again, first, by the next search.
    pub pending: VecDeque<Pose>,
    /// The candidates of an object designator, in world order, once listed.
    pub candidates: Option<Vec<S>>,
    /// Solutions found, in order: solution `i` is designator `i`'s reference.
    pub solutions: Vec<S>,
    /// Candidates drawn by the current (or last) search.
    pub tried: u64,
    /// Why candidates of that search were turned down: reason and count, in first-seen order.
    pub rejected: Vec<(String, u64)>,
    /// The first few candidates turned down for each reason (at most
    /// [`EXAMPLES_PER_REASON`]), for explanations.
    pub rejected_examples: Vec<(String, Vec<Pose>)>,
    /// The candidate drawn last: the one a relational search is checking.
    pub last_drawn: Option<Pose>,
    /// Why the last candidate turned down was (the check it failed), in this search.
    pub last_rejection: Option<String>,
    /// Print each decision of the search to standard output (`spatula run --trace`).
    pub trace: bool,
    /// Where the search reports how far it got (a progress bar reads it).
    pub progress: Option<Arc<Mutex<SearchProgress>>>,
    /// The last search gave up; this says why.
    pub failure: Option<String>,
}

impl<S> Default for ChainState<S> {
    fn default() -> Self {
        ChainState {
            world: None,
            sampler: None,
            plan: None,
            pending: VecDeque::new(),
            candidates: None,
            solutions: Vec::new(),
            tried: 0,
            rejected: Vec::new(),
            rejected_examples: Vec::new(),
            last_drawn: None,
            last_rejection: None,
            trace: false,
            progress: None,
            failure: None,
        }
    }
}

impl<S> Chain<S> {
    /// Its state, locked (a panic elsewhere never poisons it for good).
    pub fn lock(&self) -> MutexGuard<'_, ChainState<S>> {
        self.state.lock().unwrap_or_else(|p| p.into_inner())
    }
}

fn trace_line(line: &str) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    let _ = writeln!(out, "{line}");
    let _ = out.flush();
}

/// Two worlds this close (metres and radians) are one world to a chain: its candidate
/// stream goes on.
pub const SAME_WORLD: f64 = 1e-6;

/// How many rejected candidates a search keeps per reason.
pub const EXAMPLES_PER_REASON: usize = 3;

impl<S: Solution> ChainState<S> {
    /// Counts the candidate drawn last as turned down for `reason` (the relational search
    /// checks each candidate as soon as it is drawn).
    pub fn reject(&mut self, reason: &str) {
        let at = self.last_drawn;
        self.count_rejection(reason, at);
    }

    /// Counts candidate `pose` as turned down for `reason`.
    pub fn reject_at(&mut self, reason: &str, pose: Pose) {
        self.count_rejection(reason, Some(pose));
    }

    fn count_rejection(&mut self, reason: &str, pose: Option<Pose>) {
        if self.trace {
            trace_line(&format!(
                "  {}  turned down: {reason}",
                pose.map_or("-".to_string(), |p| p.short())
            ));
        }
        match self.rejected.iter_mut().find(|(r, _)| r == reason) {
            Some((_, n)) => *n += 1,
            None => self.rejected.push((reason.to_string(), 1)),
        }
        self.last_rejection = Some(reason.to_string());
        let rejected = &self.rejected;
        with_progress(&self.progress, |pr| pr.rejected.clone_from(rejected));
        let Some(pose) = pose else { return };
        match self.rejected_examples.iter_mut().find(|(r, _)| r == reason) {
            Some((_, poses)) if poses.len() < EXAMPLES_PER_REASON => poses.push(pose),
            Some(_) => {}
            None => self
                .rejected_examples
                .push((reason.to_string(), vec![pose])),
        }
    }

    /// The next candidate (given back ones first), counted as tried.
    pub fn draw(&mut self) -> Option<Pose> {
        let p = match self.pending.pop_front() {
            Some(p) => p,
            None => self.sampler.as_mut()?.next()?,
        };
        self.tried += 1;
        self.last_drawn = Some(p);
        let tried = self.tried;
        with_progress(&self.progress, |pr| pr.tried = tried);
        Some(p)
    }

    /// Gives back candidates drawn but not used, in order: they are no longer tried.
    pub fn give_back(&mut self, poses: &[Pose]) {
        for p in poses.iter().rev() {
            self.pending.push_front(*p);
        }
        self.tried -= poses.len() as u64;
        let tried = self.tried;
        with_progress(&self.progress, |pr| pr.tried = tried);
    }

    /// A new candidate stream.
    pub fn set_sampler(&mut self, sampler: CostmapSampler, world: World) {
        self.sampler = Some(sampler);
        self.pending.clear();
        self.world = Some(world);
    }

    /// Makes the chain search `world` by `plan`, drawing from `map`: the candidate stream
    /// continues across `next-solution` while the world stays the same (within
    /// [`SAME_WORLD`]); in another world, or for a first search, it starts over from `map`
    /// with the seed `seed` gives (called only then).
    pub fn search_in(
        &mut self,
        world: &World,
        plan: LocationPlan,
        map: &Arc<Costmap>,
        seed: impl FnOnce() -> u64,
    ) {
        let same = self
            .world
            .as_ref()
            .is_some_and(|old| old.similar(world, SAME_WORLD));
        if self.sampler.is_none() || !same {
            self.set_sampler(map.sampler(seed()), world.clone());
        }
        self.plan = Some(plan);
    }

    /// Records a solution (printed when tracing).
    pub fn add_solution(&mut self, v: S) {
        if self.trace {
            trace_line(&format!(
                "  {}  solution {} (after {} candidate(s))",
                v.short(),
                self.solutions.len() + 1,
                self.tried
            ));
        }
        self.solutions.push(v);
        with_progress(&self.progress, |pr| pr.active = false);
    }

    /// Records that the search gave up (printed when tracing).
    pub fn fail(&mut self, why: String) {
        if self.trace {
            trace_line(&format!("  gave up: {why}"));
        }
        self.failure = Some(why);
        with_progress(&self.progress, |pr| pr.active = false);
    }

    /// Starts counting a new search.
    pub fn start_search(&mut self) {
        self.tried = 0;
        self.rejected.clear();
        self.rejected_examples.clear();
        self.last_drawn = None;
        self.last_rejection = None;
        self.failure = None;
    }

    /// "312 unstable, 140 hid mondamin, 48 unreachable": the reasons, most frequent first.
    pub fn summary(&self) -> String {
        if self.rejected.is_empty() {
            return "none turned down".to_string();
        }
        rejection_summary(&self.rejected)
    }
}
