//! `--headless --generalise`: the goals-as-inputs variant's generalisation
//! experiment (train on nine keys, then pose the other three and targets
//! between keys), local ALVIS and the goal network on the same plan, seeds
//! and schedule.

use super::{plan, run_with_bar};
use crate::cli::HeadlessArgs;
use crate::error::Result;
use crate::report::generalise::{self as report, Pair};
use crate::report::outputs::Outputs;
use crate::report::summary::counted;
use crate::setup::Setup;
use crate::sim::lab::generalise::preset;
use crate::sim::model::agent::params::GoalsAs;

/// The share of the goals spent training: the first three fifths (300 of
/// the paper's 500), past the paper's steady state at about goal 100.
fn training_goals(goals: u32) -> u32 {
    goals * 3 / 5
}

/// Run both contenders and write the table, the plot and the summary.
pub(crate) fn generalise(setup: &Setup, args: &HeadlessArgs) -> Result<()> {
    let outputs = Outputs::check(&[args.out.as_deref(), args.plot.as_deref()])?;
    let plan = plan(setup, args.reps, args.goals, args.threads);
    let training = training_goals(plan.goals);
    let contender = |goals_as| {
        let mut run = setup.clone();
        run.preset = preset(&setup.preset, training, goals_as);
        run
    };
    let (local, network) = (contender(GoalsAs::Units), contender(GoalsAs::Inputs));
    let local_outcome = run_with_bar(&local, plan, "local ALVIS");
    let network_outcome = run_with_bar(&network, plan, "goal network");
    let pair = Pair {
        preset: &network.preset,
        training,
        local: &local_outcome,
        network: &network_outcome,
    };
    let rows = pair.rows();
    let table = report::markdown(&rows);
    let written = args.out.as_ref().map(|path| {
        if path.extension().is_some_and(|e| e == "md") {
            table.clone()
        } else {
            report::csv(&rows)
        }
    });
    let figure = args.plot.as_ref().map(|_| report::plot(&pair, &rows));
    let text = if args.json {
        format!(
            "{}\n",
            serde_json::to_string_pretty(&rows).expect("rows always serialise")
        )
    } else {
        format!(
            "{} x {}, seed {}, preset '{}', training on {} goals\n\n{table}",
            counted(u64::from(plan.reps), "repetition"),
            counted(u64::from(plan.goals), "goal"),
            plan.seed,
            setup.preset.name,
            training
        )
    };
    let contents = [
        written.as_deref().map(str::as_bytes),
        figure.as_deref().map(str::as_bytes),
    ];
    Ok(outputs.finish(&text, &contents)?)
}
