//! The panes that show the plane draw through one [`Viewport`] each: the
//! framing the app keeps for the pane, fitted to the pane's canvas cells.
//! The canvas, the text written over it and the mouse use the same one.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::symbols::Marker;
use ratatui::widgets::canvas::{Canvas, Context};

use crate::app::focus;
use crate::app::{Cells, Framing, Pane, View, Viewport};

/// A ratatui rectangle as cells.
pub fn cells(r: Rect) -> Cells {
    Cells {
        x: r.x,
        y: r.y,
        width: r.width,
        height: r.height,
    }
}

/// The viewport of `pane` of `view` on the canvas cells `canvas`.
pub fn viewport(framing: &Framing, view: &View, pane: Pane, canvas: Rect) -> Viewport {
    let target = focus::target(view, pane);
    Viewport::fit(&framing.bounds(&target), cells(canvas))
}

/// A braille canvas over the viewport's plane (its cells are where the
/// canvas must be rendered).
pub fn canvas<F: Fn(&mut Context<'_>)>(vp: &Viewport, paint: F) -> Canvas<'static, F> {
    Canvas::default()
        .marker(Marker::Braille)
        .x_bounds(vp.shown.x)
        .y_bounds(vp.shown.y)
        .paint(paint)
}

/// The viewport's cells as a ratatui rectangle.
pub fn rect(vp: &Viewport) -> Rect {
    Rect::new(vp.cells.x, vp.cells.y, vp.cells.width, vp.cells.height)
}

/// Write `text` at the cell (`column`, `row`), clipped to the viewport.
pub fn write(buf: &mut Buffer, vp: &Viewport, (column, row): (u16, u16), text: &str, style: Style) {
    if !vp.cells.contains(column, row) {
        return;
    }
    let room = vp.cells.x + vp.cells.width - column;
    buf.set_stringn(column, row, text, room as usize, style);
}

/// Write `text` at the cell where the canvas draws `p`, if it is in view.
pub fn mark(buf: &mut Buffer, vp: &Viewport, p: (f64, f64), text: &str, style: Style) {
    if let Some(cell) = vp.cell_of(p) {
        write(buf, vp, cell, text, style);
    }
}
