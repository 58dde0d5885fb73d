//! Any text as Scheme source in a session with spatula's whole vocabulary: the session
//! answers (an error is fine) and is still usable afterwards; a hang is stopped by the
//! session's time limit. A panic inside Steel that the session catches (Steel 0.8.3 has a
//! few, see ../shared/notes/dependencies.md) is not a crash: libfuzzer's abort-on-panic
//! hook is replaced so that only a panic crossing the session's boundary ends the run.
#![no_main]

use std::cell::RefCell;
use std::mem::ManuallyDrop;
use std::time::Duration;

use libfuzzer_sys::fuzz_target;
use spatula::Session;

thread_local! {
    // Never dropped: a Steel engine dropped while the thread's locals are torn down panics
    // (Steel's own thread-locals are gone by then), which is not an input's fault.
    static SESSION: ManuallyDrop<RefCell<Option<Session>>> =
        const { ManuallyDrop::new(RefCell::new(None)) };
}

fuzz_target!(|data: &[u8]| {
    let Ok(src) = std::str::from_utf8(data) else {
        return;
    };
    SESSION.with(|cell| {
        let mut cell = cell.borrow_mut();
        let s = cell.get_or_insert_with(|| {
            std::panic::set_hook(Box::new(|_| {}));
            let mut s = Session::new().expect("a session");
            s.set_time_limit(Some(Duration::from_secs(2)));
            s
        });
        let _ = s.eval(src);
        let v = s.eval("(+ 1 2)").expect("the session still answers");
        assert_eq!(v.last().map(|v| v.to_string()).as_deref(), Some("3"));
    });
});
