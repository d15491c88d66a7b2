//! The paper: Figure 1's trunk (and the pincer), the forward-kinematics
//! network and its reverse use (Figures 2 and 3), ALVIS (Figure 4), goals,
//! presets and runs.
//!
//! May use: std without `fs`, `os`, `thread`, `process`; serde, ron,
//! nalgebra, rand, rand_xoshiro, libm, thiserror, pulp. Never: `sim::store`,
//! `sim::lab`, anything above `sim`. Shaped to become a workspace member by a
//! `git mv` (docs/architecture.md says what that needs).
//!
//! The floor is the shared vocabulary (`error`, `validate`, `limits`,
//! `rng`, `choice`, `simd`, `fnv`); above it, one folder per concept of the paper.

pub mod agent;
pub mod body;
pub(crate) mod choice;
pub(crate) mod error;
pub mod fnv;
pub(crate) mod goals;
pub(crate) mod limits;
pub mod net;
pub mod preset;
pub mod reaching;
pub mod rng;
pub mod run;
pub mod simd;
pub(crate) mod validate;
