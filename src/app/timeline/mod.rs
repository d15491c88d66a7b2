//! The whole-run timeline: any iteration of the run can be revisited
//! exactly. The run is a pure function of its preset, seed and journal, so a
//! state is recovered by re-simulating from the nearest checkpoint before
//! it, the journal's changes applied at their iterations on the way.
//!
//! Checkpoints are copies of the run without its goal history (under 24 KB
//! each, the network included) and come in two kinds:
//! - sparse ones across the whole run, every `spacing` iterations: when more
//!   than [`SPARSE`] are held the spacing doubles and every other one goes,
//!   so a run of n iterations keeps between [`SPARSE`]/2 and [`SPARSE`] of
//!   them (plus the first), and a seek re-simulates fewer than
//!   max([`INTERVAL`], 2n/[`SPARSE`]) iterations;
//! - up to [`DENSE`] dense ones every [`INTERVAL`] iterations, those nearest
//!   the state on screen, so that stepping back and forth near it is cheap.
//!
//! The memory is therefore at most `SPARSE + DENSE + 1` checkpoints (139,
//! under 3.3 MB) whatever the run's length, plus the goal records (16 bytes
//! a goal). Those are bounded too: past [`KEEP`] + [`FOLD`] − 1 records the
//! oldest [`FOLD`] fold into a bin (`sim/model/run/bins.rs`), in the run and in
//! the timeline's copy alike, and the first revisitable iteration moves to
//! the first checkpoint after them: a state whose goal records are gone is
//! not revisited. The statistics go on counting the folded goals exactly.

use std::collections::BTreeMap;

use super::tally::Tally;
use super::trail::{TRAIL, Trail};
use crate::sim::model::error::FieldError;
use crate::sim::model::run::bins::{GoalBins, KEEP};
use crate::sim::model::run::journal::{Change, Entry, Journal, apply};
use crate::sim::model::run::{Event, GoalRecord, Run};

/// Where in the run to go.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Seek {
    /// The first iteration.
    First,
    /// The furthest iteration reached: now.
    Now,
    /// The end of the goal before the iteration shown.
    PreviousGoal,
    /// The end of the goal after it.
    NextGoal,
    /// This iteration.
    Iteration(u64),
    /// The end of the n-th goal (from 1).
    Goal(usize),
}

/// Iterations between dense checkpoints, and the first sparse spacing.
/// A checkpoint copies the run (under 24 KB: the bound test below); taken
/// every 256 iterations they held the unthrottled worker at 94.6% of the
/// headless loop, every 1,024 at 95.1-96.8% (`cargo bench --bench
/// explorer_rate`), while a step back re-simulates fewer than 1,048
/// iterations (to the checkpoint before it, or the one before that when
/// the trail's tips reach past it), under a millisecond.
pub const INTERVAL: u64 = 1024;
/// Dense checkpoints kept.
pub const DENSE: usize = 10;
/// Sparse checkpoints kept, at most.
pub const SPARSE: usize = 128;

/// A run without its history or folded goals, how many goals had ended
/// (folded ones included), and how many journal entries it has taken. The
/// run is boxed: the maps shift their entries as checkpoints come and go,
/// and a pointer moves where the whole run would (a tenth of the worker's
/// time beside the simulation, measured with `perf`).
#[derive(Clone, Debug)]
struct Checkpoint {
    run: Box<Run>,
    goals: u64,
    applied: usize,
}

/// A run, its journal and the checkpoints to revisit any iteration of it.
#[derive(Clone, Debug)]
pub struct Timeline {
    run: Run,
    journal: Journal,
    /// Entries of the journal the run on screen has taken.
    next: usize,
    /// The goal history up to the furthest iteration of this branch, after
    /// the folded goals (which the run on screen holds).
    goals: Vec<GoalRecord>,
    /// The statistics of the folded goals.
    prefix: Tally,
    /// Records kept before the oldest fold.
    keep: usize,
    /// Goals were folded since the timeline began.
    folded_here: bool,
    /// The furthest iteration reached in this branch.
    frontier: u64,
    /// The first iteration that can be revisited.
    base: u64,
    dense: BTreeMap<u64, Checkpoint>,
    sparse: BTreeMap<u64, Checkpoint>,
    spacing: u64,
}

/// What a change did to the timeline.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Changed {
    /// The change was made at a revisited iteration, so the future after it
    /// was dropped: a new branch starts here.
    pub branched: bool,
    /// The goal a posed goal interrupted.
    pub ended: Option<GoalRecord>,
}

impl Timeline {
    /// The timeline of `run` (which has taken every entry of `journal` up to
    /// its iteration), revisitable from there on.
    pub fn new(run: Run, journal: Journal) -> Self {
        let at = run.total_iterations;
        let next = journal.applied_by(at);
        let prefix = Tally::of_bins(&run.folded);
        let mut timeline = Self {
            goals: run.history.clone(),
            prefix,
            keep: KEEP,
            folded_here: false,
            frontier: at,
            base: at,
            dense: BTreeMap::new(),
            sparse: BTreeMap::new(),
            spacing: INTERVAL,
            next,
            journal,
            run,
        };
        let first = timeline.checkpoint();
        timeline.sparse.insert(at, first);
        timeline
    }

    /// The same timeline keeping `keep` records before it folds.
    #[cfg(test)]
    fn keeping(self, keep: usize) -> Self {
        Self { keep, ..self }
    }

    /// The state on screen.
    pub fn run(&self) -> &Run {
        &self.run
    }

    /// The journal of this branch, including changes ahead of a revisited
    /// iteration.
    pub fn journal(&self) -> &Journal {
        &self.journal
    }

    /// The first iteration that can be revisited.
    pub fn base(&self) -> u64 {
        self.base
    }

    /// The furthest iteration reached in this branch: "now".
    pub fn frontier(&self) -> u64 {
        self.frontier
    }

    /// Every goal ended in this branch up to its furthest iteration, after
    /// the folded ones.
    pub fn goals(&self) -> &[GoalRecord] {
        &self.goals
    }

    fn checkpoint(&self) -> Checkpoint {
        let mut run = self.run.without_history();
        run.folded = GoalBins::default();
        Checkpoint {
            run: Box::new(run),
            goals: self.folded_total().goals + self.run.history.len() as u64,
            applied: self.next,
        }
    }

    /// One iteration, then the journal's changes due at the new one; the
    /// goals a replayed pose interrupted go into `ended`.
    pub fn step(&mut self, ended: &mut Vec<GoalRecord>) -> Event {
        let event = self.run.step();
        self.keep_checkpoints();
        self.next = self.journal.apply_due(&mut self.run, self.next, ended);
        self.sync_goals();
        self.fold();
        event
    }

    /// The goals and the frontier follow the run past the furthest point.
    fn sync_goals(&mut self) {
        if self.run.history.len() > self.goals.len() {
            let known = self.goals.len();
            self.goals.extend_from_slice(&self.run.history[known..]);
        }
        self.frontier = self.frontier.max(self.run.total_iterations);
    }

    /// Keep a checkpoint of the state just stepped to (before the journal's
    /// changes at its iteration) when one is due.
    fn keep_checkpoints(&mut self) {
        let at = self.run.total_iterations;
        // Every sparse spacing is INTERVAL doubled, so a test against the
        // constant (a mask) is all most iterations pay, not a division by
        // the spacing.
        if !at.is_multiple_of(INTERVAL) {
            return;
        }
        let checkpoint = self.checkpoint();
        if at.is_multiple_of(self.spacing) && !self.sparse.contains_key(&at) {
            self.sparse.insert(at, checkpoint.clone());
            if self.sparse.len() > SPARSE + 1 {
                self.spacing *= 2;
                let (base, spacing) = (self.base, self.spacing);
                self.sparse.retain(|k, _| *k == base || k.is_multiple_of(spacing));
            }
        }
        self.dense.insert(at, checkpoint);
        if self.dense.len() > DENSE {
            let farthest = *self
                .dense
                .keys()
                .max_by_key(|k| k.abs_diff(at))
                .expect("more than DENSE are held");
            self.dense.remove(&farthest);
        }
    }

    /// Make `change` at the iteration on screen. Made at a revisited
    /// iteration, it drops the branch's future first.
    pub fn change(&mut self, change: Change) -> Result<Changed, FieldError> {
        let at = self.run.total_iterations;
        let branched = at < self.frontier || self.journal.entries.len() > self.next;
        let known = self.run.history.len();
        // A refused change leaves the run as it was.
        let ended = apply(&mut self.run, &change)?;
        if branched {
            self.journal.branch(at);
            self.goals.truncate(known);
            self.frontier = at;
            self.dense.retain(|k, _| *k <= at);
            self.sparse.retain(|k, _| *k <= at);
        }
        self.journal.entries.push(Entry { at, change });
        self.next = self.journal.entries.len();
        self.sync_goals();
        Ok(Changed { branched, ended })
    }

    /// Show iteration `target` (kept between the base and the frontier), as
    /// it was, with the tips that led to it in `trail`; returns the
    /// iteration shown.
    pub fn seek(&mut self, target: u64, trail: &mut Trail) -> u64 {
        let target = target.clamp(self.base, self.frontier);
        let now = self.run.total_iterations;
        let start = self.start_for(target);
        if !(now <= target && start.is_none_or(|s| s <= now)) {
            let at = start.expect("the base checkpoint is at or before every target");
            self.restore(at);
            trail.clear();
        }
        let mut ended = Vec::new();
        while self.run.total_iterations < target {
            self.step(&mut ended);
            trail.push(self.run.tip());
        }
        target
    }

    /// The checkpoint to replay `target` from: the nearest before it, or one
    /// a trail's length further back when that costs little more.
    fn start_for(&self, target: u64) -> Option<u64> {
        let before = |at: u64| {
            let dense = self.dense.range(..=at).next_back().map(|(k, _)| *k);
            let sparse = self.sparse.range(..=at).next_back().map(|(k, _)| *k);
            dense.max(sparse)
        };
        let nearest = before(target)?;
        match before(target.saturating_sub(TRAIL as u64)) {
            Some(earlier) if nearest - earlier <= 2 * INTERVAL => Some(earlier),
            _ => Some(nearest),
        }
    }

    fn restore(&mut self, at: u64) {
        let checkpoint = self
            .dense
            .get(&at)
            .or_else(|| self.sparse.get(&at))
            .expect("a checkpoint found by start_for");
        let mut run = Run::clone(&checkpoint.run);
        let kept = checkpoint.goals - self.folded_total().goals;
        run.history = self.goals[..kept as usize].to_vec();
        run.folded = std::mem::take(&mut self.run.folded);
        let applied = checkpoint.applied;
        self.run = run;
        self.next = self.journal.apply_due(&mut self.run, applied, &mut Vec::new());
    }

    /// The iterations at which this branch's goals after the folded ones
    /// ended, in order.
    pub fn ends(&self) -> impl Iterator<Item = (u64, &GoalRecord)> + '_ {
        self.goals.iter().scan(self.folded_total().iterations, |at, g| {
            *at += g.iterations;
            Some((*at, g))
        })
    }

    /// The iteration `to` names from the one on screen; `None` when it
    /// names a goal's end and there is no such goal.
    pub fn target(&self, to: Seek) -> Option<u64> {
        let position = self.run.total_iterations;
        let mut ends = self.ends().map(|(at, _)| at);
        match to {
            Seek::First => Some(0),
            Seek::Now => Some(self.frontier),
            Seek::Iteration(at) => Some(at),
            Seek::PreviousGoal => ends.take_while(|at| *at < position).last(),
            Seek::NextGoal => ends.find(|at| *at > position),
            // A folded goal's end is before the base: the seek stops there.
            Seek::Goal(n) => match (n.checked_sub(1)? as u64).checked_sub(self.folded_total().goals) {
                Some(kept) => ends.nth(usize::try_from(kept).ok()?),
                None => Some(0),
            },
        }
    }

    /// Checkpoints held (the memory bound's count).
    pub fn checkpoints(&self) -> usize {
        self.dense.len() + self.sparse.len()
    }
}

mod fold;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::model::preset::{DEFAULT_PRESET, Preset};

    pub(super) fn timeline_of(name: &str) -> Timeline {
        let preset = Preset::builtin(name).unwrap();
        let net = preset.builtin_network().unwrap();
        let run = Run::new(preset, net);
        Timeline::new(run.clone(), Journal::of(&run))
    }

    fn timeline() -> Timeline {
        timeline_of(DEFAULT_PRESET)
    }

    #[test]
    fn the_checkpoints_stay_within_the_bound_as_the_run_grows() {
        let mut t = timeline();
        let mut ended = Vec::new();
        let mut most = 0;
        for _ in 0..300_000 {
            t.step(&mut ended);
            most = most.max(t.checkpoints());
        }
        assert!(most <= SPARSE + DENSE + 1, "{most} checkpoints");
        let units = t.run().alvis.do_be.len() + t.run().alvis.dont_be.len();
        let bytes = std::mem::size_of::<Checkpoint>()
            + std::mem::size_of::<Run>()
            + units * std::mem::size_of::<crate::sim::model::agent::units::SphericalUnit>();
        assert!(
            bytes < 24_000,
            "a checkpoint holds {bytes} bytes besides the preset's few strings"
        );
        assert!(t.sparse.len() >= SPARSE / 2, "the sparse ones cover the run");
        assert!(t.spacing <= 2 * 300_000 / SPARSE as u64, "spacing {}", t.spacing);
        assert_eq!(std::mem::size_of::<GoalRecord>(), 16, "docs/explorer.md's bytes a goal");
        let goals = t.goals().len();
        assert_eq!(goals, t.run().history.len(), "the goal records are all else");
        assert!(goals < KEEP, "short of the fold");
    }

    #[test]
    fn stepping_back_replays_the_states_and_a_change_there_branches() {
        let mut t = timeline();
        let mut states = Vec::new();
        for _ in 0..1_000 {
            t.step(&mut Vec::new());
            states.push(t.run().clone());
        }
        let mut trail = Trail::default();
        for k in (900..1_000).rev() {
            assert_eq!(t.seek(k, &mut trail), k);
            assert!(*t.run() == states[k as usize - 1], "back at {k}");
        }
        t.change(Change::Pose(1)).unwrap();
        assert_eq!(t.seek(1_000, &mut trail), 900, "a change at 900 ends the branch there");
        for _ in 0..50 {
            t.step(&mut Vec::new());
        }
        assert_eq!(t.seek(5, &mut trail), 5);
        assert!(*t.run() == states[4]);
        let changed = t.change(Change::Set("alvis.k_r=3".into())).unwrap();
        assert!(changed.branched);
        assert_eq!(t.journal().entries.len(), 1, "the pose at 900 went with its branch");
        assert!(t.change(Change::Set("alvis.k_r=-3".into())).is_err());
        assert_eq!(t.run().preset.alvis.k_r, 3.0, "a refusal changes nothing");
    }
}
