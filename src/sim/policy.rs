//! The policies a run can follow.

use serde::{Deserialize, Serialize};

/// Which controller moves the arm.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Policy {
    /// ALVIS, Figure 4.
    Alvis,
    /// Uniform random joint changes in ±q.
    Random,
}

impl Policy {
    /// The lower-case name used on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Policy::Alvis => "alvis",
            Policy::Random => "random",
        }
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
