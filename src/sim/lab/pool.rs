//! Worker threads for the headless experiments, built so that nothing hangs:
//! the caller hears progress a few times a second and returns the moment the
//! last worker ends; a worker that panics makes the others stop at their next
//! check and the panic is raised again in the caller (a bug: exit 101, with
//! the panic's message); a thread the system refuses to start means fewer
//! workers, and with none the caller does the work itself.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::Duration;

/// Set when the workers should stop early: a worker has panicked.
#[derive(Debug, Default)]
pub(crate) struct Stop(AtomicBool);

impl Stop {
    /// True once some worker has panicked.
    pub fn requested(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }
}

/// Raises the stop flag if its worker unwinds.
struct StopOnPanic<'a>(&'a Stop);

impl Drop for StopOnPanic<'_> {
    fn drop(&mut self) {
        if std::thread::panicking() {
            self.0.0.store(true, Ordering::Relaxed);
        }
    }
}

/// How often the caller's `tick` runs while the workers are busy.
const TICK: Duration = Duration::from_millis(100);

/// Run `work` on up to `threads` workers (each call of `work` takes jobs
/// until none are left or [`Stop`] is raised), calling `tick` while they run
/// and once at the end. Returns how many workers ran (zero: the caller did
/// the work).
pub(crate) fn run(threads: u32, work: &(dyn Fn(&Stop) + Sync), tick: &mut dyn FnMut()) -> u32 {
    run_with(threads, &|_| true, work, tick)
}

/// [`run`], where `granted(index)` false stands for the system refusing to
/// start worker `index` (as `ulimit -u` makes it do).
pub(crate) fn run_with(
    threads: u32,
    granted: &dyn Fn(u32) -> bool,
    work: &(dyn Fn(&Stop) + Sync),
    tick: &mut dyn FnMut(),
) -> u32 {
    let stop = Stop::default();
    let (alive, finished) = mpsc::channel::<()>();
    let started = std::thread::scope(|scope| {
        let mut handles = Vec::new();
        for index in 0..threads.max(1) {
            let alive = alive.clone();
            let stop = &stop;
            let body = Box::new(move || {
                let _guard = StopOnPanic(stop);
                work(stop);
                drop(alive);
            });
            let thread = std::thread::Builder::new().name(format!("alvis-worker-{index}"));
            let spawned = if granted(index) {
                thread.spawn_scoped(scope, body)
            } else {
                Err(std::io::Error::other("refused"))
            };
            match spawned {
                Ok(handle) => handles.push(handle),
                Err(_) => break,
            }
        }
        drop(alive);
        if handles.is_empty() {
            work(&stop);
            return 0;
        }
        // Every worker holds a sender: the channel disconnects the moment the
        // last one ends, normally or by a panic.
        while let Err(mpsc::RecvTimeoutError::Timeout) = finished.recv_timeout(TICK) {
            tick();
        }
        let count = handles.len() as u32;
        for handle in handles {
            if let Err(panic) = handle.join() {
                std::panic::resume_unwind(panic);
            }
        }
        count
    });
    tick();
    started
}

#[cfg(test)]
mod tests {
    use std::sync::atomic::AtomicU32;
    use std::time::Instant;

    use super::*;

    /// Work that takes jobs from a counter until none are left.
    fn jobs(total: u32, done: &AtomicU32, next: &AtomicU32, stop: &Stop, panic_at: Option<u32>) {
        while !stop.requested() {
            let job = next.fetch_add(1, Ordering::Relaxed);
            if job >= total {
                return;
            }
            assert_ne!(Some(job), panic_at, "job {job} fails");
            std::thread::sleep(Duration::from_millis(2));
            done.fetch_add(1, Ordering::Relaxed);
        }
    }

    #[test]
    fn every_job_runs_once_on_the_workers() {
        let (done, next) = (AtomicU32::new(0), AtomicU32::new(0));
        let mut ticks = 0;
        let workers = run(3, &|stop| jobs(20, &done, &next, stop, None), &mut || ticks += 1);
        assert_eq!((workers, done.load(Ordering::Relaxed)), (3, 20));
        assert!(ticks >= 1);
    }

    #[test]
    fn a_panicking_job_stops_the_others_and_is_raised_without_hanging() {
        let (done, next) = (AtomicU32::new(0), AtomicU32::new(0));
        let start = Instant::now();
        let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            run(2, &|stop| jobs(100_000, &done, &next, stop, Some(5)), &mut || {})
        }));
        assert!(result.is_err(), "the panic reaches the caller");
        assert!(start.elapsed() < Duration::from_secs(5));
        assert!(done.load(Ordering::Relaxed) < 1000, "the other worker stopped early");
    }

    #[test]
    fn refused_threads_mean_fewer_workers_or_none() {
        for (limit, expected) in [(1, 1), (0, 0)] {
            let (done, next) = (AtomicU32::new(0), AtomicU32::new(0));
            let workers = run_with(
                4,
                &|index| index < limit,
                &|stop| jobs(10, &done, &next, stop, None),
                &mut || {},
            );
            assert_eq!((workers, done.load(Ordering::Relaxed)), (expected, 10));
        }
    }
}
