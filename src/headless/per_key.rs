//! `--headless --per-key`: the edge of the target, key by key, as a table,
//! JSON, CSV and a keypad heat map.

use super::{bar, plan};
use crate::cli::HeadlessArgs;
use crate::error::Result;
use crate::report::keypad_svg;
use crate::report::outputs::Outputs;
use crate::report::per_key::PerKey;
use crate::report::per_key_table;
use crate::setup::Setup;
use crate::sim::lab::recorded;

/// The experiment, watching every goal's do-be, reported per key.
pub(crate) fn per_key(setup: &Setup, args: &HeadlessArgs) -> Result<()> {
    let outputs = Outputs::check(&[args.out.as_deref(), args.plot_keys.as_deref()])?;
    let plan = plan(setup, args.reps, args.goals, args.threads);
    let progress = bar(u64::from(plan.reps) * u64::from(plan.goals), "per key");
    let (outcome, recorded) = recorded::run(&setup.preset, &setup.net, plan, &mut |done, _| {
        progress.set_position(done);
    });
    progress.finish_and_clear();
    let report = PerKey::new(&setup.preset, &outcome, &recorded);
    let csv = outputs.wanted(0).then(|| per_key_table::csv(&report));
    let svg = outputs
        .wanted(1)
        .then(|| keypad_svg::heat_map(&report, &setup.preset.goals, setup.preset.robot.anchor));
    let text = if args.json {
        format!(
            "{}\n",
            serde_json::to_string_pretty(&report).expect("a report always serialises")
        )
    } else {
        per_key_table::text(&report)
    };
    Ok(outputs.finish(
        &text,
        &[csv.as_deref().map(str::as_bytes), svg.as_deref().map(str::as_bytes)],
    )?)
}
