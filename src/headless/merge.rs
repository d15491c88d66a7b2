//! `alvis-tui merge FILES...`: the shards written by `--shard`, read and
//! combined by [`crate::report::merge`], printed and written exactly as one
//! unsharded run prints and writes them.

use crate::cli::MergeArgs;
use crate::error::Result;
use crate::report::merge::{Series, outcomes, read_runs};
use crate::report::shard::{Kind, ShardError};
use crate::report::{csv, figure7, summary::Summary, sweep};
use crate::sim::model::agent::policy::Policy;
use crate::sim::store::destination;

/// `alvis-tui merge`.
pub(crate) fn merge(args: &MergeArgs) -> Result<()> {
    let (main, baseline) = read_runs(&args.files)?;
    match main.header.kind {
        Kind::Experiment => experiment(main, baseline, args),
        Kind::Sweep if args.out.is_some() || args.plot.is_some() || args.json => Err(ShardError::Set(
            "--out, --plot and --json apply to an experiment's shards; a sweep prints its table".into(),
        )
        .into()),
        Kind::Sweep => {
            let header = main.header.clone();
            let points = sweep::presets(&header.preset, &header.grid).map_err(crate::error::Error::Set)?;
            print!("{}", sweep::table(&points, &outcomes(main), &header.grid));
            Ok(())
        }
    }
}

/// An experiment's summary, curve and plot, as `--headless` gives them.
fn experiment(main: Series, baseline: Option<Series>, args: &MergeArgs) -> Result<()> {
    let preset = main.header.preset.clone();
    let outcome = outcomes(main).remove(0);
    let baseline = baseline.map(|b| outcomes(b).remove(0));
    let summary = Summary::new(&preset, &outcome);
    if let Some(path) = &args.out {
        destination::write(path, csv::curve(&outcome).as_bytes())?;
    }
    if let Some(path) = &args.plot {
        let level = match (&baseline, preset.policy) {
            (_, Policy::Random) => &outcome,
            (Some(random), _) => random,
            (None, _) => {
                return Err(ShardError::Set(
                    "--plot needs the random baseline's shards too: run the same shards with --policy random".into(),
                )
                .into());
            }
        };
        destination::write(path, figure7::plot(&preset, &outcome, level).as_bytes())?;
    }
    if args.json {
        println!("{}", summary.to_json());
    } else {
        print!("{}", summary.to_text());
    }
    Ok(())
}
