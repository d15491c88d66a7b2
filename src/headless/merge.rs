//! `alvis-tui merge FILES...`: the shards written by `--shard`, read and
//! combined by [`crate::report::merge`], printed and written exactly as one
//! unsharded run prints and writes them. Every destination and every shard
//! is checked before anything is written or printed.

use std::path::{Path, PathBuf};

use crate::cli::MergeArgs;
use crate::error::Result;
use crate::report::merge::{Series, outcomes, read_runs};
use crate::report::outputs::Outputs;
use crate::report::shard::{Kind, ShardError};
use crate::report::{csv, figure7, summary::Summary, sweep};
use crate::sim::model::agent::policy::Policy;

/// `alvis-tui merge`.
pub(crate) fn merge(args: &MergeArgs) -> Result<()> {
    let inputs: Vec<&Path> = args.files.iter().map(PathBuf::as_path).collect();
    let outputs = Outputs::check_apart(&[args.out.as_deref(), args.plot.as_deref()], &inputs)?;
    let (main, baseline) = read_runs(&args.files)?;
    match main.header.kind {
        Kind::Experiment => experiment(main, baseline, args.json, &outputs),
        Kind::Sweep if outputs.wanted(0) || outputs.wanted(1) || args.json => Err(ShardError::Set(
            "--out, --plot and --json apply to an experiment's shards; a sweep prints its table".into(),
        )
        .into()),
        Kind::Sweep => {
            let header = main.header.clone();
            let points = sweep::presets(&header.preset, &header.grid).map_err(crate::error::Error::Set)?;
            Ok(outputs.print(&sweep::table(&points, &outcomes(main), &header.grid))?)
        }
    }
}

/// An experiment's summary, curve and plot, as `--headless` gives them.
fn experiment(main: Series, baseline: Option<Series>, json: bool, outputs: &Outputs) -> Result<()> {
    let preset = main.header.preset.clone();
    if outputs.wanted(1) && baseline.is_none() && preset.policy != Policy::Random {
        return Err(ShardError::Set(
            "--plot needs the random baseline's shards too: run the same shards with --policy random".into(),
        )
        .into());
    }
    let outcome = outcomes(main).remove(0);
    let baseline = baseline.map(|b| outcomes(b).remove(0));
    let mut summary = Summary::new(&preset, &outcome);
    // The shards may have run on other machines: this one's SIMD says nothing.
    summary.simd = None;
    let curve = outputs.wanted(0).then(|| csv::curve(&outcome));
    // A random run is its own baseline.
    let level = baseline.as_ref().unwrap_or(&outcome);
    let plot = outputs.wanted(1).then(|| figure7::plot(&preset, &outcome, level));
    let text = if json {
        format!("{}\n", summary.to_json())
    } else {
        summary.to_text()
    };
    let contents = [curve.as_deref().map(str::as_bytes), plot.as_deref().map(str::as_bytes)];
    Ok(outputs.finish(&text, &contents)?)
}
