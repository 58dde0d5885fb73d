//! spatula inside a Rust program: load a scene, ask a location designator where the cup
//! should go, print the pose, and check it with the Rust predicates directly.
//!
//!     cargo run --release --example embed                 # the default kitchen
//!     cargo run --release --example embed -- SCENE.scm    # a scene file: its last value,
//!                                                          # or its (current-world)
//!
//! A `Session` is one Scheme interpreter with spatula's vocabulary; keep one per thread
//! (not in a `thread_local`: Steel's own thread-locals may be gone when it is dropped).

use std::error::Error;

use spatula::physics::StabilityParams;
use spatula::predicates::{self, ReachParams};
use spatula::Session;

fn main() -> Result<(), Box<dyn Error>> {
    let mut session = Session::with_seed(0)?;

    // The scene: a file's last value when it is a world, else the session's belief state.
    let world = match std::env::args().nth(1) {
        Some(file) => {
            let values = session.eval_file(std::path::Path::new(&file))?;
            match values.iter().rev().find_map(|v| v.as_world()) {
                Some(w) => w,
                None => session.current_world(),
            }
        }
        None => session.current_world(),
    };
    println!(
        "scene: {} objects: {}",
        world.len(),
        world.names().join(" ")
    );
    session.set_current_world(world.clone());

    // Ask in Scheme: the paper's Fig. 7 designator. A failed search is an `EvalError`
    // whose message says what was tried and why each candidate was turned down.
    let answer = session.eval(
        "(reference (a location ((on counter) (for cup-1) (visible mondamin) (in-reach cup-1))))",
    )?;
    let pose = answer
        .last()
        .and_then(|v| v.as_pose())
        .ok_or("the designator did not give a pose")?;
    let [x, y, z] = pose.xyz();
    println!(
        "put cup-1 at ({x:.3} {y:.3} {z:.3}), yaw {:.2} rad",
        pose.yaw()
    );

    // Check it in Rust: the same predicates the designator used, on a world value.
    let placed = world.move_object("cup-1", pose)?;
    let stable = predicates::stable(&placed, "cup-1", &StabilityParams::default())?;
    let reachable = predicates::reachable(&placed, "pr2", "cup-1", None, &ReachParams::default())?;
    println!("there cup-1 is stable: {stable}, reachable by pr2: {reachable}");
    Ok(())
}
