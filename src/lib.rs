#![doc = include_str!("../README.md")]
//!
//! # Data flow (for contributors)
//!
//! ```text
//!  geometry ──► robot ──► world ──► physics ─┐
//!                                  render  ──┴─► predicates ──► containers ──► costmap ──► motion ──► designators
//!                                                                            │
//!        lisp_bindings (Steel: relations, designators, failures, plans) ◄────┘ ──► cli
//! ```
//!
//! - [`geometry`]: poses, collision shapes, mesh files.
//! - [`render`]: cameras, ID images (CPU ray casting, wgpu), pictures.
//! - [`robot`]: URDF models (read as ROS and PyBullet read them, with warnings), kinematic
//!   chains, IK, arms, grasps, robot descriptions.
//! - [`world`]: the immutable [`world::World`] value: objects, shapes, types, poses, and
//!   the classes of types and links (object knowledge).
//! - [`physics`]: collision scenes cached per world value, stability simulations on copies.
//! - [`predicates`]: the paper's predicates (contact, stable, reachable, blocking, visible,
//!   occluding) as functions of `&World`.
//! - [`containers`]: drawers, doors and fridges of URDF models: what opens them, their
//!   insides and floors.
//! - [`costmap`]: generative models: constraints compiled into grid distributions, sampled
//!   for candidate poses.
//! - [`motion`]: the motions projection checks: a base's path on the floor, an arm's
//!   strokes with what it holds.
//! - [`designators`]: location, object and action designators; locations compile into
//!   costmaps and validators (one definition each), resolved in `lib/designators.scm`;
//!   failures in `lib/failures.scm`, plans in `lib/plans.scm`, what each action does in
//!   `lib/actions.scm`.
//! - [`pictures`]: views of a world for people (the robot's camera, from above, costmaps),
//!   over render, costmap and predicates.
//! - [`projection`]: a plan over many worlds: how the belief state varies (pose noise,
//!   presence, start regions), each world's outcome and their summary (`spatula project`).
//! - `bench`: what `spatula bench` measures, and numpy's generator for its candidates;
//!   `bench_scene`: the benchmark scene of `../shared/bench/SCENE.md` (real data, read in
//!   place). Both behind the default cargo feature `bench`: outside the library proper.
//! - [`lisp_bindings`]: the only code that touches Steel: Scheme functions over the above,
//!   plus the embedded Scheme libraries (`lib/mk.scm`, `lib/relations.scm`, ...).
//! - [`Session`]: evaluate Scheme source with spatula's vocabulary (what the CLI and
//!   embedders use).
//! - [`testing`]: Scheme test files run (over `Session`); [`examples`]: the checked
//!   examples of the help text and tutorial; [`panics`]: panics of readers and of Steel
//!   turned into errors where they are caught (used from geometry up); [`memory`]: the
//!   counting allocator behind memory limits.
//!
//! Dependencies point only along those arrows (nothing below `lisp_bindings` imports
//! `steel`), and no folder's modules import each other in a cycle: `tests/layout.rs`
//! reads the sources and holds them to it, and to 700 lines a file. Units are metres, radians, seconds and
//! kilograms; frames are right-handed with z up; a pose in Scheme is `((x y z) (qx qy qz qw))`.
#![warn(missing_docs)]

#[cfg(feature = "bench")]
pub mod bench;
#[cfg(feature = "bench")]
pub mod bench_scene;
pub mod containers;
pub mod costmap;
pub mod designators;
pub mod examples;
pub mod geometry;
pub mod lisp_bindings;
pub mod memory;
pub mod motion;
pub mod panics;
pub mod physics;
pub mod pictures;
pub mod predicates;
pub mod projection;
pub mod render;
pub mod robot;
pub mod testing;
pub mod world;

pub use lisp_bindings::{
    CompiledFile, EvalError, EvalErrorKind, Interrupter, Sandbox, Session, SessionTemplate, Value,
};
