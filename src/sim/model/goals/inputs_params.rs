//! The parameters of the goals-as-inputs variant (the paper's Discussion:
//! "goal information and context information can be integrated by supplying
//! both as inputs to a single network"): whether goals are local units or
//! inputs, and how the goal network learns.

use serde::{Deserialize, Serialize};

use crate::sim::model::choice::Choice;
use crate::sim::model::error::FieldError;
use crate::sim::model::validate::{count, in_range};

/// How a goal reaches the arm's error (Figure 4 step 3's attractor).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum GoalsAs {
    /// Figure 4: one do-be unit per goal, its recorded success the pull.
    #[default]
    #[serde(alias = "units")]
    Units,
    /// The Discussion's alternative: one goal network takes the target and
    /// the configuration and gives the desired configuration, the pull.
    #[serde(alias = "inputs")]
    Inputs,
}

impl Choice for GoalsAs {
    const NAMES: &'static [(Self, &'static str, &'static str)] = &[
        (GoalsAs::Units, "units", "a do-be unit per goal (Figure 4)"),
        (
            GoalsAs::Inputs,
            "inputs",
            "one goal network, target and configuration in, desired configuration out",
        ),
    ];
}

impl GoalsAs {
    /// True for Figure 4's local units (the field is then left out of files).
    pub fn is_units(&self) -> bool {
        *self == GoalsAs::Units
    }
}

/// How the goal network learns from a success (step 5.1's "record" in the
/// variant): `steps` plain gradient steps of rate `rate` on the squared
/// distance between its output and the configuration that succeeded.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GoalNetParams {
    /// Learning rate of each gradient step.
    pub rate: f64,
    /// Gradient steps per success.
    pub steps: u32,
}

impl Default for GoalNetParams {
    /// Chosen by the sweep in docs/results-goals-as-inputs.md.
    fn default() -> Self {
        Self { rate: 0.3, steps: 30 }
    }
}

impl GoalNetParams {
    /// True at the defaults (the field is then left out of files, so presets
    /// and snapshots of Figure 4's ALVIS read and write as before).
    pub fn is_default(&self) -> bool {
        *self == Self::default()
    }

    /// Check the ranges: a rate in (0, 0.5] and at most 1000 steps, so that
    /// a success costs bounded time. Inputs and targets are coordinates of an
    /// arm of length about 1; measured on `paper`, rate 0.6 already diverges
    /// (almost every goal capped), 0.3 does not. No rate bound alone keeps
    /// every training stable (see `GoalNet::train`, which undoes one that
    /// diverges).
    pub fn validate(&self) -> Result<(), FieldError> {
        in_range("rate", self.rate, f64::MIN_POSITIVE, 0.5)?;
        count("steps", u64::from(self.steps), 1, 1000)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_are_checked() {
        assert!(GoalNetParams::default().validate().is_ok());
        let bad_rate = GoalNetParams { rate: 0.0, steps: 1 };
        assert_eq!(bad_rate.validate().unwrap_err().field, "rate");
        let too_fast = GoalNetParams { rate: 0.6, steps: 1 };
        assert_eq!(too_fast.validate().unwrap_err().field, "rate");
        let no_steps = GoalNetParams { rate: 0.1, steps: 0 };
        assert_eq!(no_steps.validate().unwrap_err().field, "steps");
    }
}
