//! The end of an experiment: once no job is left, a worker whose lanes have
//! emptied takes half the runs of one still busy, so that both cores finish
//! together (and fewer runs a batch step alone, which is cheaper) instead of
//! one stepping its last runs while the other waits. A run is stepped bit for
//! bit the same in any batch on any thread, so where it finishes changes no
//! result.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, PoisonError};
use std::time::Duration;

use super::pool::Stop;

/// How long an idle worker sleeps between looks for runs.
const NAP: Duration = Duration::from_micros(200);

/// Runs on offer, and who is busy or waiting for them.
pub(crate) struct Handoff<R> {
    state: Mutex<State<R>>,
    /// Workers waiting for an offer, readable without the lock (the busy
    /// look at it every step).
    waiting: AtomicUsize,
}

struct State<R> {
    offered: Vec<Vec<R>>,
    /// Workers that hold runs or may still take jobs.
    busy: usize,
    /// Workers waiting, not yet sent an offer.
    waiting: usize,
}

impl<R> Default for Handoff<R> {
    fn default() -> Self {
        Self {
            state: Mutex::new(State {
                offered: Vec::new(),
                busy: 0,
                waiting: 0,
            }),
            waiting: AtomicUsize::new(0),
        }
    }
}

impl<R> Handoff<R> {
    fn state(&self) -> std::sync::MutexGuard<'_, State<R>> {
        self.state.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// A worker starts (a worker the pool did not grant never counts).
    pub fn join(&self) {
        self.state().busy += 1;
    }

    /// True when some worker waits for runs.
    pub fn wanted(&self) -> bool {
        self.waiting.load(Ordering::Relaxed) > 0
    }

    /// Offer `runs` to a waiting worker; given back when none waits any
    /// more.
    pub fn offer(&self, runs: Vec<R>) -> Option<Vec<R>> {
        let mut s = self.state();
        if s.waiting == 0 {
            return Some(runs);
        }
        s.waiting -= 1;
        self.waiting.store(s.waiting, Ordering::Relaxed);
        s.offered.push(runs);
        None
    }

    /// An idle worker's wait: runs offered to it, or `None` once no worker
    /// is busy (nothing can be offered any more) or a worker has panicked.
    pub fn wait(&self, stop: &Stop) -> Option<Vec<R>> {
        let mut announced = false;
        loop {
            {
                let mut s = self.state();
                if let Some(runs) = s.offered.pop() {
                    if announced {
                        s.busy += 1;
                    } else {
                        // An offer sent to another waiter: that one still waits.
                        s.waiting += 1;
                        self.waiting.store(s.waiting, Ordering::Relaxed);
                    }
                    return Some(runs);
                }
                if !announced {
                    announced = true;
                    s.busy -= 1;
                    s.waiting += 1;
                    self.waiting.store(s.waiting, Ordering::Relaxed);
                }
                if s.busy == 0 {
                    return None;
                }
            }
            if stop.requested() {
                return None;
            }
            std::thread::sleep(NAP);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_waiting_worker_takes_the_offer_and_the_last_one_ends_the_wait() {
        let (handoff, stop) = (Handoff::<u32>::default(), Stop::default());
        handoff.join();
        handoff.join();
        assert!(!handoff.wanted());
        assert_eq!(handoff.offer(vec![1]), Some(vec![1]), "no one waits");
        std::thread::scope(|scope| {
            let waiter = scope.spawn(|| handoff.wait(&stop));
            while !handoff.wanted() {
                std::thread::yield_now();
            }
            assert_eq!(handoff.offer(vec![7, 8]), None);
            assert_eq!(waiter.join().unwrap(), Some(vec![7, 8]));
        });
        // Both busy again; each goes idle in turn, and the second ends it.
        std::thread::scope(|scope| {
            let first = scope.spawn(|| handoff.wait(&stop));
            while !handoff.wanted() {
                std::thread::yield_now();
            }
            assert_eq!(handoff.wait(&stop), None, "the other is waiting, not busy");
            assert_eq!(first.join().unwrap(), None);
        });
    }
}
