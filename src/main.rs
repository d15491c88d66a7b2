//! `alvis-tui`: parse the command line, hand off, report errors in one line.

use std::process::ExitCode;

use alvis_tui::cli::{Cli, Command};
use alvis_tui::error::Result;
use alvis_tui::setup::Setup;
use alvis_tui::sim::preset::RunMode;
use alvis_tui::{explorer, headless};

fn run(cli: &Cli) -> Result<()> {
    let setup = Setup::from_args(&cli.setup)?;
    match &cli.command {
        Some(Command::Train { out, steps }) => headless::train(&setup, out, *steps),
        Some(Command::Sweep { grid, reps, goals }) => {
            headless::sweep(&setup, grid, *reps, *goals, cli.headless.threads)
        }
        None if cli.headless.headless => match setup.preset.mode {
            RunMode::Reach => headless::reach(&setup, &cli.headless),
            RunMode::Alvis if cli.headless.steps.is_some() || cli.headless.render => {
                headless::steps(&setup, &cli.headless, &cli.snapshot)
            }
            RunMode::Alvis if cli.headless.compare => headless::compare(&setup, &cli.headless),
            RunMode::Alvis => headless::experiment(&setup, &cli.headless),
        },
        None => explorer::run(setup, &cli.snapshot, cli.headless.compare),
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
