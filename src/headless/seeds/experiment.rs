//! `--headless --seeds A..B`: the steady state and its ratio to the random
//! baseline run on the same seed, per seed and pooled; `--json` both,
//! `--out` the pooled curve as CSV, `--plot` it as Figure 7.

use std::fmt::Write;

use serde::Serialize;

use super::{on_seed, pooled_note, shown};
use crate::cli::HeadlessArgs;
use crate::error::Result;
use crate::headless::{plan, run_with_bar};
use crate::report::csv;
use crate::report::outputs::Outputs;
use crate::report::pooled::{self, PerSeed};
use crate::report::summary::{Summary, counted};
use crate::setup::Setup;
use crate::sim::lab::experiment::{Estimate, Outcome};
use crate::sim::lab::seeds::{Seeds, across};
use crate::sim::model::agent::policy::Policy;

/// One seed: ALVIS's outcome and summary, and the random baseline's on the
/// same seed and plan.
struct Seed {
    outcome: Outcome,
    alvis: Summary,
    random: Summary,
}

impl Seed {
    /// Steady state over the random baseline's mean on the same seed.
    fn ratio(&self) -> f64 {
        self.alvis.steady_iterations_per_goal / self.random.mean_iterations_per_goal
    }
}

fn run_seed(setup: &Setup, args: &HeadlessArgs, seed: u64) -> Seed {
    let alvis = on_seed(setup, seed);
    let mut random = alvis.clone();
    random.preset.policy = Policy::Random;
    let plan = plan(&alvis, args.reps, args.goals, args.threads);
    let what = format!("seed {seed}: {}", alvis.preset.policy.name());
    let outcome = run_with_bar(&alvis, plan, &what);
    let r = run_with_bar(&random, plan, &format!("seed {seed}: random"));
    Seed {
        alvis: Summary::new(&alvis.preset, &outcome),
        random: Summary::new(&random.preset, &r),
        outcome,
    }
}

/// The pooled figures of `--json`.
#[derive(Serialize)]
struct PooledFigures {
    steady_iterations_per_goal: Estimate,
    random_mean_iterations_per_goal: Estimate,
    /// Over the random baseline's mean on the same seed (a summary's own
    /// `steady_over_random` divides by the preset's recorded level).
    steady_over_random_on_seed: Estimate,
    capped_goals: u64,
}

/// A seed's figures in `--json`: both summaries as a single run prints
/// them, and the ratio to the random baseline on the same seed.
#[derive(Serialize)]
struct SeedFigures<'a> {
    steady_over_random_on_seed: f64,
    alvis: &'a Summary,
    random: &'a Summary,
}

/// What `--json` prints.
#[derive(Serialize)]
struct Json<'a> {
    policy: &'a str,
    preset: &'a str,
    seeds: String,
    reps: u32,
    goals: u32,
    pooled: PooledFigures,
    per_seed: Vec<PerSeed<SeedFigures<'a>>>,
}

/// `--headless --seeds`: each seed's row and the pooled one.
pub(crate) fn experiment(setup: &Setup, args: &HeadlessArgs, seeds: Seeds) -> Result<()> {
    let outputs = Outputs::check(&[args.out.as_deref(), args.plot.as_deref()])?;
    let ran: Vec<Seed> = seeds.iter().map(|seed| run_seed(setup, args, seed)).collect();
    let of = |f: &dyn Fn(&Seed) -> f64| across(&ran.iter().map(f).collect::<Vec<_>>());
    let figures = PooledFigures {
        steady_iterations_per_goal: of(&|s| s.alvis.steady_iterations_per_goal),
        random_mean_iterations_per_goal: of(&|s| s.random.mean_iterations_per_goal),
        steady_over_random_on_seed: of(&Seed::ratio),
        capped_goals: ran.iter().map(|s| s.alvis.capped_goals).sum(),
    };
    let outcomes: Vec<&Outcome> = ran.iter().map(|s| &s.outcome).collect();
    let curve = outputs.wanted(0).then(|| csv::estimates(&pooled::curve(&outcomes)));
    let what = format!("{} (preset {})", setup.preset.policy.name(), setup.preset.name);
    let figure = outputs
        .wanted(1)
        .then(|| pooled::figure7(&what, seeds, &outcomes, figures.random_mean_iterations_per_goal));
    let text = if args.json {
        json(setup, args, seeds, figures, &ran)
    } else {
        text(setup, args, seeds, &figures, &ran)
    };
    let contents = [
        curve.as_deref().map(str::as_bytes),
        figure.as_deref().map(str::as_bytes),
    ];
    Ok(outputs.finish(&text, &contents)?)
}

fn json(setup: &Setup, args: &HeadlessArgs, seeds: Seeds, pooled: PooledFigures, ran: &[Seed]) -> String {
    let per_seed = seeds
        .iter()
        .zip(ran)
        .map(|(seed, s)| PerSeed {
            seed,
            figures: SeedFigures {
                steady_over_random_on_seed: s.ratio(),
                alvis: &s.alvis,
                random: &s.random,
            },
        })
        .collect();
    let json = Json {
        policy: setup.preset.policy.name(),
        preset: &setup.preset.name,
        seeds: seeds.to_string(),
        reps: args.reps,
        goals: args.goals,
        pooled,
        per_seed,
    };
    format!(
        "{}\n",
        serde_json::to_string_pretty(&json).expect("figures always serialise")
    )
}

fn text(setup: &Setup, args: &HeadlessArgs, seeds: Seeds, pooled: &PooledFigures, ran: &[Seed]) -> String {
    let mut text = format!(
        "{} on preset '{}': {} ({seeds}) x {} x {}, each with the random baseline run on the same seed\n\n",
        setup.preset.policy.name(),
        setup.preset.name,
        counted(seeds.count(), "seed"),
        counted(u64::from(args.reps), "repetition"),
        counted(u64::from(args.goals), "goal"),
    );
    text.push_str(
        "| seed | steady state | random baseline | steady / random | capped goals |\n|---|---|---|---|---|\n",
    );
    for (seed, s) in seeds.iter().zip(ran) {
        let (a, r) = (&s.alvis, &s.random);
        let own = |m, c| Estimate { mean: m, ci95: c };
        let _ = writeln!(
            text,
            "| {seed} | {} | {} | {:.3} | {} |",
            shown(own(a.steady_iterations_per_goal, a.steady_ci95), 1),
            shown(own(r.mean_iterations_per_goal, r.mean_ci95), 1),
            s.ratio(),
            a.capped_goals
        );
    }
    let _ = writeln!(
        text,
        "| pooled | {} | {} | **{}** | {} |\n",
        shown(pooled.steady_iterations_per_goal, 1),
        shown(pooled.random_mean_iterations_per_goal, 1),
        shown(pooled.steady_over_random_on_seed, 3),
        pooled.capped_goals
    );
    let _ = writeln!(
        text,
        "{}; a seed's own ± is over its {} (1.96 standard errors).",
        pooled_note(seeds),
        counted(u64::from(args.reps), "repetition")
    );
    text
}
