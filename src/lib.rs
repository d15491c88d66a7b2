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
//! - [`app`]: the explorer's state machine, key map and simulation worker,
//!   with no terminal.
//! - [`ui`]: pure render functions from the app state into a ratatui frame.
//! - [`explorer`]: the terminal lifecycle and event loop, the one place that
//!   touches crossterm.
//! - [`headless`] and [`report`]: the same simulation written to stdout and
//!   files.
//! - [`signals`]: SIGINT, SIGTERM, SIGHUP and SIGQUIT end the program
//!   cleanly, leaving no temporary file and the terminal as it was (the one
//!   other module that touches crossterm, to give the terminal back).
pub mod app;
pub mod cli;
pub mod combinations;
pub mod error;
pub mod explorer;
pub mod headless;
pub mod report;
pub mod setup;
pub mod signals;
pub mod sim;
pub mod ui;
