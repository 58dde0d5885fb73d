//! Any bytes as an STL, OBJ or Collada file (the first byte picks the format): an error or
//! a mesh, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use spatula::world::{mesh_shape, MeshMode};

fuzz_target!(init: {
    // A panic of a reader library that spatula catches (and reports as an error) is not a
    // crash: replace libfuzzer's abort-on-panic hook; a panic crossing spatula's API
    // still aborts through libfuzzer's own catch.
    std::panic::set_hook(Box::new(|_| {}));
}, |data: &[u8]| {
    let Some((&pick, bytes)) = data.split_first() else {
        return;
    };
    let ext = ["stl", "obj", "dae"][pick as usize % 3];
    let mode = if pick & 4 == 0 {
        MeshMode::Convex
    } else {
        MeshMode::Triangles
    };
    let dir = std::env::temp_dir().join(format!("spatula-fuzz-{}", std::process::id()));
    let _ = std::fs::create_dir_all(&dir);
    let path = dir.join(format!("input.{ext}"));
    if std::fs::write(&path, bytes).is_ok() {
        let _ = mesh_shape(&path, mode, [1.0; 3]);
    }
});
