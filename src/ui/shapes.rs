//! Canvas shapes shared by the panes: arms, ghost arms and target keys, and
//! bounds that keep the workspace undistorted. Non-finite points are never
//! handed to the canvas (a NaN line end can hang its line drawing).

use ratatui::layout::Rect;
use ratatui::style::Color;
use ratatui::widgets::canvas::{Context, Line, Points, Rectangle};

use crate::sim::goals::Region;
use crate::sim::robot::{Config, POINTS, Robot};

/// x and y bounds that show a square of half-side `half` around `center`
/// inside `area` (borders included) without stretching it: braille dots are
/// square when a cell is twice as tall as it is wide.
pub fn bounds(center: (f64, f64), half: f64, area: Rect) -> ([f64; 2], [f64; 2]) {
    let w = f64::from(area.width.saturating_sub(2).max(1));
    let h = f64::from(area.height.saturating_sub(2).max(1));
    let aspect = w / (2.0 * h);
    let (hx, hy) = if aspect >= 1.0 {
        (half * aspect, half)
    } else {
        (half, half / aspect)
    };
    ([center.0 - hx, center.0 + hx], [center.1 - hy, center.1 + hy])
}

/// The part of the plane every pane shows: centred between the anchor and
/// the keypad, wide enough for most of the trunk's reach (a fully stretched
/// trunk leaves the picture rather than shrinking the keys to a few dots).
pub fn workspace(trunk: &Robot, goals: &crate::sim::goals::Keypad, area: Rect) -> ([f64; 2], [f64; 2]) {
    let center = (
        f64::midpoint(trunk.anchor.0, goals.center.0),
        f64::midpoint(trunk.anchor.1, goals.center.1),
    );
    bounds(center, trunk.total_length() * 0.8, area)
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

/// Every key of the pad, the current goal's (both of them, for two hands) in
/// the second colour; with `labels`,
/// each key's label at its centre.
pub fn keypad(
    ctx: &mut Context<'_>,
    goals: &crate::sim::goals::Keypad,
    current: usize,
    colors: (Color, Color),
    labels: bool,
) {
    let wanted: Vec<usize> = goals.keys(current).collect();
    for (g, region) in goals.regions().enumerate() {
        if !wanted.contains(&g) {
            key(ctx, &region, colors.0);
        }
    }
    ctx.layer();
    for &g in &wanted {
        key(ctx, &goals.region(g), colors.1);
    }
    if labels {
        for (g, region) in goals.regions().enumerate() {
            let style = if wanted.contains(&g) {
                ratatui::style::Style::new().fg(colors.1)
            } else {
                ratatui::style::Style::new().fg(colors.0)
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
        let (x, y) = bounds((0.0, 0.0), 1.0, Rect::new(0, 0, 42, 12));
        assert_eq!(y, [-1.0, 1.0]);
        assert!(((x[1] - x[0]) / (y[1] - y[0]) - 2.0).abs() < 1e-12);
        // A tall pane widens y instead.
        let (x, y) = bounds((1.0, 0.0), 1.0, Rect::new(0, 0, 12, 42));
        assert_eq!(x, [0.0, 2.0]);
        assert!(y[1] - y[0] > 2.0);
    }
}
