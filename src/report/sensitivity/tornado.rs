//! The sensitivity study as a tornado chart (SVG): per base preset, a bar
//! per parameter from its lowest to its highest steady ratio on a log axis,
//! largest swing on top, and a line at the base's own ratio.

use std::fmt::Write;

use super::Swing;
use crate::report::svg::{COLOURS, escape, log_ticks, open};

/// One panel: the swings around one base.
pub struct Panel<'a> {
    /// The base preset's name.
    pub name: &'a str,
    /// The base's own ratio.
    pub base: f64,
    /// Largest first.
    pub swings: &'a [Swing],
}

const W: f64 = 760.0;
const LEFT: f64 = 190.0;
const RIGHT: f64 = 30.0;
const ROW: f64 = 26.0;
const PANEL_TOP: f64 = 56.0;
const PANEL_GAP: f64 = 70.0;

/// The chart: every panel shares one log axis of the ratio.
pub fn tornado(title: &str, panels: &[Panel<'_>]) -> String {
    let values = || {
        panels
            .iter()
            .flat_map(|p| p.swings.iter().flat_map(|s| [s.low.1, s.high.1]).chain([p.base]))
            .filter(|v| v.is_finite() && *v > 0.0)
    };
    // Room on the left for the lowest bar's label.
    let lo = values().fold(f64::INFINITY, f64::min).min(1.0) / 2.0;
    let hi = values().fold(0.0, f64::max).max(1.0) * 1.3;
    let px = |v: f64| LEFT + (v.max(lo).log10() - lo.log10()) / (hi.log10() - lo.log10()) * (W - LEFT - RIGHT);
    let heights: Vec<f64> = panels.iter().map(|p| ROW * p.swings.len() as f64 + PANEL_GAP).collect();
    let h = PANEL_TOP + heights.iter().sum::<f64>();
    let mut s = open((W, h), &escape(title), 24.0);
    let mut top = PANEL_TOP;
    for (i, (panel, height)) in panels.iter().zip(&heights).enumerate() {
        draw_panel(&mut s, panel, top, COLOURS[i % 2], &px);
        axis(&mut s, top + ROW * panel.swings.len() as f64 + 6.0, (lo, hi), &px);
        top += height;
    }
    s.push_str("</svg>\n");
    s
}

/// One base's bars, its name above them and its ratio as a dashed line.
fn draw_panel(s: &mut String, panel: &Panel<'_>, top: f64, colour: &str, px: &dyn Fn(f64) -> f64) {
    let bottom = top + ROW * panel.swings.len() as f64;
    let _ = writeln!(
        s,
        r#"<text x="{LEFT}" y="{:.1}" font-weight="bold">around {} (ratio {:.3})</text>"#,
        top - 8.0,
        escape(panel.name),
        panel.base
    );
    for (row, swing) in panel.swings.iter().enumerate() {
        let y = top + ROW * row as f64;
        let (x0, x1) = (px(swing.low.1), px(swing.high.1));
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="end">{}</text>"#,
            LEFT - 8.0,
            y + ROW / 2.0 + 4.0,
            escape(&swing.name)
        );
        let _ = writeln!(
            s,
            r#"<rect x="{x0:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="{colour}" fill-opacity="0.75"/>"#,
            y + 4.0,
            (x1 - x0).max(1.0),
            ROW - 8.0
        );
        for (x, label, anchor, dx) in [(x0, &swing.low.0, "end", -4.0), (x1, &swing.high.0, "start", 4.0)] {
            let _ = writeln!(
                s,
                r#"<text x="{:.1}" y="{:.1}" text-anchor="{anchor}" font-size="10">{}</text>"#,
                x + dx,
                y + ROW / 2.0 + 4.0,
                escape(label)
            );
        }
    }
    let one = px(1.0);
    let _ = writeln!(
        s,
        r##"<line x1="{one:.1}" y1="{top:.1}" x2="{one:.1}" y2="{bottom:.1}" stroke="#999999"/>"##
    );
    let xb = px(panel.base);
    let _ = writeln!(
        s,
        r#"<line x1="{xb:.1}" y1="{top:.1}" x2="{xb:.1}" y2="{bottom:.1}" stroke="black" stroke-dasharray="4 3"/>"#
    );
}

/// The log axis of the ratio under a panel, with the random baseline's 1.
fn axis(s: &mut String, y: f64, (lo, hi): (f64, f64), px: &dyn Fn(f64) -> f64) {
    let _ = writeln!(
        s,
        r#"<line x1="{LEFT}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="black"/>"#,
        W - RIGHT
    );
    for t in log_ticks(lo, hi) {
        let x = px(t);
        let _ = writeln!(
            s,
            r#"<line x1="{x:.1}" y1="{y:.1}" x2="{x:.1}" y2="{:.1}" stroke="black"/>"#,
            y + 4.0
        );
        let _ = writeln!(
            s,
            r#"<text x="{x:.1}" y="{:.1}" text-anchor="middle">{t}</text>"#,
            y + 17.0
        );
    }
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">steady time per goal / random baseline (log; 1 = random)</text>"#,
        (LEFT + W - RIGHT) / 2.0,
        y + 34.0
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    fn swing(name: &str, low: f64, high: f64) -> Swing {
        Swing {
            name: name.into(),
            low: ("x0.25".into(), low),
            high: ("x4".into(), high),
        }
    }

    #[test]
    fn a_bar_per_parameter_and_a_line_per_base() {
        let paper = [swing("alvis.k_r", 0.1, 4.0), swing("alvis.m", 0.5, 0.7)];
        let fast = [swing("alvis.k_r", 0.02, 0.03)];
        let svg = tornado(
            "t <&>",
            &[
                Panel {
                    name: "paper",
                    base: 0.6,
                    swings: &paper,
                },
                Panel {
                    name: "fast",
                    base: 0.021,
                    swings: &fast,
                },
            ],
        );
        assert_eq!(svg.matches("<rect x=").count(), 3);
        assert_eq!(svg.matches("stroke-dasharray").count(), 2);
        assert!(svg.contains("t &lt;&amp;&gt;") && svg.contains("around fast (ratio 0.021)"));
        assert!(svg.starts_with("<svg") && svg.ends_with("</svg>\n"));
    }

    #[test]
    fn bars_span_their_ratios_on_a_log_axis() {
        let swings = [swing("a", 0.1, 1.0), swing("b", 1.0, 10.0)];
        let svg = tornado(
            "t",
            &[Panel {
                name: "p",
                base: 1.0,
                swings: &swings,
            }],
        );
        // Each bar spans one decade, so both are the same width.
        let widths: Vec<&str> = svg
            .lines()
            .filter(|l| l.starts_with("<rect x="))
            .map(|l| l.split("width=\"").nth(1).unwrap().split('"').next().unwrap())
            .collect();
        assert_eq!(widths.len(), 2);
        assert_eq!(widths[0], widths[1]);
    }
}
