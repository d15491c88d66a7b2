//! The house read from its source: what `tests/layers.rs` checks.
pub mod imports;
pub mod source;
