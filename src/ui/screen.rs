//! The whole screen for the app's state: the panes of the scene on show,
//! the bottom lines, and the help overlay over them, in the areas that
//! [`Areas`] names.

use ratatui::Frame;
use ratatui::text::Line;
use ratatui::widgets::Paragraph;

use super::areas::{Areas, MIN_SIZE};
use super::theme::Theme;
use super::{
    arm, do_be, dont_be, help, params, prompt, reach, side_by_side, status, time_per_goal, timeline, too_small, why,
};
use crate::app::{AlvisView, App, ChartView, Frames, SceneView, View};

/// Draw the whole screen for `app`.
pub fn render(frame: &mut Frame<'_>, app: &App) {
    let area = frame.area();
    if area.width < MIN_SIZE.0 || area.height < MIN_SIZE.1 {
        too_small::render(frame, area, MIN_SIZE);
        return;
    }
    let theme = Theme::new(app.color);
    let Some(view) = &app.view else {
        frame.render_widget(Paragraph::new(Line::from(" starting the simulation…")), area);
        return;
    };
    let areas = Areas::of(area);
    match (&view.scene, app.partner.as_ref()) {
        (SceneView::Alvis(alvis), Some(partner)) => {
            if let Some(other) = partner.alvis() {
                side_by_side::render(
                    frame,
                    areas.compare(),
                    [(view, alvis), (partner, other)],
                    (app.chart, &app.frames),
                    theme,
                );
            }
        }
        (SceneView::Alvis(alvis), None) => alvis_panes(frame, &areas, (view, alvis), (app.chart, &app.frames), theme),
        (SceneView::Reach(reach_view), _) => {
            reach::render(frame, areas.reach(), (view, reach_view), (&app.frames.arm, theme));
        }
    }
    status::render(frame, &areas, app, view, theme);
    live(frame, &areas, app, theme);
    if let Some(p) = &app.prompt {
        prompt::render(frame, areas.panes, p, theme);
    }
    if app.help {
        help::render(frame, area, app, theme);
    }
}

/// The ALVIS screen: arm, do-be map, don't-be subnetwork, time per goal.
fn alvis_panes(
    frame: &mut Frame<'_>,
    areas: &Areas,
    (view, alvis): (&View, &AlvisView),
    (chart, frames): (ChartView, &Frames),
    theme: Theme,
) {
    let panes = areas.alvis(chart.zoom);
    if !chart.zoom {
        arm::render(frame, panes.arm, (view, alvis), (&frames.arm, theme), None);
        do_be::render(frame, panes.do_be, (view, alvis), (&frames.do_be, theme));
        dont_be::render(frame, panes.dont_be, (view, alvis), (&frames.dont_be, theme));
        why::render(frame, panes.why, alvis, theme);
    }
    time_per_goal::render(frame, panes.chart, (&view.goals, &[alvis]), chart, theme);
}

/// What the timeline and the live parameters put over the ALVIS screen:
/// the bar while revisiting, the go-to prompt, the panel.
fn live(frame: &mut Frame<'_>, areas: &Areas, app: &App, theme: Theme) {
    let Some(alvis) = app
        .view
        .as_ref()
        .and_then(View::alvis)
        .filter(|_| app.partner.is_none())
    else {
        return;
    };
    if alvis.timeline.revisiting() {
        timeline::render(frame, areas.timeline(app.chart.zoom), &alvis.timeline, theme);
    }
    if let Some(text) = &app.goto {
        timeline::prompt(frame, areas.message, text, theme);
    }
    if let Some(panel) = &app.panel {
        let area = areas.panel(alvis.params.len() as u16 + params::EXTRA_ROWS);
        params::render(frame, area, app, panel, &alvis.params, theme);
    }
}
