//! The success frame in the arm pane: the key just touched filled in (it
//! flashes: the frame before and after show it outlined), the pose that
//! touched it drawn in the do-be's colour (step 5.1 recorded it there), and
//! a tick at the tip. Drawn by shape as well as colour.

use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::canvas::{Context, Points};

use super::shapes;
use super::theme::Theme;
use crate::app::{AlvisView, View};
use crate::sim::model::body::robot::Robot;

/// The arm pane's title: the goal sought, or the goal just touched.
pub fn title(name: &str, view: &View, alvis: &AlvisView) -> Line<'static> {
    let label = view.label(alvis.goal);
    if alvis.success {
        Line::from(format!(" {name} · touched \"{label}\" ✓ "))
    } else {
        Line::from(format!(" {name} · goal \"touch {label}\" "))
    }
}

/// On the success frame, mark the touched key and the pose that touched it.
pub fn mark(ctx: &mut Context<'_>, view: &View, alvis: &AlvisView, theme: Theme) {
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
    shapes::arm(ctx, &alvis.arm, theme.do_be());
    shapes::joints(ctx, &alvis.arm, theme.do_be());
    let tip = Robot::tip(&alvis.arm);
    if tip.0.is_finite() && tip.1.is_finite() {
        let style = Style::new().fg(theme.do_be()).add_modifier(Modifier::BOLD);
        ctx.print(tip.0, tip.1, Span::styled("✓", style));
    }
}
