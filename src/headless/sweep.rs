//! `sweep`: the experiment at every point of a grid of parameter values.

use super::plan;
use crate::error::Result;
use crate::report::outputs::Outputs;
use crate::report::sweep;
use crate::setup::Setup;

/// `sweep`: the experiment over a grid, as a Markdown table.
pub(crate) fn sweep(setup: &Setup, grid: &[sweep::Axis], reps: u32, goals: u32, threads: Option<u32>) -> Result<()> {
    let points = sweep::presets(&setup.preset, grid).map_err(crate::error::Error::Set)?;
    let plan = plan(setup, reps, goals, threads);
    eprintln!("{} grid points x {reps} repetitions x {goals} goals", points.len());
    let table = sweep::run(&points, &setup.net, plan, grid, &mut |row| eprint!("{row}"));
    Ok(Outputs::default().print(&table)?)
}
