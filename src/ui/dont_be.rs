//! The don't-be subnetwork (the middle display of Figures 5 and 6): the m
//! don't-be units of the current goal as ghost arms, the winner of step 2's
//! competition drawn distinctly, each with its strength.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

use super::theme::Theme;
use super::{shapes, unit_pane};
use crate::app::{AlvisView, View};
use crate::sim::robot::Robot;

/// Draw the don't-be pane.
pub fn render(frame: &mut Frame<'_>, area: Rect, (view, alvis): (&View, &AlvisView), theme: Theme) {
    // Keep at least two canvas rows per list row.
    let rows = (alvis.dont_bes.len() as u16).min(area.height.saturating_sub(5) / 2);
    let title = format!(" Don't-be · winner {} ", alvis.winner + 1);
    let list_area = unit_pane::render(frame, area, (title, rows), (view, alvis.goal), theme, |ctx| {
        for (i, unit) in alvis.dont_bes.iter().enumerate().filter(|(i, _)| *i != alvis.winner) {
            shapes::arm(ctx, &unit.ghost, theme.dont_be());
            label(ctx, &unit.ghost, format!("{}", i + 1), Style::new().fg(theme.dont_be()));
        }
        ctx.layer();
        if let Some(w) = alvis.dont_bes.get(alvis.winner) {
            shapes::arm(ctx, &w.ghost, theme.winner());
            shapes::joints(ctx, &w.ghost, theme.winner());
            let bold = Style::new()
                .fg(theme.winner())
                .add_modifier(ratatui::style::Modifier::BOLD);
            label(ctx, &w.ghost, format!("[{}]", alvis.winner + 1), bold);
        }
    });
    let lines: Vec<Line<'_>> = alvis
        .dont_bes
        .iter()
        .enumerate()
        .take(rows as usize)
        .map(|(i, u)| {
            let win = i == alvis.winner;
            let mark = if win { "►" } else { " " };
            let style = if win { theme.strong() } else { theme.dim() };
            Line::from(vec![Span::styled(
                format!(
                    "{mark}{} s⁻ {:.3} r⁻ {:.2} d {:.2}",
                    i + 1,
                    u.strength,
                    u.radius,
                    u.activation
                ),
                style,
            )])
        })
        .collect();
    frame.render_widget(Paragraph::new(lines), list_area);
}

fn label(
    ctx: &mut ratatui::widgets::canvas::Context<'_>,
    ghost: &crate::sim::robot::Config,
    text: String,
    style: Style,
) {
    let tip = Robot::tip(ghost);
    if tip.0.is_finite() && tip.1.is_finite() {
        ctx.print(tip.0, tip.1, Span::styled(text, style));
    }
}
