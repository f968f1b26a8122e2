//! SIGINT/SIGTERM: the first one only raises a flag that the simulate loop checks after each
//! step (it then writes a checkpoint and exits with [`EXIT_CODE`]); a second one ends the
//! process at once.

use std::sync::atomic::{AtomicBool, Ordering};

/// Exit code of a run stopped by SIGINT or SIGTERM (128 + SIGINT, the shell convention).
pub const EXIT_CODE: i32 = 130;

static REQUESTED: AtomicBool = AtomicBool::new(false);

extern "C" fn on_signal(_: libc::c_int) {
    if REQUESTED.swap(true, Ordering::SeqCst) {
        // SAFETY: _exit is async-signal-safe.
        unsafe { libc::_exit(EXIT_CODE) };
    }
}

/// Route SIGINT and SIGTERM to the flag.
pub fn install() {
    let handler = on_signal as extern "C" fn(libc::c_int) as libc::sighandler_t;
    // SAFETY: the handler only touches an atomic and calls _exit, both async-signal-safe.
    unsafe {
        libc::signal(libc::SIGINT, handler);
        libc::signal(libc::SIGTERM, handler);
    }
}

/// Whether a stop was requested.
pub fn requested() -> bool {
    REQUESTED.load(Ordering::SeqCst)
}

/// A run stopped on request, after writing its checkpoint.
#[derive(Debug, thiserror::Error)]
#[error("interrupted at t = {time:.6} s (step {step}); checkpoint written; resume with: {resume}")]
pub struct Interrupted {
    pub time: f64,
    pub step: u64,
    /// The command line that continues the run.
    pub resume: String,
}
