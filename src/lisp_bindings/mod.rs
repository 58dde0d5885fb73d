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
//! | `spatula/help` | `help.rs` | `help`, `apropos`: the text of [`vocabulary`] |
//! | `spatula/projection` | `projection.rs` | the world seed, variations applied, unhandled failures noted |
//! | `spatula/variation` | `lib/variation.scm` | `vary`: how the belief state varies from world to world |
//! | `spatula/mk` | `lib/mk.scm` | miniKanren |
//! | `spatula/relations` | `lib/relations.scm` | goals over worlds (`stableo`, `pose-ono`, ...) |
//! | `spatula/failures` | `lib/failures.scm` | CRAM's failures: `make-failure`, `fail-with`, their handlers |
//! | `spatula/designators` | `lib/designators.scm` | `a`/`an`, `reference`, `next-solution`, resolution as queries |
//! | `spatula/trace` | `lib/trace.scm` | a plan's trace lines, its steps, the pictures of `--render` |
//! | `spatula/actions` | `lib/actions.scm` | each action type's projection: the table of types, keys and checks, its handler |
//! | `spatula/plans` | `lib/plans.scm` | the plan language (failure handling, retries, `seq`, `par`), `top-level`, `perform` |
//! | `spatula/explain` | `lib/explain.scm` | `(explain expr)`: why a predicate or designator answered so |
//! | `spatula/test` | `lib/test.scm` | the `(test name expr expected)` form |

/// A row of a binding module's table of functions: `native!("link-pose", "world robot
/// link", link_pose)` is the Scheme function `link-pose` with those parameters (one word an
/// argument, `[x]` optional, `. rest` any number more; the arity check and `(help)` read
/// them), served by `fn link_pose(fname: &str, a: &[SteelVal]) -> SResult<SteelVal>`, which
/// gets its Scheme name for its messages and the arguments after the arity check.
macro_rules! native {
    ($name:literal, $params:expr, $f:path) => {
        $crate::lisp_bindings::convert::Native {
            name: $name,
            params: $params,
            call: {
                fn checked(
                    a: &[steel::rvals::SteelVal],
                ) -> $crate::lisp_bindings::convert::SResult<steel::rvals::SteelVal> {
                    $crate::lisp_bindings::convert::check_arity(a, $name, $params)?;
                    $f($name, a)
                }
                checked
            },
        }
    };
}

mod base;
mod classes;
mod compiled;
mod containers;
mod convert;
mod costmap;
mod description;
mod designators;
mod error;
mod forms;
mod grasping;
pub mod help;
mod limits;
mod logic;
mod motion;
mod physics;
mod print;
mod projection;
mod render;
mod robot;
mod sampling;
pub mod sandbox;
mod session;
pub mod signatures;
mod state;
mod world;

/// The Scheme vocabulary, one page per group: the same text `(help 'name)` prints (see
/// [`help`]). Every Scheme-visible function and form has an entry with its signature,
/// units and a checked example.
pub mod vocabulary {
    #[doc = include_str!("help/world.md")]
    pub mod world {}
    #[doc = include_str!("help/knowledge.md")]
    pub mod types_and_classes {}
    #[doc = include_str!("help/base.md")]
    pub mod physics_and_base {}
    #[doc = include_str!("help/robot.md")]
    pub mod robot {}
    #[doc = include_str!("help/arms.md")]
    pub mod arms_and_motions {}
    #[doc = include_str!("help/containers.md")]
    pub mod containers {}
    #[doc = include_str!("help/render.md")]
    pub mod render {}
    #[doc = include_str!("help/costmap.md")]
    pub mod costmap {}
    #[doc = include_str!("help/designators.md")]
    pub mod designators {}
    #[doc = include_str!("help/minikanren.md")]
    pub mod minikanren {}
    #[doc = include_str!("help/relations.md")]
    pub mod relations {}
    #[doc = include_str!("help/plans.md")]
    pub mod plans_and_tests {}
    #[doc = include_str!("help/help.md")]
    pub mod help {}
}

pub use crate::designators::RecordedCostmap;
pub use compiled::CompiledFile;
pub use error::{EvalError, EvalErrorKind};
pub use forms::top_level_forms;
pub use limits::Interrupter;
pub use sandbox::Sandbox;
pub use session::{Session, SessionTemplate, Value};
pub use state::{SessionState, UnhandledFailure};

/// Embedded Scheme libraries, in load order: (module name, file name, source).
pub const SCHEME_LIBRARIES: &[(&str, &str, &str)] = &[
    ("spatula/mk", "lib/mk.scm", include_str!("../../lib/mk.scm")),
    (
        "spatula/variation",
        "lib/variation.scm",
        include_str!("../../lib/variation.scm"),
    ),
    (
        "spatula/relations",
        "lib/relations.scm",
        include_str!("../../lib/relations.scm"),
    ),
    (
        "spatula/failures",
        "lib/failures.scm",
        include_str!("../../lib/failures.scm"),
    ),
    (
        "spatula/designators",
        "lib/designators.scm",
        include_str!("../../lib/designators.scm"),
    ),
    (
        "spatula/trace",
        "lib/trace.scm",
        include_str!("../../lib/trace.scm"),
    ),
    (
        "spatula/actions",
        "lib/actions.scm",
        include_str!("../../lib/actions.scm"),
    ),
    (
        "spatula/plans",
        "lib/plans.scm",
        include_str!("../../lib/plans.scm"),
    ),
    (
        "spatula/explain",
        "lib/explain.scm",
        include_str!("../../lib/explain.scm"),
    ),
    (
        "spatula/test",
        "lib/test.scm",
        include_str!("../../lib/test.scm"),
    ),
];

/// The names a Scheme library's `(provide ...)` form lists, comments skipped, in order.
pub fn provided_names(source: &str) -> Vec<&str> {
    let Some(start) = source.find("(provide ") else {
        return Vec::new();
    };
    let mut names = Vec::new();
    for line in source[start + 9..].lines() {
        let code = line.split(';').next().unwrap_or("");
        let (words, closed) = match code.find(')') {
            Some(k) => (&code[..k], true),
            None => (code, false),
        };
        names.extend(words.split_whitespace());
        if closed {
            break;
        }
    }
    names
}

/// Scheme run at the start of every session: brings the whole vocabulary in scope, and
/// replaces Steel's `and` with one whose nesting the compiler does not revisit. Steel
/// 0.8.3's `FlipNotCondition` pass (compiler/passes/opt.rs) visits an `if`'s then-branch
/// twice and its else-branch never, so the 28 nested then-branches of a 28-clause `and`
/// took 6 s to compile, 40 clauses hours, and no time limit stops a compiler. This `and`
/// nests in the else-branch: the same values, short-circuit and tail position, compiled
/// in linear time (`tests/limits.rs`).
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
(require-builtin spatula/help)
(require-builtin spatula/projection)
(require \"spatula/failures\")
(require \"spatula/designators\")
(require \"spatula/trace\")
(require \"spatula/actions\")
(require \"spatula/plans\")
(require \"spatula/mk\")
(require \"spatula/relations\")
(require \"spatula/explain\")
(require \"spatula/test\")
(require \"spatula/variation\")
(define-syntax and
  (syntax-rules ()
    ((_) #t)
    ((_ e) e)
    ((_ e1 e2 ...) (if (eq? e1 #f) #f (and e2 ...)))))
";

/// Names of the Rust modules and how to build them for a session.
fn builtin_modules() -> Vec<steel::steel_vm::builtin::BuiltInModule> {
    // The object-knowledge functions (`classes.rs`) belong to `spatula/world` too, and
    // grasps, motions, containers and descriptions to `spatula/robot`: their files use
    // `world.rs`'s and `robot.rs`'s helpers, so the modules are put together here.
    let mut world = world::module();
    convert::add_functions(&mut world, classes::FUNCTIONS);
    let mut robot = robot::module();
    for functions in [
        grasping::FUNCTIONS,
        motion::FUNCTIONS,
        containers::FUNCTIONS,
        description::FUNCTIONS,
    ] {
        convert::add_functions(&mut robot, functions);
    }
    vec![
        base::module(),
        logic::module(),
        world,
        physics::module(),
        sampling::module(),
        robot,
        render::module(),
        costmap::module(),
        designators::module(),
        help::module(),
        projection::module(),
    ]
}
