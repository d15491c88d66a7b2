//! Grouped bars as SVG: per group one bar per contender, its mean with the
//! 95% interval as a whisker (the first-visit times of the generalisation
//! experiment).

use std::fmt::Write;

use super::svg::COLOURS;
use crate::sim::lab::experiment::Estimate;

const W: f64 = 520.0;
const H: f64 = 440.0;
const LEFT: f64 = 70.0;
const RIGHT: f64 = 20.0;
const TOP: f64 = 40.0;
const BOTTOM: f64 = 90.0;

/// One group: its label and an estimate per contender.
pub struct Group<'a> {
    /// Label under the bars (a line each, split at `\n`).
    pub label: &'a str,
    /// The contenders' estimates, in legend order.
    pub bars: [Estimate; 2],
}

/// The chart, linear from zero.
pub fn chart(title: &str, legend: [&str; 2], groups: &[Group<'_>]) -> String {
    let top = groups
        .iter()
        .flat_map(|g| g.bars.iter().map(|e| e.mean + e.ci95))
        .filter(|v| v.is_finite())
        .fold(1.0, f64::max)
        * 1.08;
    let height = H - TOP - BOTTOM;
    let py = |y: f64| H - BOTTOM - y / top * height;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" viewBox="0 0 {W} {H}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(s, r#"<rect width="{W}" height="{H}" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<text x="{}" y="22" text-anchor="middle" font-size="14">{}</text>"#,
        W / 2.0,
        escape(title)
    );
    y_axis(&mut s, top, &py);
    let slot = (W - LEFT - RIGHT) / groups.len().max(1) as f64;
    for (i, group) in groups.iter().enumerate() {
        draw_group(&mut s, group, LEFT + slot * i as f64, slot, &py);
    }
    for (i, (name, colour)) in legend.iter().zip(COLOURS).enumerate() {
        let y = TOP + 8.0 + 18.0 * i as f64;
        // Top right, above the lower bars of the later groups.
        let x = W - RIGHT - 120.0;
        let _ = writeln!(
            s,
            r#"<rect x="{x}" y="{}" width="14" height="10" fill="{colour}"/>"#,
            y - 5.0
        );
        let _ = writeln!(s, r#"<text x="{}" y="{}">{}</text>"#, x + 20.0, y + 4.0, escape(name));
    }
    s.push_str("</svg>\n");
    s
}

/// One group's bars, whiskers and label in the slot from `x` of width `slot`.
fn draw_group(s: &mut String, group: &Group<'_>, x: f64, slot: f64, py: &dyn Fn(f64) -> f64) {
    let width = slot * 0.3;
    for (j, (e, colour)) in group.bars.iter().zip(COLOURS).enumerate() {
        if !e.mean.is_finite() {
            continue;
        }
        let left = x + slot * 0.2 + width * j as f64;
        let mid = left + width / 2.0;
        let _ = writeln!(
            s,
            r#"<rect x="{left:.1}" y="{:.1}" width="{width:.1}" height="{:.1}" fill="{colour}" fill-opacity="0.8"/>"#,
            py(e.mean),
            py(0.0) - py(e.mean)
        );
        let (lo, hi) = (py((e.mean - e.ci95).max(0.0)), py(e.mean + e.ci95));
        let _ = writeln!(
            s,
            r#"<line x1="{mid:.1}" y1="{lo:.1}" x2="{mid:.1}" y2="{hi:.1}" stroke="black"/>"#
        );
        let _ = writeln!(
            s,
            r#"<text x="{mid:.1}" y="{:.1}" text-anchor="middle" font-size="10">{:.0}</text>"#,
            hi - 4.0,
            e.mean
        );
    }
    for (k, line) in group.label.split('\n').enumerate() {
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
            x + slot / 2.0,
            H - BOTTOM + 18.0 + 14.0 * k as f64,
            escape(line)
        );
    }
}

/// The y axis with round ticks up to `top`, and its title.
fn y_axis(s: &mut String, top: f64, py: &dyn Fn(f64) -> f64) {
    let step = super::svg::tick_step(top);
    let mut y = 0.0;
    while y <= top {
        super::svg::gridline(s, (LEFT, W - RIGHT), py(y), y);
        y += step;
    }
    let _ = writeln!(
        s,
        r#"<line x1="{LEFT}" y1="{:.1}" x2="{LEFT}" y2="{TOP}" stroke="black"/>"#,
        py(0.0)
    );
    let mid = (TOP + H - BOTTOM) / 2.0;
    let _ = writeln!(
        s,
        r#"<text x="18" y="{mid:.1}" text-anchor="middle" transform="rotate(-90 18 {mid:.1})">iterations to the first success</text>"#
    );
}

fn escape(text: &str) -> String {
    super::svg::escape(text)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bar_and_a_whisker_per_contender_and_group() {
        let e = |mean| Estimate { mean, ci95: 10.0 };
        let groups = [
            Group {
                label: "held out\nkeys",
                bars: [e(900.0), e(300.0)],
            },
            Group {
                label: "b",
                bars: [e(50.0), e(f64::NAN)],
            },
        ];
        let svg = chart("t <1>", ["local", "net"], &groups);
        // Two legend swatches, three drawn bars (a NaN mean draws none).
        assert_eq!(svg.matches("<rect").count(), 1 + 2 + 3);
        assert_eq!(svg.matches(r#"stroke="black"/>"#).count(), 3 + 1);
        assert!(svg.contains("t &lt;1&gt;") && svg.contains(">keys<"));
    }
}
