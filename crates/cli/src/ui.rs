//! What the program says on standard error besides errors: warnings and progress, both silenced
//! by `--quiet`.

use std::sync::atomic::{AtomicBool, Ordering};

static QUIET: AtomicBool = AtomicBool::new(false);

/// Sets the `--quiet` flag for the rest of the process.
pub fn set_quiet(quiet: bool) {
    QUIET.store(quiet, Ordering::Relaxed);
}

/// Whether `--quiet` was given.
pub fn quiet() -> bool {
    QUIET.load(Ordering::Relaxed)
}

/// Prints `warning: {message}` on standard error unless `--quiet`.
pub fn warn(message: impl std::fmt::Display) {
    if !quiet() {
        eprintln!("warning: {message}");
    }
}
