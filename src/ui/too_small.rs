//! What a too-small terminal shows instead of a broken layout.

use ratatui::Frame;
use ratatui::layout::{Alignment, Rect};
use ratatui::widgets::{Paragraph, Wrap};

/// Draw the message.
pub fn render(frame: &mut Frame<'_>, area: Rect, min: (u16, u16)) {
    let text = format!(
        "Terminal too small: {}x{}.\nalvis-tui needs at least {}x{}.\nEnlarge the window, or press q to quit.",
        area.width, area.height, min.0, min.1
    );
    frame.render_widget(
        Paragraph::new(text)
            .alignment(Alignment::Center)
            .wrap(Wrap { trim: true }),
        area,
    );
}
