//! The generalisation experiment's outputs (`--headless --generalise`):
//! first-visit times of trained, held-out and in-between targets and the
//! mean time per goal, local ALVIS against the goal network, as a markdown
//! table, CSV, JSON and an SVG of the curves beside the first-visit bars.

use std::fmt::Write;

use serde::Serialize;

use super::bars::{self, Group};
use super::svg;
use crate::sim::lab::experiment::{Estimate, Outcome};
use crate::sim::lab::generalise::{Class, FirstVisits, first_visits, goals_of};
use crate::sim::model::preset::Preset;

/// The two contenders' outcomes on the same plan and schedule.
pub struct Pair<'a> {
    /// The experiment preset (either contender's: they differ only in
    /// `alvis.goals_as`).
    pub preset: &'a Preset,
    /// Goals of training.
    pub training: u32,
    /// Figure 4's local ALVIS.
    pub local: &'a Outcome,
    /// The goal network.
    pub network: &'a Outcome,
}

/// One row: what was measured, for each contender.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Row {
    /// What the row measures.
    pub targets: String,
    /// Local ALVIS.
    pub local: Cell,
    /// The goal network.
    pub network: Cell,
}

/// One contender's number in a row.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Cell {
    /// Mean over repetitions.
    pub mean: f64,
    /// 95% half-width.
    pub ci95: f64,
    /// First presentations abandoned at the cap (zero for mean times).
    pub capped: u64,
    /// First presentations counted (zero for mean times).
    pub visits: u64,
}

impl From<FirstVisits> for Cell {
    fn from(v: FirstVisits) -> Self {
        Self {
            mean: v.time.mean,
            ci95: v.time.ci95,
            capped: v.capped,
            visits: v.visits,
        }
    }
}

impl From<Estimate> for Cell {
    fn from(e: Estimate) -> Self {
        Self {
            mean: e.mean,
            ci95: e.ci95,
            capped: 0,
            visits: 0,
        }
    }
}

impl Pair<'_> {
    /// First visits of `goals` after `after` goals, both contenders.
    fn visits(&self, targets: String, goals: &[u32], after: usize) -> Row {
        Row {
            targets,
            local: first_visits(self.local, goals, after).into(),
            network: first_visits(self.network, goals, after).into(),
        }
    }

    /// Mean time per goal over goals `from..=to`, both contenders.
    fn mean(&self, targets: String, from: u32, to: u32) -> Row {
        Row {
            targets,
            local: self.local.mean_between(from, to).into(),
            network: self.network.mean_between(from, to).into(),
        }
    }

    /// The table's rows: first visits by class (and each held-out key), then
    /// the mean times of the two phases.
    pub fn rows(&self) -> Vec<Row> {
        let (p, t) = (self.preset, self.training);
        let labels = |goals: &[u32]| {
            goals
                .iter()
                .map(|&g| format!("\"{}\"", p.goals.labels[g as usize]))
                .collect::<Vec<_>>()
        };
        let held = goals_of(p, Class::HeldOut);
        let mut rows = vec![
            self.visits(
                "trained keys, first time (during training)".into(),
                &goals_of(p, Class::Trained),
                0,
            ),
            self.visits(
                format!("held-out keys {}, first time", labels(&held).join(" ")),
                &held,
                0,
            ),
        ];
        rows.extend(
            held.iter()
                .map(|&g| self.visits(format!("  key {}", labels(&[g])[0]), &[g], 0)),
        );
        let between = goals_of(p, Class::Between);
        rows.push(self.visits(
            format!("between keys ({} targets), first time", between.len()),
            &between,
            0,
        ));
        rows.push(self.visits(
            format!("trained keys, first time after goal {t}"),
            &goals_of(p, Class::Trained),
            t as usize,
        ));
        // A phase with no goals has no row (not "goals 1-0").
        let goals = self.local.plan.goals;
        if t >= 1 {
            rows.push(self.mean(format!("mean time per goal, goals 1-{t} (training)"), 1, t));
        }
        if goals > t {
            rows.push(self.mean(format!("mean time per goal, goals {}-{goals}", t + 1), t + 1, goals));
        }
        rows
    }
}

fn cell(c: &Cell) -> String {
    if !c.mean.is_finite() {
        // Too few goals for the schedule to pose these targets.
        return "not posed".to_string();
    }
    let capped = if c.visits > 0 {
        format!(" ({}/{} capped)", c.capped, c.visits)
    } else {
        String::new()
    };
    format!("{:.0} ± {:.0}{capped}", c.mean, c.ci95)
}

/// The rows as a markdown table, with the goal network's ratio to local.
pub fn markdown(rows: &[Row]) -> String {
    let mut s = String::from("| targets | local ALVIS | goal network | network / local |\n|---|---|---|---|\n");
    for r in rows {
        let ratio = r.network.mean / r.local.mean;
        let ratio = if ratio.is_finite() {
            format!("{ratio:.2}")
        } else {
            "-".to_string()
        };
        let _ = writeln!(
            s,
            "| {} | {} | {} | {ratio} |",
            r.targets.trim(),
            cell(&r.local),
            cell(&r.network)
        );
    }
    s
}

/// The rows as CSV.
pub fn csv(rows: &[Row]) -> String {
    let mut s =
        String::from("targets,local_mean,local_ci95,local_capped,network_mean,network_ci95,network_capped,visits\n");
    for r in rows {
        let (l, n) = (&r.local, &r.network);
        // A target never posed has an empty field, as the text's "not posed".
        let number = |v: f64| if v.is_finite() { v.to_string() } else { String::new() };
        let _ = writeln!(
            s,
            "\"{}\",{},{},{},{},{},{},{}",
            r.targets.trim().replace('"', "\"\""),
            number(l.mean),
            number(l.ci95),
            l.capped,
            number(n.mean),
            number(n.ci95),
            n.capped,
            l.visits
        );
    }
    s
}

/// The curves (log axis) beside the first-visit bars, one SVG.
pub fn plot(pair: &Pair<'_>, rows: &[Row]) -> String {
    let binned = [pair.local.binned(10), pair.network.binned(10)];
    let reps = pair.local.plan.reps;
    let title = format!(
        "Time per goal, {reps} runs; training ends at goal {} (log scale)",
        pair.training
    );
    let bars: Vec<[Estimate; 2]> = rows
        .iter()
        .map(|r| [estimate(&r.local), estimate(&r.network)])
        .collect();
    let held = held(rows);
    figure(
        (&title, pair.local.plan.goals),
        [&binned[0], &binned[1]],
        (&bars, held),
        "First presentation of a target (95% intervals)",
    )
}

/// The curves of both contenders, `(title, goals)`, beside the first-visit
/// bars: `bars` per row of the table, `held` its rows of single held-out
/// keys. [`plot`] for one run, and for runs pooled over seeds.
pub fn figure(
    (title, goals): (&str, u32),
    binned: [&[(u32, Estimate)]; 2],
    (bars, held): (&[[Estimate; 2]], usize),
    bars_title: &str,
) -> String {
    let series = [
        svg::Series {
            label: "local ALVIS (do-be units)",
            points: binned[0],
        },
        svg::Series {
            label: "goal network (goals as inputs)",
            points: binned[1],
        },
    ];
    let curves = svg::figure7_log(title, goals, &series, &[]);
    let pick = [
        (0, "trained keys\nduring training"),
        (1, "held-out\nkeys"),
        (2 + held, "between\nkeys"),
        (3 + held, "trained keys\nafter training"),
    ];
    let groups: Vec<Group<'_>> = pick.iter().map(|&(i, label)| Group { label, bars: bars[i] }).collect();
    let chart = bars::chart(bars_title, ["local ALVIS", "goal network"], &groups);
    side_by_side(&curves, &chart)
}

/// The rows of single held-out keys.
pub fn held(rows: &[Row]) -> usize {
    rows.iter().filter(|r| r.targets.starts_with("  key")).count()
}

fn estimate(c: &Cell) -> Estimate {
    Estimate {
        mean: c.mean,
        ci95: c.ci95,
    }
}

/// Two SVG documents in one, the second to the right of the first.
fn side_by_side(left: &str, right: &str) -> String {
    let size = |s: &str, attr: &str| -> f64 {
        let at = s.find(&format!("{attr}=\"")).map_or(0, |i| i + attr.len() + 2);
        s[at..].split('"').next().and_then(|v| v.parse().ok()).unwrap_or(0.0)
    };
    let (lw, lh, rw, rh) = (
        size(left, "width"),
        size(left, "height"),
        size(right, "width"),
        size(right, "height"),
    );
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{}" height="{}" viewBox="0 0 {} {}">"#,
        lw + rw,
        lh.max(rh),
        lw + rw,
        lh.max(rh)
    );
    s.push_str(left);
    s.push_str(&right.replacen("<svg ", &format!("<svg x=\"{lw}\" "), 1));
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_documents_sit_side_by_side() {
        let a = r#"<svg xmlns="http://www.w3.org/2000/svg" width="700" height="400"></svg>"#;
        let b = r#"<svg xmlns="http://www.w3.org/2000/svg" width="500" height="440"></svg>"#;
        let both = side_by_side(a, b);
        assert!(both.starts_with(r#"<svg xmlns="http://www.w3.org/2000/svg" width="1200" height="440""#));
        assert!(both.contains(r#"<svg x="700" xmlns"#));
    }

    #[test]
    fn the_table_gives_each_contender_and_the_ratio() {
        let c = |mean| Cell {
            mean,
            ci95: 5.0,
            capped: 1,
            visits: 9,
        };
        let rows = [Row {
            targets: "  key \"5\"".into(),
            local: c(800.0),
            network: c(200.0),
        }];
        let table = markdown(&rows);
        assert!(
            table.contains("| key \"5\" | 800 ± 5 (1/9 capped) | 200 ± 5 (1/9 capped) | 0.25 |"),
            "{table}"
        );
        assert!(csv(&rows).contains("\"key \"\"5\"\"\",800,5,1,200,5,1,9"));
    }

    #[test]
    fn a_target_never_posed_is_empty_in_the_csv() {
        let none = Cell {
            mean: f64::NAN,
            ci95: f64::NAN,
            capped: 0,
            visits: 0,
        };
        let rows = [Row {
            targets: "  key \"3\"".into(),
            local: none,
            network: none,
        }];
        assert!(markdown(&rows).contains("| not posed | not posed | - |"));
        assert!(csv(&rows).ends_with("\"key \"\"3\"\"\",,,0,,,0,0\n"), "{}", csv(&rows));
    }
}
