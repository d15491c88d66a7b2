//! `alvis-tui`: parse the command line, hand off, report errors in one line.

use std::process::ExitCode;

use alvis_tui::cli::{Cli, Command};
use alvis_tui::error::Result;
use alvis_tui::report::{merge, shard};
use alvis_tui::setup::Setup;
use alvis_tui::sim::preset::RunMode;
use alvis_tui::{explorer, headless};

fn run(cli: &Cli) -> Result<()> {
    let h = &cli.headless;
    match &cli.command {
        // Training makes the network, so it must not need one.
        Some(Command::Train { out, steps }) => headless::train(&Setup::preset_from_args(&cli.setup)?.0, out, *steps),
        Some(Command::Sweep { grid, reps, goals }) => headless::sweep(
            &Setup::from_args(&cli.setup)?,
            grid,
            *reps,
            *goals,
            h.threads,
            cli.shard.shard,
        ),
        Some(Command::Merge(args)) => merge::run(args),
        None => {
            let setup = Setup::from_args(&cli.setup)?;
            match setup.preset.mode {
                _ if !h.headless => explorer::run(setup, &cli.snapshot, h.compare),
                RunMode::Reach => headless::reach(&setup, h),
                RunMode::Alvis if h.steps.is_some() || h.render => headless::steps(&setup, h, &cli.snapshot),
                RunMode::Alvis if let Some(part) = cli.shard.shard => shard::experiment(&setup, h, part),
                RunMode::Alvis if h.compare => headless::compare(&setup, h),
                RunMode::Alvis => headless::experiment(&setup, h),
            }
        }
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse_args();
    match run(&cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("alvis-tui: {e}");
            ExitCode::from(2)
        }
    }
}
