//! `--headless --per-key --seeds A..B`: the edge of the target key by key
//! on each base seed, pooled; `--json` the pooled keys and each seed's
//! report, `--out` the pooled table as CSV.

use serde::Serialize;

use super::{on_seed, pooled_note};
use crate::cli::HeadlessArgs;
use crate::error::Result;
use crate::headless::{bar, plan};
use crate::report::outputs::Outputs;
use crate::report::per_key::PerKey;
use crate::report::per_key_pooled::{self, PooledKey};
use crate::report::per_key_table;
use crate::report::pooled::PerSeed;
use crate::report::summary::counted;
use crate::setup::Setup;
use crate::sim::lab::recorded;
use crate::sim::lab::seeds::Seeds;

/// One seed's per-key report, as `--per-key` gives it.
fn report(setup: &Setup, args: &HeadlessArgs, seed: u64) -> PerKey {
    let s = on_seed(setup, seed);
    let plan = plan(&s, args.reps, args.goals, args.threads);
    let progress = bar(
        u64::from(plan.reps) * u64::from(plan.goals),
        &format!("seed {seed}: per key"),
    );
    let (outcome, recorded) = recorded::run(&s.preset, &s.net, plan, &mut |done, _| progress.set_position(done));
    progress.finish_and_clear();
    PerKey::new(&s.preset, &outcome, &recorded)
}

/// What `--json` prints.
#[derive(Serialize)]
struct Json<'a> {
    seeds: String,
    pooled: &'a [PooledKey],
    per_seed: Vec<PerSeed<&'a PerKey>>,
}

/// The per-key report on each seed, pooled.
pub(crate) fn per_key(setup: &Setup, args: &HeadlessArgs, seeds: Seeds) -> Result<()> {
    let outputs = Outputs::check(&[args.out.as_deref()])?;
    let reports: Vec<PerKey> = seeds.iter().map(|seed| report(setup, args, seed)).collect();
    let pooled = per_key_pooled::pooled(&reports.iter().collect::<Vec<_>>());
    let csv = outputs.wanted(0).then(|| per_key_pooled::csv(&pooled));
    let text = if args.json {
        let json = Json {
            seeds: seeds.to_string(),
            pooled: &pooled,
            per_seed: seeds
                .iter()
                .zip(&reports)
                .map(|(seed, figures)| PerSeed { seed, figures })
                .collect(),
        };
        format!(
            "{}\n",
            serde_json::to_string_pretty(&json).expect("reports always serialise")
        )
    } else {
        let first = &reports[0];
        format!(
            "per key, preset '{}' (recording {}, p_minus {}): {} ({seeds}) x {} x {}; steady state goals {}-{}\n\n{}\n{}{}.\n",
            first.preset,
            first.recording,
            first.p_minus,
            counted(seeds.count(), "seed"),
            counted(u64::from(args.reps), "repetition"),
            counted(u64::from(args.goals), "goal"),
            first.steady_from_goal,
            first.goals,
            per_key_pooled::markdown(&pooled),
            per_key_table::definitions(),
            pooled_note(seeds)
        )
    };
    Ok(outputs.finish(&text, &[csv.as_deref().map(str::as_bytes)])?)
}
