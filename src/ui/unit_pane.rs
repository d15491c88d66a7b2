//! The frame shared by the do-be and don't-be panes: a bordered canvas
//! framed on the keypad and the pane's ghost arms, with the keypad (current
//! goal highlighted) under them, and a few lines of text below it.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::Line;
use ratatui::widgets::Block;
use ratatui::widgets::canvas::Context;

use super::plane;
use super::shapes;
use super::theme::Theme;
use crate::app::{Framing, Pane, View, Viewport};

/// The canvas and the text area of a unit pane in `area` with `text_rows`
/// lines of text.
pub fn split(area: Rect, text_rows: u16) -> [Rect; 2] {
    let inner = Block::bordered().inner(area);
    inner.layout(&Layout::vertical([Constraint::Min(1), Constraint::Length(text_rows)]))
}

/// Draw the pane; `ghosts` paints over the keypad. Returns the canvas's
/// viewport (for text over the ghosts) and the text area of `text_rows`
/// lines under the canvas.
pub fn render(
    frame: &mut Frame<'_>,
    area: Rect,
    ((title, note), text_rows): ((String, &str), u16),
    (view, goal, pane): (&View, usize, Pane),
    (framing, theme): (&Framing, Theme),
    ghosts: impl Fn(&mut Context<'_>, &Viewport),
) -> (Viewport, Rect) {
    let block = Block::bordered()
        .title(title)
        .title_bottom(Line::from(note.to_string()).right_aligned());
    frame.render_widget(block, area);
    let [canvas_area, text_area] = split(area, text_rows);
    let vp = plane::viewport(framing, view, pane, canvas_area);
    let canvas = plane::canvas(&vp, |ctx| {
        shapes::keypad(ctx, &view.goals, goal, ((theme.key(), theme.goal()), true));
        ctx.layer();
        ghosts(ctx, &vp);
    });
    frame.render_widget(canvas, canvas_area);
    (vp, text_area)
}
