//! Per-session state that Scheme functions share: the REPL's belief world, physics
//! parameters and the seed stream. One per [`Session`](super::Session); engines on other
//! threads have their own.

use std::sync::{Arc, Mutex, MutexGuard};

use crate::physics::StabilityParams;
use crate::world::{kitchen_world, World};

/// The mutable part of a session. Worlds inside it are immutable values; "changing the
/// current world" replaces the value.
#[derive(Clone, Debug)]
pub struct SessionState {
    /// The belief state of `(current-world)`; starts as `(kitchen-world)`.
    pub current_world: World,
    /// Stability and contact parameters used by `stable?`, `contact?` and the relations.
    pub physics: StabilityParams,
    /// Reaching parameters (IK, grasps, torso) used by `reachable?`, `blocking`, `ik`.
    pub reach: crate::predicates::ReachParams,
    /// IK solutions per arm and grasp that `blocking` checks.
    pub blocking_solutions: usize,
    /// Default camera intrinsics for `make-camera`, `camera-at-link` and pose cameras.
    pub camera: crate::render::Intrinsics,
    /// Visibility threshold and render backend.
    pub visibility: crate::predicates::VisibilityParams,
    /// Directories searched for `package://` meshes before the environment variables.
    pub package_path: Vec<std::path::PathBuf>,
    /// The session seed (`--seed N`).
    pub seed: u64,
    /// How many seeds `(next-seed!)` has handed out since the seed was set.
    pub seeds_drawn: u64,
}

impl SessionState {
    /// A fresh state with the given seed.
    pub fn new(seed: u64) -> Self {
        SessionState {
            current_world: kitchen_world(),
            physics: StabilityParams::default(),
            reach: crate::predicates::ReachParams::default(),
            blocking_solutions: crate::predicates::BlockingParams::default().solutions,
            package_path: Vec::new(),
            camera: crate::render::Intrinsics::default(),
            visibility: crate::predicates::VisibilityParams::default(),
            seed,
            seeds_drawn: 0,
        }
    }

    /// The next seed of the session's deterministic seed stream (SplitMix64 over the session
    /// seed and a counter), so the n-th sampler of a run always gets the same seed.
    pub fn next_seed(&mut self) -> u64 {
        self.seeds_drawn += 1;
        let mut z = self
            .seed
            .wrapping_add(self.seeds_drawn.wrapping_mul(0x9E37_79B9_7F4A_7C15));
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
