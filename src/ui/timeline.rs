//! The timeline bar, drawn over the bottom edge of the time-per-goal pane
//! while an earlier iteration is shown: the whole run from iteration 0 to
//! now, a tick where goals were achieved, ● where the screen is; and the
//! go-to prompt on the message line.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::Modifier;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Clear, Paragraph};

use super::theme::Theme;
use crate::app::live_view::BINS;
use crate::app::{TimelineView, live_view};

/// Draw the bar of `timeline` into the row `area`.
pub fn render(frame: &mut Frame<'_>, area: Rect, timeline: &TimelineView, theme: Theme) {
    let label = format!(" {} / {} ", timeline.position, timeline.now);
    let width = (area.width as usize).saturating_sub(label.chars().count() + 2);
    if width < 4 || timeline.achieved.len() != BINS {
        return;
    }
    let here = column(live_view::bin(timeline.position, timeline.now), width);
    let marks: String = (0..width)
        .map(|c| {
            let achieved: u32 = (c * BINS / width..((c + 1) * BINS / width).max(c * BINS / width + 1))
                .map(|b| timeline.achieved[b.min(BINS - 1)])
                .sum();
            match (c == here, achieved) {
                (true, _) => '●',
                (false, 0) => '─',
                (false, _) => '┼',
            }
        })
        .collect();
    let line = Line::from(vec![
        Span::styled("┤", theme.dim()),
        Span::raw(marks),
        Span::styled("├", theme.dim()),
        Span::styled(label, theme.strong().add_modifier(Modifier::REVERSED)),
    ]);
    frame.render_widget(Clear, area);
    frame.render_widget(Paragraph::new(line), area);
}

/// The column of bin `bin` in a bar `width` wide.
fn column(bin: usize, width: usize) -> usize {
    (bin * width / BINS).min(width - 1)
}

/// The go-to prompt over the message line.
pub fn prompt(frame: &mut Frame<'_>, area: Rect, text: &str, theme: Theme) {
    let line = Line::from(vec![
        Span::styled(
            " go to iteration (or g and a goal number; Enter: go, Esc: cancel): ",
            theme.strong(),
        ),
        Span::raw(format!("{text}▏")),
    ]);
    frame.render_widget(Clear, area);
    frame.render_widget(Paragraph::new(line), area);
}
