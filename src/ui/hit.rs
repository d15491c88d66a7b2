//! What the mouse points at: the pane under a terminal cell, and in it the
//! point of the plane and the key, through the same areas, viewports and
//! label places the panes are drawn with.

use ratatui::layout::{Margin, Rect};

use super::areas::Areas;
use super::{arm, do_be, dont_be, plane, unit_pane};
use crate::app::{App, Pane, Screen, Spot, View};

/// The canvas of each pane showing the plane on `app`'s screen of `screen`
/// cells, with the view it shows.
pub fn canvases(screen: Rect, app: &App) -> Vec<(Pane, Rect, &View)> {
    let Some(view) = app.view.as_ref() else {
        return Vec::new();
    };
    let areas = Areas::of(screen);
    let inner = |r: Rect| r.inner(Margin::new(1, 1));
    match app.screen() {
        Screen::Reach => vec![(Pane::Arm, inner(areas.reach().arm), view)],
        Screen::Compare => {
            let c = areas.compare();
            let mut out = vec![(Pane::Arm, inner(c.left), view)];
            out.extend(app.partner.as_ref().map(|p| (Pane::Partner, inner(c.right), p)));
            out
        }
        Screen::Alvis if app.chart.zoom => Vec::new(),
        Screen::Alvis => {
            let panes = areas.alvis(false);
            let mut out = vec![(Pane::Arm, inner(panes.arm), view)];
            if let Some(alvis) = view.alvis() {
                let [do_be, _] = unit_pane::split(panes.do_be, do_be::TEXT_ROWS);
                let [dont_be, _] = unit_pane::split(panes.dont_be, dont_be::text_rows(panes.dont_be, alvis));
                out.extend([(Pane::DoBe, do_be, view), (Pane::DontBe, dont_be, view)]);
            }
            out
        }
    }
}

/// What terminal cell (`column`, `row`) of a `screen`-sized terminal shows:
/// the pane, the point of the plane, and in an arm pane the key whose label
/// is there, or else whose square holds the point.
pub fn spot_at(screen: Rect, app: &App, column: u16, row: u16) -> Option<Spot> {
    let (pane, canvas, view) = canvases(screen, app)
        .into_iter()
        .find(|(_, r, _)| plane::cells(*r).contains(column, row))?;
    let vp = plane::viewport(app.frames.of(pane), view, pane, canvas);
    let at = vp.point_at(column, row)?;
    let key = match pane {
        Pane::Arm | Pane::Partner => arm::key_labels(&vp, view)
            .and_then(|labels| labels.iter().find(|(cell, _)| *cell == (column, row)).map(|(_, g)| *g))
            .or_else(|| view.goals.goal_at(at)),
        Pane::DoBe | Pane::DontBe => None,
    };
    Some(Spot { pane, at, key })
}
