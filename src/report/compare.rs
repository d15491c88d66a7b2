//! The comparison run: the random baseline, ALVIS and each ablation on the
//! same seeds, so that "which part of ALVIS does the work?" has an answer
//! with confidence intervals; or another named set of contenders (the
//! remedies for the edge of the target), with their per-key reports.

use std::fmt::Write;

use super::per_key::PerKey;
use super::summary::Summary;
use crate::sim::lab::experiment::{self, Outcome, Plan};
use crate::sim::lab::recorded;
use crate::sim::model::agent::arm::PositionSource;
use crate::sim::model::agent::policy::Policy;
use crate::sim::model::agent::recording::Recording;
use crate::sim::model::net::fk_net::FkNet;
use crate::sim::model::preset::Preset;

type Change = fn(&mut Preset);

/// What is compared, each a change to the base preset.
pub const CONTENDERS: &[(&str, Change)] = &[
    ("random joint changes", |p| p.policy = Policy::Random),
    ("ALVIS", |p| p.policy = Policy::Alvis),
    ("ALVIS without don't-bes", |p| {
        p.policy = Policy::Alvis;
        p.alvis.ablation.without_dont_bes = true;
    }),
    ("ALVIS without do-bes", |p| {
        p.policy = Policy::Alvis;
        p.alvis.ablation.without_do_bes = true;
    }),
    ("ALVIS with the exact Jacobian", |p| {
        p.policy = Policy::Alvis;
        p.alvis.ablation.exact_jacobian = true;
    }),
    ("ALVIS with X from the network", |p| {
        p.policy = Policy::Alvis;
        p.position_source = PositionSource::Network;
    }),
];

/// The remedies for the edge of the target (issue 14): step 5.1's recording
/// rules against ALVIS as printed.
pub const EDGE: &[(&str, Change)] = &[
    ("ALVIS", |p| p.policy = Policy::Alvis),
    ("inside-margin 0.25", |p| edge(p, Recording::InsideMargin, 0.25)),
    ("inside-margin 0.5", |p| edge(p, Recording::InsideMargin, 0.5)),
    ("move-towards 0.25", |p| edge(p, Recording::MoveTowards, 0.25)),
    ("move-towards 0.5", |p| edge(p, Recording::MoveTowards, 0.5)),
];

/// ALVIS with step 5.1's `rule` at margin or rate `value`.
fn edge(p: &mut Preset, rule: Recording, value: f64) {
    p.policy = Policy::Alvis;
    p.alvis.recording = rule;
    match rule {
        Recording::InsideMargin => p.alvis.record_margin = value,
        _ => p.alvis.record_rate = value,
    }
}

/// A named set of contenders, and whether each also gets the per-key
/// report (which watches every goal's do-be).
pub struct Contenders {
    /// Its `--contenders` name.
    pub name: &'static str,
    /// The contenders.
    pub runs: &'static [(&'static str, Change)],
    /// Whether each row carries its per-key report.
    pub per_key: bool,
}

/// Every set `--contenders` names; the first is `--compare`'s default.
pub const SETS: &[Contenders] = &[
    Contenders {
        name: "ablations",
        runs: CONTENDERS,
        per_key: false,
    },
    Contenders {
        name: "edge",
        runs: EDGE,
        per_key: true,
    },
];

/// One contender's result.
pub struct Row {
    /// Its name.
    pub name: &'static str,
    /// Its summary.
    pub summary: Summary,
    /// Its curve, for the plot.
    pub outcome: Outcome,
    /// Its per-key report, when its set asks for one.
    pub per_key: Option<PerKey>,
}

/// Run every contender on the same plan. `progress(name, done, total)`
/// hears the contender running and the goals done over all contenders.
pub fn run(base: &Preset, net: &FkNet, plan: Plan, progress: &mut dyn FnMut(&str, u64, u64)) -> Vec<Row> {
    run_set(&SETS[0], base, net, plan, progress)
}

/// [`run`] for the contenders of `set`.
pub fn run_set(
    set: &Contenders,
    base: &Preset,
    net: &FkNet,
    plan: Plan,
    progress: &mut dyn FnMut(&str, u64, u64),
) -> Vec<Row> {
    let each = u64::from(plan.reps) * u64::from(plan.goals);
    let total = each * set.runs.len() as u64;
    set.runs
        .iter()
        .enumerate()
        .map(|(i, (name, change))| {
            let mut preset = base.clone();
            change(&mut preset);
            let before = each * i as u64;
            let mut tick = |done, _| progress(name, before + done, total);
            let (outcome, per_key) = if set.per_key {
                let (outcome, recorded) = recorded::run(&preset, net, plan, &mut tick);
                let report = PerKey::new(&preset, &outcome, &recorded);
                (outcome, Some(report))
            } else {
                (experiment::run(&preset, net, plan, &mut tick), None)
            };
            Row {
                name,
                summary: Summary::new(&preset, &outcome),
                outcome,
                per_key,
            }
        })
        .collect()
}

/// A difference of steady-state means with its 95% half-width, and whether
/// the interval excludes zero.
pub fn difference(a: &Summary, b: &Summary) -> (f64, f64, bool) {
    let diff = a.steady_iterations_per_goal - b.steady_iterations_per_goal;
    let ci = a.steady_ci95.hypot(b.steady_ci95);
    (diff, ci, diff.abs() > ci)
}

fn reference(rows: &[Row]) -> &Summary {
    &rows
        .iter()
        .find(|r| r.name == "ALVIS")
        .expect("ALVIS is always compared")
        .summary
}

/// Each row with its steady-state difference from ALVIS.
fn against_alvis(rows: &[Row]) -> impl Iterator<Item = (&Row, (f64, f64, bool))> {
    let alvis = reference(rows);
    rows.iter().map(move |row| (row, difference(&row.summary, alvis)))
}

/// The table as Markdown: with `rate`, the iterations per second, which
/// depend on the machine and its load and so stay out of a file meant to
/// be committed (regenerating it leaves the checkout clean).
pub fn markdown(rows: &[Row], rate: bool) -> String {
    let (rate_head, rate_rule) = if rate { (" iterations/s |", "---|") } else { ("", "") };
    let mut out = format!(
        "| run | mean per goal | steady state | steady vs ALVIS | capped goals |{rate_head}\n|---|---|---|---|---|{rate_rule}\n",
    );
    for (row, (diff, ci, differs)) in against_alvis(rows) {
        let s = &row.summary;
        let versus = if row.name == "ALVIS" {
            "(reference)".to_string()
        } else {
            format!(
                "{diff:+.1} ± {ci:.1} ({})",
                if differs { "differs" } else { "no difference shown" }
            )
        };
        let rate = if rate {
            format!(" {:.2} M |", s.iterations_per_second / 1e6)
        } else {
            String::new()
        };
        let _ = writeln!(
            out,
            "| {} | {:.1} ± {:.1} | {:.1} ± {:.1} | {versus} | {} |{rate}",
            row.name,
            s.mean_iterations_per_goal,
            s.mean_ci95,
            s.steady_iterations_per_goal,
            s.steady_ci95,
            s.capped_goals,
        );
    }
    out
}

/// The table as CSV.
pub fn csv(rows: &[Row]) -> String {
    let mut out = String::from(
        "run,mean,mean_ci95,steady,steady_ci95,steady_minus_alvis,difference_ci95,differs,capped_goals,iterations_per_second\n",
    );
    for (row, (diff, ci, differs)) in against_alvis(rows) {
        let s = &row.summary;
        let _ = writeln!(
            out,
            "{},{:.3},{:.3},{:.3},{:.3},{diff:.3},{ci:.3},{differs},{},{:.0}",
            row.name,
            s.mean_iterations_per_goal,
            s.mean_ci95,
            s.steady_iterations_per_goal,
            s.steady_ci95,
            s.capped_goals,
            s.iterations_per_second
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_contender_changes_the_preset_differently() {
        let base = Preset::builtin("paper").unwrap();
        let variants: Vec<Preset> = CONTENDERS
            .iter()
            .map(|(_, change)| {
                let mut p = base.clone();
                change(&mut p);
                p
            })
            .collect();
        for (i, a) in variants.iter().enumerate() {
            for b in &variants[i + 1..] {
                assert_ne!(a, b);
            }
        }
        assert_eq!(variants[1], base, "plain ALVIS is the preset itself");
    }

    #[test]
    fn every_set_has_alvis_as_printed_for_reference_and_distinct_contenders() {
        let base = Preset::builtin("paper").unwrap();
        for set in SETS {
            let presets: Vec<Preset> = set
                .runs
                .iter()
                .map(|(_, change)| {
                    let mut p = base.clone();
                    change(&mut p);
                    p.validate().unwrap();
                    p
                })
                .collect();
            let alvis = set.runs.iter().position(|(n, _)| *n == "ALVIS");
            assert_eq!(alvis.map(|i| &presets[i]), Some(&base), "{}", set.name);
            for (i, a) in presets.iter().enumerate() {
                assert!(presets[i + 1..].iter().all(|b| a != b), "{}", set.name);
            }
        }
        assert_eq!(SETS[0].runs.len(), CONTENDERS.len());
    }
}
