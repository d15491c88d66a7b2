//! The goals: the keypad of Figure 5 and its keys, how deep a tip lies in its
//! key, the parameters of the goals-as-inputs variant (the variant itself is
//! the agent's, `agent::goal_inputs`), and step 1's schedules.

pub(crate) mod depth;
pub(crate) mod inputs_params;
pub(crate) mod keypad;
pub(crate) mod schedule;
