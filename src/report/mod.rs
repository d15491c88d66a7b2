//! Headless outputs over the same simulation: the text and JSON summary of an
//! experiment, its curve as CSV, Figure 7 as SVG, a sweep table, the shards
//! of a run spread over many machines, the sensitivity study; where they go, and text from files
//! made safe to print.
pub mod bars;
pub mod compare;
pub mod csv;
pub mod figure7;
pub mod generalise;
pub mod keypad_svg;
pub mod merge;
pub mod outputs;
pub mod per_key;
pub mod per_key_pooled;
pub mod per_key_table;
pub mod pooled;
pub mod printable;
pub mod progress;
pub mod sensitivity;
pub mod shard;
mod shard_read;
pub mod steps;
pub mod summary;
pub mod svg;
pub mod sweep;
