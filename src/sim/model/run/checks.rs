//! The invariants a run keeps, checked on a loaded or edited one: its
//! parts (preset, network, units, arm), then its counters against the goal
//! history and the folded goals.

use crate::sim::model::error::FieldError;
use crate::sim::model::run::{Run, body};

impl Run {
    /// Every invariant a run keeps, checked on a loaded one: its parts, then
    /// the counters against the goal history.
    pub fn validate(&self) -> Result<(), FieldError> {
        let preset = &self.preset;
        preset.validate().map_err(|e| e.under("preset"))?;
        self.net.validate().map_err(|e| e.under("net"))?;
        let goals = preset.goals.len();
        self.alvis
            .validate(goals, &preset.alvis)
            .map_err(|e| e.under("alvis"))?;
        self.validate_goal_inputs()?;
        self.arm
            .validate(&body(preset, &self.net))
            .map_err(|e| e.under("arm"))?;
        if self.goal as usize >= goals {
            return Err(FieldError::new(
                "goal",
                format!("{} is not one of the {goals} goals", self.goal),
            ));
        }
        if let Some(i) = self.history.iter().position(|g| g.goal as usize >= goals) {
            return Err(FieldError::new(
                format!("history[{i}].goal"),
                format!("is not one of the {goals} goals"),
            ));
        }
        self.validate_counters()?;
        for (name, rng) in [("goal_stream", self.goal_stream.as_ref()), ("rng", Some(&self.rng))] {
            if rng.is_some_and(|r| !r.is_valid()) {
                return Err(FieldError::new(
                    name,
                    "is the all-zero state, which xoshiro256++ cannot leave",
                ));
            }
        }
        Ok(())
    }

    /// A goal network exactly when goals are inputs, and a valid one.
    fn validate_goal_inputs(&self) -> Result<(), FieldError> {
        let wanted = self.preset.alvis.goals_as == crate::sim::model::agent::params::GoalsAs::Inputs;
        match &self.goal_inputs {
            Some(g) if wanted => g.validate(&self.preset.alvis).map_err(|e| e.under("goal_inputs")),
            None if !wanted => Ok(()),
            _ => Err(FieldError::new(
                "goal_inputs",
                "is present exactly when the preset's alvis.goals_as is inputs",
            )),
        }
    }

    fn validate_counters(&self) -> Result<(), FieldError> {
        let cap = self.preset.max_iterations_per_goal;
        if let Some(i) = self.history.iter().position(|g| !g.is_possible(cap)) {
            return Err(FieldError::new(
                format!("history[{i}]"),
                format!("a goal takes 1 to {cap} iterations, and is capped exactly at {cap}"),
            ));
        }
        if self.total_iterations > crate::sim::model::limits::ITERATIONS {
            return Err(FieldError::new(
                "total_iterations",
                format!("must be at most 2^53 = {}", crate::sim::model::limits::ITERATIONS),
            ));
        }
        if self.iterations_this_goal >= self.preset.max_iterations_per_goal {
            return Err(FieldError::new(
                "iterations_this_goal",
                "is past the preset's iteration cap",
            ));
        }
        self.folded.validate(cap).map_err(|e| e.under("folded"))?;
        let folded = self.folded.total().map(|t| t.iterations);
        let recorded = self
            .history
            .iter()
            .try_fold(self.iterations_this_goal, |acc, g| acc.checked_add(g.iterations))
            .zip(folded)
            .and_then(|(kept, folded)| kept.checked_add(folded));
        if recorded != Some(self.total_iterations) {
            return Err(FieldError::new(
                "total_iterations",
                "does not equal the iterations in the history plus the current goal's",
            ));
        }
        Ok(())
    }
}
