//! A last line of defence against panics inside dependencies (the `gltf` crate has known ones:
//! SETUP.md). Glint validates inputs before handing them over; this turns anything left into
//! an error. While a guarded call runs, `is_active` tells a panic hook to stay quiet.

use std::cell::Cell;
use std::panic::{catch_unwind, AssertUnwindSafe};

thread_local! {
    static ACTIVE: Cell<bool> = const { Cell::new(false) };
}

/// Whether the current thread is inside `catch` (panic hooks should not print).
pub fn is_active() -> bool {
    ACTIVE.with(Cell::get)
}

/// Runs `f`, turning a panic into `Err(message)`.
pub fn catch<T>(f: impl FnOnce() -> T) -> Result<T, String> {
    let previous = ACTIVE.with(|a| a.replace(true));
    let result = catch_unwind(AssertUnwindSafe(f));
    ACTIVE.with(|a| a.set(previous));
    result.map_err(|payload| {
        payload
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| payload.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown panic".into())
    })
}
