//! Folding a long run's oldest goals (`sim/model/run/bins.rs`) in the timeline:
//! the run on screen and the timeline's copy of the records fold together,
//! at the furthest point only, so a revisited state never lacks a record it
//! had; the first revisitable iteration moves to the first checkpoint after
//! the folded goals, and the folded goals' statistics are kept exactly.

use std::collections::BTreeMap;

use super::{Checkpoint, Timeline};
use crate::app::tally::Tally;
use crate::sim::model::run::bins::{self, GoalBin, GoalBins};

impl Timeline {
    /// True when this timeline has folded goals (its base moved so).
    pub fn has_folded(&self) -> bool {
        self.folded_here
    }

    /// The goals folded into bins, oldest first.
    pub fn folded(&self) -> &GoalBins {
        &self.run.folded
    }

    /// The folded goals' totals.
    pub(super) fn folded_total(&self) -> GoalBin {
        self.run.folded.total().unwrap_or_default()
    }

    /// The statistics of every goal ended by the iteration on screen.
    pub fn tally(&self) -> Tally {
        let mut tally = self.prefix.clone();
        for record in &self.run.history {
            tally.add(record);
        }
        tally
    }

    /// At the furthest point, fold the oldest records past the bound, in
    /// the run and the copy together, and move the base to the first
    /// checkpoint after them (waiting until there is one).
    pub(super) fn fold(&mut self) {
        let n = bins::to_fold(self.goals.len(), self.keep);
        if n == 0 || self.run.history.len() != self.goals.len() {
            return;
        }
        let boundary = self.folded_total().iterations + self.goals[..n].iter().map(|g| g.iterations).sum::<u64>();
        let after = |map: &BTreeMap<u64, Checkpoint>| map.range(boundary..).next().map(|(k, _)| *k);
        let Some(base) = after(&self.dense).into_iter().chain(after(&self.sparse)).min() else {
            return;
        };
        let folded = self.run.fold_history(self.keep);
        debug_assert_eq!(folded.len(), n, "the run's records are the copy's");
        for record in &folded {
            self.prefix.add(record);
        }
        self.goals.drain(..n);
        if let Some(first) = self.dense.get(&base).filter(|_| !self.sparse.contains_key(&base)) {
            self.sparse.insert(base, first.clone());
        }
        self.dense.retain(|k, _| *k >= base);
        self.sparse.retain(|k, _| *k >= base);
        self.base = base;
        self.folded_here = true;
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::timeline_of;
    use super::*;
    use crate::app::live_view::TimelineView;
    use crate::app::timeline::Seek;
    use crate::app::trail::Trail;
    use crate::sim::model::run::Run;
    use crate::sim::model::run::bins::FOLD;

    /// The run without what folding changes.
    fn state(run: &Run) -> Run {
        Run {
            folded: GoalBins::default(),
            ..run.without_history()
        }
    }

    #[test]
    fn old_goals_fold_and_what_is_kept_revisits_exactly() {
        let keep = 2 * FOLD;
        let mut folding = timeline_of("fast").keeping(keep);
        let mut whole = timeline_of("fast").keeping(usize::MAX);
        let mut states = Vec::new();
        for _ in 0..60_000 {
            folding.step(&mut Vec::new());
            whole.step(&mut Vec::new());
            states.push(state(whole.run()));
            assert!(
                folding.goals().len() < keep + FOLD,
                "{} records kept",
                folding.goals().len()
            );
        }
        let folded = folding.folded().total().unwrap();
        assert!(
            folded.goals >= 2 * FOLD as u64,
            "{folded:?}: the run is long enough to fold"
        );
        assert_eq!(
            folding.tally(),
            whole.tally(),
            "the statistics count the folded goals exactly"
        );
        assert_eq!(folding.ends().last(), whole.ends().last());
        assert!(state(folding.run()) == state(whole.run()));
        folding.run().validate().unwrap();
        let reopened = Timeline::new(folding.run().clone(), folding.journal().clone());
        let (a, b) = (reopened.tally(), whole.tally());
        assert_eq!((a.achieved, a.capped, a.spent), (b.achieved, b.capped, b.spent));
        // The curve's folded part is spread evenly over each bin's goals.
        assert_eq!((a.curve().len(), a.curve().last()), (b.curve().len(), b.curve().last()));
        let base = folding.base();
        assert!(
            base >= folded.iterations && base > 0,
            "base {base} after the folded goals"
        );
        let mut trail = Trail::default();
        for target in [base, base + 1, u64::midpoint(base, 60_000), 59_999] {
            assert_eq!(folding.seek(target, &mut trail), target);
            assert!(state(folding.run()) == states[target as usize - 1], "at {target}");
            folding.run().validate().unwrap();
            let whole_tally = {
                whole.seek(target, &mut trail);
                whole.tally()
            };
            assert_eq!(folding.tally(), whole_tally, "the statistics at {target}");
        }
        assert_eq!(folding.seek(0, &mut trail), base, "folded states are not revisited");
        assert!(folding.has_folded() && !whole.has_folded());
        let marks = |t: &Timeline| TimelineView::of(t).achieved.iter().sum::<u32>();
        assert_eq!(marks(&folding), marks(&whole), "the bar marks every achieved goal");
        assert_eq!(
            folding.target(Seek::Goal(1)),
            Some(0),
            "a folded goal seeks to the start"
        );
        let last_kept = folded.goals as usize + 1;
        assert_eq!(
            folding.target(Seek::Goal(last_kept)),
            whole.target(Seek::Goal(last_kept))
        );
    }
}
