//! The screen's named areas, computed here and nowhere else: the panes draw
//! into them and the mouse is hit-tested against them.
//!
//! ```text
//! ┌ Arm · goal ─────────────────┐┌ Do-be ────────┐┌ Don't-be units ─┐
//! │ keys, trunk, tip trail      ││ ghost arm     ││ m ghost arms,   │
//! │                             ││ s⁺ r⁺ d⁺      ││ [winner], s⁻    │
//! └─────────── iterations ──────┘└───────────────┘└─────────────────┘
//! ┌ Time per goal · mean · random baseline ──────────────────────────┐
//! │ recent goals' times, the run's mean, the baseline level          │
//! └──────────────────────────────────────────────────────────────────┘
//!  STATUS  policy · preset · goal · achieved · iter · mean · speed
//!  message, or the load prompt
//!  keys
//! ```
//! Reaching puts the arm (two thirds) beside the target's numbers over the
//! error chart; side by side puts two arm panes over one shared chart.
//! Below [`MIN_SIZE`] the screen says it is too small instead.

use ratatui::layout::{Constraint, Layout, Rect};

/// The smallest usable terminal.
pub const MIN_SIZE: (u16, u16) = (60, 18);

/// The whole screen: the panes and the three bottom lines.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Areas {
    /// Where the screen's panes go.
    pub panes: Rect,
    /// The status line.
    pub status: Rect,
    /// The message line (or the load prompt).
    pub message: Rect,
    /// The key footer.
    pub footer: Rect,
}

/// The ALVIS screen's panes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AlvisAreas {
    /// The arm, keys and trail.
    pub arm: Rect,
    /// The do-be map.
    pub do_be: Rect,
    /// The don't-be subnetwork.
    pub dont_be: Rect,
    /// Why the arm moves, joint by joint.
    pub why: Rect,
    /// Time per goal.
    pub chart: Rect,
}

/// The reaching screen's panes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ReachAreas {
    /// The arm, the arrow and the strobe.
    pub arm: Rect,
    /// The target's numbers.
    pub info: Rect,
    /// The error per iteration.
    pub chart: Rect,
}

/// The side-by-side screen's panes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CompareAreas {
    /// The first run's arm.
    pub left: Rect,
    /// The second run's arm.
    pub right: Rect,
    /// Both runs' time per goal.
    pub chart: Rect,
}

impl Areas {
    /// The areas of a screen of `area`.
    pub fn of(area: Rect) -> Self {
        let [panes, status, message, footer] = area.layout(&Layout::vertical([
            Constraint::Min(8),
            Constraint::Length(1),
            Constraint::Length(1),
            Constraint::Length(1),
        ]));
        Self {
            panes,
            status,
            message,
            footer,
        }
    }

    /// The ALVIS panes; `zoom` gives the chart the whole of them.
    pub fn alvis(&self, zoom: bool) -> AlvisAreas {
        if zoom {
            let none = Rect::new(self.panes.x, self.panes.y, 0, 0);
            return AlvisAreas {
                arm: none,
                do_be: none,
                dont_be: none,
                why: none,
                chart: self.panes,
            };
        }
        let [top, bottom] = with_chart(self.panes, 6, ChartShare::WHY);
        let [arm, do_be, dont_be] = top.layout(&Layout::horizontal([
            Constraint::Percentage(44),
            Constraint::Percentage(28),
            Constraint::Percentage(28),
        ]));
        let [why, chart] = bottom.layout(&Layout::horizontal([
            Constraint::Percentage(44),
            Constraint::Percentage(56),
        ]));
        AlvisAreas {
            arm,
            do_be,
            dont_be,
            why,
            chart,
        }
    }

    /// The reaching panes.
    pub fn reach(&self) -> ReachAreas {
        let [top, chart] = with_chart(self.panes, 6, ChartShare::QUARTER);
        let [arm, info] = top.layout(&Layout::horizontal([
            Constraint::Percentage(66),
            Constraint::Percentage(34),
        ]));
        ReachAreas { arm, info, chart }
    }

    /// The side-by-side panes.
    pub fn compare(&self) -> CompareAreas {
        let [top, chart] = with_chart(self.panes, 8, ChartShare::THIRD);
        let [left, right] = top.layout(&Layout::horizontal([
            Constraint::Percentage(50),
            Constraint::Percentage(50),
        ]));
        CompareAreas { left, right, chart }
    }

    /// The timeline bar: the bottom edge of the ALVIS chart, inside its
    /// corners.
    pub fn timeline(&self, zoom: bool) -> Rect {
        let chart = self.alvis(zoom).chart;
        Rect::new(
            chart.x + 1,
            chart.bottom().saturating_sub(1),
            chart.width.saturating_sub(2),
            1,
        )
    }

    /// The live parameter panel over the panes, `rows` high at most.
    pub fn panel(&self, rows: u16) -> Rect {
        let width = 86.min(self.panes.width);
        let height = rows.min(self.panes.height);
        Rect::new(self.panes.right() - width, self.panes.y, width, height)
    }
}

/// How much of the height a chart under the panes takes.
#[derive(Clone, Copy)]
struct ChartShare {
    divisor: u16,
    min: u16,
    max: u16,
}

impl ChartShare {
    const QUARTER: Self = Self {
        divisor: 4,
        min: 5,
        max: 12,
    };
    const THIRD: Self = Self {
        divisor: 3,
        min: 5,
        max: 14,
    };
    /// Room for the five joints of the why panel beside the chart.
    const WHY: Self = Self {
        divisor: 3,
        min: 8,
        max: 14,
    };
}

/// The chart rule: a share of the height, within the share's bounds, under
/// panes of at least `min_top` rows.
fn with_chart(area: Rect, min_top: u16, share: ChartShare) -> [Rect; 2] {
    let height = (area.height / share.divisor).clamp(share.min, share.max);
    area.layout(&Layout::vertical([
        Constraint::Min(min_top),
        Constraint::Length(height),
    ]))
}
