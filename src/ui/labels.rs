//! Text over the plane without collisions: each key's label in a cell of
//! its own key, and each ghost arm's number beside its tip, never on
//! another label nor touching one (so "2" and "4" never read "24"), never
//! on the anchor. Drawing and the mouse both ask here where a label is.

use crate::app::Viewport;
use crate::sim::model::goals::keypad::Keypad;

/// The cells taken by labels so far: (column, row, width).
#[derive(Clone, Debug, Default)]
pub struct Taken(Vec<(u16, u16, u16)>);

impl Taken {
    /// Nothing taken but the cells `cells`.
    pub fn with(cells: impl IntoIterator<Item = (u16, u16)>) -> Self {
        Self(cells.into_iter().map(|(c, r)| (c, r, 1)).collect())
    }

    /// Whether `width` cells from (`column`, `row`) are free with a column
    /// to spare on either side.
    fn free(&self, (column, row): (u16, u16), width: u16) -> bool {
        self.0
            .iter()
            .all(|&(c, r, w)| r != row || column + width < c || c + w < column)
    }

    /// Take the first free one of `candidates` for `width` cells.
    pub fn take(&mut self, candidates: impl IntoIterator<Item = (u16, u16)>, width: u16) -> Option<(u16, u16)> {
        let cell = candidates.into_iter().find(|&cell| self.free(cell, width))?;
        self.0.push((cell.0, cell.1, width));
        Some(cell)
    }
}

/// A placed key label: its cell and the goal.
pub type KeyLabel = ((u16, u16), usize);

/// Every key's label in a cell the key covers, nearest its centre first,
/// avoiding the cells `avoid`; none at all when some key has no room (the
/// keys are too small for labels at this size and zoom).
pub fn keys(vp: &Viewport, goals: &Keypad, avoid: &[(u16, u16)]) -> Option<Vec<KeyLabel>> {
    let mut taken = Taken::with(avoid.iter().copied());
    let mut placed = Vec::with_capacity(goals.len());
    for (g, region) in goals.regions().enumerate() {
        let width = goals.labels[g].chars().count().max(1) as u16;
        let key = crate::app::Bounds {
            x: [region.center.0 - region.half, region.center.0 + region.half],
            y: [region.center.1 - region.half, region.center.1 + region.half],
        };
        let mut cells = covered(vp, &key, width);
        cells.sort_by(|a, b| a.0.total_cmp(&b.0));
        let cell = taken.take(cells.into_iter().map(|(_, c)| c), width)?;
        placed.push((cell, g));
    }
    Some(placed)
}

/// The cells whose dots overlap `key` and have room for `width` cells,
/// with their distance from the key's centre.
fn covered(vp: &Viewport, key: &crate::app::Bounds, width: u16) -> Vec<(f64, (u16, u16))> {
    let centre = key.centre();
    let (Some(a), Some(b)) = (
        vp.cell_of((key.x[0].max(vp.shown.x[0]), key.y[1].min(vp.shown.y[1]))),
        vp.cell_of((key.x[1].min(vp.shown.x[1]), key.y[0].max(vp.shown.y[0]))),
    ) else {
        return Vec::new();
    };
    let right = vp.cells.x + vp.cells.width;
    let mut out = Vec::new();
    for row in a.1..=b.1 {
        for column in a.0..=b.0.min(right.saturating_sub(width)) {
            if let Some(p) = vp.point_at(column, row) {
                out.push(((p.0 - centre.0).hypot(p.1 - centre.1), (column, row)));
            }
        }
    }
    out
}

/// The cells round (`column`, `row`), nearest first, for a label beside a
/// point: on it, then right, left, above, below, then further out.
pub fn around((column, row): (u16, u16)) -> impl Iterator<Item = (u16, u16)> {
    const STEPS: [(i32, i32); 13] = [
        (0, 0),
        (1, 0),
        (-1, 0),
        (0, -1),
        (0, 1),
        (1, -1),
        (-1, -1),
        (1, 1),
        (-1, 1),
        (2, 0),
        (-2, 0),
        (0, -2),
        (0, 2),
    ];
    STEPS.into_iter().filter_map(move |(dc, dr)| {
        let c = u16::try_from(i32::from(column) + dc).ok()?;
        let r = u16::try_from(i32::from(row) + dr).ok()?;
        Some((c, r))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::{Bounds, Cells};

    #[test]
    fn labels_keep_apart() {
        let mut taken = Taken::with([(5, 1)]);
        assert_eq!(
            taken.take([(5, 1), (6, 1), (7, 1)], 1),
            Some((7, 1)),
            "one column spare"
        );
        assert_eq!(taken.take([(8, 1), (7, 2)], 2), Some((7, 2)));
        assert_eq!(taken.take([(9, 2)], 1), None, "touching a two-cell label");
        assert_eq!(around((0, 0)).count(), 6, "only cells on the screen");
    }

    #[test]
    fn tiny_keys_go_unlabelled_rather_than_overlap() {
        let goals = crate::sim::model::preset::Preset::builtin("paper").unwrap().goals;
        let big = Bounds {
            x: [-0.4, 0.2],
            y: [-0.3, 0.5],
        };
        let cells = |width, height| Cells {
            x: 0,
            y: 0,
            width,
            height,
        };
        let labels = keys(&Viewport::fit(&big, cells(60, 20)), &goals, &[]).unwrap();
        assert_eq!(labels.len(), goals.len());
        let wide = Bounds {
            x: [-8.0, 8.0],
            y: [-8.0, 8.0],
        };
        assert_eq!(keys(&Viewport::fit(&wide, cells(60, 20)), &goals, &[]), None);
    }
}
