//! The reaching screen (Figures 2 and 3): the trunk following a target arrow
//! through the network's error channel, the logarithmic strobe of its
//! approach, the errors, and their fall over the iterations.

use ratatui::Frame;
use ratatui::layout::{Margin, Rect};
use ratatui::style::Style;
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Axis, Block, Chart, Dataset, GraphType, Paragraph, Wrap};

use super::areas::ReachAreas;
use super::plane;
use super::shapes::{self, Head};
use super::theme::Theme;
use crate::app::{Framing, Pane, ReachView, View};
use crate::sim::model::reaching::Errors;

/// Draw the three reaching panes into their areas, the arm through
/// `framing`.
pub fn render(
    frame: &mut Frame<'_>,
    areas: ReachAreas,
    (view, reach): (&View, &ReachView),
    (framing, theme): (&Framing, Theme),
) {
    arm(frame, areas.arm, (view, reach), (framing, theme));
    info(frame, areas.info, reach, theme);
    errors(frame, areas.chart, reach, theme);
}

fn arm(frame: &mut Frame<'_>, area: Rect, (view, reach): (&View, &ReachView), (framing, theme): (&Framing, Theme)) {
    let vp = plane::viewport(framing, view, Pane::Arm, area.inner(Margin::new(1, 1)));
    let title = if reach.strobe.is_empty() {
        Line::from(" Reaching ")
    } else {
        Line::from(vec![
            Span::raw(" Reaching · "),
            Span::styled("⠁⠁⠁ strobe", Style::new().fg(theme.trail(0))),
            Span::raw(format!(" after iterations {} ", strobe_after(reach.strobe.len()))),
        ])
    };
    let block = Block::bordered().title(title).title_bottom(legend(reach, theme));
    frame.render_widget(block, area);
    let canvas = plane::canvas(&vp, |ctx| {
        if let Some(pose) = &reach.pose {
            let color = if reach.errors == Errors::AllJoints {
                theme.do_be()
            } else {
                theme.key()
            };
            shapes::arm(ctx, pose, (color, color));
        }
        ctx.layer();
        for ghost in &reach.strobe {
            shapes::dotted_arm(ctx, ghost, vp.dot(), theme.trail(0));
        }
        ctx.layer();
        super::arm::limbs(ctx, &reach.arm, vp.dot(), theme);
        // The target over the arm, so that it stays in sight once reached.
        ctx.layer();
        shapes::arrow(ctx, (reach.tail, reach.head), vp.dot(), (Head::Filled, theme.goal()));
    });
    frame.render_widget(canvas, plane::rect(&vp));
    super::arm::ends(frame.buffer_mut(), &vp, (&reach.arm, view.trunk.anchor), theme);
}

/// What the pane's shapes are, in their own colours.
fn legend(reach: &ReachView, theme: Theme) -> Line<'static> {
    let mut spans = vec![
        Span::styled(" ━▶ target", Style::new().fg(theme.goal())),
        Span::raw(format!(" · {} anchor {} tip", super::arm::ANCHOR, super::arm::TIP)),
    ];
    if reach.pose.is_some() {
        spans.push(Span::raw(" · ─ target pose"));
    }
    spans.push(Span::raw(" "));
    Line::from(spans)
}

/// The strobe's iterations as drawn: the powers of two the reach ran to.
/// The iterations the strobe's ghosts were taken after: 1, 2, 4, … up to
/// the last power of two the reach ran to.
fn strobe_after(ghosts: usize) -> String {
    let powers: Vec<String> = (0..ghosts).map(|k| (1u64 << k).to_string()).collect();
    match powers.as_slice() {
        [_, _, _, _, ..] => format!("1, 2, 4, …, {}", powers[ghosts - 1]),
        few => few.join(", "),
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
    use super::strobe_after;

    #[test]
    fn the_strobe_title_ends_at_the_last_ghost_drawn() {
        assert_eq!(strobe_after(2), "1, 2");
        assert_eq!(strobe_after(8), "1, 2, 4, …, 128");
        assert_eq!(strobe_after(9), "1, 2, 4, …, 256");
    }
}
