//! The arm pane (the right-hand display of Figures 5 and 6): the keypad with
//! the current goal marked, the trunk from its anchor to its tip, the tip's
//! trail fading with age, and the forces of the next move drawn at each
//! joint point: the do-be's pull as solid arrows, the winning don't-be's
//! push as dotted ones.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::Block;
use ratatui::widgets::canvas::{Context, Points};

use super::shapes;
use super::theme::Theme;
use crate::app::{AlvisView, View};
use crate::sim::model::agent::forces::Forces;
use crate::sim::model::body::robot::{POINTS, Robot};

/// Draw the arm pane; `who` names the run when two are side by side.
pub fn render(frame: &mut Frame<'_>, area: Rect, (view, alvis): (&View, &AlvisView), theme: Theme, who: Option<&str>) {
    let (x, y) = shapes::workspace(&view.trunk, &view.goals, area);
    let cells_per_key = view.goals.key_size / (x[1] - x[0]) * f64::from(area.width.saturating_sub(2));
    let name = who.unwrap_or("Arm");
    let title = super::success::title(name, view, alvis);
    let scale = alvis
        .forces
        .as_ref()
        .and_then(|f| arrow_scale(f, view.trunk.total_length()));
    let legend = match scale {
        Some(s) => Line::from(vec![
            Span::styled(" ─ pull", Style::new().fg(theme.do_be())),
            Span::styled(" ┄ push", Style::new().fg(theme.winner())),
            Span::raw(format!(" ×{} ", short(s))),
        ]),
        None => Line::from(" ◆ anchor · trail "),
    };
    let count = Line::from(format!(" {} it ", alvis.iterations_this_goal)).right_aligned();
    let canvas = shapes::canvas((x, y), |ctx| {
        let pad = shapes::PadStyle::of(theme, true, cells_per_key >= 3.0);
        shapes::keypad(ctx, &view.goals, alvis.goal, pad);
        ctx.layer();
        trail(ctx, &alvis.trail, theme);
        ctx.layer();
        shapes::arm(ctx, &alvis.arm, theme.arm());
        shapes::joints(ctx, &alvis.arm, theme.arm());
        super::success::mark(ctx, view, alvis, theme);
        if let (Some(forces), Some(s)) = (&alvis.forces, scale) {
            ctx.layer();
            arrows(ctx, alvis, forces, (s, 0.025 * view.trunk.total_length()), theme);
        }
        let anchor = view.trunk.anchor;
        let style = Style::new().fg(theme.arm()).add_modifier(Modifier::BOLD);
        ctx.print(anchor.0, anchor.1, Span::styled("◆", style));
    })
    .block(Block::bordered().title(title).title_bottom(legend).title_bottom(count));
    frame.render_widget(canvas, area);
}

/// The tip's trail in three ages, each fainter and sparser than the next,
/// so that its direction shows without colour.
fn trail(ctx: &mut Context<'_>, trail: &[(f64, f64)], theme: Theme) {
    let thirds = trail.len().div_ceil(3).max(1);
    for (age, chunk) in trail.chunks(thirds).enumerate() {
        let every = 3 - age.min(2);
        let pts: Vec<(f64, f64)> = chunk
            .iter()
            .rev()
            .step_by(every)
            .copied()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .collect();
        ctx.draw(&Points::new(&pts, theme.trail(age)));
    }
}

/// The pull and push at each joint point, `scale` times their length.
fn arrows(ctx: &mut Context<'_>, alvis: &AlvisView, forces: &Forces, (scale, head): (f64, f64), theme: Theme) {
    for i in 0..POINTS {
        let p = Robot::point(&alvis.arm, i);
        for (force, color, dotted) in [
            (&forces.pull, theme.do_be(), false),
            (&forces.push, theme.winner(), true),
        ] {
            let v = Robot::point(force, i);
            let tip = (p.0 + scale * v.0, p.1 + scale * v.1);
            shapes::arrow(ctx, (p, tip), head, color, dotted);
        }
    }
}

/// A round factor that draws the longest force a quarter of the arm's
/// length; none when no force acts.
pub fn arrow_scale(forces: &Forces, reach: f64) -> Option<f64> {
    let longest = (0..POINTS)
        .flat_map(|i| [Robot::point(&forces.pull, i), Robot::point(&forces.push, i)])
        .map(|v| v.0.hypot(v.1))
        .filter(|l| l.is_finite())
        .fold(0.0, f64::max);
    if longest <= 1e-12 {
        return None;
    }
    let raw = 0.25 * reach / longest;
    let mag = 10f64.powf(raw.log10().floor());
    [5.0, 2.0, 1.0].iter().map(|m| m * mag).find(|s| *s <= raw)
}

/// A round factor in few characters: 0.05, 20, 2e3.
fn short(v: f64) -> String {
    let k = v.log10().floor();
    match k as i32 {
        0..=2 => format!("{v:.0}"),
        -3..=-1 => format!("{v:.*}", (-k) as usize),
        _ => format!("{v:.0e}"),
    }
}
