//! The time-per-goal curve as CSV: one row per goal number.

use std::fmt::Write;

use crate::sim::lab::experiment::{Estimate, Outcome};

/// `goal,mean,ci95_low,ci95_high` rows, goal numbers one-based.
pub fn curve(outcome: &Outcome) -> String {
    estimates(&outcome.curve())
}

/// [`curve`]'s rows for any per-goal estimates (a curve pooled over seeds).
pub fn estimates(curve: &[Estimate]) -> String {
    let mut out = String::from("goal,mean,ci95_low,ci95_high\n");
    for (i, e) in curve.iter().enumerate() {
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
