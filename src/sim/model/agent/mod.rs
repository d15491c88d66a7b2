//! Agent.
pub mod alvis;
pub mod arm;
pub mod forces;
pub mod params;
pub mod policy;
pub mod random_walk;
pub mod recording;
pub mod units;
