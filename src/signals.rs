//! The signals that end the program from outside: SIGINT, SIGTERM, SIGHUP and
//! SIGQUIT. A thread of its own waits for them; on the first it removes the
//! temporary files of writes in progress, gives the terminal back if the
//! explorer holds it (raw mode off, main screen, cursor shown, no mouse
//! reports), and then dies of the same signal, so the parent sees the
//! conventional status (a shell prints 128 + the signal's number).
//!
//! And job control: SIGTSTP (from `kill`, or `^Z`, which raw mode delivers
//! as a key and the explorer sends to its job) gives the terminal back and
//! stops the process; SIGCONT takes the terminal again and asks for a full
//! redraw. With no shell to continue it (the explorer started as a tmux
//! pane's command, say) a stop is ignored, as the kernel ignores one sent to
//! an orphaned process group, rather than leave it stopped for good.

use std::io::Write;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::Duration;

use crossterm::event::{DisableBracketedPaste, DisableMouseCapture, EnableBracketedPaste, EnableMouseCapture};
use crossterm::terminal::{EnterAlternateScreen, LeaveAlternateScreen, disable_raw_mode, enable_raw_mode};
use signal_hook::consts::{SIGCONT, SIGHUP, SIGINT, SIGQUIT, SIGTERM, SIGTSTP};
use signal_hook::iterator::Signals;

use crate::sim::store::temporaries;

/// The signals handled.
pub const HANDLED: [i32; 4] = [SIGINT, SIGTERM, SIGHUP, SIGQUIT];

/// How long the handler waits for the terminal to be given back: a terminal
/// that no longer reads (a closed window) must not keep the process alive.
const RESTORE_WAIT: Duration = Duration::from_secs(1);

/// Set while the explorer has the terminal in raw mode.
static TERMINAL_HELD: AtomicBool = AtomicBool::new(false);

/// Set when the terminal was taken again after a stop: the screen must be
/// drawn afresh.
static REDRAW: AtomicBool = AtomicBool::new(false);

/// Set while the terminal is given back for a stop.
static RELEASED: AtomicBool = AtomicBool::new(false);

/// Start the threads that wait for the handled signals and for job
/// control. Call once, first thing in `main`.
pub fn install() -> std::io::Result<()> {
    let mut signals = Signals::new(HANDLED)?;
    std::thread::Builder::new()
        .name("alvis-signals".into())
        .spawn(move || {
            if let Some(signal) = signals.forever().next() {
                die_of(signal);
            }
        })?;
    let mut jobs = Signals::new([SIGTSTP, SIGCONT])?;
    std::thread::Builder::new()
        .name("alvis-job-control".into())
        .spawn(move || {
            for signal in jobs.forever() {
                if signal == SIGTSTP {
                    stop();
                } else {
                    resume();
                }
            }
        })?;
    Ok(())
}

/// Stop the job as a shell's `^Z` would (the explorer's key for it);
/// false, doing nothing, when no shell can continue it.
pub fn suspend() -> bool {
    if !resumable() {
        return false;
    }
    // Before the job stops: once the shell has the terminal back, a
    // process of the stopped job that changes its mode is stopped itself.
    give_back(&mut std::io::stdout().lock());
    if rustix::process::kill_current_process_group(rustix::process::Signal::TSTP).is_err() {
        resume();
        return false;
    }
    // The caller (the explorer's loop) waits as a stopped process would
    // until the job is continued: drawing or reading the terminal after the
    // shell has taken it back would stop the process a second time
    // (SIGTTOU, SIGTTIN), after `fg`.
    while RELEASED.load(Ordering::SeqCst) {
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    true
}

/// Whether a job-control shell can continue the process once stopped: it
/// runs in a process group of its own, not its session leader's (which a
/// shell without job control, or no shell, leaves it in).
fn resumable() -> bool {
    let leader = rustix::process::getsid(None);
    leader.is_ok_and(|leader| leader != rustix::process::getpgrp())
}

/// Whether the terminal was taken again since the last call: draw it all.
pub fn take_redraw() -> bool {
    REDRAW.swap(false, Ordering::SeqCst)
}

/// SIGTSTP: give the terminal back, then stop. Standard output stays locked
/// until the process is continued, so no frame lands on the shell's screen.
fn stop() {
    if !resumable() {
        return;
    }
    let mut out = std::io::stdout().lock();
    give_back(&mut out);
    let _ = signal_hook::low_level::emulate_default_handler(SIGTSTP);
}

/// Raw mode off, main screen, cursor shown, no mouse reports, once per stop.
fn give_back(out: &mut std::io::StdoutLock<'_>) {
    if !TERMINAL_HELD.load(Ordering::SeqCst) || RELEASED.swap(true, Ordering::SeqCst) {
        return;
    }
    let _ = disable_raw_mode();
    leave_screen(out);
}

/// Main screen, cursor shown, no mouse or paste reports (raw mode is the
/// terminal device's, set apart).
fn leave_screen(out: &mut std::io::StdoutLock<'_>) {
    let _ = crossterm::execute!(
        out,
        DisableMouseCapture,
        DisableBracketedPaste,
        LeaveAlternateScreen,
        crossterm::cursor::Show
    );
    let _ = out.flush();
}

/// SIGCONT: take the terminal again as the explorer set it up, and ask for
/// a full redraw (the shell drew over it, or it was stopped from outside).
fn resume() {
    if !TERMINAL_HELD.load(Ordering::SeqCst) {
        return;
    }
    // Stopped by SIGSTOP, which cannot be caught, it still holds the
    // terminal: only the screen needs drawing again.
    if !RELEASED.swap(false, Ordering::SeqCst) {
        REDRAW.store(true, Ordering::SeqCst);
        return;
    }
    let mut out = std::io::stdout().lock();
    let _ = enable_raw_mode();
    let _ = crossterm::execute!(
        out,
        EnterAlternateScreen,
        EnableMouseCapture,
        EnableBracketedPaste,
        crossterm::cursor::Hide
    );
    let _ = out.flush();
    REDRAW.store(true, Ordering::SeqCst);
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
        leave_screen(&mut out);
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
