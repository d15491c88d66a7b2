//! The help overlay: the keys of the screen on show, and a page that says
//! what the panes are. Tab turns the page; the arrows scroll it when it does
//! not fit.

use ratatui::Frame;
use ratatui::layout::{Constraint, Flex, Layout, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Block, Clear, Paragraph, Wrap};

use super::theme::Theme;
use crate::app::{App, Screen, View, bindings};
use crate::sim::model::agent::alvis::Variant;

/// Draw the overlay centred in `area` for the app's screen.
pub fn render(frame: &mut Frame<'_>, area: Rect, app: &App, theme: Theme) {
    let screen = app.screen();
    let (name, lines) = if app.help_page == 0 {
        ("keys", keys(screen, theme))
    } else {
        ("what am I looking at", explain(screen, app.view.as_ref(), theme))
    };
    let width = 76.min(area.width);
    let height = (lines.len() as u16 + 2).min(area.height);
    let [row] = area.layout(&Layout::vertical([Constraint::Length(height)]).flex(Flex::Center));
    let [popup] = row.layout(&Layout::horizontal([Constraint::Length(width)]).flex(Flex::Center));
    frame.render_widget(Clear, popup);
    let scroll = app.help_scroll.min((lines.len() as u16 + 2).saturating_sub(height));
    let block = Block::bordered()
        .title(format!(" Help: {name} · Tab: other page · ↑↓ scroll · Esc close "))
        .title_bottom(Line::from(format!(" {}/2 ", app.help_page + 1)).right_aligned());
    let text = Paragraph::new(lines)
        .block(block)
        .wrap(Wrap { trim: false })
        .scroll((scroll, 0));
    frame.render_widget(text, popup);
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
    let text: &[&str] = if screen == Screen::Reach { &REACHING } else { &PANES };
    let mut lines: Vec<Line<'static>> = text.iter().map(|l| Line::raw(*l)).collect();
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
