//! Panics spatula catches: a reader library's (mesh-loader) or one of Steel's
//! known host panics is turned into an error at the boundary where it is caught. While a
//! thread is inside such a boundary, [`is_caught`] says so, so that a program's panic
//! hook can stay quiet about panics that become errors (the `spatula` command's does).

use std::cell::Cell;
use std::panic::UnwindSafe;

thread_local! {
    static CATCHING: Cell<u32> = const { Cell::new(0) };
}

/// `std::panic::catch_unwind`, counted: [`is_caught`] is true on this thread meanwhile.
pub fn catch<R>(f: impl FnOnce() -> R + UnwindSafe) -> std::thread::Result<R> {
    CATCHING.with(|c| c.set(c.get() + 1));
    let r = std::panic::catch_unwind(f);
    CATCHING.with(|c| c.set(c.get() - 1));
    r
}

/// Whether a panic on this thread now would be caught by spatula and reported as an error.
pub fn is_caught() -> bool {
    CATCHING.with(|c| c.get() > 0)
}

/// What a caught panic said.
pub fn text(p: &Box<dyn std::any::Any + Send>) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic".to_string())
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn a_caught_panic_is_known_to_be_caught_and_keeps_its_message() {
        assert!(!is_caught());
        let inside = catch(is_caught).unwrap();
        assert!(inside);
        let hook = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        let p = catch(|| panic!("bad {}", 42)).unwrap_err();
        std::panic::set_hook(hook);
        assert_eq!(text(&p), "bad 42");
        assert!(!is_caught());
    }
}
