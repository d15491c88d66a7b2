//! `--headless --compare --seeds A..B`: every contender per seed, pooled
//! (for `--contenders edge`, their relapse and depth tables too); `--json`
//! the pooled figures and each seed's summaries, `--out` the pooled table
//! (.md or .csv), `--plot` every contender's pooled curve.

use std::fmt::Write;

use serde::Serialize;

use super::{is_markdown, on_seed, pooled_note, shown};
use crate::cli::HeadlessArgs;
use crate::error::Result;
use crate::headless::experiment::{compare_rows, contender_set};
use crate::headless::{plan, run_with_bar};
use crate::report::compare::{Contenders, Row};
use crate::report::outputs::Outputs;
use crate::report::per_key::PerKey;
use crate::report::pooled::{self, PerSeed};
use crate::report::summary::{Summary, counted};
use crate::report::{per_key_pooled, per_key_table, svg};
use crate::setup::Setup;
use crate::sim::lab::experiment::{Estimate, Outcome, Plan};
use crate::sim::lab::seeds::{Seeds, across};
use crate::sim::model::agent::policy::Policy;

/// Per contender, each seed's row, its ratio to the random baseline's mean
/// on the same seed and its difference from ALVIS's steady state.
struct Contender {
    name: &'static str,
    rows: Vec<Row>,
    over_random: Vec<f64>,
    minus_alvis: Vec<f64>,
}

impl Contender {
    fn steady(&self) -> Vec<f64> {
        self.rows.iter().map(|r| r.summary.steady_iterations_per_goal).collect()
    }
}

/// The random baseline's mean time per goal on `setup`'s seed, for a set of
/// contenders without it.
fn random_mean(setup: &Setup, plan: Plan) -> f64 {
    let mut random = setup.clone();
    random.preset.policy = Policy::Random;
    let what = format!("seed {}: random", setup.preset.seed);
    Summary::new(&random.preset, &run_with_bar(&random, plan, &what)).mean_iterations_per_goal
}

/// Every contender of `set` on each seed.
fn run(setup: &Setup, args: &HeadlessArgs, set: &Contenders, seeds: Seeds) -> Vec<Contender> {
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
        for (i, row) in rows.into_iter().enumerate() {
            if pooled.len() <= i {
                pooled.push(Contender {
                    name: row.name,
                    rows: Vec::new(),
                    over_random: Vec::new(),
                    minus_alvis: Vec::new(),
                });
            }
            let steady = row.summary.steady_iterations_per_goal;
            let c = &mut pooled[i];
            c.over_random.push(steady / random);
            c.minus_alvis.push(steady - alvis);
            c.rows.push(row);
        }
    }
    pooled
}

/// `--headless --compare --seeds`: every contender per seed, pooled.
pub(crate) fn compare(setup: &Setup, args: &HeadlessArgs, seeds: Seeds) -> Result<()> {
    let outputs = Outputs::check(&[args.out.as_deref(), args.plot.as_deref()])?;
    let set = contender_set(args);
    let pooled = run(setup, args, set, seeds);
    let table = table(&pooled) + &per_key_tables(&pooled);
    let written = args
        .out
        .as_ref()
        .map(|path| if is_markdown(path) { table.clone() } else { csv(&pooled) });
    let figure = outputs.wanted(1).then(|| plot(&pooled, set, seeds));
    let text = if args.json {
        json(seeds, &pooled)
    } else {
        format!(
            "{} ({seeds}) x {} x {}, preset '{}', contenders '{}'\n\n{table}\n{}; steady / random divides by the random baseline's mean time per goal on the same seed.\n",
            counted(seeds.count(), "seed"),
            counted(u64::from(args.reps), "repetition"),
            counted(u64::from(args.goals), "goal"),
            setup.preset.name,
            set.name,
            pooled_note(seeds)
        )
    };
    let contents = [
        written.as_deref().map(str::as_bytes),
        figure.as_deref().map(str::as_bytes),
    ];
    Ok(outputs.finish(&text, &contents)?)
}

/// The three pooled figures of a contender, in the table's order.
fn figures(c: &Contender) -> [Estimate; 3] {
    [across(&c.steady()), across(&c.over_random), across(&c.minus_alvis)]
}

fn table(pooled: &[Contender]) -> String {
    let mut text = String::from("| run | steady state | steady / random | steady − ALVIS |\n|---|---|---|---|\n");
    for c in pooled {
        let [s, q, d] = figures(c);
        let _ = writeln!(
            text,
            "| {} | {} | **{}** | {} |",
            c.name,
            shown(s, 1),
            shown(q, 3),
            shown(d, 1)
        );
    }
    text
}

fn csv(pooled: &[Contender]) -> String {
    let mut s = String::from(
        "run,steady_mean,steady_ci95,steady_over_random_mean,steady_over_random_ci95,steady_minus_alvis_mean,steady_minus_alvis_ci95\n",
    );
    for c in pooled {
        let _ = write!(s, "\"{}\"", c.name);
        for e in figures(c) {
            let _ = write!(s, ",{:.6},{:.6}", e.mean, e.ci95);
        }
        s.push('\n');
    }
    s
}

/// The relapse and depth tables pooled, for a set whose rows carry per-key
/// reports.
fn per_key_tables(pooled: &[Contender]) -> String {
    let reports: Vec<(&str, Vec<&PerKey>)> = pooled
        .iter()
        .filter_map(|c| {
            Some((
                c.name,
                c.rows.iter().map(|r| r.per_key.as_ref()).collect::<Option<Vec<_>>>()?,
            ))
        })
        .collect();
    if reports.is_empty() {
        return String::new();
    }
    format!(
        "\n{}\n{}",
        per_key_pooled::comparison(&reports),
        per_key_table::definitions()
    )
}

/// Every contender's curve pooled over seeds on a log axis, binned by ten goals.
fn plot(pooled: &[Contender], set: &Contenders, seeds: Seeds) -> String {
    let binned: Vec<_> = pooled
        .iter()
        .map(|c| pooled::binned(&c.rows.iter().map(|r| &r.outcome).collect::<Vec<&Outcome>>(), 10))
        .collect();
    let series: Vec<svg::Series<'_>> = pooled
        .iter()
        .zip(&binned)
        .map(|(c, points)| svg::Series { label: c.name, points })
        .collect();
    let (reps, goals) = pooled
        .first()
        .and_then(|c| c.rows.first())
        .map_or((0, 0), |r| (r.outcome.plan.reps, r.outcome.plan.goals));
    let what = if set.per_key {
        "step 5.1's recording rules"
    } else {
        "ALVIS and its ablations"
    };
    let title = format!(
        "Average time per goal, {} seeds x {reps} runs: {what} (log scale; band: 95% over seeds)",
        seeds.count()
    );
    svg::figure7_log(&title, goals, &series, &[])
}

/// A contender in `--json`: its pooled figures and each seed's summary.
#[derive(Serialize)]
struct Json<'a> {
    run: &'a str,
    steady_iterations_per_goal: Estimate,
    steady_over_random_on_seed: Estimate,
    steady_minus_alvis: Estimate,
    per_seed: Vec<PerSeed<SeedFigures<'a>>>,
}

/// A seed's figures: its summary, and its ratio to the random baseline on
/// the same seed.
#[derive(Serialize)]
struct SeedFigures<'a> {
    steady_over_random_on_seed: f64,
    summary: &'a Summary,
}

fn json(seeds: Seeds, pooled: &[Contender]) -> String {
    let all: Vec<Json<'_>> = pooled
        .iter()
        .map(|c| {
            let [steady, over, minus] = figures(c);
            Json {
                run: c.name,
                steady_iterations_per_goal: steady,
                steady_over_random_on_seed: over,
                steady_minus_alvis: minus,
                per_seed: seeds
                    .iter()
                    .zip(c.rows.iter().zip(&c.over_random))
                    .map(|(seed, (r, q))| PerSeed {
                        seed,
                        figures: SeedFigures {
                            steady_over_random_on_seed: *q,
                            summary: &r.summary,
                        },
                    })
                    .collect(),
            }
        })
        .collect();
    format!(
        "{}\n",
        serde_json::to_string_pretty(&all).expect("figures always serialise")
    )
}
