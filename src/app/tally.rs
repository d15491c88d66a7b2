//! Running totals over a run's goal history, kept up to date one goal at a
//! time so that a frame never rescans a long history.

use crate::sim::run::GoalRecord;

/// Goals achieved and capped, and the iterations they took. Goals the user
/// interrupted by posing another are counted apart and take no part in the
/// time per goal.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Tally {
    /// Goals achieved.
    pub achieved: u64,
    /// Goals abandoned at the cap.
    pub capped: u64,
    /// Goals interrupted by a posed goal.
    pub interrupted: u64,
    /// Iterations spent on achieved and capped goals.
    pub spent: u64,
}

impl Tally {
    /// The totals of a whole history.
    pub fn of(history: &[GoalRecord]) -> Self {
        let mut tally = Self::default();
        for record in history {
            tally.add(record);
        }
        tally
    }

    /// Count one more ended goal.
    pub fn add(&mut self, record: &GoalRecord) {
        if record.interrupted {
            self.interrupted += 1;
            return;
        }
        if record.capped {
            self.capped += 1;
        } else {
            self.achieved += 1;
        }
        self.spent += record.iterations;
    }

    /// Mean iterations per ended goal.
    pub fn mean(&self) -> Option<f64> {
        let ended = self.achieved + self.capped;
        (ended > 0).then(|| self.spent as f64 / ended as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn totals_and_mean() {
        let record = |iterations, capped, interrupted| GoalRecord {
            goal: 0,
            iterations,
            capped,
            interrupted,
        };
        let tally = Tally::of(&[
            record(10, false, false),
            record(30, true, false),
            record(99, false, true),
        ]);
        assert_eq!(
            (tally.achieved, tally.capped, tally.interrupted, tally.spent),
            (1, 1, 1, 40)
        );
        assert_eq!(tally.mean(), Some(20.0));
        assert_eq!(Tally::default().mean(), None);
    }
}
