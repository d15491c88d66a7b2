//! Stepping back: a checkpoint of the run every [`INTERVAL`] iterations, and
//! deterministic re-simulation from the nearest one. Because a run is a pure
//! function of its state, replaying from a checkpoint reproduces exactly the
//! states that were on screen.
//!
//! Memory is bounded by [`CHECKPOINTS`] copies of the run without its goal
//! history (about 22 KB each, the network included: 220 KB in all), which
//! cover at least `(CHECKPOINTS - 1) * INTERVAL` = 2,304 iterations back. The
//! goal history only grows by appending, so a checkpoint keeps its length and
//! a replay takes the prefix of the live history.

use std::collections::VecDeque;

use super::view::{TRAIL, push_trail};
use crate::sim::goal_bins::GoalBins;
use crate::sim::run::{GoalRecord, Run};

/// Iterations between checkpoints.
pub const INTERVAL: u64 = 256;
/// Checkpoints kept.
pub const CHECKPOINTS: usize = 10;

/// The checkpoints of the current stretch of run.
#[derive(Clone, Debug, Default)]
pub struct History {
    checkpoints: VecDeque<Checkpoint>,
}

/// A run without its history, and how long the history was.
#[derive(Clone, Debug)]
struct Checkpoint {
    run: Run,
    goals: usize,
}

impl Checkpoint {
    fn of(run: &Run) -> Self {
        Self {
            run: run.without_history(),
            goals: run.history.len(),
        }
    }

    fn iteration(&self) -> u64 {
        self.run.total_iterations
    }
}

/// A replayed state with the tip trail that led to it.
pub struct Replay {
    /// The run as it was.
    pub run: Run,
    /// Its last tips, oldest first.
    pub trail: VecDeque<(f64, f64)>,
}

impl History {
    /// Start a new stretch at `run`: anything that changes a run other than
    /// stepping it (reset, load, policy switch) must call this, because
    /// replaying across such a change would not reproduce it.
    pub fn restart(&mut self, run: &Run) {
        self.checkpoints.clear();
        self.checkpoints.push_back(Checkpoint::of(run));
    }

    /// Note the run after a step; keeps a checkpoint every [`INTERVAL`].
    pub fn record(&mut self, run: &Run) {
        let due = self
            .checkpoints
            .back()
            .is_none_or(|c| run.total_iterations >= c.iteration() + INTERVAL);
        if due {
            if self.checkpoints.len() == CHECKPOINTS {
                self.checkpoints.pop_front();
            }
            self.checkpoints.push_back(Checkpoint::of(run));
        }
    }

    /// The live run folded its `n` oldest records into `bins`: the
    /// checkpoints' histories start `n` records later. (A checkpoint covers
    /// the last few thousand iterations, far fewer goals than the records
    /// kept, so none loses a record it needs.)
    pub fn folded(&mut self, n: usize, bins: &GoalBins) {
        self.checkpoints.retain(|c| c.goals >= n);
        for checkpoint in &mut self.checkpoints {
            checkpoint.goals -= n;
            checkpoint.run.folded = bins.clone();
        }
    }

    /// The earliest iteration that can be replayed.
    pub fn earliest(&self) -> Option<u64> {
        self.checkpoints.front().map(Checkpoint::iteration)
    }

    /// The run as it was at iteration `target`, with its trail, given the
    /// live run's goal history; `None` when `target` is older than every
    /// checkpoint. Checkpoints after `target` are dropped: the future is
    /// replayed again as the user steps forward.
    pub fn replay(&mut self, target: u64, history: &[GoalRecord]) -> Option<Replay> {
        let from = target.saturating_sub(TRAIL as u64);
        let start = self
            .checkpoints
            .iter()
            .rposition(|c| c.iteration() <= from)
            .or_else(|| self.checkpoints.iter().rposition(|c| c.iteration() <= target))?;
        let checkpoint = &self.checkpoints[start];
        let mut run = checkpoint.run.clone();
        run.history = history[..checkpoint.goals].to_vec();
        let mut trail = VecDeque::with_capacity(TRAIL);
        while run.total_iterations < target {
            run.step();
            push_trail(&mut trail, run.tip());
        }
        self.checkpoints.retain(|c| c.iteration() <= target);
        Some(Replay { run, trail })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::preset::{DEFAULT_PRESET, Preset};

    fn run() -> Run {
        let (preset, origin) = Preset::load(DEFAULT_PRESET).unwrap();
        let net = preset.load_network(&origin).unwrap();
        Run::new(preset, net)
    }

    #[test]
    fn replay_reproduces_every_state_of_the_last_two_thousand_iterations() {
        let mut live = run();
        let mut history = History::default();
        history.restart(&live);
        let mut states = Vec::new();
        for _ in 0..3000 {
            live.step();
            history.record(&live);
            states.push(live.clone());
        }
        assert!(history.earliest().unwrap() <= 3000 - 2000);
        for back in [1u64, 2, 255, 256, 257, 1999, 2000] {
            let target = 3000 - back;
            let mut copy = history.clone();
            let replay = copy.replay(target, &live.history).unwrap();
            assert_eq!(replay.run, states[target as usize - 1], "{back} back");
            assert!(!replay.trail.is_empty());
        }
    }

    #[test]
    fn too_far_back_is_refused_and_the_memory_is_bounded() {
        let mut live = run();
        let mut history = History::default();
        history.restart(&live);
        for _ in 0..10_000 {
            live.step();
            history.record(&live);
        }
        assert_eq!(history.checkpoints.len(), CHECKPOINTS);
        assert!(history.replay(10, &live.history).is_none());
    }

    #[test]
    fn replay_survives_the_live_run_folding_its_oldest_records() {
        use crate::app::view::Tally;
        use crate::sim::goal_bins::{FOLD, KEEP};
        let mut live = run();
        // A long run's worth of records: the next goal to end makes it fold.
        let record = GoalRecord {
            goal: 0,
            iterations: 1,
            capped: false,
        };
        live.history = vec![record; KEEP + FOLD - 1];
        live.total_iterations = (KEEP + FOLD - 1) as u64;
        let mut history = History::default();
        history.restart(&live);
        let mut seen = Vec::new();
        let mut folds = 0;
        for _ in 0..3000 {
            if live.step().ended().is_some() {
                let n = live.fold_history();
                if n > 0 {
                    history.folded(n, &live.folded);
                    folds += 1;
                }
            }
            history.record(&live);
            seen.push((live.arm.clone(), live.total_iterations, Tally::of_run(&live)));
        }
        assert_eq!(folds, 1);
        for back in [1u64, 500, 2000] {
            let target = live.total_iterations - back;
            let replay = history.clone().replay(target, &live.history).unwrap();
            let (arm, total, tally) = &seen[(target - (KEEP + FOLD - 1) as u64) as usize - 1];
            assert_eq!(
                (&replay.run.arm, replay.run.total_iterations),
                (arm, *total),
                "{back} back"
            );
            assert_eq!(&Tally::of_run(&replay.run), tally, "{back} back");
        }
    }
}
