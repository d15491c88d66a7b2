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
use crate::sim::model::body::robot::Robot;

/// Draw the don't-be pane.
pub fn render(frame: &mut Frame<'_>, area: Rect, (view, alvis): (&View, &AlvisView), theme: Theme) {
    // A header and one row per unit, keeping at least two canvas rows per
    // text row.
    let rows = (alvis.dont_bes.len() as u16 + 1).min(area.height.saturating_sub(5) / 2);
    let title = if alvis.forces.is_some() {
        format!(" Don't-be · winner [{}] ", alvis.winner + 1)
    } else {
        " Don't-be · not acting (random) ".to_string()
    };
    let note = if alvis.forces.is_some() {
        " ► winner, pushes "
    } else {
        ""
    };
    let list_area = unit_pane::render(frame, area, ((title, note), rows), (view, alvis.goal), theme, |ctx| {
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
    frame.render_widget(Paragraph::new(list(alvis, rows, area.width >= 32, theme)), list_area);
}

/// A header and one row per unit: strength, radius, activation, the winner
/// marked; in words where the pane is wide enough.
fn list(alvis: &AlvisView, rows: u16, wide: bool, theme: Theme) -> Vec<Line<'static>> {
    let header = if wide {
        " #  strength radius activation"
    } else {
        "   str. rad. act."
    };
    let mut lines = vec![Line::styled(header, theme.dim())];
    lines.extend(
        alvis
            .dont_bes
            .iter()
            .enumerate()
            .take(rows.saturating_sub(1) as usize)
            .map(|(i, u)| {
                let win = i == alvis.winner;
                let mark = if win { "►" } else { " " };
                let style = if win { theme.strong() } else { theme.dim() };
                let text = if wide {
                    format!(
                        "{mark}{}   {:.3}   {:.2}   {:.3}",
                        i + 1,
                        u.strength,
                        u.radius,
                        u.activation
                    )
                } else {
                    format!(
                        "{mark}{} {:4.2} {:4.2} {:4.2}",
                        i + 1,
                        u.strength,
                        u.radius,
                        u.activation
                    )
                };
                Line::styled(text, style)
            }),
    );
    lines
}

fn label(
    ctx: &mut ratatui::widgets::canvas::Context<'_>,
    ghost: &crate::sim::model::body::robot::Config,
    text: String,
    style: Style,
) {
    let tip = Robot::tip(ghost);
    if tip.0.is_finite() && tip.1.is_finite() {
        ctx.print(tip.0, tip.1, Span::styled(text, style));
    }
}
