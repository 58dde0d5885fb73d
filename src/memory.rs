//! Counting what a session allocates, for its memory limit
//! ([`Session::set_memory_limit`](crate::Session::set_memory_limit)).
//!
//! Steel keeps no account of its heap, so the count is taken where every allocation
//! passes: [`CountingAllocator`], the program's global allocator (the `spatula` command
//! installs it; an embedder that wants memory limits installs it in its own binary with
//! `#[global_allocator]`). While a thread has a [`Meter`] entered, what it allocates is
//! added to the meter and what it frees taken off, so the meter reads the bytes an
//! evaluation holds now; a watchdog thread compares it with the limit. Allocations of other
//! threads (a search's worker threads) are not charged. Without the allocator installed
//! nothing is counted, and [`installed`] says so.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicI64, Ordering};
use std::sync::Arc;

/// The system allocator, counting each thread's allocations into the [`Meter`] it has
/// entered, if any.
pub struct CountingAllocator;

thread_local! {
    /// The meter this thread's allocations are charged to (null: none). Const-initialised
    /// and without a destructor, so reading it never allocates.
    static CHARGED: Cell<*const AtomicI64> = const { Cell::new(std::ptr::null()) };
}

fn charge(bytes: i64) {
    let _ = CHARGED.try_with(|c| {
        let p = c.get();
        if !p.is_null() {
            // SAFETY: the pointer is set only by `Meter::enter`, whose guard keeps the
            // meter's `Arc` alive until it resets the pointer.
            unsafe { (*p).fetch_add(bytes, Ordering::Relaxed) };
        }
    });
}

// SAFETY: every call is passed to `System` unchanged; the counting only reads and writes
// an atomic integer.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = System.alloc(layout);
        if !p.is_null() {
            charge(layout.size() as i64);
        }
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        let p = System.alloc_zeroed(layout);
        if !p.is_null() {
            charge(layout.size() as i64);
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout);
        charge(-(layout.size() as i64));
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let p = System.realloc(ptr, layout, new_size);
        if !p.is_null() {
            charge(new_size as i64 - layout.size() as i64);
        }
        p
    }
}

/// An account of bytes: what the threads that entered it allocated and have not freed.
#[derive(Clone, Debug, Default)]
pub struct Meter(Arc<AtomicI64>);

impl Meter {
    /// A meter at zero.
    pub fn new() -> Meter {
        Meter::default()
    }

    /// Bytes allocated and not freed while entered (negative when more was freed than
    /// allocated: memory held from before).
    pub fn bytes(&self) -> i64 {
        self.0.load(Ordering::Relaxed)
    }

    /// Back to zero.
    pub fn reset(&self) {
        self.0.store(0, Ordering::Relaxed);
    }

    /// Charges this thread's allocations to the meter until the guard is dropped (then to
    /// the meter entered before, if any).
    pub fn enter(&self) -> MeterGuard {
        let keep = self.0.clone();
        let previous = CHARGED.with(|c| c.replace(Arc::as_ptr(&keep)));
        MeterGuard {
            previous,
            _keep: keep,
        }
    }
}

/// Charges allocations to a meter while it lives ([`Meter::enter`]).
pub struct MeterGuard {
    previous: *const AtomicI64,
    _keep: Arc<AtomicI64>,
}

impl Drop for MeterGuard {
    fn drop(&mut self) {
        let previous = self.previous;
        CHARGED.with(|c| c.set(previous));
    }
}

/// The smallest and largest memory limit a session takes, bytes (1 MiB, 1 TiB).
pub const LIMITS: (u64, u64) = (1 << 20, 1 << 40);

/// Checks a memory limit against [`LIMITS`]; the message names it and the range.
pub fn check_limit(bytes: u64) -> Result<(), String> {
    let (lo, hi) = LIMITS;
    if (lo..=hi).contains(&bytes) {
        Ok(())
    } else {
        Err(format!(
            "a memory limit of {bytes} bytes: it must be from {lo} (1 MiB) to {hi} (1 TiB) bytes, or none"
        ))
    }
}

/// Whether the program counts allocations ([`CountingAllocator`] is its global allocator).
pub fn installed() -> bool {
    let m = Meter::new();
    let _in = m.enter();
    let kept = std::hint::black_box(vec![0u8; 4096]);
    let counted = m.bytes() >= 4096;
    drop(kept);
    counted
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn without_the_allocator_nothing_is_counted() {
        // The library's unit tests run on the system allocator.
        assert!(!installed());
        let m = Meter::new();
        let _in = m.enter();
        let v = std::hint::black_box(vec![1u8; 1 << 20]);
        assert_eq!(m.bytes(), 0);
        drop(v);
    }
}
