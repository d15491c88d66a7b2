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
    // Room under the joints: the last iteration told, in whole parts.
    if let Some(story) = alvis.last.as_ref().filter(|_| inner.height > table + 1) {
        let rest = Rect {
            y: inner.y + table + 1,
            height: inner.height - table - 1,
            ..inner
        };
        let told = told(
            &super::narration::parts(story),
            rest.width as usize,
            rest.height as usize,
        );
        let lines: Vec<Line<'static>> = told.into_iter().map(|l| Line::styled(l, theme.dim())).collect();
        frame.render_widget(Paragraph::new(lines), rest);
    }
}

/// The story's parts, one a paragraph of lines `width` wide, as many whole
/// ones as `height` rows hold: a part is never cut mid-sentence, and `…`
/// ends the last line when parts are left out (the message line, or a
/// taller pane, has them).
fn told(parts: &[String], width: usize, height: usize) -> Vec<String> {
    let mut lines = Vec::new();
    for (i, part) in parts.iter().enumerate() {
        let wrapped = wrap(&format!("· {part}"), width);
        if lines.len() + wrapped.len() > height {
            if lines.is_empty() {
                lines = wrapped;
                lines.truncate(height);
            }
            mark_more(&mut lines, width);
            break;
        }
        lines.extend(wrapped);
        if i + 1 < parts.len() && lines.len() == height {
            mark_more(&mut lines, width);
            break;
        }
    }
    lines
}

/// End the last line with `…`, in place of its last word if there is no
/// room after it.
fn mark_more(lines: &mut [String], width: usize) {
    let Some(last) = lines.last_mut() else {
        return;
    };
    while !last.is_empty() && Span::raw(last.as_str()).width() + 2 > width {
        match last.rfind(' ') {
            Some(space) => last.truncate(space),
            None => last.clear(),
        }
    }
    last.push_str(" …");
}

/// `text` broken at spaces into lines at most `width` cells wide (a word
/// wider than that on a line of its own, cut by the pane).
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines = vec![String::new()];
    for word in text.split(' ') {
        let line = lines.last_mut().expect("one line at least");
        let needed = Span::raw(line.as_str()).width() + 1 + Span::raw(word).width();
        if line.is_empty() {
            line.push_str(word);
        } else if needed <= width {
            line.push(' ');
            line.push_str(word);
        } else {
            lines.push(word.to_string());
        }
    }
    lines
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

    fn parts() -> Vec<String> {
        vec![
            "don't-be [2] won step 2 (d 0.941, next 3 at 0.706) and pushes".to_string(),
            "the tip moved 0.019 (largest Δθ 0.05, 5 joints at their limits)".to_string(),
            "no pull: s⁺ is 0".to_string(),
        ]
    }

    #[test]
    fn a_story_is_told_in_whole_parts_and_marked_when_some_are_left_out() {
        assert_eq!(
            told(&parts(), 50, 3),
            vec!["· don't-be [2] won step 2 (d 0.941, next 3 at", "0.706) and pushes …"],
            "the second part takes two rows and only one is left"
        );
        let all = told(&parts(), 50, 6);
        assert_eq!(all.len(), 5);
        assert!(
            all.iter()
                .all(|l| Span::raw(l.as_str()).width() <= 50 && !l.ends_with('…')),
            "{all:?}"
        );
        assert_eq!(all[4], "· no pull: s⁺ is 0");
    }

    #[test]
    fn a_part_taller_than_the_room_is_cut_at_a_word_and_marked() {
        let one = told(&parts(), 20, 2);
        assert_eq!(one, vec!["· don't-be [2] won", "step 2 (d 0.941, …"]);
        assert!(one.iter().all(|l| Span::raw(l.as_str()).width() <= 20));
    }
}
