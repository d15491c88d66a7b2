//! A long run's oldest goal records, folded into bins so that the explorer's
//! memory stays bounded however long it runs. The run keeps the newest
//! records in full, at most [`KEEP`] + [`FOLD`] − 1 of them (16 bytes each:
//! about 1.6 MB); past that, each [`FOLD`] oldest records become one bin of
//! their count, capped count and iterations, which is all the statistics
//! (goals achieved and capped, the mean time per goal) read, while the
//! time-per-goal chart draws only the newest records. At most [`BINS`] bins
//! are kept: when they are full, neighbours merge in pairs, so a bin covers
//! more goals the longer the run. A snapshot holds the bins as the run's
//! `folded` field, oldest first, left out while there are none (every
//! snapshot of a run under [`KEEP`] goals is as before).
//!
//! Only the explorer folds (its timeline, `app/timeline/fold.rs`, folds the run
//! and its own copy of the records together); the headless experiment keeps
//! every record, which its per-goal curve needs.

use serde::{Deserialize, Serialize};

use crate::sim::model::error::FieldError;
use crate::sim::model::run::records::GoalRecord;

/// Records kept in full.
pub const KEEP: usize = 100_000;
/// Records folded into one new bin.
pub const FOLD: usize = 1_000;
/// Bins kept.
pub const BINS: usize = 256;

/// Consecutive goals folded into their totals.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GoalBin {
    /// Goals in the bin.
    pub goals: u64,
    /// Of which abandoned at the cap.
    pub capped: u64,
    /// Of which interrupted by a posed goal (left out of files while zero).
    #[serde(default, skip_serializing_if = "crate::sim::model::validate::is_zero")]
    pub interrupted: u64,
    /// Iterations they took.
    pub iterations: u64,
    /// Of which the interrupted goals took (left out of files while zero).
    #[serde(default, skip_serializing_if = "crate::sim::model::validate::is_zero")]
    pub interrupted_iterations: u64,
}

impl GoalBin {
    pub(crate) fn of(records: &[GoalRecord]) -> Self {
        Self {
            goals: records.len() as u64,
            capped: records.iter().filter(|r| r.capped).count() as u64,
            interrupted: records.iter().filter(|r| r.interrupted).count() as u64,
            iterations: records.iter().map(|r| r.iterations).sum(),
            interrupted_iterations: records.iter().filter(|r| r.interrupted).map(|r| r.iterations).sum(),
        }
    }

    fn merged(a: Self, b: Self) -> Self {
        Self {
            goals: a.goals + b.goals,
            capped: a.capped + b.capped,
            interrupted: a.interrupted + b.interrupted,
            iterations: a.iterations + b.iterations,
            interrupted_iterations: a.interrupted_iterations + b.interrupted_iterations,
        }
    }

    /// Whether a run with a cap of `cap` iterations per goal could have made
    /// this bin: every goal takes 1 to `cap` iterations, capped ones `cap`;
    /// an interrupted goal is neither achieved nor capped and ends before
    /// the cap.
    fn is_possible(&self, cap: u64) -> bool {
        let within = |n: u64, least: Option<u64>, most: Option<u64>| {
            least.is_some_and(|l| n >= l) && most.is_some_and(|m| n <= m)
        };
        let achieved = self
            .goals
            .checked_sub(self.capped)
            .and_then(|g| g.checked_sub(self.interrupted));
        let timed = self.iterations.checked_sub(self.interrupted_iterations);
        let (Some(achieved), Some(timed)) = (achieved, timed) else {
            return false;
        };
        self.goals > 0
            && within(
                timed,
                self.capped.checked_mul(cap).and_then(|c| c.checked_add(achieved)),
                (self.capped + achieved).checked_mul(cap),
            )
            && within(
                self.interrupted_iterations,
                Some(self.interrupted),
                self.interrupted.checked_mul(cap),
            )
    }
}

/// The folded goals of a run, oldest first.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct GoalBins(pub Vec<GoalBin>);

impl GoalBins {
    /// True when nothing is folded (the field is then left out of files).
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// The totals over every bin (checked: the bins may come from a file).
    pub fn total(&self) -> Option<GoalBin> {
        self.0.iter().try_fold(GoalBin::default(), |t, b| {
            Some(GoalBin {
                goals: t.goals.checked_add(b.goals)?,
                capped: t.capped.checked_add(b.capped)?,
                interrupted: t.interrupted.checked_add(b.interrupted)?,
                iterations: t.iterations.checked_add(b.iterations)?,
                interrupted_iterations: t.interrupted_iterations.checked_add(b.interrupted_iterations)?,
            })
        })
    }

    /// Each bin with the iterations at which its first goal started and its
    /// last goal ended, oldest first.
    pub fn spans(&self) -> impl Iterator<Item = (u64, u64, &GoalBin)> + '_ {
        self.0.iter().scan(0u64, |at, bin| {
            let start = *at;
            *at = at.saturating_add(bin.iterations);
            Some((start, *at, bin))
        })
    }

    pub(super) fn push(&mut self, bin: GoalBin) {
        if self.0.len() == BINS {
            self.0 = self
                .0
                .chunks(2)
                .map(|p| p.iter().copied().fold(GoalBin::default(), GoalBin::merged))
                .collect();
        }
        self.0.push(bin);
    }

    /// Every bin possible under a cap of `cap` iterations per goal, and at
    /// most [`BINS`] of them.
    pub fn validate(&self, cap: u64) -> Result<(), FieldError> {
        if self.0.len() > BINS {
            return Err(FieldError::new(
                "",
                format!("has {} bins, at most {BINS}", self.0.len()),
            ));
        }
        match self.0.iter().position(|b| !b.is_possible(cap)) {
            Some(i) => Err(FieldError::new(
                format!("[{i}]"),
                format!("is not a bin of goals taking 1 to {cap} iterations, capped ones {cap}"),
            )),
            None => Ok(()),
        }
    }
}

/// The first `part` of `parts` equal shares of `total`, rounded down: the
/// even spreading of a bin's goals or iterations over whatever draws it
/// (`share(t, k, n) − share(t, k − 1, n)` is the k-th share; they sum to t).
pub fn share(total: u64, part: u64, parts: u64) -> u64 {
    (u128::from(total) * u128::from(part) / u128::from(parts)) as u64
}

/// How many of `kept` records `Run::fold_history` folds when it keeps
/// `keep` of them: whole [`FOLD`]s of the excess.
pub fn to_fold(kept: usize, keep: usize) -> usize {
    let excess = kept.saturating_sub(keep);
    excess - excess % FOLD
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::model::run::Run;

    fn record(i: u64) -> GoalRecord {
        GoalRecord {
            goal: (i % 12) as u32,
            iterations: 1 + i % 7,
            capped: i.is_multiple_of(5),
            interrupted: false,
        }
    }

    #[test]
    fn bins_keep_the_totals_and_stay_bounded() {
        let mut bins = GoalBins::default();
        let records: Vec<GoalRecord> = (0..(BINS as u64 + 10) * 4).map(record).collect();
        for chunk in records.chunks(4) {
            bins.push(GoalBin::of(chunk));
        }
        assert!(bins.0.len() <= BINS);
        assert_eq!(bins.total(), Some(GoalBin::of(&records)));
        assert!(bins.0.iter().all(|b| b.goals == 8 || b.goals == 4));
    }

    #[test]
    fn a_bin_a_run_could_not_make_is_named() {
        let bins = GoalBins(vec![
            GoalBin {
                goals: 2,
                capped: 0,
                interrupted: 0,
                iterations: 3,
                interrupted_iterations: 0,
            },
            GoalBin {
                goals: 2,
                capped: 1,
                interrupted: 0,
                iterations: 3,
                interrupted_iterations: 0,
            },
        ]);
        // One capped goal at a cap of 10 takes 10 iterations: 3 is too few.
        let err = bins.validate(10).unwrap_err();
        assert_eq!(err.field, "[1]");
        assert!(bins.validate(2).is_ok());
        assert!(GoalBins(vec![GoalBin::default()]).validate(10).is_err());
        let interrupted = |n| {
            GoalBins(vec![GoalBin {
                goals: 2,
                capped: 1,
                interrupted: n,
                iterations: 12,
                interrupted_iterations: 2 * n,
            }])
        };
        assert!(interrupted(1).validate(10).is_ok());
        assert!(interrupted(2).validate(10).is_err(), "a capped goal is not interrupted");
        let mut slow = interrupted(1);
        slow.0[0].interrupted_iterations = 0;
        assert!(
            slow.validate(10).is_err(),
            "an interrupted goal took at least one iteration"
        );
    }

    #[test]
    fn spans_follow_the_bins_and_interruptions_are_kept() {
        let mut records: Vec<GoalRecord> = (0..6).map(record).collect();
        records[1].interrupted = true;
        let bins = GoalBins(records.chunks(2).map(GoalBin::of).collect());
        // Iterations 1+i%7: 1, 2 | 3, 4 | 5, 6.
        let spans: Vec<(u64, u64)> = bins.spans().map(|(s, e, _)| (s, e)).collect();
        assert_eq!(spans, vec![(0, 3), (3, 10), (10, 21)]);
        let total = bins.total().unwrap();
        assert_eq!((total.interrupted, total.interrupted_iterations), (1, 2));
        let text = ron::to_string(&bins).unwrap();
        assert_eq!(text.matches("interrupted:").count(), 1, "left out while zero: {text}");
    }

    #[test]
    fn folding_keeps_the_newest_records_and_every_total_and_round_trips() {
        let preset = crate::sim::model::preset::Preset::builtin("paper").unwrap();
        let net = preset.builtin_network().unwrap();
        let mut run = Run::new(preset, net);
        let cap = run.preset.max_iterations_per_goal;
        let possible = |i| {
            let r = record(i);
            GoalRecord {
                iterations: if r.capped { cap } else { r.iterations },
                ..r
            }
        };
        run.history = (0..(KEEP + 2 * FOLD + FOLD / 2) as u64).map(possible).collect();
        run.total_iterations = run.history.iter().map(|r| r.iterations).sum();
        let all = GoalBin::of(&run.history);
        let newest = run.history[run.history.len() - KEEP..].to_vec();
        let folded = run.fold_history(KEEP);
        assert_eq!(folded.len(), 2 * FOLD);
        assert_eq!(GoalBin::of(&folded), run.folded.total().unwrap());
        assert_eq!(run.history.len(), KEEP + FOLD / 2);
        assert_eq!(run.history[FOLD / 2..], newest[..]);
        assert_eq!(run.folded.0.len(), 2);
        let total = run.folded.total().unwrap();
        assert_eq!(GoalBin::merged(total, GoalBin::of(&run.history)), all);
        assert!(
            run.fold_history(KEEP).is_empty(),
            "nothing more until another FOLD records end"
        );
        run.validate().unwrap();
        let text = ron::ser::to_string_pretty(&run, ron::ser::PrettyConfig::new().compact_arrays(true)).unwrap();
        assert!(text.contains("folded: ["));
        let loaded: Run = ron::from_str(&text).unwrap();
        loaded.validate().unwrap();
        assert!(loaded == run);
        let mut short = run.clone();
        short.folded.0[0].iterations -= 1;
        assert_eq!(short.validate().unwrap_err().field, "total_iterations");
    }
}
