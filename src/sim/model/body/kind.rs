//! Which body the five joints make: Figure 1's trunk, or the two-handed
//! pincer the expanded work also used.

use serde::{Deserialize, Serialize};

use crate::sim::model::choice::Choice;

/// Which body the five joints make.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Kind {
    /// Figure 1's trunk, anchored at `f`.
    #[default]
    #[serde(alias = "trunk")]
    Trunk,
    /// Two hands, `a` and `f`, on a palm anchored at its middle.
    #[serde(alias = "pincer")]
    Pincer,
}

impl Choice for Kind {
    const NAMES: &'static [(Self, &'static str, &'static str)] = &[
        (Kind::Trunk, "trunk", "Figure 1's trunk, anchored at f"),
        (Kind::Pincer, "pincer", "two hands on a palm anchored at its middle"),
    ];
}

impl Kind {
    /// Serde's test for leaving the field out: trunk files stay as they were.
    #[allow(clippy::trivially_copy_pass_by_ref)]
    pub(super) fn is_trunk(&self) -> bool {
        *self == Kind::Trunk
    }
}
