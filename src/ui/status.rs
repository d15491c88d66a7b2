//! The status line, the message line (or the load prompt) and the key footer.

use ratatui::Frame;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

use super::areas::Areas;
use super::narration::{self, grouped};
use super::notice;
use super::theme::Theme;
use crate::app::bindings;
use crate::app::{AlvisView, App, Mode, ReachView, SceneView, Speed, Tone, View};
use crate::sim::model::reaching::Errors;

/// From this width on the status line takes its long form; below it the
/// short one, whatever the numbers, so that it never switches form as they
/// grow.
const LONG_STATUS: u16 = 150;

/// The preset's name, starred with what differs from it (by `--set` or
/// since the run began), and whether goals are inputs: "paper*, k_r = 4".
fn preset_name(view: &View, alvis: &AlvisView) -> String {
    let changed: Vec<String> = alvis
        .params
        .iter()
        .filter(|p| p.changed_from_named())
        .map(|p| format!("{} = {}", p.name.rsplit('.').next().unwrap_or(p.name), p.value.text()))
        .collect();
    let mut name = view.preset.clone();
    if !changed.is_empty() {
        name = format!("{name}*, {}", changed.join(", "));
    }
    if alvis.goal_network {
        name.push_str(", goals as inputs");
    }
    name
}

/// The speed asked for and the speed measured, told apart, in the form
/// for `width`.
fn speeds(view: &View, width: u16) -> String {
    let target = view.speed.label();
    let rate = if view.rate >= 1e5 {
        format!("{:.2}M", view.rate / 1e6)
    } else {
        format!("{:.0}", view.rate)
    };
    match (view.mode, width) {
        (Mode::Paused, LONG_STATUS..) => format!("speed {target} when running"),
        (Mode::Paused, MEDIUM_STATUS..) => format!("speed {target}"),
        // Narrow: the target alone; the measured speed needs the room.
        (_, ..MEDIUM_STATUS) => target,
        (_, LONG_STATUS..) => format!("speed {target}, measured {rate} it/s"),
        _ => format!("{target} (at {rate}/s)"),
    }
}

/// From this width on the status line takes its medium form, below it
/// the narrow one.
const MEDIUM_STATUS: u16 = 110;

/// The status line of the ALVIS run: one form per width.
fn status_line(view: &View, alvis: &AlvisView, theme: Theme, width: u16) -> Line<'static> {
    let mode = match view.mode {
        Mode::Running => "RUNNING",
        Mode::Paused => "PAUSED",
        Mode::ToGoal => "TO GOAL",
    };
    let mean = alvis.mean_time.map_or("-".into(), |m| format!("{m:.0}"));
    let policy = alvis.policy.name().to_uppercase();
    let (preset, goal, iteration) = (
        preset_name(view, alvis),
        view.label(alvis.goal),
        grouped(alvis.total_iterations),
    );
    let (done, capped, speed) = (alvis.achieved, alvis.capped, speeds(view, width));
    let text = match width {
        LONG_STATUS.. => format!(
            " {policy} · preset {preset} · goal {goal} · {done} achieved, {capped} given up · iteration {iteration} · mean {mean} · {speed}"
        ),
        MEDIUM_STATUS.. => format!(
            " {policy} {preset} │ goal {goal} │ {done} done, {capped} given up │ it {iteration} │ mean {mean} │ {speed}"
        ),
        _ => format!(
            " {policy} {preset} │ goal {goal} │ {done} done, {capped} capped │ it {iteration} │ mean {mean} │ {speed}"
        ),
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

/// The message line when there is no message: while paused, or stepping
/// slowly, what the last iteration did; when the literal reading stalls,
/// that it has; while running, how to slow down and watch.
fn idle_line(view: &View, theme: Theme, width: u16) -> Line<'static> {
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
        SceneView::Alvis(alvis) => return alvis_idle(view, alvis, theme, width),
    };
    Line::styled(text, theme.dim())
}

/// Speeds at which a person can follow single moves, so the message line
/// narrates them.
const NARRATED: u32 = 10;

fn alvis_idle(view: &View, alvis: &AlvisView, theme: Theme, width: u16) -> Line<'static> {
    let slow = view.mode == Mode::Paused || matches!(view.speed, Speed::PerSecond(n) if n <= NARRATED);
    if let Some(story) = alvis.last.as_ref().filter(|s| slow || s.stalled()) {
        let style = if story.stalled() { theme.error() } else { Style::new() };
        return Line::styled(narration::line(story, width as usize), style);
    }
    let success = alvis
        .ending
        .as_ref()
        .filter(|e| alvis.success && e.at == alvis.total_iterations);
    if let Some(ending) = success {
        return Line::raw(format!(" {}", narration::ended(ending)));
    }
    let text = match view.mode {
        Mode::Paused => " paused: → steps one iteration and says what it did · space runs".to_string(),
        _ => format!(
            " {} so that learning shows within a minute · - slows down to watch single moves, space pauses, → steps",
            view.speed.label()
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

/// While paused on an iteration whose story is told, the story says more
/// than the notices of goals that ended before it (it tells its own goal's
/// end itself).
fn told_instead(app: &App, view: &View) -> bool {
    let told = view.mode == Mode::Paused && view.alvis().is_some_and(|a| a.last.is_some());
    told && app
        .messages
        .iter()
        .all(|m| matches!(m.notice, crate::app::Notice::Ended(_)))
}

/// Draw the three bottom lines.
pub fn render(frame: &mut Frame<'_>, areas: &Areas, app: &App, view: &View, theme: Theme) {
    let line = match &view.scene {
        SceneView::Reach(reach) => reach_line(view, reach, theme),
        SceneView::Alvis(alvis) => status_line(view, alvis, theme, areas.status.width),
    };
    frame.render_widget(Paragraph::new(line), areas.status);
    let message = match (&app.prompt, app.messages.is_empty() || told_instead(app, view)) {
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
            None => idle_line(view, theme, areas.message.width),
        },
    };
    frame.render_widget(Paragraph::new(message), areas.message);
    let keys = bindings::footer_in(app.screen(), app.overlay(), areas.footer.width);
    frame.render_widget(Paragraph::new(Line::styled(keys, theme.dim())), areas.footer);
}
