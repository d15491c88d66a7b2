//! `--headless --generalise`: the goals-as-inputs variant's generalisation
//! experiment (train on nine keys, then pose the other three and targets
//! between keys), local ALVIS and the goal network on the same plan, seeds
//! and schedule.

use super::{plan, run_watching_with_bar, run_with_bar};
use crate::cli::HeadlessArgs;
use crate::error::Result;
use crate::report::generalise::{self as report, Pair};
use crate::report::outputs::Outputs;
use crate::report::summary::counted;
use crate::setup::Setup;
use crate::sim::lab::experiment::{Outcome, Plan};
use crate::sim::lab::generalise::preset;
use crate::sim::model::agent::params::GoalsAs;
use crate::sim::model::preset::Preset;
use crate::sim::model::run::Run;

/// The share of the goals spent training: the first three fifths (300 of
/// the paper's 500), past the paper's steady state at about goal 100.
pub(super) fn training_goals(goals: u32) -> u32 {
    goals * 3 / 5
}

/// Both contenders run on one plan.
pub(super) struct Contenders {
    /// Goals of training.
    training: u32,
    /// The goal network's experiment preset.
    preset: Preset,
    local: Outcome,
    network: Outcome,
    /// Per repetition, the goal network's undone trainings after each goal.
    pub(super) undone: Vec<Vec<u64>>,
}

impl Contenders {
    /// Local ALVIS and the goal network on `plan`, the same seeds and schedule.
    pub(super) fn run(setup: &Setup, plan: Plan) -> Self {
        let training = training_goals(plan.goals);
        let contender = |goals_as| {
            let mut run = setup.clone();
            run.preset = preset(&setup.preset, training, goals_as);
            run
        };
        let (local, network) = (contender(GoalsAs::Units), contender(GoalsAs::Inputs));
        let local_outcome = run_with_bar(&local, plan, "local ALVIS");
        let undone_trainings = |run: &Run| run.goal_inputs.as_ref().map_or(0, |g| g.undone_trainings);
        let (network_outcome, undone) = run_watching_with_bar(&network, plan, "goal network", &undone_trainings);
        Self {
            training,
            preset: network.preset,
            local: local_outcome,
            network: network_outcome,
            undone,
        }
    }

    /// Local ALVIS's outcome.
    pub(super) fn local(&self) -> &Outcome {
        &self.local
    }

    /// The goal network's outcome.
    pub(super) fn network(&self) -> &Outcome {
        &self.network
    }

    /// The two outcomes as the report reads them.
    pub(super) fn pair(&self) -> Pair<'_> {
        Pair {
            preset: &self.preset,
            training: self.training,
            local: &self.local,
            network: &self.network,
        }
    }
}

/// Run both contenders and write the table, the plot and the summary.
pub(crate) fn generalise(setup: &Setup, args: &HeadlessArgs) -> Result<()> {
    let outputs = Outputs::check(&[args.out.as_deref(), args.plot.as_deref()])?;
    let plan = plan(setup, args.reps, args.goals, args.threads);
    let ran = Contenders::run(setup, plan);
    let (pair, training, undone) = (ran.pair(), ran.training, &ran.undone);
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
            "{} x {}, seed {}, preset '{}', training on {} goals\n\n{table}{}",
            counted(u64::from(plan.reps), "repetition"),
            counted(u64::from(plan.goals), "goal"),
            plan.seed,
            setup.preset.name,
            training,
            diverged(undone)
        )
    };
    let contents = [
        written.as_deref().map(str::as_bytes),
        figure.as_deref().map(str::as_bytes),
    ];
    Ok(outputs.finish(&text, &contents)?)
}

/// The note that the goal network's training diverged (and was undone, see
/// [`crate::sim::model::net::goal_net::GoalNet::train`]) in some
/// repetitions; empty when it never did.
pub(super) fn diverged(undone: &[Vec<u64>]) -> String {
    let per_rep: Vec<u64> = undone.iter().map(|r| r.last().copied().unwrap_or(0)).collect();
    let total: u64 = per_rep.iter().sum();
    if total == 0 {
        return String::new();
    }
    let reps = per_rep.iter().filter(|&&n| n > 0).count();
    format!(
        "\nThe goal network's training diverged and was undone, then taken at half the rate, {} in {} of {}.\n",
        counted(total, "time"),
        reps,
        counted(per_rep.len() as u64, "repetition")
    )
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_note_counts_undone_trainings_and_is_silent_without() {
        assert_eq!(super::diverged(&[vec![0, 0], vec![0]]), "");
        let note = super::diverged(&[vec![0, 2, 3], vec![], vec![1]]);
        assert!(note.contains(", 4 times in 2 of 3 repetitions."), "{note}");
    }
}
