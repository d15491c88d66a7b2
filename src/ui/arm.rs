//! The arm pane (the right-hand display of Figures 5 and 6): the workspace,
//! the twelve keys with their labels, the current goal highlighted, the
//! trunk's limbs and joints, and a short fading trail of the tip.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::symbols::Marker;
use ratatui::text::Line;
use ratatui::widgets::Block;
use ratatui::widgets::canvas::{Canvas, Points};

use super::shapes;
use super::theme::Theme;
use crate::app::{AlvisView, View};

/// Draw the arm pane; `who` names the run when two are side by side.
pub fn render(frame: &mut Frame<'_>, area: Rect, (view, alvis): (&View, &AlvisView), theme: Theme, who: Option<&str>) {
    let (x, y) = shapes::workspace(&view.trunk, &view.goals, area);
    let title = match who {
        Some(name) => Line::from(format!(" {name} · goal \"touch {}\" ", view.label(alvis.goal))),
        None => Line::from(format!(" Arm · goal \"touch {}\" ", view.label(alvis.goal))),
    };
    let subtitle = Line::from(format!(" {} iterations on this goal ", alvis.iterations_this_goal)).right_aligned();
    let canvas = Canvas::default()
        .block(Block::bordered().title(title).title_bottom(subtitle))
        .marker(Marker::Braille)
        .x_bounds(x)
        .y_bounds(y)
        .paint(|ctx| {
            shapes::keypad(ctx, &view.goals, alvis.goal, (theme.key(), theme.goal()), true);
            ctx.layer();
            let thirds = alvis.trail.len().div_ceil(3).max(1);
            for (age, chunk) in alvis.trail.chunks(thirds).enumerate() {
                let pts: Vec<(f64, f64)> = chunk
                    .iter()
                    .copied()
                    .filter(|p| p.0.is_finite() && p.1.is_finite())
                    .collect();
                ctx.draw(&Points::new(&pts, theme.trail(age)));
            }
            ctx.layer();
            shapes::arm(ctx, &alvis.arm, theme.arm());
            shapes::joints(ctx, &alvis.arm, theme.arm());
        });
    frame.render_widget(canvas, area);
}
