//! alvis-tui: Ackley's ALVIS (1988) as a library, a terminal explorer and a
//! headless experiment runner. docs/architecture.md has the map; in brief:
//!
//! ```text
//! main.rs ── lib.rs::run ─┬─ explorer ── ui ── app ──┐
//!   cli setup             └─ headless ── report ─────┴── sim: model ← store, lab
//! ```
//! - [`sim`]: the simulation in three wings: `model` (the paper: the trunk,
//!   the networks, ALVIS, goals, presets, runs; no disk, no threads),
//!   `store` (runs on disk) and `lab` (experiments on threads and lanes).
//! - [`app`]: the explorer's key table, state, protocol, scenes, timeline and
//!   simulation worker, with no terminal.
//! - [`ui`]: pure render functions from the app state into a ratatui frame.
//! - `explorer`: the terminal lifecycle and event loop, the one place that
//!   touches crossterm's terminal.
//! - `headless`: the printing front ends, one per command; `report`: their
//!   write-ups (text, JSON, CSV, SVG, the shard format), never a front end.
//!
//! The library exports the simulation and what drives the explorer without
//! a terminal; the front ends are the binary's.

// Most modules are crate-private so the compiler reports dead code; their
// docs still link each other, and `cargo doc --document-private-items`
// renders those links (broken ones stay errors).
#![allow(rustdoc::private_intra_doc_links)]
pub mod app;
mod cli;
mod combinations;
mod error;
mod explorer;
mod headless;
mod manual;
mod report;
mod setup;
mod signals;
pub mod sim;
mod takes;
pub mod ui;

pub use cli::Cli;
pub use error::Error;
pub use report::compare;
pub use signals::install as install_signal_handlers;

/// The one line an error prints as: no byte of a quoted path or parser
/// message may drive the terminal.
pub fn error_line(error: &Error) -> String {
    report::printable::line(&error.to_string()).into_owned()
}

use cli::Command;
use setup::Setup;
use sim::model::preset::RunMode;

/// Carry out what the command line asks.
pub fn run(cli: &Cli) -> Result<(), Error> {
    let h = &cli.headless;
    if cli.command.is_some() {
        combinations::check(cli, None)?;
    }
    match &cli.command {
        // Training makes the network, so it must not need one.
        Some(Command::Train { out, steps, force }) => {
            let (preset, _) = Setup::preset_from_args(&cli.setup)?;
            // A new file in the current directory, never the shipped one by accident.
            let out = out.clone().unwrap_or_else(|| preset.network.clone().into());
            headless::train(&preset, &out, *steps, *force)
        }
        Some(Command::Sweep { grid, reps, goals }) => headless::sweep(
            &Setup::from_args(&cli.setup)?,
            grid,
            *reps,
            *goals,
            h.threads,
            cli.shard.shard,
        ),
        Some(Command::Sensitivity(request)) => headless::sensitivity(&cli.setup, request, h.threads),
        Some(Command::Merge(args)) => headless::merge(args),
        Some(Command::Completions { shell }) => manual::print(&manual::completions(*shell)),
        Some(Command::Man) => manual::print(&manual::page()),
        None => {
            let setup = Setup::from_args(&cli.setup)?;
            combinations::check(cli, Some(setup.preset.mode))?;
            match setup.preset.mode {
                _ if !h.headless => explorer::run(setup, &cli.snapshot, h.compare),
                RunMode::Reach => headless::reach(&setup, h),
                RunMode::Alvis
                    if h.steps.is_some()
                        || h.render
                        || h.cast.is_some()
                        || cli.snapshot.replay.is_some()
                        || cli.snapshot.load.is_some() =>
                {
                    headless::steps(&setup, h, &cli.snapshot)
                }
                RunMode::Alvis if let Some(part) = cli.shard.shard => headless::shard_experiment(&setup, h, part),
                RunMode::Alvis if let (true, Some(seeds)) = (h.generalise, h.seeds) => {
                    headless::pooled_generalise(&setup, h, seeds)
                }
                RunMode::Alvis if h.generalise => headless::generalise(&setup, h),
                RunMode::Alvis if let (true, Some(seeds)) = (h.per_key, h.seeds) => {
                    headless::pooled_per_key(&setup, h, seeds)
                }
                RunMode::Alvis if h.per_key => headless::per_key(&setup, h),
                RunMode::Alvis if let (true, Some(seeds)) = (h.compare, h.seeds) => {
                    headless::pooled_compare(&setup, h, seeds)
                }
                RunMode::Alvis if h.compare => headless::compare(&setup, h),
                RunMode::Alvis if let Some(seeds) = h.seeds => headless::pooled_experiment(&setup, h, seeds),
                RunMode::Alvis => headless::experiment(&setup, h),
            }
        }
    }
}
