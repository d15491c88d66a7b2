//! Figure 7 as SVG: average time-per-goal against goals achieved, one line
//! (with its 95% band) per series, and horizontal reference lines.

use std::fmt::Write;

use crate::sim::lab::experiment::Estimate;

/// One curve: points of (goals achieved, estimate).
pub struct Series<'a> {
    /// Legend text.
    pub label: &'a str,
    /// Binned points.
    pub points: &'a [(u32, Estimate)],
}

/// A horizontal reference line.
pub struct Level<'a> {
    /// Legend text.
    pub label: &'a str,
    /// Its height.
    pub value: f64,
}

const W: f64 = 720.0;
const H: f64 = 440.0;
const LEFT: f64 = 70.0;
const RIGHT: f64 = 20.0;
const TOP: f64 = 40.0;
const BOTTOM: f64 = 60.0;
/// The series' colours, in legend order (every chart draws from them).
pub(crate) const COLOURS: [&str; 6] = ["#1f4e9c", "#b8461b", "#2c7f3f", "#7a3c99", "#8a6d1a", "#444444"];

/// 0, a nice step, ... up to `y_max`.
fn linear_ticks(y_max: f64) -> Vec<f64> {
    let step = tick_step(y_max);
    let mut ticks = Vec::new();
    let mut y = 0.0;
    while y <= y_max {
        ticks.push(y);
        y += step;
    }
    ticks
}

/// 1, 2 and 5 times each power of ten between `lo` and `hi`.
pub(crate) fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let mut ticks = Vec::new();
    let mut decade = 10f64.powf(lo.log10().floor());
    while decade <= hi {
        for m in [1.0, 2.0, 5.0] {
            let y = m * decade;
            if (lo..=hi).contains(&y) {
                ticks.push(y);
            }
        }
        decade *= 10.0;
    }
    ticks
}

/// A "nice" step near `range / 5`.
pub(crate) fn tick_step(range: f64) -> f64 {
    let raw = range / 5.0;
    let mag = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag)
}

/// Draw the figure on a linear axis from zero, as the paper does.
pub fn figure7(title: &str, goals: u32, series: &[Series<'_>], levels: &[Level<'_>]) -> String {
    plot(title, goals, (series, levels), false)
}

/// Draw the figure on a log axis, so that curves an order of magnitude
/// apart can all be read (the comparison of ablations).
pub fn figure7_log(title: &str, goals: u32, series: &[Series<'_>], levels: &[Level<'_>]) -> String {
    plot(title, goals, (series, levels), true)
}

fn plot(title: &str, goals: u32, (series, levels): (&[Series<'_>], &[Level<'_>]), log: bool) -> String {
    let values = || {
        series
            .iter()
            .flat_map(|s| s.points.iter().map(|(_, e)| e.mean + e.ci95))
            .chain(levels.iter().map(|l| l.value))
            .filter(|v| v.is_finite())
    };
    let y_max = values().fold(1.0, f64::max) * 1.08;
    let y_min = values().filter(|v| *v > 0.0).fold(y_max, f64::min) / 1.5;
    let x_max = f64::from(goals.max(1));
    let px = |x: f64| LEFT + x / x_max * (W - LEFT - RIGHT);
    let height = H - TOP - BOTTOM;
    let py = |y: f64| {
        if log {
            let (lo, hi) = (y_min.log10(), y_max.log10());
            H - BOTTOM - (y.max(y_min).log10() - lo) / (hi - lo) * height
        } else {
            H - BOTTOM - y / y_max * height
        }
    };
    let ticks = if log {
        log_ticks(y_min, y_max)
    } else {
        linear_ticks(y_max)
    };
    let mut s = open((W, H), title, 22.0);
    axes(&mut s, x_max, &ticks, &px, &py);
    for (i, series) in series.iter().enumerate() {
        let colour = COLOURS[i % COLOURS.len()];
        curve(&mut s, series, colour, (&px, &py));
        legend(&mut s, i, series.label, colour, false);
    }
    for (j, level) in levels.iter().enumerate() {
        let i = series.len() + j;
        let colour = COLOURS[i % COLOURS.len()];
        let y = py(level.value);
        let _ = writeln!(
            s,
            r#"<line x1="{LEFT}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="{colour}" stroke-width="1.5" stroke-dasharray="6 4"/>"#,
            W - RIGHT
        );
        legend(&mut s, i, level.label, colour, true);
    }
    s.push_str("</svg>\n");
    s
}

/// An SVG document of `(width, height)` on white, its title centred at
/// height `title_y` (the caller closes it with `</svg>`).
pub(crate) fn open((width, height): (f64, f64), title: &str, title_y: f64) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" viewBox="0 0 {width} {height}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(s, r#"<rect width="{width}" height="{height}" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<text x="{}" y="{title_y}" text-anchor="middle" font-size="14">{title}</text>"#,
        width / 2.0
    );
    s
}

/// A series' mean as a line over its 95% band.
fn curve(s: &mut String, series: &Series<'_>, colour: &str, (px, py): (&dyn Fn(f64) -> f64, &dyn Fn(f64) -> f64)) {
    let at = |g: u32, y: f64| format!("{:.1},{:.1}", px(f64::from(g)), py(y));
    let upper: Vec<String> = series.points.iter().map(|(g, e)| at(*g, e.mean + e.ci95)).collect();
    let lower: Vec<String> = series
        .points
        .iter()
        .rev()
        .map(|(g, e)| at(*g, (e.mean - e.ci95).max(0.0)))
        .collect();
    let _ = writeln!(
        s,
        r#"<polygon points="{} {}" fill="{colour}" fill-opacity="0.15" stroke="none"/>"#,
        upper.join(" "),
        lower.join(" ")
    );
    let line: Vec<String> = series.points.iter().map(|(g, e)| at(*g, e.mean)).collect();
    let _ = writeln!(
        s,
        r#"<polyline points="{}" fill="none" stroke="{colour}" stroke-width="2"/>"#,
        line.join(" ")
    );
}

/// A light horizontal grid line across `x0..x1` at height `y`, labelled
/// `value` at its left end.
pub(crate) fn gridline(s: &mut String, (x0, x1): (f64, f64), y: f64, value: impl std::fmt::Display) {
    let _ = writeln!(
        s,
        r##"<line x1="{x0}" y1="{y:.1}" x2="{x1:.1}" y2="{y:.1}" stroke="#dddddd"/>"##
    );
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" text-anchor="end">{value}</text>"#,
        x0 - 6.0,
        y + 4.0
    );
}

fn axes(s: &mut String, x_max: f64, ticks: &[f64], px: &dyn Fn(f64) -> f64, py: &dyn Fn(f64) -> f64) {
    let (x0, y0) = (px(0.0), py(0.0));
    let _ = writeln!(
        s,
        r#"<line x1="{x0}" y1="{y0}" x2="{}" y2="{y0}" stroke="black"/>"#,
        px(x_max)
    );
    let _ = writeln!(s, r#"<line x1="{x0}" y1="{y0}" x2="{x0}" y2="{TOP}" stroke="black"/>"#);
    let xs = tick_step(x_max);
    let mut x = 0.0;
    while x <= x_max + 1e-9 {
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">{x}</text>"#,
            px(x),
            y0 + 18.0
        );
        x += xs;
    }
    for &y in ticks {
        gridline(s, (x0, W - RIGHT), py(y), y);
    }
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">goals achieved</text>"#,
        (LEFT + W - RIGHT) / 2.0,
        H - 18.0
    );
    let _ = writeln!(
        s,
        r#"<text x="18" y="{:.1}" text-anchor="middle" transform="rotate(-90 18 {:.1})">average time per goal (iterations)</text>"#,
        (TOP + H - BOTTOM) / 2.0,
        (TOP + H - BOTTOM) / 2.0
    );
}

fn legend(s: &mut String, i: usize, label: &str, colour: &str, dashed: bool) {
    let y = TOP + 8.0 + 18.0 * i as f64;
    let x = W - RIGHT - 260.0;
    let dash = if dashed { r#" stroke-dasharray="6 4""# } else { "" };
    let _ = writeln!(
        s,
        r#"<line x1="{x}" y1="{y}" x2="{}" y2="{y}" stroke="{colour}" stroke-width="2"{dash}/>"#,
        x + 28.0
    );
    let _ = writeln!(s, r#"<text x="{}" y="{}">{}</text>"#, x + 34.0, y + 4.0, escape(label));
}

/// XML text, with control characters (which XML cannot hold) escaped first.
pub(crate) fn escape(text: &str) -> String {
    super::printable::line(text)
        .replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_numbers() {
        assert_eq!(tick_step(500.0), 100.0);
        assert_eq!(tick_step(1080.0), 500.0);
        assert_eq!(tick_step(37.0), 10.0);
    }

    #[test]
    fn the_figure_has_a_line_per_series_and_level() {
        let points = [
            (
                10,
                Estimate {
                    mean: 400.0,
                    ci95: 20.0,
                },
            ),
            (
                20,
                Estimate {
                    mean: 300.0,
                    ci95: 10.0,
                },
            ),
        ];
        let svg = figure7(
            "t",
            20,
            &[Series {
                label: "ALVIS",
                points: &points,
            }],
            &[Level {
                label: "random <q>",
                value: 490.0,
            }],
        );
        assert_eq!(svg.matches("<polyline").count(), 1);
        assert_eq!(svg.matches("stroke-dasharray").count(), 2);
        assert!(svg.contains("random &lt;q&gt;"));
        assert!(svg.starts_with("<svg") && svg.ends_with("</svg>\n"));
    }
}
