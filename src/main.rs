//! `alvis-tui`: parse the command line, hand off, report errors in one line.

use std::process::ExitCode;

use alvis_tui::Cli;

fn main() -> ExitCode {
    let cli = Cli::parse_args();
    match alvis_tui::run(&cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("alvis-tui: {e}");
            ExitCode::from(2)
        }
    }
}
