//! The do-be map (the left display of Figures 5 and 6): the current goal's
//! do-be unit drawn as the arm configuration its weight vector encodes, with
//! its strength and radius; under a remedy for the edge of the target, how
//! far inside the key its recorded tip lies.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::Paragraph;

use super::theme::Theme;
use super::{shapes, unit_pane};
use crate::app::{AlvisView, Framing, Pane, View};

/// Lines of text under the canvas.
pub const TEXT_ROWS: u16 = 3;

/// Draw the do-be pane through `framing`.
pub fn render(
    frame: &mut Frame<'_>,
    area: Rect,
    (view, alvis): (&View, &AlvisView),
    (framing, theme): (&Framing, Theme),
) {
    let unit = &alvis.do_be;
    // In the goals-as-inputs variant the pane shows the goal network's
    // desired configuration for this goal instead, from the goal's start.
    let unit_name = if alvis.goal_network { "Goal network" } else { "Do-be" };
    let title = format!(" {unit_name} · \"touch {}\" ", super::arm::goal_words(view, alvis.goal));
    // Negative reinforcement wears s⁺ down during a search, so zero strength
    // does not mean nothing was recorded: the ghost arm shows what was.
    let pull = if unit.strength > 0.0 { " pulls " } else { " no pull " };
    let note = match alvis.recorded_depth {
        Some((_, depth)) if depth < 0.0 => format!("{pull}· tip not in the key "),
        Some((_, depth)) => format!("{pull}· tip depth {depth:.2} "),
        None => pull.to_string(),
    };
    let pane = (view, alvis.goal, Pane::DoBe);
    let (_, text_area) = unit_pane::render(
        frame,
        area,
        ((title, &note), TEXT_ROWS),
        pane,
        (framing, theme),
        |ctx, vp| {
            let color = theme.do_be();
            shapes::arm(ctx, &unit.ghost, (color, color));
            shapes::joints(ctx, &unit.ghost, vp.dot(), color);
        },
    );
    let text = vec![
        Line::styled(format!("strength s⁺ {:.3}", unit.strength), theme.strong()),
        Line::raw(format!("radius r⁺ {:.3}", unit.radius)),
        Line::styled(format!("activation d⁺ {:.3}", unit.activation), theme.dim()),
    ];
    frame.render_widget(Paragraph::new(text), text_area);
}
