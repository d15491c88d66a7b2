//! Experiments: the Figure 7 runner and its plans, the thread pool that
//! cannot hang, repetitions in lock-step SIMD lanes (bit for bit the scalar
//! run), the generalisation experiment of goals as inputs, and each goal's
//! recorded do-be, and results pooled over base seeds.
//!
//! May use: `sim::model`, std `thread`/`sync`, pulp. Never: `sim::store`,
//! the disk, anything above `sim`.

pub mod experiment;
pub mod generalise;
pub(crate) mod handoff;
pub mod lanes;
pub(crate) mod pool;
pub(crate) mod recorded;
pub mod seeds;
