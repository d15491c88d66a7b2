//! The arm pane (the right-hand display of Figures 5 and 6), framed on the
//! keypad, the arm and its trail: the keys with the current goal marked and
//! labelled where the keys are, the tip's trail fading with age, the forces
//! of the next move under the arm at each free joint point (the do-be's
//! pull solid with a filled head, the winning don't-be's push dotted with a
//! double head), and the trunk over them, its limbs in two colours by turns,
//! its joints as blocks, the anchor `◆` and the tip `●`.

use ratatui::Frame;
use ratatui::buffer::Buffer;
use ratatui::layout::{Margin, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::Block;
use ratatui::widgets::canvas::{Context, Points};

use super::labels::{self, KeyLabel};
use super::plane;
use super::shapes::{self, Head};
use super::theme::Theme;
use crate::app::focus;
use crate::app::{AlvisView, Framing, Pane, SceneView, View, Viewport};
use crate::sim::model::agent::forces::Forces;
use crate::sim::model::body::robot::{Config, POINTS, Robot};

/// The anchor's mark.
pub const ANCHOR: &str = "◆";
/// The tip's mark.
pub const TIP: &str = "●";

/// Draw the arm pane through `framing`; `who` names the run when two are
/// side by side.
pub fn render(
    frame: &mut Frame<'_>,
    area: Rect,
    (view, alvis): (&View, &AlvisView),
    (framing, theme): (&Framing, Theme),
    who: Option<&str>,
) {
    let vp = plane::viewport(framing, view, Pane::Arm, area.inner(Margin::new(1, 1)));
    let target = focus::target(view, Pane::Arm);
    let scale = framing.arrow_scale(focus::arrows(alvis, view.trunk.anchor), &target);
    let keys = key_labels(&vp, view);
    let name = who.unwrap_or("Arm");
    let title = super::success::title(name, &goal_words(view, alvis.goal), alvis.success);
    let mut block = Block::bordered().title(title);
    for line in bottom(area.width, (scale, keys.is_some()), alvis.iterations_this_goal, theme) {
        block = block.title_bottom(line);
    }
    frame.render_widget(block, area);
    let canvas = plane::canvas(&vp, |ctx| {
        let outlines = view.goals.key_size >= 3.0 * 2.0 * vp.dot();
        shapes::keypad(ctx, &view.goals, alvis.goal, ((theme.key(), theme.goal()), outlines));
        ctx.layer();
        trail(ctx, &alvis.trail, theme);
        if let (Some(forces), Some(s)) = (&alvis.forces, scale) {
            ctx.layer();
            arrows(ctx, (&alvis.arm, view.trunk.anchor), forces, (s, vp.dot()), theme);
        }
        ctx.layer();
        limbs(ctx, &alvis.arm, vp.dot(), theme);
        super::success::mark(ctx, view, alvis, (vp.dot(), theme));
    });
    frame.render_widget(canvas, plane::rect(&vp));
    let buf = frame.buffer_mut();
    key_text(buf, &vp, (view, alvis.goal), keys.as_deref(), theme);
    ends(buf, &vp, (&alvis.arm, view.trunk.anchor), theme);
    super::success::tick(buf, &vp, alvis, theme);
}

/// The goal's key in words: one key, or both for two hands.
pub fn goal_words(view: &View, goal: usize) -> String {
    let keys: Vec<&str> = view.goals.keys(goal).map(|g| view.label(g)).collect();
    keys.join(" and ")
}

/// Where the key labels go in the arm pane's viewport, off the anchor and
/// the arm's free ends; none when the keys are too small to label.
pub fn key_labels(vp: &Viewport, view: &View) -> Option<Vec<KeyLabel>> {
    let arm = match &view.scene {
        SceneView::Alvis(alvis) => Some(&alvis.arm),
        SceneView::Reach(reach) => Some(&reach.arm),
    };
    let ends = arm.into_iter().flat_map(|x| {
        focus::free_points(x, view.trunk.anchor)
            .filter(|&i| i == 0 || i == POINTS - 1)
            .map(|i| Robot::point(x, i))
    });
    let avoid: Vec<(u16, u16)> = std::iter::once(view.trunk.anchor)
        .chain(ends)
        .filter_map(|p| vp.cell_of(p))
        .collect();
    labels::keys(vp, &view.goals, &avoid)
}

/// The pane's bottom line: what the marks are, and the iterations on this
/// goal where there is room, in long words or in short.
fn bottom(width: u16, (scale, labelled): (Option<f64>, bool), count: u64, theme: Theme) -> Vec<Line<'static>> {
    let count = format!(" {count} it ");
    let room = usize::from(width.saturating_sub(2));
    let long = legend(scale, labelled, false, theme);
    if long.width() + count.len() <= room {
        return vec![long, Line::from(count).right_aligned()];
    }
    let short = legend(scale, labelled, true, theme);
    if short.width() + count.len() <= room {
        return vec![short, Line::from(count).right_aligned()];
    }
    vec![short]
}

fn legend(scale: Option<f64>, labelled: bool, short: bool, theme: Theme) -> Line<'static> {
    let gap = if short { "" } else { " " };
    let mut spans = vec![Span::raw(format!(" {ANCHOR}{gap}anchor {TIP}{gap}tip"))];
    if !labelled {
        spans.push(Span::raw(if short {
            " ·keys unlabelled"
        } else {
            " · keys too small to label"
        }));
    }
    if let Some(s) = scale {
        let sep = if short { " " } else { " · " };
        spans.push(Span::styled(
            format!("{sep}━▶{gap}pull"),
            Style::new().fg(theme.do_be()),
        ));
        spans.push(Span::styled(format!(" ┄»{gap}push"), Style::new().fg(theme.winner())));
        spans.push(Span::raw(format!("{gap}×{}", short_number(s))));
    }
    spans.push(Span::raw(gap));
    Line::from(spans)
}

/// The trunk over everything else: limbs by turns, joints as blocks.
pub fn limbs(ctx: &mut Context<'_>, arm: &Config, dot: f64, theme: Theme) {
    shapes::arm(ctx, arm, theme.limbs());
    shapes::joints(ctx, arm, dot, theme.arm());
}

/// The anchor and the free ends (the tip; both hands of the pincer).
pub fn ends(buf: &mut Buffer, vp: &Viewport, (arm, anchor): (&Config, (f64, f64)), theme: Theme) {
    let style = Style::new().fg(theme.arm()).add_modifier(Modifier::BOLD);
    for i in focus::free_points(arm, anchor).filter(|&i| i == 0 || i == POINTS - 1) {
        plane::mark(buf, vp, Robot::point(arm, i), TIP, style);
    }
    plane::mark(buf, vp, anchor, ANCHOR, style);
}

/// The keys' labels at their cells, the current goal's standing out.
fn key_text(buf: &mut Buffer, vp: &Viewport, (view, goal): (&View, usize), keys: Option<&[KeyLabel]>, theme: Theme) {
    let wanted: Vec<usize> = view.goals.keys(goal).collect();
    for &(cell, g) in keys.unwrap_or_default() {
        let style = if wanted.contains(&g) {
            theme.goal_label()
        } else {
            theme.key_label()
        };
        plane::write(buf, vp, cell, view.label(g), style);
    }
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

/// The pull and push at each free joint point, `scale` times their length.
fn arrows(
    ctx: &mut Context<'_>,
    (arm, anchor): (&Config, (f64, f64)),
    forces: &Forces,
    (scale, dot): (f64, f64),
    theme: Theme,
) {
    for i in focus::free_points(arm, anchor) {
        let p = Robot::point(arm, i);
        for (force, style) in [
            (&forces.push, (Head::Double, theme.winner())),
            (&forces.pull, (Head::Filled, theme.do_be())),
        ] {
            let v = Robot::point(force, i);
            let tip = (p.0 + scale * v.0, p.1 + scale * v.1);
            shapes::arrow(ctx, (p, tip), dot, style);
        }
    }
}

/// A round factor in few characters: 0.05, 20, 2e3.
fn short_number(v: f64) -> String {
    let k = v.log10().floor();
    match k as i32 {
        0..=2 => format!("{v:.0}"),
        -3..=-1 => format!("{v:.*}", (-k) as usize),
        _ => format!("{v:.0e}"),
    }
}
