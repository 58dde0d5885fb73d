//! The Steel boundary: every Scheme-visible function, the embedded Scheme libraries, and
//! the [`Session`] that evaluates Scheme source. Nothing outside this module uses `steel`.
//!
//! | Scheme module | Rust | what |
//! |---|---|---|
//! | `spatula/base` | `base.rs` | `raise-error`, `value->string` |
//! | `spatula/logic` | `logic.rs` | logic variables, substitutions, walk, unify (miniKanren's core) |
//! | `spatula/world` | `world.rs` | worlds, objects, poses, types, shapes |
//! | `spatula/physics` | `physics.rs` | contact, stability, their parameters |
//! | `spatula/render` | `render.rs` | cameras, visibility, occluders, pictures |
//! | `spatula/robot` | `robot.rs` | URDF models, joint states, link poses, arms, IK, reachability, blocking |
//! | `spatula/sampling` | `sampling.rs` | pose samplers, seeds |
//! | `spatula/costmap` | `costmap.rs` | constraints, costmaps, their samples and pictures |
//! | `spatula/designator-core` | `designators.rs` | designator values, location plans, solution chains |
//! | `spatula/mk` | `lib/mk.scm` | miniKanren |
//! | `spatula/relations` | `lib/relations.scm` | goals over worlds (`stableo`, `pose-ono`, ...) |
//! | `spatula/designators` | `lib/designators.scm` | `a`/`an`, `reference`, `next-solution`, resolution as queries |
//! | `spatula/plans` | `lib/plans.scm` | the plan language, failures, projection (`perform`) |
//! | `spatula/test` | `lib/test.scm` | the `(test name expr expected)` form |

/// Defines a native Scheme function: `scheme_fn!(module, "name", "arg1 arg2", |a| body)`.
/// The body sees the arguments as `a: &[SteelVal]` after the arity check.
macro_rules! scheme_fn {
    ($m:expr, $name:expr, $params:expr, |$a:ident| $body:expr $(,)?) => {{
        fn native(
            $a: &[steel::rvals::SteelVal],
        ) -> $crate::lisp_bindings::convert::SResult<steel::rvals::SteelVal> {
            $crate::lisp_bindings::convert::check_arity($a, $name, $params)?;
            $body
        }
        $crate::lisp_bindings::convert::register_native(&mut $m, $name, $params, native);
    }};
}

mod base;
mod convert;
mod costmap;
mod designators;
mod logic;
mod physics;
mod print;
mod render;
mod robot;
mod sampling;
mod session;
pub mod signatures;
mod state;
mod world;

pub use session::{EvalError, EvalErrorKind, Interrupter, Session, Value};
pub use state::SessionState;

/// Embedded Scheme libraries, in load order: (module name, file name, source).
pub const SCHEME_LIBRARIES: &[(&str, &str, &str)] = &[
    ("spatula/mk", "lib/mk.scm", include_str!("../../lib/mk.scm")),
    (
        "spatula/relations",
        "lib/relations.scm",
        include_str!("../../lib/relations.scm"),
    ),
    (
        "spatula/designators",
        "lib/designators.scm",
        include_str!("../../lib/designators.scm"),
    ),
    (
        "spatula/plans",
        "lib/plans.scm",
        include_str!("../../lib/plans.scm"),
    ),
    (
        "spatula/test",
        "lib/test.scm",
        include_str!("../../lib/test.scm"),
    ),
];

/// Scheme run at the start of every session: brings the whole vocabulary in scope.
const PRELUDE: &str = "
(require-builtin spatula/base)
(require-builtin spatula/logic)
(require-builtin spatula/world)
(require-builtin spatula/physics)
(require-builtin spatula/sampling)
(require-builtin spatula/robot)
(require-builtin spatula/render)
(require-builtin spatula/costmap)
(require-builtin spatula/designator-core)
(require \"spatula/designators\")
(require \"spatula/plans\")
(require \"spatula/mk\")
(require \"spatula/relations\")
(require \"spatula/test\")
";

/// Names of the Rust modules and how to build them for a session.
fn builtin_modules() -> Vec<steel::steel_vm::builtin::BuiltInModule> {
    vec![
        base::module(),
        logic::module(),
        world::module(),
        physics::module(),
        sampling::module(),
        robot::module(),
        render::module(),
        costmap::module(),
        designators::module(),
    ]
}
