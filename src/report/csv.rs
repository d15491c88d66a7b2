//! The time-per-goal curve as CSV: one row per goal number.

use std::fmt::Write;

use crate::sim::lab::experiment::Outcome;

/// `goal,mean,ci95_low,ci95_high` rows, goal numbers one-based.
pub fn curve(outcome: &Outcome) -> String {
    let mut out = String::from("goal,mean,ci95_low,ci95_high\n");
    for (i, e) in outcome.curve().iter().enumerate() {
        let _ = writeln!(
            out,
            "{},{:.3},{:.3},{:.3}",
            i + 1,
            e.mean,
            e.mean - e.ci95,
            e.mean + e.ci95
        );
    }
    out
}
