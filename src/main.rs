//! `alvis-tui`: parse the command line, hand off, report errors in one line.

use std::process::ExitCode;

use alvis_tui::Cli;

fn main() -> ExitCode {
    if let Err(e) = alvis_tui::install_signal_handlers() {
        eprintln!("alvis-tui: cannot watch for signals: {e}");
        return ExitCode::from(2);
    }
    let cli = match Cli::parse_args() {
        Ok(cli) => cli,
        Err(line) => {
            eprintln!("alvis-tui: {line}");
            return ExitCode::from(2);
        }
    };
    match alvis_tui::run(&cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("alvis-tui: {}", alvis_tui::error_line(&e));
            ExitCode::from(2)
        }
    }
}
