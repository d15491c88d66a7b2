//! The load prompt's list: the snapshot directory's files, newest first,
//! the picked one marked, over the bottom of the panes.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::{Block, Clear, Paragraph};

use super::theme::Theme;
use crate::app::Prompt;
use crate::app::bindings::{Overlay, own_keys};

/// Files shown at most.
const SHOWN: usize = 8;

/// Draw the list into the bottom of `panes`, when there is one.
pub fn render(frame: &mut Frame<'_>, panes: Rect, prompt: &Prompt, theme: Theme) {
    if prompt.files.is_empty() {
        return;
    }
    let first = prompt.pick.saturating_sub(SHOWN - 1);
    let lines: Vec<Line<'_>> = prompt
        .files
        .iter()
        .enumerate()
        .skip(first)
        .take(SHOWN)
        .map(|(i, path)| {
            let text = format!(" {} {}", if i == prompt.pick { "►" } else { " " }, path.display());
            if i == prompt.pick {
                Line::styled(text, theme.strong())
            } else {
                Line::raw(text)
            }
        })
        .collect();
    let height = (lines.len() as u16 + 2).min(panes.height);
    let area = Rect::new(panes.x, panes.bottom().saturating_sub(height), panes.width, height);
    frame.render_widget(Clear, area);
    let block = Block::bordered().title(format!(" Snapshots, newest first · {} ", own_keys(Overlay::Load)));
    frame.render_widget(Paragraph::new(lines).block(block), area);
}
