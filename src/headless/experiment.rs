//! `--headless`: the Figure 7 experiment (its summary, CSV and plot against
//! the random baseline on the same plan) and `--compare` (every contender
//! on the same plan, as a table).

use super::{bar, plan, run_with_bar};
use crate::cli::HeadlessArgs;
use crate::error::Result;
use crate::report::outputs::Outputs;
use crate::report::per_key::PerKey;
use crate::report::per_key_table;
use crate::report::summary::{Summary, counted};
use crate::report::{compare as comparison, csv, figure7, svg};
use crate::setup::Setup;
use crate::sim::lab::experiment::{Outcome, Plan};
use crate::sim::model::agent::policy::Policy;

/// `--headless` without `--steps`: the experiment, its summary, CSV and plot.
pub(crate) fn experiment(setup: &Setup, args: &HeadlessArgs) -> Result<()> {
    // Every destination is checked before the work, and a failed write
    // still prints the summary.
    let outputs = Outputs::check(&[args.out.as_deref(), args.plot.as_deref()])?;
    let plan = plan(setup, args.reps, args.goals, args.threads);
    let outcome = run_with_bar(setup, plan, setup.preset.policy.name());
    let summary = Summary::new(&setup.preset, &outcome);
    let curve = outputs.wanted(0).then(|| csv::curve(&outcome));
    let figure = outputs.wanted(1).then(|| plot(setup, &outcome));
    let text = if args.json {
        format!("{}\n", summary.to_json())
    } else {
        summary.to_text()
    };
    let contents = [
        curve.as_deref().map(str::as_bytes),
        figure.as_deref().map(str::as_bytes),
    ];
    Ok(outputs.finish(&text, &contents)?)
}

/// Figure 7: the run's curve against the random baseline run on the same
/// plan, as SVG.
fn plot(setup: &Setup, outcome: &Outcome) -> String {
    let mut random = setup.clone();
    random.preset.policy = Policy::Random;
    let other = (setup.preset.policy != Policy::Random).then(|| run_with_bar(&random, outcome.plan, "random baseline"));
    figure7::plot(&setup.preset, outcome, other.as_ref().unwrap_or(outcome))
}

/// `--headless --compare`: every contender on the same plan, as a table.
pub(crate) fn compare(setup: &Setup, args: &HeadlessArgs) -> Result<()> {
    let outputs = Outputs::check(&[args.out.as_deref(), args.plot.as_deref()])?;
    let plan = plan(setup, args.reps, args.goals, args.threads);
    let set = contender_set(args);
    let rows = compare_rows(setup, set, plan);
    let table = comparison::markdown(&rows, true) + &per_key_tables(&rows);
    let written_table = args.out.as_ref().map(|path| {
        if path.extension().is_some_and(|e| e == "md") {
            comparison::markdown(&rows, false) + &per_key_tables(&rows)
        } else {
            comparison::csv(&rows)
        }
    });
    let figure = args.plot.as_ref().map(|_| compare_plot(&rows, set, plan));
    let text = if args.json {
        let summaries: Vec<Named<'_>> = rows
            .iter()
            .map(|r| Named {
                run: r.name,
                summary: &r.summary,
            })
            .collect();
        format!(
            "{}\n",
            serde_json::to_string_pretty(&summaries).expect("summaries always serialise")
        )
    } else {
        format!(
            "{} x {}, seed {}, preset '{}'\n\n{table}",
            counted(u64::from(plan.reps), "repetition"),
            counted(u64::from(plan.goals), "goal"),
            plan.seed,
            setup.preset.name
        )
    };
    let contents = [
        written_table.as_deref().map(str::as_bytes),
        figure.as_deref().map(str::as_bytes),
    ];
    Ok(outputs.finish(&text, &contents)?)
}

/// The set of contenders `--contenders` names (the first by default).
pub(super) fn contender_set(args: &HeadlessArgs) -> &'static comparison::Contenders {
    args.contenders.as_deref().map_or(&comparison::SETS[0], |name| {
        comparison::SETS
            .iter()
            .find(|s| s.name == name)
            .expect("clap checked the name")
    })
}

/// Every contender of `set` on `plan`, with a progress bar.
pub(super) fn compare_rows(setup: &Setup, set: &comparison::Contenders, plan: Plan) -> Vec<comparison::Row> {
    let total = set.runs.len() as u64 * u64::from(plan.reps) * u64::from(plan.goals);
    let progress = bar(total, "comparing");
    let rows = comparison::run_set(set, &setup.preset, &setup.net, plan, &mut |name, done, _| {
        progress.set_message(name.to_string());
        progress.set_position(done);
    });
    progress.finish_and_clear();
    rows
}

/// The per-key comparison, for a set whose rows carry per-key reports.
fn per_key_tables(rows: &[comparison::Row]) -> String {
    let reports: Vec<(&str, &PerKey)> = rows
        .iter()
        .filter_map(|r| Some((r.name, r.per_key.as_ref()?)))
        .collect();
    if reports.is_empty() {
        return String::new();
    }
    format!(
        "\n{}\n{}",
        per_key_table::comparison(&reports),
        per_key_table::definitions()
    )
}

/// Every contender's curve on a log axis, binned by ten goals.
fn compare_plot(rows: &[comparison::Row], set: &comparison::Contenders, Plan { reps, goals, .. }: Plan) -> String {
    let binned: Vec<_> = rows.iter().map(|r| r.outcome.binned(10)).collect();
    let series: Vec<svg::Series<'_>> = rows
        .iter()
        .zip(&binned)
        .map(|(r, points)| svg::Series { label: r.name, points })
        .collect();
    let what = if set.per_key {
        "step 5.1's recording rules"
    } else {
        "ALVIS and its ablations"
    };
    let title = format!("Average time per goal over {reps} runs: {what} (log scale)");
    svg::figure7_log(&title, goals, &series, &[])
}

/// A contender's summary in `--compare --json`, under its name.
#[derive(serde::Serialize)]
struct Named<'a> {
    run: &'a str,
    #[serde(flatten)]
    summary: &'a Summary,
}
