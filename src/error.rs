//! The errors that reach the edge of the program, each printed as one line.

use crate::sim::model::error::{FieldError, LoadError};

/// Everything that can stop a command.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A preset, network or snapshot could not be loaded or saved.
    #[error(transparent)]
    Load(#[from] LoadError),
    /// A `--set` override was refused.
    #[error("--set {0}")]
    Set(FieldError),
    /// The terminal could not be driven.
    #[error("terminal: {0}")]
    Terminal(#[from] std::io::Error),
    /// The explorer was asked for without a terminal to draw on.
    #[error("the explorer needs a terminal on standard output; to write results to a file or pipe, use --headless")]
    NotATerminal,
    /// A run's state went bad.
    #[error(transparent)]
    NonFinite(#[from] crate::sim::model::error::NonFinite),
    /// Options given together that would not all take effect.
    #[error("{0}")]
    Options(String),
    /// A shard could not be run, written or merged.
    #[error(transparent)]
    Shard(#[from] crate::report::shard::ShardError),
    /// The simulation thread stopped unexpectedly.
    #[error("simulation thread: {0}")]
    Worker(String),
}

/// Results at the edge.
pub type Result<T> = std::result::Result<T, Error>;
