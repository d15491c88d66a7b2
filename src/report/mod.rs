//! Headless outputs over the same simulation: the text and JSON summary of an
//! experiment, its curve as CSV, Figure 7 as SVG, a sweep table, and the
//! shards of a run spread over many machines.
pub mod compare;
pub mod csv;
pub mod figure7;
pub mod merge;
pub mod progress;
pub mod shard;
pub mod summary;
pub mod svg;
pub mod sweep;
