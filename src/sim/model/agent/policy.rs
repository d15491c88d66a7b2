//! The policies a run can follow.

use serde::{Deserialize, Serialize};

use crate::sim::model::choice::Choice;

/// Which controller moves the arm.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Policy {
    /// ALVIS, Figure 4.
    #[serde(alias = "alvis")]
    Alvis,
    /// Uniform random joint changes in ±q.
    #[serde(alias = "random")]
    Random,
}

impl Choice for Policy {
    const NAMES: &'static [(Self, &'static str, &'static str)] = &[
        (Policy::Alvis, "alvis", "ALVIS, Figure 4"),
        (Policy::Random, "random", "Uniform random joint changes in ±q"),
    ];
}

impl Policy {
    /// The name used on the command line and in reports.
    pub fn name(self) -> &'static str {
        Choice::name(self)
    }

    /// The other policy.
    #[must_use]
    pub fn toggled(self) -> Self {
        match self {
            Policy::Alvis => Policy::Random,
            Policy::Random => Policy::Alvis,
        }
    }
}

impl std::fmt::Display for Policy {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
