//! Lab.
pub mod experiment;
pub mod generalise;
pub mod lanes;
pub mod pool;
pub mod recorded;
