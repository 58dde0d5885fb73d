//! Where the benchmark says how far it got: the section under way, and per seed of the
//! query the candidates tried and rejected per conjunct. `spatula bench` shows it as a
//! progress bar on a terminal; by default it goes nowhere.

use std::sync::Mutex;

type Sink = Box<dyn Fn(&str) + Send>;

static SINK: Mutex<Option<Sink>> = Mutex::new(None);

/// Sends progress lines to `sink` from now on (`None`: nowhere).
pub fn set_sink(sink: Option<Sink>) {
    *SINK.lock().unwrap_or_else(|e| e.into_inner()) = sink;
}

/// Reports `line`.
pub fn note(line: &str) {
    if let Some(f) = SINK.lock().unwrap_or_else(|e| e.into_inner()).as_ref() {
        f(line);
    }
}
