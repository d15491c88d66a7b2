//! The live time-per-goal pane (Figure 7, as it happens): iterations per
//! ended goal for the recent goals, the run's mean, and the random baseline's
//! level for the preset.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::symbols::Marker;
use ratatui::text::Line;
use ratatui::widgets::{Axis, Block, Chart, Dataset, GraphType};

use super::theme::Theme;
use crate::app::view::View;

/// Draw the time-per-goal pane.
pub fn render(frame: &mut Frame<'_>, area: Rect, view: &View, theme: Theme) {
    let ended = view.achieved + view.capped;
    let shown = (area.width.saturating_sub(10) as usize * 2).min(view.recent_times.len());
    let recent = &view.recent_times[view.recent_times.len() - shown..];
    let first = ended - shown as u64;
    let points: Vec<(f64, f64)> = recent
        .iter()
        .enumerate()
        .map(|(i, t)| ((first + i as u64 + 1) as f64, *t as f64))
        .collect();
    let x = [
        first as f64 + 1.0,
        (first as f64 + shown as f64).max(first as f64 + 2.0),
    ];
    let level = |v: f64| vec![(x[0], v), (x[1], v)];
    let baseline = level(view.random_baseline);
    let mean = view.mean_time.map(level).unwrap_or_default();
    let top = recent.iter().copied().max().unwrap_or(0) as f64;
    let y_max = top.max(view.random_baseline * 1.2).max(1.0);
    let mean_text = view.mean_time.map_or("-".to_string(), |m| format!("{m:.0}"));
    let title = Line::from(vec![
        " Time per goal · ".into(),
        ratatui::text::Span::styled(format!("mean {mean_text}"), Style::new().fg(theme.arm())),
        " · ".into(),
        ratatui::text::Span::styled(
            format!("random baseline {:.0}", view.random_baseline),
            Style::new().fg(theme.baseline()),
        ),
        format!(" · last {shown} of {ended} goals ").into(),
    ]);
    let datasets = vec![
        Dataset::default()
            .marker(Marker::Braille)
            .graph_type(GraphType::Line)
            .style(Style::new().fg(theme.baseline()))
            .data(&baseline),
        Dataset::default()
            .marker(Marker::Braille)
            .graph_type(GraphType::Line)
            .style(Style::new().fg(theme.arm()))
            .data(&mean),
        Dataset::default()
            .marker(Marker::Braille)
            .graph_type(GraphType::Line)
            .style(Style::new().fg(theme.goal()))
            .data(&points),
    ];
    let chart = Chart::new(datasets)
        .block(Block::bordered().title(title))
        .legend_position(None)
        .x_axis(Axis::default().bounds(x))
        .y_axis(
            Axis::default()
                .bounds([0.0, y_max])
                .labels([Line::from("0"), Line::from(format!("{y_max:.0}"))]),
        );
    frame.render_widget(chart, area);
}
