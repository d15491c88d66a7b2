//! The reaching screen (Figures 2 and 3): the trunk following a target arrow
//! through the network's error channel, the logarithmic strobe of its
//! approach, the errors, and their fall over the iterations.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::symbols::Marker;
use ratatui::text::Line;
use ratatui::widgets::canvas::Canvas;
use ratatui::widgets::{Axis, Block, Chart, Dataset, GraphType, Paragraph, Wrap};

use super::areas::ReachAreas;
use super::shapes;
use super::theme::Theme;
use crate::app::{ReachView, View};
use crate::sim::model::reaching::Errors;

/// Draw the three reaching panes into their areas.
pub fn render(frame: &mut Frame<'_>, areas: ReachAreas, view: &View, reach: &ReachView, theme: Theme) {
    arm(frame, areas.arm, view, reach, theme);
    info(frame, areas.info, reach, theme);
    errors(frame, areas.chart, reach, theme);
}

fn arm(frame: &mut Frame<'_>, area: Rect, view: &View, reach: &ReachView, theme: Theme) {
    let (x, y) = shapes::workspace(&view.trunk, &view.goals, area);
    let title = format!(" Reaching{} ", strobe_title(reach.strobe.len()));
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
            shapes::arrow(ctx, (reach.tail, reach.head), 0.03, theme.goal(), false);
            ctx.layer();
            shapes::arm(ctx, &reach.arm, theme.arm());
            shapes::joints(ctx, &reach.arm, theme.arm());
        });
    frame.render_widget(canvas, area);
}

/// The strobe's iterations as drawn: the powers of two the reach ran to.
fn strobe_title(ghosts: usize) -> String {
    let powers: Vec<String> = (0..ghosts).map(|k| (1u64 << k).to_string()).collect();
    match powers.as_slice() {
        [] => String::new(),
        [_, _, _, _, ..] => format!(" · strobe after iterations 1, 2, 4, …, {}", powers[ghosts - 1]),
        few => format!(" · strobe after iterations {}", few.join(", ")),
    }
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

#[cfg(test)]
mod tests {
    use super::strobe_title;

    #[test]
    fn the_strobe_title_ends_at_the_last_ghost_drawn() {
        assert_eq!(strobe_title(0), "");
        assert_eq!(strobe_title(2), " · strobe after iterations 1, 2");
        assert_eq!(strobe_title(8), " · strobe after iterations 1, 2, 4, …, 128");
        assert_eq!(strobe_title(9), " · strobe after iterations 1, 2, 4, …, 256");
    }
}
