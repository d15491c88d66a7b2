//! The frame shared by the do-be and don't-be panes: a bordered workspace
//! canvas with the keypad (current goal highlighted) under the pane's ghost
//! arms, and a few lines of text below it.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Margin, Rect};
use ratatui::text::Line;
use ratatui::widgets::Block;
use ratatui::widgets::canvas::Context;

use super::shapes;
use super::theme::Theme;
use crate::app::View;

/// Draw the pane; `ghosts` paints over the keypad. Returns the text area of
/// `text_rows` lines under the canvas.
pub fn render(
    frame: &mut Frame<'_>,
    area: Rect,
    ((title, note), text_rows): ((String, &str), u16),
    (view, goal): (&View, usize),
    theme: Theme,
    ghosts: impl Fn(&mut Context<'_>),
) -> Rect {
    let block = Block::bordered()
        .title(title)
        .title_bottom(Line::from(note.to_string()).right_aligned());
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let [canvas_area, text_area] = inner.layout(&Layout::vertical([Constraint::Min(1), Constraint::Length(text_rows)]));
    let (x, y) = shapes::workspace(&view.trunk, &view.goals, canvas_area.outer(Margin::new(1, 1)));
    let canvas = shapes::canvas((x, y), |ctx| {
        shapes::keypad(ctx, &view.goals, goal, shapes::PadStyle::of(theme, false, true));
        ctx.layer();
        ghosts(ctx);
    });
    frame.render_widget(canvas, canvas_area);
    text_area
}
