//! Running statistics of a run's goal history, kept up to date one goal at
//! a time so that a frame never rescans a long history: the totals, the
//! whole run's curve in bins (Figure 7 for one run), and each key's first
//! and later times. A run's folded goals (`sim/model/run/bins.rs`) count in the
//! totals and the curve exactly as their bins hold them; which keys they
//! were is not kept, so after them no visit counts as a key's first.

use crate::sim::model::run::bins::{GoalBin, GoalBins, share};
use crate::sim::model::run::{GoalRecord, Run};

/// Goals per bin of the whole-run curve at the start, as in Figure 7's
/// binning by ten.
pub const FIRST_BIN: u64 = 10;
/// The first goals the chart's first-goals view keeps, where learning
/// shows most.
pub const FIRST_GOALS: usize = 200;
/// Bins the whole-run curve keeps: past this, neighbours merge and the bin
/// width doubles, so a run of any length takes the same memory.
pub const MAX_BINS: usize = 512;

/// The statistics of ended goals. Goals the user interrupted by posing
/// another are counted apart and take no part in the times.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Tally {
    /// Goals achieved.
    pub achieved: u64,
    /// Goals abandoned at the cap.
    pub capped: u64,
    /// Goals interrupted by a posed goal.
    pub interrupted: u64,
    /// Iterations spent on achieved and capped goals.
    pub spent: u64,
    /// The whole run in bins of `bin_width` goals: (iterations, goals) each.
    bins: Vec<(u64, u64)>,
    bin_width: u64,
    /// Per goal index: the first visit's time, and the later visits' total
    /// time and count.
    keys: Vec<KeyTimes>,
    /// Goals were counted whose keys are not known (folded ones).
    keys_unknown: bool,
    /// The first [`FIRST_GOALS`] timed goals' times, unless folded goals
    /// came first.
    first: Vec<u64>,
}

/// One key's times per goal.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct KeyTimes {
    /// Iterations the first visit took.
    pub first: Option<u64>,
    /// Iterations of every later visit.
    pub later_spent: u64,
    /// Later visits.
    pub later: u64,
}

impl KeyTimes {
    /// Mean iterations of the later visits.
    pub fn later_mean(&self) -> Option<f64> {
        (self.later > 0).then(|| self.later_spent as f64 / self.later as f64)
    }
}

impl Tally {
    /// The statistics of a whole history.
    pub fn of(history: &[GoalRecord]) -> Self {
        let mut tally = Self::default();
        for record in history {
            tally.add(record);
        }
        tally
    }

    /// The statistics of folded goals alone.
    pub fn of_bins(bins: &GoalBins) -> Self {
        let mut tally = Self::default();
        for bin in &bins.0 {
            tally.add_bin(bin);
        }
        tally
    }

    /// The statistics of a run: its folded goals, then its records.
    pub fn of_run(run: &Run) -> Self {
        let mut tally = Self::of_bins(&run.folded);
        for record in &run.history {
            tally.add(record);
        }
        tally
    }

    /// Count a bin of folded goals: its times spread evenly over its goals
    /// on the curve.
    pub fn add_bin(&mut self, bin: &GoalBin) {
        self.keys_unknown = true;
        self.interrupted += bin.interrupted;
        self.capped += bin.capped;
        let timed = bin.goals - bin.interrupted;
        self.achieved += timed - bin.capped;
        let spent = bin.iterations - bin.interrupted_iterations;
        self.spent += spent;
        self.bin_goals(timed, spent);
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
        self.bin_goals(1, record.iterations);
        if !self.keys_unknown && self.first.len() < FIRST_GOALS {
            self.first.push(record.iterations);
        }
        let g = record.goal as usize;
        if self.keys.len() <= g {
            self.keys.resize(g + 1, KeyTimes::default());
        }
        let key = &mut self.keys[g];
        if key.first.is_none() && !self.keys_unknown {
            key.first = Some(record.iterations);
        } else {
            key.later_spent += record.iterations;
            key.later += 1;
        }
    }

    /// Put `goals` goals that took `iterations` in all on the curve, each
    /// bin its share of the iterations.
    fn bin_goals(&mut self, goals: u64, iterations: u64) {
        let share = |done: u64| share(iterations, done, goals);
        let mut done = 0;
        while done < goals {
            self.bin_width = self.bin_width.max(FIRST_BIN);
            let last = match self.bins.last_mut() {
                Some(last) if last.1 < self.bin_width => last,
                _ => {
                    self.bins.push((0, 0));
                    self.bins.last_mut().expect("just pushed")
                }
            };
            let take = (self.bin_width - last.1).min(goals - done);
            *last = (last.0 + share(done + take) - share(done), last.1 + take);
            done += take;
            if self.bins.len() > MAX_BINS {
                self.bins = self
                    .bins
                    .chunks(2)
                    .map(|pair| pair.iter().fold((0, 0), |a, b| (a.0 + b.0, a.1 + b.1)))
                    .collect();
                self.bin_width *= 2;
            }
        }
    }

    /// Mean iterations per ended goal.
    pub fn mean(&self) -> Option<f64> {
        let ended = self.achieved + self.capped;
        (ended > 0).then(|| self.spent as f64 / ended as f64)
    }

    /// The whole run's curve: (the last goal of each bin, its mean time).
    pub fn curve(&self) -> Vec<(u64, f64)> {
        let mut end = 0;
        self.bins
            .iter()
            .map(|(spent, goals)| {
                end += goals;
                (end, *spent as f64 / *goals as f64)
            })
            .collect()
    }

    /// The first goals' times, in order.
    pub fn first(&self) -> &[u64] {
        &self.first
    }

    /// Goals per bin of [`Tally::curve`].
    pub fn bin_width(&self) -> u64 {
        self.bin_width.max(FIRST_BIN)
    }

    /// Each goal's first and later times, by goal index, for `goals` goals.
    pub fn keys(&self, goals: usize) -> Vec<KeyTimes> {
        let mut keys = self.keys.clone();
        keys.resize(goals.max(keys.len()), KeyTimes::default());
        keys
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(goal: u32, iterations: u64, capped: bool, interrupted: bool) -> GoalRecord {
        GoalRecord {
            goal,
            iterations,
            capped,
            interrupted,
        }
    }

    #[test]
    fn totals_and_mean() {
        let tally = Tally::of(&[
            record(0, 10, false, false),
            record(1, 30, true, false),
            record(2, 99, false, true),
        ]);
        assert_eq!(
            (tally.achieved, tally.capped, tally.interrupted, tally.spent),
            (1, 1, 1, 40)
        );
        assert_eq!(tally.mean(), Some(20.0));
        assert_eq!(Tally::default().mean(), None);
    }

    #[test]
    fn the_curve_bins_by_ten_then_widens_to_stay_bounded() {
        let history: Vec<GoalRecord> = (0..25).map(|i| record(0, i, false, false)).collect();
        let tally = Tally::of(&history);
        // Goals 1-10 took 0..9 (mean 4.5), 11-20 took 10..19, 21-25 took 20..24.
        assert_eq!(tally.curve(), vec![(10, 4.5), (20, 14.5), (25, 22.0)]);
        let long: Vec<GoalRecord> = (0..20_000).map(|_| record(0, 7, false, false)).collect();
        let tally = Tally::of(&long);
        assert!(tally.curve().len() <= MAX_BINS);
        assert_eq!(tally.curve().last(), Some(&(20_000, 7.0)));
        assert_eq!(tally.bin_width(), 40);
    }

    #[test]
    fn each_key_keeps_its_first_and_later_times() {
        let tally = Tally::of(&[
            record(4, 900, false, false),
            record(4, 100, false, false),
            record(4, 50, false, false),
        ]);
        let keys = tally.keys(12);
        assert_eq!(keys.len(), 12);
        assert_eq!(keys[4].first, Some(900));
        assert_eq!(keys[4].later_mean(), Some(75.0));
        assert_eq!(keys[0], KeyTimes::default());
    }

    #[test]
    fn folded_goals_count_as_their_records_did_but_for_their_keys() {
        let records: Vec<GoalRecord> = (0..35)
            .map(|i| record(i % 3, 1 + u64::from(i) * 2, i == 7, i == 8))
            .collect();
        let exact = Tally::of(&records);
        let mut folded = Tally::default();
        folded.add_bin(&GoalBin::of(&records[..20]));
        for r in &records[20..] {
            folded.add(r);
        }
        let totals = |t: &Tally| (t.achieved, t.capped, t.interrupted, t.spent);
        assert_eq!(totals(&folded), totals(&exact));
        // 19 timed goals of the bin, 1+3+...+39 less the interrupted 17 = 383:
        // the first ten bins' worth takes 383*10/19 = 201, the next nine 182.
        assert_eq!(folded.curve()[0], (10, 20.1));
        assert_eq!(folded.curve()[1].0, 20);
        assert_eq!(folded.curve().len(), exact.curve().len());
        assert_eq!(
            folded.keys(3)[0].first,
            None,
            "a key's first visit may have been folded"
        );
        // Key 0's kept visits are goals 21, 24, ..., 33: all later ones.
        assert_eq!(folded.keys(3)[0].later, 5);
    }
}
