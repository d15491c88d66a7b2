//! The simulation, knowing nothing of terminals, in three wings
//! (docs/architecture.md has the map and `tests/it/layers.rs` the rules):
//! - [`model`]: the paper. No disk, no threads, nothing outside itself.
//! - [`store`]: runs on disk. Uses `model`, never `lab`.
//! - [`lab`]: experiments on threads and SIMD lanes. Uses `model`, never
//!   `store`.

pub mod lab;
pub mod model;
pub mod store;
