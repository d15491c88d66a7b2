//! The agent: the arm as it knows itself, ALVIS (Figure 4 steps 2-6: one
//! do-be and m competing don't-bes per goal), the spherical units, Figure
//! 4's parameters, step 5.1's recording rules, the forces behind a move, the
//! policies and the random walk they are compared with, and the
//! goals-as-inputs variant (a goal network in place of the do-be units).

pub mod alvis;
pub(crate) mod arm;
pub mod forces;
pub(crate) mod goal_inputs;
pub mod params;
pub mod policy;
pub(crate) mod random_walk;
pub(crate) mod recording;
pub(crate) mod units;
