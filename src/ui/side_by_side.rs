//! ALVIS and the random baseline side by side on the same goal sequence: both
//! arms, and both time-per-goal lines on one chart.

use ratatui::Frame;

use super::areas::CompareAreas;
use super::theme::Theme;
use super::{arm, time_per_goal};
use crate::app::{AlvisView, ChartView, Frames, View};

/// Draw the two runs into their areas.
pub fn render(
    frame: &mut Frame<'_>,
    areas: CompareAreas,
    runs: [(&View, &AlvisView); 2],
    (chart, frames): (ChartView, &Frames),
    theme: Theme,
) {
    for ((run, pane), framing) in runs
        .iter()
        .zip([areas.left, areas.right])
        .zip([&frames.arm, &frames.partner])
    {
        let who = run.1.policy.name().to_uppercase();
        arm::render(frame, pane, *run, (framing, theme), Some(&who));
    }
    let goals = &runs[0].0.goals;
    time_per_goal::render(frame, areas.chart, (goals, &[runs[0].1, runs[1].1]), chart, theme);
}
