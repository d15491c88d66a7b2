//! A run's side of its folded goals ([`super::bins`]): how many goals have
//! ended, folded ones included, and the folding itself.

use crate::sim::model::run::bins::{FOLD, GoalBin, to_fold};
use crate::sim::model::run::{GoalRecord, Run};

impl Run {
    /// Goals ended so far, folded ones included (what a schedule counts, so
    /// that folding never changes the goals a run is posed).
    pub fn goals_ended(&self) -> usize {
        let folded = self.folded.total().map_or(0, |t| t.goals);
        usize::try_from(folded)
            .unwrap_or(usize::MAX)
            .saturating_add(self.history.len())
    }

    /// Fold the oldest records into bins while more than `keep` +
    /// `FOLD` − 1 are kept (the explorer keeps `bins::KEEP`); returns the
    /// records folded, oldest first.
    pub fn fold_history(&mut self, keep: usize) -> Vec<GoalRecord> {
        let n = to_fold(self.history.len(), keep);
        for chunk in self.history[..n].chunks(FOLD) {
            self.folded.push(GoalBin::of(chunk));
        }
        self.history.drain(..n).collect()
    }
}
