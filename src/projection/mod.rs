//! Projecting a plan over many worlds (`spatula project`): how the belief state varies
//! ([`variation`]), what one world's projection came to ([`outcome`]), and what all of them
//! say together ([`summary`]).
//!
//! | module | owns |
//! |---|---|
//! | [`variation`] | pose noise, presence, a robot's start region; the seed of each world; invalid worlds |
//! | [`outcome`] | one world's outcome and its JSON line |
//! | [`plot`] | `--plot`: the scene from above with the starts coloured by outcome, success rate per bin of each quantity |
//! | [`summary`] | success rate with its Wilson interval, failures by kind, step and check, the slowest worlds |

pub mod outcome;
pub mod plot;
pub mod summary;
pub mod variation;

pub use outcome::{Outcome, Verdict};
pub use summary::{wilson, Summary};
pub use variation::{vary, world_seed, Variation, VariationError};
