//! Pure render functions: the app state into a ratatui frame. Nothing here
//! reads a clock, a terminal or the simulation; the same code draws the live
//! explorer and the headless `--render` screen.
pub mod arm;
pub mod do_be;
pub mod dont_be;
pub mod help;
pub mod layout;
pub mod reach;
pub mod shapes;
pub mod side_by_side;
pub mod status;
pub mod theme;
pub mod time_per_goal;
pub mod too_small;
pub mod unit_pane;

use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;

pub use layout::render;

use crate::app::state::App;

/// The screen as plain text lines, drawn by [`render`] into a `TestBackend`.
pub fn render_to_string(app: &App, width: u16, height: u16) -> String {
    let mut terminal = Terminal::new(TestBackend::new(width, height)).expect("a test backend never fails");
    terminal
        .draw(|frame| render(frame, app))
        .expect("a test backend never fails");
    buffer_text(terminal.backend().buffer())
}

/// A buffer's symbols, one line per row, trailing spaces trimmed.
pub fn buffer_text(buffer: &Buffer) -> String {
    let area = buffer.area;
    let mut out = String::new();
    for y in area.top()..area.bottom() {
        let line: String = (area.left()..area.right()).map(|x| buffer[(x, y)].symbol()).collect();
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}
