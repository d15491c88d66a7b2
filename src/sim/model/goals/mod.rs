//! Goals.
pub mod depth;
pub mod inputs;
pub mod inputs_params;
pub mod keypad;
pub mod schedule;
