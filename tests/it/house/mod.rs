//! The house read from its source: what `tests/it/layers.rs` checks.
pub mod imports;
pub mod source;
