//! The signals that end the program from outside: SIGINT, SIGTERM, SIGHUP and
//! SIGQUIT. A thread of its own waits for them; on the first it removes the
//! temporary files of writes in progress, gives the terminal back if the
//! explorer holds it (raw mode off, main screen, cursor shown, no mouse
//! reports), and then dies of the same signal, so the parent sees the
//! conventional status (a shell prints 128 + the signal's number).

use std::io::Write;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::Duration;

use crossterm::event::DisableMouseCapture;
use crossterm::terminal::{LeaveAlternateScreen, disable_raw_mode};
use signal_hook::consts::{SIGHUP, SIGINT, SIGQUIT, SIGTERM};
use signal_hook::iterator::Signals;

use crate::sim::store::temporaries;

/// The signals handled.
pub const HANDLED: [i32; 4] = [SIGINT, SIGTERM, SIGHUP, SIGQUIT];

/// How long the handler waits for the terminal to be given back: a terminal
/// that no longer reads (a closed window) must not keep the process alive.
const RESTORE_WAIT: Duration = Duration::from_secs(1);

/// Set while the explorer has the terminal in raw mode.
static TERMINAL_HELD: AtomicBool = AtomicBool::new(false);

/// Start the thread that waits for the handled signals. Call once, first
/// thing in `main`.
pub fn install() -> std::io::Result<()> {
    let mut signals = Signals::new(HANDLED)?;
    std::thread::Builder::new()
        .name("alvis-signals".into())
        .spawn(move || {
            if let Some(signal) = signals.forever().next() {
                die_of(signal);
            }
        })?;
    Ok(())
}

/// While the guard lives, a handled signal gives the terminal back before the
/// process ends.
pub struct TerminalGuard(());

/// The explorer's call once its terminal is set up.
pub fn guard_terminal() -> TerminalGuard {
    TERMINAL_HELD.store(true, Ordering::SeqCst);
    TerminalGuard(())
}

impl Drop for TerminalGuard {
    fn drop(&mut self) {
        TERMINAL_HELD.store(false, Ordering::SeqCst);
    }
}

/// Undo what the explorer did to the terminal. It runs on a thread of its own
/// that keeps standard output locked until the process is gone, so a frame
/// half drawn by the main thread lands on the alternate screen being left and
/// nothing is drawn after it.
fn restore_terminal() {
    // The terminal's mode is set on its device, not through standard output,
    // so it is restored even when a write to the screen blocks.
    let _ = disable_raw_mode();
    let (done, finished) = mpsc::channel();
    let spawned = std::thread::Builder::new().spawn(move || {
        let mut out = std::io::stdout().lock();
        let _ = crossterm::execute!(
            out,
            DisableMouseCapture,
            crossterm::event::DisableBracketedPaste,
            LeaveAlternateScreen,
            crossterm::cursor::Show
        );
        let _ = out.flush();
        let _ = done.send(());
        loop {
            std::thread::park();
        }
    });
    if spawned.is_ok() {
        let _ = finished.recv_timeout(RESTORE_WAIT);
    }
}

/// Clean up, then end the process by `signal`'s default action.
fn die_of(signal: i32) {
    if TERMINAL_HELD.load(Ordering::SeqCst) {
        restore_terminal();
    }
    temporaries::while_removed(|| {
        let _ = signal_hook::low_level::emulate_default_handler(signal);
        // Not reached: the default action of every handled signal ends the
        // process. Should it return, end with the status a shell would show.
        std::process::exit(128 + signal);
    });
}
