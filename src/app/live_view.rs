//! What the screen shows of the timeline and the live parameters: the
//! timeline bar's marks and the panel's rows, made by the ALVIS scene.

use super::timeline::Timeline;
use crate::sim::model::preset::Preset;
use crate::sim::model::run::bins::share;
use crate::sim::model::run::live::{self, Value};

/// Columns of goal marks the worker sends; the bar resamples them to its
/// width.
pub const BINS: usize = 240;

/// Where the iteration on screen is in the whole run.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TimelineView {
    /// The first iteration that can be revisited.
    pub base: u64,
    /// The iteration shown.
    pub position: u64,
    /// The furthest reached: now.
    pub now: u64,
    /// Goals achieved in each of `BINS` (240) equal spans of `0..=now`.
    pub achieved: Vec<u32>,
}

impl TimelineView {
    /// The bar of `timeline`.
    pub fn of(timeline: &Timeline) -> Self {
        let now = timeline.frontier();
        let mut achieved = vec![0u32; BINS];
        // A folded bin's achieved goals, spread over the columns it spans.
        for (start, end, folded) in timeline.folded().spans() {
            let (first, last) = (bin(start, now), bin(end.saturating_sub(1), now));
            let columns = (last - first + 1) as u64;
            let goals = folded.goals - folded.capped - folded.interrupted;
            for (i, column) in achieved[first..=last].iter_mut().enumerate() {
                let mine = share(goals, i as u64 + 1, columns) - share(goals, i as u64, columns);
                *column = column.saturating_add(u32::try_from(mine).unwrap_or(u32::MAX));
            }
        }
        let mut walk = Walk::new(now);
        for (at, goal) in timeline.ends() {
            let column = walk.bin(at);
            if !goal.capped && !goal.interrupted {
                achieved[column] += 1;
            }
        }
        Self {
            base: timeline.base(),
            position: timeline.run().total_iterations,
            now,
            achieved,
        }
    }

    /// The iteration shown is not the furthest reached.
    pub fn revisiting(&self) -> bool {
        self.position < self.now
    }
}

/// The bin of iteration `at` in `0..=now`.
pub fn bin(at: u64, now: u64) -> usize {
    ((u128::from(at) * BINS as u128) / (u128::from(now) + 1)) as usize
}

/// The first iteration of bin `b` in `0..=now`: the least `at` with
/// `at · BINS ≥ b · (now + 1)`.
fn first_of(b: usize, now: u64) -> u64 {
    (b as u128 * (u128::from(now) + 1)).div_ceil(BINS as u128) as u64
}

/// [`bin`] of each of a nondecreasing sequence of iterations, found by
/// walking the bins' boundaries rather than by a division each: a view bins
/// every goal end kept (up to 100,999 of them), thirty times a second.
struct Walk {
    now: u64,
    bin: usize,
    /// The first iteration of the next bin.
    next: u64,
}

impl Walk {
    fn new(now: u64) -> Self {
        Self {
            now,
            bin: 0,
            next: first_of(1, now),
        }
    }

    fn bin(&mut self, at: u64) -> usize {
        while self.bin + 1 < BINS && at >= self.next {
            self.bin += 1;
            self.next = first_of(self.bin + 1, self.now);
        }
        self.bin
    }
}

/// One row of the parameter panel.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamView {
    /// Its `--set` name.
    pub name: &'static str,
    /// Its value now.
    pub value: Value,
    /// Its value in the preset the run started from.
    pub preset: Value,
    /// Its value in the preset as named on the command line, before
    /// `--set`: the status stars what differs from it.
    pub named: Value,
}

impl ParamView {
    /// Whether it differs from the preset's value.
    pub fn changed(&self) -> bool {
        self.value != self.preset
    }

    /// Whether it differs from the preset as named.
    pub fn changed_from_named(&self) -> bool {
        self.value != self.named
    }

    /// The panel's rows for a run of `now`, started from `start`, which
    /// was `named` before `--set`.
    pub fn rows(now: &Preset, start: &Preset, named: &Preset) -> Vec<Self> {
        live::shown(now)
            .map(|l| Self {
                name: l.name,
                value: l.value(now),
                preset: l.value(start),
                named: l.value(named),
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::model::rng::SimRng;

    #[test]
    fn walking_the_bins_gives_each_iteration_its_bin() {
        let mut rng = SimRng::seed_from(5);
        for now in [0, 1, 7, 239, 240, 241, 1_000, 123_457, 10_000_000, u64::MAX / 2] {
            let mut walk = Walk::new(now);
            let mut at = 0;
            while at <= now {
                assert_eq!(walk.bin(at), bin(at, now), "{at} of {now}");
                // Steps of every size, zero included: goals can end together.
                let step = (rng.unit() * rng.unit() * (now as f64 / 50.0 + 3.0)) as u64;
                match at.checked_add(step) {
                    Some(next) => at = next,
                    None => break,
                }
            }
            assert_eq!(walk.bin(now), bin(now, now), "the last of {now}");
        }
    }
}
