//! Body.
pub mod kind;
pub mod robot;
