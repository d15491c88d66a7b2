//! `--headless --seeds A..B` and `--headless --generalise --seeds A..B`: the
//! experiment once per base seed, each seed's headline figures as one run
//! gives them, and their mean with a 95% interval over seeds (see
//! [`crate::sim::lab::seeds`] for why over seeds).

use std::fmt::Write;

use super::experiment::{compare_rows, contender_set};
use super::generalise::{Contenders, diverged, training_goals};
use super::{plan, run_with_bar};
use crate::cli::HeadlessArgs;
use crate::error::Result;
use crate::report::outputs::Outputs;
use crate::report::summary::{Summary, counted};
use crate::setup::Setup;
use crate::sim::lab::experiment::Estimate;
use crate::sim::lab::seeds::{Seeds, across};
use crate::sim::model::agent::policy::Policy;

/// `setup` with base seed `seed`.
fn on_seed(setup: &Setup, seed: u64) -> Setup {
    let mut s = setup.clone();
    s.preset.seed = seed;
    s
}

/// An estimate as `mean ± half-width` with `digits` decimals.
fn shown(e: Estimate, digits: usize) -> String {
    format!("{:.digits$} ± {:.digits$}", e.mean, e.ci95)
}

/// The line that says what the pooled row is.
fn pooled_note(seeds: Seeds) -> String {
    format!(
        "pooled: the mean of the {} seeds' figures ± the 95% half-width over seeds (Student's t, {} of freedom)",
        seeds.count(),
        counted(seeds.count() - 1, "degree")
    )
}

/// A ratio or an estimate that could not be formed (a class of target never
/// posed in so few goals) as `-`.
fn finite_or_dash(text: String, value: f64) -> String {
    if value.is_finite() { text } else { "-".to_string() }
}

/// One seed of the experiment: ALVIS's summary and the random baseline's,
/// on the same seed and plan.
fn experiment_seed(setup: &Setup, args: &HeadlessArgs, seed: u64) -> (Summary, Summary) {
    let alvis = on_seed(setup, seed);
    let mut random = alvis.clone();
    random.preset.policy = Policy::Random;
    let plan = plan(&alvis, args.reps, args.goals, args.threads);
    let what = format!("seed {seed}: {}", alvis.preset.policy.name());
    let a = Summary::new(&alvis.preset, &run_with_bar(&alvis, plan, &what));
    let r = Summary::new(
        &random.preset,
        &run_with_bar(&random, plan, &format!("seed {seed}: random")),
    );
    (a, r)
}

/// `--headless --seeds`: the steady state and its ratio to the random
/// baseline run on the same seed, per seed and pooled.
pub(crate) fn experiment(setup: &Setup, args: &HeadlessArgs, seeds: Seeds) -> Result<()> {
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
    let (mut steady, mut random, mut ratio, mut capped) = (Vec::new(), Vec::new(), Vec::new(), 0);
    for seed in seeds.iter() {
        let (a, r) = experiment_seed(setup, args, seed);
        let own = |m, c| Estimate { mean: m, ci95: c };
        let q = a.steady_iterations_per_goal / r.mean_iterations_per_goal;
        let _ = writeln!(
            text,
            "| {seed} | {} | {} | {q:.3} | {} |",
            shown(own(a.steady_iterations_per_goal, a.steady_ci95), 1),
            shown(own(r.mean_iterations_per_goal, r.mean_ci95), 1),
            a.capped_goals
        );
        steady.push(a.steady_iterations_per_goal);
        random.push(r.mean_iterations_per_goal);
        ratio.push(q);
        capped += a.capped_goals;
    }
    let _ = writeln!(
        text,
        "| pooled | {} | {} | **{}** | {capped} |\n",
        shown(across(&steady), 1),
        shown(across(&random), 1),
        shown(across(&ratio), 3)
    );
    let _ = writeln!(
        text,
        "{}; a seed's own ± is over its {} (1.96 standard errors).",
        pooled_note(seeds),
        counted(u64::from(args.reps), "repetition")
    );
    Ok(Outputs::check(&[])?.finish(&text, &[])?)
}

/// Per row of the generalisation table, the per-seed means of each
/// contender and their ratios.
#[derive(Default)]
struct Pooled {
    targets: String,
    local: Vec<f64>,
    network: Vec<f64>,
    ratio: Vec<f64>,
}

/// `--headless --generalise --seeds`: the table's rows per seed, pooled.
pub(crate) fn generalise(setup: &Setup, args: &HeadlessArgs, seeds: Seeds) -> Result<()> {
    let mut pooled: Vec<Pooled> = Vec::new();
    let mut undone = Vec::new();
    for seed in seeds.iter() {
        let s = on_seed(setup, seed);
        let ran = Contenders::run(&s, plan(&s, args.reps, args.goals, args.threads));
        for (i, row) in ran.pair().rows().iter().enumerate() {
            if pooled.len() <= i {
                pooled.push(Pooled {
                    targets: row.targets.trim().to_string(),
                    ..Pooled::default()
                });
            }
            let p = &mut pooled[i];
            p.local.push(row.local.mean);
            p.network.push(row.network.mean);
            p.ratio.push(row.network.mean / row.local.mean);
        }
        undone.extend(ran.undone);
    }
    let text = generalise_text(setup, args, seeds, &pooled, &undone);
    Ok(Outputs::check(&[])?.finish(&text, &[])?)
}

fn generalise_text(setup: &Setup, args: &HeadlessArgs, seeds: Seeds, pooled: &[Pooled], undone: &[Vec<u64>]) -> String {
    let mut text = format!(
        "{} ({seeds}) x {} x {}, preset '{}', training on {} goals\n\n",
        counted(seeds.count(), "seed"),
        counted(u64::from(args.reps), "repetition"),
        counted(u64::from(args.goals), "goal"),
        setup.preset.name,
        training_goals(args.goals)
    );
    text.push_str("| targets | local ALVIS | goal network | network / local |\n|---|---|---|---|\n");
    for p in pooled {
        let cells = [across(&p.local), across(&p.network), across(&p.ratio)];
        let [l, n, r] = [(cells[0], 0), (cells[1], 0), (cells[2], 2)].map(|(e, d)| finite_or_dash(shown(e, d), e.mean));
        let _ = writeln!(text, "| {} | {l} | {n} | **{r}** |", p.targets);
    }
    text.push_str("\nnetwork / local per seed:\n\n| targets |");
    for s in seeds.iter() {
        let _ = write!(text, " seed {s} |");
    }
    text.push_str("\n|---|");
    text.push_str(&"---|".repeat(seeds.count() as usize));
    for p in pooled {
        let _ = write!(text, "\n| {} |", p.targets);
        for &r in &p.ratio {
            let _ = write!(text, " {} |", finite_or_dash(format!("{r:.2}"), r));
        }
    }
    let _ = writeln!(text, "\n\n{}.", pooled_note(seeds));
    text.push_str(&diverged(undone));
    text
}

/// Per contender of `--compare`, its per-seed steady state, its ratio to the
/// random baseline's mean on the same seed, and its difference from ALVIS's.
struct Contender {
    name: &'static str,
    steady: Vec<f64>,
    over_random: Vec<f64>,
    minus_alvis: Vec<f64>,
}

/// The random baseline's mean time per goal on `setup`'s seed, for a set of
/// contenders without it.
fn random_mean(setup: &Setup, plan: crate::sim::lab::experiment::Plan) -> f64 {
    let mut random = setup.clone();
    random.preset.policy = Policy::Random;
    let what = format!("seed {}: random", setup.preset.seed);
    Summary::new(&random.preset, &run_with_bar(&random, plan, &what)).mean_iterations_per_goal
}

/// `--headless --compare --seeds`: every contender per seed, pooled.
pub(crate) fn compare(setup: &Setup, args: &HeadlessArgs, seeds: Seeds) -> Result<()> {
    let set = contender_set(args);
    let mut pooled: Vec<Contender> = Vec::new();
    for seed in seeds.iter() {
        let s = on_seed(setup, seed);
        let plan = plan(&s, args.reps, args.goals, args.threads);
        let rows = compare_rows(&s, set, plan);
        let random = match rows.iter().find(|r| r.summary.policy == Policy::Random.name()) {
            Some(r) => r.summary.mean_iterations_per_goal,
            None => random_mean(&s, plan),
        };
        let alvis = rows
            .iter()
            .find(|r| r.name == "ALVIS")
            .map_or(f64::NAN, |r| r.summary.steady_iterations_per_goal);
        for (i, row) in rows.iter().enumerate() {
            if pooled.len() <= i {
                pooled.push(Contender {
                    name: row.name,
                    steady: Vec::new(),
                    over_random: Vec::new(),
                    minus_alvis: Vec::new(),
                });
            }
            let steady = row.summary.steady_iterations_per_goal;
            pooled[i].steady.push(steady);
            pooled[i].over_random.push(steady / random);
            pooled[i].minus_alvis.push(steady - alvis);
        }
    }
    let mut text = format!(
        "{} ({seeds}) x {} x {}, preset '{}', contenders '{}'\n\n| run | steady state | steady / random | steady − ALVIS |\n|---|---|---|---|\n",
        counted(seeds.count(), "seed"),
        counted(u64::from(args.reps), "repetition"),
        counted(u64::from(args.goals), "goal"),
        setup.preset.name,
        set.name
    );
    for c in &pooled {
        let [s, q, d] =
            [(&c.steady, 1), (&c.over_random, 3), (&c.minus_alvis, 1)].map(|(v, digits)| shown(across(v), digits));
        let _ = writeln!(text, "| {} | {s} | **{q}** | {d} |", c.name);
    }
    let _ = writeln!(
        text,
        "\n{}; steady / random divides by the random baseline's mean time per goal on the same seed.",
        pooled_note(seeds)
    );
    Ok(Outputs::check(&[])?.finish(&text, &[])?)
}
