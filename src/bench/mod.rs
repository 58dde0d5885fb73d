//! The benchmark of `../shared/bench/SCENE.md` as `spatula bench` runs it.
//!
//! | module | owns |
//! |---|---|
//! | [`actions`] | what projection's checks cost, action by action |
//! | [`numpy`] | `numpy.random.default_rng(seed)`, so candidates and IK starts are everyone's |
//! | [`perturbation`] | whether stability verdicts survive a 1 µm move; the cup's final tilt |
//! | [`progress`] | how far a run got, for a progress bar |
//! | [`query`] | the query of § 8: candidates, the three conjuncts, short-circuit, runs |
//! | [`report`] | timings as median [min, max]; the table and the JSON |
//! | [`shortcut`] | whether deciding the clear cases without simulating keeps the simulation's verdicts |
//! | [`startup`] | a cold process, a session from scratch, a session from a template |
//! | [`suite`] | everything `spatula bench` measures, verdicts at § 10's poses checked |
//! | [`verdicts`] | every predicate on every candidate, as JSON lines; agreement with the peer |

pub mod actions;
pub mod numpy;
pub mod perturbation;
pub mod progress;
pub mod query;
pub mod report;
pub mod shortcut;
pub mod startup;
pub mod suite;
pub mod verdicts;

pub use numpy::NumpyRng;
