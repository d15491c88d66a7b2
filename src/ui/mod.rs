//! Pure render functions: the app state into a ratatui frame. Nothing here
//! reads a clock, a terminal or the simulation; the same code draws the live
//! explorer and the headless `--render` screen. `areas` names the screen's
//! areas once, and `plane` each pane's viewport, for drawing and for the
//! mouse alike.
pub(crate) mod areas;
mod arm;
mod do_be;
mod dont_be;
mod help;
mod hit;
mod labels;
mod narration;
mod notice;
mod params;
mod plane;
mod prompt;
mod reach;
mod screen;
mod shapes;
mod side_by_side;
mod status;
mod success;
mod theme;
mod time_per_goal;
mod timeline;
mod title;
mod too_small;
mod unit_pane;
mod why;

use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;

pub use help::clamp as clamp_help;
pub use hit::{canvases, spot_at};
pub use screen::render;

use crate::app::App;

/// The screen as plain text lines, drawn by [`render`] into a `TestBackend`.
pub fn render_to_string(app: &App, width: u16, height: u16) -> String {
    let mut terminal = Terminal::new(TestBackend::new(width, height)).expect("a test backend never fails");
    terminal
        .draw(|frame| render(frame, app))
        .expect("a test backend never fails");
    buffer_text(terminal.backend().buffer())
}

/// A buffer's symbols, one line per row, trailing spaces trimmed.
fn buffer_text(buffer: &Buffer) -> String {
    let area = buffer.area;
    let mut out = String::new();
    for y in area.top()..area.bottom() {
        let line: String = (area.left()..area.right()).map(|x| buffer[(x, y)].symbol()).collect();
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}
