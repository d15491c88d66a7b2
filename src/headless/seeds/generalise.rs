//! `--headless --generalise --seeds A..B`: the generalisation table's rows
//! per seed and pooled; `--json` both, `--out` the pooled table (.md or
//! .csv), `--plot` the pooled curves beside the pooled first-visit bars.

use std::fmt::Write;

use serde::Serialize;

use super::{finite_or_dash, is_markdown, on_seed, pooled_note, shown};
use crate::cli::HeadlessArgs;
use crate::error::Result;
use crate::headless::generalise::{Contenders, diverged, training_goals};
use crate::headless::plan;
use crate::report::generalise::{self as report, Row};
use crate::report::outputs::Outputs;
use crate::report::pooled::{self, PerSeed};
use crate::report::summary::counted;
use crate::setup::Setup;
use crate::sim::lab::experiment::{Estimate, Outcome};
use crate::sim::lab::seeds::{Seeds, across};

/// One row of the table over every seed: each seed's means and ratio.
#[derive(Default)]
struct Pooled {
    targets: String,
    local: Vec<f64>,
    network: Vec<f64>,
    ratio: Vec<f64>,
}

/// A pooled row as `--json` gives it.
#[derive(Serialize)]
struct PooledRow<'a> {
    targets: &'a str,
    local: Estimate,
    network: Estimate,
    network_over_local: Estimate,
    network_over_local_per_seed: &'a [f64],
}

impl Pooled {
    fn json(&self) -> PooledRow<'_> {
        PooledRow {
            targets: &self.targets,
            local: across(&self.local),
            network: across(&self.network),
            network_over_local: across(&self.ratio),
            network_over_local_per_seed: &self.ratio,
        }
    }
}

/// Every seed's run and table rows, and the rows pooled.
struct Ran {
    seeds: Vec<(Contenders, Vec<Row>)>,
    pooled: Vec<Pooled>,
}

fn run(setup: &Setup, args: &HeadlessArgs, seeds: Seeds) -> Ran {
    let mut pooled: Vec<Pooled> = Vec::new();
    let mut ran = Vec::new();
    for seed in seeds.iter() {
        let s = on_seed(setup, seed);
        let contenders = Contenders::run(&s, plan(&s, args.reps, args.goals, args.threads));
        let rows = contenders.pair().rows();
        for (i, row) in rows.iter().enumerate() {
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
        ran.push((contenders, rows));
    }
    Ran { seeds: ran, pooled }
}

/// `--headless --generalise --seeds`: the table's rows per seed, pooled.
pub(crate) fn generalise(setup: &Setup, args: &HeadlessArgs, seeds: Seeds) -> Result<()> {
    let outputs = Outputs::check(&[args.out.as_deref(), args.plot.as_deref()])?;
    let ran = run(setup, args, seeds);
    let undone: Vec<Vec<u64>> = ran.seeds.iter().flat_map(|(c, _)| c.undone.iter().cloned()).collect();
    let table = pooled_table(&ran.pooled);
    let written = args.out.as_ref().map(|path| {
        if is_markdown(path) {
            table.clone()
        } else {
            csv(&ran.pooled)
        }
    });
    let figure = outputs.wanted(1).then(|| plot(args, seeds, &ran));
    let text = if args.json {
        let per_seed: Vec<_> = seeds
            .iter()
            .zip(&ran.seeds)
            .map(|(seed, (_, rows))| PerSeed {
                seed,
                figures: Rows { rows },
            })
            .collect();
        let json = Json {
            seeds: seeds.to_string(),
            reps: args.reps,
            goals: args.goals,
            preset: &setup.preset.name,
            training_goals: training_goals(args.goals),
            pooled: ran.pooled.iter().map(Pooled::json).collect(),
            per_seed,
        };
        format!(
            "{}\n",
            serde_json::to_string_pretty(&json).expect("rows always serialise")
        )
    } else {
        text(setup, args, seeds, (&table, &ran.pooled), &undone)
    };
    let contents = [
        written.as_deref().map(str::as_bytes),
        figure.as_deref().map(str::as_bytes),
    ];
    Ok(outputs.finish(&text, &contents)?)
}

/// A seed's rows in `--json`, as a single run prints them.
#[derive(Serialize)]
struct Rows<'a> {
    rows: &'a [Row],
}

/// What `--json` prints.
#[derive(Serialize)]
struct Json<'a> {
    seeds: String,
    reps: u32,
    goals: u32,
    preset: &'a str,
    training_goals: u32,
    pooled: Vec<PooledRow<'a>>,
    per_seed: Vec<PerSeed<Rows<'a>>>,
}

/// The pooled table, in Markdown.
fn pooled_table(pooled: &[Pooled]) -> String {
    let mut text = String::from("| targets | local ALVIS | goal network | network / local |\n|---|---|---|---|\n");
    for p in pooled {
        let cells = [across(&p.local), across(&p.network), across(&p.ratio)];
        let [l, n, r] = [(cells[0], 0), (cells[1], 0), (cells[2], 2)].map(|(e, d)| finite_or_dash(shown(e, d), e.mean));
        let _ = writeln!(text, "| {} | {l} | {n} | **{r}** |", p.targets);
    }
    text
}

/// The pooled table as CSV (an estimate never formed is empty).
fn csv(pooled: &[Pooled]) -> String {
    let mut s = String::from(
        "targets,local_mean,local_ci95,network_mean,network_ci95,network_over_local_mean,network_over_local_ci95\n",
    );
    for p in pooled {
        let number = |v: f64| if v.is_finite() { v.to_string() } else { String::new() };
        let _ = write!(s, "\"{}\"", p.targets.replace('"', "\"\""));
        for e in [across(&p.local), across(&p.network), across(&p.ratio)] {
            let _ = write!(s, ",{},{}", number(e.mean), number(e.ci95));
        }
        s.push('\n');
    }
    s
}

/// The pooled curves beside the pooled first-visit bars.
fn plot(args: &HeadlessArgs, seeds: Seeds, ran: &Ran) -> String {
    let outcomes = |f: fn(&Contenders) -> &Outcome| ran.seeds.iter().map(|(c, _)| f(c)).collect::<Vec<_>>();
    let local = pooled::binned(&outcomes(Contenders::local), 10);
    let network = pooled::binned(&outcomes(Contenders::network), 10);
    let bars: Vec<[Estimate; 2]> = ran
        .pooled
        .iter()
        .map(|p| [across(&p.local), across(&p.network)])
        .collect();
    let held = ran.seeds.first().map_or(0, |(_, rows)| report::held(rows));
    let title = format!(
        "Time per goal, {} seeds ({seeds}) x {} runs; training ends at goal {} (log scale)",
        seeds.count(),
        args.reps,
        training_goals(args.goals)
    );
    report::figure(
        (&title, args.goals),
        [&local, &network],
        (&bars, held),
        "First presentation of a target (95% intervals over seeds)",
    )
}

fn text(
    setup: &Setup,
    args: &HeadlessArgs,
    seeds: Seeds,
    (table, pooled): (&str, &[Pooled]),
    undone: &[Vec<u64>],
) -> String {
    let mut text = format!(
        "{} ({seeds}) x {} x {}, preset '{}', training on {} goals\n\n{table}",
        counted(seeds.count(), "seed"),
        counted(u64::from(args.reps), "repetition"),
        counted(u64::from(args.goals), "goal"),
        setup.preset.name,
        training_goals(args.goals)
    );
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
