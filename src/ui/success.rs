//! The success frame in the arm pane: the key just touched filled in (it
//! flashes: the frame before and after show it outlined), the pose that
//! touched it drawn in the do-be's colour (step 5.1 recorded it there), and
//! a tick at the tip. Drawn by shape as well as colour.

use ratatui::buffer::Buffer;
use ratatui::style::{Modifier, Style};
use ratatui::text::Line;
use ratatui::widgets::canvas::{Context, Points};

use super::theme::Theme;
use super::{plane, shapes};
use crate::app::{AlvisView, View, Viewport};
use crate::sim::model::body::robot::Robot;

/// The arm pane's title: the goal sought, or the goal just touched.
pub fn title(name: &str, words: &str, success: bool) -> Line<'static> {
    if success {
        Line::from(format!(" {name} · touched \"{words}\" ✓ "))
    } else {
        Line::from(format!(" {name} · goal \"touch {words}\" "))
    }
}

/// On the success frame, mark the touched key and the pose that touched it.
pub fn mark(ctx: &mut Context<'_>, view: &View, alvis: &AlvisView, (dot, theme): (f64, Theme)) {
    if !alvis.success {
        return;
    }
    for g in view.goals.keys(alvis.goal) {
        let r = view.goals.region(g);
        let n = 8;
        let pts: Vec<(f64, f64)> = (0..=n)
            .flat_map(|i| (0..=n).map(move |j| (i, j)))
            .map(|(i, j)| {
                let f = |k: i32| 2.0 * r.half * f64::from(k) / f64::from(n) - r.half;
                (r.center.0 + f(i), r.center.1 + f(j))
            })
            .collect();
        ctx.draw(&Points::new(&pts, theme.goal()));
    }
    ctx.layer();
    shapes::arm(ctx, &alvis.arm, (theme.do_be(), theme.do_be()));
    shapes::joints(ctx, &alvis.arm, dot, theme.do_be());
}

/// On the success frame, a tick at the tip that touched (drawn over the
/// tip's own mark).
pub fn tick(buf: &mut Buffer, vp: &Viewport, alvis: &AlvisView, theme: Theme) {
    if alvis.success {
        let style = Style::new().fg(theme.do_be()).add_modifier(Modifier::BOLD);
        plane::mark(buf, vp, Robot::tip(&alvis.arm), "✓", style);
    }
}
