//! Canvas shapes shared by the panes: arms, ghost arms, arrows and target
//! keys, sized in dots of the pane's viewport so that they read alike at
//! every size. Non-finite points are never handed to the canvas (a NaN line
//! end can hang its line drawing).

use ratatui::style::Color;
use ratatui::widgets::canvas::{Context, Line, Points, Rectangle};

use crate::sim::model::body::robot::{Config, POINTS, Robot};
use crate::sim::model::goals::keypad::{Keypad, Region};

fn finite(p: (f64, f64)) -> bool {
    p.0.is_finite() && p.1.is_finite()
}

/// A chain of limbs through the six points of `x`, anchor to tip, in
/// `colors` by turns so that neighbouring limbs are told apart.
pub fn arm(ctx: &mut Context<'_>, x: &Config, colors: (Color, Color)) {
    for i in 0..POINTS - 1 {
        let (a, b) = (Robot::point(x, i), Robot::point(x, i + 1));
        let color = if i % 2 == 0 { colors.0 } else { colors.1 };
        if finite(a) && finite(b) {
            ctx.draw(&Line::new(a.0, a.1, b.0, b.1, color));
        }
    }
}

/// The limbs of `x` as dots two dots apart (`dot` long each), for ghosts
/// that must not be taken for the arm without colour.
pub fn dotted_arm(ctx: &mut Context<'_>, x: &Config, dot: f64, color: Color) {
    let mut coords = Vec::new();
    for i in 0..POINTS - 1 {
        let (a, b) = (Robot::point(x, i), Robot::point(x, i + 1));
        if !(finite(a) && finite(b)) {
            continue;
        }
        let steps = ((a.0 - b.0).hypot(a.1 - b.1) / (2.0 * dot)).ceil().min(400.0) as u32;
        coords.extend((0..steps.max(1)).map(|k| {
            let t = f64::from(k) / f64::from(steps.max(1));
            (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1))
        }));
    }
    ctx.draw(&Points::new(&coords, color));
}

/// The four joints between the limbs of `x` as solid blocks of dots, three
/// dots across (`dot` long each), so that the limbs can be counted.
pub fn joints(ctx: &mut Context<'_>, x: &Config, dot: f64, color: Color) {
    let coords: Vec<(f64, f64)> = (1..POINTS - 1)
        .map(|i| Robot::point(x, i))
        .filter(|p| finite(*p))
        .flat_map(|p| {
            (0..9).map(move |k| {
                let (i, j) = (f64::from(k % 3) - 1.0, f64::from(k / 3) - 1.0);
                (p.0 + i * dot, p.1 + j * dot)
            })
        })
        .collect();
    ctx.draw(&Points::new(&coords, color));
}

/// How an arrow is drawn, so that kinds differ without colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Head {
    /// A solid shaft and a filled head (the do-be's pull, the target).
    Filled,
    /// A dotted shaft and a double open head (the don't-be's push).
    Double,
}

/// An arrow from `tail` to `head`, its head four dots (`dot` long) long;
/// none shorter than two dots.
pub fn arrow(ctx: &mut Context<'_>, (tail, head): ((f64, f64), (f64, f64)), dot: f64, (kind, color): (Head, Color)) {
    if !(finite(tail) && finite(head)) {
        return;
    }
    let (dx, dy) = (head.0 - tail.0, head.1 - tail.1);
    let len = dx.hypot(dy);
    if len < 2.0 * dot {
        return;
    }
    let (ux, uy) = (dx / len, dy / len);
    let size = 4.0 * dot;
    let at = |back: f64, side: f64| (head.0 - ux * back - uy * side, head.1 - uy * back + ux * side);
    match kind {
        Head::Filled => {
            ctx.draw(&Line::new(tail.0, tail.1, head.0, head.1, color));
            for k in -4..=4 {
                let base = at(size, f64::from(k) * size / 8.0);
                ctx.draw(&Line::new(head.0, head.1, base.0, base.1, color));
            }
        }
        Head::Double => {
            let dots = (len / (2.0 * dot)).floor().min(200.0) as u32;
            let pts: Vec<(f64, f64)> = (0..=dots)
                .map(|i| at(len * f64::from(i) / f64::from(dots.max(1)), 0.0))
                .collect();
            ctx.draw(&Points::new(&pts, color));
            for back in [0.0, 0.6 * size] {
                let apex = at(back, 0.0);
                for side in [-0.6 * size, 0.6 * size] {
                    let end = at(back + size, side);
                    ctx.draw(&Line::new(apex.0, apex.1, end.0, end.1, color));
                }
            }
        }
    }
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

/// Every key of the pad in `colors.0`, outlined when `outlines`, and the
/// current goal's (both of them, for two hands) in `colors.1` with a
/// doubled outline, so that it stands out without colour too.
pub fn keypad(ctx: &mut Context<'_>, goals: &Keypad, current: usize, (colors, outlines): ((Color, Color), bool)) {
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
        let inner = Region {
            half: region.half * 0.8,
            ..region
        };
        key(ctx, &inner, colors.1);
    }
}
