//! The live time-per-goal pane (Figure 7, as it happens). Four views: the
//! recent goals and the first goals (each goal's time faintly, a moving
//! average boldly), the whole run in bins (as Figure 7 bins by ten), and
//! each key's first and later times drawn on the keypad (the paper's
//! "peripheral targets"); each against the run's mean and the random
//! baseline, on a linear or log axis whose labels sit at their values. Side
//! by side both runs share one goal axis: goal n of one against goal n of
//! the other (they are posed the same goals), over the goals both have
//! ended. Every line has its own marker, named once in the legend, so no
//! colour is needed.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Axis, Block, Chart, Dataset, GraphType, Paragraph};

use super::theme::Theme;
use crate::app::{AlvisView, ChartMode, ChartView};
use crate::sim::model::goals::keypad::Keypad;

/// The moving average's window, in goals.
pub const AVERAGE: usize = 20;

/// One run's lines, in goal numbers and iterations.
struct Lines {
    faint: Vec<(f64, f64)>,
    bold: Vec<(f64, f64)>,
}

/// Draw the pane for one run or, side by side, several on the same goals.
pub fn render(
    frame: &mut Frame<'_>,
    area: Rect,
    (goals, views): (&Keypad, &[&AlvisView]),
    chart: ChartView,
    theme: Theme,
) {
    let Some(first) = views.first() else { return };
    if chart.mode == ChartMode::Keys {
        keys(frame, area, (goals, first), theme);
        return;
    }
    // Side by side, only the goals every run has ended: goal n against goal n.
    let shared = views.iter().map(|v| v.achieved + v.capped).min().unwrap_or(0) as f64;
    let lines: Vec<Lines> = views.iter().map(|v| lines_of(v, chart.mode).upto(shared)).collect();
    let all = lines.iter().flat_map(|l| l.faint.iter().chain(&l.bold));
    let (lo, hi) = all.fold((f64::MAX, 0.0_f64), |(lo, hi), p| (lo.min(p.0), hi.max(p.0)));
    let x = if hi > 0.0 { [lo, hi.max(lo + 1.0)] } else { [0.0, 1.0] };
    // The axis follows the averages, the mean and the baseline, not single
    // long searches, which run off the top.
    let top = lines
        .iter()
        .flat_map(|l| l.bold.iter().map(|p| p.1))
        .chain(views.iter().filter_map(|v| v.mean_time))
        .fold(first.random_baseline, f64::max)
        .max(1.0)
        * 1.3;
    let scale = Scale::new(chart.log, top);
    let level = |v: f64| vec![(x[0], scale.y(v)), (x[1], scale.y(v))];
    let baseline = level(first.random_baseline);
    let mean = first.mean_time.map(level).unwrap_or_default();
    let lines: Vec<Lines> = lines.into_iter().map(|l| scale.lines(l)).collect();
    let shared_row = first.mean_time.is_some_and(|m| {
        let rows = plot_rows(area);
        row_of(scale.y(m), scale.y_top(), rows, 1.0) == row_of(scale.y(first.random_baseline), scale.y_top(), rows, 4.0)
    });
    let mean_over = sparse(x, mean.first().map_or(0.0, |p| p.1), area);
    let mut datasets = Vec::new();
    if views.len() == 1 && !shared_row {
        datasets.push(dataset(&mean, Marker::Dot, theme.arm(), GraphType::Line));
    }
    for (i, l) in lines.iter().enumerate() {
        let (faint, bold) = colors(i, theme);
        datasets.push(dataset(&l.faint, Marker::Braille, faint, GraphType::Scatter));
        datasets.push(dataset(&l.bold, bold_marker(i), bold, GraphType::Line));
    }
    // Last, so that no other line breaks it.
    datasets.push(dataset(&baseline, Marker::Braille, theme.baseline(), GraphType::Line));
    // In the baseline's row of cells the mean's line would vanish under it:
    // there the mean is a dot every few cells, over it.
    if views.len() == 1 && shared_row {
        datasets.push(dataset(&mean_over, Marker::Dot, theme.arm(), GraphType::Scatter));
    }
    let block = Block::bordered()
        .title(fitted(area, &|words| title(views, chart.mode, theme, words)))
        .title_bottom(fitted(area, &|words| legend(views, chart, theme, words)));
    let chart = Chart::new(datasets)
        .block(block)
        .legend_position(None)
        .x_axis(Axis::default().bounds(x).labels([
            Line::from(format!("{:.0}", x[0])),
            Line::from(format!("goal {:.0}", x[1])).right_aligned(),
        ]))
        .y_axis(Axis::default().bounds([0.0, scale.y_top()]).labels(scale.labels()));
    frame.render_widget(chart, area);
}

/// The rows of cells the chart plots in, in a pane of `area`: all but its
/// border and the x axis's line and labels.
fn plot_rows(area: Rect) -> f64 {
    f64::from(area.height.saturating_sub(4).max(1))
}

/// The row of cells (0 at the top) where ratatui's canvas puts a point at
/// `y` of `0..=top` in `rows` rows of `per_cell` dots each (1 for a dot, 4
/// for braille: the same value may fall in different rows for the two).
fn row_of(y: f64, top: f64, rows: f64, per_cell: f64) -> usize {
    (((top - y) * (rows * per_cell - 1.0) / top).round() as usize) / per_cell as usize
}

/// A level line at `y` across `x` as a point every [`MEAN_EVERY`] cells of
/// a pane of `area`.
fn sparse(x: [f64; 2], y: f64, area: Rect) -> Vec<(f64, f64)> {
    let n = (area.width / MEAN_EVERY).max(2);
    let step = (x[1] - x[0]) / f64::from(n);
    (0..=n).map(|i| (x[0] + f64::from(i) * step, y)).collect()
}

/// How many cells apart the mean's dots are where it shares the baseline's
/// row.
const MEAN_EVERY: u16 = 4;

/// How much a title or legend says: all of it, without the window's
/// range, or in short words; the most that fits a pane's border.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Words {
    Long,
    Medium,
    Short,
}

/// The longest of `line`'s forms that fits the border of `area`.
fn fitted(area: Rect, line: &dyn Fn(Words) -> Line<'static>) -> Line<'static> {
    let fits = |l: &Line| l.width() + 2 <= usize::from(area.width);
    [Words::Long, Words::Medium]
        .into_iter()
        .map(line)
        .find(fits)
        .unwrap_or_else(|| line(Words::Short))
}

/// The bold line's marker of run `i`.
fn bold_marker(i: usize) -> Marker {
    if i == 0 { Marker::Braille } else { Marker::Dot }
}

impl Lines {
    /// Only the goals up to goal `n`.
    fn upto(self, n: f64) -> Self {
        let keep = |pts: Vec<(f64, f64)>| pts.into_iter().filter(|p| p.0 <= n).collect();
        Self {
            faint: keep(self.faint),
            bold: keep(self.bold),
        }
    }
}

/// The faint and bold points of a run in `mode`.
fn lines_of(view: &AlvisView, mode: ChartMode) -> Lines {
    match mode {
        ChartMode::Whole => Lines {
            faint: Vec::new(),
            bold: view.curve.iter().map(|(g, t)| (*g as f64, *t)).collect(),
        },
        ChartMode::First => each_and_average(&view.first_times, 1),
        _ => each_and_average(&view.recent_times, view.recent_first),
    }
}

/// Each of `times` (goal `first` on) and their moving average.
fn each_and_average(times: &[u64], first: u64) -> Lines {
    let at = |i: usize| (first + i as u64) as f64;
    let faint = times.iter().enumerate().map(|(i, t)| (at(i), *t as f64)).collect();
    let bold = times
        .windows(AVERAGE.min(times.len()).max(1))
        .enumerate()
        .map(|(i, w)| (at(i + w.len() - 1), w.iter().sum::<u64>() as f64 / w.len() as f64))
        .collect();
    Lines { faint, bold }
}

/// Linear or log10 iterations on the y axis. ratatui spaces an axis's
/// labels evenly from bottom to top, so each scale chooses its top to put
/// them at their values: whole decades on the log axis (1, 10, 100, 1000),
/// halves on the linear one.
#[derive(Clone, Copy)]
struct Scale {
    log: bool,
    top: f64,
}

impl Scale {
    fn new(log: bool, top: f64) -> Self {
        let top = if log {
            10f64.powf(top.max(10.0).log10().ceil())
        } else {
            top
        };
        Self { log, top }
    }

    fn y(self, v: f64) -> f64 {
        if self.log { v.max(1.0).log10() } else { v }
    }

    fn y_top(self) -> f64 {
        self.y(self.top)
    }

    /// The labels, bottom to top, each at its value.
    fn labels(self) -> Vec<Line<'static>> {
        if self.log {
            (0..=self.y_top().round() as i32)
                .map(|k| Line::from(decade(k)))
                .collect()
        } else {
            vec![
                Line::from("0"),
                Line::from(format!("{:.0}", self.top / 2.0)),
                Line::from(format!("{:.0}", self.top)),
            ]
        }
    }

    fn lines(self, l: Lines) -> Lines {
        let map = |pts: Vec<(f64, f64)>| pts.into_iter().map(|(x, y)| (x, self.y(y))).collect();
        Lines {
            faint: map(l.faint),
            bold: map(l.bold),
        }
    }
}

/// 10^k in few characters: 1, 10, 100, 1000, 10k, 100k, 1M.
fn decade(k: i32) -> String {
    match k {
        0..=3 => format!("{}", 10u64.pow(k as u32)),
        4..=5 => format!("{}k", 10u64.pow(k as u32 - 3)),
        _ => format!("1e{k}"),
    }
}

fn dataset(data: &[(f64, f64)], marker: Marker, color: Color, kind: GraphType) -> Dataset<'_> {
    Dataset::default()
        .marker(marker)
        .graph_type(kind)
        .style(Style::new().fg(color))
        .data(data)
}

/// The colours of run `i`: its goal times and its average.
fn colors(i: usize, theme: Theme) -> (Color, Color) {
    if i == 0 {
        (theme.key(), theme.goal())
    } else {
        (theme.key(), theme.dont_be())
    }
}

/// The numbers first, so that they survive a narrow pane; each in the
/// colour of its line; `short` words for a narrow one.
fn title(views: &[&AlvisView], mode: ChartMode, theme: Theme, words: Words) -> Line<'static> {
    let short = words == Words::Short;
    let mut spans = vec![Span::raw(if short { " Time/goal · " } else { " Time per goal · " })];
    for (i, v) in views.iter().enumerate() {
        let mean = v.mean_time.map_or("-".to_string(), |m| format!("{m:.0}"));
        let (who, color) = if views.len() > 1 {
            (format!("{} ", v.policy.name().to_uppercase()), colors(i, theme).1)
        } else {
            (String::new(), theme.arm())
        };
        spans.push(Span::styled(format!("{who}mean {mean}"), Style::new().fg(color)));
        spans.push(Span::raw(" · "));
    }
    let baseline = if short { "random" } else { "random baseline" };
    spans.push(Span::styled(
        format!("{baseline} {:.0}", views[0].random_baseline),
        Style::new().fg(theme.baseline()),
    ));
    let ended = views.iter().map(|v| v.achieved + v.capped).min().unwrap_or(0);
    let what = match mode {
        _ if words > Words::Long => " ".to_string(),
        ChartMode::Whole => format!(" · whole run, {} goals in bins of {} ", ended, views[0].bin_width),
        ChartMode::First => format!(" · first {} goals ", views[0].first_times.len().min(ended as usize)),
        _ => format!(
            " · last {} of {ended} goals ",
            views[0].recent_times.len().min(ended as usize)
        ),
    };
    spans.push(Span::raw(what));
    Line::from(spans)
}

/// What each marker is, each named once; `short` words for a narrow pane.
fn legend(views: &[&AlvisView], chart: ChartView, theme: Theme, words: Words) -> Line<'static> {
    let short = words == Words::Short;
    let bold = |marker: &str| match (chart.mode, short) {
        (ChartMode::Whole, _) => format!("{marker} bins"),
        (_, false) => format!("{marker} avg of {AVERAGE}"),
        (_, true) => format!("{marker} avg {AVERAGE}"),
    };
    let mut spans = vec![Span::raw(match (chart.mode, short) {
        (ChartMode::Whole, _) => " ",
        (_, false) => " ⠂ each goal · ",
        (_, true) => " ⠂ each · ",
    })];
    if views.len() > 1 {
        for (i, v) in views.iter().enumerate() {
            let marker = if i == 0 { "⠤" } else { "•" };
            let text = format!("{} {} · ", v.policy.name().to_uppercase(), bold(marker));
            spans.push(Span::styled(text, Style::new().fg(colors(i, theme).1)));
        }
    } else {
        spans.push(Span::styled(format!("{} · ", bold("⠤")), Style::new().fg(theme.goal())));
        spans.push(Span::styled("• mean · ", Style::new().fg(theme.arm())));
    }
    let baseline = if short { "⠒ random" } else { "⠒ random baseline" };
    spans.push(Span::styled(baseline, Style::new().fg(theme.baseline())));
    spans.push(Span::raw(if chart.log { " · log " } else { " " }));
    Line::from(spans)
}

/// Each key's first visit and later visits, on the keypad's own grid.
fn keys(frame: &mut Frame<'_>, area: Rect, (goals, view): (&Keypad, &AlvisView), theme: Theme) {
    let block = Block::bordered()
        .title(" Time per goal by key: first visit → later visits' mean (how many) ")
        .title_bottom(Line::from(format!(" against random {:.0} ", view.random_baseline)));
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let columns = view.keys.len().min(goals.columns.max(1) as usize).max(1);
    let rows = view.keys.len().div_ceil(columns);
    let row_areas = Layout::vertical(vec![Constraint::Length(1); rows]).split(inner);
    for (r, row_area) in row_areas.iter().enumerate() {
        let cells = Layout::horizontal(vec![Constraint::Ratio(1, columns as u32); columns]).split(*row_area);
        for (c, cell) in cells.iter().enumerate() {
            let g = r * columns + c;
            let Some(times) = view.keys.get(g) else { continue };
            let first = times.first.map_or("-".to_string(), |t| t.to_string());
            let later = times
                .later_mean()
                .map_or("-".to_string(), |m| format!("{m:.0} ({})", times.later));
            let ratio = times
                .later_mean()
                .or(times.first.map(|t| t as f64))
                .map(|t| t / view.random_baseline);
            let style = match ratio {
                Some(r) if r < 0.65 => Style::new().fg(theme.do_be()),
                Some(r) if r >= 1.0 => Style::new().fg(theme.winner()),
                _ => Style::new(),
            };
            let label = goals.labels.get(g).cloned().unwrap_or_default();
            let text = format!("{label}: {first} → {later}");
            frame.render_widget(Paragraph::new(Line::styled(text, style)), *cell);
        }
    }
}
