//! The integration tests, one crate: each module is one subject (the CLI,
//! the paper's claims, the screens, the house), and they share `common`.
//! One crate rather than one per file: the tree's generic code is compiled
//! and linked once, not once per file, and the modules' tests run side by
//! side rather than one binary after another.

mod common;
mod house;

mod arm_pane;
mod cast;
mod cli;
mod docs;
mod edge;
mod events;
mod explainer;
mod explorer;
mod goal_network;
mod journal;
mod journal_checks;
mod layers;
mod learning;
mod live;
mod output_discipline;
mod outputs;
mod parameters;
mod reaching;
mod render;
mod seeds;
mod sensitivity;
mod shard;
mod shard_trust;
mod sharding_docs;
mod signals;
mod snapshot_integrity;
mod sweep_axes;
mod terminal;
