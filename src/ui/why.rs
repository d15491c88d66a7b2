//! Why the arm moves, joint by joint: the part of k_r·e(θ) that comes from
//! the do-be's pull and the part from the winning don't-be's push (they add
//! up: the network is linear in the error), and step 4's Δθ, clipped at ±q.
//! A bar shows Δθ against the clip when there is room.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph};

use super::theme::Theme;
use crate::app::AlvisView;
use crate::sim::model::agent::forces::Forces;
use crate::sim::model::body::robot::JOINTS;

/// Width of a number column.
const NUMBER: usize = 7;

/// Draw the panel.
pub fn render(frame: &mut Frame<'_>, area: Rect, alvis: &AlvisView, theme: Theme) {
    let Some(forces) = &alvis.forces else {
        let text = vec![
            Line::raw(" The random baseline moves each joint"),
            Line::raw(" by a uniform step in ±q: no unit acts."),
        ];
        let block = Block::bordered().title(" Why it moves ");
        frame.render_widget(Paragraph::new(text).style(theme.dim()).block(block), area);
        return;
    };
    let inner_width = area.width.saturating_sub(2) as usize;
    let bar = inner_width.saturating_sub(2 + 4 * NUMBER + 1).min(21);
    let mut lines = vec![header(bar, theme)];
    lines.extend((0..JOINTS).map(|j| row(forces, j, bar, theme)));
    let title = if inner_width >= 46 {
        format!(" Why it moves · k_r·e(θ) per joint, clip ±{} ", forces.q)
    } else {
        format!(" Why it moves · clip ±{} ", forces.q)
    };
    let block = Block::bordered().title(title);
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let table = lines.len() as u16;
    frame.render_widget(
        Paragraph::new(lines),
        Rect {
            height: table.min(inner.height),
            ..inner
        },
    );
    // Room under the joints: the last iteration told, one part a line.
    if let Some(story) = alvis.last.as_ref().filter(|_| inner.height > table + 1) {
        let what = super::narration::parts(story);
        let told: Vec<Line<'static>> = what
            .into_iter()
            .map(|p| Line::styled(format!("· {p}"), theme.dim()))
            .collect();
        let rest = Rect {
            y: inner.y + table + 1,
            height: inner.height - table - 1,
            ..inner
        };
        frame.render_widget(Paragraph::new(told).wrap(ratatui::widgets::Wrap { trim: false }), rest);
    }
}

fn header(bar: usize, theme: Theme) -> Line<'static> {
    let mut spans = vec![
        Span::raw("θ "),
        Span::styled(format!("{:>NUMBER$}", "pull"), Style::new().fg(theme.do_be())),
        Span::styled(format!("{:>NUMBER$}", "push"), Style::new().fg(theme.winner())),
        Span::raw(format!("{:>NUMBER$}{:>NUMBER$}", "=sum", "Δθ")),
    ];
    if bar >= 5 {
        spans.push(Span::styled(format!(" {:^bar$}", "−q ┼ +q"), theme.dim()));
    }
    Line::from(spans)
}

fn row(forces: &Forces, j: usize, bar: usize, theme: Theme) -> Line<'static> {
    let clip = if forces.clipped(j) { "*" } else { " " };
    let mut spans = vec![
        Span::raw(format!("{} ", j + 1)),
        Span::styled(number(forces.joint_pull[j]), Style::new().fg(theme.do_be())),
        Span::styled(number(forces.joint_push[j]), Style::new().fg(theme.winner())),
        Span::raw(number(forces.joint[j])),
        Span::styled(format!("{}{clip}", number(forces.delta[j])), theme.strong()),
    ];
    if bar >= 5 {
        spans.push(Span::raw(format!(" {}", gauge(forces.delta[j] / forces.q, bar))));
    }
    Line::from(spans)
}

/// A signed number in [`NUMBER`] characters.
fn number(v: f64) -> String {
    let text = match v.abs() {
        a if !a.is_finite() => format!("{v}"),
        a if a < 10.0 => format!("{v:+.3}"),
        a if a < 100.0 => format!("{v:+.2}"),
        a if a < 1000.0 => format!("{v:+.1}"),
        _ => format!("{v:+.0e}"),
    };
    format!("{text:>NUMBER$}")
}

/// `fraction` of the clip (−1 to 1) as a bar of `width` cells from the
/// centre.
fn gauge(fraction: f64, width: usize) -> String {
    let half = width / 2;
    let cells = ((fraction.clamp(-1.0, 1.0).abs() * half as f64).round() as usize).min(half);
    let (left, right) = if fraction < 0.0 { (cells, 0) } else { (0, cells) };
    format!(
        "{}{}┼{}{}",
        " ".repeat(half - left),
        "█".repeat(left),
        "█".repeat(right),
        " ".repeat(half - right)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_keep_their_width_and_gauges_their_side() {
        for v in [0.0123, -3.2, 42.0, -512.25, 1.5e6] {
            assert_eq!(number(v).chars().count(), NUMBER, "{v}");
        }
        assert_eq!(gauge(-1.0, 10), "█████┼     ");
        assert_eq!(gauge(0.4, 10), "     ┼██   ");
        assert_eq!(gauge(0.0, 4), "  ┼  ");
    }
}
