//! The headless front end: the Figure 7 experiment and the comparison
//! (`experiment`), single runs and reaches (`steps`), training (`train`),
//! sweeps (`sweep`) and the sensitivity study (`sensitivity`), writing to stdout and files instead of a terminal.

mod cast;
mod experiment;
mod generalise;
mod merge;
mod per_key;
mod replay;
mod seeds;
mod sensitivity;
mod shard;
mod steps;
mod sweep;
mod train;

pub(crate) use experiment::{compare, experiment};
pub(crate) use generalise::generalise;
pub(crate) use merge::merge;
pub(crate) use per_key::per_key;
pub(crate) use seeds::{
    compare as pooled_compare, experiment as pooled_experiment, generalise as pooled_generalise,
    per_key as pooled_per_key,
};
pub(crate) use sensitivity::sensitivity;
pub(crate) use shard::experiment as shard_experiment;
pub(crate) use steps::{reach, steps};
pub(crate) use sweep::sweep;
pub(crate) use train::train;

use crate::report::progress::bar;
use crate::setup::Setup;
use crate::sim::lab::experiment::{self as runner, Outcome, Plan, threads};

/// The plan of `reps` repetitions of `goals` goals from the preset's seed,
/// on `--threads` threads or every core.
fn plan(setup: &Setup, reps: u32, goals: u32, requested: Option<u32>) -> Plan {
    Plan {
        reps,
        goals,
        seed: setup.preset.seed,
        threads: threads(requested),
    }
}

/// Run `plan` with a progress bar of its goals.
fn run_with_bar(setup: &Setup, plan: Plan, what: &str) -> Outcome {
    run_watching_with_bar(setup, plan, what, &|_| ()).0
}

/// [`run_with_bar`], keeping per repetition what `watch` reads of the run
/// after each goal (see [`runner::run_jobs_watching`]).
fn run_watching_with_bar<T: Send>(
    setup: &Setup,
    plan: Plan,
    what: &str,
    watch: runner::Watch<'_, T>,
) -> (Outcome, Vec<Vec<T>>) {
    let progress = bar(u64::from(plan.reps) * u64::from(plan.goals), what);
    let jobs = runner::jobs(&setup.preset, &plan);
    let (ran, watched) =
        runner::run_jobs_watching(&jobs, &setup.net, (plan.goals, watch), plan.threads, &mut |done, _| {
            progress.set_position(done);
        });
    progress.finish_and_clear();
    (Outcome::new(plan, ran), watched)
}
