//! `alvis-tui`: parse the command line, hand off, report errors in one line.

use std::process::ExitCode;

use alvis_tui::cli::{Cli, Command};
use alvis_tui::error::Result;
use alvis_tui::setup::Setup;
use alvis_tui::sim::preset::RunMode;
use alvis_tui::{combinations, explorer, headless};

fn run(cli: &Cli) -> Result<()> {
    let h = &cli.headless;
    combinations::check_command(cli)?;
    match &cli.command {
        // Training makes the network, so it must not need one.
        Some(Command::Train { out, steps }) => headless::train(&Setup::preset_from_args(&cli.setup)?.0, out, *steps),
        Some(Command::Sweep { grid, reps, goals }) => {
            headless::sweep(&Setup::from_args(&cli.setup)?, grid, *reps, *goals, h.threads)
        }
        None => {
            let setup = Setup::from_args(&cli.setup)?;
            combinations::check_run(cli, setup.preset.mode)?;
            match setup.preset.mode {
                _ if !h.headless => explorer::run(setup, &cli.snapshot, h.compare),
                RunMode::Reach => headless::reach(&setup, h),
                RunMode::Alvis if h.steps.is_some() || h.render || cli.snapshot.load.is_some() => {
                    headless::steps(&setup, h, &cli.snapshot)
                }
                RunMode::Alvis if h.compare => headless::compare(&setup, h),
                RunMode::Alvis => headless::experiment(&setup, h),
            }
        }
    }
}

fn main() -> ExitCode {
    if let Err(e) = alvis_tui::signals::install() {
        eprintln!("alvis-tui: cannot watch for signals: {e}");
        return ExitCode::from(2);
    }
    let cli = Cli::parse_args();
    match run(&cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            // Paths and parser messages quote files: no byte of them may drive the terminal.
            eprintln!("alvis-tui: {}", alvis_tui::report::printable::line(&e.to_string()));
            ExitCode::from(2)
        }
    }
}
