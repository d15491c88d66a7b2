//! The reaching screen (Figures 2 and 3): the trunk following a target arrow
//! through the network's error channel, the logarithmic strobe of its
//! approach, the errors, and their fall over the iterations.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Style;
use ratatui::symbols::Marker;
use ratatui::text::Line;
use ratatui::widgets::canvas::{Canvas, Context, Line as Segment};
use ratatui::widgets::{Axis, Block, Chart, Dataset, GraphType, Paragraph, Wrap};

use super::layout::split;
use super::shapes;
use super::theme::Theme;
use crate::app::view::{ReachView, View};
use crate::sim::reaching::Errors;

/// The arm, info and chart panes of the reaching screen in `area`.
fn panes(area: Rect) -> [Rect; 3] {
    let chart_height = (area.height / 4).clamp(5, 12);
    let [top, chart] = area.layout(&Layout::vertical([
        Constraint::Min(6),
        Constraint::Length(chart_height),
    ]));
    let [arm_area, info_area] = top.layout(&Layout::horizontal([
        Constraint::Percentage(66),
        Constraint::Percentage(34),
    ]));
    [arm_area, info_area, chart]
}

/// The point of the plane under terminal cell (`column`, `row`) of a
/// `screen`-sized terminal, when the cell lies inside the arm pane: how a
/// mouse press becomes a target.
pub fn world_at(screen: Rect, view: &View, column: u16, row: u16) -> Option<(f64, f64)> {
    let [arm_area, _, _] = panes(split(screen)[0]);
    let inner = arm_area.inner(ratatui::layout::Margin::new(1, 1));
    if !inner.contains(ratatui::layout::Position::new(column, row)) {
        return None;
    }
    let (x, y) = shapes::workspace(&view.trunk, &view.goals, arm_area);
    let fx = (f64::from(column - inner.x) + 0.5) / f64::from(inner.width);
    let fy = (f64::from(row - inner.y) + 0.5) / f64::from(inner.height);
    Some((x[0] + fx * (x[1] - x[0]), y[1] - fy * (y[1] - y[0])))
}

/// Draw the three reaching panes into `area`.
pub fn render(frame: &mut Frame<'_>, area: Rect, view: &View, reach: &ReachView, theme: Theme) {
    let [arm_area, info_area, chart] = panes(area);
    arm(frame, arm_area, view, reach, theme);
    info(frame, info_area, reach, theme);
    errors(frame, chart, reach, theme);
}

fn arrow(ctx: &mut Context<'_>, tail: (f64, f64), head: (f64, f64), color: ratatui::style::Color) {
    let all = [tail.0, tail.1, head.0, head.1];
    if all.iter().any(|v| !v.is_finite()) {
        return;
    }
    ctx.draw(&Segment::new(tail.0, tail.1, head.0, head.1, color));
    let (dx, dy) = (head.0 - tail.0, head.1 - tail.1);
    let len = dx.hypot(dy).max(1e-9);
    let (ux, uy) = (dx / len * 0.03, dy / len * 0.03);
    for (sx, sy) in [(-uy, ux), (uy, -ux)] {
        ctx.draw(&Segment::new(
            head.0,
            head.1,
            head.0 - ux + sx * 0.6,
            head.1 - uy + sy * 0.6,
            color,
        ));
    }
}

fn arm(frame: &mut Frame<'_>, area: Rect, view: &View, reach: &ReachView, theme: Theme) {
    let (x, y) = shapes::workspace(&view.trunk, &view.goals, area);
    let title = if reach.strobe.is_empty() {
        " Reaching "
    } else {
        " Reaching · strobe after iterations 1, 2, 4, …, 256 "
    };
    let canvas = Canvas::default()
        .block(Block::bordered().title(title))
        .marker(Marker::Braille)
        .x_bounds(x)
        .y_bounds(y)
        .paint(|ctx| {
            if let Some(pose) = &reach.pose {
                let color = if reach.errors == Errors::AllJoints {
                    theme.do_be()
                } else {
                    theme.key()
                };
                shapes::arm(ctx, pose, color);
            }
            ctx.layer();
            for ghost in &reach.strobe {
                shapes::arm(ctx, ghost, theme.trail(1));
            }
            ctx.layer();
            arrow(ctx, reach.tail, reach.head, theme.goal());
            ctx.layer();
            shapes::arm(ctx, &reach.arm, theme.arm());
            shapes::joints(ctx, &reach.arm, theme.arm());
        });
    frame.render_widget(canvas, area);
}

fn info(frame: &mut Frame<'_>, area: Rect, reach: &ReachView, theme: Theme) {
    let errors = match reach.errors {
        Errors::Arrow => "the arrow: e(a) = h − a, e(b) = t − b",
        Errors::AllJoints => "every joint of the target pose",
    };
    let lines = vec![
        Line::styled(format!(" {}", reach.state()), theme.strong()),
        Line::raw(format!(
            " iteration {} of at most {}",
            reach.iterations, reach.max_iterations
        )),
        Line::raw(""),
        Line::raw(" errors on"),
        Line::styled(format!(" {errors}"), theme.dim()),
        Line::raw(""),
        Line::raw(format!(" head error {:.4}", reach.head_error)),
        Line::raw(format!(" tail error {:.4}", reach.tail_error)),
        Line::raw(format!(" worst      {:.4}", reach.worst_error)),
        Line::raw(format!(" tolerance  {:.4}", reach.tolerance)),
        Line::raw(format!(" k          {}", reach.k)),
    ];
    frame.render_widget(
        Paragraph::new(lines)
            .wrap(Wrap { trim: false })
            .block(Block::bordered().title(" Target ")),
        area,
    );
}

fn errors(frame: &mut Frame<'_>, area: Rect, reach: &ReachView, theme: Theme) {
    let points: Vec<(f64, f64)> = reach
        .error_history
        .iter()
        .enumerate()
        .map(|(i, e)| ((i + 1) as f64, *e))
        .filter(|p| p.1.is_finite())
        .collect();
    let x_max = (points.len() as f64).max(2.0);
    let tolerance = [(1.0, reach.tolerance), (x_max, reach.tolerance)];
    let y_max = points.iter().map(|p| p.1).fold(reach.tolerance * 2.0, f64::max);
    let datasets = vec![
        Dataset::default()
            .marker(Marker::Braille)
            .graph_type(GraphType::Line)
            .style(Style::new().fg(theme.baseline()))
            .data(&tolerance),
        Dataset::default()
            .marker(Marker::Braille)
            .graph_type(GraphType::Line)
            .style(Style::new().fg(theme.arm()))
            .data(&points),
    ];
    let title = format!(" Worst error per iteration · tolerance {:.3} ", reach.tolerance);
    let chart = Chart::new(datasets)
        .block(Block::bordered().title(title))
        .legend_position(None)
        .x_axis(Axis::default().bounds([1.0, x_max]))
        .y_axis(
            Axis::default()
                .bounds([0.0, y_max])
                .labels([Line::from("0"), Line::from(format!("{y_max:.2}"))]),
        );
    frame.render_widget(chart, area);
}
