//! The live parameter panel: each live parameter with its value now and the
//! preset's, changed ones marked, the picked one highlighted; the value
//! being typed, the keys, and a refusal in `--set`'s words.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::Modifier;
use ratatui::text::Line;
use ratatui::widgets::{Block, Clear, Paragraph, Wrap};

use super::notice;
use super::theme::Theme;
use crate::app::bindings::{Overlay, own_keys};
use crate::app::{App, Notice, Panel, ParamView};

/// Rows the panel needs besides its parameters: the border, the heading,
/// a gap, the keys and the message.
pub const EXTRA_ROWS: u16 = 7;

/// Draw the panel into `area`.
pub fn render(frame: &mut Frame<'_>, area: Rect, app: &App, panel: &Panel, params: &[ParamView], theme: Theme) {
    let mut lines: Vec<Line<'_>> = vec![Line::styled(
        format!("   {:<31} {:<20} {}", "parameter", "now", "preset"),
        theme.dim(),
    )];
    lines.extend(params.iter().enumerate().map(|(i, p)| {
        row(
            p,
            i == panel.selected,
            panel.typing.as_deref().filter(|_| i == panel.selected),
            theme,
        )
    }));
    lines.push(Line::raw(""));
    lines.push(Line::styled(format!(" {}", own_keys(Overlay::Panel)), theme.dim()));
    if let Some(Notice::Refused(reason)) = app.messages.last().map(|m| &m.notice) {
        lines.push(Line::styled(
            format!(" {}", notice::text(&Notice::Refused(reason.clone()))),
            theme.error(),
        ));
    }
    frame.render_widget(Clear, area);
    let block = Block::bordered().title(" Live parameters · * changed · from the next iteration ");
    frame.render_widget(Paragraph::new(lines).block(block).wrap(Wrap { trim: false }), area);
}

fn row<'a>(p: &ParamView, picked: bool, typing: Option<&str>, theme: Theme) -> Line<'a> {
    let value = typing.map_or_else(|| p.value.text(), |t| format!("{t}▏"));
    let mark = if p.changed() { '*' } else { ' ' };
    let text = format!(
        "{}{mark} {:<31} {:<20} {}",
        if picked { '▸' } else { ' ' },
        p.name,
        value,
        p.preset.text()
    );
    if picked {
        Line::styled(text, theme.strong().add_modifier(Modifier::REVERSED))
    } else if p.changed() {
        Line::styled(text, theme.strong())
    } else {
        Line::raw(text)
    }
}
