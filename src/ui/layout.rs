//! The screen.
//!
//! ```text
//! ┌ Arm · goal ─────────────────┐┌ Do-be ────────┐┌ Don't-be units ─┐
//! │ keys, trunk, tip trail      ││ ghost arm     ││ m ghost arms,   │
//! │                             ││ s⁺ r⁺ d⁺      ││ [winner], s⁻    │
//! └─────────── iterations ──────┘└───────────────┘└─────────────────┘
//! ┌ Time per goal · mean · random baseline ──────────────────────────┐
//! │ recent goals' times, the run's mean, the baseline level          │
//! └──────────────────────────────────────────────────────────────────┘
//!  STATUS  policy · preset · goal · achieved · iter · mean · speed
//!  message, or the load prompt
//!  keys
//! ```
//! Below [`MIN_SIZE`] the screen says it is too small instead.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::Line;
use ratatui::widgets::Paragraph;

use super::theme::Theme;
use super::{arm, do_be, dont_be, help, reach, side_by_side, status, time_per_goal, too_small};
use crate::app::state::App;

/// The smallest usable terminal.
pub const MIN_SIZE: (u16, u16) = (60, 18);

/// The panes' area and the three bottom lines (status, message, keys).
pub fn split(area: Rect) -> [Rect; 4] {
    area.layout(&Layout::vertical([
        Constraint::Min(8),
        Constraint::Length(1),
        Constraint::Length(1),
        Constraint::Length(1),
    ]))
}

/// Draw the whole screen for `app`.
pub fn render(frame: &mut Frame<'_>, app: &App) {
    let area = frame.area();
    if area.width < MIN_SIZE.0 || area.height < MIN_SIZE.1 {
        too_small::render(frame, area, MIN_SIZE);
        return;
    }
    let theme = Theme::new(app.color);
    let Some(view) = &app.view else {
        frame.render_widget(Paragraph::new(Line::from(" starting the simulation…")), area);
        return;
    };
    let [screen, status_area, message, footer] = split(area);
    if let Some(partner) = &app.partner {
        side_by_side::render(frame, screen, view, partner, theme);
    } else if let Some(reach_view) = &view.reach {
        reach::render(frame, screen, view, reach_view, theme);
    } else {
        alvis_panes(frame, screen, view, theme);
    }
    status::render(frame, [status_area, message, footer], app, view, theme);
    if app.help {
        help::render(frame, area, theme, view.reach.is_some());
    }
}

/// The ALVIS screen: arm, do-be map, don't-be subnetwork, time per goal.
fn alvis_panes(frame: &mut Frame<'_>, area: ratatui::layout::Rect, view: &crate::app::view::View, theme: Theme) {
    let chart_height = (area.height / 4).clamp(5, 12);
    let [panes, chart] = area.layout(&Layout::vertical([
        Constraint::Min(8),
        Constraint::Length(chart_height),
    ]));
    let [arm_area, do_be_area, dont_be_area] = panes.layout(&Layout::horizontal([
        Constraint::Percentage(44),
        Constraint::Percentage(28),
        Constraint::Percentage(28),
    ]));
    arm::render(frame, arm_area, view, theme, None);
    do_be::render(frame, do_be_area, view, theme);
    dont_be::render(frame, dont_be_area, view, theme);
    time_per_goal::render(frame, chart, view, theme);
}
