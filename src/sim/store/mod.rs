//! Runs on disk: bounded reads of every input, the kind of a file, checked
//! destinations, atomic writes and their temporaries, snapshots, journal
//! files, and presets and networks loaded from files.
//!
//! May use: `sim::model`, std `fs`/`os`, rustix, tempfile. Never: `sim::lab`,
//! anything above `sim`.

pub(crate) mod atomic;
pub(crate) mod destination;
pub(crate) mod file_identity;
pub(crate) mod file_kind;
pub(crate) mod input;
pub mod journal_file;
pub(crate) mod preset_file;
pub mod snapshot;
pub mod temporaries;
