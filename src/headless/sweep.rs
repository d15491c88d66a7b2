//! `sweep`: the experiment at every point of a grid of parameter values.

use super::shard;
use super::{bar, plan};
use crate::error::Result;
use crate::report::outputs::Outputs;
use crate::report::shard::Shard;
use crate::report::sweep;
use crate::setup::Setup;

/// `sweep`: the experiment over a grid, as a Markdown table.
/// With `--shard`, one shard's repetitions as JSON lines instead.
pub(crate) fn sweep(
    setup: &Setup,
    grid: &[sweep::Axis],
    reps: u32,
    goals: u32,
    threads: Option<u32>,
    part: Option<Shard>,
) -> Result<()> {
    let plan = plan(setup, reps, goals, threads);
    if let Some(part) = part {
        // Made point by point as the share takes them, never all at once.
        return shard::sweep(setup, grid, plan, part);
    }
    let size = sweep::Grid::new(&setup.preset, grid)
        .map_err(crate::error::Error::Set)?
        .len();
    shard::held(size.saturating_mul(u64::from(reps)), "the sweep")?;
    let points = sweep::presets(&setup.preset, grid).map_err(crate::error::Error::Set)?;
    eprintln!("{} grid points x {reps} repetitions x {goals} goals", points.len());
    let progress = bar(points.len() as u64 * u64::from(reps) * u64::from(goals), "sweep");
    let table = sweep::run(&points, &setup.net, plan, grid, &mut |done, _| {
        progress.set_position(done);
    });
    progress.finish_and_clear();
    Ok(Outputs::default().print(&table)?)
}
