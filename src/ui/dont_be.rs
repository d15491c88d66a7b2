//! The don't-be subnetwork (the middle display of Figures 5 and 6): the m
//! don't-be units of the current goal as ghost arms, each numbered at its
//! tip and drawn in the colour of its row in the table below, the winner of
//! step 2's competition bracketed, bold and with its joints marked, so that
//! a ghost can be pointed at and its strength, radius and activation read.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

use super::labels::{self, Taken};
use super::theme::Theme;
use super::title::fitting;
use super::{plane, shapes, unit_pane};
use crate::app::{AlvisView, Framing, Pane, View, Viewport};
use crate::sim::model::body::robot::Robot;

/// The table's rows in `area`: a header and one per unit, keeping at least
/// as many canvas rows as text rows (every ghost's row in view at 80x24).
pub fn text_rows(area: Rect, alvis: &AlvisView) -> u16 {
    (alvis.dont_bes.len() as u16 + 1).min(area.height.saturating_sub(2) / 2)
}

/// Draw the don't-be pane through `framing`.
pub fn render(
    frame: &mut Frame<'_>,
    area: Rect,
    (view, alvis): (&View, &AlvisView),
    (framing, theme): (&Framing, Theme),
) {
    let rows = text_rows(area, alvis);
    let acting = alvis.forces.is_some();
    let winner = alvis.winner + 1;
    let title = if acting {
        fitting(
            area.width,
            [
                format!(" Don't-be · winner [{winner}] "),
                format!(" Don't-be [{winner}] "),
            ],
        )
    } else {
        fitting(
            area.width,
            [" Don't-be · not acting (random) ".into(), " Don't-be · random ".into()],
        )
    };
    let note = if acting { " [n] winner, pushes " } else { "" };
    let pane = (view, alvis.goal, Pane::DontBe);
    let (vp, list_area) = unit_pane::render(frame, area, ((title, note), rows), pane, (framing, theme), |ctx, vp| {
        for (i, unit) in alvis.dont_bes.iter().enumerate().filter(|(i, _)| *i != alvis.winner) {
            let color = theme.unit(i);
            shapes::arm(ctx, &unit.ghost, (color, color));
        }
        ctx.layer();
        if let Some(w) = alvis.dont_bes.get(alvis.winner) {
            shapes::arm(ctx, &w.ghost, (theme.winner(), theme.winner()));
            shapes::joints(ctx, &w.ghost, vp.dot(), theme.winner());
        }
    });
    numbers(frame.buffer_mut(), &vp, (view, alvis), theme);
    frame.render_widget(Paragraph::new(list(alvis, rows, area.width >= 32, theme)), list_area);
}

/// Each ghost's number beside its tip, the winner's first so that it keeps
/// its place, none on another or on the anchor.
fn numbers(buf: &mut ratatui::buffer::Buffer, vp: &Viewport, (view, alvis): (&View, &AlvisView), theme: Theme) {
    let mut taken = Taken::with(vp.cell_of(view.trunk.anchor));
    let order = std::iter::once(alvis.winner).chain((0..alvis.dont_bes.len()).filter(|&i| i != alvis.winner));
    for i in order {
        let Some(unit) = alvis.dont_bes.get(i) else {
            continue;
        };
        let Some(tip) = vp.cell_of(Robot::tip(&unit.ghost)) else {
            continue;
        };
        let (text, style) = tag(i, alvis, theme);
        let width = text.chars().count() as u16;
        if let Some(cell) = taken.take(labels::around(tip).filter(|&(c, r)| vp.cells.contains(c, r)), width) {
            plane::write(buf, vp, cell, &text, style);
        }
    }
}

/// A unit's number and style, on its ghost and in its row alike.
fn tag(i: usize, alvis: &AlvisView, theme: Theme) -> (String, Style) {
    if i == alvis.winner && alvis.forces.is_some() {
        let style = Style::new().fg(theme.winner()).add_modifier(Modifier::BOLD);
        (format!("[{}]", i + 1), style)
    } else {
        (format!("{}", i + 1), Style::new().fg(theme.unit(i)))
    }
}

/// A header and one row per unit: strength, radius, activation, each row's
/// number in its ghost's style; in words where the pane is wide enough.
fn list(alvis: &AlvisView, rows: u16, wide: bool, theme: Theme) -> Vec<Line<'static>> {
    let header = if wide {
        "  #  strength radius activation"
    } else {
        "  #  str. rad. act."
    };
    let mut lines = vec![Line::styled(header, theme.dim())];
    lines.extend(
        alvis
            .dont_bes
            .iter()
            .enumerate()
            .take(rows.saturating_sub(1) as usize)
            .map(|(i, u)| {
                let (number, style) = tag(i, alvis, theme);
                let text = if wide {
                    format!("  {:.3}   {:.2}   {:.3}", u.strength, u.radius, u.activation)
                } else {
                    format!(" {:4.2} {:4.2} {:4.2}", u.strength, u.radius, u.activation)
                };
                let body = if i == alvis.winner { theme.strong() } else { theme.dim() };
                Line::from(vec![
                    Span::styled(format!("{number:>4}"), style),
                    Span::styled(text, body),
                ])
            }),
    );
    lines
}
