//! `--headless`: the Figure 7 experiment (its summary, CSV and plot against
//! the random baseline on the same plan) and `--compare` (every contender
//! on the same plan, as a table).

use std::path::Path;

use super::{bar, plan, run_with_bar};
use crate::cli::HeadlessArgs;
use crate::error::Result;
use crate::report::summary::{Summary, counted};
use crate::report::{compare as comparison, csv, svg};
use crate::setup::Setup;
use crate::sim::atomic;
use crate::sim::experiment::Outcome;
use crate::sim::policy::Policy;

/// `--headless` without `--steps`: the experiment, its summary, CSV and plot.
pub(crate) fn experiment(setup: &Setup, args: &HeadlessArgs) -> Result<()> {
    let plan = plan(setup, args.reps, args.goals, args.threads);
    let outcome = run_with_bar(setup, plan, setup.preset.policy.name());
    let summary = Summary::new(&setup.preset, &outcome);
    if let Some(path) = &args.out {
        atomic::write(path, csv::curve(&outcome).as_bytes())?;
    }
    if let Some(path) = &args.plot {
        plot(setup, &outcome, path)?;
    }
    if args.json {
        println!("{}", summary.to_json());
    } else {
        print!("{}", summary.to_text());
    }
    Ok(())
}

/// Figure 7: the run's curve, binned by ten goals, against the random
/// baseline run on the same plan.
fn plot(setup: &Setup, outcome: &Outcome, path: &Path) -> Result<()> {
    let mut random = setup.clone();
    random.preset.policy = Policy::Random;
    let baseline = if setup.preset.policy == Policy::Random {
        outcome.mean_between(1, outcome.plan.goals).mean
    } else {
        let other = run_with_bar(&random, outcome.plan, "random baseline");
        other.mean_between(1, other.plan.goals).mean
    };
    let points = outcome.binned(10);
    let label = format!(
        "{} (preset {}), mean of {} runs",
        setup.preset.policy.name(),
        setup.preset.name,
        outcome.plan.reps
    );
    let level = format!("random joint changes: {baseline:.0}");
    let title = format!(
        "Average time per goal over {} runs (Ackley 1988, Figure 7)",
        outcome.plan.reps
    );
    let svg = svg::figure7(
        &title,
        outcome.plan.goals,
        &[svg::Series {
            label: &label,
            points: &points,
        }],
        &[svg::Level {
            label: &level,
            value: baseline,
        }],
    );
    Ok(atomic::write(path, svg.as_bytes())?)
}

/// `--headless --compare`: every contender on the same plan, as a table.
pub(crate) fn compare(setup: &Setup, args: &HeadlessArgs) -> Result<()> {
    let plan = plan(setup, args.reps, args.goals, args.threads);
    let progress = bar(comparison::CONTENDERS.len() as u64, "comparing");
    let rows = comparison::run(&setup.preset, &setup.net, plan, &mut |name| {
        progress.set_message(name.to_string());
        progress.inc(1);
    });
    progress.finish_and_clear();
    let table = comparison::markdown(&rows);
    if let Some(path) = &args.out {
        let is_markdown = path.extension().is_some_and(|e| e == "md");
        let text = if is_markdown {
            table.clone()
        } else {
            comparison::csv(&rows)
        };
        atomic::write(path, text.as_bytes())?;
    }
    if let Some(path) = &args.plot {
        let binned: Vec<_> = rows.iter().map(|r| r.outcome.binned(10)).collect();
        let series: Vec<svg::Series<'_>> = rows
            .iter()
            .zip(&binned)
            .map(|(r, points)| svg::Series { label: r.name, points })
            .collect();
        let title = format!(
            "Average time per goal over {} runs: ALVIS and its ablations (log scale)",
            plan.reps
        );
        atomic::write(path, svg::figure7_log(&title, plan.goals, &series, &[]).as_bytes())?;
    }
    if args.json {
        let summaries: Vec<Named<'_>> = rows
            .iter()
            .map(|r| Named {
                run: r.name,
                summary: &r.summary,
            })
            .collect();
        println!(
            "{}",
            serde_json::to_string_pretty(&summaries).expect("summaries always serialise")
        );
    } else {
        println!(
            "{} x {}, seed {}, preset '{}'\n",
            counted(u64::from(plan.reps), "repetition"),
            counted(u64::from(plan.goals), "goal"),
            plan.seed,
            setup.preset.name
        );
        print!("{table}");
    }
    Ok(())
}

/// A contender's summary in `--compare --json`, under its name.
#[derive(serde::Serialize)]
struct Named<'a> {
    run: &'a str,
    #[serde(flatten)]
    summary: &'a Summary,
}
