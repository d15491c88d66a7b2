//! Canvas shapes shared by the panes: arms, ghost arms and target keys, and
//! bounds that keep the workspace undistorted. Non-finite points are never
//! handed to the canvas (a NaN line end can hang its line drawing).

use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::symbols::Marker;
use ratatui::widgets::canvas::{Canvas, Context, Line, Points, Rectangle};

use crate::sim::model::body::robot::{Config, Kind, POINTS, Robot};
use crate::sim::model::goals::keypad::Region;

/// x and y bounds that show the box `x` × `y` inside `area` (borders
/// included) without stretching it: braille dots are square when a cell is
/// twice as tall as it is wide, so the shorter side is widened about its
/// centre.
pub fn fit(x: [f64; 2], y: [f64; 2], area: Rect) -> ([f64; 2], [f64; 2]) {
    let w = f64::from(area.width.saturating_sub(2).max(1));
    let h = f64::from(area.height.saturating_sub(2).max(1));
    let aspect = w / (2.0 * h);
    let (hx, hy) = ((x[1] - x[0]) / 2.0, (y[1] - y[0]) / 2.0);
    let (hx, hy) = if hx >= hy * aspect {
        (hx, hx / aspect)
    } else {
        (hy * aspect, hy)
    };
    let (cx, cy) = (f64::midpoint(x[0], x[1]), f64::midpoint(y[0], y[1]));
    ([cx - hx, cx + hx], [cy - hy, cy + hy])
}

/// The part of the plane every pane shows: all the arm can reach, and the
/// keypad, so that the whole arm is always in view. The trunk's first limb
/// leaves its anchor upwards (its angle against the base line is within the
/// joint limits), which bounds how low the rest can hang; the pincer's
/// hands reach round their palm in every direction.
pub fn workspace(trunk: &Robot, goals: &crate::sim::model::goals::keypad::Keypad, area: Rect) -> ([f64; 2], [f64; 2]) {
    let reach = trunk.total_length();
    let (ax, ay) = trunk.anchor;
    let low = match trunk.kind {
        Kind::Trunk => {
            let first = trunk.segment_lengths[0];
            ay + first * trunk.min_angle().sin().min(trunk.max_angle().sin()) - (reach - first)
        }
        Kind::Pincer => ay - reach,
    };
    let pad = goals.regions().fold((f64::MAX, f64::MIN, f64::MAX, f64::MIN), |b, r| {
        (
            b.0.min(r.center.0 - r.half),
            b.1.max(r.center.0 + r.half),
            b.2.min(r.center.1 - r.half),
            b.3.max(r.center.1 + r.half),
        )
    });
    let margin = 0.03 * reach;
    let x = [(ax - reach).min(pad.0) - margin, (ax + reach).max(pad.1) + margin];
    let y = [low.min(pad.2) - margin, (ay + reach).max(pad.3) + margin];
    fit(x, y, area)
}

fn finite(p: (f64, f64)) -> bool {
    p.0.is_finite() && p.1.is_finite()
}

/// A chain of limbs through the six points of `x`, anchor to tip.
pub fn arm(ctx: &mut Context<'_>, x: &Config, color: Color) {
    for i in 0..POINTS - 1 {
        let (a, b) = (Robot::point(x, i), Robot::point(x, i + 1));
        if finite(a) && finite(b) {
            ctx.draw(&Line::new(a.0, a.1, b.0, b.1, color));
        }
    }
}

/// An arrow from `tail` to `head` with a head `size` long: solid, or dotted
/// so that it differs without colour.
pub fn arrow(ctx: &mut Context<'_>, (tail, head): ((f64, f64), (f64, f64)), size: f64, color: Color, dotted: bool) {
    if !(finite(tail) && finite(head)) {
        return;
    }
    let (dx, dy) = (head.0 - tail.0, head.1 - tail.1);
    let len = dx.hypot(dy);
    if len <= f64::EPSILON {
        return;
    }
    if dotted {
        let dots = ((len / size) * 3.0).ceil().clamp(2.0, 60.0) as usize;
        let pts: Vec<(f64, f64)> = (0..=dots)
            .filter(|i| i % 2 == 0)
            .map(|i| {
                let f = i as f64 / dots as f64;
                (tail.0 + f * dx, tail.1 + f * dy)
            })
            .collect();
        ctx.draw(&Points::new(&pts, color));
    } else {
        ctx.draw(&Line::new(tail.0, tail.1, head.0, head.1, color));
    }
    let (ux, uy) = (dx / len * size, dy / len * size);
    for (sx, sy) in [(-uy, ux), (uy, -ux)] {
        let end = (head.0 - ux + sx * 0.6, head.1 - uy + sy * 0.6);
        ctx.draw(&Line::new(head.0, head.1, end.0, end.1, color));
    }
}

/// The joint points of `x`.
pub fn joints(ctx: &mut Context<'_>, x: &Config, color: Color) {
    let coords: Vec<(f64, f64)> = (0..POINTS).map(|i| Robot::point(x, i)).filter(|p| finite(*p)).collect();
    ctx.draw(&Points::new(&coords, color));
}

/// The outline of a target key.
pub fn key(ctx: &mut Context<'_>, region: &Region, color: Color) {
    ctx.draw(&Rectangle::new(
        region.center.0 - region.half,
        region.center.1 - region.half,
        2.0 * region.half,
        2.0 * region.half,
        color,
    ));
}

/// A braille canvas over the plane's box `(x, y)`.
pub fn canvas<F: Fn(&mut Context<'_>)>((x, y): ([f64; 2], [f64; 2]), paint: F) -> Canvas<'static, F> {
    Canvas::default()
        .marker(Marker::Braille)
        .x_bounds(x)
        .y_bounds(y)
        .paint(paint)
}

/// How a keypad is drawn.
#[derive(Clone, Copy)]
pub struct PadStyle {
    /// Other keys' colour, the current goal's colour.
    pub colors: (Color, Color),
    /// Each key's label at its centre.
    pub labels: bool,
    /// Outlines for every key; when keys are too small for both, labels win
    /// and only the current goal keeps its outline.
    pub outlines: bool,
}

impl PadStyle {
    /// The theme's key colours, with or without labels and outlines.
    pub fn of(theme: super::theme::Theme, labels: bool, outlines: bool) -> Self {
        Self {
            colors: (theme.key(), theme.goal()),
            labels,
            outlines,
        }
    }
}

/// Every key of the pad, the current goal's (both of them, for two hands)
/// in the second colour with a doubled outline; with labels, the current
/// goal's in reverse video, so that it stands out without colour too.
pub fn keypad(
    ctx: &mut Context<'_>,
    goals: &crate::sim::model::goals::keypad::Keypad,
    current: usize,
    style: PadStyle,
) {
    let PadStyle {
        colors,
        labels,
        outlines,
    } = style;
    let wanted: Vec<usize> = goals.keys(current).collect();
    for (g, region) in goals.regions().enumerate() {
        if outlines && !wanted.contains(&g) {
            key(ctx, &region, colors.0);
        }
    }
    ctx.layer();
    for &g in &wanted {
        let region = goals.region(g);
        key(ctx, &region, colors.1);
        let inner = crate::sim::model::goals::keypad::Region {
            half: region.half * 0.8,
            ..region
        };
        key(ctx, &inner, colors.1);
    }
    if labels {
        for (g, region) in goals.regions().enumerate() {
            let style = if wanted.contains(&g) {
                Style::new().fg(colors.1).add_modifier(Modifier::REVERSED)
            } else {
                Style::new().fg(colors.0)
            };
            ctx.print(
                region.center.0,
                region.center.1,
                ratatui::text::Span::styled(goals.labels[g].clone(), style),
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_keep_dots_square() {
        // 42 x 12 cells inside borders: 40 x 10, so 80 x 40 dots.
        let (x, y) = fit([-1.0, 1.0], [-1.0, 1.0], Rect::new(0, 0, 42, 12));
        assert_eq!(y, [-1.0, 1.0]);
        assert!(((x[1] - x[0]) / (y[1] - y[0]) - 2.0).abs() < 1e-12);
        // A tall pane widens y instead.
        let (x, y) = fit([0.0, 2.0], [-1.0, 1.0], Rect::new(0, 0, 12, 42));
        assert_eq!(x, [0.0, 2.0]);
        assert!(y[1] - y[0] > 2.0);
    }

    #[test]
    fn the_whole_reach_is_in_view() {
        let preset = crate::sim::model::preset::Preset::builtin("paper").unwrap();
        let (x, y) = workspace(&preset.robot, &preset.goals, Rect::new(0, 0, 40, 20));
        let mut rng = crate::sim::model::rng::SimRng::seed_from(5);
        for _ in 0..5000 {
            let theta = crate::sim::model::net::fk_train::random_angles(&preset.robot, &mut rng);
            let arm = preset.robot.forward(&theta);
            for i in 0..POINTS {
                let (px, py) = Robot::point(&arm, i);
                assert!(
                    x[0] <= px && px <= x[1] && y[0] <= py && py <= y[1],
                    "({px}, {py}) off the pane"
                );
            }
        }
    }
}
