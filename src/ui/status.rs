//! The status line, the message line (or the load prompt) and the key footer.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

use super::theme::Theme;
use crate::app::state::App;
use crate::app::view::{Mode, ReachView, View};
use crate::app::worker::Tone;
use crate::sim::reaching::Errors;

/// The status line of a view, in a shorter form on narrow screens.
pub fn status_line(view: &View, theme: Theme, width: u16) -> Line<'static> {
    let mode = match view.mode {
        Mode::Running => "RUNNING",
        Mode::Paused => "PAUSED",
        Mode::ToGoal => "TO GOAL",
    };
    let mean = view.mean_time.map_or("-".into(), |m| format!("{m:.0}"));
    let rate = if view.rate >= 1e5 {
        format!("{:.2}M it/s", view.rate / 1e6)
    } else {
        format!("{:.0} it/s", view.rate)
    };
    let policy = view.policy.name().to_uppercase();
    let long = format!(
        " {policy} · preset {} · goal {} · {} achieved, {} capped · iteration {} · mean {mean} · speed {} · {rate}",
        view.preset,
        view.goal_label(),
        view.achieved,
        view.capped,
        view.total_iterations,
        view.speed.label(),
    );
    let text = if long.chars().count() + mode.len() + 2 <= width as usize {
        long
    } else {
        format!(
            " {policy} {} │ goal {} │ goals {}{} │ it {} │ mean {mean} │ {} {rate}",
            view.preset,
            view.goal_label(),
            view.achieved,
            if view.capped > 0 {
                format!(" +{} capped", view.capped)
            } else {
                String::new()
            },
            view.total_iterations,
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

/// The footer: the main keys, shorter on narrow screens.
pub fn footer(theme: Theme, width: u16) -> Line<'static> {
    let text = if width >= 110 {
        " space pause · → step · ← back · g to goal · +/- speed · s save · l load · r reset · p policy · ? help · q quit"
    } else {
        " ␣:pause →←:step g:goal +-:speed s:save l:load r:reset p:policy ?:help q:quit"
    };
    Line::styled(text, theme.dim())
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

/// The footer in reaching mode.
fn reach_footer(theme: Theme, width: u16) -> Line<'static> {
    let text = if width >= 110 {
        " arrows: head · shift+arrows: tail · e errors · b strobe · space pause · . step · r restart · m ALVIS · ? help · q quit"
    } else {
        " ←↑↓→:head ⇧←↑↓→:tail e:errors b:strobe ␣:pause .:step m:ALVIS ?:help"
    };
    Line::styled(text, theme.dim())
}

/// Side by side, the second run's numbers on the message line.
fn partner_line(partner: &View, theme: Theme) -> Line<'static> {
    let mean = partner.mean_time.map_or("-".into(), |m| format!("{m:.0}"));
    Line::styled(
        format!(
            " same goals, side by side · {}: goal {} · {} achieved · iteration {} · mean {mean}",
            partner.policy.name().to_uppercase(),
            partner.goal_label(),
            partner.achieved,
            partner.total_iterations
        ),
        theme.dim(),
    )
}

/// The message line when there is no message: what is running.
fn idle_line(view: &View, theme: Theme) -> Line<'static> {
    let text = match &view.reach {
        Some(reach) => format!(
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
        None => format!(
            " {:?} · {} iterations back available",
            view.variant, view.back_available
        ),
    };
    Line::styled(text, theme.dim())
}

/// Draw the three bottom lines.
pub fn render(frame: &mut Frame<'_>, area: [Rect; 3], app: &App, view: &View, theme: Theme) {
    let line = match &view.reach {
        Some(reach) => reach_line(view, reach, theme),
        None => status_line(view, theme, area[0].width),
    };
    frame.render_widget(Paragraph::new(line), area[0]);
    let message = match (&app.prompt, &app.message) {
        (Some(text), _) => Line::from(vec![
            Span::styled(
                " load snapshot (Enter: newest in the snapshot directory; Esc: cancel): ",
                theme.strong(),
            ),
            Span::raw(format!("{text}▏")),
        ]),
        (None, Some((text, Tone::Error))) => Line::styled(format!(" {text}"), theme.error()),
        (None, Some((text, Tone::Info))) => Line::raw(format!(" {text}")),
        (None, None) => match &app.partner {
            Some(partner) => partner_line(partner, theme),
            None => idle_line(view, theme),
        },
    };
    frame.render_widget(Paragraph::new(message), area[1]);
    let keys = if app.side_by_side {
        Line::styled(
            " space pause · → step · ← back · g to goal · +/- speed · s save both · r reset · ? help · q quit",
            theme.dim(),
        )
    } else if view.reach.is_some() {
        reach_footer(theme, area[2].width)
    } else {
        footer(theme, area[2].width)
    };
    frame.render_widget(Paragraph::new(keys), area[2]);
}
