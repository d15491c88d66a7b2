//! The live time-per-goal pane (Figure 7, as it happens): iterations per
//! ended goal for the recent goals, the run's mean, and the random baseline's
//! level for the preset. Side by side, one line and one mean per run.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Axis, Block, Chart, Dataset, GraphType};

use super::theme::Theme;
use crate::app::AlvisView;

/// Draw the time-per-goal pane for one run.
pub fn render(frame: &mut Frame<'_>, area: Rect, view: &AlvisView, theme: Theme) {
    render_runs(frame, area, &[view], theme);
}

/// The colours of run `i`: its goal times and its mean.
fn colors(i: usize, theme: Theme) -> (Color, Color) {
    if i == 0 {
        (theme.goal(), theme.arm())
    } else {
        (theme.dont_be(), theme.dont_be())
    }
}

fn line(data: &[(f64, f64)], color: Color) -> Dataset<'_> {
    Dataset::default()
        .marker(Marker::Braille)
        .graph_type(GraphType::Line)
        .style(Style::new().fg(color))
        .data(data)
}

/// One run's goal times and its mean level, as chart points.
type Series = (Vec<(f64, f64)>, Vec<(f64, f64)>);

/// Goals achieved or capped.
fn ended(v: &AlvisView) -> u64 {
    v.achieved + v.capped
}

/// The goals on the x axis: how many are shown, and the x bounds. With one
/// run the axis counts goals; with several, it counts back from each run's
/// latest.
fn window(views: &[&AlvisView], area: Rect) -> (usize, u64, [f64; 2]) {
    let width = area.width.saturating_sub(10) as usize * 2;
    let shown = views.iter().map(|v| v.recent_times.len()).max().unwrap_or(0).min(width);
    let first = match views {
        [one] => ended(one) - shown as u64,
        _ => 0,
    };
    let x = [
        first as f64 + 1.0,
        (first as f64 + shown as f64).max(first as f64 + 2.0),
    ];
    (shown, first, x)
}

/// Each run's last `shown` goal times, right-aligned on the axis, and its
/// mean level.
fn series(views: &[&AlvisView], shown: usize, first: u64, x: [f64; 2]) -> Vec<Series> {
    let level = |v: f64| vec![(x[0], v), (x[1], v)];
    views
        .iter()
        .map(|v| {
            let own = v.recent_times.len().min(shown);
            let recent = &v.recent_times[v.recent_times.len() - own..];
            let offset = first + (shown - own) as u64;
            let points = recent
                .iter()
                .enumerate()
                .map(|(i, t)| ((offset + i as u64 + 1) as f64, *t as f64))
                .collect();
            (points, v.mean_time.map(level).unwrap_or_default())
        })
        .collect()
}

/// The title: each run's mean, the baseline, and which goals are shown.
fn title(views: &[&AlvisView], shown: usize, theme: Theme) -> Line<'static> {
    let mut title = vec![Span::raw(" Time per goal · ")];
    for (i, v) in views.iter().enumerate() {
        let mean = v.mean_time.map_or("-".to_string(), |m| format!("{m:.0}"));
        let name = if views.len() > 1 {
            format!("{} mean", v.policy.name().to_uppercase())
        } else {
            "mean".into()
        };
        title.push(Span::styled(
            format!("{name} {mean}"),
            Style::new().fg(colors(i, theme).1),
        ));
        title.push(Span::raw(" · "));
    }
    title.push(Span::styled(
        format!("random baseline {:.0}", views[0].random_baseline),
        Style::new().fg(theme.baseline()),
    ));
    let last = views.iter().map(|v| ended(v)).max().unwrap_or(0);
    let window = if views.len() == 1 {
        format!(" · last {shown} of {last} goals ")
    } else {
        format!(" · each run's last {shown} goals ")
    };
    title.push(Span::raw(window));
    Line::from(title)
}

/// Draw the pane for one or more runs of the same preset. One run is drawn
/// against goal numbers; several, which progress at their own pace, each
/// over its own most recent goals.
pub fn render_runs(frame: &mut Frame<'_>, area: Rect, views: &[&AlvisView], theme: Theme) {
    let Some(first_view) = views.first() else { return };
    let (shown, first, x) = window(views, area);
    let baseline = vec![(x[0], first_view.random_baseline), (x[1], first_view.random_baseline)];
    let series = series(views, shown, first, x);
    let top = series
        .iter()
        .flat_map(|(p, _)| p.iter().map(|q| q.1))
        .fold(0.0, f64::max);
    let y_max = top.max(first_view.random_baseline * 1.2).max(1.0);
    let mut datasets = vec![line(&baseline, theme.baseline())];
    for (i, (points, mean)) in series.iter().enumerate() {
        let (point_color, mean_color) = colors(i, theme);
        datasets.push(line(mean, mean_color));
        datasets.push(line(points, point_color));
    }
    let chart = Chart::new(datasets)
        .block(Block::bordered().title(title(views, shown, theme)))
        .legend_position(None)
        .x_axis(Axis::default().bounds(x))
        .y_axis(
            Axis::default()
                .bounds([0.0, y_max])
                .labels([Line::from("0"), Line::from(format!("{y_max:.0}"))]),
        );
    frame.render_widget(chart, area);
}
