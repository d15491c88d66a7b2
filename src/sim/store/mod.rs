//! Store.
pub mod atomic;
pub mod destination;
pub mod file_identity;
pub mod file_kind;
pub mod input;
pub mod journal_file;
pub mod preset_file;
pub mod snapshot;
pub mod temporaries;
