//! The help overlay: the keys of the screen on show, and a page that says
//! what the panes are, in plain words first and formulas after. Tab turns
//! the page; the arrows, Page Up/Down and the mouse wheel scroll it when it
//! does not fit, and a mark at its foot says there is more.

use ratatui::Frame;
use ratatui::layout::{Constraint, Flex, Layout, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Block, Clear, Paragraph, Wrap};

use super::theme::Theme;
use crate::app::{App, Screen, View, bindings};
use crate::sim::model::agent::alvis::Variant;

/// The overlay's widest box.
const WIDTH: u16 = 76;

/// The page on show: its name and lines.
fn page(app: &App, theme: Theme) -> (&'static str, Vec<Line<'static>>) {
    let screen = app.screen();
    if app.help_page == 0 {
        ("keys", keys(screen, theme))
    } else {
        ("what am I looking at", explain(screen, app.view.as_ref(), theme))
    }
}

/// The page's rows in a screen of `area`, and the box's height.
fn rows_and_height(lines: &[Line<'_>], area: Rect) -> (u16, u16) {
    let rows = wrapped_rows(lines, WIDTH.min(area.width).saturating_sub(2));
    (rows, (rows + 2).min(area.height))
}

/// Where the box may go in a screen of `area`: all but the last row, the
/// footer, which lists the help's keys.
fn room(area: Rect) -> Rect {
    Rect {
        height: area.height.saturating_sub(1),
        ..area
    }
}

/// Keep the help's scroll within its text in a screen of `area`.
pub fn clamp(app: &mut App, area: Rect) {
    let area = room(area);
    let (_, lines) = page(app, Theme::new(false));
    let (rows, height) = rows_and_height(&lines, area);
    app.help_scroll = app.help_scroll.min(rows.saturating_sub(height.saturating_sub(2)));
}

/// Draw the overlay centred in `area` for the app's screen.
pub fn render(frame: &mut Frame<'_>, area: Rect, app: &App, theme: Theme) {
    let area = room(area);
    let (name, lines) = page(app, theme);
    let width = WIDTH.min(area.width);
    let (rows, height) = rows_and_height(&lines, area);
    let [row] = area.layout(&Layout::vertical([Constraint::Length(height)]).flex(Flex::Center));
    let [popup] = row.layout(&Layout::horizontal([Constraint::Length(width)]).flex(Flex::Center));
    frame.render_widget(Clear, popup);
    let hidden = rows.saturating_sub(height.saturating_sub(2));
    let scroll = app.help_scroll.min(hidden);
    let more = if scroll < hidden {
        format!(" ↓ more ({} lines) ", hidden - scroll)
    } else if scroll > 0 {
        " ↑ top ".to_string()
    } else {
        String::new()
    };
    let block = Block::bordered()
        // Its keys are the footer's, below it.
        .title(format!(" Help: {name} "))
        .title_bottom(Line::from(more).style(theme.strong()))
        .title_bottom(Line::from(format!(" {}/2 ", app.help_page + 1)).right_aligned());
    let text = Paragraph::new(lines)
        .block(block)
        .wrap(Wrap { trim: false })
        .scroll((scroll, 0));
    frame.render_widget(text, popup);
}

/// The rows `lines` take when wrapped at word boundaries in `width`
/// columns, as the paragraph wraps them.
pub fn wrapped_rows(lines: &[Line<'_>], width: u16) -> u16 {
    let width = usize::from(width.max(1));
    let rows: usize = lines
        .iter()
        .map(|line| {
            let text: String = line.spans.iter().map(|s| s.content.as_ref()).collect();
            wrap_count(&text, width)
        })
        .sum();
    u16::try_from(rows).unwrap_or(u16::MAX)
}

/// Rows one line takes wrapped at words in `width` columns (a word longer
/// than the width is cut).
fn wrap_count(text: &str, width: usize) -> usize {
    let mut rows = 1;
    let mut used = 0;
    for word in text.split_inclusive(' ') {
        let len = word.chars().count();
        let visible = word.trim_end().chars().count();
        if used + visible > width && used > 0 {
            rows += 1;
            used = 0;
        }
        used += len;
        while used > width {
            rows += 1;
            used -= width;
        }
    }
    rows
}

fn keys(screen: Screen, theme: Theme) -> Vec<Line<'static>> {
    let mut lines: Vec<Line<'static>> = bindings::rows(screen)
        .map(|b| Line::from(format!(" {:<12} {}", b.keys, b.help)))
        .collect();
    lines.push(Line::raw(""));
    let mouse = match screen {
        Screen::Alvis => " Mouse: a click on a key poses its goal (shift+drag selects text).",
        Screen::Reach => " Mouse: press and drag in the arm pane to move the nearer end of the arrow.",
        Screen::Compare => " Tab: what the panes show.",
    };
    lines.push(Line::styled(mouse, theme.dim()));
    lines
}

/// What the panes show, the rules of Figure 4 in a line each, and the
/// preset's reading of the figure.
fn explain(screen: Screen, view: Option<&View>, theme: Theme) -> Vec<Line<'static>> {
    let (plain, formulas): (&[&str], &[&str]) = match screen {
        Screen::Reach => (&[], &REACHING),
        Screen::Compare => (&COMPARE, &[]),
        Screen::Alvis => (&PLAIN, &PANES),
    };
    let mut lines: Vec<Line<'static>> = plain.iter().map(|l| Line::raw(*l)).collect();
    if !plain.is_empty() && !formulas.is_empty() {
        lines.push(Line::raw(""));
        lines.push(Line::styled(" The panes, and the rules in formulas", theme.strong()));
    }
    lines.extend(formulas.iter().map(|l| Line::raw(*l)));
    if let Some(alvis) = view.and_then(View::alvis) {
        lines.push(Line::raw(""));
        lines.push(Line::styled(
            format!(" This preset ({})", view.map_or("", |v| &v.preset)),
            theme.strong(),
        ));
        lines.push(Line::raw(match alvis.variant {
            Variant::DontBeOutputNoise => DEVIATION,
            Variant::Figure4Literal => LITERAL,
        }));
    }
    lines
}

/// What the ALVIS screen shows, before any formula.
const PLAIN: [&str; 5] = [
    " The arm, a trunk of five limbs from its anchor ◆, is told to touch one of twelve keys, but not where the key is: it finds out by trying, and learns from what happened.",
    " A do-be remembers, for each goal, the pose the arm had when it last touched that key, and pulls the arm back towards it: an attractor, drawn as a green ghost arm.",
    " A don't-be remembers a pose where the arm was while it failed, and pushes the arm away from it: a repeller. Each goal has m of them; the one most active at the arm wins and pushes.",
    " What you will see: at first the arm wanders, pushed from one failure to the next, while the don't-be ghosts follow it and grow stronger. When the tip touches the key, the key flashes and the arm turns green: the do-be now holds that pose. The next time that goal comes up the arm is pulled straight back, so the time per goal falls below the random baseline's line.",
    " Pause (space) and step (→): the message line says what each iteration did; - slows the run down, + speeds it up.",
];

/// What the side-by-side screen shows.
const COMPARE: [&str; 3] = [
    " Two runs posed the same goals in the same order: ALVIS on the left, the random baseline (each joint moved by a uniform draw in ±q) on the right.",
    " The chart puts both on one goal axis: goal n of one against goal n of the other (the same key), over the goals both have ended. c turns to the first goals or the whole run, L to a log scale.",
    " The random walk learns nothing, so its line stays about its baseline; ALVIS's falls below it as it remembers where each key is.",
];

const PANES: [&str; 16] = [
    " ALVIS learns where to put the arm for each goal by remembering success",
    " (do-be units) and failure (don't-be units) as arm poses: weight vectors",
    " of 12 numbers, the six joint points, drawn as ghost arms (Figures 5, 6).",
    " Arm: the trunk from its anchor ◆ to its tip, the twelve keys (the goal's",
    "   doubled, its label reversed), the tip's trail (sparser as it ages), and",
    "   the forces of the next move: solid arrows the do-be's pull s⁺(w⁺ − x),",
    "   dotted arrows the winning don't-be's push s⁻(x − w⁻), drawn × a scale.",
    " Do-be: the goal's recorded success; strength s⁺ is how hard it pulls,",
    "   radius r⁺ how far its activation d⁺ reaches (d = 1 on the arm).",
    " Don't-be: the goal's m recorded failures; the most active at the arm is",
    "   the winner [n] ► of step 2 and the only one that pushes.",
    " Why it moves: each joint's k_r·e(θ) from the pull and from the push, and",
    "   their sum clipped at ±q: the joint change Δθ of step 4 (* clipped).",
    " Rules: goal reached: the do-be records the pose, s⁺ += p⁺/(1 + s⁺), every",
    "   don't-be loses p⁺. Not yet: the winner moves η of the way to the arm,",
    "   s⁻ += p⁻/(1 + s⁻), s⁺ loses p⁻. Every radius is k_s / max(0.1, s).",
];

const REACHING: [&str; 6] = [
    " Reaching uses the trained network alone, in reverse (Figures 2 and 3):",
    " errors at its outputs, the distances of a and b from the arrow's head",
    " and tail (or of every joint from a target pose), run back through the",
    " error channel become joint changes k·e(θ). The strobe shows the arm",
    " after iterations 1, 2, 4, 8, ...; with errors on the tip alone the trunk",
    " can kink itself too short (Figure 3), with errors on every joint it reaches.",
];

const DEVIATION: &str = " Step 6.1 as the prose describes it, a named deviation from the figure: the noise ξ also reaches the winning don't-be's output weights, so the repeller never sits exactly on the arm and the search keeps moving. (As printed, figure4-literal, its push fades as it catches up and the search stalls.)";

const LITERAL: &str = " Figure 4 exactly as printed: the noise ξ reaches only the winner's input weights, so its push s⁻(x − w⁻) fades as it catches up with the arm, and with the arm against its joint limits the search stalls. (The paper preset's deviation keeps it moving.)";
