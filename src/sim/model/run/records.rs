//! What a run keeps of each iteration and each goal: the record of how a
//! goal ended (the paper's time-per-goal, Figure 7's data) and the event an
//! iteration returns.

use serde::{Deserialize, Serialize};

/// How one goal ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct GoalRecord {
    /// The goal's index.
    pub goal: u32,
    /// Iterations from its presentation to its end: the paper's time-per-goal.
    pub iterations: u64,
    /// True when the goal was abandoned at the preset's iteration cap.
    pub capped: bool,
    /// True when the user posed another goal before this one ended (the
    /// explorer): neither achieved nor capped, and no time-per-goal.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub interrupted: bool,
}

impl GoalRecord {
    /// Whether a run with an iteration cap of `cap` could have made this
    /// record: a goal ends after at least one iteration, achieved at the cap
    /// at the latest, and is abandoned exactly at it.
    pub fn is_possible(&self, cap: u64) -> bool {
        if self.capped {
            self.iterations == cap
        } else {
            (1..=cap).contains(&self.iterations)
        }
    }
}

/// What one iteration did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Event {
    /// The goal is still being searched for.
    Searching,
    /// The goal was satisfied (step 5); a new goal has been chosen.
    Achieved(GoalRecord),
    /// The goal hit the iteration cap and was abandoned; a new goal has been
    /// chosen.
    Capped(GoalRecord),
}

impl Event {
    /// The record of the goal that ended, if one did.
    pub fn ended(&self) -> Option<GoalRecord> {
        match self {
            Event::Searching => None,
            Event::Achieved(r) | Event::Capped(r) => Some(*r),
        }
    }
}
