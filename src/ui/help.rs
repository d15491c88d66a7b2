//! The help overlay: the key table and what the panes show.

use ratatui::Frame;
use ratatui::layout::{Constraint, Flex, Layout, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Block, Clear, Paragraph, Wrap};

use super::theme::Theme;
use crate::app::{Screen, bindings};

/// Draw the overlay centred in `area`, with the keys of `screen`.
pub fn render(frame: &mut Frame<'_>, area: Rect, theme: Theme, screen: Screen) {
    let notes: &[&str] = if screen == Screen::Reach {
        &[
            " The network alone, in reverse: errors at its outputs become",
            " joint changes through the error channel (Figures 2 and 3).",
        ]
    } else {
        &[
            " Arm: keys, current goal highlighted, trunk and tip trail.",
            " Do-be: the goal's recorded success as a ghost arm.",
            " Don't-be: the goal's m repellers, [winner] of step 2.",
        ]
    };
    let mut lines: Vec<Line<'_>> = bindings::rows(screen)
        .map(|b| Line::from(format!(" {:<12} {}", b.keys, b.help)))
        .collect();
    lines.push(Line::raw(""));
    lines.extend(notes.iter().map(|n| Line::styled(*n, theme.dim())));
    let width = 64.min(area.width);
    let height = (lines.len() as u16 + 2).min(area.height);
    let [row] = area.layout(&Layout::vertical([Constraint::Length(height)]).flex(Flex::Center));
    let [popup] = row.layout(&Layout::horizontal([Constraint::Length(width)]).flex(Flex::Center));
    frame.render_widget(Clear, popup);
    let block = Block::bordered().title(" Help · ? h F1 or Esc to close ");
    frame.render_widget(Paragraph::new(lines).block(block).wrap(Wrap { trim: false }), popup);
}
