//! Figure 7 of one experiment as SVG: its time-per-goal curve, binned by ten
//! goals, with the random baseline's mean on the same plan as a level.

use super::svg;
use crate::sim::lab::experiment::Outcome;
use crate::sim::model::preset::Preset;

/// The figure for `outcome` of `preset`, with `baseline` the random policy's
/// outcome on the same plan (for the random policy, the outcome itself).
pub fn plot(preset: &Preset, outcome: &Outcome, baseline: &Outcome) -> String {
    let level = baseline.mean_between(1, baseline.plan.goals).mean;
    let points = outcome.binned(10);
    let label = format!(
        "{} (preset {}), mean of {} runs",
        preset.policy.name(),
        preset.name,
        outcome.plan.reps
    );
    let level_label = format!("random joint changes: {level:.0}");
    let title = format!(
        "Average time per goal over {} runs (Ackley 1988, Figure 7)",
        outcome.plan.reps
    );
    svg::figure7(
        &title,
        outcome.plan.goals,
        &[svg::Series {
            label: &label,
            points: &points,
        }],
        &[svg::Level {
            label: &level_label,
            value: level,
        }],
    )
}
