//! ALVIS and the random baseline side by side on the same goal sequence: both
//! arms, and both time-per-goal lines on one chart.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};

use super::theme::Theme;
use super::{arm, time_per_goal};
use crate::app::view::View;

/// Draw the two runs into `area`.
pub fn render(frame: &mut Frame<'_>, area: Rect, left: &View, right: &View, theme: Theme) {
    let chart_height = (area.height / 3).clamp(5, 14);
    let [arms, chart] = area.layout(&Layout::vertical([
        Constraint::Min(8),
        Constraint::Length(chart_height),
    ]));
    let [left_area, right_area] = arms.layout(&Layout::horizontal([
        Constraint::Percentage(50),
        Constraint::Percentage(50),
    ]));
    for (view, pane) in [(left, left_area), (right, right_area)] {
        let who = view.policy.name().to_uppercase();
        arm::render(frame, pane, view, theme, Some(&who));
    }
    time_per_goal::render_runs(frame, chart, &[left, right], theme);
}
