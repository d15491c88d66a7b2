//! The one mapping from the plane to a pane's cells: a box of the plane
//! fitted undistorted to a grid of braille cells (two dots across, four
//! down), with the dot and cell of a point and the point of a cell. Drawing,
//! key labels and the mouse all go through it, so a label is always where
//! its click lands. Pure maths: no terminal.

/// A box of the plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// Left and right.
    pub x: [f64; 2],
    /// Bottom and top.
    pub y: [f64; 2],
}

impl Bounds {
    /// The smallest box holding every finite point of `points`, if any.
    pub fn around(points: impl IntoIterator<Item = (f64, f64)>) -> Option<Self> {
        points
            .into_iter()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .map(|p| Self {
                x: [p.0, p.0],
                y: [p.1, p.1],
            })
            .reduce(|a, b| a.union(&b))
    }

    /// The smallest box holding both.
    #[must_use]
    pub fn union(&self, other: &Self) -> Self {
        Self {
            x: [self.x[0].min(other.x[0]), self.x[1].max(other.x[1])],
            y: [self.y[0].min(other.y[0]), self.y[1].max(other.y[1])],
        }
    }

    /// The part inside `limit` (the box itself when they do not meet).
    #[must_use]
    pub fn within(&self, limit: &Self) -> Self {
        let clamp = |v: [f64; 2], l: [f64; 2]| [v[0].max(l[0]), v[1].min(l[1])];
        let (x, y) = (clamp(self.x, limit.x), clamp(self.y, limit.y));
        if x[0] < x[1] && y[0] < y[1] {
            Self { x, y }
        } else {
            *self
        }
    }

    /// Whether `other` lies wholly inside.
    pub fn contains(&self, other: &Self) -> bool {
        self.x[0] <= other.x[0] && other.x[1] <= self.x[1] && self.y[0] <= other.y[0] && other.y[1] <= self.y[1]
    }

    /// Width and height.
    pub fn span(&self) -> (f64, f64) {
        (self.x[1] - self.x[0], self.y[1] - self.y[0])
    }

    /// The centre.
    pub fn centre(&self) -> (f64, f64) {
        (f64::midpoint(self.x[0], self.x[1]), f64::midpoint(self.y[0], self.y[1]))
    }

    /// Grown by `by` on every side.
    #[must_use]
    pub fn grown(&self, by: f64) -> Self {
        Self {
            x: [self.x[0] - by, self.x[1] + by],
            y: [self.y[0] - by, self.y[1] + by],
        }
    }

    /// Scaled by `factor` about its centre.
    #[must_use]
    pub fn scaled(&self, factor: f64) -> Self {
        let (c, (w, h)) = (self.centre(), self.span());
        let (hw, hh) = (w * factor / 2.0, h * factor / 2.0);
        Self {
            x: [c.0 - hw, c.0 + hw],
            y: [c.1 - hh, c.1 + hh],
        }
    }

    /// Widened about its centre where a side is shorter than `least`, and
    /// otherwise itself exactly.
    #[must_use]
    pub fn at_least(&self, least: f64) -> Self {
        let widen = |v: [f64; 2]| {
            let mid = f64::midpoint(v[0], v[1]);
            if v[1] - v[0] < least {
                [mid - least / 2.0, mid + least / 2.0]
            } else {
                v
            }
        };
        Self {
            x: widen(self.x),
            y: widen(self.y),
        }
    }

    /// A fraction `t` of the way to `other`, side by side.
    #[must_use]
    pub fn toward(&self, other: &Self, t: f64) -> Self {
        let mix = |a: f64, b: f64| a + t * (b - a);
        Self {
            x: [mix(self.x[0], other.x[0]), mix(self.x[1], other.x[1])],
            y: [mix(self.y[0], other.y[0]), mix(self.y[1], other.y[1])],
        }
    }

    /// Width times height.
    pub fn area(&self) -> f64 {
        let (w, h) = self.span();
        w * h
    }
}

/// A rectangle of terminal cells.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Cells {
    /// Left column.
    pub x: u16,
    /// Top row.
    pub y: u16,
    /// Columns.
    pub width: u16,
    /// Rows.
    pub height: u16,
}

impl Cells {
    /// Whether the cell (`column`, `row`) is inside.
    pub fn contains(&self, column: u16, row: u16) -> bool {
        (self.x..self.x + self.width).contains(&column) && (self.y..self.y + self.height).contains(&row)
    }
}

/// Braille dots per cell, across and down.
const DOTS: (f64, f64) = (2.0, 4.0);

/// A box of the plane on a grid of braille cells, dots square.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Viewport {
    /// The plane shown: `bounds` widened so that dots are square.
    pub shown: Bounds,
    /// Where it is drawn.
    pub cells: Cells,
}

impl Viewport {
    /// `bounds` on `cells`, the shorter side widened about the centre so
    /// that a dot is as wide as it is tall.
    pub fn fit(bounds: &Bounds, cells: Cells) -> Self {
        let (dots_x, dots_y) = Self::dots_of(cells);
        let (w, h) = bounds.span();
        let per_dot = (w / dots_x).max(h / dots_y).max(f64::MIN_POSITIVE);
        let c = bounds.centre();
        let (hw, hh) = (per_dot * dots_x / 2.0, per_dot * dots_y / 2.0);
        Self {
            shown: Bounds {
                x: [c.0 - hw, c.0 + hw],
                y: [c.1 - hh, c.1 + hh],
            },
            cells,
        }
    }

    /// The dot intervals across and down: the canvas puts the first dot on
    /// the box's edge and the last on the other edge.
    fn dots_of(cells: Cells) -> (f64, f64) {
        (
            (f64::from(cells.width.max(1)) * DOTS.0 - 1.0).max(1.0),
            (f64::from(cells.height.max(1)) * DOTS.1 - 1.0).max(1.0),
        )
    }

    /// The plane's length of one dot.
    pub fn dot(&self) -> f64 {
        self.shown.span().0 / Self::dots_of(self.cells).0
    }

    /// The dot (across, down) of `p` in the pane, rounded as the canvas
    /// rounds, if `p` is inside.
    pub fn dot_of(&self, p: (f64, f64)) -> Option<(u32, u32)> {
        let Bounds { x, y } = self.shown;
        if !(x[0] <= p.0 && p.0 <= x[1] && y[0] <= p.1 && p.1 <= y[1]) {
            return None;
        }
        let (dx, dy) = Self::dots_of(self.cells);
        let across = ((p.0 - x[0]) * dx / (x[1] - x[0])).round();
        let down = ((y[1] - p.1) * dy / (y[1] - y[0])).round();
        Some((across as u32, down as u32))
    }

    /// The terminal cell (column, row) where the canvas draws `p`.
    pub fn cell_of(&self, p: (f64, f64)) -> Option<(u16, u16)> {
        let (across, down) = self.dot_of(p)?;
        let column = (f64::from(across) / DOTS.0) as u16;
        let row = (f64::from(down) / DOTS.1) as u16;
        Some((self.cells.x + column, self.cells.y + row))
    }

    /// The point at the middle of the dots of terminal cell (`column`,
    /// `row`), if the cell is in the pane.
    pub fn point_at(&self, column: u16, row: u16) -> Option<(f64, f64)> {
        if !self.cells.contains(column, row) {
            return None;
        }
        let dot = self.dot();
        let across = f64::from(column - self.cells.x) * DOTS.0 + (DOTS.0 - 1.0) / 2.0;
        let down = f64::from(row - self.cells.y) * DOTS.1 + (DOTS.1 - 1.0) / 2.0;
        Some((self.shown.x[0] + across * dot, self.shown.y[1] - down * dot))
    }

    /// The plane's box covered by the dots of a cell.
    pub fn cell_box(&self, column: u16, row: u16) -> Option<Bounds> {
        let (cx, cy) = self.point_at(column, row)?;
        let dot = self.dot();
        let (hw, hh) = (DOTS.0 * dot / 2.0, DOTS.1 * dot / 2.0);
        Some(Bounds {
            x: [cx - hw, cx + hw],
            y: [cy - hh, cy + hh],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CELLS: Cells = Cells {
        x: 3,
        y: 2,
        width: 40,
        height: 10,
    };

    fn square() -> Bounds {
        Bounds {
            x: [-1.0, 1.0],
            y: [-1.0, 1.0],
        }
    }

    #[test]
    fn dots_are_square_and_the_box_is_kept() {
        let vp = Viewport::fit(&square(), CELLS);
        let (w, h) = vp.shown.span();
        assert!(vp.shown.contains(&square()));
        assert!((h - 2.0).abs() < 1e-12, "the taller side is kept");
        assert!((w / 79.0 - h / 39.0).abs() < 1e-12, "one dot as wide as tall");
        let tall = Viewport::fit(&square(), Cells { width: 5, ..CELLS });
        assert!((tall.shown.span().0 - 2.0).abs() < 1e-12 && tall.shown.span().1 > 2.0);
    }

    #[test]
    fn a_cell_and_its_point_agree_both_ways() {
        let vp = Viewport::fit(&square(), CELLS);
        for column in CELLS.x..CELLS.x + CELLS.width {
            for row in CELLS.y..CELLS.y + CELLS.height {
                let p = vp.point_at(column, row).unwrap();
                assert_eq!(vp.cell_of(p), Some((column, row)));
                assert!(
                    vp.cell_box(column, row)
                        .unwrap()
                        .contains(&Bounds::around([p]).unwrap())
                );
            }
        }
        assert_eq!(vp.point_at(CELLS.x - 1, CELLS.y), None);
        assert_eq!(vp.cell_of((50.0, 0.0)), None);
        // The corners land in the corner cells.
        assert_eq!(vp.cell_of((vp.shown.x[0], vp.shown.y[1])), Some((CELLS.x, CELLS.y)));
        let last = (CELLS.x + CELLS.width - 1, CELLS.y + CELLS.height - 1);
        assert_eq!(vp.cell_of((vp.shown.x[1], vp.shown.y[0])), Some(last));
    }

    #[test]
    fn boxes_grow_shrink_and_meet() {
        let b = Bounds::around([(0.0, 0.0), (2.0, 1.0), (f64::NAN, 5.0)]).unwrap();
        assert_eq!(
            b,
            Bounds {
                x: [0.0, 2.0],
                y: [0.0, 1.0]
            }
        );
        assert!(b.grown(0.5).contains(&b) && !b.contains(&b.grown(0.5)));
        assert_eq!(b.scaled(0.5).span(), (1.0, 0.5));
        assert_eq!(
            b.at_least(1.5),
            Bounds {
                x: [0.0, 2.0],
                y: [-0.25, 1.25]
            }
        );
        assert_eq!(b.toward(&b.grown(1.0), 0.5), b.grown(0.5));
        assert_eq!(
            b.within(&square()),
            Bounds {
                x: [0.0, 1.0],
                y: [0.0, 1.0]
            }
        );
        assert_eq!(Bounds::around(std::iter::empty()), None);
    }
}
