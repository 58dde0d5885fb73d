//! The signatures of every Scheme-visible Rust function, recorded as modules are built:
//! `(module, name, params)`. The REPL's completion and help read them.

use std::sync::Mutex;

static SIGNATURES: Mutex<Vec<(String, &'static str, &'static str)>> = Mutex::new(Vec::new());

pub(crate) fn record(module: &str, name: &'static str, params: &'static str) {
    let mut s = SIGNATURES.lock().unwrap_or_else(|p| p.into_inner());
    if !s.iter().any(|(_, n, _)| *n == name) {
        s.push((module.to_string(), name, params));
    }
}

/// Every recorded `(module, name, params)`, in registration order. Filled the first time a
/// session is created.
pub fn all() -> Vec<(String, &'static str, &'static str)> {
    SIGNATURES.lock().unwrap_or_else(|p| p.into_inner()).clone()
}
