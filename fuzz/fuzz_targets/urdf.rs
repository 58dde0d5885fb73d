//! Any text as a URDF: an error or a model, never a panic or a hang.
#![no_main]

use libfuzzer_sys::fuzz_target;
use spatula::robot::{parse_urdf, UrdfOptions};

fuzz_target!(init: {
    // A panic of a reader library that spatula catches (and reports as an error) is not a
    // crash: replace libfuzzer's abort-on-panic hook; a panic crossing spatula's API
    // still aborts through libfuzzer's own catch.
    std::panic::set_hook(Box::new(|_| {}));
}, |data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = parse_urdf(text, None, "fuzz.urdf", &UrdfOptions::default());
    }
});
