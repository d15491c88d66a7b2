//! alvis-tui: Ackley's ALVIS (1988) as a library, a terminal explorer and a
//! headless experiment runner.
//!
//! ```text
//! main.rs ── cli ── setup ─┬─ explorer ── ui ── app ── sim
//!                          └─ headless ── report ──── sim
//! ```
//! - [`sim`]: the paper, knowing nothing of terminals: the trunk robot, the
//!   forward-kinematics network, ALVIS, the random baseline, goals, runs,
//!   presets, snapshots and the Figure 7 experiment.
//! - [`app`]: the explorer's key table, state, protocol, scenes and
//!   simulation worker, with no terminal.
//! - [`ui`]: pure render functions from the app state into a ratatui frame.
//! - `explorer`: the terminal lifecycle and event loop, the one place that
//!   touches crossterm's terminal.
//! - `headless` and [`report`]: the same simulation written to stdout and
//!   files.
//!
//! The library exports the simulation, the reports, and what drives the
//! explorer without a terminal; the front ends are the binary's.
pub mod app;
mod cli;
mod error;
mod explorer;
mod headless;
pub mod report;
mod setup;
pub mod sim;
pub mod ui;

pub use cli::Cli;
pub use error::Error;

use cli::Command;
use setup::Setup;
use sim::preset::RunMode;

/// Carry out what the command line asks.
pub fn run(cli: &Cli) -> Result<(), Error> {
    let h = &cli.headless;
    match &cli.command {
        // Training makes the network, so it must not need one.
        Some(Command::Train { out, steps }) => {
            let (preset, origin) = Setup::preset_from_args(&cli.setup)?;
            let out = out.clone().unwrap_or_else(|| origin.network_path(&preset.network));
            headless::train(&preset, &out, *steps)
        }
        Some(Command::Sweep { grid, reps, goals }) => {
            headless::sweep(&Setup::from_args(&cli.setup)?, grid, *reps, *goals, h.threads)
        }
        None => {
            let setup = Setup::from_args(&cli.setup)?;
            if h.compare && cli.setup.policy.is_some() {
                return Err(Error::Usage(
                    "--compare runs both policies (and, headless, every ablation); leave out --policy".into(),
                ));
            }
            if h.compare && setup.preset.mode == RunMode::Reach {
                return Err(Error::Usage(format!(
                    "--compare compares ALVIS runs; preset '{}' is a reaching demonstration",
                    setup.preset.name
                )));
            }
            match setup.preset.mode {
                _ if !h.headless => explorer::run(setup, &cli.snapshot, h.compare),
                RunMode::Reach => {
                    headless::reach(&setup, h);
                    Ok(())
                }
                RunMode::Alvis
                    if h.steps.is_some() || h.render || h.cast.is_some() || cli.snapshot.replay.is_some() =>
                {
                    headless::steps(&setup, h, &cli.snapshot)
                }
                RunMode::Alvis if h.compare => headless::compare(&setup, h),
                RunMode::Alvis => headless::experiment(&setup, h),
            }
        }
    }
}
