//! Where the mouse points: the point of the plane under a terminal cell, by
//! inverting the arm pane's canvas bounds (the same areas and bounds the
//! pane is drawn with).

use ratatui::layout::{Margin, Position, Rect};

use super::areas::Areas;
use super::shapes;
use crate::app::{Screen, View};

/// The point of the plane under terminal cell (`column`, `row`) of a
/// `screen`-sized terminal showing `kind`, when the cell lies inside the arm
/// pane: how a mouse press becomes a target.
pub fn world_at(screen: Rect, view: &View, kind: Screen, column: u16, row: u16) -> Option<(f64, f64)> {
    let arm_area = Areas::of(screen).arm(kind)?;
    let inner = arm_area.inner(Margin::new(1, 1));
    if !inner.contains(Position::new(column, row)) {
        return None;
    }
    let (x, y) = shapes::workspace(&view.trunk, &view.goals, arm_area);
    let fx = (f64::from(column - inner.x) + 0.5) / f64::from(inner.width);
    let fy = (f64::from(row - inner.y) + 0.5) / f64::from(inner.height);
    Some((x[0] + fx * (x[1] - x[0]), y[1] - fy * (y[1] - y[0])))
}
