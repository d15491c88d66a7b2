//! The do-be map (the left display of Figures 5 and 6): the current goal's
//! do-be unit drawn as the arm configuration its weight vector encodes, with
//! its strength and radius.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::symbols::Marker;
use ratatui::text::Line;
use ratatui::widgets::canvas::Canvas;
use ratatui::widgets::{Block, Paragraph};

use super::shapes;
use super::theme::Theme;
use crate::app::view::View;

/// Draw the do-be pane.
pub fn render(frame: &mut Frame<'_>, area: Rect, view: &View, theme: Theme) {
    let block = Block::bordered().title(format!(" Do-be · \"touch {}\" ", view.goal_label()));
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let [canvas_area, text_area] = inner.layout(&Layout::vertical([Constraint::Min(1), Constraint::Length(2)]));
    let (x, y) = shapes::workspace(
        &view.trunk,
        &view.goals,
        canvas_area.outer(ratatui::layout::Margin::new(1, 1)),
    );
    let unit = &view.do_be;
    let canvas = Canvas::default()
        .marker(Marker::Braille)
        .x_bounds(x)
        .y_bounds(y)
        .paint(|ctx| {
            shapes::keypad(ctx, &view.goals, view.goal, (theme.key(), theme.goal()), false);
            ctx.layer();
            shapes::arm(ctx, &unit.ghost, theme.do_be());
            shapes::joints(ctx, &unit.ghost, theme.do_be());
        });
    frame.render_widget(canvas, canvas_area);
    // Negative reinforcement wears s⁺ down during a search, so zero strength
    // does not mean nothing was recorded: the ghost arm shows what was.
    let note = if unit.strength > 0.0 { "pulling" } else { "no pull" };
    let text = vec![
        Line::styled(
            format!("s⁺ {:.3}  r⁺ {:.3}", unit.strength, unit.radius),
            theme.strong(),
        ),
        Line::styled(format!("d⁺ {:.3}  {note}", unit.activation), theme.dim()),
    ];
    frame.render_widget(Paragraph::new(text), text_area);
}
