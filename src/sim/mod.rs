//! The simulation, knowing nothing of terminals, in three wings.
pub mod lab;
pub mod model;
pub mod store;
