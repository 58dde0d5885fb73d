//! The benchmark of `../shared/bench/SCENE.md` as `spatula bench` runs it.
//!
//! | module | owns |
//! |---|---|
//! | [`numpy`] | `numpy.random.default_rng(seed)`, so candidates and IK starts are everyone's |

pub mod numpy;

pub use numpy::NumpyRng;
