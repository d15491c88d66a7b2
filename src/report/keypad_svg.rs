//! The per-key picture of the edge of the target as an SVG heat map: the
//! keypad twice, each key a square at its place, coloured by its steady time
//! per goal on the left and its relapse rate on the right, labelled with the
//! numbers, with the do-be's recorded tip at the end of each repetition as a
//! dot inside its key and the trunk's anchor marked.

use std::fmt::Write;

use super::per_key::{KeyStats, PerKey};
use super::svg::escape;
use crate::sim::model::goals::keypad::Keypad;

/// The pixel size of one pitch of the keypad.
const CELL: f64 = 130.0;
const TOP: f64 = 70.0;
const GAP: f64 = 60.0;
const SIDE: f64 = 30.0;
/// Light to dark: little to much (ColorBrewer's YlOrRd).
const RAMP: [(f64, f64, f64); 5] = [
    (255.0, 255.0, 204.0),
    (254.0, 217.0, 118.0),
    (253.0, 141.0, 60.0),
    (227.0, 26.0, 28.0),
    (128.0, 0.0, 38.0),
];

/// The ramp's colour at `t` in [0, 1].
fn colour(t: f64) -> String {
    let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 0.0 };
    let at = t * (RAMP.len() - 1) as f64;
    let i = (at.floor() as usize).min(RAMP.len() - 2);
    let f = at - i as f64;
    let (a, b) = (RAMP[i], RAMP[i + 1]);
    let mix = |x: f64, y: f64| (x + f * (y - x)).round() as u8;
    format!("#{:02x}{:02x}{:02x}", mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// One keypad of the picture: what colours it and how its number reads.
struct Map<'a> {
    title: &'a str,
    value: fn(&KeyStats) -> f64,
    show: fn(f64) -> String,
}

/// Where the keypad's points land on one map, `left` pixels from the edge.
struct Place<'a> {
    goals: &'a Keypad,
    left: f64,
    x_min: f64,
    y_max: f64,
}

impl Place<'_> {
    fn px(&self, p: (f64, f64)) -> (f64, f64) {
        let s = CELL / self.goals.pitch;
        (self.left + (p.0 - self.x_min) * s, TOP + (self.y_max - p.1) * s)
    }
}

/// The heat map of `report` on the keypad `goals`, the anchor at `anchor`.
pub fn heat_map(report: &PerKey, goals: &Keypad, anchor: (f64, f64)) -> String {
    let maps = [
        Map {
            title: "steady time per goal (iterations)",
            value: |s| s.steady_iterations_per_goal,
            show: |v| format!("{v:.0}"),
        },
        Map {
            title: "relapse rate",
            value: |s| s.relapse_rate,
            show: |v| format!("{:.1}%", 100.0 * v),
        },
    ];
    let regions: Vec<_> = goals.regions().collect();
    let half_pitch = goals.pitch / 2.0;
    let x_min = regions.iter().map(|r| r.center.0).fold(f64::INFINITY, f64::min) - half_pitch;
    let y_max = regions.iter().map(|r| r.center.1).fold(f64::NEG_INFINITY, f64::max) + half_pitch;
    let pad_w = f64::from(goals.columns) * CELL;
    let width = 2.0 * SIDE + 2.0 * pad_w + GAP;
    let height = TOP + f64::from(goals.rows()) * CELL + 90.0;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" viewBox="0 0 {width} {height}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(s, r#"<rect width="{width}" height="{height}" fill="white"/>"#);
    let title = format!(
        "Per key: preset '{}', recording {}, p⁻ {}, {} x {}, goals {}-{}; dots: each run's last recorded tip",
        report.preset,
        report.recording,
        report.p_minus,
        report.reps,
        report.goals,
        report.steady_from_goal,
        report.goals
    );
    let _ = writeln!(
        s,
        r#"<text x="{}" y="22" text-anchor="middle" font-size="13">{}</text>"#,
        width / 2.0,
        escape(&title)
    );
    for (i, map) in maps.iter().enumerate() {
        let place = Place {
            goals,
            left: SIDE + i as f64 * (pad_w + GAP),
            x_min,
            y_max,
        };
        pad(&mut s, report, map, &place, anchor);
    }
    s.push_str("</svg>\n");
    s
}

/// One keypad: its title, keys, dots, anchor and legend.
fn pad(s: &mut String, report: &PerKey, map: &Map<'_>, place: &Place<'_>, anchor: (f64, f64)) {
    let values: Vec<f64> = report.keys.iter().map(map.value).collect();
    let lo = values
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(f64::INFINITY, f64::min);
    let hi = values
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(f64::NEG_INFINITY, f64::max);
    let t = |v: f64| if hi > lo { (v - lo) / (hi - lo) } else { 0.0 };
    let pad_w = f64::from(place.goals.columns) * CELL;
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" text-anchor="middle" font-size="14">{}</text>"#,
        place.left + pad_w / 2.0,
        TOP - 16.0,
        map.title
    );
    for (k, stats) in report.keys.iter().enumerate() {
        key(
            s,
            place,
            k,
            stats,
            (colour(t(values[k])), t(values[k]) > 0.55, (map.show)(values[k])),
        );
    }
    let (ax, ay) = place.px(anchor);
    let _ = writeln!(
        s,
        r##"<path d="M{ax:.1},{:.1} l6,6 l-6,6 l-6,-6 z" fill="#1f4e9c"/><text x="{:.1}" y="{:.1}" text-anchor="end" fill="#1f4e9c">anchor</text>"##,
        ay - 6.0,
        ax - 8.0,
        ay + 4.0
    );
    legend(s, place, (lo, hi), map.show);
}

/// One key: its square in the colour of its value, its numbers and its dots.
fn key(s: &mut String, place: &Place<'_>, k: usize, stats: &KeyStats, (fill, dark, value): (String, bool, String)) {
    let region = place.goals.region(k);
    let side = place.goals.key_size * CELL / place.goals.pitch;
    let (cx, cy) = place.px(region.center);
    let (x, y) = (cx - side / 2.0, cy - side / 2.0);
    let ink = if dark { "white" } else { "black" };
    let _ = writeln!(
        s,
        r##"<rect x="{x:.1}" y="{y:.1}" width="{side:.1}" height="{side:.1}" fill="{fill}" stroke="#555555"/>"##
    );
    for &tip in &stats.final_tips {
        let (px, py) = place.px(tip);
        let _ = writeln!(
            s,
            r#"<circle cx="{px:.1}" cy="{py:.1}" r="1.4" fill="{ink}" fill-opacity="0.45"/>"#
        );
    }
    let lines = [
        (escape(&stats.label), 15.0, "bold"),
        (value, 13.0, "bold"),
        (format!("depth {:.2}", stats.depth_when_posed), 11.0, "normal"),
        (format!("{} relapses", stats.relapses), 11.0, "normal"),
    ];
    for (j, (text, size, weight)) in lines.iter().enumerate() {
        let _ = writeln!(
            s,
            r#"<text x="{cx:.1}" y="{:.1}" text-anchor="middle" font-size="{size}" font-weight="{weight}" fill="{ink}" stroke="{fill}" stroke-width="3" paint-order="stroke">{text}</text>"#,
            y + 18.0 + 17.0 * j as f64
        );
    }
}

/// The colour scale under a keypad, from its smallest to its largest value.
fn legend(s: &mut String, place: &Place<'_>, (lo, hi): (f64, f64), show: fn(f64) -> String) {
    let width = f64::from(place.goals.columns) * CELL;
    let y = TOP + f64::from(place.goals.rows()) * CELL + 20.0;
    let steps = 40;
    let w = width / f64::from(steps);
    for i in 0..steps {
        let _ = writeln!(
            s,
            r#"<rect x="{:.1}" y="{y:.1}" width="{:.1}" height="14" fill="{}"/>"#,
            place.left + f64::from(i) * w,
            w + 0.5,
            colour((f64::from(i) + 0.5) / f64::from(steps))
        );
    }
    for (v, anchor, x) in [(lo, "start", place.left), (hi, "end", place.left + width)] {
        let _ = writeln!(
            s,
            r#"<text x="{x:.1}" y="{:.1}" text-anchor="{anchor}">{}</text>"#,
            y + 30.0,
            show(v)
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ramp_runs_from_light_to_dark() {
        assert_eq!(colour(0.0), "#ffffcc");
        assert_eq!(colour(1.0), "#800026");
        assert_eq!(colour(0.25), "#fed976");
        assert_eq!(colour(f64::NAN), "#ffffcc");
    }
}
