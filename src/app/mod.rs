//! The explorer's brain, with no terminal: what is shown (`state`, `view`),
//! which key does what (`keys`), the thread that owns the simulation
//! (`worker`) and how it steps back in time (`history`).
pub mod history;
pub mod keys;
pub mod state;
pub mod view;
pub mod worker;
