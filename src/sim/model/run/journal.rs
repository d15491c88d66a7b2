//! A run's journal: the run is its preset and seed (Figure 4 step 0) plus
//! what the user changed and when: live parameter edits, goals posed by hand
//! (step 1 chosen by the user) and policy switches, each with the iteration
//! at which it took effect. Replaying the journal from the preset reproduces
//! the run bit for bit, because each change is applied at its exact
//! iteration and everything else is the seeded simulation.
//!
//! A state "at iteration k" has every entry with `at <= k` applied: the
//! entries of iteration k act before iteration k + 1 is computed.

use serde::{Deserialize, Serialize};

use crate::sim::model::agent::arm::Arm;
use crate::sim::model::agent::policy::Policy;
use crate::sim::model::error::FieldError;
use crate::sim::model::limits::ITERATIONS;
use crate::sim::model::net::fk_net::FkNet;
use crate::sim::model::preset::Preset;
use crate::sim::model::run::live;
use crate::sim::model::run::{GoalRecord, Run, body};

/// One thing the user changed.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Change {
    /// A live parameter, as `--set` takes it: `alvis.k_r=2`.
    Set(String),
    /// This goal posed now.
    Pose(u32),
    /// This policy from now on.
    Policy(Policy),
}

/// A change and the iteration it took effect at.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Entry {
    /// The run's `total_iterations` when it was applied.
    pub at: u64,
    /// What changed.
    pub change: Change,
}

/// Where a run came from and what was changed in it since.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Journal {
    /// The preset the run started from (its policy the one launched).
    pub start: Preset,
    /// Whether its goals come from a stream of their own (side by side).
    #[serde(default)]
    pub paired: bool,
    /// The iteration the journal begins at: 0, unless it continues a
    /// snapshot saved without one, which it cannot replay.
    #[serde(default)]
    pub begins: u64,
    /// The changes, in the order they were applied.
    pub entries: Vec<Entry>,
}

impl Journal {
    /// The empty journal of `run`, which is at `run.total_iterations`: a
    /// fresh run's begins at 0 and replays from its preset.
    pub fn of(run: &Run) -> Self {
        let mut start = run.preset.clone();
        start.policy = run.policy;
        Self {
            start,
            paired: run.goal_stream.is_some(),
            begins: run.total_iterations,
            entries: Vec::new(),
        }
    }

    /// Nothing changed: the run alone says everything.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// The run at iteration 0, before any entry.
    pub fn origin(&self, net: FkNet) -> Run {
        if self.paired {
            Run::paired(self.start.clone(), net)
        } else {
            Run::new(self.start.clone(), net)
        }
    }

    /// The iteration of the last entry (where a replay ends by default).
    pub fn last_iteration(&self) -> u64 {
        self.entries.last().map_or(self.begins, |e| e.at)
    }

    /// Apply the entries from index `next` that take effect at the run's
    /// iteration; returns the index after them and the goals they ended.
    pub fn apply_due(&self, run: &mut Run, mut next: usize, ended: &mut Vec<GoalRecord>) -> usize {
        while let Some(entry) = self.entries.get(next).filter(|e| e.at == run.total_iterations) {
            // Entries were checked when made or loaded, so they apply.
            if let Ok(Some(record)) = apply(run, &entry.change) {
                ended.push(record);
            }
            next += 1;
        }
        next
    }

    /// The number of entries that take effect at or before iteration `at`.
    pub fn applied_by(&self, at: u64) -> usize {
        self.entries.partition_point(|e| e.at <= at)
    }

    /// Forget every entry after iteration `at`: the run branches there.
    pub fn branch(&mut self, at: u64) {
        self.entries.truncate(self.applied_by(at));
    }

    /// The run with every entry up to iteration `until` applied, from its
    /// preset and `net`.
    pub fn replay(&self, net: FkNet, until: u64) -> Result<Run, FieldError> {
        if self.begins > 0 {
            return Err(FieldError::new(
                "begins",
                format!(
                    "the journal continues a snapshot saved without one at iteration {}, so it cannot be replayed from its preset",
                    self.begins
                ),
            ));
        }
        let mut run = self.origin(net);
        self.play(&mut run, 0, until, &mut |_| {});
        Ok(run)
    }

    /// Step `run`, which has taken the first `next` entries, to iteration
    /// `until`, each entry taken at its iteration; `each` sees the run after
    /// every iteration and its entries. Returns the entries taken.
    pub fn play(&self, run: &mut Run, next: usize, until: u64, each: &mut dyn FnMut(&Run)) -> usize {
        let mut ended = Vec::new();
        let mut next = self.apply_due(run, next, &mut ended);
        while run.total_iterations < until {
            run.step();
            next = self.apply_due(run, next, &mut ended);
            each(run);
        }
        next
    }

    /// Entries in order of iteration from `begins`, each one a change its
    /// run can take.
    pub fn validate(&self) -> Result<(), FieldError> {
        self.start.validate().map_err(|e| e.under("start"))?;
        // Each `Set` is checked by `--set`'s own code on the preset as it
        // stands at that change, so a value is refused as `--set` refuses it.
        let mut preset = self.start.clone();
        let mut last = self.begins;
        for (i, entry) in self.entries.iter().enumerate() {
            let field = |what: &str| format!("entries[{i}].{what}");
            if entry.at < last {
                return Err(FieldError::new(field("at"), "is before the entry above it"));
            }
            if entry.at > ITERATIONS {
                return Err(FieldError::new(
                    field("at"),
                    format!("{} is above 2^53, the most iterations a run makes", entry.at),
                ));
            }
            last = entry.at;
            match &entry.change {
                Change::Set(assignment) => {
                    live::check(assignment)
                        .and_then(|()| preset.set(assignment))
                        .map_err(|e| FieldError::new(field("change"), e.to_string()))?;
                }
                Change::Pose(goal) if *goal as usize >= self.start.goals.len() => {
                    return Err(FieldError::new(field("change"), format!("goal {goal} is not a goal")));
                }
                Change::Pose(_) | Change::Policy(_) => {}
            }
        }
        Ok(())
    }
}

/// Make `change` in `run` now; a posed goal returns the record of the goal
/// it interrupted. A refused change leaves the run as it was.
pub fn apply(run: &mut Run, change: &Change) -> Result<Option<GoalRecord>, FieldError> {
    match change {
        Change::Set(assignment) => {
            live::check(assignment)?;
            run.preset.set(assignment)?;
            settle(run);
            Ok(None)
        }
        Change::Pose(goal) if (*goal as usize) < run.preset.goals.len() => Ok(run.pose(*goal)),
        Change::Pose(goal) => Err(FieldError::new(
            "goal",
            format!("{goal} is not one of the preset's goals"),
        )),
        Change::Policy(policy) => {
            run.policy = *policy;
            Ok(None)
        }
    }
}

/// Keep a run's invariants across an edit: a lowered strength cap caps
/// every unit (with the radius that strength implies), and a new position
/// source senses X afresh.
fn settle(run: &mut Run) {
    let params = &run.preset.alvis;
    for unit in run.alvis.do_be.iter_mut().chain(run.alvis.dont_be.iter_mut()) {
        if unit.strength > params.strength_cap {
            unit.strength = params.strength_cap;
            unit.radius = crate::sim::model::agent::units::radius_for(params.k_s, unit.strength);
        }
    }
    let theta = run.arm.theta;
    run.arm = Arm::at(&body(&run.preset, &run.net), theta);
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::sim::model::run::tests::fresh as run;

    #[test]
    fn a_fresh_runs_journal_starts_it_again_exactly() {
        let fresh = run();
        assert!(Journal::of(&fresh).origin(fresh.net.clone()) == fresh);
        let paired = Run::paired(fresh.preset.clone(), fresh.net.clone());
        assert!(Journal::of(&paired).origin(fresh.net.clone()) == paired);
    }

    #[test]
    fn replay_applies_each_change_at_its_iteration() {
        let mut live = run();
        let mut journal = Journal::of(&live);
        let changes = [
            (40, Change::Set("alvis.k_r=2".into())),
            (40, Change::Pose(3)),
            (95, Change::Policy(Policy::Random)),
            (130, Change::Set("alvis.strength_cap=0.5".into())),
            (130, Change::Policy(Policy::Alvis)),
        ];
        for (at, change) in changes {
            while live.total_iterations < at {
                live.step();
            }
            apply(&mut live, &change).unwrap();
            journal.entries.push(Entry { at, change });
        }
        for _ in 0..200 {
            live.step();
        }
        journal.validate().unwrap();
        let replayed = journal.replay(live.net.clone(), live.total_iterations).unwrap();
        assert!(replayed == live);
        assert!(live.validate().is_ok(), "a lowered cap keeps the units valid");
    }

    #[test]
    fn refused_changes_leave_the_run_alone_and_bad_journals_are_named() {
        let mut r = run();
        let before = r.clone();
        let err = apply(&mut r, &Change::Set("alvis.k_r=-1".into())).unwrap_err();
        assert_eq!(
            err.to_string(),
            before.preset.clone().set("alvis.k_r=-1").unwrap_err().to_string()
        );
        assert!(apply(&mut r, &Change::Set("seed=4".into())).is_err());
        assert!(apply(&mut r, &Change::Pose(99)).is_err());
        assert!(r == before);
        let mut journal = Journal::of(&r);
        journal.entries = vec![
            Entry {
                at: 9,
                change: Change::Pose(1),
            },
            Entry {
                at: 3,
                change: Change::Pose(1),
            },
        ];
        assert_eq!(journal.validate().unwrap_err().field, "entries[1].at");
        journal.entries.reverse();
        journal.branch(5);
        assert_eq!(
            journal.entries,
            [Entry {
                at: 3,
                change: Change::Pose(1)
            }]
        );
    }
}
