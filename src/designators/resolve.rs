//! A location designator's search in Rust, on all cores: candidates drawn in order from the
//! chain's sampler, each checked by the plan's validators left to right (the first that
//! fails is counted), a batch of candidates at a time on a thread pool.
//!
//! The answer is the serial search's whatever the thread count: a candidate's verdict
//! depends on nothing but the world and the candidate, and verdicts are read in draw
//! order, so the first solution is the first candidate in order that passes. Candidates a
//! batch drew past the solution go back to the chain, to be drawn first by the next
//! search, so `tried`, the rejection counts and the following solutions are the serial
//! ones too. The relational search in `lib/designators.scm` answers the same.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

use rayon::prelude::*;

use super::description::Value;
use super::plan::LocationPlan;
use super::validators::{Checks, Context, Validator};
use super::ChainState;
use crate::predicates::PredicateError;
use crate::world::{Pose, World};

/// One search for a location designator's next solution.
#[derive(Clone)]
pub struct Search<'a> {
    /// The world candidates are checked in (the placed object is moved in a copy).
    pub world: &'a World,
    /// The designator compiled against that world.
    pub plan: &'a LocationPlan,
    /// The validators' parameters.
    pub checks: &'a Checks,
    /// Candidates drawn per search at most (`max-samples`).
    pub max_samples: u64,
    /// A candidate this close to an earlier solution is turned down, metres.
    pub min_distance: f64,
    /// Threads checking candidates (1: on the calling thread).
    pub threads: usize,
    /// Asked before each round of candidates: `Some(why)` stops the search (an interrupt,
    /// a deadline).
    pub stop: Option<&'a (dyn Fn() -> Option<String> + Sync)>,
}

/// Why a search ended without an answer either way.
#[derive(Debug, Clone, PartialEq)]
pub enum SearchError {
    /// A validator could not answer (an unknown object, a bad parameter).
    Predicate(PredicateError),
    /// The search was told to stop: interrupted, or past a deadline.
    Stopped(String),
}

impl std::fmt::Display for SearchError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SearchError::Predicate(e) => e.fmt(f),
            SearchError::Stopped(why) => f.write_str(why),
        }
    }
}

impl std::error::Error for SearchError {}

impl From<PredicateError> for SearchError {
    fn from(e: PredicateError) -> Self {
        SearchError::Predicate(e)
    }
}

/// The reason a candidate near an earlier solution is turned down with.
pub const NEAR_EARLIER: &str = "near an earlier solution";

impl Search<'_> {
    /// The index of the first validator that turns `pose` down, or `None` when it passes.
    pub fn verdict(&self, pose: &Pose) -> Result<Option<usize>, PredicateError> {
        let w = self.world_at(pose)?;
        for (k, v) in self.plan.validators.iter().enumerate() {
            if !self.passes(&w, v)? {
                return Ok(Some(k));
            }
        }
        Ok(None)
    }

    /// [`verdict`](Self::verdict) with the validators run at once (on the current rayon
    /// pool); read in order, so a validator's error counts only where the serial check
    /// would have reached it. The dear ones ([`Validator::is_dear`], a base path) run after,
    /// and only when every one before them passed.
    pub fn verdict_side_by_side(&self, pose: &Pose) -> Result<Option<usize>, PredicateError> {
        let w = self.world_at(pose)?;
        let validators = &self.plan.validators;
        let cheap = validators.iter().take_while(|v| !v.is_dear()).count();
        let results: Vec<_> = validators[..cheap]
            .par_iter()
            .map(|v| self.passes(&w, v))
            .collect();
        if let Some(k) = first_failure(results)? {
            return Ok(Some(k));
        }
        for (k, v) in validators.iter().enumerate().skip(cheap) {
            if !self.passes(&w, v)? {
                return Ok(Some(k));
            }
        }
        Ok(None)
    }

    fn world_at(&self, pose: &Pose) -> Result<World, PredicateError> {
        Ok(match &self.plan.placed {
            Some(o) => self.world.move_object(o, *pose)?,
            None => self.world.clone(),
        })
    }

    fn passes(&self, w: &World, v: &Validator) -> Result<bool, PredicateError> {
        v.passes(
            w,
            &Context {
                robot: self.plan.robot.as_deref(),
                placed: self.plan.placed.as_deref(),
                camera: self.plan.camera,
                checks: self.checks,
            },
        )
    }

    fn near_earlier(&self, pose: &Pose, solutions: &[Value]) -> bool {
        self.min_distance > 0.0
            && solutions.iter().any(|s| match s {
                Value::Pose(p) => p.distance(pose) < self.min_distance,
                _ => false,
            })
    }

    /// Finds the chain's next solution from its candidate stream, recording it, the
    /// candidates tried and why the others were turned down in `state` exactly as the
    /// serial search does; `None` when `max_samples` candidates (or the stream) ran out.
    /// An error of a validator (an unknown object) is the error of the first candidate,
    /// in order, that met it.
    pub fn next(&self, state: &mut ChainState<Value>) -> Result<Option<Pose>, SearchError> {
        let threads = self.threads.max(1);
        let mut round = 0;
        loop {
            if let Some(why) = self.stop.and_then(|stop| stop()) {
                return Err(SearchError::Stopped(why));
            }
            let room = self.max_samples.saturating_sub(state.tried) as usize;
            let batch = batch_size(threads, round).min(room);
            let drawn: Vec<Pose> = (0..batch).map_while(|_| state.draw()).collect();
            round += 1;
            if drawn.is_empty() {
                return Ok(None);
            }
            // The pose the relational search checks: the sample as Scheme reads it back.
            let poses: Vec<Pose> = drawn.iter().map(as_read_back).collect();
            let known = state.solutions.clone();
            let check = |p: &Pose| -> Result<Option<usize>, PredicateError> {
                if self.near_earlier(p, &known) {
                    return Ok(None); // Turned down below without a check.
                }
                // Side by side only while there are fewer candidates than threads: then
                // the candidates keep every thread busy.
                if threads == 1 || batch >= threads {
                    self.verdict(p)
                } else {
                    self.verdict_side_by_side(p)
                }
            };
            let verdicts = check_all(threads, &poses, check);
            for (k, (p, v)) in poses.iter().zip(verdicts).enumerate() {
                if self.near_earlier(p, &state.solutions) {
                    state.reject_at(NEAR_EARLIER, *p);
                    continue;
                }
                match v {
                    Err(e) => {
                        state.give_back(&drawn[k + 1..]);
                        return Err(e.into());
                    }
                    Ok(Some(failed)) => state.reject_at(&self.plan.validators[failed].reason(), *p),
                    Ok(None) => {
                        state.give_back(&drawn[k + 1..]);
                        state.add_solution(Value::Pose(*p));
                        return Ok(Some(*p));
                    }
                }
            }
        }
    }
}

/// The index of the first check that failed, reading results in order: an error is
/// returned only where no earlier check failed.
pub fn first_failure<E>(results: Vec<Result<bool, E>>) -> Result<Option<usize>, E> {
    for (k, r) in results.into_iter().enumerate() {
        if !r? {
            return Ok(Some(k));
        }
    }
    Ok(None)
}

/// `p` written as a Scheme pose and read back (the quaternion normalised again), as the
/// relational search sees a sample.
fn as_read_back(p: &Pose) -> Pose {
    Pose::try_new(p.xyz(), p.quaternion()).unwrap_or(*p)
}

/// Candidates checked in round `round` (0, 1, ...) of a search on `threads` threads: one,
/// then twice as many each round up to two per thread. A first candidate that passes
/// costs no more than on one thread (its checks run side by side), and later rounds keep
/// every thread busy when verdicts differ in cost while little is checked past a solution.
pub fn batch_size(threads: usize, round: usize) -> usize {
    if threads <= 1 {
        1
    } else {
        (1usize << round.min(16)).min(2 * threads)
    }
}

/// `check` of every item, in order, on `threads` threads (1: on this thread).
pub fn check_all<T: Sync, V: Send>(
    threads: usize,
    items: &[T],
    check: impl Fn(&T) -> V + Sync + Send,
) -> Vec<V> {
    if threads <= 1 {
        items.iter().map(check).collect()
    } else {
        pool(threads).install(|| items.par_iter().map(&check).collect())
    }
}

/// A pool of `n` threads, made once per size and kept.
pub fn pool(n: usize) -> Arc<rayon::ThreadPool> {
    static POOLS: OnceLock<Mutex<HashMap<usize, Arc<rayon::ThreadPool>>>> = OnceLock::new();
    let mut pools = POOLS
        .get_or_init(Default::default)
        .lock()
        .unwrap_or_else(|p| p.into_inner());
    pools
        .entry(n)
        .or_insert_with(|| {
            Arc::new(
                rayon::ThreadPoolBuilder::new()
                    .num_threads(n)
                    .thread_name(|i| format!("spatula-check-{i}"))
                    .build()
                    .expect("a thread pool"),
            )
        })
        .clone()
}

/// The number of threads a search uses by default: one per core.
pub fn default_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}
