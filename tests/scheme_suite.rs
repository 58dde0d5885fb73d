//! Contract: every Scheme test file in `tests/scheme/` passes, run the way `spatula test`
//! runs it (a fresh session per file, seed 0). One Rust test per file, and a guard that no
//! file in the folder is left out of this list.

use std::path::Path;

use spatula::testing::{run_file, scheme_files};

const FILES: &[&str] = &[
    "mk-core.scm",
    "mk-constraints.scm",
    "relations.scm",
    "world.scm",
    "physics.scm",
    "bad-input.scm",
    "robots.scm",
    "descriptions.scm",
    "visibility.scm",
    "costmap.scm",
    "designators.scm",
    "plans.scm",
    "containers.scm",
];

fn check(file: &str) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/scheme")
        .join(file);
    let r = run_file(&path, 0).unwrap_or_else(|e| panic!("{file}: {e}"));
    assert!(r.passed > 0, "{file}: no test ran");
    assert_eq!(
        r.failed, 0,
        "{file}: {} failed ({:?}); see the output above",
        r.failed, r.error
    );
}

#[test]
fn every_file_is_listed() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/scheme");
    for f in scheme_files(&dir).unwrap() {
        let name = f.file_name().unwrap().to_str().unwrap().to_string();
        assert!(
            FILES.contains(&name.as_str()),
            "add {name} to FILES in tests/scheme_suite.rs"
        );
    }
}

macro_rules! scheme_tests {
    ($($name:ident => $file:literal),* $(,)?) => {
        $(#[test] fn $name() { check($file); })*
    };
}

scheme_tests! {
    mk_core => "mk-core.scm",
    mk_constraints => "mk-constraints.scm",
    relations => "relations.scm",
    world => "world.scm",
    physics => "physics.scm",
    containers => "containers.scm",
    bad_input => "bad-input.scm",
    descriptions => "descriptions.scm",
    robots => "robots.scm",
    visibility => "visibility.scm",
    costmap => "costmap.scm",
    designators => "designators.scm",
    plans => "plans.scm",
}
