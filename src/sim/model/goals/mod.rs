//! The goals: the keypad of Figure 5 and its keys, how deep a tip lies in its
//! key, the goals-as-inputs variant and its parameters, and step 1's
//! schedules.

pub(crate) mod depth;
pub(crate) mod inputs;
pub(crate) mod inputs_params;
pub(crate) mod keypad;
pub(crate) mod schedule;
