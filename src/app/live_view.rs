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
        for (at, goal) in timeline.ends() {
            if !goal.capped && !goal.interrupted {
                achieved[bin(at, now)] += 1;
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
