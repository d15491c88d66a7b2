//! The status line, the message line (or the load prompt) and the key footer.

use ratatui::Frame;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

use super::areas::Areas;
use super::notice;
use super::theme::Theme;
use crate::app::{AlvisView, App, Mode, ReachView, SceneView, Tone, View, bindings};
use crate::sim::model::reaching::Errors;

/// The status line of the ALVIS run, in a shorter form on narrow screens.
fn status_line(view: &View, alvis: &AlvisView, theme: Theme, width: u16) -> Line<'static> {
    let mode = match view.mode {
        Mode::Running => "RUNNING",
        Mode::Paused => "PAUSED",
        Mode::ToGoal => "TO GOAL",
    };
    let mean = alvis.mean_time.map_or("-".into(), |m| format!("{m:.0}"));
    let rate = if view.rate >= 1e5 {
        format!("{:.2}M it/s", view.rate / 1e6)
    } else {
        format!("{:.0} it/s", view.rate)
    };
    let policy = alvis.policy.name().to_uppercase();
    let long = format!(
        " {policy} · preset {} · goal {} · {} achieved, {} capped · iteration {} · mean {mean} · speed {} · {rate}",
        view.preset,
        view.label(alvis.goal),
        alvis.achieved,
        alvis.capped,
        alvis.total_iterations,
        view.speed.label(),
    );
    let text = if long.chars().count() + mode.len() + 2 <= width as usize {
        long
    } else {
        format!(
            " {policy} {} │ goal {} │ goals {}{} │ it {} │ mean {mean} │ {} {rate}",
            view.preset,
            view.label(alvis.goal),
            alvis.achieved,
            if alvis.capped > 0 {
                format!(" +{} capped", alvis.capped)
            } else {
                String::new()
            },
            alvis.total_iterations,
            view.speed.label(),
        )
    };
    Line::from(vec![
        Span::styled(
            format!(" {mode} "),
            theme.strong().add_modifier(ratatui::style::Modifier::REVERSED),
        ),
        Span::raw(text),
    ])
}

/// The status line in reaching mode.
fn reach_line(view: &View, reach: &ReachView, theme: Theme) -> Line<'static> {
    let mode = match view.mode {
        Mode::Running => "REACHING",
        Mode::Paused => "PAUSED",
        Mode::ToGoal => "TO TARGET",
    };
    let state = reach.state();
    Line::from(vec![
        Span::styled(
            format!(" {mode} "),
            theme.strong().add_modifier(ratatui::style::Modifier::REVERSED),
        ),
        Span::raw(format!(
            " {} · iteration {} · error {:.4} · {state} · {}",
            view.preset,
            reach.iterations,
            reach.worst_error,
            view.speed.label()
        )),
    ])
}

/// Side by side, the second run's numbers on the message line.
fn partner_line(partner: &View, alvis: &AlvisView, theme: Theme) -> Line<'static> {
    let mean = alvis.mean_time.map_or("-".into(), |m| format!("{m:.0}"));
    Line::styled(
        format!(
            " same goals, side by side · {}: goal {} · {} achieved · iteration {} · mean {mean}",
            alvis.policy.name().to_uppercase(),
            partner.label(alvis.goal),
            alvis.achieved,
            alvis.total_iterations
        ),
        theme.dim(),
    )
}

/// The message line when there is no message: what is running.
fn idle_line(view: &View, theme: Theme) -> Line<'static> {
    let text = match &view.scene {
        SceneView::Reach(reach) => format!(
            " Figures 2 and 3 · errors on {} · strobe {} · k {}",
            if reach.errors == Errors::Arrow {
                "the arrow"
            } else {
                "every joint"
            },
            if reach.strobe.is_empty() {
                "off (or not yet)"
            } else {
                "on"
            },
            reach.k
        ),
        SceneView::Alvis(alvis) => format!(
            " {:?} · {} iterations back available",
            alvis.variant, alvis.back_available
        ),
    };
    Line::styled(text, theme.dim())
}

/// Each run's notice, in its tone; the second run's named as such.
fn message_line(app: &App, theme: Theme) -> Line<'static> {
    let mut spans = Vec::new();
    for message in &app.messages {
        let mut text = notice::text(&message.notice);
        if message.from_partner {
            let who = app
                .partner
                .as_ref()
                .and_then(View::alvis)
                .map_or("second run", |p| p.policy.name());
            text = format!("{who}: {text}");
        }
        let style = match message.notice.tone() {
            Tone::Error => theme.error(),
            Tone::Info => Style::new(),
        };
        spans.push(Span::raw(if spans.is_empty() { " " } else { " · " }));
        spans.push(Span::styled(text, style));
    }
    Line::from(spans)
}

/// Draw the three bottom lines.
pub fn render(frame: &mut Frame<'_>, areas: &Areas, app: &App, view: &View, theme: Theme) {
    let line = match &view.scene {
        SceneView::Reach(reach) => reach_line(view, reach, theme),
        SceneView::Alvis(alvis) => status_line(view, alvis, theme, areas.status.width),
    };
    frame.render_widget(Paragraph::new(line), areas.status);
    let message = match (&app.prompt, app.messages.is_empty()) {
        (Some(prompt), _) => Line::from(vec![
            Span::styled(
                " load snapshot (type a path, or Enter for the picked file; Esc: cancel): ",
                theme.strong(),
            ),
            Span::raw(format!("{}▏", prompt.text)),
        ]),
        (None, false) => message_line(app, theme),
        (None, true) => match app.partner.as_ref().and_then(|p| Some((p, p.alvis()?))) {
            Some((partner, alvis)) => partner_line(partner, alvis, theme),
            None => idle_line(view, theme),
        },
    };
    frame.render_widget(Paragraph::new(message), areas.message);
    let keys = bindings::footer(app.screen(), areas.footer.width);
    frame.render_widget(Paragraph::new(Line::styled(keys, theme.dim())), areas.footer);
}
